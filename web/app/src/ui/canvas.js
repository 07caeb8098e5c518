// @ts-check
/**
 * The canvas area: the scaffold image under the drawing, the drawing's layers, and the
 * selection overlay. Pointer events go to the editor in document units.
 */
import { s, svgPoint, unitsPerPixel, frameThrottle } from './dom.js';
import { toSvgElement } from '../core/shapes.js';
import { HANDLES, handlePoint } from '../core/tools/select-tool.js';

export class CanvasArea {
  /** @param {import('./main.js').App} app */
  constructor(app) {
    this.app = app;
    const ed = app.editor;
    this.svg = /** @type {SVGSVGElement} */ (/** @type {unknown} */ (document.getElementById('canvas')));
    const W = ed.width, H = ed.height, m = Math.max(W, H) * 0.03;
    this.svg.setAttribute('viewBox', `${-m} ${-m} ${W + 2 * m} ${H + 2 * m}`);
    this.svg.setAttribute('preserveAspectRatio', 'xMidYMid meet');
    this.page = s('rect', { class: 'page', x: 0, y: 0, width: W, height: H });
    this.scaffold = s('image', { id: 'scaffold', x: 0, y: 0, width: W, height: H, preserveAspectRatio: 'xMidYMid meet' });
    this.layersG = s('g', { id: 'drawing' });
    this.overlay = s('g', { class: 'overlay' });
    this.svg.append(this.page, this.scaffold, this.layersG, this.overlay);
    this.render = frameThrottle(() => this.draw());
    ed.listen(this.render);

    const mods = (/** @type {PointerEvent} */ e) => ({ shift: e.shiftKey, alt: e.altKey, ctrl: e.ctrlKey || e.metaKey });
    this.svg.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      this.svg.focus();
      this.svg.setPointerCapture(e.pointerId);
      ed.pixelSize = unitsPerPixel(this.svg);
      ed.pointerDown(svgPoint(this.svg, e), mods(e));
      e.preventDefault();
    });
    this.svg.addEventListener('pointermove', (e) => {
      ed.pointerMove(svgPoint(this.svg, e), mods(e));
      if (ed.tool.state !== 'idle') this.render();
    });
    this.svg.addEventListener('pointerup', (e) => {
      if (e.button !== 0) return;
      ed.pointerUp(svgPoint(this.svg, e), mods(e));
    });
    this.svg.addEventListener('pointercancel', () => ed.tool.cancel());
    new ResizeObserver(() => (ed.pixelSize = unitsPerPixel(this.svg))).observe(this.svg);
    this.draw();
  }

  /** Shows the scaffold at `url` (null: none) with the opacity. @param {string | null} url @param {number} opacity */
  setScaffold(url, opacity) {
    if (url) {
      if (this.scaffold.getAttribute('href') !== url) this.scaffold.setAttribute('href', url);
      this.scaffold.removeAttribute('display');
    } else {
      this.scaffold.setAttribute('display', 'none');
    }
    this.scaffold.setAttribute('opacity', String(opacity));
  }

  draw() {
    const ed = this.app.editor;
    this.svg.setAttribute('class', `canvas-svg tool-${ed.tool.name}`);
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
    const brush = /** @type {any} */ (ed.tools.select).brush;
    if (brush && ed.tool.name === 'select') {
      this.overlay.append(s('rect', { class: 'brush', x: brush.x0, y: brush.y0, width: brush.x1 - brush.x0, height: brush.y1 - brush.y0 }));
    }
  }
}
