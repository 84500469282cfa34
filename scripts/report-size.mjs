// Prints the gzip size of the first load (index.html with its inlined entry, plus any JS/CSS it still links) and of every other script in dist/.
import { existsSync, readFileSync, readdirSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { join } from 'node:path';

const dist = process.argv[2] ?? 'dist';
const html = readFileSync(join(dist, 'index.html'), 'utf8');
const linked = new Set([...html.matchAll(/(?:src|href)="\.?\/?(assets\/[^"]+\.(?:js|css))"/g)].map((m) => m[1]));
const gz = (file) => gzipSync(readFileSync(join(dist, file)), { level: 9 }).length;
const kb = (n) => `${(n / 1024).toFixed(1)} KB`;
let first = gzipSync(html, { level: 9 }).length;
const later = [];
const listed = (dir) => (existsSync(join(dist, dir)) ? readdirSync(join(dist, dir)).map((n) => `${dir}/${n}`) : []);
const assets = [...listed('assets'), ...listed('lazy')];
for (const file of [...assets, 'sw.js']) {
  if (!/\.(js|css)$/.test(file) || !existsSync(join(dist, file))) continue;
  if (linked.has(file)) first += gz(file);
  else later.push([file, gz(file)]);
}
console.log(`first load (index.html with inlined JS + CSS, gzip): ${kb(first)} (a page in Spanish also loads lazy/spanish-*.js)`);
for (const [file, size] of later) console.log(`  loaded later: ${file} ${kb(size)} gzip`);
