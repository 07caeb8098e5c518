// Issue 16 in Chromium against a real `clipflip serve`: a part's shape across its slab.
// The build lists every part's profile, where it came from and the guide's suggestion; the inspector's Shape
// control writes the annotation's `profile` (and "auto" removes it, so the guide's
// suggestion applies again), and the scaffold is rebuilt with it. A build that lands
// while a value is being typed keeps it.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { projectFolder, startServer, launchBrowser } from './harness.js';

const dir = projectFolder({ 'chair.svg': 'fixtures/corpus/twemoji/1fa91.svg' });
let server;
let context;
let page;

const onDisk = () => {
  try {
    return JSON.parse(readFileSync(join(dir, 'chair.annotations.json'), 'utf8'));
  } catch {
    return {};
  }
};
const response = (path, method) => page.waitForResponse((r) => r.url().includes(path) && r.request().method() === method);
const profileOf = (id) => page.evaluate((id) => window.clipflip.layout.profiles.find((p) => p.part === id), id);

async function shape(value) {
  const put = response('/api/annotations', 'PUT');
  const built = response('/api/build', 'POST');
  await page.locator(`#profile-row button[data-profile="${value}"]`).click();
  assert.equal((await put).status(), 200);
  assert.equal((await built).status(), 200);
  await page.waitForFunction(() => window.clipflip.layout !== null);
}

test('profiles: suggested, set by the user, back to auto', { timeout: 180_000 }, async () => {
  server = await startServer(dir);
  context = await launchBrowser();
  page = context.pages()[0] ?? (await context.newPage());
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  try {
    await page.goto(server.url);
    await page.waitForSelector('body[data-ready="true"]');
    await page.waitForFunction(() => window.clipflip.layout !== null, null, { timeout: 20_000 });

    const profiles = await page.evaluate(() => window.clipflip.layout.profiles);
    assert.ok(profiles.length > 10, 'every part is listed');
    assert.ok(profiles.some((p) => p.suggestion === 'round'), JSON.stringify(profiles));
    // Applied by default: the chair's legs read as round.
    assert.ok(profiles.every((p) => p.source === 'suggested'), JSON.stringify(profiles));
    assert.ok(profiles.some((p) => p.profile === 'round'), 'suggestions are applied by default');

    await page.locator('#reference').click({ position: { x: 2, y: 2 } });
    await page.locator('#reference path.part[data-id="path1"]').click();
    const auto = page.locator('#profile-row button[data-profile="auto"]');
    assert.equal(await auto.getAttribute('aria-checked'), 'true', 'no annotation: auto');
    assert.match(await page.locator('#profile-row .hint').textContent(), /suggested|flat/);

    await shape('round');
    assert.equal(onDisk().parts.path1.profile, 'round');
    const p = await profileOf('path1');
    assert.equal(p.source, 'annotation');
    assert.equal(p.profile, 'round');
    assert.equal(await page.locator('#profile-row button[data-profile="round"]').getAttribute('aria-checked'), 'true');

    await shape('auto');
    assert.equal(onDisk().parts?.path1?.profile, undefined, 'auto removes the key');
    assert.notEqual((await profileOf('path1')).source, 'annotation');

    // A build landing while a lock value is being typed keeps the typed text and focus.
    const thickness = page.locator('#inspector input[data-lock="thickness"]');
    await thickness.click();
    await thickness.fill('4.5');
    await page.evaluate(() => window.clipflip.build());
    await page.waitForFunction(() => window.clipflip.layout !== null);
    const kept = page.locator('#inspector input[data-lock="thickness"]');
    assert.equal(await kept.inputValue(), '4.5', 'typed text kept across the rebuild');
    assert.ok(await kept.evaluate((el) => el === document.activeElement), 'focus kept');
    const put = response('/api/annotations', 'PUT');
    await kept.press('Enter');
    assert.equal((await put).status(), 200);
    assert.equal(onDisk().parts.path1.thickness, 4.5, 'the typed lock was saved');
    assert.deepEqual(errors, []);
  } finally {
    await context?.close();
    await server?.stop();
  }
});
