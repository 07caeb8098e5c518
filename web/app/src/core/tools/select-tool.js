// @ts-check
/**
 * The select tool: click a shape to select it (Shift adds or removes), drag a selected
 * shape to move the selection, drag one of the eight handles of the selection box to
 * resize it (Shift keeps the proportions), drag on empty canvas to select by a box.
 * Delete or Backspace deletes the selection; arrow keys nudge it; Escape cancels a drag,
 * or else clears the selection. A move snaps: the selection's point nearest to where it
 * was grabbed (a corner, an end, a midpoint, the centre) lands on the scaffold's or
 * another shape's points and edges; a resize snaps the handle dragged.
 */
import { Tool } from './tool.js';
import { boxOf, boxesIntersect } from '../geometry.js';
import { bounds, transformShape, moveShape } from '../shapes.js';
import { shapeSnapGeometry } from '../snap.js';

/** @typedef {import('../geometry.js').Pt} Pt */
/** @typedef {import('../geometry.js').Box} Box */
/** @typedef {import('./tool.js').Mods} Mods */

/** Screen pixels around a handle that grab it. */
export const HANDLE_PIXELS = 6;

export const HANDLES = ['nw', 'n', 'ne', 'e', 'se', 's', 'sw', 'w'];

/** Where a handle sits on a box. @param {Box} b @param {string} h @returns {Pt} */
export function handlePoint(b, h) {
  const x = h.includes('w') ? b.x0 : h.includes('e') ? b.x1 : (b.x0 + b.x1) / 2;
  const y = h.includes('n') ? b.y0 : h.includes('s') ? b.y1 : (b.y0 + b.y1) / 2;
  return [x, y];
}

/** The handle on the other side. @param {string} h */
function opposite(h) {
  return h.replace(/[nsew]/g, (c) => /** @type {Record<string,string>} */ ({ n: 's', s: 'n', e: 'w', w: 'e' })[c]);
}

export class SelectTool extends Tool {
  /** @param {import('../editor.js').Editor} editor */
  constructor(editor) {
    super(editor, 'select');
    /** @type {'move' | 'resize' | 'brush' | null} */
    this.mode = null;
    /** @type {string | null} */
    this.handle = null;
    /** @type {Map<string, import('../store.js').Rec>} */
    this.snapshot = new Map();
    /** @type {Box | null} the selection box when the drag began */
    this.startBox = null;
    /** @type {Box | null} the box being brushed, for the UI to draw */
    this.brush = null;
    /** @type {string[]} */
    this.brushBase = [];
    /** @type {string | null} the shape pressed on, when it was not selected */
    this.pressed = null;
    /** @type {Pt | null} the selection's point that snaps during a move */
    this.grip = null;
  }

  /** The selection's snap point nearest to `p`. @param {Pt} p @returns {Pt | null} */
  gripNear(p) {
    /** @type {Pt | null} */
    let best = null;
    let bestD = Infinity;
    for (const s of this.snapshot.values()) {
      const b = bounds(s);
      /** @type {Pt[]} */
      const pts = [...shapeSnapGeometry(s).points.map((q) => q.point), [b.x0, b.y0], [b.x1, b.y0], [b.x1, b.y1], [b.x0, b.y1]];
      for (const q of pts) {
        const d = Math.hypot(q[0] - p[0], q[1] - p[1]);
        if (d < bestD) {
          bestD = d;
          best = q;
        }
      }
    }
    return best;
  }

  onPointing(/** @type {Pt} */ p, /** @type {Mods} */ mods) {
    const ed = this.editor;
    this.snapshot = new Map();
    this.pressed = null;
    const box = ed.selectionBounds();
    const handle = box ? this.handleAt(box, p) : null;
    if (handle) {
      this.mode = 'resize';
      this.handle = handle;
    } else {
      const hit = ed.hitTest(p);
      if (hit) {
        this.mode = 'move';
        if (!ed.selection.includes(hit)) {
          ed.select(mods.shift ? [...ed.selection, hit] : [hit]);
        } else {
          this.pressed = hit;
        }
      } else {
        this.mode = 'brush';
        this.brushBase = mods.shift ? ed.selection.slice() : [];
        if (!mods.shift) ed.select([]);
      }
    }
    for (const id of ed.selection) {
      const s = ed.store.get(id);
      if (s) this.snapshot.set(id, s);
    }
    this.startBox = ed.selectionBounds();
    this.grip = this.mode === 'move' ? this.gripNear(this.rawOrigin ?? p) : null;
  }

  onDrag(/** @type {Pt} */ p, /** @type {Mods} */ mods) {
    const ed = this.editor;
    if (this.mode === 'move') {
      let dx = p[0] - this.origin[0];
      let dy = p[1] - this.origin[1];
      if (mods.shift) {
        if (Math.abs(dx) > Math.abs(dy)) dy = 0;
        else dx = 0;
      } else if (this.grip && ed.snapping && !mods.ctrl) {
        const hit = ed.snapHitAt([this.grip[0] + dx, this.grip[1] + dy], this.snapshot.keys());
        if (hit) {
          dx = hit.point[0] - this.grip[0];
          dy = hit.point[1] - this.grip[1];
          ed.snapHit = hit;
        }
      }
      ed.store.put([...this.snapshot.values()].map((s) => moveShape(s, dx, dy)));
    } else if (this.mode === 'resize' && this.startBox && this.handle) {
      // The handle dragged snaps like a point being drawn (not onto the selection itself).
      let q = p;
      if (ed.snapping && !mods.ctrl) {
        const hit = ed.snapHitAt(p, this.snapshot.keys());
        if (hit) {
          q = hit.point;
          ed.snapHit = hit;
        }
      }
      ed.store.put([...this.snapshot.values()].map((s) => transformShape(s, this.resizeMap(q, mods))));
    } else if (this.mode === 'brush') {
      this.brush = boxOf(this.origin, p);
      const inBox = ed
        .visibleShapes()
        .filter((s) => boxesIntersect(bounds(s), /** @type {Box} */ (this.brush)))
        .map((s) => s.id);
      ed.select([...new Set([...this.brushBase, ...inBox])]);
      ed.emit();
    }
  }

  onDragEnd(/** @type {Pt} */ p, /** @type {Mods} */ mods) {
    this.onDrag(p, mods);
    this.brush = null;
    this.mode = null;
    this.editor.mark('done');
    this.editor.emit();
  }

  onClick(/** @type {Pt} */ _p, /** @type {Mods} */ mods) {
    // A click on a shape that was already selected: Shift removes it, else it alone.
    if (this.pressed) {
      const ed = this.editor;
      ed.select(mods.shift ? ed.selection.filter((id) => id !== this.pressed) : [this.pressed]);
    }
    this.mode = null;
    this.pressed = null;
  }

  onCancel() {
    this.mode = null;
    this.brush = null;
    this.editor.emit();
  }

  onIdleEscape() {
    if (!this.editor.selection.length) return false;
    this.editor.select([]);
    return true;
  }

  onKey(/** @type {string} */ key, /** @type {Mods} */ mods) {
    const ed = this.editor;
    if (this.state !== 'idle') return false;
    if (key === 'Delete' || key === 'Backspace') {
      if (!ed.selection.length) return false;
      ed.deleteSelection();
      return true;
    }
    const step = (mods.shift ? 10 : 1) * ed.pixelSize;
    const arrows = /** @type {Record<string, Pt>} */ ({
      ArrowLeft: [-step, 0],
      ArrowRight: [step, 0],
      ArrowUp: [0, -step],
      ArrowDown: [0, step],
    });
    if (key in arrows && ed.selection.length) {
      const [dx, dy] = arrows[key];
      ed.moveSelection(dx, dy);
      return true;
    }
    return false;
  }

  /** The handle of `box` under `p`, if any. @param {Box} box @param {Pt} p */
  handleAt(box, p) {
    const tol = HANDLE_PIXELS * this.editor.pixelSize;
    for (const h of HANDLES) {
      const q = handlePoint(box, h);
      if (Math.abs(q[0] - p[0]) <= tol && Math.abs(q[1] - p[1]) <= tol) return h;
    }
    return null;
  }

  /** The scale about the opposite handle that takes the grabbed handle to `p`. */
  resizeMap(/** @type {Pt} */ p, /** @type {Mods} */ mods) {
    const box = /** @type {Box} */ (this.startBox);
    const h = /** @type {string} */ (this.handle);
    const anchor = handlePoint(box, opposite(h));
    const from = handlePoint(box, h);
    const w = from[0] - anchor[0];
    const hgt = from[1] - anchor[1];
    let sx = h.includes('e') || h.includes('w') ? (w === 0 ? 1 : (p[0] - anchor[0]) / w) : 1;
    let sy = h.includes('n') || h.includes('s') ? (hgt === 0 ? 1 : (p[1] - anchor[1]) / hgt) : 1;
    if (mods.shift && h.length === 2) {
      const s = Math.max(Math.abs(sx), Math.abs(sy));
      sx = Math.sign(sx || 1) * s;
      sy = Math.sign(sy || 1) * s;
    }
    return { sx, sy, ax: anchor[0] * (1 - sx), ay: anchor[1] * (1 - sy) };
  }
}
