// @ts-check
/**
 * Point editing of open and curved shapes: the anchors (points the outline passes
 * through) and handles (Bézier control points) of lines, arcs and freehand curves, and
 * how a shape follows when one of them is dragged — the pen-tool conventions of vector
 * editors: moving an anchor carries its handles along; moving a handle of a smooth joint
 * turns the handle on the other side with it (kept at its own length) unless the
 * joint is broken (Alt); a closed curve's first and last anchor are one point.
 *
 * Point keys: a line's or arc's ends are `p1`, `p2`; an arc's handles are `h1`, `h2`
 * (dragging one turns the arc into a curve with the same shape first, since a quarter
 * ellipse has no free handle); a curve's anchors are `a0` (the start) … `aN` (the end of
 * curve N−1), its handles `c{i}.1`, `c{i}.2` (curve i's first and second control point).
 */

/** @typedef {import('./geometry.js').Pt} Pt */
/** @typedef {import('./store.js').Rec} Shape */
/** @typedef {{key: string, point: Pt, kind: 'anchor' | 'handle', anchor?: Pt}} EditPoint */

/** The kinds whose points can be edited (boxes are resized instead). */
export const POINT_KINDS = new Set(['line', 'arc', 'path']);

/** The cubic that draws a quarter ellipse exactly enough (error 2.7e-4 of the radius). */
const KAPPA = 0.5522847498;

/** An arc's two cubic control points. @param {Shape} s @returns {[Pt, Pt]} */
function arcHandles(s) {
  const c = s.flip ? [s.x1, s.y2] : [s.x2, s.y1];
  const a = [s.x1 - c[0], s.y1 - c[1]];
  const b = [s.x2 - c[0], s.y2 - c[1]];
  return [
    [s.x1 + KAPPA * b[0], s.y1 + KAPPA * b[1]],
    [s.x2 + KAPPA * a[0], s.y2 + KAPPA * a[1]],
  ];
}

/** The arc as a freehand curve of the same shape. @param {Shape} s @returns {Shape} */
export function arcToPath(s) {
  const [h1, h2] = arcHandles(s);
  const { x1, y1, x2, y2, flip: _flip, ...rest } = s;
  return { ...rest, kind: 'path', start: [x1, y1], curves: [[h1[0], h1[1], h2[0], h2[1], x2, y2]], closed: false };
}

/** The shape's anchors and handles. @param {Shape} s @returns {EditPoint[]} */
export function editPoints(s) {
  if (s.kind === 'line') {
    return [
      { key: 'p1', point: [s.x1, s.y1], kind: 'anchor' },
      { key: 'p2', point: [s.x2, s.y2], kind: 'anchor' },
    ];
  }
  if (s.kind === 'arc') {
    const [h1, h2] = arcHandles(s);
    return [
      { key: 'p1', point: [s.x1, s.y1], kind: 'anchor' },
      { key: 'p2', point: [s.x2, s.y2], kind: 'anchor' },
      { key: 'h1', point: h1, kind: 'handle', anchor: [s.x1, s.y1] },
      { key: 'h2', point: h2, kind: 'handle', anchor: [s.x2, s.y2] },
    ];
  }
  if (s.kind === 'path') {
    /** @type {EditPoint[]} */
    const out = [{ key: 'a0', point: [s.start[0], s.start[1]], kind: 'anchor' }];
    let prev = s.start;
    s.curves.forEach((/** @type {number[]} */ c, /** @type {number} */ i) => {
      const end = /** @type {Pt} */ ([c[4], c[5]]);
      out.push({ key: `c${i}.1`, point: [c[0], c[1]], kind: 'handle', anchor: [prev[0], prev[1]] });
      out.push({ key: `c${i}.2`, point: [c[2], c[3]], kind: 'handle', anchor: end });
      // A closed curve ends on its start: one anchor, not two on top of each other.
      if (!(s.closed && i === s.curves.length - 1 && same(end, s.start))) out.push({ key: `a${i + 1}`, point: end, kind: 'anchor' });
      prev = end;
    });
    return out;
  }
  return [];
}

/** @param {Pt} a @param {Pt} b */
function same(a, b) {
  return Math.abs(a[0] - b[0]) < 1e-9 && Math.abs(a[1] - b[1]) < 1e-9;
}

/** Are handles `h1` and `h2` on either side of `a` on one line (a smooth joint)? @param {Pt} a @param {Pt} h1 @param {Pt} h2 */
export function isSmooth(a, h1, h2) {
  const u = [h1[0] - a[0], h1[1] - a[1]];
  const v = [h2[0] - a[0], h2[1] - a[1]];
  const lu = Math.hypot(u[0], u[1]), lv = Math.hypot(v[0], v[1]);
  if (lu < 1e-9 || lv < 1e-9) return false;
  // cos of the angle between them close to −1: within about 3°.
  return (u[0] * v[0] + u[1] * v[1]) / (lu * lv) < -0.9985;
}

/**
 * The shape with point `key` moved to `p`.
 * @param {Shape} s @param {string} key @param {Pt} p @param {{breakJoint?: boolean}} [opts]
 * @returns {Shape}
 */
export function movePoint(s, key, p, opts = {}) {
  if (s.kind === 'line' || s.kind === 'arc') {
    if (key === 'p1') return { ...s, x1: p[0], y1: p[1] };
    if (key === 'p2') return { ...s, x2: p[0], y2: p[1] };
    if (s.kind === 'arc' && (key === 'h1' || key === 'h2')) return movePoint(arcToPath(s), key === 'h1' ? 'c0.1' : 'c0.2', p, opts);
    return s;
  }
  if (s.kind !== 'path') return s;
  const start = /** @type {Pt} */ ([s.start[0], s.start[1]]);
  const curves = s.curves.map((/** @type {number[]} */ c) => c.slice());
  const n = curves.length;
  const closedJoint = s.closed && n > 0 && same([curves[n - 1][4], curves[n - 1][5]], start);
  const anchor = key.match(/^a(\d+)$/);
  if (anchor) {
    let k = Number(anchor[1]);
    if (k > n) return s;
    const at = k === 0 ? start : /** @type {Pt} */ ([curves[k - 1][4], curves[k - 1][5]]);
    const dx = p[0] - at[0], dy = p[1] - at[1];
    const shift = (/** @type {number} */ kk) => {
      if (kk === 0) {
        start[0] += dx; start[1] += dy;
      } else {
        const c = curves[kk - 1];
        c[4] += dx; c[5] += dy; c[2] += dx; c[3] += dy;
      }
      if (kk < n) {
        curves[kk][0] += dx;
        curves[kk][1] += dy;
      }
    };
    shift(k);
    if (closedJoint && (k === 0 || k === n)) shift(k === 0 ? n : 0);
    return { ...s, start, curves };
  }
  const handle = key.match(/^c(\d+)\.([12])$/);
  if (!handle) return s;
  const i = Number(handle[1]);
  const which = Number(handle[2]);
  if (i >= n) return s;
  // The anchor this handle hangs from, and the handle across it (if any).
  /** @type {Pt} */ let a;
  /** @type {[number, number] | null} */ let other = null;
  if (which === 1) {
    a = i === 0 ? start : [curves[i - 1][4], curves[i - 1][5]];
    if (i > 0) other = [i - 1, 2];
    else if (closedJoint) other = [n - 1, 2];
  } else {
    a = [curves[i][4], curves[i][5]];
    if (i < n - 1) other = [i + 1, 1];
    else if (closedJoint) other = [0, 1];
  }
  const c = curves[i];
  const [hx, hy] = which === 1 ? [0, 1] : [2, 3];
  const before = /** @type {Pt} */ ([c[hx], c[hy]]);
  c[hx] = p[0];
  c[hy] = p[1];
  if (other && !opts.breakJoint && !(other[0] === i && other[1] === which)) {
    const o = curves[other[0]];
    const [ox, oy] = other[1] === 1 ? [0, 1] : [2, 3];
    const oh = /** @type {Pt} */ ([o[ox], o[oy]]);
    if (isSmooth(a, before, oh)) {
      const len = Math.hypot(oh[0] - a[0], oh[1] - a[1]);
      const ux = p[0] - a[0], uy = p[1] - a[1];
      const lu = Math.hypot(ux, uy);
      if (lu > 1e-9) {
        o[ox] = a[0] - (ux / lu) * len;
        o[oy] = a[1] - (uy / lu) * len;
      }
    }
  }
  return { ...s, start, curves };
}

/**
 * The edit point of `shapes` nearest to `p` within `tol` (handles first where they sit
 * on their anchor, so a handle pulled out of a sharp corner can be grabbed again).
 * @param {Shape[]} shapes @param {Pt} p @param {number} tol @returns {{id: string, key: string, point: Pt, kind: 'anchor' | 'handle'} | null}
 */
export function pointAt(shapes, p, tol) {
  /** @type {{id: string, key: string, point: Pt, kind: 'anchor' | 'handle'} | null} */
  let best = null;
  let bestD = tol;
  for (const s of shapes) {
    for (const q of editPoints(s)) {
      const d = Math.hypot(q.point[0] - p[0], q.point[1] - p[1]);
      if (d < bestD || (d === bestD && best?.kind === 'anchor' && q.kind === 'handle')) {
        bestD = d;
        best = { id: s.id, key: q.key, point: q.point, kind: q.kind };
      }
    }
  }
  return best;
}
