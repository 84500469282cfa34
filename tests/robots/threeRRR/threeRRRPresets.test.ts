// 3RRR presets: each opens on a closed posture, and the symmetric one really has six real forward solutions.
import { describe, expect, test } from 'vitest';
import { threeRRRForward, threeRRRLoopResidual } from '../../../src/core';
import { THREE_RRR_PRESETS } from '../../../src/robots/threeRRR/model/threeRRRPresets';

describe('3RRR presets', () => {
  test.each(THREE_RRR_PRESETS.map((p) => [p.id, p] as const))('%s starts closed at its stored pose', (_id, preset) => {
    expect(threeRRRLoopResidual(preset.state.geometry, preset.state.theta, preset.state.target)).toBeLessThan(1e-9);
  });
  test('six-real has six real forward solutions', () => {
    const preset = THREE_RRR_PRESETS.find((p) => p.id === 'six-real');
    expect(preset).toBeDefined();
    if (!preset) return;
    const roots = threeRRRForward(preset.state.geometry, preset.state.theta);
    expect(roots.filter((r) => r.real)).toHaveLength(6);
    const g = preset.state.geometry;
    expect([g.a1, g.a2, g.a3]).toEqual([g.a1, g.a1, g.a1]);
    expect([g.b1, g.b2, g.b3]).toEqual([g.b1, g.b1, g.b1]);
  });
});
