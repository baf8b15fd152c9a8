/**
 * Saves a Blob as a file through a temporary link (no server involved).
 * @param {Blob} blob
 * @param {string} fileName
 */
export function download(blob, fileName) {
  const url = URL.createObjectURL(blob);
  const link = document.createElement('a');
  link.href = url;
  link.download = fileName;
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/**
 * A file name from a performer's name: letters, digits, dots, dashes and underscores only.
 * @param {unknown} name
 */
export function safeFileName(name) {
  return String(name).replace(/[^\w.-]+/g, '_').replace(/^_+|_+$/g, '') || 'take';
}

/** @param {string} text @param {string} fileName @param {string} [type] */
export function downloadText(text, fileName, type = 'text/plain') {
  download(new Blob([text], { type }), fileName);
}
