// @ts-check
/** Small DOM helpers. */

export const SVG_NS = 'http://www.w3.org/2000/svg';

/**
 * An element with attributes and children. `on*` functions become listeners.
 * @param {string} tag @param {Record<string, any>} [attrs] @param {(Node | string | null | undefined | false)[]} [children]
 * @returns {HTMLElement}
 */
export function h(tag, attrs = {}, children = []) {
  const el = document.createElement(tag);
  setAttrs(el, attrs);
  for (const c of children) if (c !== null && c !== undefined && c !== false) el.append(c);
  return el;
}

/** @param {string} tag @param {Record<string, any>} [attrs] @returns {SVGElement} */
export function s(tag, attrs = {}) {
  const el = /** @type {SVGElement} */ (document.createElementNS(SVG_NS, tag));
  setAttrs(el, attrs);
  return el;
}

/** @param {Element} el @param {Record<string, any>} attrs */
export function setAttrs(el, attrs) {
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k.startsWith('on') && typeof v === 'function') el.addEventListener(k.slice(2), v);
    else if (k === 'text') el.textContent = String(v);
    // Styles through the CSSOM: the app's content policy refuses style attributes.
    else if (k === 'style' && typeof v === 'object') Object.assign(/** @type {HTMLElement} */ (el).style, v);
    else el.setAttribute(k, v === true ? '' : String(v));
  }
}

/** The point of a pointer event in an SVG element's user units. @param {SVGSVGElement} svg @param {{clientX: number, clientY: number}} e @returns {[number, number]} */
export function svgPoint(svg, e) {
  const m = svg.getScreenCTM();
  if (!m) return [0, 0];
  const p = new DOMPoint(e.clientX, e.clientY).matrixTransform(m.inverse());
  return [p.x, p.y];
}

/** User units per screen pixel of an SVG element. @param {SVGSVGElement} svg */
export function unitsPerPixel(svg) {
  const m = svg.getScreenCTM();
  return m && m.a ? 1 / m.a : 1;
}

/** Calls `fn` once per animation frame at most. @param {() => void} fn */
export function frameThrottle(fn) {
  let queued = false;
  return () => {
    if (queued) return;
    queued = true;
    requestAnimationFrame(() => {
      queued = false;
      fn();
    });
  };
}
