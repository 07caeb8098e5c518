// @ts-check
/**
 * Edits of the annotation file (schema version 1, DESIGN.md §2) as pure functions: each
 * takes the annotations and returns new ones, so the editor can record the change as one
 * undo step and the server can check it. Empty entries are dropped, so the file stays as
 * small as what the user said.
 */

/** @typedef {{version: number, view?: string, roll?: number, parts?: Record<string, any>, same_thickness?: string[][], same_depth?: string[][], in_front?: [string, string][], omega?: number}} Annotations */

/** @param {Annotations} a @returns {Annotations} */
function clone(a) {
  return structuredClone(a ?? { version: 1 });
}

/** @param {Annotations} a */
function tidy(a) {
  if (a.parts) {
    for (const [id, p] of Object.entries(a.parts)) if (!p || Object.keys(p).length === 0) delete a.parts[id];
    if (Object.keys(a.parts).length === 0) delete a.parts;
  }
  for (const k of /** @type {const} */ (['same_thickness', 'same_depth', 'in_front'])) {
    if (a[k] && a[k].length === 0) delete a[k];
  }
  return a;
}

/** @param {Annotations} a @param {string} id */
function entry(a, id) {
  a.parts ??= {};
  a.parts[id] ??= {};
  return a.parts[id];
}

/** @param {Annotations} a @param {string} id */
export function partOf(a, id) {
  return a?.parts?.[id] ?? {};
}

/**
 * How an edit writes a default value. Normally a default (role `geometry`, 1 copy, view
 * `front`) is not written, so the file stays as small as what the user said; `explicit`
 * writes it all the same, which is how the user says "not what the model suggests"
 * (a suggested annotation is applied only where the annotations say nothing).
 * @typedef {{explicit?: boolean}} WriteOptions
 */

/**
 * Role of parts; `geometry` is the default and is not written unless `opts.explicit`.
 * @param {Annotations} a @param {string[]} ids @param {'geometry'|'shading'|'ignore'} role @param {WriteOptions} [opts]
 */
export function setRole(a, ids, role, opts = {}) {
  const out = clone(a);
  for (const id of ids) {
    const e = entry(out, id);
    if (role === 'geometry' && !opts.explicit) delete e.role;
    else e.role = role;
  }
  return tidy(out);
}

/**
 * Number of copies (1 is the default, not written unless `opts.explicit`). Instance locks
 * of copies that no longer exist go.
 * @param {Annotations} a @param {string[]} ids @param {number} n @param {WriteOptions} [opts]
 */
export function setCopies(a, ids, n, opts = {}) {
  const out = clone(a);
  const copies = Math.max(1, Math.round(n));
  for (const id of ids) {
    const e = entry(out, id);
    if (copies === 1 && !opts.explicit) delete e.copies;
    else e.copies = copies;
    for (const key of Object.keys(out.parts ?? {})) {
      const m = key.match(/^(.*)@(\d+)$/);
      if (m && m[1] === id && (copies === 1 || Number(m[2]) >= copies)) delete out.parts?.[key];
    }
    // Group members and pairs that name a copy that no longer exists.
    const gone = (/** @type {string} */ m) => {
      const mm = m.match(/^(.*)@(\d+)$/);
      return !!mm && mm[1] === id && (copies === 1 || Number(mm[2]) >= copies);
    };
    for (const k of /** @type {const} */ (['same_thickness', 'same_depth'])) {
      if (out[k]) out[k] = out[k].map((g) => g.filter((m) => !gone(m))).filter((g) => g.length >= 2);
    }
    if (out.in_front) out.in_front = out.in_front.filter(([f, b]) => !gone(f) && !gone(b));
  }
  return tidy(out);
}

/**
 * Locks (a number) or unlocks (null) the thickness or depth of a part or one instance.
 * @param {Annotations} a @param {string} key a part id or an instance id `part@k`
 * @param {'thickness'|'depth'} field @param {number | null} value
 */
export function setLock(a, key, field, value) {
  const out = clone(a);
  const e = entry(out, key);
  if (value === null || value === undefined) delete e[field];
  else e[field] = Number(value.toFixed(4));
  return tidy(out);
}

/**
 * Makes `ids` one same-thickness or same-depth group; members already in another group
 * of that kind leave it (a member is in one group of a kind).
 * @param {Annotations} a @param {'same_thickness'|'same_depth'} kind @param {string[]} ids
 */
export function addGroup(a, kind, ids) {
  const out = clone(a);
  const set = new Set(ids);
  const groups = (out[kind] ?? []).map((g) => g.filter((m) => !set.has(m))).filter((g) => g.length >= 2);
  if (set.size >= 2) groups.push([...set]);
  out[kind] = groups;
  return tidy(out);
}

/** @param {Annotations} a @param {'same_thickness'|'same_depth'|'in_front'} kind @param {number} index */
export function removeAt(a, kind, index) {
  const out = clone(a);
  if (out[kind]) out[kind] = /** @type {any} */ (out[kind]).filter((/** @type {any} */ _, /** @type {number} */ i) => i !== index);
  return tidy(out);
}

/** `front` in front of `back`; a pair the other way round is replaced. */
export function addInFront(/** @type {Annotations} */ a, /** @type {string} */ front, /** @type {string} */ back) {
  const out = clone(a);
  const pairs = (out.in_front ?? []).filter(([f, b]) => !((f === front && b === back) || (f === back && b === front)));
  if (front !== back) pairs.push([front, back]);
  out.in_front = pairs;
  return tidy(out);
}

/**
 * The input view of the clipart: `front` (the default) is not written unless
 * `opts.explicit`; an empty view or null removes it (the guide's own choice).
 * @param {Annotations} a @param {string | null} view @param {WriteOptions} [opts]
 */
export function setView(a, view, opts = {}) {
  const out = clone(a);
  if (!view || (view === 'front' && !opts.explicit)) delete out.view;
  else out.view = view;
  return tidy(out);
}
