// Prints the gzip size of the first load (the JS and CSS index.html pulls in) and of every lazily loaded chunk in dist/.
import { readFileSync, readdirSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { join } from 'node:path';

const dist = process.argv[2] ?? 'dist';
const html = readFileSync(join(dist, 'index.html'), 'utf8');
const firstLoad = new Set([...html.matchAll(/(?:src|href)="\.?\/?(assets\/[^"]+\.(?:js|css))"/g)].map((m) => m[1]));
const gz = (file) => gzipSync(readFileSync(join(dist, file)), { level: 9 }).length;
const kb = (n) => `${(n / 1024).toFixed(1)} KB`;
let first = 0;
const lazy = [];
for (const name of readdirSync(join(dist, 'assets'))) {
  if (!/\.(js|css)$/.test(name)) continue;
  const file = `assets/${name}`;
  const size = gz(file);
  if (firstLoad.has(file)) first += size;
  else lazy.push([file, size]);
}
first += gzipSync(html, { level: 9 }).length;
console.log(`first load (index.html + JS + CSS, gzip): ${kb(first)}`);
for (const [file, size] of lazy) console.log(`  lazy ${file}: ${kb(size)} gzip`);
