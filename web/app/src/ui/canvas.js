// @ts-check
/**
 * The canvas area: the scaffold image under the drawing, the drawing's layers, and the
 * overlay (selection, snap marker, the point tool's anchors and handles, the strips of
 * the current drawing step). Pointer events go to the editor in document units.
 *
 * The view zooms about the pointer with the wheel (a trackpad pinch arrives as a wheel
 * with Ctrl) or a two-finger pinch on a touch screen, pans with Space+drag, the middle
 * button or the pinch's two fingers, and fits the page with the Fit button or Shift+1. The scaffold's SVG is also read as geometry (core/snap.js), so that
 * drawing snaps to its vertices, midpoints and edges.
 */
import { s, h, svgPoint, unitsPerPixel, frameThrottle } from './dom.js';
import { toSvgElement } from '../core/shapes.js';
import { HANDLES, handlePoint } from '../core/tools/select-tool.js';
import { editPoints, POINT_KINDS } from '../core/points.js';
import { parseScaffold, placeScaffold } from '../core/snap.js';
import { fitView, zoomAbout, panBy, wheelFactor, zoomOf } from '../core/viewport.js';

/** Where the clipboard is kept between page loads. */
const CLIPBOARD_KEY = 'clipflip.clipboard';

/** Milliseconds the scaffold must stay the same before it is read for snapping. */
const GEOMETRY_DELAY = 150;

/** The camera of a scaffold address (`view=…` or `az=…&el=…`), without revision and step. @param {string} url */
function camera(url) {
  const q = new URL(url, 'http://x/').searchParams;
  return ['view', 'az', 'el'].map((k) => `${k}=${q.get(k) ?? ''}`).join('&');
}

/** Whether a key event belongs to a text field. @param {KeyboardEvent} e */
function typing(e) {
  const t = /** @type {HTMLElement} */ (e.target);
  return !!t && (t.tagName === 'TEXTAREA' || t.tagName === 'SELECT' ||
    (t.tagName === 'INPUT' && !['checkbox', 'radio', 'range', 'button', 'color', 'file'].includes(/** @type {HTMLInputElement} */ (t).type)));
}

export class CanvasArea {
  /** @param {import('./main.js').App} app */
  constructor(app) {
    this.app = app;
    const ed = app.editor;
    this.svg = /** @type {SVGSVGElement} */ (/** @type {unknown} */ (document.getElementById('canvas')));
    const W = ed.width, H = ed.height;
    this.fit = fitView(W, H);
    this.view = { ...this.fit };
    this.svg.setAttribute('preserveAspectRatio', 'xMidYMid meet');
    this.page = s('rect', { class: 'page', x: 0, y: 0, width: W, height: H });
    this.scaffold = s('image', { id: 'scaffold', x: 0, y: 0, width: W, height: H, preserveAspectRatio: 'xMidYMid meet' });
    this.layersG = s('g', { id: 'drawing' });
    this.stepG = s('g', { class: 'step-strips' });
    this.overlay = s('g', { class: 'overlay' });
    this.svg.append(this.page, this.scaffold, this.stepG, this.layersG, this.overlay);
    this.render = frameThrottle(() => this.draw());
    ed.listen(this.render);
    /** @type {{url: string, geometry: Promise<import('../core/snap.js').ScaffoldGeometry | null>} | null} */
    this.geometry = null;
    /** @type {string[]} instances of the current step drawn with their host (outlined here) */
    this.stepExtras = [];
    /** @type {import('../core/snap.js').ScaffoldGeometry | null} the geometry snapped to */
    this.shownGeometry = null;
    /** @type {string | null} its address (without the step) */
    this.shownUrl = null;
    /** @type {{pointer: number, last: [number, number]} | null} a pan under way (screen pixels) */
    this.pan = null;
    this.space = false;
    /** Whether the pointer is over the canvas (Space is the hand there). */
    this.over = false;
    /** @type {Map<number, [number, number]>} the fingers on the canvas (screen pixels) */
    this.touches = new Map();
    /** @type {{dist: number, mid: [number, number]} | null} a two-finger pinch under way */
    this.pinch = null;
    /** @type {ReturnType<typeof setTimeout> | undefined} */
    this.geometryTimer = undefined;
    this.applyView();
    this.buildControls();
    this.keepClipboard();

    const mods = (/** @type {PointerEvent | MouseEvent} */ e) => ({ shift: e.shiftKey, alt: e.altKey, ctrl: e.ctrlKey || e.metaKey });
    this.svg.addEventListener('pointerdown', (e) => {
      this.svg.focus();
      if (e.pointerType === 'touch') {
        this.touches.set(e.pointerId, [e.clientX, e.clientY]);
        if (this.touches.size === 2) {
          // A second finger: a pinch, not a drawing. The first finger's gesture is undone.
          ed.tool.cancel();
          this.pinch = this.pinchState();
          e.preventDefault();
          return;
        }
        if (this.touches.size > 2 || this.pinch) return;
      }
      if (e.button === 1 || (e.button === 0 && this.space)) {
        this.pan = { pointer: e.pointerId, last: [e.clientX, e.clientY] };
        this.svg.setPointerCapture(e.pointerId);
        this.svg.classList.add('panning');
        e.preventDefault();
        return;
      }
      if (e.button !== 0) return;
      this.svg.setPointerCapture(e.pointerId);
      ed.pixelSize = unitsPerPixel(this.svg);
      ed.pointerDown(svgPoint(this.svg, e), mods(e));
      e.preventDefault();
    });
    this.svg.addEventListener('pointermove', (e) => {
      if (e.pointerType === 'touch' && this.touches.has(e.pointerId)) this.touches.set(e.pointerId, [e.clientX, e.clientY]);
      if (this.pinch) {
        this.onPinch();
        return;
      }
      if (this.pan) {
        const k = unitsPerPixel(this.svg);
        this.view = panBy(this.view, (e.clientX - this.pan.last[0]) * k, (e.clientY - this.pan.last[1]) * k);
        this.pan.last = [e.clientX, e.clientY];
        this.applyView();
        return;
      }
      ed.pointerMove(svgPoint(this.svg, e), mods(e));
      if (ed.tool.state !== 'idle') this.render();
    });
    const lift = (/** @type {PointerEvent} */ e) => {
      this.touches.delete(e.pointerId);
      if (this.touches.size < 2 && this.pinch) {
        this.pinch = null;
        return true;
      }
      return !!this.pinch;
    };
    this.svg.addEventListener('pointerup', (e) => {
      if (e.pointerType === 'touch' && (lift(e) || this.touches.size > 0)) return;
      if (this.pan) {
        this.pan = null;
        this.svg.classList.remove('panning');
        return;
      }
      if (e.button !== 0) return;
      ed.pointerUp(svgPoint(this.svg, e), mods(e));
    });
    this.svg.addEventListener('pointercancel', (e) => {
      if (e.pointerType === 'touch') lift(e);
      this.pan = null;
      ed.tool.cancel();
    });
    this.svg.addEventListener('pointerenter', () => (this.over = true));
    this.svg.addEventListener('pointerleave', () => {
      this.over = false;
      if (ed.tool.state === 'idle' && ed.snapHit) {
        ed.snapHit = null;
        this.render();
      }
    });
    // Double-click a line, arc or curve: edit its points.
    this.svg.addEventListener('dblclick', (e) => {
      if (ed.tool.name !== 'select') return;
      const id = ed.hitTest(svgPoint(this.svg, e));
      const shape = id ? ed.store.get(id) : null;
      if (shape && POINT_KINDS.has(shape.kind)) {
        ed.setTool('points');
        ed.select([shape.id]);
      }
    });
    this.svg.addEventListener('wheel', (e) => {
      e.preventDefault();
      if (e.shiftKey && !e.ctrlKey) {
        const k = unitsPerPixel(this.svg);
        this.view = panBy(this.view, -e.deltaX * k || -e.deltaY * k, 0);
        this.applyView();
        return;
      }
      // Pixel deltas; a pinch (ctrlKey) comes in small steps, so it counts more.
      const dy = e.deltaMode === 1 ? e.deltaY * 33 : e.deltaY;
      this.zoomAt(svgPoint(this.svg, e), wheelFactor(e.ctrlKey ? dy * 4 : dy));
    }, { passive: false });
    window.addEventListener('keydown', (e) => {
      if (typing(e)) return;
      if (e.key === ' ' && (this.over || document.activeElement === this.svg)) {
        // Space over the canvas is the hand (not a click of the focused button, not a scroll).
        e.preventDefault();
        if (!e.repeat) {
          this.space = true;
          this.svg.classList.add('pan-ready');
        }
      } else if (e.key === '!' || (e.shiftKey && e.code === 'Digit1')) {
        this.zoomToFit();
      } else if ((e.key === '+' || e.key === '=') && !e.ctrlKey) {
        this.zoomAt(this.centre(), 1.25);
      } else if (e.key === '-' && !e.ctrlKey) {
        this.zoomAt(this.centre(), 0.8);
      }
    });
    window.addEventListener('keyup', (e) => {
      if (e.key === ' ') {
        if (this.space) e.preventDefault();
        this.space = false;
        this.svg.classList.remove('pan-ready');
      }
    });
    window.addEventListener('blur', () => {
      this.space = false;
      this.svg.classList.remove('pan-ready');
    });
    new ResizeObserver(() => {
      ed.pixelSize = unitsPerPixel(this.svg);
      this.render();
    }).observe(this.svg);
    this.draw();
  }

  /** The zoom buttons and the snap toggle, floating over the canvas's corner. */
  buildControls() {
    const ed = this.app.editor;
    const box = /** @type {HTMLElement} */ (document.getElementById('canvas-box'));
    const snapping = this.app.settings.snap !== false;
    ed.snapping = snapping;
    this.zoomLabel = h('span', { class: 'zoom-label', id: 'zoom-label', title: 'Zoom (wheel or pinch; Space+drag pans)', text: '100%' });
    const snap = h('input', { type: 'checkbox', id: 'snap', checked: snapping });
    snap.addEventListener('change', () => {
      const on = /** @type {HTMLInputElement} */ (snap).checked;
      ed.setSnapping(on);
      this.app.settings.snap = on;
      this.app.scheduleSave();
    });
    const bar = h('div', { class: 'canvas-tools', role: 'toolbar', 'aria-label': 'View' }, [
      h('label', { class: 'snap-toggle', title: 'Snap to the scaffold’s corners, midpoints and edges and to your shapes (hold Ctrl to draw free)' }, [snap, ' Snap']),
      h('button', { id: 'zoom-out', class: 'small', title: 'Zoom out (-)', text: '−', onclick: () => this.zoomAt(this.centre(), 0.8) }),
      this.zoomLabel,
      h('button', { id: 'zoom-in', class: 'small', title: 'Zoom in (+)', text: '+', onclick: () => this.zoomAt(this.centre(), 1.25) }),
      h('button', { id: 'zoom-fit', class: 'small', title: 'Zoom to fit (Shift+1)', text: 'Fit', onclick: () => this.zoomToFit() }),
    ]);
    box.append(bar);
  }

  /**
   * The clipboard survives page loads (opening another clipart reloads the page), so a
   * shape copied in one drawing pastes into another's: it is kept in localStorage.
   */
  keepClipboard() {
    const ed = this.app.editor;
    try {
      const saved = localStorage.getItem(CLIPBOARD_KEY);
      if (saved) ed.restoreClipboard(JSON.parse(saved));
    } catch {
      // Storage off or a bad value: start with an empty clipboard.
    }
    let last = ed.clipboard;
    ed.listen(() => {
      if (ed.clipboard === last) return;
      last = ed.clipboard;
      try {
        if (last) localStorage.setItem(CLIPBOARD_KEY, JSON.stringify(last.shapes));
      } catch {
        // Full or off: the clipboard still works within this page.
      }
    });
  }

  /** The two fingers' distance and midpoint (screen pixels). */
  pinchState() {
    const [a, b] = [...this.touches.values()];
    return { dist: Math.max(1, Math.hypot(a[0] - b[0], a[1] - b[1])), mid: /** @type {[number, number]} */ ([(a[0] + b[0]) / 2, (a[1] + b[1]) / 2]) };
  }

  /** A pinch moved: zoom by the change of the fingers' distance about their midpoint, pan with it. */
  onPinch() {
    if (!this.pinch || this.touches.size < 2) return;
    const next = this.pinchState();
    const k = unitsPerPixel(this.svg);
    this.view = panBy(this.view, (next.mid[0] - this.pinch.mid[0]) * k, (next.mid[1] - this.pinch.mid[1]) * k);
    this.applyView();
    const at = svgPoint(this.svg, { clientX: next.mid[0], clientY: next.mid[1] });
    this.view = zoomAbout(this.view, at, next.dist / this.pinch.dist, this.fit);
    this.applyView();
    this.pinch = next;
  }

  /** The centre of the view, document units. @returns {[number, number]} */
  centre() {
    const r = this.svg.getBoundingClientRect();
    return svgPoint(this.svg, { clientX: r.left + r.width / 2, clientY: r.top + r.height / 2 });
  }

  /** @param {[number, number]} p @param {number} factor */
  zoomAt(p, factor) {
    this.view = zoomAbout(this.view, p, factor, this.fit);
    this.applyView();
  }

  zoomToFit() {
    this.view = { ...this.fit };
    this.applyView();
  }

  applyView() {
    const v = this.view;
    this.svg.setAttribute('viewBox', `${v.x} ${v.y} ${v.w} ${v.h}`);
    this.app.editor.pixelSize = unitsPerPixel(this.svg);
    if (this.zoomLabel) this.zoomLabel.textContent = `${Math.round(zoomOf(v, this.fit) * 100)}%`;
    this.render();
  }

  /** Shows the scaffold at `url` (null: none) with the opacity. @param {string | null} url @param {number} opacity */
  setScaffold(url, opacity) {
    if (url) {
      if (this.scaffold.getAttribute('href') !== url) this.scaffold.setAttribute('href', url);
      this.scaffold.removeAttribute('display');
      clearTimeout(this.geometryTimer);
      if (camera(url) !== camera(this.shownUrl ?? '')) {
        // Another view: the old one's outlines must not be snapped to; read the new one now.
        this.shownGeometry = null;
        this.shownUrl = null;
        this.app.editor.setScaffoldLines([]);
        this.loadGeometry(url);
      } else {
        // A new solve of the same view: read it once the scaffold stops changing (during
        // a depth drag one comes every few tens of milliseconds; fetching each twice
        // would halve the rate).
        this.geometryTimer = setTimeout(() => this.loadGeometry(url), GEOMETRY_DELAY);
      }
    } else {
      clearTimeout(this.geometryTimer);
      this.scaffold.setAttribute('display', 'none');
      this.app.editor.setScaffoldLines([]);
      this.shownGeometry = null;
      this.shownUrl = null;
    }
    this.scaffold.setAttribute('opacity', String(opacity));
  }

  /**
   * The geometry of the scaffold at `url` (its plain render: a step's highlight is the
   * same geometry), fetched once per address.
   * @param {string} url
   */
  geometryFor(url) {
    const u = new URL(url, location.href);
    u.searchParams.delete('step');
    const plain = `${u.pathname}?${u.searchParams}`;
    if (this.geometry?.url !== plain) {
      const geometry = fetch(plain, { cache: 'no-store' })
        .then((r) => (r.ok ? r.text() : null))
        .then((text) => (text ? parseScaffold(text) : null))
        .catch(() => null);
      this.geometry = { url: plain, geometry };
    }
    return this.geometry.geometry;
  }

  /** Makes the scaffold at `url` the one snapped to. @param {string} url */
  async loadGeometry(url) {
    const pending = this.geometryFor(url);
    const g = await pending;
    if (this.geometry?.geometry !== pending) return; // a newer scaffold came meanwhile
    this.shownGeometry = g;
    this.shownUrl = this.geometry.url;
    const ed = this.app.editor;
    ed.setScaffoldLines(g ? placeScaffold(g, { x: 0, y: 0, w: ed.width, h: ed.height }) : []);
    this.drawStep();
  }

  /** Outlines the step's strips (the host is highlighted in the scaffold itself). @param {string[]} ids */
  setStepExtras(ids) {
    this.stepExtras = ids;
    this.drawStep();
  }

  drawStep() {
    const ed = this.app.editor;
    this.stepG.replaceChildren();
    const g = this.shownGeometry;
    if (!g || !this.stepExtras.length) return;
    const want = new Set(this.stepExtras);
    for (const p of placeScaffold({ ...g, polylines: g.polylines.filter((q) => q.instance && want.has(q.instance)) }, { x: 0, y: 0, w: ed.width, h: ed.height })) {
      this.stepG.append(s('polygon', { class: 'step-strip', 'data-instance': p.instance ?? '', points: p.points.map((q) => q.join(',')).join(' ') }));
    }
  }

  draw() {
    const ed = this.app.editor;
    this.svg.setAttribute('class', `canvas-svg tool-${ed.tool.name}${this.space ? ' pan-ready' : ''}${this.pan ? ' panning' : ''}`);
    const shapes = ed.shapes();
    this.layersG.replaceChildren();
    for (const layer of ed.layers()) {
      const g = s('g', { class: `layer${layer.sketch ? ' sketch' : ''}`, 'data-layer': layer.id });
      if (!layer.visible) g.setAttribute('display', 'none');
      for (const shape of shapes) {
        if (shape.layer !== layer.id) continue;
        const el = toSvgElement(shape);
        g.append(s(el.tag, { ...el.attrs, 'data-id': shape.id }));
      }
      this.layersG.append(g);
    }
    this.overlay.replaceChildren();
    const box = ed.selectionBounds();
    const px = ed.pixelSize;
    if (box && ed.tool.name === 'select') {
      this.overlay.append(s('rect', { class: 'sel-box', x: box.x0, y: box.y0, width: box.x1 - box.x0, height: box.y1 - box.y0 }));
      const hs = 4 * px;
      for (const handle of HANDLES) {
        const [x, y] = handlePoint(box, handle);
        this.overlay.append(s('rect', { class: 'handle', 'data-handle': handle, x: x - hs, y: y - hs, width: 2 * hs, height: 2 * hs }));
      }
    }
    if (ed.tool.name === 'points') this.drawPoints();
    const brush = /** @type {any} */ (ed.tools.select).brush;
    if (brush && ed.tool.name === 'select') {
      this.overlay.append(s('rect', { class: 'brush', x: brush.x0, y: brush.y0, width: brush.x1 - brush.x0, height: brush.y1 - brush.y0 }));
    }
    this.drawSnap();
  }

  /** The point tool's anchors (squares) and handles (dots on their arms). */
  drawPoints() {
    const ed = this.app.editor;
    const px = ed.pixelSize;
    const tool = /** @type {import('../core/tools/point-tool.js').PointTool} */ (/** @type {unknown} */ (ed.tools.points));
    for (const shape of tool.editable()) {
      const g = s('g', { class: 'edit-points', 'data-shape': shape.id });
      const pts = editPoints(shape);
      for (const p of pts) {
        if (p.kind === 'handle' && p.anchor) g.append(s('line', { class: 'handle-arm', x1: p.anchor[0], y1: p.anchor[1], x2: p.point[0], y2: p.point[1] }));
      }
      for (const p of pts) {
        const hot = tool.hover?.id === shape.id && tool.hover?.key === p.key;
        const attrs = { 'data-key': p.key, class: `${p.kind}${hot ? ' hot' : ''}` };
        if (p.kind === 'anchor') {
          const r = 3.5 * px;
          g.append(s('rect', { ...attrs, x: p.point[0] - r, y: p.point[1] - r, width: 2 * r, height: 2 * r }));
        } else {
          g.append(s('circle', { ...attrs, cx: p.point[0], cy: p.point[1], r: 3 * px }));
        }
      }
      this.overlay.append(g);
    }
  }

  /** The snap marker: a square on a vertex, a triangle on a midpoint, a cross on an edge, a ring on a centre. */
  drawSnap() {
    const ed = this.app.editor;
    const hit = ed.snapHit;
    if (!hit || !ed.snapping) return;
    const r = 5 * ed.pixelSize;
    const [x, y] = hit.point;
    const attrs = { class: `snap-marker snap-${hit.kind}`, 'data-kind': hit.kind, 'data-x': x, 'data-y': y };
    if (hit.kind === 'vertex') this.overlay.append(s('rect', { ...attrs, x: x - r, y: y - r, width: 2 * r, height: 2 * r }));
    else if (hit.kind === 'midpoint') this.overlay.append(s('polygon', { ...attrs, points: `${x},${y - r} ${x + r},${y + r * 0.8} ${x - r},${y + r * 0.8}` }));
    else if (hit.kind === 'centre') this.overlay.append(s('circle', { ...attrs, cx: x, cy: y, r }));
    else this.overlay.append(s('path', { ...attrs, d: `M${x - r} ${y - r}L${x + r} ${y + r}M${x - r} ${y + r}L${x + r} ${y - r}` }));
  }
}
