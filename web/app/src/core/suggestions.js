// @ts-check
/**
 * Suggested annotations: what the learned guide would annotate where the user has not
 * (`suggestions` of `POST /api/build`). The server applies a suggestion only where the
 * annotations say nothing about its key, so accepting one writes its value explicitly
 * and rejecting one writes the opposite explicitly (role `geometry`, 1 copy, view
 * `front`); either way the key is then the user's and the suggestion goes. The functions
 * here are pure: the editor records the change as one undo step.
 */
import * as A from './annotations.js';

/** @typedef {import('./annotations.js').Annotations} Annotations */
/**
 * One suggestion as the server sends it.
 * @typedef {{part?: string, key: 'role' | 'copies' | 'view', value: any, confidence: number, source?: string, applied?: boolean}} Suggestion
 */
/** @typedef {'accept' | 'reject'} Choice */
/** @typedef {{x0: number, y0: number, x1: number, y1: number}} Box */

/** The view names of the annotation schema; `side` is `right`. @param {string | undefined} v */
function viewName(v) {
  return v === 'side' ? 'right' : v;
}

/** A stable key of a suggestion (its part and key), for rows and look-ups. @param {Suggestion} s */
export function keyOf(s) {
  return `${s.part ?? ''}#${s.key}`;
}

/** The confidence as a whole percentage: `87%`. @param {number} confidence */
export function percent(confidence) {
  const p = Number.isFinite(confidence) ? Math.round(Math.max(0, Math.min(1, confidence)) * 100) : 0;
  return `${p}%`;
}

/** Whether the annotations already say what the suggestion is about. @param {Annotations} a @param {Suggestion} s */
export function said(a, s) {
  if (s.key === 'view') return a?.view !== undefined && a?.view !== null;
  if (!s.part) return false;
  return A.partOf(a, s.part)[s.key] !== undefined;
}

/**
 * The suggestions still open: those about keys the annotations leave unset (after an
 * accept or a reject, the row goes at once, before the next build confirms it).
 * @param {Suggestion[] | null | undefined} suggestions @param {Annotations} a @returns {Suggestion[]}
 */
export function open(suggestions, a) {
  return (suggestions ?? []).filter((s) => s && (s.key === 'view' || s.part) && !said(a, s));
}

/** The open suggestion about `key` of `part` (of the view when `part` is null). @param {Suggestion[]} suggestions @param {Annotations} a @param {string | null} part @param {Suggestion['key']} key */
export function find(suggestions, a, part, key) {
  return open(suggestions, a).find((s) => s.key === key && (key === 'view' || s.part === part)) ?? null;
}

/** Relative luminance of a `#rgb` / `#rrggbb` colour, or null. @param {string | null | undefined} c */
export function luminance(c) {
  const m = /^#([0-9a-f]{3}|[0-9a-f]{6})$/i.exec(String(c ?? '').trim());
  if (!m) return null;
  const hex = m[1].length === 3 ? [...m[1]].map((d) => d + d).join('') : m[1];
  const [r, g, b] = [0, 2, 4].map((i) => {
    const v = parseInt(hex.slice(i, i + 2), 16) / 255;
    return v <= 0.04045 ? v / 12.92 : ((v + 0.055) / 1.055) ** 2.4;
  });
  return 0.2126 * r + 0.7152 * g + 0.0722 * b;
}

/**
 * What kind of shading a part is, from its fill against the fill it is painted over: a
 * lighter part is a highlight, a darker one a shadow; null when either is unknown.
 * @param {string | null | undefined} fill @param {string | null | undefined} under
 * @returns {'highlight' | 'shadow' | null}
 */
export function shadeKind(fill, under) {
  const a = luminance(fill);
  const b = luminance(under);
  if (a === null || b === null || Math.abs(a - b) < 1e-3) return null;
  return a > b ? 'highlight' : 'shadow';
}

/**
 * The fill a part is painted over: that of the top-most part before it (parts are in
 * paint order) whose box holds the centre of its box.
 * @param {{id: string, fill?: string | null}[]} parts @param {string} id @param {Map<string, Box>} boxes
 * @returns {string | null}
 */
export function fillUnder(parts, id, boxes) {
  const i = parts.findIndex((p) => p.id === id);
  const box = boxes.get(id);
  if (i < 0 || !box) return null;
  const cx = (box.x0 + box.x1) / 2;
  const cy = (box.y0 + box.y1) / 2;
  for (let j = i - 1; j >= 0; j--) {
    const b = boxes.get(parts[j].id);
    if (!b || !parts[j].fill || parts[j].fill === 'none') continue;
    if (cx >= b.x0 && cx <= b.x1 && cy >= b.y0 && cy <= b.y1) return /** @type {string} */ (parts[j].fill);
  }
  return null;
}

/**
 * What the suggestion says, in a designer's words: `shading (highlight)`, `2 copies`,
 * `drawn from the right`.
 * @param {Suggestion} s @param {{shade?: 'highlight' | 'shadow' | null}} [opts]
 */
export function describe(s, opts = {}) {
  switch (s.key) {
    case 'role':
      if (s.value === 'shading') return opts.shade ? `shading (${opts.shade})` : 'shading (highlight or shadow)';
      if (s.value === 'ignore') return 'ignored';
      return 'a solid part';
    case 'copies': {
      const n = Number(s.value);
      return n === 1 ? '1 copy' : `${n} copies`;
    }
    case 'view':
      return `drawn from the ${viewName(s.value)}`;
    default:
      return `${/** @type {any} */ (s).key}: ${/** @type {any} */ (s).value}`;
  }
}

/** A sentence on what accepting the suggestion does (the row's tooltip). @param {Suggestion} s */
export function explain(s) {
  switch (s.key) {
    case 'role':
      return s.value === 'shading'
        ? `${s.part} looks like a highlight, shadow band or glint: it is left out of the 3D model`
        : `${s.part} is suggested ${s.value}`;
    case 'copies':
      return `${s.part} stands for ${s.value} identical objects, one behind the other (like the far wheel of a car drawn from the side)`;
    case 'view':
      return `The clipart looks drawn from the ${viewName(s.value)}: the 3D model is built for that view`;
    default:
      return '';
  }
}

/** Whether rejecting the suggestion writes anything (a suggested front view has no opposite). @param {Suggestion} s */
export function rejectable(s) {
  if (s.key === 'view') return viewName(s.value) !== 'front';
  if (s.key === 'copies') return Number(s.value) !== 1;
  if (s.key === 'role') return s.value !== 'geometry';
  return false;
}

/**
 * The annotations after accepting or rejecting a suggestion, and the undo step's name;
 * null when there is nothing to write (rejecting a suggested front view leaves it).
 * Accepting writes the suggested value explicitly; rejecting writes the opposite
 * explicitly: role `geometry`, 1 copy, view `front`.
 * @param {Annotations} a @param {Suggestion} s @param {Choice} choice
 * @returns {{annotations: Annotations, name: string} | null}
 */
export function decide(a, s, choice) {
  const explicit = { explicit: true };
  const name = `${choice} ${describe(s)}${s.part ? ` for ${s.part}` : ''}`;
  if (choice === 'reject' && !rejectable(s)) return null;
  if (s.key === 'view') {
    const v = choice === 'accept' ? viewName(s.value) : 'front';
    return { annotations: A.setView(a, v, explicit), name };
  }
  if (!s.part) return null;
  if (s.key === 'role') {
    const role = choice === 'accept' ? s.value : 'geometry';
    if (!['geometry', 'shading', 'ignore'].includes(role)) return null;
    return { annotations: A.setRole(a, [s.part], role, explicit), name };
  }
  if (s.key === 'copies') {
    const n = choice === 'accept' ? Number(s.value) : 1;
    if (!Number.isFinite(n) || n < 1) return null;
    return { annotations: A.setCopies(a, [s.part], n, explicit), name };
  }
  return null;
}

/**
 * Per part, what its open suggestions say, each with whether the last build used it
 * (the reference area marks suggested shading and copies with these).
 * @param {Suggestion[] | null | undefined} suggestions @param {Annotations} a
 * @returns {Map<string, {role?: {value: string, applied: boolean}, copies?: {value: number, applied: boolean}}>}
 */
export function byPart(suggestions, a) {
  /** @type {Map<string, {role?: {value: string, applied: boolean}, copies?: {value: number, applied: boolean}}>} */
  const out = new Map();
  for (const s of open(suggestions, a)) {
    if (!s.part || s.key === 'view') continue;
    const e = out.get(s.part) ?? {};
    const applied = s.applied !== false;
    if (s.key === 'role') e.role = { value: String(s.value), applied };
    if (s.key === 'copies') e.copies = { value: Number(s.value), applied };
    out.set(s.part, e);
  }
  return out;
}
