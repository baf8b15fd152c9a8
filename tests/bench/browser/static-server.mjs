// A tiny static file server for the browser benchmark: a few named roots, GET only, 127.0.0.1 only.
// Each mount maps a URL prefix to a folder; paths that leave their folder are refused.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';

const TYPES = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.wasm': 'application/wasm',
  '.wav': 'audio/wav',
  '.flac': 'audio/flac',
  '.mp3': 'audio/mpeg',
  '.json': 'application/json',
};

/**
 * Starts serving `mounts` ({'/prefix/': '/abs/folder'}) on 127.0.0.1:port.
 * @returns {Promise<http.Server>} the listening server (close it when done)
 */
export function startStaticServer(mounts, port) {
  const server = http.createServer((request, response) => {
    const url = new URL(request.url, 'http://127.0.0.1');
    const prefix = Object.keys(mounts).find((p) => url.pathname.startsWith(p));
    if (request.method !== 'GET' || !prefix) {
      response.writeHead(404).end('not found');
      return;
    }
    const root = path.resolve(mounts[prefix]);
    const file = path.resolve(root, decodeURIComponent(url.pathname.slice(prefix.length)));
    if (!file.startsWith(root + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      response.writeHead(404).end('not found');
      return;
    }
    response.writeHead(200, {
      'Content-Type': TYPES[path.extname(file)] ?? 'application/octet-stream',
      'Cache-Control': 'no-store',
    });
    fs.createReadStream(file).pipe(response);
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(port, '127.0.0.1', () => resolve(server));
  });
}
