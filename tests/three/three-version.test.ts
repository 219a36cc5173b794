// The peer range @shoal/three declares is the range CI tests: jest runs this suite twice (see
// jest.config.cjs), with the workspace's three and with the lowest three the range admits.
import { readFileSync } from 'node:fs';
import { REVISION } from 'three';

declare const shoalThreeUnderTest: 'latest' | 'lowest';
const manifest = (path: string) => JSON.parse(readFileSync(path, 'utf8'));
const range = manifest('packages/three/package.json').peerDependencies.three as string;
const [, lowest, below] = /^>=0\.(\d+) <0\.(\d+)$/.exec(range) ?? [];

it(`runs on the three it names (${shoalThreeUnderTest}), the ends of the peer range ${range}`, () => {
  expect(lowest).toBeDefined();
  const latest = manifest('node_modules/three/package.json').version as string;
  const oldest = manifest('node_modules/three-lowest/package.json').version as string;
  expect(oldest).toBe(`0.${lowest}.0`);
  // the range ends right after the latest tested release: nothing newer installs untested
  expect(Number(below)).toBe(Number(latest.split('.')[1]) + 1);
  expect(`0.${REVISION}.0`).toBe(shoalThreeUnderTest === 'lowest' ? oldest : latest);
});
