// @ts-check
/**
 * The reference area: the clipart with its parts (hover highlights, click selects, Shift
 * adds), the inspector that annotates the selected parts, and the structure errors shown
 * next to the parts at fault.
 */
import { h, s, frameThrottle } from './dom.js';
import * as A from '../core/annotations.js';

const VIEWS = ['front', 'back', 'left', 'right', 'top', 'bottom'];

export class ReferenceArea {
  /** @param {import('./main.js').App} app */
  constructor(app) {
    this.app = app;
    /** @type {string[]} selected part ids, in the order they were picked */
    this.selection = [];
    this.svg = /** @type {SVGSVGElement} */ (/** @type {unknown} */ (document.getElementById('reference')));
    this.box = /** @type {HTMLElement} */ (this.svg.parentElement);
    this.inspector = /** @type {HTMLElement} */ (document.getElementById('inspector'));
    this.errors = /** @type {HTMLElement} */ (document.getElementById('errors'));
    const c = app.project.clipart;
    const [x0, y0, x1, y1] = c.view_box;
    this.svg.setAttribute('viewBox', `${x0} ${y0} ${x1 - x0} ${y1 - y0}`);
    this.svg.append(s('image', { href: '/api/clipart.svg', x: x0, y: y0, width: x1 - x0, height: y1 - y0, preserveAspectRatio: 'none' }));
    /** @type {Map<string, SVGElement>} */
    this.paths = new Map();
    const parts = s('g', { class: 'parts' });
    for (const p of c.parts) {
      const el = s('path', {
        class: 'part',
        d: p.d,
        'fill-rule': 'evenodd',
        'vector-effect': 'non-scaling-stroke',
        'data-id': p.id,
      });
      el.append(s('title', { text: `${p.id}${p.fill ? ` (${p.fill})` : ''}` }));
      el.addEventListener('click', (e) => {
        e.stopPropagation();
        this.pick(p.id, /** @type {MouseEvent} */ (e).shiftKey || /** @type {MouseEvent} */ (e).ctrlKey || /** @type {MouseEvent} */ (e).metaKey);
      });
      el.addEventListener('pointerenter', () => app.hoverPart(p.id));
      el.addEventListener('pointerleave', () => app.hoverPart(null));
      parts.append(el);
      this.paths.set(p.id, el);
    }
    this.svg.append(parts);
    this.svg.addEventListener('click', () => this.pick(null, false));
    this.update = frameThrottle(() => this.draw());
    // Hovering changes only the highlight: the inspector is not rebuilt under the pointer.
    this.updateHover = frameThrottle(() => this.drawParts());
    new ResizeObserver(() => this.update()).observe(this.box);
    this.draw();
  }

  /** @param {string | null} id @param {boolean} add */
  pick(id, add) {
    if (id === null) this.selection = add ? this.selection : [];
    else if (add) this.selection = this.selection.includes(id) ? this.selection.filter((x) => x !== id) : [...this.selection, id];
    else this.selection = [id];
    this.app.partsSelected(this.selection);
    this.draw();
  }

  /** @param {string[]} ids */
  setSelection(ids) {
    this.selection = ids;
    this.draw();
  }

  draw() {
    const fault = this.drawParts();
    this.drawFaults(fault);
    this.drawInspector(this.app.editor.annotations());
  }

  /** The parts' classes: role, selection, fault, hover. */
  drawParts() {
    const app = this.app;
    const ann = app.editor.annotations();
    const fault = new Set(app.error?.parts ?? []);
    for (const [id, el] of this.paths) {
      const role = A.partOf(ann, id).role ?? 'geometry';
      el.classList.toggle('selected', this.selection.includes(id));
      el.classList.toggle('shading', role === 'shading');
      el.classList.toggle('ignore', role === 'ignore');
      el.classList.toggle('fault', fault.has(id));
      el.classList.toggle('hover', app.hovered === id);
    }
    return fault;
  }

  /** Error labels beside the parts at fault, and the message below the inspector. @param {Set<string>} fault */
  drawFaults(fault) {
    for (const l of this.box.querySelectorAll('.fault-label')) l.remove();
    const err = this.app.error;
    this.errors.textContent = err ? `Structure error: ${err.error}` : '';
    if (!err) return;
    const outer = this.box.getBoundingClientRect();
    let k = 0;
    for (const id of fault) {
      const el = this.paths.get(id);
      if (!el) continue;
      const r = el.getBoundingClientRect();
      // A tag at the part's top-right corner; the message itself is in the error box.
      const label = h('div', { class: 'fault-label', 'data-part': id, title: shortError(err), text: `⚠ ${id}` });
      label.style.left = `${Math.max(0, Math.min(outer.width - 90, r.right - outer.left + 2))}px`;
      label.style.top = `${Math.max(0, r.top - outer.top - 18 + k * 20)}px`;
      this.box.append(label);
      k++;
    }
  }

  /** @param {any} ann */
  drawInspector(ann) {
    const app = this.app;
    const sel = this.selection;
    const parts = new Map(app.project.clipart.parts.map((/** @type {any} */ p) => [p.id, p]));
    const rows = [];
    const set = (/** @type {any} */ next, /** @type {string} */ name) => app.setAnnotations(next, name);
    if (sel.length === 0) {
      rows.push(h('h3', { text: 'Annotations' }));
      rows.push(h('p', { class: 'hint', text: 'Click a part to set its role, copies and locks; Shift+click several for groups and depth order.' }));
      const view = h('select', { 'aria-label': 'Input view', onchange: (/** @type {Event} */ e) => set(A.setView(ann, /** @type {HTMLSelectElement} */ (e.target).value), 'view') },
        VIEWS.map((v) => h('option', { value: v, text: v, selected: (ann.view ?? 'front') === v || (v === 'right' && ann.view === 'side') })));
      rows.push(h('div', { class: 'row' }, [h('span', { class: 'lbl', text: 'Drawn from' }), view]));
    } else {
      const first = parts.get(sel[0]);
      const title = sel.length === 1 ? sel[0] : `${sel.length} parts`;
      rows.push(h('h3', {}, [
        ...sel.slice(0, 6).map((id) => h('span', { class: 'swatch-dot', style: { background: parts.get(id)?.fill ?? 'transparent' } })),
        h('span', { id: 'inspector-title', text: title }),
      ]));
      const roles = sel.map((id) => A.partOf(ann, id).role ?? 'geometry');
      const role = roles.every((r) => r === roles[0]) ? roles[0] : null;
      rows.push(h('div', { class: 'row' }, [
        h('span', { class: 'lbl', text: 'Role' }),
        h('span', { class: 'seg', role: 'radiogroup', 'aria-label': 'Role' }, ['geometry', 'shading', 'ignore'].map((r) =>
          h('button', { 'data-role': r, role: 'radio', 'aria-checked': String(role === r), text: r, onclick: () => set(A.setRole(ann, sel, /** @type {any} */ (r)), `role ${r}`) }))),
      ]));
      const copies = A.partOf(ann, sel[0]).copies ?? 1;
      const copiesInput = h('input', { id: 'copies', type: 'number', min: 1, max: 64, step: 1, value: copies, 'aria-label': 'Copies' });
      copiesInput.addEventListener('change', () => {
        const n = Number(/** @type {HTMLInputElement} */ (copiesInput).value);
        if (Number.isFinite(n) && n >= 1) set(A.setCopies(ann, sel, n), 'copies');
      });
      rows.push(h('div', { class: 'row' }, [h('span', { class: 'lbl', text: 'Copies' }), copiesInput,
        h('span', { class: 'hint', text: 'identical objects behind each other (legs, wheels)' })]));
      if (sel.length === 1 && first) {
        for (const field of /** @type {const} */ (['thickness', 'depth'])) {
          const locked = A.partOf(ann, sel[0])[field];
          const solved = app.solved(sel[0], field);
          const input = h('input', { type: 'number', step: 0.1, value: locked ?? (solved !== null ? solved.toFixed(2) : ''), 'aria-label': field, 'data-lock': field });
          const box = h('input', { type: 'checkbox', checked: locked !== undefined, 'aria-label': `lock ${field}` });
          const apply = () => {
            const v = Number(/** @type {HTMLInputElement} */ (input).value);
            const on = /** @type {HTMLInputElement} */ (box).checked;
            set(A.setLock(ann, sel[0], field, on && Number.isFinite(v) ? (field === 'thickness' ? Math.max(0.01, v) : v) : null), `lock ${field}`);
          };
          input.addEventListener('change', () => {
            /** @type {HTMLInputElement} */ (box).checked = true;
            apply();
          });
          box.addEventListener('change', apply);
          rows.push(h('div', { class: 'row' }, [h('span', { class: 'lbl', text: field === 'thickness' ? 'Thickness' : 'Depth' }), input, h('label', {}, [box, ' lock'])]));
        }
      }
      if (sel.length >= 2) {
        rows.push(h('div', { class: 'row' }, [
          h('button', { id: 'same-thickness', text: 'Same thickness', onclick: () => set(A.addGroup(ann, 'same_thickness', sel), 'same thickness') }),
          h('button', { id: 'same-depth', text: 'Same depth', onclick: () => set(A.addGroup(ann, 'same_depth', sel), 'same depth') }),
        ]));
      }
      if (sel.length === 2) {
        rows.push(h('div', { class: 'row' }, [
          h('button', { id: 'in-front', text: `${sel[0]} in front of ${sel[1]}`, onclick: () => set(A.addInFront(ann, sel[0], sel[1]), 'in front') }),
          h('button', { id: 'behind', text: 'the other way', onclick: () => set(A.addInFront(ann, sel[1], sel[0]), 'in front') }),
        ]));
      }
    }
    const chips = [];
    const chip = (/** @type {string} */ label, /** @type {any} */ kind, /** @type {number} */ i) =>
      h('span', { class: 'chip', 'data-kind': kind }, [label, h('button', { title: 'Remove', text: '×', onclick: () => set(A.removeAt(ann, kind, i), 'remove constraint') })]);
    (ann.same_thickness ?? []).forEach((/** @type {string[]} */ g, /** @type {number} */ i) => chips.push(chip(`thickness: ${g.join(' = ')}`, 'same_thickness', i)));
    (ann.same_depth ?? []).forEach((/** @type {string[]} */ g, /** @type {number} */ i) => chips.push(chip(`depth: ${g.join(' = ')}`, 'same_depth', i)));
    (ann.in_front ?? []).forEach((/** @type {string[]} */ p, /** @type {number} */ i) => chips.push(chip(`${p[0]} in front of ${p[1]}`, 'in_front', i)));
    if (chips.length) rows.push(h('div', { class: 'row constraints' }, chips));
    this.inspector.replaceChildren(...rows);
  }
}

/** The message without the key prefix, short. @param {any} err */
function shortError(err) {
  const m = String(err.error ?? '');
  return m.length > 90 ? `${m.slice(0, 87)}…` : m;
}
