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
import { emptyDiff, isEmptyDiff, reverseDiff, squashDiffs } from './store.js';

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

  /** @param {() => void} fn */
  listen(fn) {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  emit() {
    for (const l of [...this.listeners]) l();
  }
}
