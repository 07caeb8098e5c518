// @ts-check
/**
 * A tool is a small state machine: `idle` → `pointing` (button down, not moved yet) →
 * `dragging` (moved past the drag distance) → back to `idle` on button up. Escape, or a
 * lost pointer, cancels back to `idle` and reverts what the gesture changed (the history's
 * bail). Tools see pointer events in document units and talk to the editor only.
 */

/** @typedef {import('../geometry.js').Pt} Pt */
/** @typedef {{shift?: boolean, alt?: boolean, ctrl?: boolean}} Mods */

/** Screen pixels a press must travel before it is a drag. */
export const DRAG_PIXELS = 3;

export class Tool {
  /** @param {import('../editor.js').Editor} editor @param {string} name */
  constructor(editor, name) {
    this.editor = editor;
    this.name = name;
    /** @type {'idle' | 'pointing' | 'dragging'} */
    this.state = 'idle';
    /** @type {Pt} */
    this.origin = [0, 0];
    /** @type {Pt} */
    this.last = [0, 0];
    /** @type {Pt | null} where the press was, before snapping (what was pressed on) */
    this.rawOrigin = null;
    /** Whether the editor snaps this tool's points (drawing and point editing do). */
    this.snaps = false;
  }

  /** The shapes snapping must ignore during this gesture (the one being drawn). @returns {string[]} */
  snapExclude() {
    return [];
  }

  /** `p` is the point the tool uses (snapped), `raw` the pointer's. @param {Pt} p @param {Mods} mods @param {Pt} [raw] */
  down(p, mods, raw = p) {
    if (this.state !== 'idle') this.cancel();
    this.state = 'pointing';
    this.origin = p;
    this.rawOrigin = raw;
    this.last = p;
    this.editor.mark(`${this.name}`);
    this.onPointing(p, mods);
  }

  /** @param {Pt} p @param {Mods} mods @param {Pt} [raw] */
  move(p, mods, raw = p) {
    this.last = p;
    if (this.state === 'pointing') {
      // The hand's travel decides a drag, not the snapped point's (which may stay put).
      const o = this.rawOrigin ?? this.origin;
      const moved = Math.hypot(raw[0] - o[0], raw[1] - o[1]);
      if (moved < DRAG_PIXELS * this.editor.pixelSize) return;
      this.state = 'dragging';
      this.onDragStart(p, mods);
    }
    if (this.state === 'dragging') this.onDrag(p, mods);
    else this.onHover(p, mods);
  }

  /** @param {Pt} p @param {Mods} mods */
  up(p, mods) {
    this.last = p;
    const was = this.state;
    this.state = 'idle';
    if (was === 'dragging') this.onDragEnd(p, mods);
    else if (was === 'pointing') this.onClick(p, mods);
  }

  /** Escape: revert the gesture under way. Returns whether there was one. */
  cancel() {
    const was = this.state;
    this.state = 'idle';
    if (was === 'idle') return false;
    this.editor.history.bail();
    this.onCancel();
    return true;
  }

  /** @param {string} key @param {Mods} mods @returns {boolean} handled */
  key(key, mods) {
    if (key === 'Escape') return this.cancel() || this.onIdleEscape();
    return this.onKey(key, mods);
  }

  // Hooks for the tools.
  /** @param {Pt} _p @param {Mods} _m */ onPointing(_p, _m) {}
  /** @param {Pt} _p @param {Mods} _m */ onDragStart(_p, _m) {}
  /** @param {Pt} _p @param {Mods} _m */ onDrag(_p, _m) {}
  /** @param {Pt} _p @param {Mods} _m */ onDragEnd(_p, _m) {}
  /** @param {Pt} _p @param {Mods} _m */ onClick(_p, _m) {}
  /** @param {Pt} _p @param {Mods} _m */ onHover(_p, _m) {}
  onCancel() {}
  /** @returns {boolean} */ onIdleEscape() { return false; }
  /** @param {string} _k @param {Mods} _m @returns {boolean} */ onKey(_k, _m) { return false; }
}
