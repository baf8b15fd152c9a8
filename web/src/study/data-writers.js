// Writers for the exported trials: CSV (RFC 4180 quoting, CRLF line ends) and JSON Lines (one object a line).

/** @param {unknown} value */
function csvField(value) {
  if (value === null || value === undefined) return '';
  const text = typeof value === 'object' ? JSON.stringify(value) : String(value);
  // Quote anything that a CSV reader could split or trim; double the quotes inside.
  return /[",\r\n]|^\s|\s$/.test(text) ? `"${text.replaceAll('"', '""')}"` : text;
}

/**
 * @param {Record<string, unknown>[]} rows
 * @param {readonly string[]} columns the header, in order; keys of the rows not listed are appended (sorted) so nothing is lost
 */
export function toCsv(rows, columns) {
  /** @type {Set<string>} */
  const extra = new Set();
  for (const row of rows) for (const key of Object.keys(row)) if (!columns.includes(key)) extra.add(key);
  const header = [...columns, ...[...extra].sort()];
  const lines = [header.map(csvField).join(',')];
  for (const row of rows) lines.push(header.map((c) => csvField(row[c])).join(','));
  return `${lines.join('\r\n')}\r\n`;
}

/**
 * One JSON object per line, each line ending in \n (an empty string for no rows).
 * @param {unknown[]} rows
 */
export function toJsonLines(rows) {
  return rows.map((row) => `${JSON.stringify(row)}\n`).join('');
}
