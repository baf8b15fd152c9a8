// Every response kept in the browser's IndexedDB the moment it is given, and each participant's session (its
// plan and progress) so that a reload or crash resumes where it stopped. Data stays until the study owner
// deletes it. Two object stores: trials (one row each, keyed by session and trial) and sessions.
const DB_NAME = 'keypose-study';
const DB_VERSION = 1;

/** @typedef {import('./study-types').TrialRow} TrialRow */

/**
 * @template T
 * @param {IDBRequest<T>} request
 * @returns {Promise<T>}
 */
const done = (request) => new Promise((resolve, reject) => {
  request.onsuccess = () => resolve(request.result);
  request.onerror = () => reject(request.error);
});

/**
 * @param {IDBTransaction} transaction
 * @returns {Promise<void>}
 */
const committed = (transaction) => new Promise((resolve, reject) => {
  transaction.oncomplete = () => resolve();
  transaction.onerror = () => reject(transaction.error);
  transaction.onabort = () => reject(transaction.error ?? new Error('the browser refused to store the data'));
});

function openDatabase() {
  const request = indexedDB.open(DB_NAME, DB_VERSION);
  request.onupgradeneeded = () => {
    const db = request.result;
    db.createObjectStore('trials', { keyPath: 'row_key' }).createIndex('study_id', 'study_id');
    db.createObjectStore('sessions', { keyPath: 'session_key' }).createIndex('study_id', 'study_id');
  };
  return done(request);
}

export async function openResponseStore() {
  const db = await openDatabase();
  /** @type {Set<Promise<void>>} */
  const pending = new Set();

  // Writes are tracked so that flush() can wait for all of them before the page goes away.
  /** @param {string} storeName @param {object} value */
  const write = (storeName, value) => {
    const transaction = db.transaction(storeName, 'readwrite', { durability: 'strict' });
    transaction.objectStore(storeName).put(value);
    const promise = committed(transaction).finally(() => pending.delete(promise));
    pending.add(promise);
    return promise;
  };
  /** @param {string} storeName @param {string} [studyId] @returns {Promise<any[]>} */
  const readAll = (storeName, studyId) => {
    const store = db.transaction(storeName, 'readonly').objectStore(storeName);
    return done(studyId === undefined ? store.getAll() : store.index('study_id').getAll(studyId));
  };

  return {
    /**
     * Stores one trial row (its session_key and trial_id make it unique: a repeat overwrites). Its key is also
     * its row_id, sent with it to the collection target, which keeps one row per id however often it is sent.
     * @param {TrialRow} row
     */
    saveTrial(row) {
      const key = `${row.session_key}/${row.trial_id ?? row.trial_index}`;
      return write('trials', { ...row, row_key: key, row_id: key });
    },
    /**
     * The study's rows that no collection target has acknowledged yet, oldest first.
     * @param {string} [studyId]
     * @returns {Promise<TrialRow[]>}
     */
    async undelivered(studyId) {
      return (await this.trials(studyId)).filter((r) => !r.delivered_at);
    },
    /**
     * Marks rows as acknowledged by the collection target (they are kept; only the mark is added).
     * @param {TrialRow[]} rows
     */
    markDelivered(rows, at = new Date().toISOString()) {
      const transaction = db.transaction('trials', 'readwrite', { durability: 'strict' });
      for (const row of rows) transaction.objectStore('trials').put({ ...row, delivered_at: at });
      const promise = committed(transaction).finally(() => pending.delete(promise));
      pending.add(promise);
      return promise;
    },
    /** @param {Record<string, any>} session */
    saveSession(session) {
      return write('sessions', { ...session, updated_at: new Date().toISOString() });
    },
    /**
     * Every stored trial of a study (or of all studies), in the order they were made.
     * @param {string} [studyId]
     * @returns {Promise<TrialRow[]>}
     */
    async trials(studyId) {
      const rows = await readAll('trials', studyId);
      return rows.sort((a, b) => (a.saved_at < b.saved_at ? -1 : a.saved_at > b.saved_at ? 1 : 0));
    },
    /** @param {string} [studyId] @returns {Promise<Record<string, any>[]>} */
    sessions(studyId) {
      return readAll('sessions', studyId);
    },
    /** @param {string} sessionKey @returns {Promise<Record<string, any>|undefined>} */
    async session(sessionKey) {
      return done(db.transaction('sessions', 'readonly').objectStore('sessions').get(sessionKey));
    },
    /** Waits until every write so far is on disk (rejects if one failed). */
    async flush() {
      await Promise.all([...pending]);
    },
    /**
     * Deletes a study's trials and sessions.
     * @param {string} studyId
     */
    async deleteStudy(studyId) {
      const transaction = db.transaction(['trials', 'sessions'], 'readwrite', { durability: 'strict' });
      for (const name of ['trials', 'sessions']) {
        const index = transaction.objectStore(name).index('study_id');
        const keys = await done(index.getAllKeys(studyId));
        for (const key of keys) transaction.objectStore(name).delete(key);
      }
      return committed(transaction);
    },
  };
}
