// Jest runs the TypeScript sources directly as ES modules (three ≥ r163 ships ESM only), through
// ts-jest in transpile-only mode; `npm test` type-checks everything first with tsc.
// Two projects: every suite with the latest three the peer range allows (the workspace's), and the
// three.js suite again with the lowest (three-lowest, an npm alias of three@0.163.0), so the range
// @shoal/three declares is the range CI tests.
const common = {
  testEnvironment: 'node',
  rootDir: __dirname,
  roots: ['<rootDir>/tests'],
  extensionsToTreatAsEsm: ['.ts'],
  transform: {
    '^.+\\.ts$': ['ts-jest', { tsconfig: '<rootDir>/tests/tsconfig.json', useESM: true }],
  },
  moduleNameMapper: {
    '^@shoal/(shaders|testkit|three|reference|bench)$': '<rootDir>/packages/$1/src/index.ts',
    '^@shoal/reference/terrain$': '<rootDir>/packages/reference/src/terrain.ts',
    '^@shoal/three/webgpu$': '<rootDir>/packages/three/src/webgpu/index.ts',
    '^(\\.{1,2}/.*)\\.js$': '$1',
  },
};

/** @type {import('jest').Config} */
module.exports = {
  projects: [
    { ...common, displayName: 'three latest', testMatch: ['**/*.test.ts'], globals: { shoalThreeUnderTest: 'latest' } },
    {
      ...common,
      displayName: 'three 0.163 (lowest)',
      testMatch: ['<rootDir>/tests/three/**/*.test.ts'],
      globals: { shoalThreeUnderTest: 'lowest' },
      moduleNameMapper: {
        '^three$': '<rootDir>/node_modules/three-lowest/build/three.module.js',
        '^three/(.*)$': '<rootDir>/node_modules/three-lowest/$1',
        ...common.moduleNameMapper,
      },
    },
  ],
  reporters: ['default', '<rootDir>/scripts/jest-summary-reporter.cjs'],
  // GPU work on llvmpipe is slow on 2 cores; no test here measures time.
  testTimeout: 120000,
  // On 2 cores jest would run every suite in band, in one process, so headless-gl's native state
  // (ANGLE over llvmpipe) lives through ~190 suites, and suites that pass alone each failed once
  // there with pixels gone wrong (shader-chunks, post-processing, caustics, and on 2026-12-25 the
  // ArrayCamera test of passes.test.ts with a 300MB limit). jest measures only a worker's JS heap,
  // never that native memory, so a memory limit cannot see it: 0 restarts the worker after every
  // suite, and each runs in a fresh process as it does alone (about 0.8 s a suite). (Child-process
  // workers only, jest's default; --runInBand / -i runs every suite in one process regardless.)
  workerIdleMemoryLimit: 0,
};
