// The exact two-sided binomial test (as R's binom.test): the probability, under H0 (success probability p),
// of every outcome no more likely than the one observed. Computed in log space so that n in the thousands and
// p-values far below 1e-15 stay exact to rounding.

/** @param {number} n @param {number} p */
function logBinomialPmf(n, p) {
  const logs = new Float64Array(n + 1);
  let logChoose = 0;
  for (let k = 0; k <= n; k++) {
    if (k > 0) logChoose += Math.log(n - k + 1) - Math.log(k);
    const lp = (p === 0 ? (k === 0 ? 0 : -Infinity) : k * Math.log(p))
      + (p === 1 ? (k === n ? 0 : -Infinity) : (n - k) * Math.log1p(-p));
    logs[k] = logChoose + lp;
  }
  return logs;
}

/**
 * @param {number} successes k, 0..n
 * @param {number} trials n >= 1
 * @param {number} [p] the probability under H0 (0.5: chance between two sides)
 * @returns {{pValue: number, proportion: number}}
 */
export function binomialTestTwoSided(successes, trials, p = 0.5) {
  if (!Number.isInteger(trials) || trials < 1) throw new RangeError(`binomial test: trials must be a positive integer, got ${trials}`);
  if (!Number.isInteger(successes) || successes < 0 || successes > trials) {
    throw new RangeError(`binomial test: successes must be an integer in 0..${trials}, got ${successes}`);
  }
  if (!(p >= 0 && p <= 1)) throw new RangeError(`binomial test: p must be in [0, 1], got ${p}`);
  const logs = logBinomialPmf(trials, p);
  const observed = logs[successes];
  // R's relative tolerance, so outcomes exactly as likely as the observed one count despite rounding.
  const limit = observed + Math.log1p(1e-7);
  let pValue = 0;
  for (let k = 0; k <= trials; k++) if (logs[k] <= limit) pValue += Math.exp(logs[k]);
  return { pValue: Math.min(1, pValue), proportion: successes / trials };
}
