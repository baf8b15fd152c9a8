import assert from 'node:assert/strict';
import { test } from 'node:test';
import { binomialTestTwoSided } from '../../web/src/study/binomial-test.js';

// An independent exact computation over rationals (BigInt): the same two-sided rule as R's binom.test,
// p = a/b as integers.
function exactTwoSided(k, n, a, b) {
  const choose = [1n];
  for (let i = 1; i <= n; i++) choose.push((choose[i - 1] * BigInt(n - i + 1)) / BigInt(i));
  const weight = (i) => choose[i] * BigInt(a) ** BigInt(i) * BigInt(b - a) ** BigInt(n - i);
  const observed = weight(k);
  let sum = 0n;
  for (let i = 0; i <= n; i++) if (weight(i) <= observed) sum += weight(i);
  const denominator = BigInt(b) ** BigInt(n);
  // Enough digits for doubles far below 1e-15.
  const scale = 10n ** 40n;
  return Number((sum * scale) / denominator) / 1e40;
}

test('9 of 10 is p = 22/1024 two-sided', () => {
  const { pValue, proportion } = binomialTestTwoSided(9, 10);
  assert.ok(Math.abs(pValue - 22 / 1024) < 1e-12, `${pValue}`);
  assert.equal(proportion, 0.9);
  assert.ok(Math.abs(pValue - 0.0215) < 5e-5);
});

test("the dissertation's 92 of 102 is far below 1e-15 and matches the exact value", () => {
  const { pValue } = binomialTestTwoSided(92, 102);
  assert.ok(pValue < 1e-15 && pValue > 0, `${pValue}`);
  const exact = exactTwoSided(92, 102, 1, 2);
  assert.ok(Math.abs(pValue - exact) / exact < 1e-9, `${pValue} vs ${exact}`);
});

test('the per-sequence counts of Table 3.1 (32/34, 29/34, 31/34) match the exact values', () => {
  for (const k of [32, 29, 31]) {
    const { pValue } = binomialTestTwoSided(k, 34);
    const exact = exactTwoSided(k, 34, 1, 2);
    assert.ok(Math.abs(pValue - exact) / exact < 1e-9, `${k}: ${pValue} vs ${exact}`);
    assert.ok(pValue < 0.001);
  }
});

test('outcomes at chance give p = 1, and the test is symmetric in the side', () => {
  assert.ok(Math.abs(binomialTestTwoSided(5, 10).pValue - 1) < 1e-12);
  assert.ok(Math.abs(binomialTestTwoSided(17, 34).pValue - 1) < 1e-12);
  assert.ok(Math.abs(binomialTestTwoSided(3, 10).pValue - binomialTestTwoSided(7, 10).pValue) < 1e-15);
  assert.ok(Math.abs(binomialTestTwoSided(0, 1).pValue - 1) < 1e-15);
});

test('an asymmetric null (p = 0.3) matches the exact rational computation', () => {
  for (const [k, n] of [[7, 20], [0, 12], [12, 25], [25, 25]]) {
    const { pValue } = binomialTestTwoSided(k, n, 0.3);
    const exact = exactTwoSided(k, n, 3, 10);
    assert.ok(Math.abs(pValue - exact) <= 1e-9 * Math.max(exact, 1e-300), `${k}/${n}: ${pValue} vs ${exact}`);
  }
});

test('bad counts are refused with a message that names them', () => {
  assert.throws(() => binomialTestTwoSided(11, 10), /successes must be an integer in 0\.\.10, got 11/);
  assert.throws(() => binomialTestTwoSided(1, 0), /trials must be a positive integer/);
  assert.throws(() => binomialTestTwoSided(1.5, 10), /successes/);
});
