// The takes (and music) the owner chose for the exhibit instead of the built-in demo, kept as the files
// themselves in this browser's IndexedDB, so every reload opens them again, offline, through the studio's loader.
const DB_NAME = 'keypose-exhibit';
const STORE = 'files';
const KEY = 'owner-takes';

/**
 * @template T
 * @param {IDBRequest<T>} request
 * @returns {Promise<T>}
 */
const done = (request) => new Promise((resolve, reject) => {
  request.onsuccess = () => resolve(request.result);
  request.onerror = () => reject(request.error);
});

function openDatabase() {
  const request = indexedDB.open(DB_NAME, 1);
  request.onupgradeneeded = () => request.result.createObjectStore(STORE);
  return done(request);
}

/**
 * @param {IDBTransactionMode} mode
 * @param {(store: IDBObjectStore) => IDBRequest<any>} action
 */
async function transact(mode, action) {
  const db = await openDatabase();
  try {
    const transaction = db.transaction(STORE, mode);
    const result = await done(action(transaction.objectStore(STORE)));
    await new Promise((resolve, reject) => {
      transaction.oncomplete = resolve;
      transaction.onerror = () => reject(transaction.error);
      transaction.onabort = () => reject(transaction.error ?? new Error('the browser refused to store the files'));
    });
    return result;
  } finally {
    db.close();
  }
}

/**
 * The owner's files (File objects), or an empty list for the demo.
 * @returns {Promise<File[]>}
 */
export async function loadOwnerTakes() {
  return (await transact('readonly', (store) => store.get(KEY))) ?? [];
}

/**
 * Keeps `files` as the exhibit's takes; an empty list goes back to the demo.
 * @param {ArrayLike<File> & Iterable<File>} files
 */
export function saveOwnerTakes(files) {
  return transact('readwrite', (store) => (files.length ? store.put([...files], KEY) : store.delete(KEY)));
}
