// SPDX-License-Identifier: Apache-2.0
// One drawing of a sum result in an SVG element (layers, hover, overlay): the page has one, or two
// side by side when comparing; they share one pan and zoom (the `camera`).
'use strict';

const SVG_NS = 'http://www.w3.org/2000/svg';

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

function svgElement(name, attributes) {
  const e = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attributes)) e.setAttribute(k, v);
  return e;
}

const LAYER_STYLE = {
  'sum': { fill: '#f4a261', 'fill-opacity': '0.45', stroke: '#9a4a12', 'stroke-width': '1.5' },
  'arrangement': { fill: 'none', stroke: '#777', 'stroke-width': '0.6', 'stroke-opacity': '0.8' },
  'pieces-p': { fill: '#3a6fd8', 'fill-opacity': '0.08', stroke: '#3a6fd8', 'stroke-width': '0.8', 'stroke-dasharray': '4 2' },
  'pieces-q': { fill: '#2a9d4a', 'fill-opacity': '0.08', stroke: '#2a9d4a', 'stroke-width': '0.8', 'stroke-dasharray': '4 2' },
  'p': { fill: '#3a6fd8', 'fill-opacity': '0.25', stroke: '#1d3f8a', 'stroke-width': '1.5' },
  'q': { fill: '#2a9d4a', 'fill-opacity': '0.25', stroke: '#17602c', 'stroke-width': '1.5' },
  'tight': { fill: 'none', stroke: '#d00', 'stroke-width': '4', 'stroke-linecap': 'round' },
};
const LAYER_ORDER = ['sum', 'arrangement', 'pieces-p', 'pieces-q', 'p', 'q', 'tight'];

// The pan and zoom every view shows: screen = (k x + tx, -k y + ty).
const camera = { k: 1, tx: 0, ty: 0, listeners: [] };

function cameraChanged() {
  for (const f of camera.listeners) f();
}

function toWorld(sx, sy) {
  return [(sx - camera.tx) / camera.k, (camera.ty - sy) / camera.k];
}

function toScreen(x, y) {
  return [camera.k * x + camera.tx, -camera.k * y + camera.ty];
}

// Fits the box b = {x0, y0, x1, y1} into an element of w by h pixels.
function fitCamera(b, w, h) {
  const bw = Math.max(b.x1 - b.x0, 1e-12), bh = Math.max(b.y1 - b.y0, 1e-12);
  camera.k = 0.9 * Math.min(w / bw, h / bh);
  camera.tx = w / 2 - camera.k * (b.x0 + b.x1) / 2;
  camera.ty = h / 2 + camera.k * (b.y0 + b.y1) / 2;
  cameraChanged();
}

class View {
  // svg: the SVG element; worldId: its drawing group's id; hoverBox: where hover text goes;
  // layerVisible(name): the layer checkboxes.
  constructor(svg, worldId, hoverBox, layerVisible) {
    this.svg = svg;
    this.hoverBox = hoverBox;
    this.layerVisible = layerVisible;
    this.world = svgElement('g', { id: worldId });
    this.overlay = svgElement('g', { class: 'overlay' });  // screen coordinates (the editor's)
    svg.replaceChildren(this.world, this.overlay);
    this.vertices = [];  // {x, y, ex, ey, layer} for hover
    this.bounds = null;
    camera.listeners.push(() => this.applyCamera());
    this.applyCamera();
  }

  applyCamera() {
    this.world.setAttribute('transform', `matrix(${camera.k} 0 0 ${-camera.k} ${camera.tx} ${camera.ty})`);
  }

  extend(x, y) {
    const b = this.bounds || (this.bounds = { x0: x, y0: y, x1: x, y1: y });
    b.x0 = Math.min(b.x0, x); b.y0 = Math.min(b.y0, y);
    b.x1 = Math.max(b.x1, x); b.y1 = Math.max(b.y1, y);
  }

  ringPath(ring, layer) {
    let d = '';
    ring.forEach(([ex, ey], i) => {
      const x = toNumber(ex), y = toNumber(ey);
      this.vertices.push({ x, y, ex, ey, layer });
      this.extend(x, y);
      d += (i === 0 ? 'M' : 'L') + x + ' ' + y + ' ';
    });
    return d + 'Z ';
  }

  path(d, layer) {
    return svgElement('path', { d, 'fill-rule': 'evenodd', 'vector-effect': 'non-scaling-stroke', ...LAYER_STYLE[layer] });
  }

  drawPolygons(group, polygons, layer) {
    for (const polygon of polygons) {
      if (polygon.outer.length < 3) {
        // A point or a segment operand (msum sum takes them): a dot or a thick line.
        let d = this.ringPath(polygon.outer, layer).replace(/Z $/, polygon.outer.length === 1 ? 'l0 0 ' : '');
        const line = this.path(d, layer);
        line.setAttribute('stroke-width', '5');
        line.setAttribute('stroke-linecap', 'round');
        line.setAttribute('fill', 'none');
        line.setAttribute('data-operand', polygon.outer.length === 1 ? 'point' : 'segment');
        group.appendChild(line);
        continue;
      }
      let d = this.ringPath(polygon.outer, layer);
      for (const hole of polygon.holes) d += this.ringPath(hole, layer);
      group.appendChild(this.path(d, layer));
    }
  }

  drawRings(group, rings, layer) {
    for (const ring of rings) group.appendChild(this.path(this.ringPath(ring, layer), layer));
  }

  drawSegments(group, segments, layer) {
    let d = '';
    for (const [[ax, ay], [bx, by]] of segments) {
      const a = [toNumber(ax), toNumber(ay)], b = [toNumber(bx), toNumber(by)];
      this.extend(a[0], a[1]); this.extend(b[0], b[1]);
      d += 'M' + a[0] + ' ' + a[1] + ' L' + b[0] + ' ' + b[1] + ' ';
    }
    if (d) group.appendChild(this.path(d, layer));
  }

  drawTight(group, tight) {
    this.drawSegments(group, tight.segments, 'tight');
    let d = '';
    for (const [ex, ey] of tight.points) {
      const x = toNumber(ex), y = toNumber(ey);
      this.vertices.push({ x, y, ex, ey, layer: 'tight point' });
      d += 'M' + x + ' ' + y + ' l0 0 ';  // a zero-length segment with round caps: a dot
    }
    if (d) group.appendChild(this.path(d, 'tight'));
  }

  clear() {
    this.world.replaceChildren();
    this.vertices = [];
    this.bounds = null;
  }

  // Draws a 200 answer of /api/sum with details; returns the count of each layer.
  draw(result) {
    this.clear();
    const groups = {};
    for (const layer of LAYER_ORDER) {
      groups[layer] = svgElement('g', { 'data-layer': layer });
      this.world.appendChild(groups[layer]);
    }
    const details = result.details || {};
    this.drawPolygons(groups['sum'], result.polygons, 'sum');
    this.drawSegments(groups['arrangement'], details.arrangement_edges || [], 'arrangement');
    this.drawRings(groups['pieces-p'], details.pieces_p || [], 'pieces-p');
    this.drawRings(groups['pieces-q'], details.pieces_q || [], 'pieces-q');
    this.drawPolygons(groups['p'], details.p || [], 'p');
    this.drawPolygons(groups['q'], details.q || [], 'q');
    if (result.tight) this.drawTight(groups['tight'], result.tight);
    this.applyLayers();
    return {
      'sum': result.polygons.length, 'arrangement': (details.arrangement_edges || []).length,
      'pieces-p': (details.pieces_p || []).length, 'pieces-q': (details.pieces_q || []).length,
      'p': (details.p || []).length, 'q': (details.q || []).length,
      'tight': result.tight ? result.tight.points.length + result.tight.segments.length : 0,
    };
  }

  applyLayers() {
    for (const g of this.world.querySelectorAll('g[data-layer]'))
      g.setAttribute('display', this.layerVisible(g.dataset.layer) ? 'inline' : 'none');
  }

  // The nearest visible vertex within 8 pixels, told exactly; else the pointer, approximately.
  hover(sx, sy) {
    let best = null, bestDistance = 64;
    for (const v of this.vertices) {
      const [vx, vy] = toScreen(v.x, v.y);
      const d = (vx - sx) * (vx - sx) + (vy - sy) * (vy - sy);
      const layer = v.layer === 'tight point' ? 'tight' : v.layer;
      if (d <= bestDistance && this.layerVisible(layer)) { best = v; bestDistance = d; }
    }
    if (best) {
      this.hoverBox.textContent = `${best.layer} vertex (${best.ex}, ${best.ey})`;
    } else {
      const [x, y] = toWorld(sx, sy);
      this.hoverBox.textContent = `(${x.toPrecision(6)}, ${y.toPrecision(6)})`;
    }
  }
}
