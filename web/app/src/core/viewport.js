// @ts-check
/**
 * The canvas's camera as a viewBox over the document: zoom about a point (the wheel,
 * a pinch), pan, zoom to fit. Plain data, no DOM, so the unit tests check it.
 */

/** @typedef {{x: number, y: number, w: number, h: number}} ViewBox */

/** The zoom range, as the document's size over the view's. */
export const MIN_ZOOM = 0.1;
export const MAX_ZOOM = 64;

/**
 * The document (`W`×`H`) framed with a margin: zoom 1.
 * @param {number} W @param {number} H @param {number} [margin] share of the longer side
 * @returns {ViewBox}
 */
export function fitView(W, H, margin = 0.03) {
  const m = Math.max(W, H) * margin;
  return { x: -m, y: -m, w: W + 2 * m, h: H + 2 * m };
}

/** The zoom of `vb` relative to the fitted view `fit`. @param {ViewBox} vb @param {ViewBox} fit */
export function zoomOf(vb, fit) {
  return fit.w / vb.w;
}

/**
 * `vb` zoomed by `factor` (> 1 zooms in) about the document point `p`, which stays
 * where it is on screen; the zoom is kept within MIN_ZOOM…MAX_ZOOM of `fit`.
 * @param {ViewBox} vb @param {[number, number]} p @param {number} factor @param {ViewBox} fit @returns {ViewBox}
 */
export function zoomAbout(vb, p, factor, fit) {
  const z = Math.min(MAX_ZOOM, Math.max(MIN_ZOOM, zoomOf(vb, fit) * factor));
  const f = z / zoomOf(vb, fit);
  const w = vb.w / f, h = vb.h / f;
  return { x: p[0] - (p[0] - vb.x) / f, y: p[1] - (p[1] - vb.y) / f, w, h };
}

/** `vb` moved so that the document moves by (dx, dy) document units. @param {ViewBox} vb @param {number} dx @param {number} dy */
export function panBy(vb, dx, dy) {
  return { ...vb, x: vb.x - dx, y: vb.y - dy };
}

/** The wheel's zoom factor for a wheel delta in pixels (a notch is about 100). @param {number} deltaY */
export function wheelFactor(deltaY) {
  return Math.exp(-Math.max(-300, Math.min(300, deltaY)) * 0.002);
}
