// A real local server for the study's e2e tests, started by the test itself on 127.0.0.1 only: serves a
// folder (the built app or an unpacked study folder), a collection endpoint that can be told to fail (HTTP 500)
// or to hang (no answer), and stand-ins for the endpoints of JATOS (jatos.js is served by the JATOS server;
// here a stand-in jatos.js implements the same calls over HTTP to this server) and DataPipe. Requests are
// bounded: bodies over 4 MB are refused, hung answers are ended when the server closes.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';

const TYPES = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.mjs': 'text/javascript', '.css': 'text/css', '.json': 'application/json',
  '.wasm': 'application/wasm', '.mp3': 'audio/mpeg', '.svg': 'image/svg+xml', '.png': 'image/png',
};
const MAX_BODY = 4 * 1024 * 1024;
const standInJatos = fs.readFileSync(new URL('./study-jatos-standin.js', import.meta.url), 'utf8');

function readBody(request) {
  return new Promise((resolve, reject) => {
    const chunks = [];
    let size = 0;
    request.on('data', (c) => {
      size += c.length;
      if (size > MAX_BODY) {
        reject(new Error('too large'));
        request.destroy();
      } else chunks.push(c);
    });
    request.on('end', () => resolve(Buffer.concat(chunks).toString('utf8')));
    request.on('error', reject);
  });
}

/**
 * @param {{root: string, port: number, headers?: object, mount?: string}} options mount: the URL prefix the
 *   folder is served under (e.g. JATOS's /publix/1/)
 */
export async function startStudyServer({ root, port, headers = {}, mount = '/' }) {
  const state = {
    mode: 'ok',                  // 'ok' | 500 | 'hang': how the collection endpoints answer now
    rows: new Map(),             // row_id → row, each kept once
    received: 0,                 // rows received in acknowledged requests (duplicates included)
    requests: { ok: 0, 500: 0, hang: 0 },
    lastNewRowAt: 0,             // when the last row not seen before was acknowledged
    jatosSession: null, jatosEnded: null, pipeFiles: new Map(), completions: [],
  };
  const hung = new Set();

  const keep = (rows) => {
    for (const row of rows) {
      state.received += 1;
      if (!state.rows.has(row.row_id)) {
        state.rows.set(row.row_id, row);
        state.lastNewRowAt = Date.now();
      }
    }
  };
  // Answers as the mode says; only an acknowledged request's rows are kept (one per row_id).
  const collect = (response, rows) => {
    const mode = state.mode;
    state.requests[mode] += 1;
    if (mode === 'hang') {
      hung.add(response);
      response.on('close', () => hung.delete(response));
      return;
    }
    if (mode === 500) {
      response.writeHead(500, { 'Content-Type': 'text/plain' }).end('failing on purpose');
      return;
    }
    keep(rows);
    response.writeHead(204).end();
  };
  const jsonLines = (text) => text.split('\n').filter((l) => l.trim()).map((l) => JSON.parse(l));

  const server = http.createServer(async (request, response) => {
    const url = new URL(request.url, `http://127.0.0.1:${port}`);
    try {
      if (request.method === 'POST' && url.pathname === '/collect') return collect(response, jsonLines(await readBody(request)));
      if (url.pathname === '/jatos-standin/result' && request.method === 'POST') return collect(response, jsonLines(await readBody(request)));
      if (url.pathname === '/jatos-standin/session') {
        if (request.method === 'PUT') state.jatosSession = JSON.parse(await readBody(request));
        return response.writeHead(200, { 'Content-Type': 'application/json' }).end(JSON.stringify(state.jatosSession ?? {}));
      }
      if (url.pathname === '/jatos-standin/end' && request.method === 'POST') {
        state.jatosEnded = { at: Date.now(), ...JSON.parse(await readBody(request)) };
        return response.writeHead(204).end();
      }
      if (url.pathname === '/pipe/api/data/' && request.method === 'POST') {
        const { experimentID, filename, data } = JSON.parse(await readBody(request));
        if (state.mode !== 'ok') return collect(response, []);
        state.requests.ok += 1;
        if (state.pipeFiles.has(filename)) return response.writeHead(400, { 'Content-Type': 'application/json' }).end(JSON.stringify({ error: 'OSF_FILE_EXISTS', message: 'The OSF file already exists. File names must be unique.' }));
        state.pipeFiles.set(filename, { experimentID, data });
        keep([JSON.parse(data)]);
        return response.writeHead(201, { 'Content-Type': 'application/json' }).end(JSON.stringify({ message: 'Success' }));
      }
      if (url.pathname.startsWith('/complete')) {
        state.completions.push({ at: Date.now(), url: url.href });
        return response.writeHead(200, { 'Content-Type': 'text/plain' }).end('completed');
      }
      if (request.method !== 'GET' || !url.pathname.startsWith(mount)) return response.writeHead(404).end();
      const relative = decodeURIComponent(url.pathname.slice(mount.length)) || 'index.html';
      if (relative.endsWith('jatos.js')) return response.writeHead(200, { 'Content-Type': 'text/javascript' }).end(standInJatos);
      const file = path.resolve(root, relative);
      if (!file.startsWith(path.resolve(root) + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) return response.writeHead(404).end();
      response.writeHead(200, { 'Content-Type': TYPES[path.extname(file)] ?? 'application/octet-stream', 'Cache-Control': 'no-store', ...headers });
      fs.createReadStream(file).pipe(response);
    } catch (error) {
      if (!response.headersSent) response.writeHead(400, { 'Content-Type': 'text/plain' }).end(String(error.message));
    }
  });
  server.requestTimeout = 30_000;
  server.headersTimeout = 10_000;
  await new Promise((resolve) => server.listen(port, '127.0.0.1', resolve));
  return {
    origin: `http://127.0.0.1:${port}`,
    state,
    setMode(mode) { state.mode = mode; },
    async close() {
      for (const r of hung) r.destroy();
      server.closeAllConnections();
      await new Promise((resolve) => server.close(resolve));
    },
  };
}
