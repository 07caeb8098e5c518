// Starting `clipflip serve` and Chromium for the browser tests.
import { spawn } from 'node:child_process';
import { mkdtempSync, copyFileSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';

export const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..', '..', '..');

/**
 * A temporary project folder with the chair clipart (Twemoji 1fa91), or with the files
 * given (name in the folder → path from the repository's root).
 * @param {Record<string, string>} [files]
 */
export function projectFolder(files = { 'chair.svg': 'fixtures/corpus/twemoji/1fa91.svg' }) {
  const dir = mkdtempSync(join(tmpdir(), 'clipflip-browser-'));
  for (const [name, from] of Object.entries(files)) copyFileSync(join(ROOT, from), join(dir, name));
  return dir;
}

/** Starts `clipflip serve DIR --port 0` and resolves with its URL once it listens. */
export function startServer(dir) {
  const bin = process.env.CLIPFLIP_BIN;
  if (!bin) throw new Error('CLIPFLIP_BIN is not set: run web/run-browser-tests.sh');
  const proc = spawn(bin, ['serve', dir, '--port', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
  let stderr = '';
  proc.stderr.on('data', (d) => (stderr += d));
  return new Promise((resolve, reject) => {
    let out = '';
    const timer = setTimeout(() => reject(new Error(`server did not start: ${stderr}`)), 20_000);
    proc.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/^(http:\/\/\S+)\n/m);
      if (m) {
        clearTimeout(timer);
        resolve({
          url: m[1],
          proc,
          stderr: () => stderr,
          stop: () => new Promise((r) => {
            if (proc.exitCode !== null) return r(proc.exitCode);
            proc.once('exit', r);
            proc.kill('SIGTERM');
          }),
        });
      }
    });
    proc.once('exit', (code) => reject(new Error(`server exited with ${code}: ${stderr}`)));
  });
}

/** Chromium, headless, with a fresh profile, at 1280×800. */
export async function launchBrowser() {
  const profile = mkdtempSync(join(tmpdir(), 'clipflip-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM ?? '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1280, height: 800 },
    acceptDownloads: true,
    args: [
      '--headless',
      '--no-sandbox',
      '--disable-gpu',
      '--disable-quic',
      '--no-first-run',
      '--disable-background-networking',
      '--disable-component-update',
      '--disable-sync',
    ],
  });
  return context;
}

// Screenshots go to web/test-results/ so a test run never edits tracked files; the
// README's pictures are refreshed with
//   CLIPFLIP_SCREENSHOT_DIR=docs/screenshots bash web/run-browser-tests.sh
export function screenshotPath(name) {
  const dir = resolve(ROOT, process.env.CLIPFLIP_SCREENSHOT_DIR || 'web/test-results/screenshots');
  mkdirSync(dir, { recursive: true });
  return join(dir, name);
}
