// SPDX-License-Identifier: Apache-2.0
// Drawing and editing P or Q on the page: click to add vertices on the grid, close the ring, drag,
// insert and delete vertices, undo; the ring becomes WKT text with exact decimal coordinates.
'use strict';

// "m × 10^e" written exactly as a decimal ("-12", "1.5", "0.03", "300").
function decimalString(m, e) {
  const negative = m < 0;
  let digits = String(Math.abs(m));
  if (e >= 0) {
    digits = m === 0 ? '0' : digits + '0'.repeat(e);
  } else {
    digits = digits.padStart(-e + 1, '0');
    const point = digits.length + e;
    digits = (digits.slice(0, point) + '.' + digits.slice(point)).replace(/\.?0+$/, '');
  }
  return (negative && digits !== '0' ? '-' : '') + digits;
}

class Editor {
  // view: the main View (its overlay shows the ring); onChange(which, name, text): a closed ring
  // was made or changed; onState(): the toolbar should be redrawn.
  constructor(view, onChange, onState) {
    this.view = view;
    this.onChange = onChange;
    this.onState = onState;
    this.which = null;    // 'p' or 'q' while editing
    this.rings = { p: null, q: null };  // per input: {points: [{mx, my, e}], closed}
    this.history = [];    // earlier states of the ring being edited (JSON), for undo
    this.exponent = 0;    // the grid step is 10^exponent
    this.dragging = null; // index of the vertex being dragged
    camera.listeners.push(() => this.render());
  }

  get ring() { return this.which ? this.rings[this.which] : null; }
  get active() { return this.which !== null; }

  start(which) {
    this.which = which;
    if (!this.rings[which]) this.rings[which] = { points: [], closed: false };
    this.history = [];
    this.render();
    this.onState();
  }

  finish() {
    this.which = null;
    this.dragging = null;
    this.render();
    this.onState();
  }

  // The polygon as WKT (the first vertex repeated at the end, as WKT closes rings).
  text(which) {
    const ring = this.rings[which];
    const coords = ring.points.map((p) => decimalString(p.mx, p.e) + ' ' + decimalString(p.my, p.e));
    return 'POLYGON ((' + coords.concat([coords[0]]).join(', ') + '))\n';
  }

  xy(p) { return [p.mx * Math.pow(10, p.e), p.my * Math.pow(10, p.e)]; }

  // The grid point nearest the screen point (sx, sy).
  snap(sx, sy) {
    const [x, y] = toWorld(sx, sy);
    const step = Math.pow(10, this.exponent);
    return { mx: Math.round(x / step), my: Math.round(y / step), e: this.exponent };
  }

  // Index of the ring's vertex within 8 pixels of (sx, sy), or -1.
  vertexAt(sx, sy) {
    const ring = this.ring;
    if (!ring) return -1;
    let best = -1, bestDistance = 64;
    ring.points.forEach((p, i) => {
      const [vx, vy] = toScreen(...this.xy(p));
      const d = (vx - sx) * (vx - sx) + (vy - sy) * (vy - sy);
      if (d <= bestDistance) { best = i; bestDistance = d; }
    });
    return best;
  }

  // Index i of the edge i -> i+1 within 6 pixels of (sx, sy), or -1.
  edgeAt(sx, sy) {
    const ring = this.ring;
    if (!ring || !ring.closed) return -1;
    const n = ring.points.length;
    for (let i = 0; i < n; ++i) {
      const [ax, ay] = toScreen(...this.xy(ring.points[i]));
      const [bx, by] = toScreen(...this.xy(ring.points[(i + 1) % n]));
      const dx = bx - ax, dy = by - ay, length2 = dx * dx + dy * dy;
      if (length2 === 0) continue;
      const t = ((sx - ax) * dx + (sy - ay) * dy) / length2;
      if (t <= 0 || t >= 1) continue;
      const px = ax + t * dx - sx, py = ay + t * dy - sy;
      if (px * px + py * py <= 36) return i;
    }
    return -1;
  }

  remember() {
    this.history.push(JSON.stringify(this.ring));
    if (this.history.length > 200) this.history.shift();
  }

  changed() {
    this.render();
    this.onState();
    const ring = this.ring;
    if (ring.closed && ring.points.length >= 3) this.onChange(this.which, `drawn-${this.which}.wkt`, this.text(this.which));
  }

  undo() {
    if (!this.active || this.history.length === 0) return;
    this.rings[this.which] = JSON.parse(this.history.pop());
    this.changed();
  }

  clear() {
    if (!this.active) return;
    this.remember();
    this.rings[this.which] = { points: [], closed: false };
    this.changed();
  }

  close() {
    const ring = this.ring;
    if (!ring || ring.closed || ring.points.length < 3) return;
    this.remember();
    ring.closed = true;
    this.changed();
  }

  // A click (no drag) at (sx, sy); shift: delete the vertex there.
  click(sx, sy, shift) {
    const ring = this.ring;
    const at = this.vertexAt(sx, sy);
    if (shift) {
      if (at < 0) return;
      this.remember();
      ring.points.splice(at, 1);
      if (ring.points.length < 3) ring.closed = false;
      this.changed();
      return;
    }
    if (!ring.closed) {
      if (at === 0 && ring.points.length >= 3) {
        this.close();
        return;
      }
      if (at >= 0) return;  // a vertex is there already
      this.remember();
      ring.points.push(this.snap(sx, sy));
      this.changed();
      return;
    }
    const edge = this.edgeAt(sx, sy);
    if (at < 0 && edge >= 0) {
      this.remember();
      ring.points.splice(edge + 1, 0, this.snap(sx, sy));
      this.changed();
    }
  }

  // Mouse down at (sx, sy): true when it grabs a vertex (the view must not pan).
  grab(sx, sy) {
    if (!this.active) return false;
    const at = this.vertexAt(sx, sy);
    if (at < 0) return false;
    this.remember();
    this.dragging = at;
    this.moved = false;
    return true;
  }

  drag(sx, sy) {
    const p = this.snap(sx, sy);
    const old = this.ring.points[this.dragging];
    if (old.mx * Math.pow(10, old.e) === p.mx * Math.pow(10, p.e) && old.my * Math.pow(10, old.e) === p.my * Math.pow(10, p.e)) return;
    this.ring.points[this.dragging] = p;
    this.moved = true;
    this.render();
  }

  drop() {
    if (this.dragging === null) return;
    this.dragging = null;
    if (this.moved) this.changed();
    else this.history.pop();  // a press without a move changed nothing
  }

  // The grid, the ring and its handles, in the view's overlay (screen coordinates).
  render() {
    const overlay = this.view.overlay;
    overlay.replaceChildren();
    if (!this.active) return;
    const w = this.view.svg.clientWidth || 800, h = this.view.svg.clientHeight || 600;
    let step = Math.pow(10, this.exponent);
    while (step * camera.k < 8) step *= 10;
    const [x0, y1] = toWorld(0, 0), [x1, y0] = toWorld(w, h);
    let d = '';
    for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) {
      const [sx] = toScreen(x, 0);
      d += `M${sx} 0 V${h} `;
    }
    for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) {
      const [, sy] = toScreen(0, y);
      d += `M0 ${sy} H${w} `;
    }
    overlay.appendChild(svgElement('path', { d, class: 'grid' }));
    const ring = this.ring;
    const screen = ring.points.map((p) => toScreen(...this.xy(p)));
    if (screen.length) {
      const points = screen.map(([x, y]) => x + ',' + y).join(' ');
      overlay.appendChild(svgElement(ring.closed ? 'polygon' : 'polyline', { points, class: 'drawn drawn-' + this.which }));
    }
    screen.forEach(([x, y], i) => {
      overlay.appendChild(svgElement('circle', { cx: x, cy: y, r: i === 0 && !ring.closed ? 6 : 4, class: 'handle', 'data-vertex': i }));
    });
  }

  // What the toolbar says.
  status() {
    const ring = this.ring;
    if (!ring) return '';
    const n = ring.points.length;
    const what = ring.closed ? `closed ring of ${n} vertices` : `${n} vertices, open`;
    const how = ring.closed
      ? 'drag a vertex to move it, click an edge to add one, shift-click a vertex to delete it'
      : 'click to add a vertex, click the first one (or Enter) to close';
    return `drawing ${this.which.toUpperCase()}: ${what}; ${how}`;
  }
}
