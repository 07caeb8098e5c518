// @ts-check
/** The tool bar, the suggested annotations, colours, arrange buttons and the layers list. */
import { h, s } from './dom.js';
import * as S from '../core/suggestions.js';
import * as A from '../core/annotations.js';

/** @param {boolean} open */
function eyeIcon(open) {
  const svg = s('svg', { class: 'icon', viewBox: '0 0 22 22', 'aria-hidden': 'true' });
  svg.append(s('path', { d: 'M2 11s3.5-6 9-6 9 6 9 6-3.5 6-9 6-9-6-9-6z', fill: 'none' }));
  if (open) svg.append(s('circle', { cx: 11, cy: 11, r: 2.5 }));
  else svg.append(s('path', { d: 'M4 18L18 4', fill: 'none' }));
  return svg;
}

const BASICS = ['#000000', '#292f33', '#66757f', '#ccd6dd', '#ffffff'];

/** What rejecting a suggestion writes, in words. @param {S.Suggestion} sg */
function rejection(sg) {
  if (sg.key === 'role') return 'a solid part';
  if (sg.key === 'copies') return '1 copy';
  return 'drawn from the front';
}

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
    /** The suggestions list as last drawn (it is rebuilt only when it changes). */
    this.suggestionsKey = '';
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
    this.suggestions();
  }

  /**
   * The suggested annotations of the last build still open (the annotations leave their
   * key unset): the part's swatch and id, what is suggested, the confidence, Accept and
   * Reject. Each click is one undo step, then the usual save and re-solve.
   */
  suggestions() {
    const app = this.app;
    const ann = app.editor.annotations();
    const open = S.open(app.layout?.suggestions, ann);
    const key = JSON.stringify([open, app.layout?.guide ?? null]);
    if (key === this.suggestionsKey) return;
    this.suggestionsKey = key;
    const list = /** @type {HTMLElement} */ (document.getElementById('suggestions'));
    const count = /** @type {HTMLElement} */ (document.getElementById('suggestions-count'));
    count.textContent = open.length ? String(open.length) : '';
    const parts = new Map(app.project.clipart.parts.map((/** @type {any} */ p) => [p.id, p]));
    if (!open.length) {
      const layout = app.layout;
      const none = !app.project.pipeline ? 'None: this build has no solver.'
        : !layout ? 'Solving…'
        : layout.guide && layout.guide !== 'learned' ? `None: the guide is ${layout.guide}, which suggests nothing.`
        : 'None: the annotations say it all, or the model has nothing to add.';
      list.replaceChildren(h('li', { class: 'hint empty', text: none }));
      return;
    }
    const rows = open.map((sg) => {
      const part = sg.part ? parts.get(sg.part) : null;
      const shade = sg.key === 'role' && sg.value === 'shading' && part
        ? S.shadeKind(part.fill, S.fillUnder(app.project.clipart.parts, part.id, app.reference.boxes()))
        : null;
      const what = S.describe(sg, { shade });
      const conflicted = sg.applied === false;
      const decide = (/** @type {S.Choice} */ choice) => app.decideSuggestion(sg, choice);
      const canReject = S.rejectable(sg);
      const li = h('li', {
        class: `sugg${conflicted ? ' conflicted' : ''}`,
        'data-key': S.keyOf(sg),
        'data-part': sg.part ?? '',
        'data-hover-part': sg.part ?? '',
        'data-suggestion': sg.key,
        title: `${S.explain(sg)}${conflicted ? ' (not used: it conflicted with the annotations)' : ''}`,
        onpointerenter: () => app.hoverPart(sg.part ?? null),
        onpointerleave: () => app.hoverPart(null),
      }, [
        sg.key === 'view'
          ? h('span', { class: 'swatch-dot view', 'aria-hidden': 'true', text: '◐' })
          : h('span', { class: 'swatch-dot', style: { background: part?.fill && part.fill !== 'none' ? part.fill : 'transparent' } }),
        h('span', { class: 'sugg-part', title: sg.part ?? '', text: sg.part ? A.labelOf(ann, sg.part) : 'view' }),
        h('span', { class: 'sugg-conf', title: 'The model’s confidence', text: S.percent(sg.confidence) }),
        h('span', { class: 'sugg-what', text: what }),
        conflicted ? h('span', { class: 'sugg-note', text: 'conflicted: not used in the build' }) : null,
        h('span', { class: 'sugg-acts' }, [
          h('button', { class: 'small accept', 'data-choice': 'accept', title: `Accept: annotate ${what}`, 'aria-label': `Accept ${what}${sg.part ? ` for ${sg.part}` : ''}`, text: 'Accept', onclick: () => decide('accept') }),
          h('button', {
            class: 'small reject', 'data-choice': 'reject', text: 'Reject', disabled: !canReject,
            title: canReject ? `Reject: annotate ${rejection(sg)}` : 'Front is the default view: pick the view under Drawn from',
            'aria-label': `Reject ${what}${sg.part ? ` for ${sg.part}` : ''}`, onclick: () => decide('reject'),
          }),
        ]),
      ]);
      return li;
    });
    list.replaceChildren(...rows);
    this.updateHover();
  }

  /** The row of the hovered part is highlighted too. */
  updateHover() {
    for (const li of document.querySelectorAll('#suggestions li.sugg')) {
      const part = /** @type {HTMLElement} */ (li).dataset.part;
      li.classList.toggle('hover', !!part && part === this.app.hovered);
    }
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
