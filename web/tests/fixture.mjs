// What the browser tests stand on: the graspkit CLI (GRASPKIT_BIN), a database made with
// it, `graspkit view` servers on free loopback ports, Debian's Chromium driven by
// playwright-core, and a screenshot comparison with a pixel tolerance.

import { execFileSync, spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';

const here = path.dirname(fileURLToPath(import.meta.url));
export const root = path.resolve(here, '../..');
export const bin = process.env.GRASPKIT_BIN || path.join(root, 'target/debug/graspkit');
export const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';
// Screenshots are written here (docs/viewer.md shows them) and compared with `reference/`.
export const shots = process.env.GRASPKIT_SHOTS || path.join(os.tmpdir(), 'graspkit-viewer-shots');

export function graspkit(args, cwd) {
  return execFileSync(bin, args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
}

export function json(args, cwd) {
  return JSON.parse(graspkit([...args, '--json'], cwd));
}

// A folder with a bottle (1000 grasps of the antipodal planner, seed 1) and a box (a few
// grasps lift-tested by `plan --validate`) in grasps.db, and a recorded lift test.
export function makeData() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'graspkit-viewer-'));
  graspkit(['mesh', 'make', 'bottle', '-o', 'bottle.stl'], dir);
  graspkit(['mesh', 'make', 'box', '--size', '0.05,0.05,0.12', '-o', 'box.stl'], dir);
  graspkit(['plan', '--object', 'bottle.stl', '--gripper', 'robotiq-2f85', '--grasps', '1000', '--seed', '1', '--db', 'grasps.db'], dir);
  graspkit(['plan', '--object', 'box.stl', '--gripper', 'robotiq-2f85', '--grasps', '4', '--seed', '1', '--validate', '--db', 'grasps.db'], dir);
  graspkit(['db', 'export', '--db', 'grasps.db', '--object', 'box', '-o', 'box.grasps.json'], dir);
  const first = JSON.parse(fs.readFileSync(path.join(dir, 'box.grasps.json'), 'utf8')).grasps[0].id;
  graspkit(['simulate', 'lift', '--object', 'box.stl', '--gripper', 'robotiq-2f85', '--grasps', 'box.grasps.json', '--record', 'lift.json', '--record-id', String(first)], dir);
  return dir;
}

// Starts `graspkit view ARGS --listen 127.0.0.1:0` in `dir`; resolves to its base URL.
export function startViewer(args, dir) {
  const child = spawn(bin, ['view', ...args, '--listen', '127.0.0.1:0'], { cwd: dir, stdio: ['ignore', 'ignore', 'pipe'] });
  return new Promise((resolve, reject) => {
    let err = '';
    child.stderr.on('data', (d) => {
      err += d;
      const m = err.match(/listening on (http:\/\/[^\s]+)/);
      if (m) resolve({ url: m[1], stop: () => child.kill('SIGTERM') });
    });
    child.on('exit', (code) => reject(new Error(`graspkit view exited (${code}): ${err}`)));
  });
}

export async function launch() {
  return chromium.launch({
    executablePath: chromiumPath,
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking', '--disable-component-update', '--disable-sync'],
  });
}

export async function openPage(browser, url) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 720 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  try {
    await page.waitForFunction(() => window.graspkitViewer && window.graspkitViewer.stats.firstPaintMs !== null, null, { timeout: 15000 });
  } catch (e) {
    // Say what the page shows: a timeout alone does not tell a slow machine from an error.
    const shown = await page.evaluate(() => `status '${document.getElementById('status')?.textContent}', error '${document.getElementById('error')?.textContent}'`);
    throw new Error(`${url}: the page did not draw its grasps (${shown}; script errors: ${errors.join('; ') || 'none'}): ${e.message}`);
  }
  await idle(page);
  return { page, errors };
}

// Waits until every request and queued key press of the page is done, and a frame drawn.
export async function idle(page, timeout = 15000) {
  await page.waitForFunction(() => window.graspkitViewer.idle() && !window.graspkitViewer.view.needsRender, null, { timeout });
}

// The fraction of pixels of `actual` (PNG bytes) differing from the reference file by
// more than `threshold` in a channel; 1 when the sizes differ. Without a reference (or
// with GRASPKIT_BLESS=1) the reference is written and 0 returned.
export function pixelDifference(actual, referenceFile, threshold = 40) {
  if (process.env.GRASPKIT_BLESS === '1' || !fs.existsSync(referenceFile)) {
    fs.mkdirSync(path.dirname(referenceFile), { recursive: true });
    fs.writeFileSync(referenceFile, actual);
    return 0;
  }
  const a = PNG.sync.read(actual);
  const b = PNG.sync.read(fs.readFileSync(referenceFile));
  if (a.width !== b.width || a.height !== b.height) return 1;
  let differ = 0;
  for (let i = 0; i < a.data.length; i += 4) {
    for (let c = 0; c < 3; c++) {
      if (Math.abs(a.data[i + c] - b.data[i + c]) > threshold) {
        differ += 1;
        break;
      }
    }
  }
  return differ / (a.width * a.height);
}

export function saveShot(name, png) {
  fs.mkdirSync(shots, { recursive: true });
  fs.writeFileSync(path.join(shots, name), png);
}
