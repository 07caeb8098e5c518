// @ts-check
/**
 * The editor core: the document (shapes, layers, the clipart's annotations) in a
 * [`Store`], its [`History`], the tools, the selection and the current style. It needs no
 * DOM: the browser app feeds it pointer and key events in document units and draws what
 * it holds, and the unit tests drive it the same way.
 */
import { Store } from './store.js';
import { History } from './history.js';
import { bounds, hitTest, moveShape, validateShape } from './shapes.js';
import { PointTool } from './tools/point-tool.js';
import { SNAP_PIXELS, buildSnapIndex, snapAcross } from './snap.js';
import { unionBox } from './geometry.js';
import { SelectTool } from './tools/select-tool.js';
import { DragShapeTool, FreehandTool } from './tools/shape-tools.js';
import { exportSvg } from './export.js';
import { decide } from './suggestions.js';

/** @typedef {import('./store.js').Rec} Rec */
/** @typedef {import('./geometry.js').Pt} Pt */
/** @typedef {import('./tools/tool.js').Mods} Mods */
/** @typedef {{fill: string, stroke: string, strokeWidth: number}} Style */

/** The version of the drawing document written by [`Editor.toDocument`]. */
export const DOCUMENT_VERSION = 1;
export const ANNOTATIONS_ID = 'annotations';
export const SKETCH_LAYER = 'layer:sketch';

/** The tools by name, with their keyboard shortcuts. */
export const TOOLS = /** @type {const} */ ({
  select: 'v',
  line: 'l',
  arc: 'a',
  path: 'p',
  rect: 'r',
  ellipse: 'e',
  roundrect: 'u',
  points: 'n',
});

/** Document pixels (at zoom 1) a paste or a duplicate lands away from its original. */
export const PASTE_OFFSET = 10;

/**
 * Where a change to the store comes from when it is a way of looking at the document,
 * not an edit of it (a layer shown or hidden, layers reordered): saved with the
 * drawing, but not an undo step, so Ctrl+Z undoes the last drawing change.
 */
export const VIEW_SOURCE = 'view';

let counter = 0;
/** @param {string} prefix */
function newId(prefix) {
  counter += 1;
  return `${prefix}:${Date.now().toString(36)}${counter.toString(36)}${Math.floor(Math.random() * 1296).toString(36)}`;
}

export class Editor {
  /** @param {{width: number, height: number}} size the document's size in its units */
  constructor(size) {
    this.width = size.width;
    this.height = size.height;
    this.store = new Store();
    this.history = new History(this.store);
    /** Document units per screen pixel; the UI sets it from the zoom. */
    this.pixelSize = 1;
    /** @type {string[]} */
    this.selection = [];
    /** @type {Style} */
    this.style = { fill: 'none', stroke: '#292f33', strokeWidth: Math.max(size.width, size.height) / 200 };
    this.activeLayer = 'layer:1';
    /** @type {Set<() => void>} */
    this.listeners = new Set();
    /** @type {Record<string, import('./tools/tool.js').Tool>} */
    this.tools = {
      select: new SelectTool(this),
      line: new DragShapeTool(this, 'line'),
      arc: new DragShapeTool(this, 'arc'),
      path: new FreehandTool(this),
      rect: new DragShapeTool(this, 'rect'),
      ellipse: new DragShapeTool(this, 'ellipse'),
      roundrect: new DragShapeTool(this, 'roundrect'),
      points: new PointTool(this),
    };
    /** Whether drawing and point editing snap (the UI's toggle; Ctrl held suspends it). */
    this.snapping = true;
    /** @type {import('./snap.js').Polyline[]} the scaffold's outlines in document units (the UI sets them) */
    this.scaffoldLines = [];
    /** @type {import('./snap.js').SnapHit | null} the last snap, for the UI's marker */
    this.snapHit = null;
    /** @type {{key: string, index: import('./snap.js').SnapIndex} | null} the scaffold's, per scaffold and zoom */
    this.scaffoldSnap = null;
    /** @type {{key: string, index: import('./snap.js').SnapIndex} | null} the shapes', rebuilt as they change */
    this.shapeSnap = null;
    this.scaffoldVersion = 0;
    this.snapVersion = 0;
    /** @type {{shapes: Rec[], pastes: number} | null} what Ctrl+C copied */
    this.clipboard = null;
    /**
     * @type {{x: number, y: number, w: number, h: number, width: number, height: number} | null}
     * the clipart's viewBox and size: the export is written in its units, so that the
     * drawing lays over the input like the scaffold does
     */
    this.frame = null;
    this.tool = this.tools.select;
    this.store.listen(() => {
      this.snapVersion++;
      // Removed shapes leave the selection (undo of a creation, say).
      const kept = this.selection.filter((id) => this.store.get(id));
      if (kept.length !== this.selection.length) this.selection = kept;
      if (!this.store.get(this.activeLayer)) this.activeLayer = this.layers().filter((l) => !l.sketch).pop()?.id ?? SKETCH_LAYER;
      this.emit();
    });
    this.history.listen(() => this.emit());
    this.ensureLayers();
    this.history.clear();
  }

  // ----- events out -------------------------------------------------------------------

  /** @param {() => void} fn */
  listen(fn) {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  emit() {
    for (const l of [...this.listeners]) l();
  }

  // ----- history ------------------------------------------------------------------------

  /** @param {string} name */
  mark(name) {
    this.history.mark(name);
  }

  undo() {
    this.tool.cancel();
    return this.keepingView(() => this.history.undo());
  }

  redo() {
    this.tool.cancel();
    return this.keepingView(() => this.history.redo());
  }

  /**
   * Runs an undo or redo without letting it change how layers are shown: a layer record
   * in an older entry (renamed, say) holds the visibility and order it had then, which
   * are not edits (VIEW_SOURCE) and must stay as they are now.
   * @template T @param {() => T} fn @returns {T}
   */
  keepingView(fn) {
    const before = new Map(this.layers().map((l) => [l.id, { visible: l.visible, index: l.index }]));
    const out = fn();
    const fix = [];
    for (const l of this.layers()) {
      const b = before.get(l.id);
      if (b && (b.visible !== l.visible || b.index !== l.index)) fix.push({ ...l, ...b });
    }
    if (fix.length) this.store.put(fix, VIEW_SOURCE);
    return out;
  }

  // ----- the document -----------------------------------------------------------------

  /** Layers bottom to top. @returns {Rec[]} */
  layers() {
    return this.store.all('layer').sort((a, b) => a.index - b.index);
  }

  /** Shapes in paint order: by layer, then by index. @returns {Rec[]} */
  shapes() {
    const layerIndex = new Map(this.layers().map((l, i) => [l.id, i]));
    return this.store
      .all('shape')
      .sort((a, b) => (layerIndex.get(a.layer) ?? 0) - (layerIndex.get(b.layer) ?? 0) || a.index - b.index);
  }

  /** Shapes on visible layers, in paint order. */
  visibleShapes() {
    const visible = new Set(this.layers().filter((l) => l.visible).map((l) => l.id));
    return this.shapes().filter((s) => visible.has(s.layer));
  }

  /** The top-most visible shape at `p`. @param {Pt} p @returns {string | null} */
  hitTest(p) {
    const shapes = this.visibleShapes();
    const tol = 4 * this.pixelSize;
    for (let i = shapes.length - 1; i >= 0; i--) if (hitTest(shapes[i], p, tol)) return shapes[i].id;
    return null;
  }

  /** The box around the selection, or null. */
  selectionBounds() {
    const boxes = this.selection.map((id) => this.store.get(id)).filter(Boolean).map((s) => bounds(/** @type {Rec} */ (s)));
    return boxes.length ? boxes.reduce(unionBox) : null;
  }

  ensureLayers() {
    const recs = [];
    if (!this.store.get(SKETCH_LAYER)) recs.push({ id: SKETCH_LAYER, type: 'layer', name: 'Sketch', visible: true, sketch: true, index: 0 });
    if (!this.layers().some((l) => !l.sketch)) recs.push({ id: 'layer:1', type: 'layer', name: 'Layer 1', visible: true, sketch: false, index: 1 });
    if (recs.length) this.store.put(recs, 'load');
  }

  // ----- actions (each one undo step) ---------------------------------------------------

  /**
   * Creates a shape on the active layer with the current style (tools call this inside
   * their own gesture; it makes no undo step of its own).
   * @param {Record<string, any>} geometry @returns {string}
   */
  createShape(geometry) {
    const layer = this.store.get(this.activeLayer) ? this.activeLayer : SKETCH_LAYER;
    const index = Math.max(0, ...this.store.all('shape').filter((s) => s.layer === layer).map((s) => s.index + 1));
    const id = newId('shape');
    const isSketch = !!this.store.get(layer)?.sketch;
    const style = isSketch ? { fill: 'none', stroke: '#7f8c8d', strokeWidth: this.style.strokeWidth } : { ...this.style };
    this.store.put([{ id, type: 'shape', layer, index, style, ...geometry }]);
    return id;
  }

  /** Runs `fn` as one undo step named `name`. @template T @param {string} name @param {() => T} fn @returns {T} */
  act(name, fn) {
    this.tool.cancel();
    this.mark(name);
    const out = this.store.transact(fn);
    this.mark('done');
    return out;
  }

  /** @param {string[]} ids */
  select(ids) {
    this.selection = ids.filter((id) => this.store.get(id)?.type === 'shape');
    this.emit();
  }

  selectAll() {
    this.select(this.visibleShapes().map((s) => s.id));
  }

  deleteSelection() {
    const ids = this.selection.slice();
    this.act('delete', () => this.store.remove(ids));
  }

  /** @param {number} dx @param {number} dy */
  moveSelection(dx, dy) {
    this.act('nudge', () => this.store.update(this.selection, (s) => moveShape(s, dx, dy)));
  }

  /** Sets the style for new shapes and applies it to the selection. @param {Partial<Style>} patch */
  setStyle(patch) {
    this.style = { ...this.style, ...patch };
    if (this.selection.length) {
      this.act('style', () => this.store.update(this.selection, (s) => ({ ...s, style: { ...s.style, ...patch } })));
    } else {
      this.emit();
    }
  }

  /** Moves the selected shapes one step up (`+1`) or down (`-1`) in their layers. @param {1 | -1} dir */
  reorderSelection(dir) {
    this.act(dir > 0 ? 'bring-forward' : 'send-backward', () => {
      const selected = new Set(this.selection);
      const byLayer = new Map();
      for (const s of this.shapes()) {
        if (!byLayer.has(s.layer)) byLayer.set(s.layer, []);
        byLayer.get(s.layer).push(s);
      }
      const out = [];
      for (const list of byLayer.values()) {
        const order = list.slice();
        // Walk from the side we move towards so neighbours that both move keep their order.
        const idx = [...order.keys()];
        if (dir > 0) idx.reverse();
        for (const i of idx) {
          const j = i + dir;
          if (!selected.has(order[i].id) || j < 0 || j >= order.length || selected.has(order[j].id)) continue;
          [order[i], order[j]] = [order[j], order[i]];
        }
        order.forEach((s, k) => {
          if (s.index !== k) out.push({ ...s, index: k });
        });
      }
      this.store.put(out);
    });
  }

  /** @param {'forward' | 'backward'} dir */
  bringForward(dir = 'forward') {
    this.reorderSelection(dir === 'forward' ? 1 : -1);
  }

  sendBackward() {
    this.reorderSelection(-1);
  }

  /** @returns {string} the new layer's id */
  addLayer() {
    return this.act('add-layer', () => {
      const layers = this.layers();
      const n = layers.filter((l) => !l.sketch).length + 1;
      const id = newId('layer');
      this.store.put([{ id, type: 'layer', name: `Layer ${n}`, visible: true, sketch: false, index: Math.max(...layers.map((l) => l.index)) + 1 }]);
      this.activeLayer = id;
      return id;
    });
  }

  /** Removes a layer and its shapes (not the sketch layer, nor the last drawing layer). @param {string} id */
  removeLayer(id) {
    const layer = this.store.get(id);
    if (!layer || layer.sketch || this.layers().filter((l) => !l.sketch).length <= 1) return false;
    this.act('remove-layer', () => {
      this.store.remove([id, ...this.store.all('shape').filter((s) => s.layer === id).map((s) => s.id)]);
    });
    return true;
  }

  /** @param {string} id @param {boolean} visible */
  setLayerVisible(id, visible) {
    this.store.update([id], (l) => ({ ...l, visible }), VIEW_SOURCE);
    if (!visible) this.select(this.selection.filter((s) => this.store.get(s)?.layer !== id));
  }

  /** Moves a layer one step up or down. @param {string} id @param {1 | -1} dir */
  moveLayer(id, dir) {
    const layers = this.layers();
    const i = layers.findIndex((l) => l.id === id);
    const j = i + dir;
    if (i < 0 || j < 0 || j >= layers.length) return;
    const a = layers[i], b = layers[j];
    this.store.put([{ ...a, index: b.index }, { ...b, index: a.index }], VIEW_SOURCE);
  }

  /** @param {string} id @param {string} name */
  renameLayer(id, name) {
    this.act('rename-layer', () => this.store.update([id], (l) => ({ ...l, name })));
  }

  /** @param {string} id */
  setActiveLayer(id) {
    if (this.store.get(id)?.type === 'layer') {
      this.activeLayer = id;
      this.emit();
    }
  }

  /** Moves the selected shapes onto another layer. @param {string} layerId */
  moveSelectionToLayer(layerId) {
    if (!this.store.get(layerId)) return;
    this.act('to-layer', () => {
      let index = Math.max(0, ...this.store.all('shape').filter((s) => s.layer === layerId).map((s) => s.index + 1));
      const moving = this.shapes().filter((s) => this.selection.includes(s.id));
      this.store.put(moving.map((s) => ({ ...s, layer: layerId, index: index++ })));
    });
  }

  // ----- annotations --------------------------------------------------------------------

  /** The clipart's annotations (schema version 1), as last set. */
  annotations() {
    return this.store.get(ANNOTATIONS_ID)?.data ?? { version: 1 };
  }

  /** Replaces the annotations as one undo step. @param {object} data @param {string} [name] */
  setAnnotations(data, name = 'annotations') {
    this.act(name, () => this.store.put([{ id: ANNOTATIONS_ID, type: 'annotations', data }]));
  }

  /**
   * Accepts or rejects a suggested annotation (from the server's build) as one undo
   * step: the suggested value, or its opposite, is written explicitly. Returns whether
   * anything changed (rejecting a suggested front view writes nothing).
   * @param {import('./suggestions.js').Suggestion} suggestion @param {import('./suggestions.js').Choice} choice
   */
  decideSuggestion(suggestion, choice) {
    const d = decide(this.annotations(), suggestion, choice);
    if (!d) return false;
    this.setAnnotations(d.annotations, d.name);
    return true;
  }

  /** Loads annotations from the server without an undo step. @param {object} data */
  loadAnnotations(data) {
    this.store.put([{ id: ANNOTATIONS_ID, type: 'annotations', data }], 'load');
  }

  // ----- tools and input ------------------------------------------------------------------

  /** @param {string} name */
  setTool(name) {
    const tool = this.tools[name];
    if (!tool || tool === this.tool) return;
    this.tool.cancel();
    this.tool = tool;
    this.emit();
  }

  /** @param {Pt} p @param {Mods} [mods] */
  pointerDown(p, mods = {}) {
    this.tool.down(this.snapFor(p, mods), mods, p);
    this.emit();
  }

  /** @param {Pt} p @param {Mods} [mods] */
  pointerMove(p, mods = {}) {
    const had = this.snapHit;
    this.tool.move(this.snapFor(p, mods), mods, p);
    // The marker follows the pointer when idle too (where a line would start).
    if (this.tool.state === 'idle' && (had || this.snapHit)) this.emit();
  }

  /** @param {Pt} p @param {Mods} [mods] */
  pointerUp(p, mods = {}) {
    this.tool.up(this.snapFor(p, mods), mods, p);
    this.snapHit = null;
    this.emit();
  }

  // ----- snapping -----------------------------------------------------------------------

  /** The scaffold's outlines (document units) to snap to. @param {import('./snap.js').Polyline[]} lines */
  setScaffoldLines(lines) {
    this.scaffoldLines = lines;
    this.scaffoldVersion++;
  }

  /** @param {boolean} on */
  setSnapping(on) {
    this.snapping = on;
    if (!on) this.snapHit = null;
    this.emit();
  }

  /**
   * The snap indexes: the scaffold's (rebuilt when the scaffold or the zoom changes: a
   * scaffold may have thousands of edges) and the shapes' (rebuilt when they change,
   * which is every move of a drag).
   */
  snapIndexes() {
    const tol = SNAP_PIXELS * this.pixelSize;
    const sk = `${this.scaffoldVersion}@${tol}`;
    if (this.scaffoldSnap?.key !== sk) this.scaffoldSnap = { key: sk, index: buildSnapIndex(this.scaffoldLines, [], tol) };
    const k = `${this.snapVersion}@${tol}`;
    if (this.shapeSnap?.key !== k) this.shapeSnap = { key: k, index: buildSnapIndex([], this.visibleShapes(), tol) };
    return [this.scaffoldSnap.index, this.shapeSnap.index];
  }

  /**
   * The snap for the point `p` (document units), ignoring the shapes `exclude`.
   * @param {Pt} p @param {Iterable<string>} [exclude]
   */
  snapHitAt(p, exclude = []) {
    return snapAcross(this.snapIndexes(), p, SNAP_PIXELS * this.pixelSize, { exclude: new Set(exclude) });
  }

  /**
   * The point a tool gets for the pointer at `p`: snapped to the scaffold or a shape
   * when the tool snaps, snapping is on and Ctrl is not held. Sets `snapHit`.
   * @param {Pt} p @param {Mods} mods @returns {Pt}
   */
  snapFor(p, mods) {
    this.snapHit = null;
    if (!this.snapping || !this.tool.snaps || mods.ctrl) return p;
    const hit = this.snapHitAt(p, this.tool.snapExclude());
    if (!hit) return p;
    this.snapHit = hit;
    return hit.point;
  }

  // ----- clipboard ------------------------------------------------------------------------

  /** Copies the selected shapes (in paint order). @returns {number} how many */
  copy() {
    const ids = new Set(this.selection);
    const shapes = this.shapes().filter((s) => ids.has(s.id));
    if (!shapes.length) return 0;
    this.clipboard = { shapes: structuredClone(shapes), pastes: 0 };
    this.emit();
    return shapes.length;
  }

  cut() {
    if (!this.copy()) return 0;
    const n = this.selection.length;
    this.act('cut', () => this.store.remove(this.selection.slice()));
    return n;
  }

  /**
   * Pastes what was copied onto the active layer, on top, each paste a step further
   * away from the original (so pasted copies do not hide each other), and selects it.
   * @returns {string[]} the new shapes' ids
   */
  paste() {
    const clip = this.clipboard;
    if (!clip) return [];
    clip.pastes += 1;
    const ids = this.placeCopies(clip.shapes, clip.pastes * PASTE_OFFSET * this.pixelSize, 'paste');
    return ids;
  }

  /**
   * Takes a clipboard kept elsewhere (the app keeps it across page loads, so shapes copy
   * from one clipart's drawing to another's). Records that are not valid shapes are
   * dropped. @param {any} shapes @returns {number} how many were taken
   */
  restoreClipboard(shapes) {
    const ok = Array.isArray(shapes) ? shapes.filter((s) => !validateShape(s)) : [];
    this.clipboard = ok.length ? { shapes: structuredClone(ok), pastes: 0 } : null;
    return ok.length;
  }

  /** Duplicates the selection beside itself (the clipboard is left alone). @returns {string[]} */
  duplicate() {
    const ids = new Set(this.selection);
    const shapes = this.shapes().filter((s) => ids.has(s.id));
    if (!shapes.length) return [];
    return this.placeCopies(shapes, PASTE_OFFSET * this.pixelSize, 'duplicate');
  }

  /** @param {Rec[]} shapes @param {number} offset @param {string} name @returns {string[]} */
  placeCopies(shapes, offset, name) {
    const layer = this.store.get(this.activeLayer) ? this.activeLayer : SKETCH_LAYER;
    const out = this.act(name, () => {
      let index = Math.max(0, ...this.store.all('shape').filter((s) => s.layer === layer).map((s) => s.index + 1));
      const recs = shapes.map((s) => ({ ...moveShape(s, offset, offset), id: newId('shape'), layer, index: index++ }));
      this.store.put(recs);
      return recs.map((r) => r.id);
    });
    this.select(out);
    return out;
  }

  /**
   * A key press: undo/redo and the tool shortcuts here, the rest to the tool.
   * @param {string} key @param {Mods} [mods] @returns {boolean} whether it was handled
   */
  keyDown(key, mods = {}) {
    const k = key.length === 1 ? key.toLowerCase() : key;
    if (mods.ctrl && k === 'z') {
      if (mods.shift) this.redo();
      else this.undo();
      return true;
    }
    if (mods.ctrl && k === 'y') {
      this.redo();
      return true;
    }
    if (mods.ctrl && k === 'a') {
      this.selectAll();
      return true;
    }
    if (mods.ctrl && !mods.shift && this.tool.state === 'idle') {
      if (k === 'c') return this.copy() > 0;
      if (k === 'x') return this.cut() > 0;
      if (k === 'v') return this.paste().length > 0;
      if (k === 'd') {
        // Ctrl+D is the browser's bookmark key: taken even with nothing to duplicate.
        this.duplicate();
        return true;
      }
    }
    if (this.tool.key(key, mods)) {
      this.emit();
      return true;
    }
    if (!mods.ctrl && !mods.alt && this.tool.state === 'idle') {
      for (const [name, shortcut] of Object.entries(TOOLS)) {
        if (k === shortcut) {
          this.setTool(name);
          return true;
        }
      }
    }
    return false;
  }

  // ----- persistence ----------------------------------------------------------------------

  /** The drawing as a JSON document (annotations are saved on their own). */
  toDocument() {
    return {
      version: DOCUMENT_VERSION,
      width: this.width,
      height: this.height,
      layers: this.layers(),
      shapes: this.shapes(),
    };
  }

  /**
   * Replaces the drawing with a saved document, without an undo step. Throws an Error that
   * names the fault when the document is not one this editor wrote.
   * @param {any} doc
   */
  loadDocument(doc) {
    if (!doc || typeof doc !== 'object') throw new Error('drawing: not a JSON object');
    if (doc.version !== DOCUMENT_VERSION) throw new Error(`drawing: unsupported version ${doc.version}`);
    if (!Array.isArray(doc.layers) || !Array.isArray(doc.shapes)) throw new Error('drawing: layers and shapes must be arrays');
    for (const l of doc.layers) {
      if (!l || l.type !== 'layer' || typeof l.id !== 'string' || typeof l.index !== 'number') throw new Error('drawing: bad layer record');
    }
    for (const s of doc.shapes) {
      const err = validateShape(s);
      if (err) throw new Error(`drawing: ${err}`);
    }
    this.tool.cancel();
    const old = [...this.store.all('shape'), ...this.store.all('layer')].map((r) => r.id);
    this.store.transact(() => {
      this.store.remove(old, 'load');
      this.store.put([...doc.layers, ...doc.shapes], 'load');
    }, 'load');
    if (typeof doc.width === 'number' && typeof doc.height === 'number') {
      this.width = doc.width;
      this.height = doc.height;
    }
    this.ensureLayers();
    this.selection = [];
    this.activeLayer = this.layers().filter((l) => !l.sketch).pop()?.id ?? SKETCH_LAYER;
    this.history.clear();
    this.emit();
  }

  /** The drawing as an SVG file: visible layers, the sketch layer left out. @param {{title?: string}} [opts] */
  exportSvg(opts = {}) {
    return exportSvg(this, opts);
  }
}
