// A small seeded pseudo-random generator, so a study's randomisation can be reproduced from its seed alone.
// mulberry32 over a 32-bit state; strings are hashed to seeds with FNV-1a.

/**
 * A 32-bit unsigned seed from any string (FNV-1a).
 * @param {unknown} text
 */
export function hashToSeed(text) {
  let h = 0x811c9dc5;
  for (const ch of String(text)) {
    h ^= /** @type {number} */ (ch.codePointAt(0));  // a character of a string always has a code point
    h = Math.imul(h, 0x01000193) >>> 0;
  }
  return h >>> 0;
}

/**
 * A function returning numbers in [0, 1), the same sequence for the same seed.
 * @param {unknown} seed
 * @returns {() => number}
 */
export function seededRandom(seed) {
  let state = (Number(seed) >>> 0) || 0x9e3779b9;
  return () => {
    state = (state + 0x6d2b79f5) >>> 0;
    let t = state;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * An integer in [0, n).
 * @param {() => number} random
 * @param {number} n
 */
export function randomInt(random, n) {
  return Math.floor(random() * n);
}

/**
 * A shuffled copy (Fisher-Yates).
 * @template T
 * @param {Iterable<T>} items
 * @param {() => number} random
 * @returns {T[]}
 */
export function shuffled(items, random) {
  const out = [...items];
  for (let i = out.length - 1; i > 0; i--) {
    const j = randomInt(random, i + 1);
    [out[i], out[j]] = [out[j], out[i]];
  }
  return out;
}
