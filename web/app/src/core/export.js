// @ts-check
/**
 * The drawing as a standalone SVG: one `<g>` per visible drawing layer (Inkscape reads
 * them as layers), bottom to top, each shape as the element the canvas shows. The sketch
 * layer is a construction aid and is left out, like the scaffold under it.
 */
import { toSvgElement } from './shapes.js';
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

/** @param {import('./editor.js').Editor} editor @param {{title?: string}} opts */
export function exportSvg(editor, opts) {
  const w = fmt(editor.width), h = fmt(editor.height);
  const lines = [
    '<?xml version="1.0" encoding="UTF-8"?>',
    `<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}">`,
  ];
  if (opts.title) lines.push(`  <title>${escapeXml(opts.title)}</title>`);
  const shapes = editor.shapes();
  for (const layer of editor.layers()) {
    if (layer.sketch || !layer.visible) continue;
    const id = layer.id.replace(/[^A-Za-z0-9_-]/g, '-');
    lines.push(`  <g id="${escapeXml(id)}" inkscape:groupmode="layer" inkscape:label="${escapeXml(layer.name)}">`);
    for (const s of shapes) if (s.layer === layer.id) lines.push(`    ${elementXml(toSvgElement(s))}`);
    lines.push('  </g>');
  }
  lines.push('</svg>', '');
  return lines.join('\n');
}
