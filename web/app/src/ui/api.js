// @ts-check
/** The server's JSON API. Every failure becomes an ApiError with the server's message. */

export class ApiError extends Error {
  /** @param {number} status @param {any} body */
  constructor(status, body) {
    super(body?.error ?? `HTTP ${status}`);
    this.status = status;
    this.body = body;
  }
}

/** @param {string} path @param {RequestInit} [init] */
export async function call(path, init = {}) {
  const r = await fetch(path, { cache: 'no-store', ...init });
  const type = r.headers.get('content-type') ?? '';
  const body = type.includes('json') ? await r.json().catch(() => null) : await r.text();
  if (!r.ok) throw new ApiError(r.status, typeof body === 'object' ? body : { error: String(body).slice(0, 200) });
  return body;
}

/** @param {string} path @param {string} method @param {any} value */
export function sendJson(path, method, value) {
  return call(path, { method, headers: { 'content-type': 'application/json' }, body: JSON.stringify(value) });
}

/**
 * Sends only the latest value: while a request is under way, newer values replace each
 * other and the last one goes when it returns (an annotation drag sends dozens).
 * @template T
 */
export class LatestQueue {
  /** @param {(value: T) => Promise<any>} send */
  constructor(send) {
    this.send = send;
    this.busy = false;
    /** @type {{value: T} | null} */
    this.next = null;
  }

  /** @param {T} value */
  push(value) {
    this.next = { value };
    if (!this.busy) this.drain();
  }

  async drain() {
    this.busy = true;
    while (this.next) {
      const { value } = this.next;
      this.next = null;
      try {
        await this.send(value);
      } catch (e) {
        console.error(e);
      }
    }
    this.busy = false;
  }

  idle() {
    return !this.busy && !this.next;
  }
}
