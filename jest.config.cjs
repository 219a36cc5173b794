// Jest runs the TypeScript sources directly as ES modules (three ≥ r163 ships ESM only), through
// ts-jest in transpile-only mode; `npm test` type-checks everything first with tsc.
/** @type {import('jest').Config} */
module.exports = {
  testEnvironment: 'node',
  roots: ['<rootDir>/tests'],
  testMatch: ['**/*.test.ts'],
  extensionsToTreatAsEsm: ['.ts'],
  transform: {
    '^.+\\.ts$': ['ts-jest', { tsconfig: '<rootDir>/tests/tsconfig.json', useESM: true }],
  },
  moduleNameMapper: {
    '^@shoal/(shaders|testkit|three|reference|bench)$': '<rootDir>/packages/$1/src/index.ts',
    '^@shoal/reference/terrain$': '<rootDir>/packages/reference/src/terrain.ts',
    '^(\\.{1,2}/.*)\\.js$': '$1',
  },
  reporters: ['default', '<rootDir>/scripts/jest-summary-reporter.cjs'],
  // GPU work on llvmpipe is slow on 2 cores; no test here measures time.
  testTimeout: 120000,
};
