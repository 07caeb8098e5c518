// @ts-check
/**
 * The document store: plain records keyed by id, and every change to them as a diff.
 *
 * A record is a JSON object with `id` and `type` (`shape`, `layer`, `annotations`).
 * Records are never mutated in place: an update replaces the record, so a diff can hold
 * the record before and after. A diff is `{added, updated, removed}`:
 * `added[id] = record`, `updated[id] = [before, after]`, `removed[id] = record`.
 * Listeners get every diff with its source (`user`, `undo`, `redo`, `load`), which is how
 * the history records changes and how the app knows what to save or re-solve.
 */

/** @typedef {{id: string, type: string, [k: string]: any}} Rec */
/** @typedef {{added: Record<string, Rec>, updated: Record<string, [Rec, Rec]>, removed: Record<string, Rec>}} Diff */

/** @returns {Diff} */
export function emptyDiff() {
  return { added: {}, updated: {}, removed: {} };
}

/** @param {Diff} d */
export function isEmptyDiff(d) {
  return (
    Object.keys(d.added).length === 0 &&
    Object.keys(d.updated).length === 0 &&
    Object.keys(d.removed).length === 0
  );
}

/** Deep equality of JSON values. */
export function jsonEqual(a, b) {
  if (a === b) return true;
  if (typeof a !== typeof b || a === null || b === null || typeof a !== 'object') return false;
  if (Array.isArray(a) !== Array.isArray(b)) return false;
  const ka = Object.keys(a);
  const kb = Object.keys(b);
  if (ka.length !== kb.length) return false;
  for (const k of ka) if (!jsonEqual(a[k], b[k])) return false;
  return true;
}

/**
 * `first` then `second` as one diff (tldraw's squash): a record added then updated is
 * added with its last value; updated then removed is removed with its first value;
 * removed then added again is an update (or nothing when it came back unchanged).
 * @param {Diff} first @param {Diff} second @returns {Diff}
 */
export function squashDiffs(first, second) {
  const out = {
    added: { ...first.added },
    updated: { ...first.updated },
    removed: { ...first.removed },
  };
  for (const [id, rec] of Object.entries(second.added)) {
    if (id in out.removed) {
      const before = out.removed[id];
      delete out.removed[id];
      if (!jsonEqual(before, rec)) out.updated[id] = [before, rec];
    } else {
      out.added[id] = rec;
    }
  }
  for (const [id, [before, after]] of Object.entries(second.updated)) {
    if (id in out.added) {
      out.added[id] = after;
    } else if (id in out.updated) {
      const first0 = out.updated[id][0];
      if (jsonEqual(first0, after)) delete out.updated[id];
      else out.updated[id] = [first0, after];
    } else {
      out.updated[id] = [before, after];
    }
  }
  for (const [id, rec] of Object.entries(second.removed)) {
    if (id in out.added) {
      delete out.added[id];
    } else if (id in out.updated) {
      out.removed[id] = out.updated[id][0];
      delete out.updated[id];
    } else {
      out.removed[id] = rec;
    }
  }
  return out;
}

/** The diff that undoes `d`. @param {Diff} d @returns {Diff} */
export function reverseDiff(d) {
  /** @type {Record<string, [Rec, Rec]>} */
  const updated = {};
  for (const [id, [before, after]] of Object.entries(d.updated)) updated[id] = [after, before];
  return { added: { ...d.removed }, updated, removed: { ...d.added } };
}

export class Store {
  constructor() {
    /** @type {Map<string, Rec>} */
    this.records = new Map();
    /** @type {Set<(diff: Diff, source: string) => void>} */
    this.listeners = new Set();
    /** @type {Diff | null} */
    this.pending = null;
    this.pendingSource = 'user';
    this.depth = 0;
  }

  /** @param {string} id */
  get(id) {
    return this.records.get(id);
  }

  /** @param {string} [type] @returns {Rec[]} */
  all(type) {
    const out = [];
    for (const r of this.records.values()) if (!type || r.type === type) out.push(r);
    return out;
  }

  /** @param {(diff: Diff, source: string) => void} fn @returns {() => void} */
  listen(fn) {
    this.listeners.add(fn);
    return () => this.listeners.delete(fn);
  }

  /**
   * Runs `fn`; every change made inside reaches the listeners as one diff.
   * @template T @param {() => T} fn @param {string} [source] @returns {T}
   */
  transact(fn, source = 'user') {
    if (this.depth === 0) {
      this.pending = emptyDiff();
      this.pendingSource = source;
    }
    this.depth++;
    try {
      return fn();
    } finally {
      this.depth--;
      if (this.depth === 0) {
        const diff = /** @type {Diff} */ (this.pending);
        this.pending = null;
        if (!isEmptyDiff(diff)) for (const l of [...this.listeners]) l(diff, this.pendingSource);
      }
    }
  }

  /** Adds or replaces records. @param {Rec[]} recs @param {string} [source] */
  put(recs, source = 'user') {
    this.transact(() => {
      const d = emptyDiff();
      for (const rec of recs) {
        if (!rec || typeof rec.id !== 'string' || typeof rec.type !== 'string') {
          throw new Error('a record needs a string id and type');
        }
        const frozen = Object.freeze(structuredClone(rec));
        const before = this.records.get(rec.id);
        if (before && jsonEqual(before, frozen)) continue;
        this.records.set(rec.id, frozen);
        if (before) d.updated[rec.id] = [before, frozen];
        else d.added[rec.id] = frozen;
      }
      this.pending = squashDiffs(/** @type {Diff} */ (this.pending), d);
    }, source);
  }

  /** Updates records by id with a function of the old record. */
  update(/** @type {string[]} */ ids, /** @type {(r: Rec) => Rec} */ fn, source = 'user') {
    const recs = [];
    for (const id of ids) {
      const r = this.records.get(id);
      if (r) recs.push(fn(r));
    }
    this.put(recs, source);
  }

  /** @param {string[]} ids @param {string} [source] */
  remove(ids, source = 'user') {
    this.transact(() => {
      const d = emptyDiff();
      for (const id of ids) {
        const before = this.records.get(id);
        if (!before) continue;
        this.records.delete(id);
        d.removed[id] = before;
      }
      this.pending = squashDiffs(/** @type {Diff} */ (this.pending), d);
    }, source);
  }

  /** Applies a diff (undo and redo use this). @param {Diff} d @param {string} source */
  apply(d, source) {
    this.transact(() => {
      this.remove(Object.keys(d.removed), source);
      this.put([...Object.values(d.added), ...Object.values(d.updated).map(([, a]) => a)], source);
    }, source);
  }
}
