import { createReadStream, existsSync, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import { createGzip } from 'node:zlib';
import { extname, join, normalize, sep } from 'node:path';
import type { AddressInfo } from 'node:net';

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.wasm': 'application/wasm',
  '.json': 'application/json',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
  '.obj': 'text/plain',
  '.mtl': 'text/plain',
  '.woff2': 'font/woff2',
  '.ttf': 'font/ttf',
};

/**
 * Serves `dir` read-only on 127.0.0.1 at an ephemeral port under each of `mounts` (e.g. '/', '/course/anim/'); other
 * files under `extra` by path. `gzip`: compressed for a client that accepts it, as a web server would (the load benchmark's slow network).
 */
export async function startStaticServer(dir: string, mounts: string[], extra: Record<string, string> = {}, options: { gzip?: boolean } = {}): Promise<{ url: string; server: Server }> {
  const server = createServer((req, res) => {
    const path = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    if (extra[path] !== undefined) {
      res.writeHead(200, { 'content-type': TYPES[extname(path)] ?? 'text/html; charset=utf-8' });
      res.end(extra[path]);
      return;
    }
    const mount = mounts.filter((m) => path.startsWith(m)).sort((a, b) => b.length - a.length)[0];
    if (mount === undefined) return notFound(res);
    let file = normalize(join(dir, path.slice(mount.length)));
    if (!file.startsWith(normalize(dir) + sep) && file !== normalize(dir)) return notFound(res);
    if (existsSync(file) && statSync(file).isDirectory()) file = join(file, 'index.html');
    if (!existsSync(file)) return notFound(res);
    const headers = { 'content-type': TYPES[extname(file)] ?? 'application/octet-stream', 'cache-control': 'no-store' };
    if (options.gzip && /\bgzip\b/.test(String(req.headers['accept-encoding']))) {
      res.writeHead(200, { ...headers, 'content-encoding': 'gzip' });
      createReadStream(file).pipe(createGzip({ level: 9 })).pipe(res);
      return;
    }
    res.writeHead(200, headers);
    createReadStream(file).pipe(res);
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address() as AddressInfo;
  return { url: `http://127.0.0.1:${port}`, server };
}

function notFound(res: import('node:http').ServerResponse): void {
  res.writeHead(404, { 'content-type': 'text/plain' });
  res.end('not found');
}
