// Vitest benchmarks for the 3RRR core: forward (all six roots and real poses), inverse (eight solutions), workspace arcs after a φ change.
//
// Each timed function loops over every reference case (2, 4 and 6 real roots, φ = π, φ = 0), so the per-call time is
// the reported mean divided by the case count, with the harness's own per-iteration overhead spread over many calls.
import { bench, describe } from 'vitest';
import fixtures from '../tests/fixtures/kinematics-cases.json';
import { FORWARD_STRIDE, threeRRRForward, threeRRRForwardInto, threeRRRInverse, threeRRRWorkspace } from '../src/core';

const forwardCases = fixtures.threeRRR.forward.map((c) => ({ g: c.geometry, theta: [c.theta[0] ?? 0, c.theta[1] ?? 0, c.theta[2] ?? 0] as const }));
const inverseCases = fixtures.threeRRR.inverse.map((c) => ({ g: c.geometry, pose: { x: c.pose[0] ?? 0, y: c.pose[1] ?? 0, phi: c.pose[2] ?? 0 } }));
const workspaceGeometry = fixtures.threeRRR.inverse[0]?.geometry ?? forwardCases[0]?.g;
const out = new Float64Array(6 * FORWARD_STRIDE);
let sink = 0;
let phi = 0;

describe(`3RRR forward kinematics, ${forwardCases.length} calls per iteration (target ≤ 2 µs per call)`, () => {
  bench('threeRRRForward: six roots as ForwardRoot objects', () => {
    for (const c of forwardCases) sink += threeRRRForward(c.g, c.theta).length;
  });
  bench('threeRRRForwardInto: six roots into a Float64Array', () => {
    for (const c of forwardCases) sink += threeRRRForwardInto(c.g, c.theta[0], c.theta[1], c.theta[2], out);
  });
});

describe(`3RRR inverse kinematics, ${inverseCases.length} calls per iteration (target ≤ 0.5 µs per call)`, () => {
  bench('threeRRRInverse: eight solutions', () => {
    for (const c of inverseCases) sink += threeRRRInverse(c.g, c.pose).length;
  });
});

describe('3RRR workspace, one call per iteration (target ≤ 0.2 ms)', () => {
  bench('threeRRRWorkspace: boundary arcs after a φ change', () => {
    phi = phi > 3 ? -3 : phi + 0.01;
    if (workspaceGeometry) sink += threeRRRWorkspace(workspaceGeometry, phi).length;
  });
});

export { sink };
