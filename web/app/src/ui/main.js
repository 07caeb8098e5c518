// @ts-check
/**
 * The app: loads the project from the server, builds the editor and the two areas, and
 * keeps the server in step — annotations are sent (and the layout re-solved, the scaffold
 * re-rendered) on every change, the drawing is autosaved shortly after every change and
 * when the page is left.
 */
import { Editor, ANNOTATIONS_ID } from '../core/editor.js';
import { call, sendJson, LatestQueue, ApiError } from './api.js';
import { ReferenceArea, highlightEverywhere } from './reference.js';
import { historyKey, persistHistory, restoreHistory } from '../core/history.js';
import { jsonEqual } from '../core/store.js';
import { SideView } from './sideview.js';
import { CanvasArea } from './canvas.js';
import { Panels } from './panels.js';
import { planSteps } from '../core/steps.js';
import { uploadFile } from './upload.js';

/** Milliseconds after the last drawing change before it is saved. */
const SAVE_DELAY = 400;
/** The longest side of the drawing, in its units. */
const DOC_SIZE = 512;

export class App {
  /** @param {any} project @param {any} drawing */
  constructor(project, drawing) {
    this.project = project;
    const c = project.clipart;
    const k = DOC_SIZE / Math.max(c.width, c.height);
    this.editor = new Editor({ width: Math.round(c.width * k), height: Math.round(c.height * k) });
    const [fx0, fy0, fx1, fy1] = c.view_box;
    this.editor.frame = { x: fx0, y: fy0, w: fx1 - fx0, h: fy1 - fy0, width: c.width, height: c.height };
    this.editor.loadAnnotations(project.annotations);
    this.settings = { view: 'right', az: 30, el: 20, opacity: 0.6, steps: false, step: 0 };
    if (drawing) {
      try {
        this.editor.loadDocument(drawing);
        Object.assign(this.settings, drawing.settings ?? {});
      } catch (e) {
        this.status(`${project.drawing_file} not loaded: ${/** @type {Error} */ (e).message}`, true);
      }
    }
    /** @type {any} the solved layout, from /api/build, with the learned guide's `suggestions`, `view` and `structure` */
    this.layout = null;
    /** @type {any} the structure or build error, {error, key, parts, conflict?, build?} */
    this.error = null;
    /** @type {any} the last annotations that built: what "Revert" goes back to */
    this.lastGood = project.last_good ?? null;
    /** @type {any} the annotations the server last accepted */
    this.sentAnnotations = project.annotations;
    /** @type {string | null} */
    this.hovered = null;
    /** @type {string[][]} the steps of the current view (core/steps.js: hidden parts skipped, strips with their part) */
    this.steps = [];
    /** @type {number[]} each step's index in the server's steps (its highlighted scaffold) */
    this.stepServer = [];
    this.stepsKey = '';
    this.revision = 0;
    this.dirty = false;
    /** @type {ReturnType<typeof setTimeout> | undefined} */
    this.saveTimer = undefined;

    this.keepHistory(project);
    this.reference = new ReferenceArea(this);
    this.side = new SideView(this);
    this.canvas = new CanvasArea(this);
    this.panels = new Panels(this);

    this.annotationQueue = new LatestQueue((a) => this.sendAnnotations(a));
    this.buildQueue = new LatestQueue(() => this.build());
    this.saveQueue = new LatestQueue((doc) => this.save(doc));

    this.editor.store.listen((diff, source) => {
      if (source === 'load') return;
      const ids = [...Object.keys(diff.added), ...Object.keys(diff.updated), ...Object.keys(diff.removed)];
      if (ids.includes(ANNOTATIONS_ID)) {
        this.reference.update();
        this.side.update();
        this.annotationQueue.push(this.editor.annotations());
      }
      if (ids.some((id) => id !== ANNOTATIONS_ID)) this.scheduleSave();
    });
    // Annotations the undo history took back (a change the server had refused before the
    // reload) go to the server again, so their error shows as it did.
    if (!jsonEqual(this.editor.annotations(), project.annotations)) this.annotationQueue.push(this.editor.annotations());
    this.wireViewBar();
    this.wireTopBar();
    this.wireKeys();
    if (project.annotations_problem) this.status(`${project.annotations_file} was not usable (${project.annotations_problem}); it is kept aside on the first change`, true);
    if (project.pipeline) this.buildQueue.push(null);
    else this.status('This build has no scaffold renderer; drawing and annotations still work.', true);
    this.showScaffold();
  }

  // ----- state shared by the areas ---------------------------------------------------------

  /** @param {string | null} id */
  hoverPart(id) {
    this.hovered = id;
    this.reference.updateHover();
    this.panels.updateHover();
    highlightEverywhere(id, (inst) => this.layout?.instances?.find((/** @type {any} */ i) => i.id === inst)?.part);
  }

  /**
   * Undo and redo survive a reload: the history is kept in localStorage, one per project
   * folder and clipart, and taken back only if it leads to what was loaded.
   * @param {any} project
   */
  keepHistory(project) {
    try {
      const key = historyKey(project.folder, project.file);
      // Annotations the server refused were never saved: the history's are taken back.
      restoreHistory(this.editor.history, localStorage, key, { adopt: [ANNOTATIONS_ID] });
      this.historySaver = persistHistory(this.editor.history, localStorage, key);
      window.addEventListener('pagehide', () => this.historySaver?.save());
    } catch (e) {
      console.warn('undo history not kept across reloads:', e);
    }
  }

  /** One click back to the last annotations that built (one undo step: undo brings the change back). */
  revertToLastGood() {
    if (this.lastGood) this.setAnnotations(this.lastGood, 'revert to last good');
  }

  /**
   * Accepts or rejects a suggested annotation of the last build: one undo step, then the
   * annotations are sent and the layout re-solved like any other annotation change.
   * @param {import('../core/suggestions.js').Suggestion} suggestion @param {import('../core/suggestions.js').Choice} choice
   */
  decideSuggestion(suggestion, choice) {
    if (this.hovered === suggestion.part) this.hoverPart(null);
    return this.editor.decideSuggestion(suggestion, choice);
  }

  /** @param {string[]} ids */
  partsSelected(ids) {
    this.reference.setSelection(ids);
    this.side.update();
  }

  /** The solved thickness or depth of a part's first instance. @param {string} part @param {'thickness' | 'depth'} field */
  solved(part, field) {
    const inst = this.layout?.instances?.find((/** @type {any} */ i) => i.part === part);
    if (!inst) return null;
    return field === 'thickness' ? inst.d : inst.z;
  }

  /** @param {object} data @param {string} name */
  setAnnotations(data, name) {
    this.editor.setAnnotations(data, name);
  }

  /** @param {string} text @param {boolean} [error] */
  status(text, error = false) {
    const el = /** @type {HTMLElement} */ (document.getElementById('status'));
    el.textContent = text;
    el.classList.toggle('error', error);
  }

  // ----- server -------------------------------------------------------------------------------

  /** @param {any} a */
  async sendAnnotations(a) {
    try {
      const r = await sendJson('/api/annotations', 'PUT', a);
      this.project.structure = r.structure;
      this.sentAnnotations = r.annotations;
      this.error = null;
      this.status('Annotations saved');
      if (this.project.pipeline) this.buildQueue.push(null);
    } catch (e) {
      if (e instanceof ApiError && e.status === 422) {
        this.error = e.body;
        // Not saved: the server keeps what it had, the way back unless a build says otherwise.
        this.lastGood ??= this.sentAnnotations;
        this.status('Not valid: not saved', true);
      } else {
        this.status(`Annotations not saved: ${/** @type {Error} */ (e).message}`, true);
      }
    }
    this.reference.update();
  }

  async build() {
    try {
      const t0 = performance.now();
      this.layout = await call('/api/build', { method: 'POST' });
      this.revision += 1;
      this.lastGood = this.sentAnnotations;
      if (this.error?.build) this.error = null;
      this.status(`Solved in ${Math.round(performance.now() - t0)} ms`);
      this.showScaffold();
      this.side.update();
      this.reference.update();
      this.panels.suggestions();
    } catch (e) {
      this.buildFailed(e);
    }
  }

  /**
   * A build that failed keeps the last good scaffold on screen (the server renders it;
   * after a reload its layout comes with the error), marks the parts and controls at
   * fault and offers the way back.
   * @param {any} e
   */
  buildFailed(e) {
    if (!(e instanceof ApiError) || e.status !== 422) {
      this.status(`Build failed: ${/** @type {Error} */ (e).message}`, true);
      return;
    }
    this.error = { ...e.body, build: true };
    if (e.body.last_good) this.lastGood = e.body.last_good;
    if (!this.layout && e.body.last_build) {
      this.layout = e.body.last_build;
      this.revision += 1;
      this.showScaffold();
    }
    this.status('Cannot be built: the scaffold shows the last good build', true);
    this.side.update();
    this.reference.update();
    this.panels.suggestions();
  }

  /** The scaffold's address for the current view, step and revision. */
  scaffoldUrl() {
    if (!this.project.pipeline || !this.layout) return null;
    const st = this.settings;
    const q = new URLSearchParams({ format: 'svg', rev: String(this.revision) });
    if (st.view === 'orbit') {
      q.set('az', String(st.az));
      q.set('el', String(st.el));
    } else {
      q.set('view', st.view);
    }
    if (st.steps) q.set('step', String(this.stepServer[st.step] ?? st.step));
    return `/api/render?${q}`;
  }

  showScaffold() {
    this.canvas.setScaffold(this.scaffoldUrl(), this.settings.opacity);
    // The step's strips, drawn with their part, are outlined over the scaffold.
    this.canvas.setStepExtras(this.settings.steps ? (this.steps[this.settings.step] ?? []).slice(1) : []);
    this.drawViewBar();
    if (this.settings.steps) this.loadSteps();
  }

  /** The camera part of a render query. */
  cameraQuery() {
    const st = this.settings;
    return st.view === 'orbit' ? `az=${st.az}&el=${st.el}` : `view=${encodeURIComponent(st.view)}`;
  }

  /** The drawing steps of the current view (instance ids, back to front). */
  async loadSteps() {
    const key = `${this.cameraQuery()}#${this.revision}`;
    if (!this.project.pipeline || !this.layout || this.stepsKey === key) return;
    this.stepsKey = key;
    try {
      const r = await call(`/api/steps?${this.cameraQuery()}`);
      const url = this.scaffoldUrl();
      const geometry = url ? await this.canvas.geometryFor(url) : null;
      if (this.stepsKey !== key) return;
      const c = this.project.clipart;
      const plan = planSteps(r.steps, {
        visible: geometry ? new Set(geometry.instances) : null,
        instances: this.layout?.instances ?? [],
        parts: c.parts,
        size: Math.max(c.width, c.height),
      });
      this.steps = plan.map((p) => p.ids);
      this.stepServer = plan.map((p) => p.server);
      this.settings.step = Math.min(this.settings.step, Math.max(0, this.steps.length - 1));
      this.canvas.setScaffold(this.scaffoldUrl(), this.settings.opacity);
      this.canvas.setStepExtras(this.settings.steps ? (this.steps[this.settings.step] ?? []).slice(1) : []);
      this.drawViewBar();
    } catch (e) {
      this.status(`Steps not available: ${/** @type {Error} */ (e).message}`, true);
    }
  }

  scheduleSave() {
    this.dirty = true;
    this.status('Unsaved changes');
    clearTimeout(this.saveTimer);
    this.saveTimer = setTimeout(() => this.saveNow(), SAVE_DELAY);
  }

  saveNow() {
    clearTimeout(this.saveTimer);
    this.saveQueue.push(this.documentToSave());
  }

  documentToSave() {
    return { ...this.editor.toDocument(), settings: this.settings };
  }

  /** @param {any} doc */
  async save(doc) {
    try {
      await sendJson('/api/drawing', 'PUT', doc);
      if (this.saveQueue.next === null) {
        this.dirty = false;
        this.status(`Saved to ${this.project.drawing_file}`);
      }
    } catch (e) {
      this.status(`Drawing not saved: ${/** @type {Error} */ (e).message}`, true);
    }
  }

  // ----- controls -------------------------------------------------------------------------------

  wireViewBar() {
    for (const b of document.querySelectorAll('#views button')) {
      b.addEventListener('click', () => {
        this.settings.view = /** @type {string} */ (/** @type {HTMLElement} */ (b).dataset.view);
        this.settings.step = 0;
        this.showScaffold();
        this.scheduleSave();
      });
    }
    const az = /** @type {HTMLInputElement} */ (document.getElementById('az'));
    const el = /** @type {HTMLInputElement} */ (document.getElementById('el'));
    az.value = String(this.settings.az);
    el.value = String(this.settings.el);
    const orbit = () => {
      this.settings.az = Number(az.value);
      this.settings.el = Number(el.value);
      this.showScaffold();
    };
    az.addEventListener('input', orbit);
    el.addEventListener('input', orbit);
    az.addEventListener('change', () => this.scheduleSave());
    el.addEventListener('change', () => this.scheduleSave());
    const op = /** @type {HTMLInputElement} */ (document.getElementById('opacity'));
    op.value = String(this.settings.opacity);
    op.addEventListener('input', () => {
      this.settings.opacity = Number(op.value);
      this.showScaffold();
    });
    op.addEventListener('change', () => this.scheduleSave());
    const steps = /** @type {HTMLInputElement} */ (document.getElementById('steps'));
    steps.checked = this.settings.steps;
    steps.addEventListener('change', () => {
      this.settings.steps = steps.checked;
      this.settings.step = 0;
      this.showScaffold();
      this.scheduleSave();
    });
    document.getElementById('step-prev')?.addEventListener('click', () => this.step(-1));
    document.getElementById('step-next')?.addEventListener('click', () => this.step(1));
  }

  /** One step back or on in step mode (the buttons, ← and →); saved with the drawing. @param {number} dir */
  step(dir) {
    if (!this.settings.steps) return false;
    const next = Math.max(0, Math.min(this.steps.length - 1, this.settings.step + dir));
    if (next === this.settings.step) return true;
    this.settings.step = next;
    this.showScaffold();
    this.scheduleSave();
    return true;
  }

  drawViewBar() {
    const st = this.settings;
    for (const b of document.querySelectorAll('#views button')) {
      b.setAttribute('aria-checked', String(/** @type {HTMLElement} */ (b).dataset.view === st.view));
    }
    /** @type {HTMLElement} */ (document.getElementById('orbit')).hidden = st.view !== 'orbit';
    const n = this.settings.steps ? this.steps.length : 0;
    /** @type {HTMLButtonElement} */ (document.getElementById('step-prev')).disabled = !st.steps || st.step <= 0;
    /** @type {HTMLButtonElement} */ (document.getElementById('step-next')).disabled = !st.steps || st.step >= n - 1;
    const label = /** @type {HTMLElement} */ (document.getElementById('step-label'));
    if (st.steps && n) {
      label.textContent = `${st.step + 1} / ${n}`;
      label.title = (this.steps[st.step] ?? []).join(', ');
    } else {
      label.textContent = '–';
      label.title = '';
    }
  }

  wireTopBar() {
    const select = /** @type {HTMLSelectElement} */ (document.getElementById('file-select'));
    for (const f of this.project.files) {
      const o = document.createElement('option');
      o.value = o.textContent = f;
      o.selected = f === this.project.file;
      select.append(o);
    }
    select.addEventListener('change', async () => {
      await this.flush();
      try {
        await call(`/api/open?file=${encodeURIComponent(select.value)}`, { method: 'POST' });
        location.reload();
      } catch (e) {
        this.status(`Cannot open ${select.value}: ${/** @type {Error} */ (e).message}`, true);
      }
    });
    const upload = /** @type {HTMLInputElement} */ (document.getElementById('upload'));
    upload.addEventListener('change', async () => {
      const file = upload.files?.[0];
      upload.value = '';
      if (file) await uploadFile(this, file);
    });
    document.getElementById('export')?.addEventListener('click', () => this.exportSvg());
    window.addEventListener('pagehide', () => {
      if (!this.dirty) return;
      // The page is going: send what is unsaved with keepalive so it still arrives.
      fetch('/api/drawing', { method: 'PUT', keepalive: true, headers: { 'content-type': 'application/json' }, body: JSON.stringify(this.documentToSave()) });
    });
  }

  /** Saves pending changes now and waits for the save. */
  async flush() {
    if (this.dirty) this.saveNow();
    while (!this.saveQueue.idle() || !this.annotationQueue.idle()) await new Promise((r) => setTimeout(r, 20));
  }

  exportSvg() {
    const stem = this.project.file.replace(/\.svg$/i, '');
    const svg = this.editor.exportSvg({ title: `${stem}, redrawn with ClipFlip` });
    const url = URL.createObjectURL(new Blob([svg], { type: 'image/svg+xml' }));
    const a = document.createElement('a');
    a.href = url;
    a.download = `${stem}-drawing.svg`;
    document.body.append(a);
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 10_000);
  }

  wireKeys() {
    window.addEventListener('keydown', (e) => {
      // Keys typed into a text or number field are the field's; a checkbox or slider
      // with the focus does not take undo or the tool keys away.
      const t = /** @type {HTMLElement} */ (e.target);
      const typing = t && (t.tagName === 'TEXTAREA' || t.tagName === 'SELECT' ||
        (t.tagName === 'INPUT' && !['checkbox', 'radio', 'range', 'button', 'color', 'file'].includes(/** @type {HTMLInputElement} */ (t).type)));
      if (typing) return;
      const mods = { shift: e.shiftKey, alt: e.altKey, ctrl: e.ctrlKey || e.metaKey };
      if (this.editor.keyDown(e.key, mods)) e.preventDefault();
      // Arrows the editor did not take (nothing selected to nudge) step in step mode.
      else if ((e.key === 'ArrowLeft' || e.key === 'ArrowRight') && !mods.ctrl && !mods.alt && this.step(e.key === 'ArrowLeft' ? -1 : 1)) e.preventDefault();
    });
  }
}

async function start() {
  try {
    const project = await call('/api/project');
    let drawing = null;
    try {
      drawing = (await call('/api/drawing')).drawing;
    } catch (e) {
      console.error(e);
    }
    const app = new App(project, drawing);
    /** @type {any} */ (window).clipflip = app;
    document.body.dataset.ready = 'true';
  } catch (e) {
    document.body.textContent = `ClipFlip could not start: ${/** @type {Error} */ (e).message}`;
  }
}

start();
