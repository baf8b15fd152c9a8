import assert from 'node:assert/strict';
import { test } from 'node:test';
import './support/aliases.mjs';

const { postTarget, jatosTarget, dataPipeTarget } = await import('../../web/src/study/collection-target.js');
const { collectionOf, parseStudyConfig } = await import('../../web/src/study/study-config.js');

const rows = [{ row_id: 'st/p/s/t1-0-k3', rt: 812 }, { row_id: 'st/p/s/t2-1-k3', rt: 640 }];

test('the POST target sends JSON Lines and fails on a non-2xx answer, so the rows stay unacknowledged', async () => {
  const calls = [];
  const ok = postTarget('https://x.example/collect', async (url, init) => {
    calls.push({ url, init });
    return { ok: true, status: 204 };
  });
  await ok.send(rows);
  assert.equal(calls[0].init.headers['Content-Type'], 'application/x-ndjson');
  assert.deepEqual(calls[0].init.body.trim().split('\n').map((l) => JSON.parse(l)), rows);
  assert.equal(calls[0].init.credentials, 'omit');
  const failing = postTarget('https://x.example/collect', async () => ({ ok: false, status: 500, statusText: 'Internal Server Error' }));
  await assert.rejects(failing.send(rows), /answered 500 Internal Server Error/);
});

test('the JATOS target appends the rows as JSON Lines and fails when jatos.appendResultData fails', async () => {
  const appended = [];
  await jatosTarget({ appendResultData: async (text) => appended.push(text) }).send(rows);
  assert.deepEqual(appended[0].trim().split('\n').map((l) => JSON.parse(l)), rows);
  await assert.rejects(jatosTarget({ appendResultData: () => Promise.reject(new Error('JATOS answered 503')) }).send(rows), /503/);
});

test('the DataPipe target writes one file per row_id; a network error (which the plugin returns, not throws) fails, an existing file counts as saved', async () => {
  const files = [];
  await dataPipeTarget('abc123XYZ', async (id, name, data) => {
    files.push([id, name, JSON.parse(data).rt]);
    return { message: 'Success' };
  }).send(rows);
  assert.deepEqual(files, [['abc123XYZ', 'st_p_s_t1-0-k3.json', 812], ['abc123XYZ', 'st_p_s_t2-1-k3.json', 640]]);
  await assert.rejects(dataPipeTarget('abc123XYZ', async () => new TypeError('Failed to fetch')).send(rows), /could not be reached \(Failed to fetch\)/);
  await assert.rejects(dataPipeTarget('abc123XYZ', async () => ({ error: 'EXPERIMENT_NOT_FOUND' })).send(rows), /EXPERIMENT_NOT_FOUND/);
  // DataPipe's codes for "that file is there already" (renamed in 2026), and its 202 "queued" reply.
  await dataPipeTarget('abc123XYZ', async () => ({ error: 'OSF_FILE_EXISTS' })).send(rows);
  await dataPipeTarget('abc123XYZ', async () => ({ error: 'FILE_EXISTS' })).send(rows);
  await dataPipeTarget('abc123XYZ', async () => ({ error: null, message: 'Data received. OSF upload will be retried automatically.' })).send(rows);
  await assert.rejects(dataPipeTarget('abc123XYZ', async () => ({ error: 'FILE_ALREADY_EXISTS_NOT_A_CODE' })).send(rows));
});

test('the older postEndpoint is a "post" collection, and naming both a postEndpoint and another target is an error', () => {
  const legacy = parseStudyConfig({ schemaVersion: 1, id: 'x', postEndpoint: 'https://x.example/c' });
  assert.deepEqual(collectionOf(legacy.config), { target: 'post', endpoint: 'https://x.example/c', experimentId: '' });
  const both = parseStudyConfig({ schemaVersion: 1, id: 'x', postEndpoint: 'https://x.example/c', collection: { target: 'jatos' } });
  assert.deepEqual(both.errors.map((e) => e.message), ['postEndpoint is set, but collection.target is "jatos": use one of them']);
  assert.deepEqual(collectionOf(parseStudyConfig({ schemaVersion: 1, id: 'x' }).config), { target: 'browser', endpoint: '', experimentId: '' });
});
