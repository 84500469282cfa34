// The idle warm-up drives throwaway models through drag paths: every step runs and reads real curves and roots.
import { describe, expect, it } from 'vitest';
import { warmUpSteps } from '../../src/model/warmUp';
import { fiveBarWarmUp } from '../../src/robots/fiveBar/model/warmUp';
import { threeRRRWarmUp } from '../../src/robots/threeRRR/model/warmUp';

describe('warmUpSteps', () => {
  it('gives two steps per round; each runs and computes something to draw', () => {
    const steps = warmUpSteps([fiveBarWarmUp, threeRRRWarmUp], 5);
    expect(steps).toHaveLength(10);
    for (const step of steps) expect(step()).toBeGreaterThan(0);
  });
});
