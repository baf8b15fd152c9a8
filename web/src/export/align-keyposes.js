// How the comparison sheet lines up two performers' keyposes, each take by its own beats: by bar and count (each
// keypose labelled with its beat's bar·count in its own grid, so a take whose beats came from its motion is
// counted by its motion, not by the other's music), or by time. Every row holds a keypose of one side or of both;
// a row is never empty. A side whose beats are not counted is aligned by time.

/** @typedef {{frame: number, beat: number}} Keypose */
/** @typedef {{keyposes: Keypose[], fps: number, countOf: (beat: number) => ({bar: number, count: number} | null)}} Side */
/** @typedef {{k: Keypose, index: number, time: number, bar?: number, count?: number}} Entry */
/** @typedef {{cells: [Entry | null, Entry | null], bar?: number, count?: number, time: number}} Row */

export const SheetAlignment = Object.freeze({ COUNT: 'count', TIME: 'time' });

/**
 * @param {Side} side
 * @returns {Entry[]}
 */
const entries = (side) => side.keyposes.map((k, i) => {
  const c = side.countOf(k.beat);
  return { k, index: i + 1, time: k.frame / side.fps, ...(c ? { bar: c.bar, count: c.count } : {}) };
});

/** @param {number[]} values */
const median = (values) => {
  if (!values.length) return Infinity;
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)];
};

/**
 * Half the smaller of the two sides' median gaps between keyposes: two keyposes nearer than this pair up.
 * @param {{time: number}[]} a
 * @param {{time: number}[]} b
 */
export function pairingTolerance(a, b) {
  const gap = (/** @type {{time: number}[]} */ list) => median(list.slice(1).map((e, i) => e.time - list[i].time));
  const tolerance = Math.min(gap(a), gap(b)) / 2;
  return Number.isFinite(tolerance) ? tolerance : 0.25;
}

/**
 * Two time-ordered lists merged: neighbours within `tolerance` seconds share a row.
 * @param {Entry[]} a
 * @param {Entry[]} b
 * @returns {Row[]}
 */
function byTime(a, b) {
  const tolerance = pairingTolerance(a, b);
  /** @type {Row[]} */
  const rows = [];
  let i = 0;
  let j = 0;
  while (i < a.length || j < b.length) {
    const ea = a[i];
    const eb = b[j];
    if (ea && eb && Math.abs(ea.time - eb.time) <= tolerance) {
      rows.push({ cells: [ea, eb], time: Math.min(ea.time, eb.time) });
      i++;
      j++;
    } else if (ea && (!eb || ea.time < eb.time)) {
      rows.push({ cells: [ea, null], time: ea.time });
      i++;
    } else {
      rows.push({ cells: [null, eb], time: eb.time });
      j++;
    }
  }
  return rows;
}

/**
 * Rows keyed by (bar, count), in the order of the bars; two keyposes of one side on one count get two rows.
 * @param {Entry[]} a every entry counted (bar and count set)
 * @param {Entry[]} b
 * @returns {Row[]}
 */
function byCount(a, b) {
  const key = (/** @type {Entry} */ e) => /** @type {number} */ (e.bar) * 1000 + /** @type {number} */ (e.count);
  /** @type {Map<number, [Entry[], Entry[]]>} */
  const groups = new Map();
  for (const [side, list] of /** @type {[0 | 1, Entry[]][]} */ ([[0, a], [1, b]])) {
    for (const e of list) {
      const k = key(e);
      if (!groups.has(k)) groups.set(k, [[], []]);
      /** @type {[Entry[], Entry[]]} */ (groups.get(k))[side].push(e);
    }
  }
  /** @type {Row[]} */
  const rows = [];
  for (const k of [...groups.keys()].sort((x, y) => x - y)) {
    const [left, right] = /** @type {[Entry[], Entry[]]} */ (groups.get(k));
    for (let n = 0; n < Math.max(left.length, right.length); n++) {
      const cells = /** @type {[Entry | null, Entry | null]} */ ([left[n] ?? null, right[n] ?? null]);
      const first = /** @type {Entry} a row holds at least one keypose */ (cells[0] ?? cells[1]);
      const present = /** @type {Entry[]} */ (cells.filter(Boolean));
      rows.push({ cells, bar: first.bar, count: first.count, time: Math.min(...present.map((e) => e.time)) });
    }
  }
  return rows;
}

/**
 * The rows of a two-performer sheet, and the alignment used ('count' falls back to 'time' when a side's beats
 * are not counted).
 * @param {[Side, Side]} sides
 * @param {string} align SheetAlignment
 * @returns {{rows: Row[], align: string}}
 */
export function alignKeyposes(sides, align = SheetAlignment.COUNT) {
  const [a, b] = sides.map(entries);
  const counted = [...a, ...b].every((e) => e.bar !== undefined);
  if (align === SheetAlignment.COUNT && counted) return { rows: byCount(a, b), align: SheetAlignment.COUNT };
  return { rows: byTime(a, b), align: SheetAlignment.TIME };
}
