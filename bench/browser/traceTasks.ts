// Sums the renderer main thread's top-level task time (script, style, layout, paint, raster, commit) in a Chromium trace.

type TraceEvent = { name?: string; ph?: string; pid?: number; tid?: number; ts?: number; dur?: number; tdur?: number; args?: { name?: string } };

/** Wall time and thread CPU time (ms): on a loaded machine the second leaves out the time the thread waited for a core. */
export type TaskTime = { wall: number; cpu: number };

/**
 * Total duration (ms) of the top-level `RunTask` events on the renderer main thread (`CrRendererMain`) of the trace.
 * "Top-level" means not inside another RunTask of the same thread (a nested message loop runs tasks inside tasks).
 * With several renderers in the trace, the busiest one is the page's (the others idle).
 */
export function mainThreadTaskTime(trace: unknown): TaskTime {
  const events: TraceEvent[] = Array.isArray(trace) ? (trace as TraceEvent[]) : ((trace as { traceEvents?: TraceEvent[] }).traceEvents ?? []);
  const mainThreads = new Set<string>();
  for (const e of events) {
    if (e.ph === 'M' && e.name === 'thread_name' && e.args?.name === 'CrRendererMain') mainThreads.add(`${String(e.pid)}:${String(e.tid)}`);
  }
  const tasks = new Map<string, { ts: number; dur: number; tdur: number }[]>();
  for (const e of events) {
    if (e.name !== 'RunTask' || e.ph !== 'X' || e.ts === undefined || e.dur === undefined) continue;
    const key = `${String(e.pid)}:${String(e.tid)}`;
    if (!mainThreads.has(key)) continue;
    let list = tasks.get(key);
    if (!list) tasks.set(key, (list = []));
    list.push({ ts: e.ts, dur: e.dur, tdur: e.tdur ?? e.dur });
  }
  let busiest: TaskTime = { wall: 0, cpu: 0 };
  for (const list of tasks.values()) {
    list.sort((a, b) => a.ts - b.ts || b.dur - a.dur);
    let wall = 0;
    let cpu = 0;
    let end = -Infinity;
    for (const t of list) {
      if (t.ts < end) continue;
      wall += t.dur;
      cpu += t.tdur;
      end = t.ts + t.dur;
    }
    if (wall > busiest.wall) busiest = { wall, cpu };
  }
  return { wall: busiest.wall / 1000, cpu: busiest.cpu / 1000 };
}
