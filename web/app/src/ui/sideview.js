// @ts-check
/**
 * The side view of the layout: every part instance as the band it occupies in depth
 * (front to the left) over its height in the clipart. Dragging a band moves its depth;
 * dragging its front or back edge changes its thickness with the other face kept where
 * it is (so both the thickness and the depth are locked); both as one undo step per
 * drag, re-solved as the pointer moves.
 *
 * Bands of identical parts lie exactly on top of each other: a click picks the front
 * one, a click again at the same place picks the next one behind it, and the list under
 * the view names every band under the last click. The view zooms about the pointer with
 * the wheel, pans by dragging the empty background, fits again with a double-click or
 * Fit, and is resized by dragging its left edge (the width is saved with the drawing).
 */
import { s, h, svgPoint, unitsPerPixel, frameThrottle } from './dom.js';
import * as A from '../core/annotations.js';
import { zoomAbout, panBy, wheelFactor } from '../core/viewport.js';

/** Screen pixels of a band's edge that grab the thickness. */
const EDGE_PIXELS = 5;
/** Screen pixels within which a second click counts as "at the same place". */
const SAME_PLACE_PIXELS = 4;
/** The thinnest a drag makes a part, as a share of the clipart's height. */
const MIN_THICKNESS = 0.002;

/** @typedef {{x: number, y: number, w: number, h: number}} ViewBox */
/** @typedef {{inst: any, x0: number, x1: number, y0: number, y1: number}} Band */

export class SideView {
  /** @param {import('./main.js').App} app */
  constructor(app) {
    this.app = app;
    this.svg = /** @type {SVGSVGElement} */ (/** @type {unknown} */ (document.getElementById('sideview')));
    this.box = /** @type {HTMLElement} */ (this.svg.closest('.side-box'));
    /** @type {any} */
    this.drag = null;
    /** @type {ViewBox | null} the view while a drag is under way */
    this.frozenBox = null;
    /** @type {ViewBox | null} the user's zoom and pan; null: fitted to the layout */
    this.zoom = null;
    /** @type {string | null} the instance picked last (the one a drag moves where bands overlap) */
    this.picked = null;
    /** @type {{at: [number, number], ids: string[]} | null} the bands under the last click (`at` in screen pixels) */
    this.stack = null;
    this.update = frameThrottle(() => this.draw());
    this.svg.addEventListener('pointerdown', (e) => this.onDown(e));
    this.svg.addEventListener('pointermove', (e) => this.onMove(e));
    this.svg.addEventListener('pointerup', (e) => this.onUp(e));
    this.svg.addEventListener('pointercancel', () => this.cancel());
    this.svg.addEventListener('dblclick', (e) => {
      if (!this.bandsAt(svgPoint(this.svg, e)).length) this.fit();
    });
    this.svg.addEventListener('wheel', (e) => {
      e.preventDefault();
      const vb = this.viewBox();
      this.zoom = zoomAbout(vb, svgPoint(this.svg, e), wheelFactor(e.ctrlKey ? e.deltaY * 4 : e.deltaY), this.autoBox());
      this.update();
    }, { passive: false });
    window.addEventListener('keydown', (e) => {
      if (e.key === 'Escape' && this.drag) {
        this.cancel();
        e.stopPropagation();
      }
    }, true);
    this.buildChrome();
    new ResizeObserver(() => this.update()).observe(this.svg);
    this.draw();
  }

  /** The Fit button, the list of overlapping bands and the resize grip. */
  buildChrome() {
    const head = this.box?.querySelector('.side-head');
    head?.append(h('button', { id: 'side-fit', class: 'small', title: 'Fit the layout (double-click the background)', text: 'Fit', onclick: () => this.fit() }));
    this.stackList = h('div', { id: 'side-stack', class: 'side-stack', 'aria-live': 'polite' });
    this.box?.append(this.stackList);
    const grip = h('div', { id: 'side-grip', class: 'side-grip', role: 'separator', 'aria-orientation': 'vertical', title: 'Drag to resize the side view' });
    this.box?.prepend(grip);
    const row = /** @type {HTMLElement | null} */ (this.box?.parentElement ?? null);
    const saved = Number(this.app.settings.sideWidth);
    if (row && Number.isFinite(saved) && saved > 0) row.style.setProperty('--side-w', `${saved}px`);
    /** @type {{x: number, w: number} | null} */
    let resizing = null;
    grip.addEventListener('pointerdown', (e) => {
      if (!this.box || e.button !== 0) return;
      grip.setPointerCapture(e.pointerId);
      resizing = { x: e.clientX, w: this.box.getBoundingClientRect().width };
      e.preventDefault();
    });
    grip.addEventListener('pointermove', (e) => {
      if (!resizing || !row) return;
      const max = row.getBoundingClientRect().width - 120;
      const w = Math.round(Math.max(120, Math.min(max, resizing.w - (e.clientX - resizing.x))));
      row.style.setProperty('--side-w', `${w}px`);
    });
    grip.addEventListener('pointerup', () => {
      if (!resizing || !this.box) return;
      resizing = null;
      this.app.settings.sideWidth = Math.round(this.box.getBoundingClientRect().width);
      this.app.scheduleSave();
      this.update();
    });
  }

  fit() {
    this.zoom = null;
    this.update();
  }

  /** The layout's extent: depth range (w grows to the left) by the clipart's height. @returns {ViewBox} */
  autoBox() {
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

  /** @returns {ViewBox} */
  viewBox() {
    return this.frozenBox ?? this.zoom ?? this.autoBox();
  }

  /** Every instance's band, back to front (the front-most is drawn last). @returns {Band[]} */
  bands() {
    const layout = this.app.layout;
    if (!layout) return [];
    const parts = new Map(this.app.project.clipart.parts.map((/** @type {any} */ p) => [p.id, p]));
    const order = layout.instances.slice().sort((/** @type {any} */ a, /** @type {any} */ b) => (a.z + a.d / 2) - (b.z + b.d / 2));
    /** @type {Band[]} */
    const out = [];
    for (const inst of order) {
      const p = parts.get(inst.part);
      if (!p) continue;
      const x0 = -(inst.z + inst.d / 2);
      out.push({ inst, x0, x1: x0 + inst.d, y0: p.bbox[1], y1: p.bbox[3] });
    }
    return out;
  }

  /** The bands under a point, front-most first. @param {[number, number]} p @returns {Band[]} */
  bandsAt(p) {
    const px = unitsPerPixel(this.svg);
    const min = 2 * px; // a band thinner than the pointer can still be hit
    return this.bands()
      .filter((b) => p[1] >= b.y0 && p[1] <= b.y1 && p[0] >= Math.min(b.x0, (b.x0 + b.x1) / 2 - min) && p[0] <= Math.max(b.x1, (b.x0 + b.x1) / 2 + min))
      .reverse();
  }

  /** The band edge under a point, the picked band's first. @param {[number, number]} p @returns {{band: Band, side: 'front' | 'back'} | null} */
  edgeAt(p) {
    const tol = EDGE_PIXELS * unitsPerPixel(this.svg) / 2;
    const all = this.bands().reverse();
    const first = all.filter((b) => b.inst.id === this.picked).concat(all.filter((b) => b.inst.id !== this.picked));
    for (const band of first) {
      if (p[1] < band.y0 || p[1] > band.y1) continue;
      const [df, db] = [Math.abs(p[0] - band.x0), Math.abs(p[0] - band.x1)];
      // Thin bands: the nearer edge, and only near the outside of the band; the picked
      // band's nearer edge from either side (another band's face on the same line must
      // not take the press a hair inside it).
      const wide = band.x1 - band.x0 > 4 * tol || band.inst.id === this.picked;
      if (df <= tol && df <= db && (wide || p[0] <= band.x0)) return { band, side: 'front' };
      if (db <= tol && (wide || p[0] >= band.x1)) return { band, side: 'back' };
    }
    return null;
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
    this.drawStack();
    if (!layout) return;
    this.svg.append(s('line', { class: 'axis', x1: 0, x2: 0, y1: vb.y - vb.h * 10, y2: vb.y + vb.h * 11 }));
    const parts = new Map(app.project.clipart.parts.map((/** @type {any} */ p) => [p.id, p]));
    const ann = app.editor.annotations();
    const px = unitsPerPixel(this.svg);
    const sel = new Set(app.reference?.selection ?? []);
    for (const band of this.bands()) {
      const inst = band.inst;
      const p = parts.get(inst.part);
      const locks = A.partOf(ann, this.lockKey(inst));
      const g = s('g', { 'data-instance': inst.id });
      const rect = s('rect', {
        class: `inst${sel.has(inst.part) ? ' selected' : ''}${this.picked === inst.id ? ' picked' : ''}${locks.depth !== undefined ? ' locked-depth' : ''}${locks.thickness !== undefined ? ' locked-thickness' : ''}`,
        x: band.x0, y: band.y0, width: Math.max(inst.d, px), height: band.y1 - band.y0, fill: p?.fill ?? '#ccc',
      });
      rect.append(s('title', { text: `${inst.id}: depth ${inst.z.toFixed(2)}, thickness ${inst.d.toFixed(2)}` }));
      rect.addEventListener('pointerenter', () => app.hoverPart(inst.part));
      rect.addEventListener('pointerleave', () => app.hoverPart(null));
      g.append(rect);
      const ew = EDGE_PIXELS * px;
      for (const side of ['front', 'back']) {
        const ex = side === 'front' ? band.x0 - ew / 2 : band.x1 - ew / 2;
        g.append(s('rect', { class: 'edge', 'data-edge': side, x: ex, y: band.y0, width: ew, height: band.y1 - band.y0 }));
      }
      this.svg.append(g);
    }
  }

  /** The bands under the last click, each a button that picks it. */
  drawStack() {
    const list = this.stackList;
    if (!list) return;
    const ids = this.stack?.ids ?? [];
    if (ids.length < 2) {
      list.replaceChildren();
      return;
    }
    list.replaceChildren(
      h('span', { class: 'hint', text: `${ids.length} here (click again for the next):` }),
      ...ids.map((id) => h('button', {
        class: `small${id === this.picked ? ' on' : ''}`, 'data-instance': id, text: id,
        onclick: () => this.pick(id),
        onpointerenter: () => this.app.hoverPart(this.partOf(id)),
        onpointerleave: () => this.app.hoverPart(null),
      })),
    );
  }

  /** @param {string} id */
  partOf(id) {
    return this.app.layout?.instances?.find((/** @type {any} */ i) => i.id === id)?.part ?? id.replace(/@\d+$/, '');
  }

  /** Picks an instance: the reference selects its part. @param {string} id */
  pick(id) {
    this.picked = id;
    const part = this.partOf(id);
    this.app.reference.setSelection([part]);
    this.app.partsSelected([part]);
    this.update();
  }

  /** Locks go on the instance dragged (`part@k` for a copy, the part id otherwise). @param {any} inst */
  lockKey(inst) {
    return inst.id;
  }

  /**
   * Where a drag of `inst` writes its `field` lock: on the instance, unless a lock that
   * already binds it is elsewhere — its part's (a thickness for every copy), or another
   * member's of its same-depth / same-thickness group. A second lock in the group would
   * contradict the first the moment the drag starts: dragging one front leg of a pair
   * whose other leg holds the group's depth moves that lock, so the pair moves.
   * @param {any} ann @param {any} inst @param {'depth' | 'thickness'} field
   */
  lockHolder(ann, inst, field) {
    if (A.partOf(ann, inst.id)[field] !== undefined) return inst.id;
    if (inst.id !== inst.part && A.partOf(ann, inst.part)[field] !== undefined) return inst.part;
    const groups = /** @type {string[][]} */ ((field === 'depth' ? ann.same_depth : ann.same_thickness) ?? []);
    for (const g of groups) {
      if (!g.includes(inst.id) && !g.includes(inst.part)) continue;
      const holder = g.find((m) => A.partOf(ann, m)[field] !== undefined);
      if (holder) return holder;
    }
    return this.lockKey(inst);
  }

  /** @param {PointerEvent} e */
  onDown(e) {
    if (e.button !== 0 || !this.app.layout) return;
    e.preventDefault();
    this.svg.setPointerCapture(e.pointerId);
    const p = svgPoint(this.svg, e);
    const edge = this.edgeAt(p);
    const under = this.bandsAt(p);
    if (!edge && !under.length) {
      this.drag = { field: 'pan', last: [e.clientX, e.clientY] };
      this.frozenBox = null;
      // A press on the background: the list of the last click's bands goes.
      if (this.stack) {
        this.stack = null;
        this.drawStack();
      }
      return;
    }
    this.frozenBox = this.viewBox();
    let band, field;
    if (edge) {
      band = edge.band;
      field = edge.side;
    } else {
      // The picked band if it is under the pointer, else the front-most.
      band = under.find((b) => b.inst.id === this.picked) ?? under[0];
      field = 'depth';
    }
    const ids = under.map((b) => b.inst.id);
    // Screen pixels: the view may have been re-fitted since (a new layout).
    const samePlace = !!this.stack && Math.hypot(e.clientX - this.stack.at[0], e.clientY - this.stack.at[1]) <= SAME_PLACE_PIXELS &&
      this.stack.ids.join('\n') === ids.join('\n');
    this.drag = {
      inst: band.inst, field, start: p, z: band.inst.z, d: band.inst.d, moved: false,
      // A click (no drag) on the band already picked, where others lie under it, picks the next.
      cycle: field === 'depth' && samePlace && this.picked === band.inst.id && ids.length > 1 ? ids : null,
    };
    this.stack = { at: [e.clientX, e.clientY], ids };
    this.app.editor.mark(`side ${field === 'depth' ? 'depth' : 'thickness'}`);
    this.pick(band.inst.id);
  }

  /** @param {PointerEvent} e */
  onMove(e) {
    const d = this.drag;
    if (!d) return;
    if (d.field === 'pan') {
      const k = unitsPerPixel(this.svg);
      this.zoom = panBy(this.viewBox(), (e.clientX - d.last[0]) * k, (e.clientY - d.last[1]) * k);
      d.last = [e.clientX, e.clientY];
      this.update();
      return;
    }
    const [x] = svgPoint(this.svg, e);
    if (!d.moved && Math.abs(x - d.start[0]) < 2 * unitsPerPixel(this.svg)) return;
    // The annotations as they were on press: each move sets the locks from there.
    const ann = d.ann ?? (d.ann = this.app.editor.annotations());
    let next;
    if (d.field === 'depth') {
      next = A.setLock(ann, this.lockHolder(ann, d.inst, 'depth'), 'depth', d.z - (x - d.start[0]));
    } else {
      // Screen x is −w. The face not dragged stays: only the dragged one follows.
      const c = this.app.project.clipart;
      const min = Math.max(1e-3, MIN_THICKNESS * (c.view_box[3] - c.view_box[1]));
      let front = d.z + d.d / 2, back = d.z - d.d / 2;
      if (d.field === 'front') front = Math.max(back + min, -x);
      else back = Math.min(front - min, -x);
      next = A.setLock(A.setLock(ann, this.lockHolder(ann, d.inst, 'thickness'), 'thickness', front - back), this.lockHolder(ann, d.inst, 'depth'), 'depth', (front + back) / 2);
    }
    d.moved = true;
    // Live: inside the mark set on press, so the whole drag is one undo step.
    this.app.editor.store.put([{ id: 'annotations', type: 'annotations', data: next }]);
  }

  /** @param {PointerEvent} _e */
  onUp(_e) {
    const d = this.drag;
    if (!d) return;
    this.drag = null;
    this.frozenBox = null;
    if (d.field !== 'pan') {
      this.app.editor.mark('done');
      if (!d.moved && d.cycle) {
        const i = d.cycle.indexOf(d.inst.id);
        this.pick(d.cycle[(i + 1) % d.cycle.length]);
      }
    }
    this.update();
  }

  cancel() {
    if (!this.drag) return;
    const pan = this.drag.field === 'pan';
    this.drag = null;
    this.frozenBox = null;
    if (!pan) this.app.editor.history.bail();
    this.update();
  }
}
