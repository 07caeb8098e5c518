// @ts-check
/**
 * What the clipart's strokes became, in words: every stroke of the clipart is drawing
 * (stage 1): a stroke that traces no fill is a part of its own (a rod), a filled path's own
 * stroke widens it, and a line layer over fills is the outline style of the parts it
 * traces (drawn on the model's visible edges in every view).
 */
/**
 * What a part was made of, as the inspector says it: its fill, its fill widened by its
 * own stroke, or a stroke (a rod), and the stroke its outlines are drawn with.
 * @param {any} p a part of /api/parts
 */
export function drawnAs(p) {
  const what = p.source === 'stroke' ? 'a stroke: a rod, as deep as it is wide'
    : p.source === 'fill+stroke' ? 'its fill, widened by its own stroke'
    : 'its fill';
  return p.outline ? `${what}; outlined ${p.outline.color} ${p.outline.width}` : what;
}

/**
 * One line on what the clipart's strokes became, or '' when it has none.
 * @param {{ role: string }[]} strokes the `strokes` of /api/parts
 */
export function strokeSummary(strokes) {
  const n = (/** @type {string} */ role) => strokes.filter((s) => s.role === role).length;
  const said = [
    [n('part'), 'became parts (rods)'],
    [n('outline'), 'are outline layers: the outline style of the parts they trace'],
    [n('widens'), 'widen their own fills'],
  ].filter(([k]) => Number(k) > 0).map(([k, t]) => `${k} ${t}`);
  return said.length ? `Strokes: ${said.join('; ')}.` : '';
}
