// @ts-check
/**
 * The shape kinds of the drawing and what each knows about itself: its outline (for hit
 * testing and bounds), its SVG element, and how it follows a move or a resize.
 *
 * Geometry by kind (document units, y down):
 * - `line`, `arc`: `x1 y1 x2 y2`; an arc is the quarter ellipse from (x1, y1) to (x2, y2)
 *   around the corner (x2, y1), or (x1, y2) when `flip` is set (Illustrator's arc tool).
 * - `rect`, `ellipse`, `roundrect`: the box `x y w h` (w, h ≥ 0); `roundrect` has `r`.
 * - `path`: a freehand curve, `start` and cubic `curves` `[c1x, c1y, c2x, c2y, x, y]`.
 * Every shape has `layer`, `index` (paint order inside its layer) and `style`
 * `{fill, stroke, strokeWidth}` with colours as `#rrggbb` or `none`.
 */
import { boundsOf, flattenCubic, fmt, fmt as fmtDigits, pointInPolygon, polylineDistance } from './geometry.js';

/** @typedef {import('./geometry.js').Pt} Pt */
/** @typedef {import('./geometry.js').Box} Box */
/** @typedef {import('./store.js').Rec} Shape */

export const KINDS = ['line', 'arc', 'path', 'rect', 'ellipse', 'roundrect'];

/** Kinds that are open curves: never filled (a freehand curve is filled only when closed). */
const OPEN = new Set(['line', 'arc']);

/** Centre of an arc's ellipse. @param {Shape} s @returns {Pt} */
function arcCentre(s) {
  return s.flip ? [s.x1, s.y2] : [s.x2, s.y1];
}

/**
 * The shape's outline as polylines (curves flattened).
 * @param {Shape} s @returns {{points: Pt[], closed: boolean}}
 */
export function outline(s) {
  switch (s.kind) {
    case 'line':
      return { points: [[s.x1, s.y1], [s.x2, s.y2]], closed: false };
    case 'arc': {
      const c = arcCentre(s);
      const a = [s.x1 - c[0], s.y1 - c[1]];
      const b = [s.x2 - c[0], s.y2 - c[1]];
      /** @type {Pt[]} */
      const pts = [];
      for (let i = 0; i <= 24; i++) {
        const t = (i / 24) * (Math.PI / 2);
        pts.push([c[0] + a[0] * Math.cos(t) + b[0] * Math.sin(t), c[1] + a[1] * Math.cos(t) + b[1] * Math.sin(t)]);
      }
      return { points: pts, closed: false };
    }
    case 'rect':
      return {
        points: [[s.x, s.y], [s.x + s.w, s.y], [s.x + s.w, s.y + s.h], [s.x, s.y + s.h]],
        closed: true,
      };
    case 'roundrect': {
      const r = clampRadius(s);
      /** @type {Pt[]} */
      const pts = [];
      const corners = [
        [s.x + s.w - r, s.y + r, -Math.PI / 2],
        [s.x + s.w - r, s.y + s.h - r, 0],
        [s.x + r, s.y + s.h - r, Math.PI / 2],
        [s.x + r, s.y + r, Math.PI],
      ];
      for (const [cx, cy, a0] of corners) {
        for (let i = 0; i <= 6; i++) {
          const a = a0 + (i / 6) * (Math.PI / 2);
          pts.push([cx + r * Math.cos(a), cy + r * Math.sin(a)]);
        }
      }
      return { points: pts, closed: true };
    }
    case 'ellipse': {
      const cx = s.x + s.w / 2, cy = s.y + s.h / 2;
      /** @type {Pt[]} */
      const pts = [];
      for (let i = 0; i < 48; i++) {
        const a = (i / 48) * 2 * Math.PI;
        pts.push([cx + (s.w / 2) * Math.cos(a), cy + (s.h / 2) * Math.sin(a)]);
      }
      return { points: pts, closed: true };
    }
    case 'path': {
      /** @type {Pt[]} */
      const pts = [s.start];
      let p = s.start;
      for (const c of s.curves) {
        pts.push(...flattenCubic(p, [c[0], c[1]], [c[2], c[3]], [c[4], c[5]], 12));
        p = [c[4], c[5]];
      }
      return { points: pts, closed: !!s.closed };
    }
    default:
      throw new Error(`unknown shape kind ${s.kind}`);
  }
}

/** @param {Shape} s */
function clampRadius(s) {
  return Math.max(0, Math.min(s.r ?? 0, s.w / 2, s.h / 2));
}

/** The shape's bounding box (geometry only, stroke width not included). @param {Shape} s @returns {Box} */
export function bounds(s) {
  if (s.kind === 'rect' || s.kind === 'ellipse' || s.kind === 'roundrect') {
    return { x0: s.x, y0: s.y, x1: s.x + s.w, y1: s.y + s.h };
  }
  return boundsOf(outline(s).points);
}

/** @param {Shape} s */
export function isFilled(s) {
  if (OPEN.has(s.kind) || (s.kind === 'path' && !s.closed)) return false;
  return !!s.style?.fill && s.style.fill !== 'none';
}

/**
 * Does the shape cover the point `p`? Its stroke counts (with `tolerance` more on each
 * side, document units), and its inside when it is filled.
 * @param {Shape} s @param {Pt} p @param {number} tolerance
 */
export function hitTest(s, p, tolerance) {
  const o = outline(s);
  const half = (s.style?.strokeWidth ?? 0) / 2;
  if (polylineDistance(p, o.points, o.closed) <= half + tolerance) return true;
  if (isFilled(s) && o.points.length > 2 && pointInPolygon(p, o.points)) return true;
  return false;
}

/**
 * The shape mapped by `x' = ax + sx·x, y' = ay + sy·y` (a move or a resize; negative
 * scales mirror).
 * @param {Shape} s @param {{ax: number, ay: number, sx: number, sy: number}} m @returns {Shape}
 */
export function transformShape(s, m) {
  const X = (/** @type {number} */ x) => m.ax + m.sx * x;
  const Y = (/** @type {number} */ y) => m.ay + m.sy * y;
  switch (s.kind) {
    case 'line':
    case 'arc':
      return { ...s, x1: X(s.x1), y1: Y(s.y1), x2: X(s.x2), y2: Y(s.y2) };
    case 'rect':
    case 'ellipse':
    case 'roundrect': {
      const xa = X(s.x), xb = X(s.x + s.w), ya = Y(s.y), yb = Y(s.y + s.h);
      const out = { ...s, x: Math.min(xa, xb), y: Math.min(ya, yb), w: Math.abs(xb - xa), h: Math.abs(yb - ya) };
      if (s.kind === 'roundrect') out.r = (s.r ?? 0) * Math.min(Math.abs(m.sx), Math.abs(m.sy));
      return out;
    }
    case 'path':
      return {
        ...s,
        start: [X(s.start[0]), Y(s.start[1])],
        curves: s.curves.map((/** @type {number[]} */ c) => [X(c[0]), Y(c[1]), X(c[2]), Y(c[3]), X(c[4]), Y(c[5])]),
      };
    default:
      throw new Error(`unknown shape kind ${s.kind}`);
  }
}

/** @param {Shape} s @param {number} dx @param {number} dy */
export function moveShape(s, dx, dy) {
  return transformShape(s, { ax: dx, ay: dy, sx: 1, sy: 1 });
}

/** SVG path data of a freehand curve. @param {Shape} s @param {number} [digits] */
export function pathData(s, digits = 2) {
  const f = (/** @type {number} */ v) => fmt(v, digits);
  let d = `M${f(s.start[0])} ${f(s.start[1])}`;
  for (const c of s.curves) d += `C${c.map(f).join(' ')}`;
  if (s.closed) d += 'Z';
  return d;
}

/**
 * The SVG element that draws the shape: `{tag, attrs}` with string attribute values. The
 * canvas and the export both use it, so what is exported is what was seen.
 * `digits`: decimals written (the export in small clipart units writes more).
 * @param {Shape} s @param {number} [digits] @returns {{tag: string, attrs: Record<string, string>}}
 */
export function toSvgElement(s, digits = 2) {
  const fmt = (/** @type {number} */ v) => fmtDigits(v, digits);
  const st = s.style ?? {};
  /** @type {Record<string, string>} */
  const style = {
    fill: isFilled(s) ? st.fill : 'none',
    stroke: st.stroke ?? 'none',
    'stroke-width': fmt(st.strokeWidth ?? 1),
    'stroke-linecap': 'round',
    'stroke-linejoin': 'round',
  };
  switch (s.kind) {
    case 'line':
      return { tag: 'line', attrs: { x1: fmt(s.x1), y1: fmt(s.y1), x2: fmt(s.x2), y2: fmt(s.y2), ...style } };
    case 'arc': {
      const c = arcCentre(s);
      const cross = (s.x1 - c[0]) * (s.y2 - c[1]) - (s.y1 - c[1]) * (s.x2 - c[0]);
      const rx = Math.abs(s.x2 - s.x1), ry = Math.abs(s.y2 - s.y1);
      const d = `M${fmt(s.x1)} ${fmt(s.y1)}A${fmt(rx)} ${fmt(ry)} 0 0 ${cross > 0 ? 1 : 0} ${fmt(s.x2)} ${fmt(s.y2)}`;
      return { tag: 'path', attrs: { d, ...style } };
    }
    case 'rect':
      return { tag: 'rect', attrs: { x: fmt(s.x), y: fmt(s.y), width: fmt(s.w), height: fmt(s.h), ...style } };
    case 'roundrect': {
      const r = fmt(clampRadius(s));
      return { tag: 'rect', attrs: { x: fmt(s.x), y: fmt(s.y), width: fmt(s.w), height: fmt(s.h), rx: r, ry: r, ...style } };
    }
    case 'ellipse':
      return {
        tag: 'ellipse',
        attrs: { cx: fmt(s.x + s.w / 2), cy: fmt(s.y + s.h / 2), rx: fmt(s.w / 2), ry: fmt(s.h / 2), ...style },
      };
    case 'path':
      return { tag: 'path', attrs: { d: pathData(s, digits), ...style } };
    default:
      throw new Error(`unknown shape kind ${s.kind}`);
  }
}

/**
 * Checks a shape record read from a file; returns a message naming the fault, or null.
 * @param {any} s @returns {string | null}
 */
export function validateShape(s) {
  const num = (/** @type {any} */ v) => typeof v === 'number' && Number.isFinite(v);
  if (!s || s.type !== 'shape' || typeof s.id !== 'string') return 'not a shape record';
  if (!KINDS.includes(s.kind)) return `shape ${s.id}: unknown kind ${JSON.stringify(s.kind)}`;
  const need = {
    line: ['x1', 'y1', 'x2', 'y2'],
    arc: ['x1', 'y1', 'x2', 'y2'],
    rect: ['x', 'y', 'w', 'h'],
    ellipse: ['x', 'y', 'w', 'h'],
    roundrect: ['x', 'y', 'w', 'h', 'r'],
    path: [],
  }[/** @type {'line'} */ (s.kind)];
  for (const k of need) if (!num(s[k])) return `shape ${s.id}: ${k} must be a number`;
  if (s.kind === 'path') {
    if (!Array.isArray(s.start) || !s.start.every(num) || !Array.isArray(s.curves)) {
      return `shape ${s.id}: a path needs start and curves`;
    }
    for (const c of s.curves) if (!Array.isArray(c) || c.length !== 6 || !c.every(num)) return `shape ${s.id}: bad curve`;
  }
  if (typeof s.layer !== 'string') return `shape ${s.id}: layer must be a string`;
  if (!num(s.index)) return `shape ${s.id}: index must be a number`;
  return null;
}
