// The postMessage API for course pages: posts the lab state to the parent on change, applies "set-state" from trusted origins only, and answers "get-state" for whoever hears the state.

/** Every message carries this namespace and version, so a course page can tell ours from others and we can evolve the format. */
export const MESSAGE_SOURCE = 'm-parola';
export const MESSAGE_VERSION = 1;
/** Longest query a message may carry (the longest real state is ~250 characters). */
const MAX_QUERY_LENGTH = 4000;

type Envelope = { source: typeof MESSAGE_SOURCE; version: typeof MESSAGE_VERSION };
export type OutgoingMessage =
  | (Envelope & { type: 'ready' | 'state'; robot: string; query: string })
  /** `reachable`: the posture after the message closes (false when the lab draws the robot broken). */
  | (Envelope & { type: 'set-state-result'; ok: boolean; reachable: boolean; notices: string[] });

export type BridgeHooks = {
  /** The active lab and its state as a URL query. */
  current: () => { robot: string; query: string };
  /** Applies a query (validated exactly like a URL); returns the refusal notices (later, when it must load the robot first). */
  apply: (params: URLSearchParams) => string[] | Promise<string[]>;
  /** True when the drawn posture is a real, closed solution. */
  reachable: () => boolean;
};

/** What a course page asks for: a new state (as URL parameters), the current state, or a reason it is not a request we take. */
export type Request = { params: URLSearchParams } | { getState: true } | { error: string };

/** Reads a message in our namespace into a request, or null when it is not addressed to us (another source, our own types). */
export function readRequest(data: unknown): Request | null {
  if (typeof data !== 'object' || data === null) return null;
  const m = data as Record<string, unknown>;
  if (m.source !== MESSAGE_SOURCE) return null;
  // "1" (a string) is a different value: say what it must be rather than that version 1 is not the version 1.
  if (typeof m.version !== 'number') return { error: `version must be the number ${String(MESSAGE_VERSION)}` };
  if (m.version !== MESSAGE_VERSION) return { error: `unsupported version ${String(m.version)} (this lab speaks ${String(MESSAGE_VERSION)})` };
  if (m.type === 'get-state') return { getState: true };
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
    const read = readRequest(event.data);
    if (read === null) return;
    const trusted = this.parents.includes(event.origin);
    // The state goes to whoever already hears it unasked: any parent without parent=, else only those listed.
    if ('getState' in read) {
      if (trusted || this.parents.length === 0) this.post('state');
      return;
    }
    // Only origins the instructor listed in parent= may change the lab.
    if (!trusted) return;
    const result = (ok: boolean, notices: string[]): OutgoingMessage => ({
      source: MESSAGE_SOURCE, version: MESSAGE_VERSION, type: 'set-state-result', ok, reachable: this.hooks.reachable(), notices,
    });
    if ('error' in read) {
      this.send(result(false, [read.error]));
      return;
    }
    const applied = this.hooks.apply(read.params);
    const answer = (notices: string[]): void => {
      this.send(result(notices.length === 0, notices));
    };
    // A robot that is not loaded yet answers once its part has loaded (and the state is applied).
    if (Array.isArray(applied)) answer(applied);
    else void applied.then(answer);
  }
}
