// Screenshot a page for a look: node scripts/shot.mjs <url-or-dist-page> <out.png> [width] [height] [waitMs]
import { chromium } from '@playwright/test';
import { pathToFileURL } from 'node:url';
import { resolve } from 'node:path';

const [target, out, w = '1400', hgt = '900', wait = '800'] = process.argv.slice(2);
const url = /^[a-z]+:/.test(target) ? target : pathToFileURL(resolve('dist', target.split('?')[0])).href + (target.includes('?') ? '?' + target.split('?')[1] : '');
const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'] });
const page = await browser.newPage({ viewport: { width: Number(w), height: Number(hgt) } });
const logs = [];
page.on('console', (m) => logs.push(`${m.type()}: ${m.text()}`));
page.on('pageerror', (e) => logs.push(`pageerror: ${e.message}`));
await page.goto(url);
await page.waitForTimeout(Number(wait));
await page.screenshot({ path: out, fullPage: true });
console.log(logs.join('\n') || 'no console messages');
await browser.close();
