import { roundOrder } from '@shoal/bench';

// Each round of a timed sweep draws the configurations in its own order, so none always follows
// the same one (packages/bench/src/roundOrder.ts).
it('each round is a permutation of every configuration, repeatable, and the rounds differ', () => {
  const count = 26;
  const rounds = Array.from({ length: 50 }, (_, round) => roundOrder(count, round));
  for (const order of rounds) expect([...order].sort((a, b) => a - b)).toEqual(Array.from({ length: count }, (_, i) => i));
  expect(roundOrder(count, 7)).toEqual(rounds[7]);
  expect(new Set(rounds.map((order) => order.join(','))).size).toBe(rounds.length);
  // over the rounds each configuration is drawn first, and right after the first one, by several
  const firsts = new Set(rounds.map((order) => order[0]));
  const afterFirst = new Set(rounds.map((order) => order[order.indexOf(0) + 1]).filter((i) => i !== undefined));
  expect(firsts.size).toBeGreaterThan(count / 2);
  expect(afterFirst.size).toBeGreaterThan(count / 2);
});
