import { test } from 'node:test';
import assert from 'node:assert/strict';
import { drawnAs, strokeSummary } from '../../app/src/core/strokes.js';

test('the inspector says what a part was drawn as and its outline', () => {
  assert.equal(drawnAs({ source: 'fill', outline: null }), 'its fill');
  assert.equal(drawnAs({ source: 'fill', outline: { color: '#000000', width: 2 } }), 'its fill; outlined #000000 2');
  assert.equal(drawnAs({ source: 'fill+stroke', outline: null }), 'its fill, widened by its own stroke');
  assert.equal(drawnAs({ source: 'stroke' }), 'a stroke: a rod, as deep as it is wide');
});

test('the strokes summary counts what the strokes became, and is empty without strokes', () => {
  assert.equal(strokeSummary([]), '');
  const s = strokeSummary([{ role: 'part' }, { role: 'outline' }, { role: 'outline' }, { role: 'dropped' }]);
  assert.equal(s, 'Strokes: 1 became parts (rods); 2 are outline layers: the outline style of the parts they trace.');
  assert.equal(strokeSummary([{ role: 'widens' }]), 'Strokes: 1 widen their own fills.');
});
