// The graspkit viewer page: an object's grasps from the database, filtered and sorted,
// selected by click or keyboard, reviewed (accept / reject / pending with undo, saved at
// once), compared side by side, and recorded runs replayed. `window.graspkitViewer`
// exposes the state and the page's own frame timer to the browser tests.

import { api } from './api.js';
import { Replay } from './replay.js';
import { GraspScene, rampColor } from './scene.js';

const $ = (id) => document.getElementById(id);

const state = {
  info: null,
  object: null,
  grasps: [],
  mu: null,
  shown: [],
  current: null,
  pinned: null,
  undo: [],
  epsRange: [0, 1],
  replay: null,
  pending: 0,
};

const stats = { frames: 0, fps: 0, firstPaintMs: null, lastFrameMs: 0, times: [] };
// Asked before WebGL starts, so the answer is on its way while the context is made.
const infoRequest = api.info();
const view = new GraspScene($('view'));

function fmt(x, digits = 4) {
  return x === null || x === undefined ? '—' : Number(x).toPrecision(digits);
}

// Names from the database (grippers, planners) as HTML text.
function esc(text) {
  return String(text).replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

function status(text) {
  $('status').textContent = text;
}

function showError(e) {
  $('error').textContent = e ? String(e.message || e) : '';
}

function colorOf(g) {
  const [lo, hi] = state.epsRange;
  return rampColor(hi > lo ? (g.quality.epsilon - lo) / (hi - lo) : 1);
}

function visible(g) {
  const review = $('filter-review').value;
  const planner = $('filter-planner').value;
  const minEps = Number($('min-epsilon').value) || 0;
  return (review === 'all' || g.review === review)
    && (planner === 'all' || g.planner.name === planner)
    && g.quality.epsilon >= minEps;
}

const SORTS = {
  epsilon: (a, b) => b.quality.epsilon - a.quality.epsilon || a.id - b.id,
  volume: (a, b) => b.quality.volume - a.quality.volume || a.id - b.id,
  energy: (a, b) => (a.energy ?? Infinity) - (b.energy ?? Infinity) || a.id - b.id,
  id: (a, b) => a.id - b.id,
};

function rowHtml(g) {
  const c = colorOf(g).getHexString();
  return `<span>#${g.id}</span><span><i class="swatch" style="background:#${c}"></i>ε ${fmt(g.quality.epsilon, 3)}</span>`
    + `<span class="review-${g.review}">${g.review}</span>`;
}

// Rebuilds the list from the filters and sort order (the arrows follow).
function refreshList() {
  state.shown = state.grasps.filter(visible).sort(SORTS[$('sort').value]);
  const list = $('grasp-list');
  const row = (g) => {
    const li = document.createElement('li');
    li.dataset.id = g.id;
    li.innerHTML = rowHtml(g);
    li.addEventListener('click', () => select(g));
    return li;
  };
  // The first screenful now, the rest after the first frame: laying out a thousand rows
  // before it delayed the first paint by a tenth of a second.
  const first = 60;
  list.replaceChildren(...state.shown.slice(0, first).map(row));
  const rest = state.shown.slice(first);
  const generation = (state.listGeneration = (state.listGeneration ?? 0) + 1);
  if (rest.length) {
    state.pending += 1;
    requestAnimationFrame(() => setTimeout(() => {
      if (generation === state.listGeneration) {
        list.append(...rest.map(row));
        markRows();
      }
      state.pending -= 1;
    }, 0));
  }
  $('grasp-count').textContent = `${state.shown.length} of ${state.grasps.length}`;
  markRows();
  view.updateArrows(visible, colorOf);
}

function markRows() {
  for (const li of $('grasp-list').children) {
    const id = Number(li.dataset.id);
    li.classList.toggle('current', id === state.current?.id);
    li.classList.toggle('pinned', id === state.pinned?.id);
  }
  const cur = $('grasp-list').querySelector('li.current');
  if (cur) cur.scrollIntoView({ block: 'nearest' });
}

function updateRow(g) {
  const li = $('grasp-list').querySelector(`li[data-id="${g.id}"]`);
  if (li) li.innerHTML = rowHtml(g);
}

function detailHtml(g) {
  const lift = g.lift
    ? `${esc(g.lift.verdict)} (slip ${fmt(g.lift.slip * 1000, 3)} mm, ${fmt(g.lift.force, 3)} N, μ ${g.lift.mu})`
    : 'not tested';
  const p = g.pose.position;
  return `<h3>grasp <span id="detail-id">${g.id}</span></h3><dl>
    <dt>ε</dt><dd id="detail-epsilon">${g.quality.epsilon.toFixed(6)}</dd>
    <dt>volume</dt><dd id="detail-volume">${fmt(g.quality.volume)}</dd>
    <dt>force closure</dt><dd>${g.quality.force_closure ? 'yes' : 'no'}</dd>
    <dt>energy</dt><dd id="detail-energy">${fmt(g.energy)}</dd>
    <dt>gripper</dt><dd>${esc(g.gripper)}</dd>
    <dt>planner</dt><dd id="detail-planner">${esc(g.planner.name)} (seed ${g.planner.seed}, restart ${g.planner.restart})</dd>
    <dt>contacts</dt><dd>${g.contacts}</dd>
    <dt>p_OG</dt><dd>${p.x.toFixed(4)}, ${p.y.toFixed(4)}, ${p.z.toFixed(4)} m</dd>
    <dt>lift test</dt><dd id="detail-lift">${lift}</dd>
    <dt>review</dt><dd id="detail-review" class="review-${g.review}">${g.review}</dd>
    <dt>reason</dt><dd id="detail-reason"></dd>
  </dl>`;
}

// The grasp in full (contacts, joints) with its posed gripper, fetched once per grasp.
const details = new Map();
async function detailOf(g) {
  const key = `${state.object}/${g.id}`;
  if (!details.has(key)) {
    try {
      details.set(key, await api.grasp(state.object, g.id));
    } catch (e) {
      showError(e);
      return null;
    }
  }
  return details.get(key);
}

// Shows `g` (slot A, or B beside the pinned grasp in compare mode).
async function select(g) {
  state.current = g;
  $('detail').innerHTML = g ? detailHtml(g) : '';
  // Set as text: a reason is what a person typed.
  if (g) $('detail-reason').textContent = g.review_reason ?? '—';
  markRows();
  if (!g) {
    view.showGrasp('A', null);
    return;
  }
  const slot = state.pinned ? 'B' : 'A';
  state.pending += 1;
  const detail = await detailOf(g);
  state.pending -= 1;
  if (state.current !== g) return;
  if (detail?.gripper_note) showError(new Error(detail.gripper_note));
  view.showGrasp(slot, g, detail, state.mu);
  if (state.pinned) $('label-b').textContent = `#${g.id} ε ${fmt(g.quality.epsilon, 3)}`;
  view.updateArrows(visible, colorOf);
}

function step(delta) {
  if (!state.shown.length) return Promise.resolve();
  const i = state.shown.indexOf(state.current);
  const next = i < 0 ? 0 : Math.min(Math.max(i + delta, 0), state.shown.length - 1);
  return select(state.shown[next]);
}

// Reviews the current grasp, keeps the previous state for undo and moves on.
async function review(decision) {
  const g = state.current;
  if (!g) return;
  if (!state.info.writable) {
    showError(new Error(`${state.info.source} is a grasp file: reviews need a database`));
    return;
  }
  const i = state.shown.indexOf(g);
  state.pending += 1;
  try {
    const change = await api.review(g.id, decision, $('reason').value.trim());
    g.review = change.review;
    g.review_reason = change.reason;
    state.undo.push({ grasp: g, previous: change.previous, reason: change.previous_reason });
    showError(null);
  } catch (e) {
    showError(e);
    return;
  } finally {
    state.pending -= 1;
  }
  summary();
  if (visible(g)) {
    updateRow(g);
    view.updateArrows(visible, colorOf);
    await step(1);
  } else {
    // Filtered out now: drop its row alone (rebuilding 1000 rows per review was slow).
    state.shown.splice(i, 1);
    $('grasp-list').querySelector(`li[data-id="${g.id}"]`)?.remove();
    $('grasp-count').textContent = `${state.shown.length} of ${state.grasps.length}`;
    view.updateArrows(visible, colorOf);
    await select(state.shown[Math.min(i, state.shown.length - 1)] ?? null);
  }
}

async function undo() {
  const last = state.undo.pop();
  if (!last) return;
  state.pending += 1;
  try {
    const change = await api.review(last.grasp.id, last.previous, last.reason);
    last.grasp.review = last.previous;
    last.grasp.review_reason = change.reason;
  } catch (e) {
    state.undo.push(last);
    showError(e);
    return;
  } finally {
    state.pending -= 1;
  }
  refreshList();
  summary();
  await select(last.grasp);
}

function toggleCompare() {
  if (state.pinned) {
    state.pinned = null;
    view.setCompare(false);
    $('compare-labels').style.display = 'none';
    markRows();
    return;
  }
  if (!state.current) return;
  state.pinned = state.current;
  view.setCompare(true);
  $('compare-labels').style.display = 'flex';
  $('label-a').textContent = `#${state.pinned.id} ε ${fmt(state.pinned.quality.epsilon, 3)}`;
  $('label-b').textContent = 'select a grasp to compare';
  markRows();
}

function summary() {
  const n = { accepted: 0, rejected: 0, pending: 0 };
  for (const g of state.grasps) n[g.review] += 1;
  const listed = state.total > state.grasps.length ? ` (the best ${state.grasps.length} of ${state.total} listed)` : '';
  status(`${state.object ?? 'no object'}: ${state.grasps.length} grasps${listed}, ${n.accepted} accepted, ${n.rejected} rejected`);
}

async function loadObject(name) {
  state.object = name;
  state.current = null;
  state.pinned = null;
  state.undo = [];
  view.setCompare(false);
  $('compare-labels').style.display = 'none';
  $('detail').innerHTML = '';
  status(`loading ${name}…`);
  const [grasps, mesh] = await Promise.all([
    api.grasps(name),
    api.mesh(name).catch((e) => ({ error: e })),
  ]);
  performance.mark('grasps');
  state.grasps = grasps.grasps;
  state.total = grasps.total;
  state.mu = grasps.quality_model?.mu ?? null;
  const eps = state.grasps.map((g) => g.quality.epsilon);
  state.epsRange = eps.length ? [Math.min(...eps), Math.max(...eps)] : [0, 1];
  const planners = [...new Set(state.grasps.map((g) => g.planner.name))].sort();
  $('filter-planner').replaceChildren(...['all', ...planners].map((p) => new Option(p, p)));
  $('source-note').textContent = mesh.error
    ? `The object's mesh is not shown: ${mesh.error.message}`
    : mesh.changed_since_import ? 'The mesh file changed since the grasps were imported.' : '';
  view.setObject(mesh.error ? null : mesh.mesh, state.grasps);
  view.setGrasps(state.grasps);
  refreshList();
  summary();
  performance.mark('built');
}

async function loadReplay(index) {
  state.replay?.pause();
  if (index === '') {
    state.replay = null;
    $('replay-bar').style.display = 'none';
    if (state.object) await loadObject(state.object);
    return;
  }
  const data = await api.replay(Number(index));
  state.replay = new Replay(view, data);
  state.replay.attach();
  $('replay-bar').style.display = 'flex';
  $('scrub').max = String(Math.max(state.replay.frames.length - 1, 0));
  $('scrub').value = '0';
  $('source-note').textContent = data.mesh_note ?? '';
  status(`replay ${data.name}: ${data.gripper} on ${data.object}${data.verdict ? `, ${data.verdict}` : ''}`);
  replayTime();
}

function replayTime() {
  const r = state.replay;
  if (!r) return;
  const f = r.frames[r.index];
  $('replay-time').textContent = `${(f ? f.t : 0).toFixed(2)} s`;
  $('scrub').value = String(r.index);
  $('play').textContent = r.playing ? 'pause' : 'play';
}

function togglePlay() {
  const r = state.replay;
  if (!r) return;
  if (r.playing) r.pause();
  else r.play(performance.now());
  replayTime();
}

// Key presses run one after another, each after the requests of the one before: a
// reviewer typing `a a r` faster than the database answers reviews three grasps in order.
let queue = Promise.resolve();
function enqueue(action) {
  state.pending += 1;
  queue = queue
    .then(action)
    .catch(showError)
    .finally(() => {
      state.pending -= 1;
    });
}

function onKey(e) {
  if (e.target instanceof HTMLInputElement || e.target instanceof HTMLSelectElement || e.ctrlKey || e.metaKey || e.altKey) return;
  const actions = {
    j: () => step(1), ArrowDown: () => step(1), k: () => step(-1), ArrowUp: () => step(-1),
    a: () => review('accepted'), r: () => review('rejected'), p: () => review('pending'),
    u: () => undo(), c: () => toggleCompare(), ' ': () => togglePlay(),
  };
  const act = actions[e.key];
  if (act) {
    e.preventDefault();
    enqueue(act);
  }
}

// The frame loop: renders when something changed (or while a replay plays or the
// camera spins for a measurement) and times every frame it draws.
let spin = 0;
function frame(now) {
  const playing = state.replay?.tick(now);
  if (playing) replayTime();
  if (spin > 0) {
    view.controls.autoRotate = true;
    view.controls.autoRotateSpeed = 30;
    view.controls.update();
  }
  if (view.needsRender || playing || spin > 0) {
    view.needsRender = false;
    view.render();
    stats.frames += 1;
    stats.times.push(now);
    if (stats.times.length > 120) stats.times.shift();
    const t = stats.times;
    if (t.length > 1) stats.fps = ((t.length - 1) * 1000) / (t[t.length - 1] - t[0]);
    if (stats.firstPaintMs === null && state.grasps.length) stats.firstPaintMs = performance.now();
    if (stats.frames % 30 === 0) $('fps').textContent = `${stats.fps.toFixed(0)} fps`;
  }
  requestAnimationFrame(frame);
}

// Spins the camera for `seconds`, puts it back, and answers the frames drawn per second
// meanwhile.
function measureFps(seconds) {
  const camera = view.camera.position.clone();
  const target = view.controls.target.clone();
  return new Promise((resolve) => {
    spin += 1;
    const start = performance.now();
    const before = stats.frames;
    setTimeout(() => {
      spin -= 1;
      const fps = ((stats.frames - before) * 1000) / (performance.now() - start);
      if (spin === 0) {
        view.controls.autoRotate = false;
        view.camera.position.copy(camera);
        view.controls.target.copy(target);
        view.controls.update();
        view.requestRender();
      }
      resolve(fps);
    }, seconds * 1000);
  });
}

async function boot() {
  $('view').addEventListener('click', (e) => {
    const g = view.pick(e.clientX, e.clientY);
    if (g) select(g);
  });
  for (const id of ['filter-review', 'filter-planner', 'min-epsilon', 'sort']) {
    $(id).addEventListener('change', refreshList);
  }
  $('accept').addEventListener('click', () => enqueue(() => review('accepted')));
  $('reject').addEventListener('click', () => enqueue(() => review('rejected')));
  $('pending').addEventListener('click', () => enqueue(() => review('pending')));
  $('undo').addEventListener('click', () => enqueue(undo));
  $('compare').addEventListener('click', toggleCompare);
  $('play').addEventListener('click', togglePlay);
  $('scrub').addEventListener('input', () => {
    state.replay?.pause();
    state.replay?.show(Number($('scrub').value));
    replayTime();
  });
  $('object-select').addEventListener('change', (e) => enqueue(() => loadObject(e.target.value)));
  $('replay-select').addEventListener('change', (e) => enqueue(() => loadReplay(e.target.value)));
  document.addEventListener('keydown', onKey);
  window.addEventListener('resize', () => view.requestRender());
  requestAnimationFrame(frame);
  performance.mark('boot');
  view.warmUp();
  performance.mark('compiled');
  state.info = await infoRequest;
  performance.mark('info');
  const objects = state.info.objects.map((o) => o.name);
  $('object-select').replaceChildren(...objects.map((n) => new Option(n, n)));
  for (const r of state.info.replays) {
    $('replay-select').append(new Option(`${r.name}${r.verdict ? ` (${r.verdict})` : ''}`, String(r.index)));
  }
  if (!state.info.writable) $('source-note').textContent = `${state.info.source}: read only (reviews need a database).`;
  if (objects.length) await loadObject(objects[0]);
  else if (state.info.replays.length) {
    $('replay-select').value = '0';
    await loadReplay('0');
  } else status('the database holds no objects');
}

window.graspkitViewer = {
  state,
  stats,
  view,
  measureFps,
  // Whether every request the page started has been answered.
  idle: () => state.pending === 0,
};

boot().catch((e) => {
  showError(e);
  status('failed to load');
});
