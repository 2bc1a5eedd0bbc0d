// gltape view's page: talks to the server that served it (every request
// carries the page's token), shows everything from the trace through
// textContent only (never as HTML).
'use strict';

const token = new URLSearchParams(location.search).get('token') || '';
const ROW = 18;        // call list row height, px (view.css .call)
const CHUNK = 500;     // calls fetched per request
const $ = (id) => document.getElementById(id);

const app = {
  status: null,
  frames: [],
  frame: -1,
  filtered: null,      // call numbers matching the filter, or null: every call of the frame
  chunks: new Map(),   // frame:chunk -> lines (or a pending promise)
  selected: -1,
  divergent: -1,
  shown: null,         // the last /api/view answer
  images: {},          // kind -> {width, height, data}
  zoom: 2,
  thumbsLoaded: new Set(),
};

function apiUrl(path, params = {}) {
  const u = new URL(path, location.origin);
  u.searchParams.set('token', token);
  for (const [k, v] of Object.entries(params)) u.searchParams.set(k, String(v));
  return u;
}
async function getJson(path, params) {
  const r = await fetch(apiUrl(path, params));
  if (!r.ok) throw new Error(`${r.status}: ${await r.text()}`);
  return r.json();
}
async function getBinary(path, params) {
  const r = await fetch(apiUrl(path, params));
  if (!r.ok) throw new Error(`${r.status}: ${await r.text()}`);
  return { width: +r.headers.get('X-Width'), height: +r.headers.get('X-Height'),
           data: new Uint8Array(await r.arrayBuffer()) };
}

function showError(where, e) {
  $(where).textContent = String(e.message || e);
}

// ---- status, progress, frame strip ----

async function poll() {
  let s;
  try { s = await getJson('/api/status'); } catch (e) { showError('progress-text', e); return; }
  app.status = s;
  $('progress-bar').style.width = `${Math.round(s.progress * 100)}%`;
  $('progress-text').textContent = s.error ? `error: ${s.error}` : `${s.phase} ${Math.round(s.progress * 100)}%`;
  document.body.dataset.phase = s.phase;
  if (s.ready && app.frames.length === 0 && s.frames !== undefined) await loadTrace(s);
  if (s.ready) loadThumbnails(s.thumbnails || 0);
  if (s.divergent !== undefined) showDivergence(s);
  if (s.phase !== 'ready' && s.phase !== 'failed') setTimeout(poll, 250);
}

async function loadTrace(s) {
  const program = (s.header || []).find((h) => h[0] === 'program');
  $('program').textContent = program ? program[1] : s.trace;
  $('summary').textContent = `${s.frames} frames, ${s.calls} calls, ${s.backend_a}` +
      (s.backend_b ? ` vs ${s.backend_b}` : '');
  if (s.backend_b) {
    document.body.classList.add('two-sides');
    $('color-caption').textContent = `colour (${s.backend_a})`;
    $('color-b-caption').textContent = `colour (${s.backend_b})`;
  }
  app.frames = await getJson('/api/frames');
  const strip = $('frames');
  app.frames.forEach((f, i) => {
    if (!f.ended) {  // calls after the last frame end: listed, no thumbnail
      const t = document.createElement('button');
      t.className = 'tail';
      t.dataset.frame = i;
      t.textContent = `calls ${f.first}-${f.end - 1} after the last frame`;
      t.addEventListener('click', () => selectFrame(i));
      strip.appendChild(t);
      return;
    }
    const c = document.createElement('canvas');
    c.className = 'thumb';
    c.dataset.frame = i;
    c.width = 1; c.height = 1;
    c.title = `frame ${i}: calls ${f.first}-${f.end - 1}`;
    c.addEventListener('click', () => selectFrame(i));
    strip.appendChild(c);
  });
  const m = /call=(\d+)/.exec(location.hash);
  if (m) jumpToCall(+m[1]);
  else if (app.frames.length) selectFrame(0);
  document.body.dataset.loaded = 'yes';
}

async function loadThumbnails(count) {
  for (let i = 0; i < Math.min(count, app.frames.length); ++i) {
    if (app.thumbsLoaded.has(i) || !app.frames[i].ended) continue;
    app.thumbsLoaded.add(i);
    try {
      const img = await getBinary('/api/thumb', { frame: i });
      const c = document.querySelector(`.thumb[data-frame="${i}"]`);
      drawRgba(c, img, true);
      c.style.width = `${Math.round(64 * img.width / img.height)}px`;
    } catch (e) { app.thumbsLoaded.delete(i); }
  }
}

function showDivergence(s) {
  const d = s.divergent;
  const el = $('divergence');
  if (d) {
    app.divergent = d.call;
    el.textContent = `first divergent call: ${d.text} (frame ${d.frame})`;
    el.onclick = () => jumpToCall(d.call);
    el.style.cursor = 'pointer';
    renderRows();
  } else if (s.phase === 'ready') {
    el.textContent = `${s.compare || ''}${s.bisection_note ? ' — ' + s.bisection_note : ''}`;
  }
}

// ---- call list (virtualised: only the visible rows exist) ----

function frameCallCount() {
  const f = app.frames[app.frame];
  return f ? f.end - f.first : 0;
}
function rowCount() { return app.filtered ? app.filtered.length : frameCallCount(); }
function callAtRow(i) { return app.filtered ? app.filtered[i] : app.frames[app.frame].first + i; }

function selectFrame(i) {
  if (i === app.frame) return;
  app.frame = i;
  document.querySelectorAll('.thumb, .tail').forEach((t) => t.classList.toggle('selected', +t.dataset.frame === i));
  app.filtered = null;
  applyFilter();
}

async function applyFilter() {
  const q = $('filter').value.trim();
  const frame = app.frame;
  if (!q) app.filtered = null;
  else {
    try {
      const r = await getJson('/api/find', { frame, name: q });
      if (frame !== app.frame || q !== $('filter').value.trim()) return;
      app.filtered = r.calls;
    } catch (e) { showError('call-count', e); return; }
  }
  $('calls-spacer').style.height = `${rowCount() * ROW}px`;
  $('call-count').textContent = `${rowCount()} calls`;
  renderRows();
}

function lineOf(call) {
  const f = app.frames[app.frame];
  const pos = call - f.first;
  const key = `${app.frame}:${Math.floor(pos / CHUNK)}`;
  const chunk = app.chunks.get(key);
  if (Array.isArray(chunk)) return chunk[pos % CHUNK];
  if (!chunk) {
    const start = Math.floor(pos / CHUNK) * CHUNK;
    app.chunks.set(key, getJson('/api/calls', { frame: app.frame, start, count: CHUNK })
      .then((r) => { app.chunks.set(key, r.lines); renderRows(); })
      .catch(() => app.chunks.delete(key)));
  }
  return null;
}

function renderRows() {
  const list = $('calls');
  const rows = $('calls-rows');
  if (app.frame < 0) return;
  const n = rowCount();
  const first = Math.max(0, Math.floor(list.scrollTop / ROW));
  const visible = Math.min(n - first, Math.ceil(list.clientHeight / ROW) + 1);
  rows.style.transform = `translateY(${first * ROW}px)`;
  while (rows.children.length < visible) {
    const d = document.createElement('div');
    d.className = 'call';
    d.addEventListener('click', () => selectCall(+d.dataset.call));
    rows.appendChild(d);
  }
  while (rows.children.length > Math.max(visible, 0)) rows.lastChild.remove();
  for (let k = 0; k < visible; ++k) {
    const call = callAtRow(first + k);
    const d = rows.children[k];
    d.dataset.call = call;
    const line = lineOf(call);
    d.textContent = line === null ? `${call} …` : line;
    d.classList.toggle('selected', call === app.selected);
    d.classList.toggle('divergent', call === app.divergent);
  }
}

function scrollToCall(call) {
  let row = app.filtered ? app.filtered.indexOf(call) : call - app.frames[app.frame].first;
  if (row < 0) return;
  const list = $('calls');
  const top = row * ROW;
  if (top < list.scrollTop || top > list.scrollTop + list.clientHeight - ROW)
    list.scrollTop = Math.max(0, top - list.clientHeight / 2);
  renderRows();
}

function jumpToCall(call) {
  const f = app.frames.findIndex((fr) => call >= fr.first && call < fr.end);
  if (f < 0) {
    $('selected-call').textContent = `call ${call} is out of range (the trace has ${app.status.calls} calls)`;
    return;
  }
  if (f !== app.frame) { $('filter').value = ''; selectFrame(f); }
  $('calls-spacer').style.height = `${rowCount() * ROW}px`;
  scrollToCall(call);
  selectCall(call);
}

// ---- the buffers and state after a call ----

async function selectCall(call) {
  app.selected = call;
  renderRows();
  $('selected-call').textContent = `call ${call}: replaying…`;
  let v;
  try { v = await getJson('/api/view', { call }); } catch (e) { showError('selected-call', e); return; }
  if (app.selected !== call) return;
  app.shown = v;
  const kinds = [['color', 'a', 'color'], ['depth', 'a', 'depth'], ['stencil', 'a', 'stencil']];
  if (v.b) kinds.push(['color', 'b', 'color-b'], ['depth', 'b', 'depth-b']);
  const images = {};
  for (const [kind, side, id] of kinds) {
    const sideInfo = v[side];
    if (!sideInfo.width || (kind === 'depth' && !sideInfo.depth) || (kind === 'stencil' && !sideInfo.stencil)) continue;
    try { images[id] = await getBinary('/api/buffer', { call, kind, side }); } catch (e) { /* shown as absent */ }
  }
  if (app.selected !== call) return;
  app.images = images;
  drawBuffers();
  showState(v);
  await showTextures(v);
  $('selected-call').textContent = `${v.text}  (${(v.seconds * 1000).toFixed(0)} ms)` +
      (v.a.error ? ` — ${v.a.error}` : '') + (v.b && v.b.error ? ` — B: ${v.b.error}` : '');
  document.body.dataset.shownCall = String(call);
}

function drawRgba(canvas, img, opaque) {
  canvas.width = img.width;
  canvas.height = img.height;
  const ctx = canvas.getContext('2d');
  const id = ctx.createImageData(img.width, img.height);
  id.data.set(img.data.subarray(0, img.width * img.height * 4));
  if (opaque) for (let i = 3; i < id.data.length; i += 4) id.data[i] = 255;  // alpha: under the cursor
  ctx.putImageData(id, 0, 0);
}

// A false-colour ramp (dark blue - cyan - yellow - red), t in [0, 1].
function ramp(t) {
  const stops = [[0, 0, 64], [0, 128, 255], [0, 255, 160], [255, 255, 0], [255, 64, 0], [160, 0, 0]];
  const x = Math.min(Math.max(t, 0), 1) * (stops.length - 1);
  const i = Math.min(Math.floor(x), stops.length - 2);
  const f = x - i;
  return stops[i].map((c, k) => Math.round(c + (stops[i + 1][k] - c) * f));
}

function drawScale(canvas) {
  const ctx = canvas.getContext('2d');
  for (let x = 0; x < canvas.width; ++x) {
    const [r, g, b] = ramp(x / (canvas.width - 1));
    ctx.fillStyle = `rgb(${r},${g},${b})`;
    ctx.fillRect(x, 0, 1, canvas.height);
  }
}

function drawFalseColour(canvas, width, height, values, lo, hi) {
  canvas.width = width;
  canvas.height = height;
  const ctx = canvas.getContext('2d');
  const id = ctx.createImageData(width, height);
  const span = hi > lo ? hi - lo : 1;
  for (let i = 0; i < width * height; ++i) {
    const [r, g, b] = ramp((values[i] - lo) / span);
    id.data[i * 4] = r; id.data[i * 4 + 1] = g; id.data[i * 4 + 2] = b; id.data[i * 4 + 3] = 255;
  }
  ctx.putImageData(id, 0, 0);
}

function depthValues(img) { return new Float32Array(img.data.buffer, img.data.byteOffset, img.width * img.height); }

function drawBuffers() {
  const im = app.images;
  for (const id of ['color', 'color-b', 'depth', 'stencil', 'diff']) {
    if (!im[id] && !(id === 'diff' && im.color && im['color-b'])) { $(id).width = 0; $(id).height = 0; }
  }
  for (const id of ['color', 'color-b']) if (im[id]) drawRgba($(id), im[id], true);
  if (im.depth) {
    const d = depthValues(im.depth);
    let lo = Infinity, hi = -Infinity;
    for (const z of d) { if (z < lo) lo = z; if (z > hi) hi = z; }
    drawFalseColour($('depth'), im.depth.width, im.depth.height, d, lo, hi);
    drawScale($('depth-scale'));
    $('depth-range').textContent = `window z ${lo.toFixed(6)} (left) to ${hi.toFixed(6)} (right)`;
  }
  if (im.stencil) {
    const s = im.stencil.data;
    let hi = 0;
    for (const v of s) if (v > hi) hi = v;
    drawFalseColour($('stencil'), im.stencil.width, im.stencil.height, s, 0, Math.max(hi, 1));
    drawScale($('stencil-scale'));
    $('stencil-range').textContent = `0 (left) to ${Math.max(hi, 1)} (right)`;
  }
  if (im.color && im['color-b']) drawDifference(im.color, im['color-b']);
  applyZoom();
}

function drawDifference(a, b) {
  const canvas = $('diff');
  const w = Math.min(a.width, b.width), h = Math.min(a.height, b.height);
  canvas.width = w; canvas.height = h;
  const ctx = canvas.getContext('2d');
  const id = ctx.createImageData(w, h);
  let differing = 0;
  for (let y = 0; y < h; ++y)
    for (let x = 0; x < w; ++x) {
      const pa = (y * a.width + x) * 4, pb = (y * b.width + x) * 4, o = (y * w + x) * 4;
      let m = 0;
      for (let k = 0; k < 4; ++k) m = Math.max(m, Math.abs(a.data[pa + k] - b.data[pb + k]));
      if (m) ++differing;
      const [r, g, bl] = m ? ramp(0.15 + 0.85 * m / 255) : [24, 24, 24];
      id.data[o] = r; id.data[o + 1] = g; id.data[o + 2] = bl; id.data[o + 3] = 255;
    }
  ctx.putImageData(id, 0, 0);
  drawScale($('diff-scale'));
  canvas.dataset.differing = differing;
  canvas.title = `${differing} pixels differ` + (a.width !== b.width || a.height !== b.height ? ' (sizes differ)' : '');
}

function applyZoom() {
  for (const c of document.querySelectorAll('#buffers .scroll canvas')) {
    c.style.width = `${c.width * app.zoom}px`;
    c.style.height = `${c.height * app.zoom}px`;
  }
}

function showPixel(ev) {
  const img = app.images.color;
  if (!img) return;
  const x = Math.floor(ev.offsetX / app.zoom), y = Math.floor(ev.offsetY / app.zoom);
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  const i = y * img.width + x;
  const rgba = (im) => (im ? Array.from(im.data.subarray(i * 4, i * 4 + 4)).join(', ') : '-');
  let text = `x ${x} y ${img.height - 1 - y} (GL)  rgba ${rgba(img)}`;
  if (app.images['color-b']) text += ` | B ${rgba(app.images['color-b'])}`;
  if (app.images.depth) text += `  depth ${depthValues(app.images.depth)[i].toFixed(7)}`;
  if (app.images.stencil) text += `  stencil ${app.images.stencil.data[i]}`;
  $('pixel').textContent = text;
}

// The clicked pixel's history through the shown frame (gltape history).
async function showHistory(ev) {
  const img = app.images.color;
  if (!img || !app.shown) return;
  const x = Math.floor(ev.offsetX / app.zoom), y = img.height - 1 - Math.floor(ev.offsetY / app.zoom);
  const frame = app.shown.frame;
  $('history-box').open = true;
  $('history').textContent = `history of pixel ${x},${y} in frame ${frame}: replaying…`;
  try {
    const r = await fetch(apiUrl('/api/history', { frame, x, y }));
    $('history').textContent = await r.text();
  } catch (e) { $('history').textContent = String(e); }
}

function showState(v) {
  const body = $('state').tBodies[0];
  body.textContent = '';
  const before = new Map();
  for (const [g, n, val] of v.prev_state || []) before.set(`${g}\u0000${n}`, val);
  let changed = 0;
  for (const [g, n, val] of v.state) {
    const tr = body.insertRow();
    tr.dataset.name = n;
    tr.dataset.group = g;
    const key = `${g}\u0000${n}`;
    if (v.prev_state && before.get(key) !== val) { tr.classList.add('changed'); ++changed; }
    for (const [cls, text] of [['group', g], ['name', n], ['value', val]]) {
      const td = tr.insertCell();
      td.className = cls;
      td.textContent = text;
    }
  }
  let note = `state after call ${v.state_call}`;
  if (v.state_call !== v.call) {
    note += ` (call ${v.call} is inside glBegin/glEnd, where neither state nor buffers can be read:` +
        ' both are shown as after the call before the glBegin)';
  }
  if (v.prev_state) note += `; ${changed} changed since call ${v.prev_state_call} (marked)`;
  $('state-note').textContent = note;
}

async function showTextures(v) {
  const box = $('textures');
  box.textContent = '';
  for (const t of v.a.textures) {
    const fig = document.createElement('figure');
    const cap = document.createElement('figcaption');
    cap.textContent = `unit ${t.unit}: texture ${t.name}, ${t.width}x${t.height}`;
    const c = document.createElement('canvas');
    fig.append(cap, c);
    box.appendChild(fig);
    try { drawRgba(c, await getBinary('/api/texture', { call: v.call, unit: t.unit }), false); } catch (e) {
      cap.textContent += ` (${e.message})`;
    }
  }
}

// ---- wiring ----

function init() {
  $('calls').addEventListener('scroll', renderRows, { passive: true });
  window.addEventListener('resize', renderRows);
  let timer = 0;
  $('filter').addEventListener('input', () => { clearTimeout(timer); timer = setTimeout(applyFilter, 150); });
  $('jump').addEventListener('change', () => { if ($('jump').value !== '') jumpToCall(+$('jump').value); });
  $('zoom').addEventListener('change', () => { app.zoom = +$('zoom').value; applyZoom(); });
  app.zoom = +$('zoom').value;
  for (const c of document.querySelectorAll('#buffers .scroll canvas')) c.addEventListener('mousemove', showPixel);
  for (const id of ['color', 'color-b', 'diff']) $(id).addEventListener('click', showHistory);
  $('calls').addEventListener('keydown', (ev) => {
    if (app.selected < 0 || (ev.key !== 'ArrowDown' && ev.key !== 'ArrowUp')) return;
    ev.preventDefault();
    const next = app.selected + (ev.key === 'ArrowDown' ? 1 : -1);
    if (next >= 0 && next < app.status.calls) jumpToCall(next);
  });
  poll();
}

init();
