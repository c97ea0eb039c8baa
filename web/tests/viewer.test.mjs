// The viewer in a real browser (Debian's Chromium, headless, software WebGL): the grasp
// count shown is the database's, a click on an arrow shows that grasp's epsilon, reviews by
// button and by keyboard land in the database (checked with the CLI, not the viewer's
// API), compare mode, the replay, the token, screenshots against stored references, and
// the frame rate and first paint with 1000 grasps (printed and written to
// $GRASPKIT_SHOTS/figures.json, not asserted: timings are not test conditions).

import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { graspkit, idle, json, launch, makeData, openPage, pixelDifference, saveShot, shots, startViewer } from './fixture.mjs';

const reference = path.join(path.dirname(new URL(import.meta.url).pathname), 'reference');
// A screenshot may differ from its reference in this fraction of pixels (anti-aliasing
// and rasterisation differences between Chromium builds), by more than 40 of 255 in a
// channel.
const TOLERANCE = 0.01;

let dir;
let viewer;
let browser;
let page;
let errors;
const figures = {};

function counts(object) {
  return json(['db', 'list', '--db', 'grasps.db'], dir)
    .find((o) => o.name === object)
    .grippers.reduce((a, g) => ({ grasps: a.grasps + g.grasps, accepted: a.accepted + g.accepted, rejected: a.rejected + g.rejected }), { grasps: 0, accepted: 0, rejected: 0 });
}

// Ids of the object's grasps not rejected, as `db export` writes them.
function notRejected(object) {
  graspkit(['db', 'export', '--db', 'grasps.db', '--object', object, '-o', 'export.json'], dir);
  return new Set(JSON.parse(fs.readFileSync(path.join(dir, 'export.json'), 'utf8')).grasps.map((g) => g.id));
}

async function canvasShot(name) {
  await idle(page);
  const png = await page.locator('#view').screenshot();
  saveShot(name, png);
  return png;
}

before(async () => {
  dir = makeData();
  viewer = await startViewer(['--db', 'grasps.db', '--replay', 'lift.json'], dir);
  browser = await launch();
  const t0 = Date.now();
  ({ page, errors } = await openPage(browser, `${viewer.url}/`));
  // The frame-rate label changes from run to run: kept out of the screenshots.
  await page.addStyleTag({ content: '#fps { visibility: hidden; }' });
  figures.first_paint_ms = await page.evaluate(() => window.graspkitViewer.stats.firstPaintMs);
  figures.marks_ms = await page.evaluate(() => Object.fromEntries(performance.getEntriesByType('mark').map((m) => [m.name, Math.round(m.startTime)])));
  figures.load_wall_ms = Date.now() - t0;
});

after(async () => {
  fs.mkdirSync(shots, { recursive: true });
  fs.writeFileSync(path.join(shots, 'figures.json'), `${JSON.stringify(figures, null, 2)}\n`);
  console.log('viewer figures:', JSON.stringify(figures));
  await browser?.close();
  viewer?.stop();
});

test('the page shows every grasp of the database', async () => {
  const n = counts('bottle').grasps;
  assert.equal(n, 1000);
  assert.equal(await page.textContent('#grasp-count'), `${n} of ${n}`);
  assert.equal(await page.locator('#grasp-list li').count(), n);
  assert.match(await page.textContent('#status'), /bottle: 1000 grasps, 0 accepted, 0 rejected/);
  const shot = await canvasShot('overview.png');
  const d = pixelDifference(shot, path.join(reference, 'overview.png'));
  assert.ok(d <= TOLERANCE, `overview differs from its reference in ${(d * 100).toFixed(2)} % of pixels`);
});

test('a click on a grasp arrow shows that grasp with its stored epsilon', async () => {
  // A point on an arrow that no other arrow covers, found with the page's own picking.
  const target = await page.evaluate(() => {
    const v = window.graspkitViewer.view;
    const rect = v.canvas.getBoundingClientRect();
    const a = v.arrows.geometry.attributes.position;
    for (let i = 0; i < v.grasps.length; i++) {
      const tail = [a.getX(2 * i), a.getY(2 * i), a.getZ(2 * i)];
      const tip = [a.getX(2 * i + 1), a.getY(2 * i + 1), a.getZ(2 * i + 1)];
      const mid = tail.map((t, k) => 0.4 * t + 0.6 * tip[k]);
      const q = new v.camera.position.constructor(...mid).project(v.camera);
      // Mouse events carry whole pixels.
      const x = Math.round(rect.left + ((q.x + 1) / 2) * rect.width);
      const y = Math.round(rect.top + ((1 - q.y) / 2) * rect.height);
      if (x > rect.left && x < rect.right && y > rect.top && y < rect.bottom && v.pick(x, y)?.id === v.grasps[i].id) {
        return { x, y, id: v.grasps[i].id };
      }
    }
    return null;
  });
  assert.ok(target, 'some arrow can be clicked');
  await page.mouse.click(target.x, target.y);
  await idle(page);
  assert.equal(Number(await page.textContent('#detail-id')), target.id);
  graspkit(['db', 'export', '--db', 'grasps.db', '--object', 'bottle', '-o', 'export.json'], dir);
  const stored = JSON.parse(fs.readFileSync(path.join(dir, 'export.json'), 'utf8')).grasps.find((g) => g.id === target.id);
  assert.equal(await page.textContent('#detail-epsilon'), stored.quality.epsilon.toFixed(6));
  assert.equal(await page.locator('#grasp-list li.current').getAttribute('data-id'), String(target.id));
});

test('1000 grasps: frame rate while the camera turns, a grasp shown', async () => {
  await page.click('#grasp-list li:first-child');
  await idle(page);
  figures.fps_1000_grasps = [];
  for (let k = 0; k < 3; k++) {
    figures.fps_1000_grasps.push(Number((await page.evaluate(() => window.graspkitViewer.measureFps(3))).toFixed(1)));
  }
  figures.triangles = await page.evaluate(() => window.graspkitViewer.view.renderer.info.render.triangles);
  assert.ok(figures.fps_1000_grasps.every((f) => f > 0), 'frames were drawn');
});

test('reject by button writes the database, undo restores it', async () => {
  await page.click('#grasp-list li:first-child');
  await idle(page);
  const id = Number(await page.textContent('#detail-id'));
  saveShot('page.png', await page.screenshot());
  const selectedShot = await canvasShot('selected.png');
  const d = pixelDifference(selectedShot, path.join(reference, 'selected.png'));
  assert.ok(d <= TOLERANCE, `selected grasp differs from its reference in ${(d * 100).toFixed(2)} % of pixels`);
  await page.fill('#reason', 'fingers hit the neck');
  await page.click('#reject');
  await idle(page);
  assert.equal(counts('bottle').rejected, 1);
  // The reason went with the review: shown when the grasp is shown again.
  await page.click(`#grasp-list li[data-id="${id}"]`);
  await idle(page);
  assert.equal(await page.textContent('#detail-reason'), 'fingers hit the neck');
  await page.fill('#reason', '');
  assert.ok(!notRejected('bottle').has(id), 'the rejected grasp is no longer exported');
  assert.match(await page.locator(`#grasp-list li[data-id="${id}"]`).textContent(), /rejected/);
  await page.click('#undo');
  await idle(page);
  assert.equal(counts('bottle').rejected, 0);
  assert.ok(notRejected('bottle').has(id));
});

test('a review of 50 grasps by keyboard alone lands in the database', async () => {
  await page.selectOption('#filter-review', 'pending');
  await page.focus('body');
  await page.evaluate(() => document.activeElement.blur());
  await page.keyboard.press('j');
  await idle(page);
  // The 50 grasps from the one j showed, in the list's order.
  const order = await page.evaluate(() => {
    const { shown, current } = window.graspkitViewer.state;
    const i = shown.indexOf(current);
    return shown.slice(i, i + 50).map((g) => g.id);
  });
  assert.equal(order.length, 50);
  const t0 = Date.now();
  for (let k = 0; k < 50; k++) {
    await page.keyboard.press(k % 2 === 0 ? 'a' : 'r');
  }
  await idle(page, 60000);
  figures.keyboard_review_50_ms = Date.now() - t0;
  const c = counts('bottle');
  assert.deepEqual([c.accepted, c.rejected], [25, 25]);
  const kept = notRejected('bottle');
  order.forEach((id, k) => assert.equal(kept.has(id), k % 2 === 0, `grasp ${id} (${k})`));
  // The pending filter now hides the 50 reviewed grasps.
  assert.equal(await page.textContent('#grasp-count'), '950 of 1000');
  // u undoes the last review (a reject), and the grasp shows again.
  await page.keyboard.press('u');
  await idle(page);
  assert.equal(counts('bottle').rejected, 24);
  assert.equal(Number(await page.textContent('#detail-id')), order[49]);
  await page.selectOption('#filter-review', 'all');
  await idle(page);
});

test('compare mode shows two grasps side by side', async () => {
  await page.click('#grasp-list li:nth-child(1)');
  await idle(page);
  await page.keyboard.press('c');
  await page.keyboard.press('j');
  await idle(page);
  const [a, b] = await page.evaluate(() => [window.graspkitViewer.view.selected.A?.id, window.graspkitViewer.view.selected.B?.id]);
  assert.ok(a && b && a !== b, `two grasps shown (${a}, ${b})`);
  assert.match(await page.textContent('#label-a'), new RegExp(`#${a} `));
  assert.match(await page.textContent('#label-b'), new RegExp(`#${b} `));
  await canvasShot('compare.png');
  await page.keyboard.press('c');
  await idle(page);
  assert.equal(await page.evaluate(() => window.graspkitViewer.view.compare), false);
});

test('the lift test replay plays to its end and scrubs', async () => {
  await page.selectOption('#object-select', 'box');
  await idle(page);
  assert.match(await page.locator('#grasp-list li:first-child').textContent(), /pending/);
  await page.click('#grasp-list li:first-child');
  await idle(page);
  assert.match(await page.textContent('#detail-lift'), /^held \(slip/);
  await page.selectOption('#replay-select', '0');
  await idle(page);
  const frames = await page.evaluate(() => window.graspkitViewer.state.replay.frames.length);
  assert.ok(frames > 10, `${frames} frames`);
  await page.click('#scrub');
  await page.locator('#scrub').fill(String(Math.floor(frames / 2)));
  await idle(page);
  assert.equal(await page.evaluate(() => window.graspkitViewer.state.replay.index), Math.floor(frames / 2));
  await canvasShot('replay.png');
  await page.click('#play');
  await page.waitForFunction(() => !window.graspkitViewer.state.replay.playing, null, { timeout: 20000 });
  assert.equal(await page.evaluate(() => window.graspkitViewer.state.replay.index), frames - 1);
  assert.match(await page.textContent('#replay-time'), /^\d+\.\d\d s$/);
});

test('with a token the API refuses requests without it and the page works with it', async () => {
  const token = 'viewer-test-token-0123456789';
  fs.writeFileSync(path.join(dir, 'token'), `${token}\n`);
  const guarded = await startViewer(['--db', 'grasps.db', '--token-file', 'token'], dir);
  try {
    const { page: p, errors: e } = await openPage(browser, `${guarded.url}/#token=${token}`);
    assert.match(await p.textContent('#grasp-count'), /of 1000$/);
    // Asked from the page (the browser goes straight to loopback; a Node client may be
    // sent through the environment's proxy, whose refusal is not the viewer's answer).
    const status = (url) => p.evaluate((u) => fetch(u).then((r) => r.status), url);
    assert.equal(await status('/api/info'), 401);
    assert.equal(await status('/api/objects/bottle/grasps'), 401);
    assert.equal(await status('/health'), 200);
    assert.equal(await status('/'), 200);
    assert.deepEqual(e, []);
    await p.close();
  } finally {
    guarded.stop();
  }
});

test('the page raised no script errors', () => {
  assert.deepEqual(errors, []);
});
