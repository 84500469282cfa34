// The postMessage API for course pages: posts the lab state to the parent on change, and applies "set state" messages from trusted origins only.

/** Every message carries this namespace and version, so a course page can tell ours from others and we can evolve the format. */
export const MESSAGE_SOURCE = 'm-parola';
export const MESSAGE_VERSION = 1;
/** Longest query a message may carry (the longest real state is ~250 characters). */
const MAX_QUERY_LENGTH = 4000;

export type OutgoingMessage =
  | { source: typeof MESSAGE_SOURCE; version: typeof MESSAGE_VERSION; type: 'ready' | 'state'; robot: string; query: string }
  | { source: typeof MESSAGE_SOURCE; version: typeof MESSAGE_VERSION; type: 'set-state-result'; ok: boolean; notices: string[] };

export type BridgeHooks = {
  /** The active lab and its state as a URL query. */
  current: () => { robot: string; query: string };
  /** Applies a query (validated exactly like a URL); returns the refusal notices. */
  apply: (params: URLSearchParams) => string[];
};

/** Reads a "set state" message into URL parameters, or says why it is not one. */
export function readSetState(data: unknown): { params: URLSearchParams } | { error: string } | null {
  if (typeof data !== 'object' || data === null) return null;
  const m = data as Record<string, unknown>;
  if (m.source !== MESSAGE_SOURCE) return null;
  if (m.version !== MESSAGE_VERSION) return { error: `unsupported version ${String(m.version)} (this lab speaks ${MESSAGE_VERSION})` };
  if (m.type !== 'set-state') return null;
  if (typeof m.query === 'string') {
    if (m.query.length > MAX_QUERY_LENGTH) return { error: 'query too long' };
    return { params: new URLSearchParams(m.query) };
  }
  if (typeof m.state === 'object' && m.state !== null) {
    const params = new URLSearchParams();
    for (const [key, value] of Object.entries(m.state as Record<string, unknown>)) {
      if (typeof value === 'string' || typeof value === 'number') params.set(key, String(value));
      else return { error: `state.${key} must be a string or a number` };
    }
    return { params };
  }
  return { error: 'a set-state message needs a query string or a state object' };
}

export class EmbedBridge {
  private readonly embedded: boolean;

  constructor(
    private readonly parents: readonly string[],
    private readonly hooks: BridgeHooks,
  ) {
    this.embedded = window.parent !== window;
    if (!this.embedded) return;
    window.addEventListener('message', (event) => {
      this.receive(event);
    });
    this.post('ready');
  }

  /** Called when the state changed (already throttled by the caller). */
  stateChanged(): void {
    if (this.embedded) this.post('state');
  }

  private post(type: 'ready' | 'state'): void {
    const { robot, query } = this.hooks.current();
    this.send({ source: MESSAGE_SOURCE, version: MESSAGE_VERSION, type, robot, query });
  }

  private send(message: OutgoingMessage): void {
    // With trusted origins listed, only they hear from us; otherwise the state (which is public, like the URL) goes to any parent.
    const targets = this.parents.length > 0 ? this.parents : ['*'];
    for (const origin of targets) {
      try {
        window.parent.postMessage(message, origin);
      } catch {
        // A parent that went away or a malformed origin must never break the lab.
      }
    }
  }

  private receive(event: MessageEvent): void {
    if (event.source !== window.parent) return;
    const read = readSetState(event.data);
    if (read === null) return;
    // Only origins the instructor listed in parent= may change the lab.
    if (!this.parents.includes(event.origin)) return;
    if ('error' in read) {
      this.send({ source: MESSAGE_SOURCE, version: MESSAGE_VERSION, type: 'set-state-result', ok: false, notices: [read.error] });
      return;
    }
    const notices = this.hooks.apply(read.params);
    this.send({ source: MESSAGE_SOURCE, version: MESSAGE_VERSION, type: 'set-state-result', ok: notices.length === 0, notices });
  }
}
