// SPDX-License-Identifier: Apache-2.0
// msum serve's page: loads P and Q, asks POST /api/sum for the sum with details, draws the layers
// (pan, zoom, hover), shows the statistics, exports the view as SVG and the result as JSON.
'use strict';

const SVG_NS = 'http://www.w3.org/2000/svg';
const $ = (id) => document.getElementById(id);

const state = {
  inputs: { p: null, q: null },  // {name, text}
  resultText: '',                // the API's exact JSON, as received
  view: { k: 1, tx: 0, ty: 0 },  // screen = (k x + tx, -k y + ty)
  vertices: [],                  // {x, y, ex, ey, layer} for hover
  bounds: null,
  request: null,                 // AbortController of the running request
};

// ---- Exact strings to doubles (for drawing only) ----

function digitsToNumber(n, d) {
  if (n.length < 300 && d.length < 300) return Number(n) / Number(d);
  const negative = n.startsWith('-');
  if (negative) n = n.slice(1);
  const keep = 17;
  const shift = Math.max(n.length - keep, 0) - Math.max(d.length - keep, 0);
  const v = (Number(n.slice(0, keep)) / Number(d.slice(0, keep))) * Math.pow(10, shift);
  return negative ? -v : v;
}

function toNumber(exact) {
  const slash = exact.indexOf('/');
  return slash < 0 ? digitsToNumber(exact, '1') : digitsToNumber(exact.slice(0, slash), exact.slice(slash + 1));
}

// ---- Drawing ----

const STYLE = {
  'sum': { fill: '#f4a261', 'fill-opacity': '0.45', stroke: '#9a4a12', 'stroke-width': '1.5' },
  'arrangement': { fill: 'none', stroke: '#777', 'stroke-width': '0.6', 'stroke-opacity': '0.8' },
  'pieces-p': { fill: '#3a6fd8', 'fill-opacity': '0.08', stroke: '#3a6fd8', 'stroke-width': '0.8', 'stroke-dasharray': '4 2' },
  'pieces-q': { fill: '#2a9d4a', 'fill-opacity': '0.08', stroke: '#2a9d4a', 'stroke-width': '0.8', 'stroke-dasharray': '4 2' },
  'p': { fill: '#3a6fd8', 'fill-opacity': '0.25', stroke: '#1d3f8a', 'stroke-width': '1.5' },
  'q': { fill: '#2a9d4a', 'fill-opacity': '0.25', stroke: '#17602c', 'stroke-width': '1.5' },
  'tight': { fill: 'none', stroke: '#d00', 'stroke-width': '4', 'stroke-linecap': 'round' },
};
const LAYER_ORDER = ['sum', 'arrangement', 'pieces-p', 'pieces-q', 'p', 'q', 'tight'];

function element(name, attributes) {
  const e = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, v);
  return e;
}

function ringPath(ring, layer) {
  let d = '';
  ring.forEach(([ex, ey], i) => {
    const x = toNumber(ex), y = toNumber(ey);
    state.vertices.push({ x, y, ex, ey, layer });
    extend(x, y);
    d += (i === 0 ? 'M' : 'L') + x + ' ' + y + ' ';
  });
  return d + 'Z ';
}

function extend(x, y) {
  const b = state.bounds || (state.bounds = { x0: x, y0: y, x1: x, y1: y });
  b.x0 = Math.min(b.x0, x); b.y0 = Math.min(b.y0, y);
  b.x1 = Math.max(b.x1, x); b.y1 = Math.max(b.y1, y);
}

function pathElement(d, layer) {
  return element('path', { d, 'fill-rule': 'evenodd', 'vector-effect': 'non-scaling-stroke', ...STYLE[layer] });
}

function drawPolygons(group, polygons, layer) {
  for (const polygon of polygons) {
    let d = ringPath(polygon.outer, layer);
    for (const hole of polygon.holes) d += ringPath(hole, layer);
    group.appendChild(pathElement(d, layer));
  }
}

function drawRings(group, rings, layer) {
  for (const ring of rings) group.appendChild(pathElement(ringPath(ring, layer), layer));
}

function drawSegments(group, segments, layer) {
  let d = '';
  for (const [[ax, ay], [bx, by]] of segments) {
    const a = [toNumber(ax), toNumber(ay)], b = [toNumber(bx), toNumber(by)];
    extend(a[0], a[1]); extend(b[0], b[1]);
    d += 'M' + a[0] + ' ' + a[1] + ' L' + b[0] + ' ' + b[1] + ' ';
  }
  if (d) group.appendChild(pathElement(d, layer));
}

function drawTight(group, tight) {
  drawSegments(group, tight.segments, 'tight');
  let d = '';
  for (const [ex, ey] of tight.points) {
    const x = toNumber(ex), y = toNumber(ey);
    state.vertices.push({ x, y, ex, ey, layer: 'tight point' });
    d += 'M' + x + ' ' + y + ' l0 0 ';  // a zero-length segment with round caps: a dot
  }
  if (d) group.appendChild(pathElement(d, 'tight'));
}

function draw(result) {
  const world = $('world');
  world.replaceChildren();
  state.vertices = [];
  state.bounds = null;
  const groups = {};
  for (const layer of LAYER_ORDER) {
    groups[layer] = element('g', { 'data-layer': layer });
    world.appendChild(groups[layer]);
  }
  const details = result.details || {};
  drawPolygons(groups['sum'], result.polygons, 'sum');
  drawSegments(groups['arrangement'], details.arrangement_edges || [], 'arrangement');
  drawRings(groups['pieces-p'], details.pieces_p || [], 'pieces-p');
  drawRings(groups['pieces-q'], details.pieces_q || [], 'pieces-q');
  drawPolygons(groups['p'], details.p || [], 'p');
  drawPolygons(groups['q'], details.q || [], 'q');
  if (result.tight) drawTight(groups['tight'], result.tight);
  const counts = {
    'sum': result.polygons.length, 'arrangement': (details.arrangement_edges || []).length,
    'pieces-p': (details.pieces_p || []).length, 'pieces-q': (details.pieces_q || []).length,
    'p': (details.p || []).length, 'q': (details.q || []).length,
    'tight': result.tight ? result.tight.points.length + result.tight.segments.length : 0,
  };
  for (const span of document.querySelectorAll('#layers .count')) span.textContent = `(${counts[span.dataset.count]})`;
  applyLayers();
  fit();
}

function applyLayers() {
  for (const box of document.querySelectorAll('#layers input[data-layer]')) {
    const g = document.querySelector('#world g[data-layer="' + box.dataset.layer + '"]');
    if (g) g.setAttribute('display', box.checked ? 'inline' : 'none');
  }
}

function layerVisible(layer) {
  const name = layer === 'tight point' ? 'tight' : layer;
  const box = document.querySelector('#layers input[data-layer="' + name + '"]');
  return !box || box.checked;
}

// ---- Pan, zoom, hover ----

function applyView() {
  const { k, tx, ty } = state.view;
  $('world').setAttribute('transform', `matrix(${k} 0 0 ${-k} ${tx} ${ty})`);
}

function fit() {
  const b = state.bounds;
  const svg = $('view');
  const w = svg.clientWidth || 800, h = svg.clientHeight || 600;
  if (!b) return;
  const bw = Math.max(b.x1 - b.x0, 1e-12), bh = Math.max(b.y1 - b.y0, 1e-12);
  const k = 0.9 * Math.min(w / bw, h / bh);
  state.view = { k, tx: w / 2 - k * (b.x0 + b.x1) / 2, ty: h / 2 + k * (b.y0 + b.y1) / 2 };
  applyView();
}

function toWorld(sx, sy) {
  const { k, tx, ty } = state.view;
  return [(sx - tx) / k, (ty - sy) / k];
}

function setupView() {
  const svg = $('view');
  let drag = null;
  svg.addEventListener('mousedown', (e) => {
    drag = { x: e.clientX, y: e.clientY };
    svg.classList.add('panning');
  });
  window.addEventListener('mouseup', () => {
    drag = null;
    svg.classList.remove('panning');
  });
  svg.addEventListener('mousemove', (e) => {
    if (drag) {
      state.view.tx += e.clientX - drag.x;
      state.view.ty += e.clientY - drag.y;
      drag = { x: e.clientX, y: e.clientY };
      applyView();
    }
    hover(e);
  });
  svg.addEventListener('mouseleave', () => { $('hover').textContent = ''; });
  svg.addEventListener('wheel', (e) => {
    e.preventDefault();
    const r = svg.getBoundingClientRect();
    const sx = e.clientX - r.left, sy = e.clientY - r.top;
    const [wx, wy] = toWorld(sx, sy);
    const factor = Math.exp(-e.deltaY * 0.0015);
    state.view.k *= factor;
    state.view.tx = sx - state.view.k * wx;
    state.view.ty = sy + state.view.k * wy;
    applyView();
  }, { passive: false });
  svg.addEventListener('dblclick', fit);
}

// The nearest visible vertex within 8 pixels, told exactly; else the pointer, approximately.
function hover(e) {
  const r = $('view').getBoundingClientRect();
  const sx = e.clientX - r.left, sy = e.clientY - r.top;
  const { k, tx, ty } = state.view;
  let best = null, bestDistance = 64;
  for (const v of state.vertices) {
    const dx = k * v.x + tx - sx, dy = -k * v.y + ty - sy;
    const d = dx * dx + dy * dy;
    if (d <= bestDistance && layerVisible(v.layer)) { best = v; bestDistance = d; }
  }
  if (best) {
    $('hover').textContent = `${best.layer} vertex (${best.ex}, ${best.ey})`;
  } else if (state.bounds) {
    const [x, y] = toWorld(sx, sy);
    $('hover').textContent = `(${x.toPrecision(6)}, ${y.toPrecision(6)})`;
  }
}

// ---- Inputs ----

function setInput(which, name, text) {
  state.inputs[which] = { name, text };
  $('name-' + which).textContent = name;
  $('error-' + which).textContent = '';
  if (state.inputs.p && state.inputs.q) run();
}

function setupInput(which) {
  const drop = $('drop-' + which);
  const readFile = (file) => file.text().then((text) => setInput(which, file.name, text));
  $('file-' + which).addEventListener('change', (e) => {
    if (e.target.files.length) readFile(e.target.files[0]);
  });
  drop.addEventListener('dragover', (e) => { e.preventDefault(); drop.classList.add('over'); });
  drop.addEventListener('dragleave', () => drop.classList.remove('over'));
  drop.addEventListener('drop', (e) => {
    e.preventDefault();
    drop.classList.remove('over');
    if (e.dataTransfer.files.length) readFile(e.dataTransfer.files[0]);
  });
  $('example-' + which).addEventListener('change', async (e) => {
    const name = e.target.value;
    if (!name) return;
    const response = await fetch('/assets/examples/' + encodeURIComponent(name));
    setInput(which, name, await response.text());
  });
}

function fillSelect(id, names, first) {
  const select = $(id);
  for (const name of [first, ...names].filter((n) => n !== null)) {
    const option = document.createElement('option');
    option.value = name === first && first !== 'auto' ? '' : name;
    option.textContent = name;
    select.appendChild(option);
  }
}

async function loadChoices() {
  const [examples, options] = await Promise.all([
    fetch('/api/examples').then((r) => r.json()),
    fetch('/api/options').then((r) => r.json()),
  ]);
  for (const which of ['p', 'q']) fillSelect('example-' + which, examples.examples, null);
  fillSelect('method', options.methods.filter((m) => m !== 'auto'), 'auto');
  fillSelect('decomposition-p', options.decompositions, '(default)');
  fillSelect('decomposition-q', options.decompositions, '(default)');
  fillSelect('union', options.unions, '(default)');
}

// ---- Running the sum ----

function requestOptions() {
  const options = { method: $('method').value, tight: $('tight').checked, details: true };
  for (const key of ['decomposition-p', 'decomposition-q', 'union'])
    if ($(key).value) options[key] = $(key).value;
  return options;
}

function showError(body) {
  const message = body.error + (body.exit_code !== undefined ? ` (the CLI's exit status ${body.exit_code})` : '');
  const { p, q } = state.inputs;
  let where = 'error-run';
  if (body.file && p && q && p.name !== q.name) {
    if (body.file === p.name) where = 'error-p';
    else if (body.file === q.name) where = 'error-q';
  }
  $(where).textContent = message;
}

async function run() {
  const { p, q } = state.inputs;
  if (!p || !q) {
    $('error-run').textContent = 'load P and Q first';
    return;
  }
  if (state.request) state.request.abort();
  const controller = new AbortController();
  state.request = controller;
  for (const id of ['error-p', 'error-q', 'error-run', 'notes']) $(id).textContent = '';
  $('busy').hidden = false;
  $('run').disabled = true;
  const started = performance.now();
  try {
    const response = await fetch('/api/sum', {
      method: 'POST',
      headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify({ inputs: [p, q], options: requestOptions() }),
      signal: controller.signal,
    });
    const text = await response.text();
    let body;
    try {
      body = JSON.parse(text);
    } catch (e) {
      body = { error: `the server answered ${response.status} with no JSON` };
    }
    if (!response.ok) {
      clearResult();
      showError(body);
      return;
    }
    state.resultText = text;
    $('notes').textContent = ((body.details && body.details.notes) || []).map((n) => 'note: ' + n).join('\n');
    showStats(body, performance.now() - started);
    draw(body);
    $('export-svg').disabled = $('export-json').disabled = false;
  } catch (e) {
    if (e.name !== 'AbortError') $('error-run').textContent = 'request failed: ' + e.message;
  } finally {
    if (state.request === controller) {
      state.request = null;
      $('busy').hidden = true;
      $('run').disabled = false;
    }
  }
}

function clearResult() {
  state.resultText = '';
  $('world').replaceChildren();
  state.vertices = [];
  state.bounds = null;
  for (const td of document.querySelectorAll('#stats td, #layers .count')) td.textContent = '';
  $('export-svg').disabled = $('export-json').disabled = true;
}

function showStats(result, requestMs) {
  const s = result.stats;
  const ms = (v) => (Math.round(v * 1000) / 1000).toString();
  $('stat-area').textContent = result.area;
  $('stat-area-approx').textContent = String(Number(toNumber(result.area).toPrecision(12)));
  $('stat-vertices').textContent = s.output_vertices;
  $('stat-polygons').textContent = `${result.polygons.length} / ${s.holes}`;
  const decompositions = s.decomposition_p_run ? ` (${s.decomposition_p_run} / ${s.decomposition_q_run})` : '';
  $('stat-method').textContent = `${s.method_run}${decompositions}, ${s.path} path`;
  $('stat-pieces').textContent = `${s.pieces_p} / ${s.pieces_q}`;
  $('stat-convex-sums').textContent = s.convex_sums;
  $('stat-arrangement').textContent = `${s.arrangement_vertices} / ${s.arrangement_edges} / ${s.arrangement_faces}`;
  $('stat-tight').textContent = result.tight ? `${result.tight.points.length} / ${result.tight.segments.length}` : 'not asked';
  $('stat-times').textContent = [s.ms_decompose, s.ms_convex_sums, s.ms_union, s.ms_tight].map(ms).join(' / ');
  $('stat-request').textContent = ms(requestMs);
}

// ---- Export ----

function download(name, type, text) {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

function exportSvg() {
  const svg = $('view');
  const copy = svg.cloneNode(true);
  copy.setAttribute('xmlns', SVG_NS);
  copy.setAttribute('width', svg.clientWidth);
  copy.setAttribute('height', svg.clientHeight);
  copy.insertBefore(element('rect', { width: '100%', height: '100%', fill: '#fff' }), copy.firstChild);
  download('msum-view.svg', 'image/svg+xml', new XMLSerializer().serializeToString(copy));
}

// ---- Start ----

function main() {
  setupView();
  setupInput('p');
  setupInput('q');
  $('run').addEventListener('click', run);
  for (const id of ['method', 'decomposition-p', 'decomposition-q', 'union', 'tight'])
    $(id).addEventListener('change', () => { if (state.inputs.p && state.inputs.q) run(); });
  for (const box of document.querySelectorAll('#layers input')) box.addEventListener('change', applyLayers);
  $('export-svg').addEventListener('click', exportSvg);
  $('export-json').addEventListener('click', () => download('msum-sum.json', 'application/json', state.resultText));
  window.addEventListener('resize', fit);
  loadChoices().catch((e) => { $('error-run').textContent = 'cannot reach the server: ' + e.message; });
}

main();
