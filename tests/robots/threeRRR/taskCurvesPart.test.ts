// The type-2 curves' worker route (src/robots/threeRRR/lazy/taskCurvesPart.ts) with a fake worker answering when told: one request at a time, the latest state asked for after it, nothing drawn once cleared, and the curves of the final state when a drag ends.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { createTaskCurves } from '../../../src/robots/threeRRR/lazy/taskCurvesPart';
import type { ThreeRRRModel } from '../../../src/robots/threeRRR/model/ThreeRRRModel';
import { packPolylines } from '../../../src/view/polylinePack';
import type { Sketch } from '../../../src/view/vectorSketch';
import type { ViewTransform } from '../../../src/view/ViewTransform';
import { threeRRRTaskSingularCurves } from '../../../src/core/threeRRR/threeRRRTaskSingular';
import { THREE_RRR_PRESETS } from '../../../src/robots/threeRRR/model/threeRRRPresets';

type Message = { id: number; phi: number };

/** Answers each request with one vertical segment at x = φ, so a drawing says which state it belongs to. */
class FakeWorker {
  static all: FakeWorker[] = [];
  onmessage: ((e: { data: unknown }) => void) | null = null;
  onerror: ((e: { preventDefault: () => void }) => void) | null = null;
  readonly queue: Message[] = [];
  constructor() {
    FakeWorker.all.push(this);
  }
  postMessage(m: Message): void {
    this.queue.push(m);
  }
  terminate(): void {}
  answer(): void {
    const m = this.queue.shift();
    if (!m) throw new Error('no request to answer');
    this.onmessage?.({ data: { id: m.id, curves: packPolylines([[{ x: m.phi, y: 0 }, { x: m.phi, y: 1 }]]) } });
  }
  refuse(): void {
    const m = this.queue.shift();
    if (!m) throw new Error('no request to answer');
    this.onmessage?.({ data: { id: m.id, failed: true } });
  }
}

const geometry = THREE_RRR_PRESETS.find((p) => p.id === 'default')?.state.geometry;
if (!geometry) throw new Error('no default design');

function setUp(): { model: { state: { mode: 'fk' | 'ik'; geometry: unknown; target: { phi: number }; workingModes: number[] }; posture: unknown }; element: { dataset: Record<string, string> }; worker: FakeWorker; drawn: () => number[]; curves: ReturnType<typeof createTaskCurves> } {
  const model = { state: { mode: 'ik' as 'fk' | 'ik', geometry, target: { phi: 0.1 }, workingModes: [1, 1, 1] }, posture: { pose: null, workingModes: null } as unknown };
  const element = { dataset: {} as Record<string, string> };
  const curves = createTaskCurves(model as unknown as ThreeRRRModel, element as unknown as HTMLElement, () => {}, 'task-curves.js');
  const worker = FakeWorker.all[FakeWorker.all.length - 1];
  if (!worker) throw new Error('no worker started');
  /** The x of every polyline start drawn (one per curve). */
  const drawn = (): number[] => {
    const xs: number[] = [];
    const ctx = { lineWidth: 0, strokeStyle: '', setLineDash: () => {}, beginPath: () => {}, moveTo: (x: number) => xs.push(x), lineTo: () => {}, stroke: () => {} };
    curves.draw(ctx as unknown as Sketch, { originX: 0, originY: 0, scale: 1 } as unknown as ViewTransform);
    return xs;
  };
  return { model, element, worker, drawn, curves };
}

describe('type-2 curves in a worker', () => {
  beforeEach(() => {
    vi.useFakeTimers();
    vi.stubGlobal('Worker', FakeWorker);
  });
  afterEach(() => {
    vi.useRealTimers();
    vi.unstubAllGlobals();
  });

  it('asks one state at a time and then the latest, and ends a drag on the final state', () => {
    const { model, element, worker, drawn, curves } = setUp();
    expect(element.dataset.taskCurvesRoute).toBe('worker');
    curves.update(false);
    expect(worker.queue.map((m) => m.phi)).toEqual([0.1]);
    // A drag turns φ twice while the first answer is on its way: nothing more is asked yet.
    model.state.target.phi = 0.2;
    curves.update(true);
    model.state.target.phi = 0.3;
    curves.update(true);
    expect(worker.queue.length).toBe(1);
    worker.answer();
    expect(drawn()).toEqual([0.1]);
    // The drag's interval is not over: the latest state is asked for when it is, though the finger rests.
    expect(worker.queue.length).toBe(0);
    vi.advanceTimersByTime(200);
    expect(worker.queue.map((m) => m.phi)).toEqual([0.3]);
    // The finger lifts at another φ while that is computed: its curves come last.
    model.state.target.phi = 0.4;
    curves.update(false);
    worker.answer();
    expect(drawn()).toEqual([0.3]);
    expect(worker.queue.map((m) => m.phi)).toEqual([0.4]);
    worker.answer();
    expect(drawn()).toEqual([0.4]);
    vi.advanceTimersByTime(1000);
    expect(worker.queue.length).toBe(0);
  });

  it('draws nothing from an answer that comes after the curves were cleared', () => {
    const { model, worker, drawn, curves } = setUp();
    model.state.mode = 'fk';
    model.posture = { pose: { x: 0.5, y: 0.4, phi: 0.7 }, workingModes: [1, 1, 1] };
    curves.setShownInForward(true);
    expect(worker.queue.map((m) => m.phi)).toEqual([0.7]);
    // The loop opens (no posture) before the answer: no curves, and none drawn when it comes.
    model.posture = { pose: null, workingModes: null };
    curves.update(false);
    worker.answer();
    expect(drawn()).toEqual([]);
    curves.update(false);
    expect(drawn()).toEqual([]);
  });

  it('a design the worker refuses draws nothing and keeps the worker', () => {
    const { model, element, worker, drawn, curves } = setUp();
    curves.update(false);
    worker.answer();
    expect(drawn()).toEqual([0.1]);
    model.state.target.phi = 0.5;
    curves.update(false);
    worker.refuse();
    expect(drawn()).toEqual([]);
    expect(element.dataset.taskCurves).toBe('0');
    expect(element.dataset.taskCurvesRoute).toBe('worker');
  });

  it('without a worker the curves are solved on the main thread: the core\'s', () => {
    vi.stubGlobal('Worker', function refused(): never {
      throw new DOMException('workers are not allowed here', 'SecurityError');
    });
    const model = { state: { mode: 'ik', geometry, target: { phi: 0.3 }, workingModes: [1, 1, 1] }, posture: { pose: null, workingModes: null } };
    const element = { dataset: {} as Record<string, string> };
    const curves = createTaskCurves(model as unknown as ThreeRRRModel, element as unknown as HTMLElement, () => {}, 'task-curves.js');
    expect(element.dataset.taskCurvesRoute).toBe('main');
    curves.update(false);
    expect(element.dataset.taskCurves).toBe(String(threeRRRTaskSingularCurves(geometry, 0.3, [1, 1, 1]).length));
  });
});
