// Sums the renderer main thread's top-level task time (script, style, layout, paint, raster, commit) in a Chromium trace.

type TraceEvent = { name?: string; ph?: string; pid?: number; tid?: number; ts?: number; dur?: number; args?: { name?: string } };

/**
 * Total duration (ms) of the top-level `RunTask` events on the renderer main thread (`CrRendererMain`) of the trace.
 * "Top-level" means not inside another RunTask of the same thread (a nested message loop runs tasks inside tasks).
 * With several renderers in the trace, the busiest one is the page's (the others idle).
 */
export function mainThreadTaskTime(trace: unknown): number {
  const events: TraceEvent[] = Array.isArray(trace) ? (trace as TraceEvent[]) : ((trace as { traceEvents?: TraceEvent[] }).traceEvents ?? []);
  const mainThreads = new Set<string>();
  for (const e of events) {
    if (e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain') mainThreads.add(`${String(e.pid)}:${String(e.tid)}`);
  }
  const tasks = new Map<string, { ts: number; dur: number }[]>();
  for (const e of events) {
    if (e.name !== 'RunTask' || e.ph !== 'X' || e.ts === undefined || e.dur === undefined) continue;
    const key = `${String(e.pid)}:${String(e.tid)}`;
    if (!mainThreads.has(key)) continue;
    let list = tasks.get(key);
    if (!list) tasks.set(key, (list = []));
    list.push({ ts: e.ts, dur: e.dur });
  }
  let busiest = 0;
  for (const list of tasks.values()) {
    list.sort((a, b) => a.ts - b.ts || b.dur - a.dur);
    let total = 0;
    let end = -Infinity;
    for (const t of list) {
      if (t.ts < end) continue;
      total += t.dur;
      end = t.ts + t.dur;
    }
    busiest = Math.max(busiest, total);
  }
  return busiest / 1000;
}
