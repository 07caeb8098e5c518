// @ts-check
/**
 * The reference area: the clipart with its parts (hover highlights, click selects, Shift
 * adds; parts the model suggests as shading are hatched, suggested copies carry a badge),
 * the inspector that annotates the selected parts, and the structure errors shown next to
 * the parts at fault.
 *
 * Parts are named by their labels (the user's names, saved with the annotations) with
 * their colour; hovering a part anywhere (here, the side view, a chip, a message, a
 * suggestion) highlights it everywhere. A change that does not build marks the parts and
 * the controls at fault in words and offers one click back to the last good annotations.
 */
import { h, s, frameThrottle } from './dom.js';
import * as A from '../core/annotations.js';
import * as S from '../core/suggestions.js';
import { drawnAs, strokeSummary } from '../core/strokes.js';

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
    // A field being typed into is "dirty" until its change commits it (the capture runs
    // before the field's own handler); an inspector drawn meanwhile waits for the field
    // to be left (see drawInspector).
    /** @type {boolean} */
    this.inspectorDeferred = false;
    this.inspector.addEventListener('input', (e) => {
      if (e.target instanceof HTMLInputElement) e.target.dataset.dirty = 'true';
    });
    this.inspector.addEventListener('change', (e) => {
      if (e.target instanceof HTMLInputElement) delete e.target.dataset.dirty;
    }, true);
    this.inspector.addEventListener('focusout', () => {
      if (!this.inspectorDeferred) return;
      // After focus has landed (on another field of the inspector, kept by the redraw).
      setTimeout(() => {
        if (this.inspectorDeferred) this.drawInspector(this.app.editor.annotations());
      }, 0);
    });
    const c = app.project.clipart;
    const [x0, y0, x1, y1] = c.view_box;
    this.svg.setAttribute('viewBox', `${x0} ${y0} ${x1 - x0} ${y1 - y0}`);
    // The hatch of parts suggested as shading, about 5 screen pixels apart.
    const k = Math.max(x1 - x0, y1 - y0) / 80;
    const hatch = s('pattern', { id: 'suggest-hatch', patternUnits: 'userSpaceOnUse', width: k, height: k, patternTransform: 'rotate(45)' });
    hatch.append(s('rect', { x: 0, y: 0, width: k * 0.35, height: k, class: 'hatch-line' }));
    const defs = s('defs');
    defs.append(hatch);
    this.svg.append(defs);
    this.svg.append(s('image', { href: '/api/clipart.svg', x: x0, y: y0, width: x1 - x0, height: y1 - y0, preserveAspectRatio: 'none' }));
    /** @type {Map<string, import('../core/suggestions.js').Box> | null} the parts' boxes in clipart units, once known */
    this.partBoxes = null;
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
      el.dataset.hoverPart = p.id;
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

  /** The parts' boxes in clipart units (for what a shading part is painted over). */
  boxes() {
    if (this.partBoxes) return this.partBoxes;
    /** @type {Map<string, import('../core/suggestions.js').Box>} */
    const out = new Map();
    for (const [id, el] of this.paths) {
      try {
        const b = /** @type {SVGGraphicsElement} */ (/** @type {unknown} */ (el)).getBBox();
        if (b.width || b.height) out.set(id, { x0: b.x, y0: b.y, x1: b.x + b.width, y1: b.y + b.height });
      } catch {
        // Not rendered yet: try again next time.
      }
    }
    if (out.size) this.partBoxes = out;
    return out;
  }

  draw() {
    const fault = this.drawParts();
    this.drawFaults(fault);
    this.drawBadges();
    this.drawInspector(this.app.editor.annotations());
  }

  /** The suggestions of the last build still open, by part. */
  marks() {
    return S.byPart(this.app.layout?.suggestions, this.app.editor.annotations());
  }

  /** The parts' classes: role, suggestions, selection, fault, hover. */
  drawParts() {
    const app = this.app;
    const ann = app.editor.annotations();
    const fault = new Set(app.error?.parts ?? []);
    const marks = this.marks();
    for (const [id, el] of this.paths) {
      const role = A.partOf(ann, id).role ?? 'geometry';
      const m = marks.get(id);
      el.classList.toggle('selected', this.selection.includes(id));
      el.classList.toggle('shading', role === 'shading');
      el.classList.toggle('ignore', role === 'ignore');
      el.classList.toggle('suggested-shading', m?.role?.value === 'shading');
      el.classList.toggle('suggestion-conflict', m?.role?.applied === false || m?.copies?.applied === false);
      el.classList.toggle('suggested-copies', !!m?.copies);
      el.classList.toggle('fault', fault.has(id));
      el.classList.toggle('hover', app.hovered === id);
    }
    return fault;
  }

  /** A `×N` badge at the bottom-right corner of each part suggested as N copies (stacked upwards where they would overlap). */
  drawBadges() {
    for (const l of this.box.querySelectorAll('.copies-badge')) l.remove();
    const outer = this.box.getBoundingClientRect();
    /** @type {[number, number][]} the badges placed, top-left corners */
    const placed = [];
    const [W, H] = [28, 16];
    for (const [id, m] of this.marks()) {
      const el = this.paths.get(id);
      if (!m.copies || !el) continue;
      const r = el.getBoundingClientRect();
      if (!r.width && !r.height) continue;
      const badge = h('div', {
        class: `copies-badge${m.copies.applied ? '' : ' conflicted'}`,
        'data-part': id,
        title: `${id}: ${m.copies.value} copies suggested${m.copies.applied ? '' : ' (not used: it conflicted)'}`,
        text: `×${m.copies.value}`,
      });
      const left = Math.max(0, Math.min(outer.width - W, r.right - outer.left - 12));
      let top = Math.max(0, Math.min(outer.height - H, r.bottom - outer.top - 10));
      while (top > 0 && placed.some(([x, y]) => Math.abs(x - left) < W && Math.abs(y - top) < H)) top = Math.max(0, top - H);
      placed.push([left, top]);
      badge.style.left = `${left}px`;
      badge.style.top = `${top}px`;
      this.box.append(badge);
    }
  }

  /** Error labels beside the parts at fault, and the message below the inspector. @param {Set<string>} fault */
  drawFaults(fault) {
    for (const l of this.box.querySelectorAll('.fault-label')) l.remove();
    const err = this.app.error;
    this.drawErrorBox(err);
    if (!err) return;
    const ann = this.app.editor.annotations();
    const outer = this.box.getBoundingClientRect();
    let k = 0;
    for (const id of fault) {
      const el = this.paths.get(id);
      if (!el) continue;
      const r = el.getBoundingClientRect();
      // A tag at the part's top-right corner; the message itself is in the error box.
      const label = h('div', {
        class: 'fault-label', 'data-part': id, 'data-hover-part': id, title: shortError(err), text: `⚠ ${A.labelOf(ann, id)}`,
        onpointerenter: () => this.app.hoverPart(id), onpointerleave: () => this.app.hoverPart(null),
      });
      label.style.left = `${Math.max(0, Math.min(outer.width - 90, r.right - outer.left + 2))}px`;
      label.style.top = `${Math.max(0, r.top - outer.top - 18 + k * 20)}px`;
      this.box.append(label);
      k++;
    }
  }

  /**
   * The message of a change that failed, in words a designer reads: what cannot hold
   * together, one line per constraint with the parts' colours and names (hover one to see
   * it), whether the scaffold still shows the last good build, and one click back to the
   * last good annotations.
   * @param {any} err
   */
  drawErrorBox(err) {
    if (!err) {
      this.errors.replaceChildren();
      return;
    }
    const app = this.app;
    const ann = app.editor.annotations();
    const built = !!err.conflict || err.build;
    const rows = [];
    rows.push(h('p', { class: 'error-head', text: built
      ? 'This change cannot be built: these of your annotations cannot all hold.'
      : `These annotations are not valid: ${A.withLabels(ann, err.error)}` }));
    /** @type {{text: string, parts: string[]}[]} */
    const items = err.conflict
      ? err.conflict.map((/** @type {any} */ c) => ({ text: sentence(c.text), parts: c.parts ?? [] }))
      : built ? [{ text: err.error, parts: err.parts ?? [] }] : [];
    if (items.length) {
      rows.push(h('ul', { class: 'conflict-list' }, items.map((c) => h('li', {
        class: 'conflict', 'data-hover-part': c.parts[0] ?? '',
        onpointerenter: () => app.hoverPart(c.parts[0] ?? null), onpointerleave: () => app.hoverPart(null),
      }, [...c.parts.map((id) => this.swatch(id)), h('span', { text: c.text })]))));
    } else if ((err.parts ?? []).length) {
      rows.push(h('p', { class: 'fault-parts' }, err.parts.map((/** @type {string} */ id) => this.partChip(ann, id))));
    }
    const back = app.lastGood;
    const acts = [];
    if (back && JSON.stringify(back) !== JSON.stringify(ann)) {
      acts.push(h('button', { id: 'revert', class: 'small', title: 'Undo can bring this change back', text: 'Revert to the last good annotations', onclick: () => app.revertToLastGood() }));
    }
    acts.push(h('span', { class: 'hint', text: app.layout ? 'The scaffold shows the last good build.' : '' }));
    rows.push(h('div', { class: 'row error-acts' }, acts));
    this.errors.replaceChildren(...rows);
  }

  /** A part's colour. @param {string} id a part or instance id */
  swatch(id) {
    const part = this.app.project.clipart.parts.find((/** @type {any} */ p) => p.id === id.replace(/@\d+$/, '')) ?? this.app.project.clipart.parts.find((/** @type {any} */ p) => p.id === id);
    return h('span', { class: 'swatch-dot', 'aria-hidden': 'true', style: { background: part?.fill && part.fill !== 'none' ? part.fill : 'transparent' } });
  }

  /** A part's colour and name, highlighting it on hover. @param {any} ann @param {string} id */
  partChip(ann, id) {
    return h('span', {
      class: 'part-name', 'data-hover-part': id.replace(/@\d+$/, ''),
      onpointerenter: () => this.app.hoverPart(id.replace(/@\d+$/, '')), onpointerleave: () => this.app.hoverPart(null),
    }, [this.swatch(id), h('span', { text: A.displayName(ann, id) })]);
  }

  /**
   * The default paint-order pairs of `id`: each overlapping part, which one the paint
   * order puts in front and what became of it, with Flip (the other in front, an
   * `in_front` pair), Drop (no order, `unordered`) and Restore (back to the paint order).
   * @param {any} ann @param {string} id
   */
  paintOrderRows(ann, id) {
    const app = this.app;
    const pairs = (app.project.structure?.paint_order ?? []).filter((/** @type {any} */ p) => p.front === id || p.back === id);
    if (!pairs.length) return null;
    const set = (/** @type {any} */ next, /** @type {string} */ name) => app.setAnnotations(next, name);
    const what = (/** @type {any} */ p) => {
      switch (p.state) {
        case 'tie': return 'one surface: drawn over it, not in front (your same-depth and same-thickness groups)';
        case 'dropped': return 'no order: your locks put it behind';
        case 'unordered': return 'no order: you dropped it';
        case 'explicit': return p.flipped ? 'flipped by you' : 'set by you';
        default: return 'paint order';
      }
    };
    const rows = pairs.map((/** @type {any} */ p) => {
      const [front, back] = p.state === 'explicit' && p.flipped ? [p.back, p.front] : [p.front, p.back];
      const other = p.front === id ? p.back : p.front;
      const user = p.state === 'explicit' || p.state === 'unordered';
      return h('li', {
        class: `pair state-${p.state}`, 'data-front': p.front, 'data-back': p.back, 'data-state': p.state, 'data-hover-part': other,
        onpointerenter: () => app.hoverPart(other), onpointerleave: () => app.hoverPart(null),
      }, [
        this.partChip(ann, front), h('span', { class: 'pair-rel', text: p.state === 'unordered' || p.state === 'dropped' ? '·' : 'over' }), this.partChip(ann, back),
        h('span', { class: 'hint', text: what(p) }),
        h('span', { class: 'pair-acts' }, [
          h('button', { class: 'small flip', title: `${A.labelOf(ann, back)} in front of ${A.labelOf(ann, front)}`, text: 'Flip', onclick: () => set(A.addInFront(ann, back, front), 'flip order') }),
          p.state === 'unordered' ? null : h('button', { class: 'small drop', title: 'Keep neither in front of the other', text: 'Drop', onclick: () => set(A.setUnordered(ann, p.front, p.back), 'drop order') }),
          user ? h('button', { class: 'small restore', title: 'Back to the paint order', text: 'Restore', onclick: () => set(A.restorePaintOrder(ann, p.front, p.back), 'restore order') }) : null,
        ]),
      ]);
    });
    return h('div', { class: 'paint-order' }, [h('span', { class: 'lbl', text: 'Depth order' }), h('ul', { class: 'pairs' }, rows)]);
  }

  /**
   * The "Drawn from" control. When the annotations give no view and the guide predicts
   * one, the first entry is that view, marked suggested (choosing it again leaves the
   * view to the guide); any other choice is written explicitly, `front` too, so that it
   * wins over the suggestion.
   * @param {any} ann
   */
  viewRow(ann) {
    const app = this.app;
    const info = app.layout?.view ?? null;
    const sg = S.find(app.layout?.suggestions, ann, null, 'view');
    const given = ann.view !== undefined && ann.view !== null;
    const predicted = sg?.value ?? info?.predicted ?? null;
    const confidence = sg?.confidence ?? info?.confidence ?? null;
    /** @type {HTMLElement[]} */
    const options = [];
    if (predicted) {
      const pct = confidence !== null ? S.percent(confidence) : null;
      const unused = sg && sg.applied === false ? ', not used' : '';
      options.push(h('option', {
        value: '', 'data-suggested': predicted, selected: !given,
        text: given ? `suggested: ${predicted}${pct ? ` (${pct})` : ''}` : `${predicted} (suggested${pct ? `, ${pct}` : ''}${unused})`,
      }));
    }
    for (const v of VIEWS) {
      options.push(h('option', { value: v, text: v, selected: given ? ann.view === v || (v === 'right' && ann.view === 'side') : !predicted && v === 'front' }));
    }
    const view = h('select', {
      id: 'view-select', 'aria-label': 'Input view',
      onchange: (/** @type {Event} */ e) => {
        const v = /** @type {HTMLSelectElement} */ (e.target).value;
        app.setAnnotations(A.setView(ann, v || null, { explicit: !!predicted }), 'view');
      },
    }, options);
    const note = given && info && info.predicted && info.predicted !== (ann.view === 'side' ? 'right' : ann.view)
      ? h('span', { class: 'hint', text: `the model thinks ${info.predicted}` })
      : null;
    const source = !given && predicted
      ? h('span', { class: 'hint', id: 'view-source', text: 'suggested from the clipart by the learned guide' })
      : !given && !app.layout ? h('span', { class: 'hint', id: 'view-source', text: 'front until the guide has looked' }) : null;
    return h('div', { class: 'row', id: 'drawn-from' }, [h('span', { class: 'lbl', text: 'Drawn from' }), view, note ?? source]);
  }

  /** @param {any} ann */
  drawInspector(ann) {
    // A build can land while the user types into a field: replacing the field would blur
    // it, and Chromium commits a blurred field's text (a change from an element no longer
    // shown, saved with the annotations it was drawn with), so the inspector is left as it
    // is until the field is committed or left.
    const active = document.activeElement;
    if (active instanceof HTMLInputElement && this.inspector.contains(active) && active.dataset.dirty) {
      this.inspectorDeferred = true;
      return;
    }
    this.inspectorDeferred = false;
    const app = this.app;
    const sel = this.selection;
    const parts = new Map(app.project.clipart.parts.map((/** @type {any} */ p) => [p.id, p]));
    const rows = [];
    const set = (/** @type {any} */ next, /** @type {string} */ name) => app.setAnnotations(next, name);
    const suggestions = app.layout?.suggestions ?? [];
    // Controls at fault: the keys the error names.
    const faultKeys = new Set([app.error?.key, ...(app.error?.conflict ?? []).map((/** @type {any} */ c) => c.key)].filter(Boolean));
    // The view is the whole clipart's: always there, whatever is selected.
    rows.push(this.viewRow(ann));
    if (sel.length === 0) {
      rows.push(h('h3', { text: 'Annotations' }));
      rows.push(h('p', { class: 'hint', text: 'Click a part to set its role, copies and locks; Shift+click several for groups and depth order.' }));
      const strokes = strokeSummary(app.project.clipart.strokes ?? []);
      if (strokes) rows.push(h('p', { class: 'hint', id: 'strokes-summary', text: strokes }));
    } else {
      const first = parts.get(sel[0]);
      const title = sel.length === 1 ? A.labelOf(ann, sel[0]) : `${sel.length} parts`;
      rows.push(h('h3', {}, [
        ...sel.slice(0, 6).map((id) => h('span', { class: 'swatch-dot', style: { background: parts.get(id)?.fill ?? 'transparent' } })),
        h('span', { id: 'inspector-title', title: sel.join(', '), text: title }),
      ]));
      if (sel.length === 1) {
        const name = h('input', { id: 'part-label', type: 'text', maxlength: 80, value: A.partOf(ann, sel[0]).label ?? '', placeholder: sel[0], 'aria-label': 'Part name' });
        name.addEventListener('change', () => set(A.setLabel(ann, sel[0], /** @type {HTMLInputElement} */ (name).value), 'rename'));
        rows.push(h('div', { class: 'row' }, [h('span', { class: 'lbl', text: 'Name' }), name, h('span', { class: 'hint', text: sel[0] })]));
      }
      // What the build used: the annotation, else an applied suggestion. Where a
      // suggestion is open, a default is written explicitly, or the suggestion would
      // come back on the next build.
      const suggested = (/** @type {string} */ id, /** @type {'role' | 'copies'} */ key) => {
        const sg = S.find(suggestions, ann, id, key);
        return sg && sg.applied !== false ? sg : null;
      };
      const withSuggestion = (/** @type {'role' | 'copies'} */ key) => sel.filter((id) => S.find(suggestions, ann, id, key));
      const withoutSuggestion = (/** @type {'role' | 'copies'} */ key) => sel.filter((id) => !S.find(suggestions, ann, id, key));
      const roles = sel.map((id) => A.partOf(ann, id).role ?? suggested(id, 'role')?.value ?? 'geometry');
      const role = roles.every((r) => r === roles[0]) ? roles[0] : null;
      const roleSuggested = sel.some((id) => suggested(id, 'role'));
      rows.push(h('div', { class: 'row' }, [
        h('span', { class: 'lbl', text: 'Role' }),
        h('span', { class: 'seg', role: 'radiogroup', 'aria-label': 'Role' }, ['geometry', 'shading', 'ignore'].map((r) =>
          h('button', {
            'data-role': r, role: 'radio', 'aria-checked': String(role === r), text: r,
            onclick: () => set(A.setRole(A.setRole(ann, withSuggestion('role'), /** @type {any} */ (r), { explicit: true }), withoutSuggestion('role'), /** @type {any} */ (r)), `role ${r}`),
          }))),
        roleSuggested ? h('span', { class: 'hint suggested-note', text: 'suggested' }) : null,
      ]));
      const copiesSuggestion = suggested(sel[0], 'copies');
      const copies = A.partOf(ann, sel[0]).copies ?? copiesSuggestion?.value ?? 1;
      const copiesInput = h('input', { id: 'copies', type: 'number', min: 1, max: 64, step: 1, value: copies, 'aria-label': 'Copies' });
      copiesInput.addEventListener('change', () => {
        const n = Number(/** @type {HTMLInputElement} */ (copiesInput).value);
        if (Number.isFinite(n) && n >= 1) set(A.setCopies(A.setCopies(ann, withSuggestion('copies'), n, { explicit: true }), withoutSuggestion('copies'), n), 'copies');
      });
      rows.push(h('div', { class: 'row' }, [h('span', { class: 'lbl', text: 'Copies' }), copiesInput,
        h('span', { class: 'hint', text: copiesSuggestion ? `suggested (${S.percent(copiesSuggestion.confidence)})` : 'identical objects behind each other (legs, wheels)' })]));
      // Shape across the slab: the annotation's, else what the build suggested ("auto").
      const built = (/** @type {string} */ id) => app.layout?.profiles?.find((/** @type {any} */ q) => q.part === id);
      const name = (/** @type {any} */ p) => (p && typeof p === 'object' ? 'bevel' : p);
      const given = sel.map((id) => name(A.partOf(ann, id).profile) ?? 'auto');
      const shape = given.every((g) => g === given[0]) ? given[0] : null;
      const b0 = built(sel[0]);
      const hint = b0?.suggestion && name(b0.suggestion) !== name(b0.profile) ? ` (suggested: ${name(b0.suggestion)}, ${b0.suggestion_reason})` : '';
      const note = shape === 'auto' && b0 ? `${name(b0.profile)}${b0.reason ? `: ${b0.reason}` : ''}${hint}` : 'how the part fills its depth';
      rows.push(h('div', { class: 'row', id: 'profile-row' }, [
        h('span', { class: 'lbl', text: 'Shape' }),
        h('span', { class: 'seg', role: 'radiogroup', 'aria-label': 'Shape' }, ['auto', 'flat', 'bevel', 'round'].map((p) =>
          h('button', {
            'data-profile': p, role: 'radio', 'aria-checked': String(shape === p), text: p,
            title: p === 'auto' ? 'the guide suggests one (rods and blobs round, cushions bevelled, the rest flat)' : `profile ${p}`,
            onclick: () => set(A.setProfile(ann, sel, p === 'auto' ? null : p), `shape ${p}`),
          }))),
        h('span', { class: 'hint', text: note }),
      ]));
      if (sel.length === 1 && first) {
        rows.push(h('div', { class: 'row', id: 'drawn-as' }, [h('span', { class: 'lbl', text: 'Drawn as' }), h('span', { class: 'hint', text: drawnAs(first) })]));
        for (const field of /** @type {const} */ (['thickness', 'depth'])) {
          // A depth belongs to one object: with copies, the front copy's (the side view
          // locks each copy by dragging it).
          const key = field === 'depth' ? A.lockKey(ann, sel[0], 0) : sel[0];
          const locked = A.partOf(ann, key)[field];
          const solved = app.solved(sel[0], field);
          const input = h('input', { type: 'number', step: 0.1, value: locked ?? (solved !== null ? solved.toFixed(2) : ''), 'aria-label': field, 'data-lock': field });
          const box = h('input', { type: 'checkbox', checked: locked !== undefined, 'aria-label': `lock ${field}` });
          const apply = () => {
            const v = Number(/** @type {HTMLInputElement} */ (input).value);
            const on = /** @type {HTMLInputElement} */ (box).checked;
            set(A.setLock(ann, key, field, on && Number.isFinite(v) ? (field === 'thickness' ? Math.max(0.01, v) : v) : null), `lock ${field}`);
          };
          input.addEventListener('change', () => {
            /** @type {HTMLInputElement} */ (box).checked = true;
            apply();
          });
          box.addEventListener('change', apply);
          const atFault = faultKeys.has(`parts.${key}.${field}`);
          const lbl = field === 'thickness' ? 'Thickness' : key.includes('@') ? 'Depth (front copy)' : 'Depth';
          rows.push(h('div', { class: `row${atFault ? ' fault' : ''}`, 'data-key': `parts.${key}.${field}`, title: atFault ? 'This lock is part of the conflict' : '' }, [h('span', { class: 'lbl', text: lbl }), input, h('label', {}, [box, ' lock'])]));
        }
        const order = this.paintOrderRows(ann, sel[0]);
        if (order) rows.push(order);
      }
      if (sel.length >= 2) {
        rows.push(h('div', { class: 'row' }, [
          h('button', { id: 'same-thickness', text: 'Same thickness', onclick: () => set(A.addGroup(ann, 'same_thickness', sel), 'same thickness') }),
          h('button', { id: 'same-depth', text: 'Same depth', onclick: () => set(A.addGroup(ann, 'same_depth', sel), 'same depth') }),
        ]));
      }
      if (sel.length === 2) {
        rows.push(h('div', { class: 'row' }, [
          h('button', { id: 'in-front', text: `${A.labelOf(ann, sel[0])} in front of ${A.labelOf(ann, sel[1])}`, onclick: () => set(A.addInFront(ann, sel[0], sel[1]), 'in front') }),
          h('button', { id: 'behind', text: 'the other way', onclick: () => set(A.addInFront(ann, sel[1], sel[0]), 'in front') }),
        ]));
      }
    }
    const chips = [];
    // A constraint as a chip: its parts' colours and names (hover one to see it), × to remove.
    const names = (/** @type {string[]} */ ids, /** @type {string} */ sep) => ids.flatMap((id, k) => [k ? h('span', { class: 'sep', text: sep }) : null, this.partChip(ann, id)]);
    const chip = (/** @type {string} */ what, /** @type {string[]} */ ids, /** @type {string} */ sep, /** @type {any} */ kind, /** @type {number} */ i) => {
      const key = `${kind}[${i}]`;
      const atFault = faultKeys.has(key);
      return h('span', { class: `chip${atFault ? ' fault' : ''}`, 'data-kind': kind, 'data-key': key, title: atFault ? 'Part of the conflict' : key }, [
        what ? h('span', { class: 'chip-what', text: what }) : null, ...names(ids, sep),
        h('button', { title: 'Remove', 'aria-label': `Remove ${key}`, text: '×', onclick: () => set(A.removeAt(ann, kind, i), 'remove constraint') }),
      ]);
    };
    (ann.same_thickness ?? []).forEach((/** @type {string[]} */ g, /** @type {number} */ i) => chips.push(chip('thickness:', g, '=', 'same_thickness', i)));
    (ann.same_depth ?? []).forEach((/** @type {string[]} */ g, /** @type {number} */ i) => chips.push(chip('depth:', g, '=', 'same_depth', i)));
    (ann.in_front ?? []).forEach((/** @type {string[]} */ p, /** @type {number} */ i) => chips.push(chip('', p, 'in front of', 'in_front', i)));
    (ann.unordered ?? []).forEach((/** @type {string[]} */ p, /** @type {number} */ i) => chips.push(chip('no order:', p, '·', 'unordered', i)));
    if (chips.length) rows.push(h('div', { class: 'row constraints' }, chips));
    // A build can land while the user types into a field (a lock, the copies, a name):
    // the rebuilt field keeps what was typed, the caret and the focus, so the edit is
    // saved when it is committed rather than lost.
    const typing = /** @type {HTMLInputElement | null} */ (this.inspector.contains(document.activeElement) && document.activeElement instanceof HTMLInputElement && document.activeElement.type !== 'checkbox' ? document.activeElement : null);
    const keyOf = (/** @type {Element} */ el) => el.id || el.getAttribute('data-lock') || el.getAttribute('aria-label') || '';
    const typed = typing && { key: keyOf(typing), value: typing.value, start: typing.selectionStart, end: typing.selectionEnd };
    this.inspector.replaceChildren(...rows);
    if (typed && typed.key) {
      const again = [...this.inspector.querySelectorAll('input')].find((el) => keyOf(el) === typed.key);
      if (again) {
        again.value = typed.value;
        again.focus();
        try {
          again.setSelectionRange(typed.start, typed.end);
        } catch {
          // number inputs have no selection
        }
      }
    }
  }
}

/** A constraint's words as a sentence. @param {string} text */
function sentence(text) {
  return text ? text[0].toUpperCase() + text.slice(1) : '';
}

/**
 * Highlights part `id` everywhere it is shown outside the reference drawing: the side
 * view's bands of its instances and every element naming it (`data-hover-part`: chips,
 * messages, suggestions, paint-order rows). `instancesOf` maps an instance id to its part.
 * @param {string | null} id @param {(instance: string) => string | undefined} partOfInstance
 */
export function highlightEverywhere(id, partOfInstance) {
  for (const el of document.querySelectorAll('#sideview [data-instance]')) {
    el.classList.toggle('hover', !!id && partOfInstance(/** @type {HTMLElement} */ (el).dataset.instance ?? '') === id);
  }
  for (const el of document.querySelectorAll('[data-hover-part]')) {
    if (el.closest('#reference')) continue;
    el.classList.toggle('hover', !!id && /** @type {HTMLElement} */ (el).dataset.hoverPart === id);
  }
}

/** The message without the key prefix, short. @param {any} err */
function shortError(err) {
  const m = String(err.error ?? '');
  return m.length > 90 ? `${m.slice(0, 87)}…` : m;
}

