// @ts-check
/**
 * The tools that draw one shape by dragging: line, arc, rectangle, ellipse, rounded
 * rectangle, and the freehand curve. Press, drag, release; the new shape is selected and
 * the tool stays on for the next one.
 */
import { Tool } from './tool.js';
import { dist, smoothStroke } from '../geometry.js';

/** @typedef {import('../geometry.js').Pt} Pt */
/** @typedef {import('./tool.js').Mods} Mods */

/** Screen pixels within which a freehand stroke that ends at its start is closed. */
export const CLOSE_PIXELS = 8;
/** Screen pixels of tolerance when a freehand stroke is simplified. */
export const SMOOTH_PIXELS = 1.5;

export class DragShapeTool extends Tool {
  /** @param {import('../editor.js').Editor} editor @param {'line'|'arc'|'rect'|'ellipse'|'roundrect'} kind */
  constructor(editor, kind) {
    super(editor, kind);
    this.kind = kind;
    /** @type {string | null} */
    this.shapeId = null;
    this.flip = false;
    this.snaps = true;
  }

  snapExclude() {
    return this.shapeId ? [this.shapeId] : [];
  }

  onDragStart(/** @type {Pt} */ p, /** @type {Mods} */ mods) {
    this.flip = false;
    this.shapeId = this.editor.createShape(this.geometry(p, mods));
  }

  onDrag(/** @type {Pt} */ p, /** @type {Mods} */ mods) {
    if (!this.shapeId) return;
    const s = this.editor.store.get(this.shapeId);
    if (s) this.editor.store.put([{ ...s, ...this.geometry(p, mods) }]);
  }

  onDragEnd(/** @type {Pt} */ p, /** @type {Mods} */ mods) {
    this.onDrag(p, mods);
    if (this.shapeId) this.editor.select([this.shapeId]);
    this.shapeId = null;
    this.editor.mark('done');
  }

  onCancel() {
    this.shapeId = null;
  }

  /** Escape when idle: the shape just drawn is no longer selected (a colour picked next is for the next shape). */
  onIdleEscape() {
    if (!this.editor.selection.length) return false;
    this.editor.select([]);
    return true;
  }

  onKey(/** @type {string} */ key, /** @type {Mods} */ mods) {
    if (this.kind === 'arc' && this.state === 'dragging' && (key === 'f' || key === 'F')) {
      this.flip = !this.flip;
      this.onDrag(this.last, mods);
      return true;
    }
    return false;
  }

  /** The shape's geometry for a drag from the origin to `p`. @param {Pt} p @param {Mods} mods */
  geometry(p, mods) {
    const [x0, y0] = this.origin;
    let [x1, y1] = p;
    if (this.kind === 'line' || this.kind === 'arc') {
      if (this.kind === 'line' && mods.shift) {
        // Snap to multiples of 45°.
        const a = Math.round(Math.atan2(y1 - y0, x1 - x0) / (Math.PI / 4)) * (Math.PI / 4);
        const r = dist(this.origin, p);
        x1 = x0 + r * Math.cos(a);
        y1 = y0 + r * Math.sin(a);
      }
      return { kind: this.kind, x1: x0, y1: y0, x2: x1, y2: y1, ...(this.kind === 'arc' ? { flip: this.flip } : {}) };
    }
    if (mods.shift) {
      // Square / circle.
      const side = Math.max(Math.abs(x1 - x0), Math.abs(y1 - y0));
      x1 = x0 + Math.sign(x1 - x0 || 1) * side;
      y1 = y0 + Math.sign(y1 - y0 || 1) * side;
    }
    const box = { x: Math.min(x0, x1), y: Math.min(y0, y1), w: Math.abs(x1 - x0), h: Math.abs(y1 - y0) };
    if (this.kind === 'roundrect') {
      return { kind: 'roundrect', ...box, r: Math.min(box.w, box.h) * 0.2 };
    }
    return { kind: this.kind, ...box };
  }
}

export class FreehandTool extends Tool {
  /** @param {import('../editor.js').Editor} editor */
  constructor(editor) {
    super(editor, 'path');
    /** @type {Pt[]} */
    this.points = [];
    /** @type {string | null} */
    this.shapeId = null;
  }

  onPointing(/** @type {Pt} */ p) {
    this.points = [p];
  }

  onDragStart(/** @type {Pt} */ p) {
    this.points.push(p);
    this.shapeId = this.editor.createShape({ kind: 'path', ...this.curve(false) });
  }

  onDrag(/** @type {Pt} */ p) {
    this.points.push(p);
    this.updateShape(false);
  }

  onDragEnd(/** @type {Pt} */ p) {
    this.points.push(p);
    this.updateShape(true);
    if (this.shapeId) this.editor.select([this.shapeId]);
    this.shapeId = null;
    this.points = [];
    this.editor.mark('done');
  }

  onCancel() {
    this.shapeId = null;
    this.points = [];
  }

  /** @param {boolean} final */
  updateShape(final) {
    if (!this.shapeId) return;
    const s = this.editor.store.get(this.shapeId);
    if (s) this.editor.store.put([{ ...s, ...this.curve(final) }]);
  }

  /** The stroke so far as Béziers; when done, closed if it ends where it began. @param {boolean} final */
  curve(final) {
    const px = this.editor.pixelSize;
    const pts = this.points;
    let closed = false;
    let use = pts;
    if (final && pts.length > 3) {
      const length = pts.slice(1).reduce((acc, q, i) => acc + dist(q, pts[i]), 0);
      if (dist(pts[0], pts[pts.length - 1]) <= CLOSE_PIXELS * px && length > 4 * CLOSE_PIXELS * px) {
        closed = true;
        use = pts.slice(0, -1).concat([pts[0]]);
      }
    }
    const { start, curves } = smoothStroke(use, SMOOTH_PIXELS * px);
    return { start, curves, closed };
  }
}
