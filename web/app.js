// SPDX-License-Identifier: Apache-2.0
// msum serve's page: loads or draws P and Q, asks POST /api/sum for the sum with details (twice,
// side by side, when comparing), draws the layers (pan, zoom, hover), shows the statistics,
// exports the view as SVG and the result as JSON.
'use strict';

const $ = (id) => document.getElementById(id);

const state = {
  inputs: { p: null, q: null },  // {name, text, feature}
  collections: { p: null, q: null },  // the features of a GeoJSON FeatureCollection input (names only)
  resultText: '',                // the API's exact JSON (of view A), as received
  requests: [],                  // AbortControllers of the running requests
};

const layerVisible = (name) => {
  const box = document.querySelector('#layers input[data-layer="' + name + '"]');
  return !box || box.checked;
};
const views = [
  new View($('view'), 'world', $('hover'), layerVisible),
  new View($('view-b'), 'world-b', $('hover-b'), layerVisible),
];
const editor = new Editor(views[0], (which, name, text) => setInput(which, name, text, 'drawing'), showEditorState);

function comparing() { return $('compare').checked; }

function applyLayers() {
  for (const v of views) v.applyLayers();
}

function fit() {
  const boxes = views.map((v) => v.bounds).filter((b) => b);
  const svg = views[0].svg;
  const w = svg.clientWidth || 800, h = svg.clientHeight || 600;
  if (!boxes.length) {
    if (editor.active) {
      const s = 10 * Math.pow(10, editor.exponent);
      fitCamera({ x0: -s, y0: -s, x1: s, y1: s }, w, h);  // the origin in the middle
    }
    return;
  }
  fitCamera({
    x0: Math.min(...boxes.map((b) => b.x0)), y0: Math.min(...boxes.map((b) => b.y0)),
    x1: Math.max(...boxes.map((b) => b.x1)), y1: Math.max(...boxes.map((b) => b.y1)),
  }, w, h);
}

// ---- Pan, zoom, hover, and the editor's clicks and drags ----

function setupPointer(view) {
  const svg = view.svg;
  let press = null;  // {x, y, moved, panning}
  const local = (e) => {
    const r = svg.getBoundingClientRect();
    return [e.clientX - r.left, e.clientY - r.top];
  };
  svg.addEventListener('mousedown', (e) => {
    if (e.button !== 0) return;
    const [sx, sy] = local(e);
    const grabbed = view === views[0] && editor.grab(sx, sy);
    press = { x: e.clientX, y: e.clientY, moved: false, panning: !grabbed };
    if (!grabbed) svg.classList.add('panning');
  });
  window.addEventListener('mouseup', (e) => {
    if (!press) return;
    const [sx, sy] = local(e);
    if (!press.panning) editor.drop();  // a vertex pressed: moved, or let go where it was
    if (!press.moved && view === views[0] && editor.active) editor.click(sx, sy, e.shiftKey);
    press = null;
    svg.classList.remove('panning');
  });
  svg.addEventListener('mousemove', (e) => {
    const [sx, sy] = local(e);
    if (press) {
      if (Math.abs(e.clientX - press.x) + Math.abs(e.clientY - press.y) > 3) press.moved = true;
      if (!press.panning) {
        editor.drag(sx, sy);
      } else if (press.moved) {
        camera.tx += e.clientX - press.x;
        camera.ty += e.clientY - press.y;
        press.x = e.clientX;
        press.y = e.clientY;
        cameraChanged();
      }
    }
    view.hover(sx, sy);
  });
  svg.addEventListener('mouseleave', () => { view.hoverBox.textContent = ''; });
  svg.addEventListener('wheel', (e) => {
    e.preventDefault();
    const [sx, sy] = local(e);
    const [wx, wy] = toWorld(sx, sy);
    camera.k *= Math.exp(-e.deltaY * 0.0015);
    camera.tx = sx - camera.k * wx;
    camera.ty = sy + camera.k * wy;
    cameraChanged();
  }, { passive: false });
  svg.addEventListener('dblclick', () => { if (!editor.active) fit(); });
}

// ---- Drawing ----

function showEditorState() {
  const active = editor.active;
  $('editor-bar').hidden = !active;
  $('editor-status').textContent = editor.status();
  for (const which of ['p', 'q']) {
    const button = $('draw-' + which);
    button.textContent = editor.which === which ? 'done drawing' : editor.rings[which] ? 'edit drawing' : 'draw';
  }
  $('view-box').classList.toggle('drawing', active);
}

function toggleDrawing(which) {
  if (editor.which === which) {
    editor.finish();
    fit();
    return;
  }
  if (editor.active) editor.finish();
  editor.start(which);
  if (!editor.ring.points.length && !views[0].bounds) fit();
}

function setupEditor() {
  for (const which of ['p', 'q']) $('draw-' + which).addEventListener('click', () => toggleDrawing(which));
  $('editor-close').addEventListener('click', () => editor.close());
  $('editor-undo').addEventListener('click', () => editor.undo());
  $('editor-clear').addEventListener('click', () => editor.clear());
  $('editor-done').addEventListener('click', () => { editor.finish(); fit(); });
  $('editor-grid').addEventListener('change', (e) => {
    editor.exponent = Number(e.target.value);
    editor.render();
  });
  window.addEventListener('keydown', (e) => {
    if (!editor.active || e.target.tagName === 'INPUT' || e.target.tagName === 'SELECT') return;
    // preventDefault: Enter must not also press the focused button ("draw" toggles the editor)
    if (e.key === 'Enter') { e.preventDefault(); editor.close(); }
    else if (e.key === 'Escape') { e.preventDefault(); editor.finish(); fit(); }
    else if ((e.ctrlKey || e.metaKey) && e.key === 'z') { e.preventDefault(); editor.undo(); }
  });
}

// ---- Inputs ----

// The features of a FeatureCollection text, for the selector (properties only; the geometry is
// read exactly by the server); null when the text is not one.
function featuresOf(name, text) {
  if (!/\.(geo)?json$/i.test(name)) return null;
  let root;
  try {
    root = JSON.parse(text);
  } catch (e) {
    return null;  // the server will say what is wrong
  }
  if (!root || root.type !== 'FeatureCollection' || !Array.isArray(root.features)) return null;
  return root.features.map((f, i) => {
    const props = (f && f.properties) || {};
    const key = ['name', 'NAME', 'ADMIN', 'name_en', 'iso_a3', 'ISO_A3', 'id'].find((k) => typeof props[k] === 'string');
    return key ? `${i}: ${props[key]}` : `${i}`;
  });
}

function showFeatures(which) {
  const features = state.collections[which];
  const select = $('feature-' + which);
  select.replaceChildren();
  $('features-' + which).hidden = !features || features.length < 2;
  if (!features) return;
  features.forEach((label, i) => {
    const option = document.createElement('option');
    option.value = String(i);
    option.textContent = label;
    select.appendChild(option);
  });
}

// source: 'file', 'example' or 'drawing' (the editor then keeps the ring; loading one ends that).
function setInput(which, name, text, source) {
  const drawn = source === 'drawing';
  if (!drawn) {
    if (editor.which === which) editor.finish();
    editor.rings[which] = null;
    showEditorState();
  }
  // the other sources of this input no longer show what P or Q is
  if (source !== 'file') $('file-' + which).value = '';
  if (source !== 'example') $('example-' + which).value = '';
  state.inputs[which] = { name, text };
  state.collections[which] = drawn ? null : featuresOf(name, text);
  showFeatures(which);
  $('name-' + which).textContent = name;
  $('error-' + which).textContent = '';
  if (state.inputs.p && state.inputs.q) run();
}

function setupInput(which) {
  const drop = $('drop-' + which);
  const readFile = (file) => file.text().then((text) => setInput(which, file.name, text, 'file'));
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
    setInput(which, name, await response.text(), 'example');
  });
  $('feature-' + which).addEventListener('change', () => { if (state.inputs.p && state.inputs.q) run(); });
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
  for (const suffix of ['', '-b']) {
    fillSelect('method' + suffix, options.methods.filter((m) => m !== 'auto'), 'auto');
    fillSelect('decomposition-p' + suffix, options.decompositions, '(default)');
    fillSelect('decomposition-q' + suffix, options.decompositions, '(default)');
    fillSelect('union' + suffix, options.unions, '(default)');
  }
}

// ---- Running the sum ----

// The options of view A (suffix '') or B ('-b').
function requestOptions(suffix) {
  const options = { method: $('method' + suffix).value, tight: $('tight').checked, details: true };
  for (const key of ['decomposition-p', 'decomposition-q', 'union'])
    if ($(key + suffix).value) options[key] = $(key + suffix).value;
  return options;
}

function requestInputs() {
  return ['p', 'q'].map((which) => {
    const input = { name: state.inputs[which].name, text: state.inputs[which].text };
    if (state.collections[which]) input.feature = Number($('feature-' + which).value || 0);
    return input;
  });
}

// prefix: which view's request failed, while comparing ('' otherwise).
function showError(body, where, prefix) {
  const message = prefix + body.error + (body.exit_code !== undefined ? ` (the CLI's exit status ${body.exit_code})` : '');
  const { p, q } = state.inputs;
  if (body.file && p && q && p.name !== q.name) {
    if (body.file === p.name) where = 'error-p';
    else if (body.file === q.name) where = 'error-q';
  }
  $(where).textContent = ($(where).textContent ? $(where).textContent + '\n' : '') + message;
}

// One request; resolves to {ok, status, body, text, ms} (null when cancelled).
async function postSum(options, controller) {
  const started = performance.now();
  const response = await fetch('/api/sum', {
    method: 'POST',
    headers: { 'Content-Type': 'application/json' },
    body: JSON.stringify({ inputs: requestInputs(), options }),
    signal: controller.signal,
  });
  const text = await response.text();
  let body;
  try {
    body = JSON.parse(text);
  } catch (e) {
    body = { error: `the server answered ${response.status} with no JSON` };
  }
  return { ok: response.ok, body, text, ms: performance.now() - started };
}

async function run() {
  const { p, q } = state.inputs;
  if (!p || !q) {
    $('error-run').textContent = 'load or draw P and Q first';
    return;
  }
  for (const r of state.requests) r.abort();
  const controllers = (comparing() ? [0, 1] : [0]).map(() => new AbortController());
  state.requests = controllers;
  for (const id of ['error-p', 'error-q', 'error-run', 'error-b', 'notes']) $(id).textContent = '';
  $('busy').hidden = false;
  $('run').disabled = true;
  try {
    const answers = await Promise.all(controllers.map((c, i) => postSum(requestOptions(i === 0 ? '' : '-b'), c)));
    if (state.requests !== controllers) return;  // a newer run replaced this one
    clearResult();
    const [a, b] = answers;
    // an error both views share is shown once; one of the right view's alone says so
    if (!a.ok) showError(a.body, 'error-run', b && (b.ok || b.body.error !== a.body.error) ? 'left view: ' : '');
    if (b && !b.ok && (a.ok || b.body.error !== a.body.error)) showError(b.body, 'error-b', 'right view: ');
    if (!a.ok && (!b || !b.ok)) return;
    const counts = views.map(() => null);
    answers.forEach((answer, i) => {
      if (answer.ok) counts[i] = views[i].draw(answer.body);
      showCaption(i === 0 ? 'caption-a' : 'caption-b', answer);
    });
    if (a.ok) {
      state.resultText = a.text;
      $('notes').textContent = ((a.body.details && a.body.details.notes) || []).map((n) => 'note: ' + n).join('\n');
      showStats(a.body, a.ms);
      $('export-svg').disabled = $('export-json').disabled = false;
    }
    // "(n)", or "(left / right)" while comparing ("-" for a view whose request failed)
    for (const span of document.querySelectorAll('#layers .count')) {
      const key = span.dataset.count;
      span.textContent = '(' + counts.slice(0, answers.length).map((c) => (c ? c[key] : '-')).join(' / ') + ')';
    }
    if (!editor.active) fit();
  } catch (e) {
    if (e.name !== 'AbortError') $('error-run').textContent = 'request failed: ' + e.message;
  } finally {
    if (state.requests === controllers) {
      state.requests = [];
      $('busy').hidden = true;
      $('run').disabled = false;
    }
  }
}

function clearResult() {
  state.resultText = '';
  for (const v of views) v.clear();
  for (const td of document.querySelectorAll('#stats td, #layers .count, .caption td')) td.textContent = '';
  $('export-svg').disabled = $('export-json').disabled = true;
}

const ms = (v) => (Math.round(v * 1000) / 1000).toString();

function methodText(s) {
  const decompositions = s.decomposition_p_run ? ` (${s.decomposition_p_run} / ${s.decomposition_q_run})` : '';
  return `${s.method_run}${decompositions}, ${s.path} path`;
}

function showStats(result, requestMs) {
  const s = result.stats;
  $('stat-area').textContent = result.area;
  $('stat-area-approx').textContent = String(Number(toNumber(result.area).toPrecision(12)));
  $('stat-vertices').textContent = s.output_vertices;
  $('stat-polygons').textContent = `${result.polygons.length} / ${s.holes}`;
  $('stat-method').textContent = methodText(s);
  $('stat-pieces').textContent = `${s.pieces_p} / ${s.pieces_q}`;
  $('stat-convex-sums').textContent = s.convex_sums;
  $('stat-arrangement').textContent = `${s.arrangement_vertices} / ${s.arrangement_edges} / ${s.arrangement_faces}`;
  $('stat-tight').textContent = result.tight ? `${result.tight.points.length} / ${result.tight.segments.length}` : 'not asked';
  $('stat-times').textContent = [s.ms_decompose, s.ms_convex_sums, s.ms_union, s.ms_tight].map(ms).join(' / ');
  $('stat-request').textContent = ms(requestMs);
}

// The summary over view A or B while comparing: what ran and what it built.
function showCaption(id, answer) {
  const cells = {};
  for (const td of document.querySelectorAll(`#${id} td[data-stat]`)) cells[td.dataset.stat] = td;
  if (!answer.ok) {
    cells.method.textContent = 'error: see the panel';
    return;
  }
  const s = answer.body.stats;
  cells.method.textContent = methodText(s);
  cells.pieces.textContent = `${s.pieces_p} / ${s.pieces_q}`;
  cells['convex-sums'].textContent = s.convex_sums;
  cells.arrangement.textContent = `${s.arrangement_vertices} / ${s.arrangement_edges} / ${s.arrangement_faces}`;
  cells.area.textContent = answer.body.area;
  cells.times.textContent = [s.ms_decompose, s.ms_convex_sums, s.ms_union].map(ms).join(' / ');
  cells.request.textContent = ms(answer.ms);
}

function setCompare() {
  const on = comparing();
  $('view-box').classList.toggle('split', on);
  $('pane-b').hidden = !on;
  $('compare-options').hidden = !on;
  for (const id of ['caption-a', 'caption-b']) $(id).hidden = !on;
  views[1].clear();
  // the panes changed size: keep the picture in the left one
  requestAnimationFrame(() => {
    if (state.inputs.p && state.inputs.q) run();
    else fit();
  });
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
  for (const g of copy.querySelectorAll('.overlay')) g.remove();  // the editor's grid and handles
  copy.setAttribute('xmlns', SVG_NS);
  copy.setAttribute('width', svg.clientWidth);
  copy.setAttribute('height', svg.clientHeight);
  copy.insertBefore(svgElement('rect', { width: '100%', height: '100%', fill: '#fff' }), copy.firstChild);
  download('msum-view.svg', 'image/svg+xml', new XMLSerializer().serializeToString(copy));
}

// ---- Start ----

function main() {
  for (const v of views) setupPointer(v);
  setupInput('p');
  setupInput('q');
  setupEditor();
  $('run').addEventListener('click', run);
  const rerun = () => { if (state.inputs.p && state.inputs.q) run(); };
  for (const suffix of ['', '-b'])
    for (const id of ['method', 'decomposition-p', 'decomposition-q', 'union'])
      $(id + suffix).addEventListener('change', rerun);
  $('tight').addEventListener('change', rerun);
  $('compare').addEventListener('change', setCompare);
  for (const box of document.querySelectorAll('#layers input')) box.addEventListener('change', applyLayers);
  $('export-svg').addEventListener('click', exportSvg);
  $('export-json').addEventListener('click', () => download('msum-sum.json', 'application/json', state.resultText));
  window.addEventListener('resize', fit);
  loadChoices().catch((e) => { $('error-run').textContent = 'cannot reach the server: ' + e.message; });
}

main();
