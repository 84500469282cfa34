// One-off: renders public/favicon.svg into the PNG icons of the web app manifest (run by hand, commit the PNGs; the build never runs it).
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { chromium } from '@playwright/test';

const svg = readFileSync('public/favicon.svg', 'utf8');
const svgUrl = `data:image/svg+xml;base64,${Buffer.from(svg).toString('base64')}`;
// "any" icons keep the favicon's rounded corners; maskable and Apple icons are full-bleed squares in the header navy,
// with the drawing scaled to 80 % so it stays inside the 40 %-radius safe circle that launchers may crop to.
const icons = [
  { file: 'public/icons/icon-192.png', size: 192, fullBleed: false },
  { file: 'public/icons/icon-512.png', size: 512, fullBleed: false },
  { file: 'public/icons/maskable-512.png', size: 512, fullBleed: true },
  { file: 'public/icons/apple-touch-icon-180.png', size: 180, fullBleed: true },
];

// Same Chromium choice as e2e/support/browser.ts (a .ts file, which plain Node 20 cannot import).
const executablePath = process.env.CHROMIUM_PATH ?? (existsSync('/usr/bin/chromium') ? '/usr/bin/chromium' : undefined);
const browser = await chromium.launch({ ...(executablePath ? { executablePath } : {}), args: ['--no-sandbox', '--disable-gpu'] });
try {
  const page = await browser.newPage({ deviceScaleFactor: 1 });
  for (const { file, size, fullBleed } of icons) {
    await page.setViewportSize({ width: size, height: size });
    const inner = fullBleed ? Math.round(size * 0.8) : size;
    await page.setContent(
      `<body style="margin:0;width:${size}px;height:${size}px;display:grid;place-items:center;background:${fullBleed ? '#14213d' : 'transparent'}">` +
        `<img src="${svgUrl}" width="${inner}" height="${inner}" style="display:block"></body>`,
    );
    await page.locator('img').evaluate((img) => img.decode());
    writeFileSync(file, await page.screenshot({ omitBackground: !fullBleed, clip: { x: 0, y: 0, width: size, height: size } }));
    console.log(`${file}: ${size}×${size}`);
  }
} finally {
  await browser.close();
}
