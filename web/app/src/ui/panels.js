// @ts-check
/** The tool bar, colours, arrange buttons and the layers list. */
import { h, s } from './dom.js';

/** @param {boolean} open */
function eyeIcon(open) {
  const svg = s('svg', { class: 'icon', viewBox: '0 0 22 22', 'aria-hidden': 'true' });
  svg.append(s('path', { d: 'M2 11s3.5-6 9-6 9 6 9 6-3.5 6-9 6-9-6-9-6z', fill: 'none' }));
  if (open) svg.append(s('circle', { cx: 11, cy: 11, r: 2.5 }));
  else svg.append(s('path', { d: 'M4 18L18 4', fill: 'none' }));
  return svg;
}

const BASICS = ['#000000', '#292f33', '#66757f', '#ccd6dd', '#ffffff'];

export class Panels {
  /** @param {import('./main.js').App} app */
  constructor(app) {
    this.app = app;
    const ed = app.editor;
    const $ = (/** @type {string} */ id) => /** @type {HTMLElement} */ (document.getElementById(id));
    for (const b of document.querySelectorAll('#tools button')) {
      b.addEventListener('click', () => ed.setTool(/** @type {string} */ (/** @type {HTMLElement} */ (b).dataset.tool)));
    }
    $('undo').addEventListener('click', () => ed.undo());
    $('redo').addEventListener('click', () => ed.redo());
    $('forward').addEventListener('click', () => ed.bringForward());
    $('backward').addEventListener('click', () => ed.sendBackward());
    $('delete').addEventListener('click', () => ed.deleteSelection());
    $('add-layer').addEventListener('click', () => ed.addLayer());
    const width = /** @type {HTMLInputElement} */ ($('stroke-width'));
    width.addEventListener('change', () => {
      const v = Number(width.value);
      if (Number.isFinite(v) && v >= 0) ed.setStyle({ strokeWidth: v });
    });
    this.palette = [...new Set([...app.project.clipart.palette, ...BASICS])];
    ed.listen(() => this.draw());
    this.draw();
  }

  /** The style shown: the selection's first shape's, else the style for new shapes. */
  shownStyle() {
    const ed = this.app.editor;
    const first = ed.selection.length ? ed.store.get(ed.selection[0]) : null;
    return first?.style ?? ed.style;
  }

  draw() {
    const ed = this.app.editor;
    for (const b of document.querySelectorAll('#tools button')) {
      const on = /** @type {HTMLElement} */ (b).dataset.tool === ed.tool.name;
      b.classList.toggle('on', on);
      b.setAttribute('aria-pressed', String(on));
    }
    /** @type {HTMLButtonElement} */ (document.getElementById('undo')).disabled = !ed.history.canUndo();
    /** @type {HTMLButtonElement} */ (document.getElementById('redo')).disabled = !ed.history.canRedo();
    const hasSel = ed.selection.length > 0;
    for (const id of ['forward', 'backward', 'delete']) /** @type {HTMLButtonElement} */ (document.getElementById(id)).disabled = !hasSel;
    const style = this.shownStyle();
    this.swatches('fill-swatches', 'fill', style.fill);
    this.swatches('stroke-swatches', 'stroke', style.stroke);
    const width = /** @type {HTMLInputElement} */ (document.getElementById('stroke-width'));
    if (document.activeElement !== width) width.value = String(Math.round(style.strokeWidth * 100) / 100);
    this.layers();
  }

  /** @param {string} id @param {'fill' | 'stroke'} key @param {string} current */
  swatches(id, key, current) {
    const ed = this.app.editor;
    const box = /** @type {HTMLElement} */ (document.getElementById(id));
    const items = [];
    for (const c of this.palette) {
      items.push(h('button', {
        class: c === current ? 'on' : '', style: { background: c }, title: c, 'data-color': c, 'aria-label': `${key} ${c}`,
        onclick: () => ed.setStyle({ [key]: c }),
      }));
    }
    items.push(h('button', { class: `none${current === 'none' ? ' on' : ''}`, title: 'none', 'data-color': 'none', 'aria-label': `${key} none`, onclick: () => ed.setStyle({ [key]: 'none' }) }));
    const custom = h('input', { type: 'color', title: 'Other colour', value: /^#[0-9a-f]{6}$/i.test(current) ? current : '#000000', 'aria-label': `${key} colour` });
    custom.addEventListener('change', () => ed.setStyle({ [key]: /** @type {HTMLInputElement} */ (custom).value }));
    items.push(custom);
    box.replaceChildren(...items);
  }

  layers() {
    const ed = this.app.editor;
    const list = /** @type {HTMLElement} */ (document.getElementById('layers'));
    const items = ed.layers().slice().reverse().map((l) =>
      h('li', { class: `${l.id === ed.activeLayer ? 'active' : ''}${l.sketch ? ' sketch' : ''}${l.visible ? '' : ' hidden'}`, 'data-layer': l.id }, [
        h('button', { class: 'eye', title: l.visible ? 'Hide' : 'Show', 'aria-pressed': String(l.visible), onclick: () => ed.setLayerVisible(l.id, !l.visible) }, [eyeIcon(l.visible)]),
        h('span', { class: 'name', title: l.sketch ? 'Sketch layer: drawn faint, never exported' : 'Draw on this layer', text: l.name, onclick: () => ed.setActiveLayer(l.id), ondblclick: () => {
          const name = prompt('Layer name', l.name);
          if (name) ed.renameLayer(l.id, name);
        } }),
        h('button', { title: 'Move up', text: '▲', onclick: () => ed.moveLayer(l.id, 1) }),
        h('button', { title: 'Move down', text: '▼', onclick: () => ed.moveLayer(l.id, -1) }),
        h('button', { title: 'Move the selection here', text: '⇥', onclick: () => ed.moveSelectionToLayer(l.id) }),
        l.sketch ? null : h('button', { title: 'Delete layer', text: '✕', onclick: () => ed.removeLayer(l.id) }),
      ]));
    list.replaceChildren(...items);
  }
}
