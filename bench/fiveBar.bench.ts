// Five-bar core benchmarks: per-call FK/IK (target ≤ 0.3 µs) and every curve after a geometry change (target ≤ 0.5 ms).
import { bench, describe } from 'vitest';
import {
  FIVE_BAR_WORKING_MODES,
  fiveBarForward,
  fiveBarInverse,
  fiveBarJointSingularCurves,
  fiveBarTaskSingularCurves,
  fiveBarWorkspace,
  type FiveBarGeometry,
} from '../src/core';

const g: FiveBarGeometry = { b: 1.321223, L1: 1.61268, L2: 1.69279, L3: 1.913675, L4: 1.609848 };
const CALLS = 1000;
// Inputs spread over reachable and unreachable cases so branch prediction does not flatter the numbers.
const angles = Array.from({ length: CALLS }, (_, i) => [Math.sin(i * 12.9898) * Math.PI, Math.cos(i * 78.233) * Math.PI] as const);
const points = Array.from({ length: CALLS }, (_, i) => ({ x: 0.66 + 2.5 * Math.sin(i * 3.7), y: 1.2 + 2.5 * Math.cos(i * 5.3) }));
let sink = 0;

describe('five-bar per call (each iteration is 1000 calls: divide the time by 1000)', () => {
  bench('fiveBarForward ×1000', () => {
    for (const [t1, t2] of angles) sink += fiveBarForward(g, t1, t2).length;
  });
  bench('fiveBarInverse ×1000', () => {
    for (const p of points) sink += fiveBarInverse(g, p).length;
  });
});

describe('five-bar curves after a geometry change', () => {
  let k = 0;
  // A slightly different design each time, as while dragging a magenta handle.
  const next = (): FiveBarGeometry => ({ ...g, L2: g.L2 + 0.001 * (k++ % 100) });
  bench('workspace + joint-space curves + four task-space modes', () => {
    const design = next();
    sink += fiveBarWorkspace(design).length + fiveBarJointSingularCurves(design).length;
    for (const modes of FIVE_BAR_WORKING_MODES) sink += fiveBarTaskSingularCurves(design, modes).length;
  });
  bench('fiveBarWorkspace', () => {
    sink += fiveBarWorkspace(next()).length;
  });
  bench('fiveBarJointSingularCurves', () => {
    sink += fiveBarJointSingularCurves(next()).length;
  });
  bench('fiveBarTaskSingularCurves (one mode)', () => {
    sink += fiveBarTaskSingularCurves(next(), [1, 1]).length;
  });
});

export { sink };
