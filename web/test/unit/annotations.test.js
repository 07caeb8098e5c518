import { test } from 'node:test';
import assert from 'node:assert/strict';
import { setRole, setCopies, setLock, addGroup, removeAt, addInFront, setView, lockKey, setLabel, labelOf, displayName, setUnordered, restorePaintOrder, withLabels, setProfile } from '../../app/src/core/annotations.js';

test('role and copies are written only when not the default', () => {
  let a = { version: 1 };
  a = setRole(a, ['seat', 'leg'], 'shading');
  assert.deepEqual(a.parts, { seat: { role: 'shading' }, leg: { role: 'shading' } });
  a = setRole(a, ['seat'], 'geometry');
  assert.deepEqual(a.parts, { leg: { role: 'shading' } });
  a = setCopies(a, ['leg'], 2);
  assert.equal(a.parts.leg.copies, 2);
  a = setCopies(a, ['leg'], 1);
  assert.deepEqual(a.parts, { leg: { role: 'shading' } });
  a = setRole(a, ['leg'], 'geometry');
  assert.deepEqual(a, { version: 2 }, 'edits write schema version 2');
});

test('fewer copies drop the locks, groups and pairs of copies that are gone', () => {
  let a = { version: 1 };
  a = setCopies(a, ['leg'], 3);
  a = setLock(a, 'leg@2', 'depth', -4);
  a = setLock(a, 'leg@0', 'depth', 4);
  a = addGroup(a, 'same_depth', ['leg@2', 'seat']);
  a = addInFront(a, 'leg@2', 'seat');
  a = setCopies(a, ['leg'], 2);
  assert.deepEqual(a.parts, { leg: { copies: 2 }, 'leg@0': { depth: 4 } });
  assert.equal(a.same_depth, undefined);
  assert.equal(a.in_front, undefined);
});

test('locks set and clear', () => {
  let a = setLock({ version: 1 }, 'seat', 'thickness', 5.123456);
  assert.equal(a.parts.seat.thickness, 5.1235);
  a = setLock(a, 'seat', 'thickness', null);
  assert.deepEqual(a, { version: 2 }, 'edits write schema version 2');
});

test('a member is in one group of a kind; groups of one vanish', () => {
  let a = addGroup({ version: 1 }, 'same_thickness', ['a', 'b', 'c']);
  a = addGroup(a, 'same_thickness', ['c', 'd']);
  assert.deepEqual(a.same_thickness, [['a', 'b'], ['c', 'd']]);
  a = addGroup(a, 'same_thickness', ['b', 'd']);
  assert.deepEqual(a.same_thickness, [['b', 'd']]);
  a = removeAt(a, 'same_thickness', 0);
  assert.deepEqual(a, { version: 2 }, 'edits write schema version 2');
});

test('in-front pairs replace their reverse; view front is the default', () => {
  let a = addInFront({ version: 1 }, 'door', 'wall');
  a = addInFront(a, 'wall', 'door');
  assert.deepEqual(a.in_front, [['wall', 'door']]);
  assert.equal(setView(a, 'front').view, undefined);
  assert.equal(setView(a, 'top').view, 'top');
});

test('a depth lock stays with the instance where it was set when copies come', () => {
  let a = setLock({ version: 2 }, 'leg', 'depth', 8);
  a = setLock(a, 'leg', 'thickness', 3);
  a = setCopies(a, ['leg'], 2);
  // The depth was the one leg's: now the front copy's. The thickness holds every copy.
  assert.deepEqual(a.parts, { leg: { copies: 2, thickness: 3 }, 'leg@0': { depth: 8 } });
  assert.equal(lockKey(a, 'leg', 1), 'leg@1');
  assert.equal(lockKey({ version: 2 }, 'leg'), 'leg');
  // Back to one object: the front copy's lock is the part's again.
  a = setCopies(a, ['leg'], 1);
  assert.deepEqual(a.parts, { leg: { thickness: 3, depth: 8 } });
});

test('a version 1 file keeps its meaning when it is edited into version 2', () => {
  // v1: a depth lock on a part with copies put every copy there.
  const v1 = { version: 1, parts: { leg: { copies: 2, depth: -4 } } };
  const a = setRole(v1, ['seat'], 'shading');
  assert.equal(a.version, 2);
  assert.deepEqual(a.parts, { leg: { copies: 2 }, 'leg@0': { depth: -4 }, 'leg@1': { depth: -4 }, seat: { role: 'shading' } });
  assert.deepEqual(v1, { version: 1, parts: { leg: { copies: 2, depth: -4 } } }, 'the input is not changed');
});

test('labels name parts; copies are counted from 1', () => {
  let a = setLabel({ version: 2 }, 'path3/0', '  Left   leg ');
  assert.deepEqual(a.parts, { 'path3/0': { label: 'Left leg' } });
  a = setCopies(a, ['path3/0'], 2);
  assert.equal(labelOf(a, 'path3/0'), 'Left leg');
  assert.equal(displayName(a, 'path3/0@1'), 'Left leg (copy 2)');
  assert.equal(displayName(a, 'path5'), 'path5');
  a = setLabel(a, 'path3/0', ' ');
  assert.deepEqual(a.parts, { 'path3/0': { copies: 2 } });
});

test('a default paint-order pair is flipped, dropped and restored', () => {
  let a = addInFront({ version: 2 }, 'base', 'arm');
  assert.deepEqual(a.in_front, [['base', 'arm']]);
  a = setUnordered(a, 'arm', 'base');
  assert.deepEqual(a.unordered, [['arm', 'base']]);
  assert.equal(a.in_front, undefined, 'no order replaces the flipped one');
  a = addInFront(a, 'arm', 'base');
  assert.equal(a.unordered, undefined);
  a = restorePaintOrder(a, 'base', 'arm');
  assert.deepEqual(a, { version: 2 });
});

test('messages name labelled parts by their labels', () => {
  const a = setCopies(setLabel({ version: 2 }, 'path2/0', 'Seat'), ['path2/0'], 2);
  assert.equal(
    withLabels(a, 'same_depth[0]: `path2/0@1` is locked to 1 but `path2/1` is locked to 5, and the group makes them equal'),
    'same_depth[0]: `Seat (copy 2)` is locked to 1 but `path2/1` is locked to 5, and the group makes them equal',
  );
  assert.equal(withLabels(a, 'parts.path2/0.depth: `path2/0` has 2 copies'), 'parts.path2/0.depth: `Seat` has 2 copies');
});

test('a profile is set on every selected part and removed for the suggestion', () => {
  let a = setProfile({ version: 2 }, ['leg', 'seat'], 'round');
  assert.deepEqual(a.parts, { leg: { profile: 'round' }, seat: { profile: 'round' } });
  a = setProfile(a, ['seat'], { bevel: 0.4 });
  assert.deepEqual(a.parts.seat, { profile: { bevel: 0.4 } });
  a = setProfile(a, ['leg', 'seat'], null);
  assert.equal(a.parts, undefined, 'auto leaves nothing written');
});
