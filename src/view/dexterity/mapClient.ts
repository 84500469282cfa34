// Runs map jobs in a Web Worker, latest request per target wins; where no worker can start (a sandboxed frame with an opaque origin) it computes them on the main thread in bands of at most 4 ms between frames.
import { computeRows, finishMap, mapGrid, type MapKernels, type MapRequest, type MapResult } from './mapJob';

export type MapTarget = 'task' | 'joint';
type Job = { target: MapTarget; request: MapRequest };
/** Main-thread budget per slice (issue 12: slices of ≤ 4 ms between frames). */
const SLICE_MS = 4;

export class MapClient {
  private worker: Worker | null = null;
  private readonly waiting = new Map<MapTarget, MapRequest>();
  private running: Job | null = null;
  private nextId = 0;
  private runningId = -1;

  /** `workerUrl`: the robot's map worker script, or null to compute on the main thread with `kernels` (the same as the worker's). */
  constructor(
    workerUrl: string | null,
    private readonly kernels: MapKernels,
    private readonly done: (target: MapTarget, result: MapResult | null) => void,
  ) {
    if (!workerUrl) return;
    try {
      this.worker = new Worker(workerUrl, { type: workerUrl.endsWith('.ts') ? 'module' : 'classic' });
    } catch {
      // Sandboxed frames and some privacy modes refuse workers: the fallback below serves.
      this.worker = null;
      return;
    }
    this.worker.onmessage = (e: MessageEvent<{ id: number; result: MapResult | null }>) => {
      if (e.data.id !== this.runningId || !this.running) return;
      const job = this.running;
      this.running = null;
      this.done(job.target, e.data.result);
      this.pump();
    };
    this.worker.onerror = (e) => {
      // The script could not load (offline before it was cached): every later job runs on the main thread.
      e.preventDefault();
      this.worker?.terminate();
      this.worker = null;
      const job = this.running;
      this.running = null;
      if (job && !this.waiting.has(job.target)) this.waiting.set(job.target, job.request);
      this.pump();
    };
  }

  /** True while maps are computed off the main thread. */
  get inWorker(): boolean {
    return this.worker !== null;
  }

  /** Asks for a map; a request for the same target still waiting is replaced (only the newest state matters). */
  request(target: MapTarget, request: MapRequest): void {
    this.waiting.set(target, request);
    this.pump();
  }

  /** True while a map for `target` is being computed or waits its turn. */
  busy(target: MapTarget): boolean {
    return this.running?.target === target || this.waiting.has(target);
  }

  private pump(): void {
    if (this.running) return;
    const next = this.waiting.entries().next();
    if (next.done) return;
    const [target, request] = next.value;
    this.waiting.delete(target);
    this.running = { target, request };
    this.runningId = ++this.nextId;
    if (this.worker) this.worker.postMessage({ id: this.runningId, request });
    else this.slice(this.runningId);
  }

  /** The fallback: the job's rows in bands timed to fit SLICE_MS, one band per macrotask, abandoned when superseded. */
  private slice(id: number): void {
    const job = this.running;
    if (!job) return;
    const started = performance.now();
    const grid = mapGrid(this.kernels, job.request);
    if (!grid) {
      this.finish(id, null);
      return;
    }
    const values = new Float32Array(grid.columns * grid.rows);
    let row = 0;
    let rowsPerSlice = 4;
    let busy = 0;
    const step = (): void => {
      if (id !== this.runningId) return;
      // A newer request for the same target makes this one pointless: drop it and start the newer.
      if (this.waiting.has(job.target)) {
        this.running = null;
        this.pump();
        return;
      }
      const t0 = performance.now();
      const end = Math.min(grid.rows, row + rowsPerSlice);
      computeRows(this.kernels, job.request, grid, values, row, end);
      const spent = performance.now() - t0;
      busy += spent;
      // Next band sized from this one's rate, to land near (and under) the budget.
      const perRow = spent / (end - row);
      rowsPerSlice = Math.max(1, Math.floor((0.8 * SLICE_MS) / Math.max(perRow, 1e-3)));
      row = end;
      if (row < grid.rows) setTimeout(step, 0);
      else this.finish(id, finishMap(grid, values, busy || performance.now() - started));
    };
    setTimeout(step, 0);
  }

  private finish(id: number, result: MapResult | null): void {
    if (id !== this.runningId || !this.running) return;
    const job = this.running;
    this.running = null;
    this.done(job.target, result);
    this.pump();
  }
}
