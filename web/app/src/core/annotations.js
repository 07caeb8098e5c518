// @ts-check
/**
 * Edits of the annotation file (schema version 2, DESIGN.md §2) as pure functions: each
 * takes the annotations and returns new ones, so the editor can record the change as one
 * undo step and the server can check it. Empty entries are dropped, so the file stays as
 * small as what the user said.
 *
 * Every edit writes version 2. A version 1 file keeps its meaning when it becomes version
 * 2: the only rule that differs is a depth lock on a bare part id of a part with copies
 * (version 1: every copy at that depth; version 2: an error asking for the instance), and
 * such a lock is rewritten as one lock per copy (`leg@0`, `leg@1`…).
 */

/** The schema version the app writes. */
export const VERSION = 2;

/** @typedef {{version: number, view?: string, roll?: number, parts?: Record<string, any>, same_thickness?: string[][], same_depth?: string[][], in_front?: [string, string][], unordered?: [string, string][], omega?: number}} Annotations */

/** @param {Annotations} a @returns {Annotations} */
function clone(a) {
  const out = structuredClone(a ?? { version: VERSION });
  if ((out.version ?? 1) < 2) {
    // A v1 depth lock on a part with copies held every copy: say so copy by copy.
    for (const [id, p] of Object.entries(out.parts ?? {})) {
      if (p && p.depth !== undefined && (p.copies ?? 1) > 1 && !id.includes('@')) {
        for (let k = 0; k < p.copies; k++) {
          const key = `${id}@${k}`;
          out.parts[key] = { ...out.parts[key], depth: out.parts[key]?.depth ?? p.depth };
        }
        delete p.depth;
      }
    }
  }
  out.version = VERSION;
  return out;
}

/** @param {Annotations} a */
function tidy(a) {
  if (a.parts) {
    for (const [id, p] of Object.entries(a.parts)) if (!p || Object.keys(p).length === 0) delete a.parts[id];
    if (Object.keys(a.parts).length === 0) delete a.parts;
  }
  for (const k of /** @type {const} */ (['same_thickness', 'same_depth', 'in_front', 'unordered'])) {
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
 * of copies that no longer exist go. A lock belongs to the instance where it was set: a
 * depth locked while the part was one object stays with the front copy (`id@0`) when it
 * gets copies, and the front copy's depth lock goes back to the part when it has one.
 * @param {Annotations} a @param {string[]} ids @param {number} n @param {WriteOptions} [opts]
 */
export function setCopies(a, ids, n, opts = {}) {
  const out = clone(a);
  const copies = Math.max(1, Math.round(n));
  for (const id of ids) {
    const e = entry(out, id);
    const front = `${id}@0`;
    if (copies > 1 && e.depth !== undefined) {
      out.parts = out.parts ?? {};
      out.parts[front] = { ...out.parts[front], depth: e.depth };
      delete e.depth;
    } else if (copies === 1 && out.parts?.[front]?.depth !== undefined) {
      e.depth = out.parts[front].depth;
    }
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
 * The key a lock of instance `instance` of part `part` is written under: the part id for a
 * single object, the instance id (`leg@1`) for a copy — never the bare id of a part with
 * copies, whose copies stand one behind the other.
 * @param {Annotations} a @param {string} part @param {number} [copy]
 */
export function lockKey(a, part, copy = 0) {
  const copies = partOf(a, part).copies ?? 1;
  return copies > 1 ? `${part}@${copy}` : part;
}

/**
 * Names a part (a `label`, version 2); an empty or blank name removes it.
 * @param {Annotations} a @param {string} id @param {string | null} label
 */
export function setLabel(a, id, label) {
  const out = clone(a);
  const e = entry(out, id);
  const text = (label ?? '').replace(/\s+/g, ' ').trim().slice(0, 80);
  if (text) e.label = text;
  else delete e.label;
  return tidy(out);
}

/**
 * The shape of parts across their slabs (`profile`): `flat`, `bevel`, `round` or a bevel
 * object `{bevel: r}`; `null` removes it, so the guide's suggestion applies again.
 * @param {Annotations} a @param {string[]} ids @param {string | {bevel: number} | null} profile
 */
export function setProfile(a, ids, profile) {
  const out = clone(a);
  for (const id of ids) {
    const e = entry(out, id);
    if (profile === null) delete e.profile;
    else e.profile = profile;
  }
  return tidy(out);
}

/** The user's name of a part, else its id. @param {Annotations} a @param {string} id */
export function labelOf(a, id) {
  return partOf(a, id).label ?? id;
}

/**
 * How a designer reads a part or instance id: `Leg (copy 2)` for `leg@1` of a labelled
 * part, the label or id otherwise.
 * @param {Annotations} a @param {string} id
 */
export function displayName(a, id) {
  const m = id.match(/^(.*)@(\d+)$/);
  if (m && !partOf(a, id).label && (partOf(a, m[1]).copies ?? 1) > 1) return `${labelOf(a, m[1])} (copy ${Number(m[2]) + 1})`;
  return labelOf(a, id);
}

/**
 * Drops the default paint-order pair of two overlapping parts (`unordered`), or brings it
 * back (`on` false). An `in_front` pair of the two goes: the user says "no order".
 * @param {Annotations} a @param {string} x @param {string} y @param {boolean} [on]
 */
export function setUnordered(a, x, y, on = true) {
  const out = clone(a);
  const same = (/** @type {string[]} */ [p, q]) => (p === x && q === y) || (p === y && q === x);
  out.unordered = (out.unordered ?? []).filter((p) => !same(p));
  if (on) {
    out.unordered.push([x, y]);
    if (out.in_front) out.in_front = out.in_front.filter((p) => !same(p));
  }
  return tidy(out);
}

/**
 * Back to the paint order for two parts: their `in_front` and `unordered` entries go.
 * @param {Annotations} a @param {string} x @param {string} y
 */
export function restorePaintOrder(a, x, y) {
  const out = clone(a);
  const same = (/** @type {string[]} */ [p, q]) => (p === x && q === y) || (p === y && q === x);
  if (out.in_front) out.in_front = out.in_front.filter((p) => !same(p));
  if (out.unordered) out.unordered = out.unordered.filter((p) => !same(p));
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

/** @param {Annotations} a @param {'same_thickness'|'same_depth'|'in_front'|'unordered'} kind @param {number} index */
export function removeAt(a, kind, index) {
  const out = clone(a);
  if (out[kind]) out[kind] = /** @type {any} */ (out[kind]).filter((/** @type {any} */ _, /** @type {number} */ i) => i !== index);
  return tidy(out);
}

/** `front` in front of `back`; a pair the other way round is replaced, and so is an `unordered` entry of the two. */
export function addInFront(/** @type {Annotations} */ a, /** @type {string} */ front, /** @type {string} */ back) {
  const out = clone(a);
  const same = (/** @type {string[]} */ [f, b]) => (f === front && b === back) || (f === back && b === front);
  const pairs = (out.in_front ?? []).filter((p) => !same(p));
  if (front !== back) pairs.push([front, back]);
  out.in_front = pairs;
  if (out.unordered) out.unordered = out.unordered.filter((p) => !same(p));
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

/**
 * A message with the parts it quotes (`` `id` ``, `` `id@k` ``) named as the user named
 * them: the server's messages name ids, which a label replaces where there is one.
 * @param {Annotations} a @param {string} message
 */
export function withLabels(a, message) {
  return String(message ?? '').replace(/`([^`]+)`/g, (whole, id) => {
    const base = id.replace(/@\d+$/, '');
    return partOf(a, base).label || partOf(a, id).label ? `\`${displayName(a, id)}\`` : whole;
  });
}
