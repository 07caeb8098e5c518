// @ts-check
/**
 * The point tool (N, as in Inkscape's node tool): click a line, arc or curve to show its
 * anchors and handles, drag one to move it (snapped like drawing), Alt breaks a smooth
 * joint. Idle → Pointing (pressed on a point, a shape or nothing) → Dragging (the point
 * follows) → Idle; Escape during a drag puts the point back, Escape when idle clears the
 * selection. A drag is one undo step.
 */
import { Tool } from './tool.js';
import { POINT_KINDS, movePoint, pointAt } from '../points.js';
import { HANDLE_PIXELS } from './select-tool.js';

/** @typedef {import('../geometry.js').Pt} Pt */
/** @typedef {import('./tool.js').Mods} Mods */

export class PointTool extends Tool {
  /** @param {import('../editor.js').Editor} editor */
  constructor(editor) {
    super(editor, 'points');
    this.snaps = true;
    /** @type {{id: string, key: string} | null} the point being dragged */
    this.grab = null;
    /** @type {import('../store.js').Rec | null} the shape as it was when grabbed */
    this.before = null;
    /** @type {{id: string, key: string} | null} the point under the pointer, for the UI */
    this.hover = null;
  }

  /** The shapes whose points are shown: the selected lines, arcs and curves. */
  editable() {
    const ed = this.editor;
    return ed.selection.map((id) => ed.store.get(id)).filter((s) => s && POINT_KINDS.has(s.kind));
  }

  /** @param {Pt} p */
  pointAt(p) {
    return pointAt(/** @type {any[]} */ (this.editable()), p, HANDLE_PIXELS * this.editor.pixelSize);
  }

  /** Snapping never pulls the dragged point onto its own shape. */
  snapExclude() {
    return this.grab ? [this.grab.id] : [];
  }

  onPointing(/** @type {Pt} */ p, /** @type {Mods} */ mods) {
    const ed = this.editor;
    const hit = this.rawOrigin ? this.pointAt(this.rawOrigin) : this.pointAt(p);
    if (hit) {
      this.grab = { id: hit.id, key: hit.key };
      this.before = ed.store.get(hit.id) ?? null;
      return;
    }
    this.grab = null;
    const id = ed.hitTest(this.rawOrigin ?? p);
    const s = id ? ed.store.get(id) : null;
    if (s && POINT_KINDS.has(s.kind)) ed.select(mods.shift ? [...new Set([...ed.selection, s.id])] : [s.id]);
    else if (!mods.shift) ed.select([]);
  }

  onDrag(/** @type {Pt} */ p, /** @type {Mods} */ mods) {
    if (!this.grab || !this.before) return;
    this.editor.store.put([movePoint(this.before, this.grab.key, p, { breakJoint: !!mods.alt })]);
  }

  onDragEnd(/** @type {Pt} */ p, /** @type {Mods} */ mods) {
    this.onDrag(p, mods);
    this.grab = null;
    this.before = null;
    this.editor.mark('done');
  }

  onClick() {
    this.grab = null;
    this.before = null;
  }

  onHover(/** @type {Pt} */ p) {
    const hit = this.pointAt(p);
    const next = hit ? { id: hit.id, key: hit.key } : null;
    if (next?.id !== this.hover?.id || next?.key !== this.hover?.key) {
      this.hover = next;
      this.editor.emit();
    }
  }

  onCancel() {
    this.grab = null;
    this.before = null;
  }

  /** Delete or Backspace deletes the shapes being edited, as with the select tool. @param {string} key */
  onKey(key) {
    if (this.state !== 'idle' || (key !== 'Delete' && key !== 'Backspace') || !this.editor.selection.length) return false;
    this.editor.deleteSelection();
    return true;
  }

  onIdleEscape() {
    if (!this.editor.selection.length) return false;
    this.editor.select([]);
    return true;
  }
}
