// Files come in by the picker or by dropping them anywhere on the page; both hand a FileList to onFiles.
/**
 * @param {{input: HTMLInputElement, dropHint: HTMLElement}} elements
 * @param {(files: File[]) => void} onFiles
 */
export function mountFileOpen({ input, dropHint }, onFiles) {
  input.addEventListener('change', () => {
    if (input.files?.length) onFiles([...input.files]);
    input.value = '';  // the same file can be opened again
  });
  let depth = 0;
  window.addEventListener('dragenter', (e) => {
    if (!e.dataTransfer?.types.includes('Files')) return;
    depth++;
    dropHint.hidden = false;
  });
  window.addEventListener('dragleave', () => {
    depth = Math.max(0, depth - 1);
    if (!depth) dropHint.hidden = true;
  });
  window.addEventListener('dragover', (e) => e.preventDefault());
  window.addEventListener('drop', (e) => {
    e.preventDefault();
    depth = 0;
    dropHint.hidden = true;
    if (e.dataTransfer?.files.length) onFiles([...e.dataTransfer.files]);
  });
}
