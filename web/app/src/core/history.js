// @ts-check
/**
 * Undo history as recorded diffs with marks (the tldraw idea, written here from scratch).
 *
 * Every user change to the store is squashed into the current entry; `mark(name)` closes
 * it and opens a new one, so one undo reverts everything since the mark before it (a
 * whole drag, not each pointer move). `bail()` reverts the open entry without keeping it
 * for redo: that is how Escape cancels a drag. Changes from undo, redo and loading are not
 * recorded.
 */
import { emptyDiff, isEmptyDiff, jsonEqual, reverseDiff, squashDiffs } from './store.js';

/** The format of a saved history (`History.toJSON`). */
export const HISTORY_FORMAT = 1;
/** The most a saved history takes, in characters of JSON (localStorage holds ~5 MB per site, shared by every project). */
export const MAX_SAVED_CHARS = 1_000_000;

/** @typedef {import('./store.js').Diff} Diff */
/** @typedef {{name: string, diff: Diff}} Entry */

export class History {
  /** @param {import('./store.js').Store} store @param {{limit?: number}} [opts] */
  constructor(store, opts = {}) {
    this.store = store;
    this.limit = opts.limit ?? 500;
    /** @type {Entry[]} */
    this.undos = [];
    /** @type {Entry[]} */
    this.redos = [];
    /** @type {Entry} */
    this.current = { name: 'initial', diff: emptyDiff() };
    /** @type {Set<() => void>} */
    this.listeners = new Set();
    store.listen((diff, source) => {
      if (source !== 'user') return;
      this.current.diff = squashDiffs(this.current.diff, diff);
      if (this.redos.length) this.redos = [];
      this.emit();
    });
  }

  /** Closes the open entry: the next undo stops here. @param {string} name */
  mark(name) {
    if (!isEmptyDiff(this.current.diff)) {
      this.undos.push(this.current);
      if (this.undos.length > this.limit) this.undos.shift();
    }
    this.current = { name, diff: emptyDiff() };
    this.emit();
  }

  /** Reverts the open entry and forgets it (Escape during a drag). */
  bail() {
    const d = this.current.diff;
    this.current = { name: this.current.name, diff: emptyDiff() };
    if (!isEmptyDiff(d)) this.store.apply(reverseDiff(d), 'undo');
    this.emit();
  }

  canUndo() {
    return !isEmptyDiff(this.current.diff) || this.undos.length > 0;
  }

  canRedo() {
    return this.redos.length > 0;
  }

  /** @returns {string | null} the name of the entry undone */
  undo() {
    let entry = this.current;
    if (isEmptyDiff(entry.diff)) {
      const last = this.undos.pop();
      if (!last) return null;
      entry = last;
    }
    this.current = { name: 'after-undo', diff: emptyDiff() };
    this.store.apply(reverseDiff(entry.diff), 'undo');
    this.redos.push(entry);
    this.emit();
    return entry.name;
  }

  /** @returns {string | null} the name of the entry redone */
  redo() {
    const entry = this.redos.pop();
    if (!entry) return null;
    if (!isEmptyDiff(this.current.diff)) this.undos.push(this.current);
    this.store.apply(entry.diff, 'redo');
    this.undos.push(entry);
    this.current = { name: 'after-redo', diff: emptyDiff() };
    this.emit();
    return entry.name;
  }

  clear() {
    this.undos = [];
    this.redos = [];
    this.current = { name: 'initial', diff: emptyDiff() };
    this.emit();
  }

  /**
   * The history as JSON, at most `maxChars` long: the oldest undo steps go first, then the
   * redo steps, so what is kept is what a user reaches first.
   * @param {number} [maxChars]
   */
  toJSON(maxChars = MAX_SAVED_CHARS) {
    const doc = { format: HISTORY_FORMAT, undos: [...this.undos], redos: [...this.redos], current: this.current };
    let text = JSON.stringify(doc);
    while (text.length > maxChars && (doc.undos.length || doc.redos.length)) {
      // Halve what is over rather than one by one: a history is a few hundred steps.
      const over = text.length / maxChars;
      if (doc.undos.length) doc.undos.splice(0, Math.max(1, Math.ceil(doc.undos.length * (1 - 1 / over))));
      else doc.redos.splice(0, Math.max(1, Math.ceil(doc.redos.length * (1 - 1 / over))));
      text = JSON.stringify(doc);
    }
    if (text.length > maxChars) doc.current = { name: doc.current.name, diff: emptyDiff() };
    return doc;
  }

  /**
   * Takes back a history saved by `toJSON` — only if it leads to what the store holds now
   * (its last change of every record is the record as it is; the next redo starts from
   * it). A history of another state (the drawing saved later than the history, a file
   * changed outside the app) could undo into nonsense, so it is refused and the history
   * stays empty. Returns whether it was taken.
   * @param {any} saved @param {{adopt?: string[]}} [opts] records the store may lag behind on
   */
  restore(saved, opts = {}) {
    if (!saved || saved.format !== HISTORY_FORMAT || !Array.isArray(saved.undos) || !Array.isArray(saved.redos) || !validEntry(saved.current)) return false;
    if (!saved.undos.every(validEntry) || !saved.redos.every(validEntry)) return false;
    let net = emptyDiff();
    for (const e of [...saved.undos, saved.current]) net = squashDiffs(net, e.diff);
    // Records in `adopt` may be behind the history: the annotations of a change the
    // server refused were never saved, so the reload brought the previous ones. The
    // history's own are put back (source `restore`, which the app sends on).
    // Only a record the history passed through: a record changed elsewhere since (a
    // file edited by hand) is not the history's to overwrite.
    const adopt = new Set(opts.adopt ?? []);
    /** @type {import('./store.js').Rec[]} */
    const adopted = [];
    const entries = [...saved.undos, saved.current];
    for (const id of adopt) {
      const rec = net.added[id] ?? net.updated[id]?.[1];
      const now = this.store.get(id) ?? null;
      if (!rec || jsonEqual(now, rec)) continue;
      const passed = entries.some((/** @type {Entry} */ e) => {
        const before = e.diff.updated[id]?.[0] ?? e.diff.removed[id] ?? (id in e.diff.added ? null : undefined);
        return before !== undefined && jsonEqual(before, now);
      });
      if (!passed) return false;
      adopted.push(rec);
    }
    const rest = (/** @type {Diff} */ d) => ({
      added: Object.fromEntries(Object.entries(d.added).filter(([id]) => !adopt.has(id))),
      updated: Object.fromEntries(Object.entries(d.updated).filter(([id]) => !adopt.has(id))),
      removed: Object.fromEntries(Object.entries(d.removed).filter(([id]) => !adopt.has(id))),
    });
    if (!this.holds(adopt.size ? rest(net) : net, 'after')) return false;
    const next = saved.redos[saved.redos.length - 1];
    if (next && !adopted.length && !this.holds(next.diff, 'before')) return false;
    if (adopted.length) this.store.put(adopted, 'restore');
    this.undos = saved.undos.slice(-this.limit);
    this.redos = saved.redos;
    this.current = saved.current;
    this.emit();
    return true;
  }

  /**
   * Whether the store holds one side of a diff: `after` (the diff was the last thing done)
   * or `before` (the diff can be applied now).
   * @param {Diff} d @param {'before' | 'after'} side
   */
  holds(d, side) {
    const has = (/** @type {string} */ id, /** @type {any} */ rec) => jsonEqual(this.store.get(id) ?? null, rec);
    const [present, absent] = side === 'after' ? [d.added, d.removed] : [d.removed, d.added];
    for (const [id, rec] of Object.entries(present)) if (!has(id, rec)) return false;
    for (const id of Object.keys(absent)) if (this.store.get(id)) return false;
    for (const [id, pair] of Object.entries(d.updated)) if (!has(id, pair[side === 'after' ? 1 : 0])) return false;
    return true;
  }

  /** @param {() => void} fn */
  listen(fn) {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  emit() {
    for (const l of [...this.listeners]) l();
  }
}

/** @param {any} e */
function validEntry(e) {
  const d = e?.diff;
  return !!e && typeof e.name === 'string' && !!d && typeof d === 'object' &&
    ['added', 'updated', 'removed'].every((k) => d[k] && typeof d[k] === 'object' && !Array.isArray(d[k]));
}

/**
 * The storage key of a clipart's history: one per project folder and clipart, so that
 * two projects (or two cliparts of one) never undo into each other.
 * @param {string} folder @param {string} file
 */
export function historyKey(folder, file) {
  return `clipflip.history:${folder}:${file}`;
}

/**
 * Keeps `history` in `storage` under `key` (a moment after each change, and at `save()`),
 * so undo and redo survive a reload. A storage that is full or refuses gets a smaller
 * history, then none; the app works on without.
 * @param {History} history @param {Pick<Storage, 'getItem' | 'setItem' | 'removeItem'>} storage @param {string} key
 * @param {{delay?: number, maxChars?: number}} [opts]
 */
export function persistHistory(history, storage, key, opts = {}) {
  const delay = opts.delay ?? 300;
  let max = opts.maxChars ?? MAX_SAVED_CHARS;
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let timer;
  const save = () => {
    clearTimeout(timer);
    timer = undefined;
    for (;;) {
      try {
        storage.setItem(key, JSON.stringify(history.toJSON(max)));
        return true;
      } catch {
        // Over the quota: keep less, down to nothing.
        if (max < 1000) {
          try { storage.removeItem(key); } catch { /* nothing to do */ }
          return false;
        }
        max = Math.floor(max / 4);
      }
    }
  };
  const stop = history.listen(() => {
    clearTimeout(timer);
    timer = setTimeout(save, delay);
  });
  return {
    save,
    /** Whether a change waits to be saved. */
    pending: () => timer !== undefined,
    dispose() {
      clearTimeout(timer);
      stop();
    },
  };
}

/**
 * Takes back the history saved under `key`, if it leads to what the store holds now.
 * @param {History} history @param {Pick<Storage, 'getItem'>} storage @param {string} key @param {{adopt?: string[]}} [opts]
 */
export function restoreHistory(history, storage, key, opts = {}) {
  try {
    const text = storage.getItem(key);
    return text ? history.restore(JSON.parse(text), opts) : false;
  } catch {
    return false;
  }
}
