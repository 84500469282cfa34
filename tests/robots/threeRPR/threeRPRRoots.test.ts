// The shared root tracker on the 3-RPR's solver (issue 22 S6): leg lengths are not angles, so a long change of ρ is followed along the straight line itself (not "the short way round"), the chosen root ending where the core's follower takes it along that line, and a link's order rebuilds the numbering.
import { describe, expect, test } from 'vitest';
import { THREE_RPR_PRESETS, threeRPRFollowRoot, threeRPRForward, wrapAngle } from '../../../src/core';
import { rootOrderKey, parseRootOrder } from '../../../src/model/rootOrder';
import { ThreeRPRRootTracker } from '../../../src/robots/threeRPR/model/threeRPRRoots';

const literature = THREE_RPR_PRESETS.find((p) => p.id === 'literature');
if (!literature) throw new Error('no literature preset');
const G = literature.geometry;

describe('ThreeRPRRootTracker', () => {
  test.each([
    ['ρ1 up by more than π at ρ3 = 2', [0.3, 2.5, 2], 1.7694, [3.9, 2.5, 2]],
    ['ρ1 up by more than π at ρ3 = 3', [0.5, 3.5, 3], -2.4064, [3.9, 3.5, 3]],
    ['ρ1 up by more than π at ρ2 = 2, ρ3 = 3', [0.5, 2, 3], -1.681, [3.7, 2, 3]],
  ] as const)('%s in one change: the chosen root ends where the core’s follower takes it along that line, every slot on one of the core’s roots there', (_name, from, phi, to) => {
    const tracker = new ThreeRPRRootTracker();
    tracker.reset(G, from, { re: phi, im: 0 });
    const start = tracker.chosenRoot;
    expect(start?.real).toBe(true);
    tracker.follow(G, from, to);
    const end = tracker.chosenRoot;
    const reference = threeRPRFollowRoot(G, to[2], [[from[0], from[1]], [to[0], to[1]]], start?.phi.re ?? NaN);
    expect(reference.tracked).toBe(true);
    expect(end && Math.abs(wrapAngle(end.phi.re - (reference.phi[reference.phi.length - 1] as number)))).toBeLessThan(1e-6);
    const roots = threeRPRForward(G, [to[0], to[1], to[2]]);
    for (const r of tracker.roots) expect(roots.some((q) => Math.hypot(wrapAngle(q.phi.re - r.phi.re), q.phi.im - r.phi.im) < 1e-6)).toBe(true);
    expect(new Set(tracker.roots.map((r) => r.slot)).size).toBe(6);
  });

  test('a link’s root order rebuilds the numbering after a long move', () => {
    const tracker = new ThreeRPRRootTracker();
    tracker.reset(G, literature.rho, { re: literature.phi, im: 0 });
    tracker.follow(G, literature.rho, [3.9, 1.538, 1.2]);
    const key = rootOrderKey(tracker.roots);
    const parsed = parseRootOrder('roots', key);
    if (!parsed.ok) throw new Error('not parsed');
    const again = new ThreeRPRRootTracker();
    again.reset(G, [3.9, 1.538, 1.2], tracker.chosenRoot?.phi ?? { re: 0, im: 0 }, parsed.value);
    for (const r of tracker.roots) {
      const same = again.roots[r.slot];
      expect(same && Math.hypot(wrapAngle(same.phi.re - r.phi.re), same.phi.im - r.phi.im)).toBeLessThan(1e-9);
    }
  });
});
