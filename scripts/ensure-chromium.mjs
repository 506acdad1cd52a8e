// The browser tests drive Debian's Chromium (test tools cannot download browsers here). When it is missing,
// install it with apt-get if we are root; otherwise stop with one line saying what to install.
import { existsSync } from 'node:fs';
import { execSync } from 'node:child_process';

const path = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';
if (!existsSync(path)) {
  const root = typeof process.getuid === 'function' && process.getuid() === 0;
  if (!root) {
    console.error(`Chromium is missing at ${path}: install Debian's package (sudo apt-get install -y chromium fonts-liberation) or set CHROMIUM_PATH.`);
    process.exit(1);
  }
  console.log('Installing Debian\'s chromium for the browser tests…');
  execSync('apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends chromium fonts-liberation', { stdio: 'inherit' });
  if (!existsSync(path)) {
    console.error(`apt-get finished but ${path} is still missing.`);
    process.exit(1);
  }
}
