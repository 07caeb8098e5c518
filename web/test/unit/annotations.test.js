import { test } from 'node:test';
import assert from 'node:assert/strict';
import { setRole, setCopies, setLock, addGroup, removeAt, addInFront, setView } from '../../app/src/core/annotations.js';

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
  assert.deepEqual(a, { version: 1 });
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
  assert.deepEqual(a, { version: 1 });
});

test('a member is in one group of a kind; groups of one vanish', () => {
  let a = addGroup({ version: 1 }, 'same_thickness', ['a', 'b', 'c']);
  a = addGroup(a, 'same_thickness', ['c', 'd']);
  assert.deepEqual(a.same_thickness, [['a', 'b'], ['c', 'd']]);
  a = addGroup(a, 'same_thickness', ['b', 'd']);
  assert.deepEqual(a.same_thickness, [['b', 'd']]);
  a = removeAt(a, 'same_thickness', 0);
  assert.deepEqual(a, { version: 1 });
});

test('in-front pairs replace their reverse; view front is the default', () => {
  let a = addInFront({ version: 1 }, 'door', 'wall');
  a = addInFront(a, 'wall', 'door');
  assert.deepEqual(a.in_front, [['wall', 'door']]);
  assert.equal(setView(a, 'front').view, undefined);
  assert.equal(setView(a, 'top').view, 'top');
});
