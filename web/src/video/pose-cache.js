// Results of pose estimation kept in the browser (IndexedDB) per video file and settings, so that opening the same
// video again (after a reload too) does not estimate again. A cache that cannot be opened is simply not used.
const DB = 'keypose-video-poses';
const STORE = 'runs';

/** The key of one run: the file (name, size, modification time) and what was asked of it (with which estimator
 * and model: runs of the WebGL and the CPU path differ a little, and a comparison must not read the other's). */
/**
 * @param {File} file
 * @param {{rate: number, maxSeconds: number, pick?: import('./video-types').FramePoint | null, estimator: string,
 *   model: string | null}} settings
 */
export function cacheKey(file, { rate, maxSeconds, pick, estimator, model }) {
  const who = pick ? `@${pick.x.toFixed(3)},${pick.y.toFixed(3)}` : '';
  return `${file.name}|${file.size}|${file.lastModified}|${rate}fps|${Number.isFinite(maxSeconds) ? maxSeconds : 'all'}s${who}|${estimator}-${model}`;
}

/** @returns {Promise<IDBDatabase>} */
function open() {
  return new Promise((resolve, reject) => {
    const request = indexedDB.open(DB, 1);
    request.onupgradeneeded = () => request.result.createObjectStore(STORE);
    request.onsuccess = () => resolve(request.result);
    request.onerror = () => reject(request.error);
  });
}

/**
 * @param {IDBTransactionMode} mode
 * @param {(store: IDBObjectStore) => IDBRequest} action
 * @returns {Promise<unknown>}
 */
async function withStore(mode, action) {
  const db = await open();
  try {
    return await new Promise((resolve, reject) => {
      const request = action(db.transaction(STORE, mode).objectStore(STORE));
      request.onsuccess = () => resolve(request.result);
      request.onerror = () => reject(request.error);
    });
  } finally {
    db.close();
  }
}

/** @param {string} key */
export async function cachedRun(key) {
  try {
    return (await withStore('readonly', (s) => s.get(key))) ?? null;
  } catch {
    return null;
  }
}

/**
 * @param {string} key
 * @param {unknown} run
 */
export async function keepRun(key, run) {
  try {
    await withStore('readwrite', (s) => s.put(run, key));
  } catch { /* private mode or full: the run is just not kept */ }
}
