// @ts-check
/** Plain 2D geometry on `[x, y]` pairs: what hit testing, snapping and smoothing need. */

/** @typedef {[number, number]} Pt */
/** @typedef {{x0: number, y0: number, x1: number, y1: number}} Box */

/** @param {Pt} a @param {Pt} b */
export function dist(a, b) {
  return Math.hypot(a[0] - b[0], a[1] - b[1]);
}

/** Distance from p to the segment ab. @param {Pt} p @param {Pt} a @param {Pt} b */
export function segmentDistance(p, a, b) {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const len2 = dx * dx + dy * dy;
  if (len2 === 0) return dist(p, a);
  const t = Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2));
  return Math.hypot(p[0] - (a[0] + t * dx), p[1] - (a[1] + t * dy));
}

/** Distance from p to a polyline. @param {Pt} p @param {Pt[]} pts @param {boolean} closed */
export function polylineDistance(p, pts, closed) {
  if (pts.length === 0) return Infinity;
  if (pts.length === 1) return dist(p, pts[0]);
  let best = Infinity;
  for (let i = 0; i + 1 < pts.length; i++) best = Math.min(best, segmentDistance(p, pts[i], pts[i + 1]));
  if (closed) best = Math.min(best, segmentDistance(p, pts[pts.length - 1], pts[0]));
  return best;
}

/** Even-odd point in polygon. @param {Pt} p @param {Pt[]} pts */
export function pointInPolygon(p, pts) {
  let inside = false;
  for (let i = 0, j = pts.length - 1; i < pts.length; j = i++) {
    const [xi, yi] = pts[i];
    const [xj, yj] = pts[j];
    if (yi > p[1] !== yj > p[1] && p[0] < ((xj - xi) * (p[1] - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

/** @param {Pt[]} pts @returns {Box} */
export function boundsOf(pts) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const [x, y] of pts) {
    if (x < x0) x0 = x;
    if (y < y0) y0 = y;
    if (x > x1) x1 = x;
    if (y > y1) y1 = y;
  }
  return { x0, y0, x1, y1 };
}

/** @param {Box} a @param {Box} b */
export function unionBox(a, b) {
  return {
    x0: Math.min(a.x0, b.x0),
    y0: Math.min(a.y0, b.y0),
    x1: Math.max(a.x1, b.x1),
    y1: Math.max(a.y1, b.y1),
  };
}

/** The box spanned by two corners, normalised. @param {Pt} a @param {Pt} b @returns {Box} */
export function boxOf(a, b) {
  return {
    x0: Math.min(a[0], b[0]),
    y0: Math.min(a[1], b[1]),
    x1: Math.max(a[0], b[0]),
    y1: Math.max(a[1], b[1]),
  };
}

/** @param {Box} a @param {Box} b */
export function boxesIntersect(a, b) {
  return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1;
}

/** Points of a cubic Bézier, `n` steps, without its start. */
export function flattenCubic(/** @type {Pt} */ p0, /** @type {Pt} */ c1, /** @type {Pt} */ c2, /** @type {Pt} */ p3, n = 16) {
  /** @type {Pt[]} */
  const out = [];
  for (let i = 1; i <= n; i++) {
    const t = i / n;
    const u = 1 - t;
    const a = u * u * u, b = 3 * u * u * t, c = 3 * u * t * t, d = t * t * t;
    out.push([a * p0[0] + b * c1[0] + c * c2[0] + d * p3[0], a * p0[1] + b * c1[1] + c * c2[1] + d * p3[1]]);
  }
  return out;
}

/**
 * Ramer–Douglas–Peucker: the fewest points of `pts` within `tolerance` of the polyline.
 * @param {Pt[]} pts @param {number} tolerance @returns {Pt[]}
 */
export function simplify(pts, tolerance) {
  if (pts.length <= 2) return pts.slice();
  const keep = new Uint8Array(pts.length);
  keep[0] = keep[pts.length - 1] = 1;
  const stack = [[0, pts.length - 1]];
  while (stack.length) {
    const [i, j] = /** @type {number[]} */ (stack.pop());
    let worst = -1, at = -1;
    for (let k = i + 1; k < j; k++) {
      const d = segmentDistance(pts[k], pts[i], pts[j]);
      if (d > worst) { worst = d; at = k; }
    }
    if (worst > tolerance) {
      keep[at] = 1;
      stack.push([i, at], [at, j]);
    }
  }
  return pts.filter((_, k) => keep[k]);
}

/**
 * A freehand stroke as a smooth chain of cubic Béziers: the points are simplified with
 * RDP (`tolerance`, document units), then joined by the Catmull–Rom spline through them,
 * written as Béziers (control points at ±1/6 of the neighbours' chord), so the curve is
 * C1 and passes through every kept point.
 * @param {Pt[]} raw @param {number} tolerance
 * @returns {{start: Pt, curves: number[][]}} each curve `[c1x, c1y, c2x, c2y, x, y]`
 */
export function smoothStroke(raw, tolerance) {
  /** @type {Pt[]} */
  const pts = [];
  for (const p of raw) if (!pts.length || dist(p, pts[pts.length - 1]) > 1e-9) pts.push(p);
  if (pts.length === 0) return { start: [0, 0], curves: [] };
  const s = simplify(pts, tolerance);
  if (s.length === 1) return { start: s[0], curves: [] };
  const curves = [];
  for (let i = 0; i + 1 < s.length; i++) {
    const p0 = s[Math.max(0, i - 1)];
    const p1 = s[i];
    const p2 = s[i + 1];
    const p3 = s[Math.min(s.length - 1, i + 2)];
    curves.push([
      p1[0] + (p2[0] - p0[0]) / 6,
      p1[1] + (p2[1] - p0[1]) / 6,
      p2[0] - (p3[0] - p1[0]) / 6,
      p2[1] - (p3[1] - p1[1]) / 6,
      p2[0],
      p2[1],
    ]);
  }
  return { start: s[0], curves };
}

/** A number for SVG output: at most `digits` decimals (2), no trailing zeros. @param {number} v @param {number} [digits] */
export function fmt(v, digits = 2) {
  const f = 10 ** digits;
  const r = Math.round(v * f) / f;
  return Object.is(r, -0) ? '0' : String(r);
}
