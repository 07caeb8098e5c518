// @ts-check
/**
 * The drawing as a standalone SVG: one `<g>` per visible drawing layer (Inkscape reads
 * them as layers), bottom to top, each shape as the element the canvas shows. The sketch
 * layer is a construction aid and is left out, like the scaffold under it.
 */
import { toSvgElement, transformShape } from './shapes.js';
import { fmt } from './geometry.js';

/** @param {string} s */
export function escapeXml(s) {
  return s.replace(/[<>&"']/g, (c) => /** @type {Record<string, string>} */ ({ '<': '&lt;', '>': '&gt;', '&': '&amp;', '"': '&quot;', "'": '&apos;' })[c]);
}

/** @param {{tag: string, attrs: Record<string, string>}} el */
export function elementXml(el) {
  const attrs = Object.entries(el.attrs).map(([k, v]) => ` ${k}="${escapeXml(v)}"`).join('');
  return `<${el.tag}${attrs}/>`;
}

/**
 * The map from document units to the clipart's (the editor's `frame`): the drawing is
 * kept at a comfortable size (512 on its longer side) but exported in the units of the
 * clipart it redraws, so that it has the same viewBox and lays over it 1:1.
 * @param {import('./editor.js').Editor} editor
 */
export function exportMap(editor) {
  const f = editor.frame;
  if (!f || !(f.w > 0) || !(f.h > 0)) return null;
  const sx = f.w / editor.width, sy = f.h / editor.height;
  return { ax: f.x, ay: f.y, sx, sy, stroke: Math.sqrt(sx * sy) };
}

/** Decimals that keep about a ten-thousandth of the document's size (0.01 units of a 512 drawing, 0.001 of a 36-unit emoji). @param {number} size */
function digitsFor(size) {
  return Math.max(2, Math.min(6, Math.ceil(Math.log10(10000 / Math.max(size, 1e-9)))));
}

/** @param {import('./editor.js').Editor} editor @param {{title?: string}} opts */
export function exportSvg(editor, opts) {
  const m = exportMap(editor);
  const f = editor.frame;
  const vb = m && f ? [f.x, f.y, f.w, f.h] : [0, 0, editor.width, editor.height];
  const digits = digitsFor(Math.max(vb[2], vb[3]));
  const n = (/** @type {number} */ v) => fmt(v, digits);
  const w = m && f ? n(f.width || f.w) : n(editor.width);
  const h = m && f ? n(f.height || f.h) : n(editor.height);
  const lines = [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="${w}" height="${h}" viewBox="${vb.map(n).join(' ')}">`,
  ];
  /** @param {import('./store.js').Rec} s */
  const inUnits = (s) => {
    if (!m) return s;
    const t = transformShape(s, m);
    return { ...t, style: { ...t.style, strokeWidth: (s.style?.strokeWidth ?? 1) * m.stroke } };
  };
  if (opts.title) lines.push(`  <title>${escapeXml(opts.title)}</title>`);
  const shapes = editor.shapes();
  for (const layer of editor.layers()) {
    if (layer.sketch || !layer.visible) continue;
    const id = layer.id.replace(/[^A-Za-z0-9_-]/g, '-');
    lines.push(`  <g id="${escapeXml(id)}" inkscape:groupmode="layer" inkscape:label="${escapeXml(layer.name)}">`);
    for (const s of shapes) if (s.layer === layer.id) lines.push(`    ${elementXml(toSvgElement(inUnits(s), digits))}`);
    lines.push('  </g>');
  }
  lines.push('</svg>', '');
  return lines.join('\n');
}
