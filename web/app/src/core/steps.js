// @ts-check
/**
 * The steps of step-by-step mode, in an order that helps drawing. The server gives the
 * model's instances back to front, one per step (`/api/steps`); that list is made
 * drawable here:
 * - an instance the view does not show (no visible region in the scaffold: a leg behind
 *   the seat seen from the top) is skipped: there is nothing to draw for it;
 * - a *strip* — a band lying across a bigger part, just in front of it (a shadow band
 *   across a leg, the darker end of a rail) — is drawn with its host, in the host's
 *   step, as a designer draws the leg and its shading together. A detail that does not
 *   span its host (a window on a fuselage, a knob on a door) keeps a step of its own.
 * Each step keeps the index of its host in the server's list, which names the scaffold
 * that highlights it (`/api/render?step=K`).
 */

/** @typedef {{x0: number, y0: number, x1: number, y1: number}} Box */
/** @typedef {{id: string, part: string, z: number, d: number}} Instance */
/** @typedef {{ids: string[], server: number}} Step */

/** A strip is at most this share of its host's area (by boxes). */
export const STRIP_AREA = 0.4;
/** A strip spans at least this share of its host's box one way… */
export const STRIP_SPAN = 0.75;
/** …and at most this share the other way. */
export const STRIP_THIN = 0.4;

/** @param {number[]} b @returns {Box} */
function box(b) {
  return { x0: b[0], y0: b[1], x1: b[2], y1: b[3] };
}

/** @param {Box} a */
function area(a) {
  return Math.max(0, a.x1 - a.x0) * Math.max(0, a.y1 - a.y0);
}

/** Is `a` inside `b` (with a tolerance of `tol`)? @param {Box} a @param {Box} b @param {number} tol */
function inside(a, b, tol) {
  return a.x0 >= b.x0 - tol && a.y0 >= b.y0 - tol && a.x1 <= b.x1 + tol && a.y1 <= b.y1 + tol;
}

/** Does box `a` lie across box `h` as a band (spanning it one way, thin the other)? @param {Box} a @param {Box} h */
function isBandAcross(a, h) {
  const aw = a.x1 - a.x0, ah = a.y1 - a.y0, hw = h.x1 - h.x0, hh = h.y1 - h.y0;
  if (!(hw > 0 && hh > 0)) return false;
  return (aw >= STRIP_SPAN * hw && ah <= STRIP_THIN * hh) || (ah >= STRIP_SPAN * hh && aw <= STRIP_THIN * hw);
}

/**
 * The host a strip belongs to, or null: the smallest other instance whose part's box
 * holds the strip's, at least 1/STRIP_AREA times its area, which the strip lies across
 * as a band, and whose slab the strip touches or lies just in front of (within the
 * host's thickness).
 * @param {Instance} inst @param {Instance[]} all @param {Map<string, Box>} boxes @param {number} tol
 * @returns {Instance | null}
 */
export function hostOf(inst, all, boxes, tol) {
  const b = boxes.get(inst.part);
  if (!b) return null;
  /** @type {Instance | null} */
  let best = null;
  let bestArea = Infinity;
  for (const h of all) {
    if (h.id === inst.id || h.part === inst.part) continue;
    const hb = boxes.get(h.part);
    if (!hb || !inside(b, hb, tol)) continue;
    const ha = area(hb);
    if (area(b) > STRIP_AREA * ha || !isBandAcross(b, hb)) continue;
    const front = h.z + h.d / 2, back = h.z - h.d / 2;
    const sFront = inst.z + inst.d / 2, sBack = inst.z - inst.d / 2;
    const gap = Math.max(0, sBack - front, back - sFront);
    // On or just in front of the host: not a part behind it that happens to be smaller.
    if (gap > Math.max(h.d, tol) || sFront < back) continue;
    if (ha < bestArea) {
      bestArea = ha;
      best = h;
    }
  }
  return best;
}

/**
 * The drawing steps.
 * @param {string[][]} serverSteps instance ids, back to front, from `/api/steps`
 * @param {{visible?: Set<string> | null, instances?: Instance[], parts?: {id: string, bbox: number[]}[], size?: number}} info
 *   `visible`: the instances the view shows (null: unknown, keep all); `instances`: the
 *   layout; `parts`: the clipart's parts with their boxes; `size`: the clipart's size
 * @returns {Step[]}
 */
export function planSteps(serverSteps, info = {}) {
  const visible = info.visible ?? null;
  const instances = info.instances ?? [];
  const byId = new Map(instances.map((i) => [i.id, i]));
  const boxes = new Map((info.parts ?? []).map((p) => [p.id, box(p.bbox)]));
  const tol = (info.size ?? 0) * 0.005;
  const shown = (/** @type {string} */ id) => !visible || visible.has(id);
  /** @type {Map<string, string>} strip → host, hosts resolved to the root */
  const hostFor = new Map();
  const present = instances.filter((i) => shown(i.id));
  for (const inst of present) {
    const h = hostOf(inst, present, boxes, tol);
    if (h) hostFor.set(inst.id, h.id);
  }
  const root = (/** @type {string} */ id) => {
    let r = id;
    for (let k = 0; k < 16 && hostFor.has(r); k++) r = /** @type {string} */ (hostFor.get(r));
    return r;
  };
  /** @type {Step[]} */
  const out = [];
  /** @type {Map<string, Step>} */
  const stepOfHost = new Map();
  serverSteps.forEach((ids, k) => {
    for (const id of ids) {
      if (!shown(id)) continue;
      const r = root(id);
      if (r !== id && byId.has(r) && shown(r)) continue;
      let step = stepOfHost.get(id);
      if (!step) {
        step = { ids: [], server: k };
        out.push(step);
      }
      step.ids.push(id);
      stepOfHost.set(id, step);
    }
  });
  // Strips join their host's step, after the host (drawn over it).
  serverSteps.flat().forEach((id) => {
    if (!shown(id)) return;
    const r = root(id);
    if (r === id) return;
    const step = stepOfHost.get(r);
    if (step) step.ids.push(id);
    else out.push({ ids: [id], server: serverSteps.findIndex((s) => s.includes(id)) });
  });
  return out;
}
