// @ts-check
/**
 * The side view of the layout: every part instance as the band it occupies in depth
 * (front to the left) over its height in the clipart. Dragging a band moves its depth,
 * dragging its left or right edge changes its thickness; both set locks, as one undo step
 * per drag, and re-solve as the pointer moves.
 */
import { s, svgPoint, unitsPerPixel, frameThrottle } from './dom.js';
import * as A from '../core/annotations.js';

/** Screen pixels of a band's edge that grab the thickness. */
const EDGE_PIXELS = 4;

export class SideView {
  /** @param {import('./main.js').App} app */
  constructor(app) {
    this.app = app;
    this.svg = /** @type {SVGSVGElement} */ (/** @type {unknown} */ (document.getElementById('sideview')));
    /** @type {any} */
    this.drag = null;
    this.frozenBox = null;
    this.update = frameThrottle(() => this.draw());
    this.svg.addEventListener('pointermove', (e) => this.onMove(e));
    this.svg.addEventListener('pointerup', (e) => this.onUp(e));
    this.svg.addEventListener('pointercancel', () => this.cancel());
    window.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.drag) {
        this.cancel();
        e.stopPropagation();
      }
    }, true);
    this.draw();
  }

  /** The viewBox: depth range of the layout (w grows to the left) by the clipart's height. */
  viewBox() {
    if (this.frozenBox) return this.frozenBox;
    const c = this.app.project.clipart;
    const [, y0, , y1] = c.view_box;
    const inst = this.app.layout?.instances ?? [];
    let lo = Infinity, hi = -Infinity;
    for (const i of inst) {
      lo = Math.min(lo, i.z - i.d / 2);
      hi = Math.max(hi, i.z + i.d / 2);
    }
    if (!Number.isFinite(lo)) { lo = -1; hi = 1; }
    const depth = Math.max(hi - lo, (y1 - y0) * 0.2);
    const mid = (lo + hi) / 2;
    const pad = (y1 - y0) * 0.08;
    // x = −w, so the front (large w) is on the left.
    return { x: -(mid + depth / 2) - pad, y: y0 - pad, w: depth + 2 * pad, h: y1 - y0 + 2 * pad };
  }

  draw() {
    const app = this.app;
    const layout = app.layout;
    const vb = this.viewBox();
    this.svg.setAttribute('viewBox', `${vb.x} ${vb.y} ${vb.w} ${vb.h}`);
    this.svg.setAttribute('preserveAspectRatio', 'xMidYMid meet');
    this.svg.replaceChildren();
    const note = /** @type {HTMLElement} */ (document.getElementById('side-note'));
    note.hidden = !!layout;
    note.textContent = app.project.pipeline ? 'solving…' : 'No layout: this build has no solver.';
    if (!layout) return;
    this.svg.append(s('line', { class: 'axis', x1: 0, x2: 0, y1: vb.y, y2: vb.y + vb.h }));
    const parts = new Map(app.project.clipart.parts.map((/** @type {any} */ p) => [p.id, p]));
    const ann = app.editor.annotations();
    const px = unitsPerPixel(this.svg);
    const sel = new Set(app.reference?.selection ?? []);
    // Back to front, so the front-most band is on top and gets the pointer.
    const order = layout.instances.slice().sort((/** @type {any} */ a, /** @type {any} */ b) => (a.z + a.d / 2) - (b.z + b.d / 2));
    for (const inst of order) {
      const p = parts.get(inst.part);
      if (!p) continue;
      const [, by0, , by1] = p.bbox;
      const x = -(inst.z + inst.d / 2);
      const lockKey = this.lockKey(inst);
      const locks = A.partOf(ann, lockKey);
      const g = s('g', { 'data-instance': inst.id });
      const band = s('rect', {
        class: `inst${sel.has(inst.part) ? ' selected' : ''}${locks.depth !== undefined ? ' locked-depth' : ''}${locks.thickness !== undefined ? ' locked-thickness' : ''}`,
        x, y: by0, width: Math.max(inst.d, px), height: by1 - by0, fill: p.fill ?? '#ccc',
      });
      band.append(s('title', { text: `${inst.id}: depth ${inst.z.toFixed(2)}, thickness ${inst.d.toFixed(2)}` }));
      band.addEventListener('pointerdown', (e) => this.onDown(e, inst, 'depth'));
      band.addEventListener('pointerenter', () => app.hoverPart(inst.part));
      band.addEventListener('pointerleave', () => app.hoverPart(null));
      g.append(band);
      const ew = EDGE_PIXELS * px;
      for (const side of ['front', 'back']) {
        const ex = side === 'front' ? x - ew / 2 : x + inst.d - ew / 2;
        const edge = s('rect', { class: 'edge', 'data-edge': side, x: ex, y: by0, width: ew, height: by1 - by0 });
        edge.addEventListener('pointerdown', (e) => this.onDown(e, inst, 'thickness'));
        g.append(edge);
      }
      this.svg.append(g);
    }
  }

  /** One copy is locked by its instance id, a part with one copy by its part id. @param {any} inst */
  lockKey(inst) {
    return inst.id;
  }

  /** @param {PointerEvent} e @param {any} inst @param {'depth' | 'thickness'} field */
  onDown(e, inst, field) {
    if (e.button !== 0) return;
    e.stopPropagation();
    e.preventDefault();
    this.svg.setPointerCapture(e.pointerId);
    this.frozenBox = this.viewBox();
    this.drag = { inst, field, start: svgPoint(this.svg, e), z: inst.z, d: inst.d, moved: false };
    this.app.editor.mark(`side ${field}`);
    this.app.reference.setSelection([inst.part]);
    this.app.partsSelected([inst.part]);
  }

  /** @param {PointerEvent} e */
  onMove(e) {
    const d = this.drag;
    if (!d) return;
    const [x] = svgPoint(this.svg, e);
    const w = -x;
    const ann = this.app.editor.annotations();
    const key = this.lockKey(d.inst);
    let next;
    if (d.field === 'depth') {
      const z = d.z - (x - d.start[0]);
      next = A.setLock(ann, key, 'depth', z);
    } else {
      const thick = Math.max(0.05, 2 * Math.abs(w - d.z));
      next = A.setLock(ann, key, 'thickness', thick);
    }
    d.moved = true;
    // Live: inside the mark set on press, so the whole drag is one undo step.
    this.app.editor.store.put([{ id: 'annotations', type: 'annotations', data: next }]);
  }

  /** @param {PointerEvent} _e */
  onUp(_e) {
    if (!this.drag) return;
    this.drag = null;
    this.frozenBox = null;
    this.app.editor.mark('done');
    this.update();
  }

  cancel() {
    if (!this.drag) return;
    this.drag = null;
    this.frozenBox = null;
    this.app.editor.history.bail();
    this.update();
  }
}
