// @ts-check
/**
 * Snapping: the scaffold is there to be drawn over, so a point being drawn or edited is
 * pulled onto the scaffold's vertices, the midpoints of its edges and its edges, and onto
 * the user's own shapes, when it comes within a few screen pixels of them.
 *
 * The scaffold's geometry is read from the SVG the server renders (`/api/render`): one
 * `<g id=INSTANCE>` per visible part instance holding its visible regions as path data
 * (straight segments), under a root `viewBox`. The `<defs>`, the underpaint (the
 * silhouette drawn under everything to hide seams) and the underpaint strips are left
 * out: their edges are not the edges of any part. Parsing is string-level, so it runs in
 * node as in the browser.
 */
import { boundsOf, flattenCubic } from './geometry.js';
import { outline } from './shapes.js';

/** @typedef {import('./geometry.js').Pt} Pt */
/** @typedef {{points: Pt[], closed: boolean, instance?: string | null, shape?: string}} Polyline */
/** @typedef {{x: number, y: number, w: number, h: number}} ViewBox */
/** @typedef {{viewBox: ViewBox | null, polylines: Polyline[], instances: string[]}} ScaffoldGeometry */
/** @typedef {'vertex' | 'midpoint' | 'edge' | 'centre'} SnapKind */
/** @typedef {{point: Pt, kind: SnapKind, source: 'scaffold' | 'shape', instance?: string | null, shape?: string}} SnapHit */

/** Screen pixels within which a point snaps. */
export const SNAP_PIXELS = 8;

/** Elements whose geometry is not a part's (ids the renderer gives them). */
const SKIP_IDS = new Set(['clipflip-underpaint', 'clipflip-underpaints']);

/** @param {string} attrs @param {string} name */
function attr(attrs, name) {
  const m = attrs.match(new RegExp(`(?:^|\\s)${name}\\s*=\\s*("([^"]*)"|'([^']*)')`));
  return m ? (m[2] ?? m[3] ?? '') : null;
}

/**
 * The polylines of SVG path data: absolute and relative M L H V Z, cubic and quadratic
 * curves flattened (C S Q T), arcs as their chord (A; the renderer writes none).
 * @param {string} d @returns {Polyline[]}
 */
export function parsePathData(d) {
  /** @type {Polyline[]} */
  const out = [];
  const tokens = d.match(/[MmLlHhVvZzCcSsQqTtAa]|[-+]?(?:\d*\.\d+|\d+\.?)(?:[eE][-+]?\d+)?/g) ?? [];
  let i = 0;
  let cmd = '';
  /** @type {Pt} */ let cur = [0, 0];
  /** @type {Pt} */ let start = [0, 0];
  /** @type {Pt | null} */ let lastCtrl = null;
  /** @type {Polyline | null} */ let poly = null;
  const num = () => Number(tokens[i++]);
  const isNum = () => i < tokens.length && !/^[A-Za-z]$/.test(tokens[i]);
  const begin = (/** @type {Pt} */ p) => {
    poly = { points: [p], closed: false };
    out.push(poly);
  };
  const lineTo = (/** @type {Pt} */ p) => {
    if (!poly) begin(cur);
    /** @type {Polyline} */ (poly).points.push(p);
    cur = p;
  };
  while (i < tokens.length) {
    if (/^[A-Za-z]$/.test(tokens[i])) cmd = tokens[i++];
    else if (!cmd) { i++; continue; }
    const rel = cmd === cmd.toLowerCase();
    const C = cmd.toUpperCase();
    const at = (/** @type {number} */ x, /** @type {number} */ y) => /** @type {Pt} */ (rel ? [cur[0] + x, cur[1] + y] : [x, y]);
    if (C === 'Z') {
      if (poly) {
        /** @type {Polyline} */ (poly).closed = true;
        const pts = /** @type {Polyline} */ (poly).points;
        const last = pts[pts.length - 1];
        if (pts.length > 1 && last[0] === start[0] && last[1] === start[1]) pts.pop();
      }
      cur = start;
      poly = null;
      lastCtrl = null;
      continue;
    }
    if (!isNum()) { i++; continue; }
    if (C === 'M') {
      cur = at(num(), num());
      start = cur;
      begin(cur);
      cmd = rel ? 'l' : 'L';
      lastCtrl = null;
    } else if (C === 'L') {
      lineTo(at(num(), num()));
      lastCtrl = null;
    } else if (C === 'H') {
      const x = num();
      lineTo([rel ? cur[0] + x : x, cur[1]]);
      lastCtrl = null;
    } else if (C === 'V') {
      const y = num();
      lineTo([cur[0], rel ? cur[1] + y : y]);
      lastCtrl = null;
    } else if (C === 'C' || C === 'S') {
      const c1 = C === 'C' ? at(num(), num()) : /** @type {Pt} */ (lastCtrl ? [2 * cur[0] - lastCtrl[0], 2 * cur[1] - lastCtrl[1]] : cur);
      const c2 = at(num(), num());
      const p = at(num(), num());
      if (!poly) begin(cur);
      /** @type {Polyline} */ (poly).points.push(...flattenCubic(cur, c1, c2, p, 8));
      cur = p;
      lastCtrl = c2;
    } else if (C === 'Q' || C === 'T') {
      const q = C === 'Q' ? at(num(), num()) : /** @type {Pt} */ (lastCtrl ? [2 * cur[0] - lastCtrl[0], 2 * cur[1] - lastCtrl[1]] : cur);
      const p = at(num(), num());
      /** @type {Pt} */ const c1 = [cur[0] + (2 / 3) * (q[0] - cur[0]), cur[1] + (2 / 3) * (q[1] - cur[1])];
      /** @type {Pt} */ const c2 = [p[0] + (2 / 3) * (q[0] - p[0]), p[1] + (2 / 3) * (q[1] - p[1])];
      if (!poly) begin(cur);
      /** @type {Polyline} */ (poly).points.push(...flattenCubic(cur, c1, c2, p, 8));
      cur = p;
      lastCtrl = q;
    } else if (C === 'A') {
      num(); num(); num(); num(); num();
      lineTo(at(num(), num()));
      lastCtrl = null;
    } else {
      i++;
    }
  }
  return out.filter((p) => p.points.length >= 2);
}

/** @param {string | null} s @returns {number[]} */
function numbers(s) {
  return (s?.match(/[-+]?(?:\d*\.\d+|\d+\.?)(?:[eE][-+]?\d+)?/g) ?? []).map(Number);
}

/**
 * The scaffold's geometry in its own user units: the root viewBox, every visible
 * instance's outlines, and the instances that are drawn at all (a part hidden from the
 * view has no group, or an empty one).
 * @param {string} svg @returns {ScaffoldGeometry}
 */
export function parseScaffold(svg) {
  /** @type {ScaffoldGeometry} */
  const out = { viewBox: null, polylines: [], instances: [] };
  const seen = new Set();
  /** @type {{tag: string, instance: string | null, skip: boolean}[]} */
  const stack = [];
  const re = /<(\/?)([A-Za-z][\w:-]*)((?:[^>"']|"[^"]*"|'[^']*')*?)(\/?)>/g;
  let m;
  while ((m = re.exec(svg))) {
    const [, closing, tag, attrs, selfClosing] = m;
    if (closing) {
      while (stack.length && stack[stack.length - 1].tag !== tag) stack.pop();
      stack.pop();
      continue;
    }
    const parent = stack[stack.length - 1];
    const id = attr(attrs, 'id');
    const skip = !!parent?.skip || tag === 'defs' || tag === 'clipPath' || tag === 'title' || (id !== null && SKIP_IDS.has(id));
    let instance = parent?.instance ?? null;
    if (tag === 'g' && id && !skip && !id.startsWith('clipflip-')) instance = id;
    if (tag === 'svg' && !out.viewBox) {
      const v = numbers(attr(attrs, 'viewBox'));
      if (v.length === 4 && v[2] > 0 && v[3] > 0) out.viewBox = { x: v[0], y: v[1], w: v[2], h: v[3] };
    }
    if (!skip) {
      /** @type {Polyline[]} */
      let polys = [];
      if (tag === 'path') polys = parsePathData(attr(attrs, 'd') ?? '');
      else if (tag === 'polygon' || tag === 'polyline') {
        const v = numbers(attr(attrs, 'points'));
        /** @type {Pt[]} */ const pts = [];
        for (let k = 0; k + 1 < v.length; k += 2) pts.push([v[k], v[k + 1]]);
        if (pts.length >= 2) polys = [{ points: pts, closed: tag === 'polygon' }];
      } else if (tag === 'line') {
        const [x1, y1, x2, y2] = ['x1', 'y1', 'x2', 'y2'].map((k) => Number(attr(attrs, k) ?? 0));
        polys = [{ points: [[x1, y1], [x2, y2]], closed: false }];
      } else if (tag === 'rect') {
        const [x, y, w, h] = ['x', 'y', 'width', 'height'].map((k) => Number(attr(attrs, k) ?? 0));
        if (w > 0 && h > 0) polys = [{ points: [[x, y], [x + w, y], [x + w, y + h], [x, y + h]], closed: true }];
      }
      const owner = instance ?? attr(attrs, 'data-instance');
      for (const p of polys) {
        if (!p.points.every((q) => Number.isFinite(q[0]) && Number.isFinite(q[1]))) continue;
        out.polylines.push({ ...p, instance: owner });
        if (owner && !seen.has(owner)) {
          seen.add(owner);
          out.instances.push(owner);
        }
      }
    }
    if (!selfClosing) stack.push({ tag, instance, skip });
  }
  return out;
}

/**
 * Where an image of viewBox `vb` lands when drawn into the box `box` with
 * `preserveAspectRatio="xMidYMid meet"` (the canvas's scaffold `<image>`): the map from
 * the image's units to the box's, `p ↦ (ax + k·x, ay + k·y)`.
 * @param {ViewBox} vb @param {ViewBox} box
 */
export function meetTransform(vb, box) {
  const k = Math.min(box.w / vb.w, box.h / vb.h);
  return { k, ax: box.x + (box.w - vb.w * k) / 2 - vb.x * k, ay: box.y + (box.h - vb.h * k) / 2 - vb.y * k };
}

/**
 * The scaffold's polylines in document units, for an image drawn into `box`.
 * @param {ScaffoldGeometry} g @param {ViewBox} box @returns {Polyline[]}
 */
export function placeScaffold(g, box) {
  if (!g.viewBox) return [];
  const { k, ax, ay } = meetTransform(g.viewBox, box);
  return g.polylines.map((p) => ({ ...p, points: p.points.map(([x, y]) => /** @type {Pt} */ ([ax + k * x, ay + k * y])) }));
}

/**
 * What a shape offers to snap to: its outline, its corners and ends, its centre.
 * @param {import('./store.js').Rec} s @returns {{polyline: Polyline, points: {point: Pt, kind: SnapKind}[]}}
 */
export function shapeSnapGeometry(s) {
  const o = outline(s);
  /** @type {{point: Pt, kind: SnapKind}[]} */
  const points = [];
  if (s.kind === 'line' || s.kind === 'arc') {
    points.push({ point: [s.x1, s.y1], kind: 'vertex' }, { point: [s.x2, s.y2], kind: 'vertex' });
    if (s.kind === 'line') points.push({ point: [(s.x1 + s.x2) / 2, (s.y1 + s.y2) / 2], kind: 'midpoint' });
  } else if (s.kind === 'rect' || s.kind === 'roundrect') {
    const { x, y, w, h } = s;
    if (s.kind === 'rect') for (const c of /** @type {Pt[]} */ ([[x, y], [x + w, y], [x + w, y + h], [x, y + h]])) points.push({ point: c, kind: 'vertex' });
    for (const c of /** @type {Pt[]} */ ([[x + w / 2, y], [x + w, y + h / 2], [x + w / 2, y + h], [x, y + h / 2]])) points.push({ point: c, kind: 'midpoint' });
    points.push({ point: [x + w / 2, y + h / 2], kind: 'centre' });
  } else if (s.kind === 'ellipse') {
    const { x, y, w, h } = s;
    for (const c of /** @type {Pt[]} */ ([[x + w / 2, y], [x + w, y + h / 2], [x + w / 2, y + h], [x, y + h / 2]])) points.push({ point: c, kind: 'vertex' });
    points.push({ point: [x + w / 2, y + h / 2], kind: 'centre' });
  } else if (s.kind === 'path') {
    points.push({ point: s.start, kind: 'vertex' });
    for (const c of s.curves) points.push({ point: [c[4], c[5]], kind: 'vertex' });
  }
  return { polyline: { points: o.points, closed: o.closed, shape: s.id }, points };
}

/**
 * A snapping index: points (vertices, midpoints, centres) and segments, bucketed in a
 * grid so that a query looks at the few cells near the pointer, not every edge of a
 * scaffold with thousands of them.
 */
export class SnapIndex {
  /** @param {number} cell grid cell size, document units (about the snap distance) */
  constructor(cell) {
    this.cell = Math.max(cell, 1e-9);
    /** @type {Map<string, {point: Pt, kind: SnapKind, source: 'scaffold' | 'shape', instance?: string | null, shape?: string}[]>} */
    this.points = new Map();
    /** @type {Map<string, {a: Pt, b: Pt, source: 'scaffold' | 'shape', instance?: string | null, shape?: string}[]>} */
    this.segments = new Map();
    this.size = 0;
  }

  /** @param {number} x @param {number} y */
  key(x, y) {
    return `${Math.floor(x / this.cell)},${Math.floor(y / this.cell)}`;
  }

  /** @param {{point: Pt, kind: SnapKind, source: 'scaffold' | 'shape', instance?: string | null, shape?: string}} p */
  addPoint(p) {
    const k = this.key(p.point[0], p.point[1]);
    let list = this.points.get(k);
    if (!list) this.points.set(k, (list = []));
    // The scaffold repeats a vertex in every face that meets there: keep one. (Per
    // shape: a shape's point is excluded while that shape is dragged, another's is not.)
    if (list.some((q) => q.kind === p.kind && q.shape === p.shape && Math.abs(q.point[0] - p.point[0]) < 1e-9 && Math.abs(q.point[1] - p.point[1]) < 1e-9)) return;
    list.push(p);
    this.size++;
  }

  /** @param {{a: Pt, b: Pt, source: 'scaffold' | 'shape', instance?: string | null, shape?: string}} s */
  addSegment(s) {
    const b = boundsOf([s.a, s.b]);
    const c = this.cell;
    const [i0, j0, i1, j1] = [Math.floor(b.x0 / c), Math.floor(b.y0 / c), Math.floor(b.x1 / c), Math.floor(b.y1 / c)];
    // A very long edge in a fine grid: cells along its box only (bounded).
    if ((i1 - i0 + 1) * (j1 - j0 + 1) > 4096) return;
    for (let i = i0; i <= i1; i++) {
      for (let j = j0; j <= j1; j++) {
        const k = `${i},${j}`;
        let list = this.segments.get(k);
        if (!list) this.segments.set(k, (list = []));
        list.push(s);
      }
    }
  }

  /**
   * Adds polylines: every vertex, every edge's midpoint, every edge.
   * @param {Polyline[]} polys @param {'scaffold' | 'shape'} source
   */
  addPolylines(polys, source) {
    for (const p of polys) {
      const n = p.points.length;
      const edges = p.closed ? n : n - 1;
      const tag = { source, instance: p.instance, shape: p.shape };
      if (source === 'scaffold') for (const q of p.points) this.addPoint({ point: q, kind: 'vertex', ...tag });
      for (let e = 0; e < edges; e++) {
        const a = p.points[e], b = p.points[(e + 1) % n];
        if (a[0] === b[0] && a[1] === b[1]) continue;
        if (source === 'scaffold') this.addPoint({ point: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], kind: 'midpoint', ...tag });
        this.addSegment({ a, b, ...tag });
      }
    }
  }

  /**
   * The snap for `p` within `tol`: the nearest vertex, midpoint or centre if one is in
   * reach (they win over edges, which they lie on), else the nearest point on an edge.
   * @param {Pt} p @param {number} tol @param {{exclude?: Set<string>}} [opts] @returns {SnapHit | null}
   */
  snap(p, tol, opts = {}) {
    const ex = opts.exclude ?? new Set();
    const c = this.cell;
    const r = Math.ceil(tol / c);
    const ci = Math.floor(p[0] / c), cj = Math.floor(p[1] / c);
    /** @type {SnapHit | null} */
    let best = null;
    let bestD = tol;
    for (let i = ci - r; i <= ci + r; i++) {
      for (let j = cj - r; j <= cj + r; j++) {
        for (const q of this.points.get(`${i},${j}`) ?? []) {
          if (q.shape && ex.has(q.shape)) continue;
          const d = Math.hypot(q.point[0] - p[0], q.point[1] - p[1]);
          if (d <= bestD) {
            bestD = d;
            best = { point: [q.point[0], q.point[1]], kind: q.kind, source: q.source, instance: q.instance, shape: q.shape };
          }
        }
      }
    }
    if (best) return best;
    bestD = tol;
    const seen = new Set();
    for (let i = ci - r; i <= ci + r; i++) {
      for (let j = cj - r; j <= cj + r; j++) {
        for (const s of this.segments.get(`${i},${j}`) ?? []) {
          if (seen.has(s) || (s.shape && ex.has(s.shape))) continue;
          seen.add(s);
          const q = closestOnSegment(p, s.a, s.b);
          const d = Math.hypot(q[0] - p[0], q[1] - p[1]);
          if (d <= bestD) {
            bestD = d;
            best = { point: q, kind: 'edge', source: s.source, instance: s.instance, shape: s.shape };
          }
        }
      }
    }
    return best;
  }
}

/** The point of segment ab nearest to p. @param {Pt} p @param {Pt} a @param {Pt} b @returns {Pt} */
export function closestOnSegment(p, a, b) {
  const dx = b[0] - a[0], dy = b[1] - a[1];
  const len2 = dx * dx + dy * dy;
  const t = len2 === 0 ? 0 : Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2));
  return [a[0] + t * dx, a[1] + t * dy];
}

/**
 * The best snap over several indexes (the scaffold's, built once per scaffold, and the
 * shapes', rebuilt as they change): the nearest point in reach in any, else the nearest
 * edge in any.
 * @param {SnapIndex[]} indexes @param {Pt} p @param {number} tol @param {{exclude?: Set<string>}} [opts]
 * @returns {SnapHit | null}
 */
export function snapAcross(indexes, p, tol, opts = {}) {
  /** @type {SnapHit | null} */
  let best = null;
  let bestD = Infinity;
  for (const index of indexes) {
    const hit = index.snap(p, tol, opts);
    if (!hit) continue;
    const d = Math.hypot(hit.point[0] - p[0], hit.point[1] - p[1]);
    const better = !best || (best.kind === 'edge' && hit.kind !== 'edge') || ((best.kind === 'edge') === (hit.kind === 'edge') && d < bestD);
    if (better) {
      best = hit;
      bestD = d;
    }
  }
  return best;
}

/**
 * A snap index of the scaffold's polylines (document units) and the user's shapes.
 * @param {Polyline[]} scaffold @param {import('./store.js').Rec[]} shapes @param {number} cell
 */
export function buildSnapIndex(scaffold, shapes, cell) {
  const index = new SnapIndex(cell);
  index.addPolylines(scaffold, 'scaffold');
  for (const s of shapes) {
    const g = shapeSnapGeometry(s);
    for (const q of g.points) index.addPoint({ ...q, source: 'shape', shape: s.id });
    index.addPolylines([g.polyline], 'shape');
  }
  return index;
}
