// The `path` link key (issue 13 §5): round trips, Douglas–Peucker within its tolerance, a freehand path fitted to 64 points and a link under 2 000 characters, bad values named.
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import type { Vec2 } from '../../src/core';
import { THREE_RRR_DEFAULT } from '../../src/robots/threeRRR/model/ThreeRRRModel';
import { MAX_LINK_POINTS, parsePathQuery as parseWith, pathQueryValue, simplifyPolyline } from '../../src/model/pathQuery';
import { FIVE_BAR_PATH_SPEC } from '../../src/robots/fiveBar/tools/pathTools';
import { THREE_RRR_PATH_SPEC } from '../../src/robots/threeRRR/tools/pathTools';

import { threeRRRQuery } from '../../src/robots/threeRRR/model/threeRRRQuery';
import { uniformArb } from '../core/fiveBar/fiveBarArbitraries';


// The shared path code is handed each robot's spec (issue 21); the cases name the robot by its id.
const SPECS = { 'five-bar': FIVE_BAR_PATH_SPEC, '3rrr': THREE_RRR_PATH_SPEC } as const;
type PathRobot = keyof typeof SPECS;
const parsePathQuery = (raw: string, robot: PathRobot): ReturnType<typeof parseWith> => parseWith(raw, SPECS[robot]);

/** Distance from p to the polyline `line`. */
function distanceToPolyline(p: Vec2, line: readonly Vec2[]): number {
  let best = Infinity;
  for (let i = 1; i < line.length; i++) {
    const a = line[i - 1] as Vec2, b = line[i] as Vec2;
    const dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
    const t = l2 > 0 ? Math.max(0, Math.min(1, ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2)) : 0;
    best = Math.min(best, Math.hypot(p.x - a.x - t * dx, p.y - a.y - t * dy));
  }
  return best;
}

const deg = Math.PI / 180;

describe('round trips', () => {
  test.each([
    ['five-bar', { mode: 'ik', path: { shape: { kind: 'segment', from: { x: -0.25, y: 1.123456789 }, to: { x: 2, y: 1.5 } } } }],
    ['five-bar', { mode: 'ik', path: { shape: { kind: 'circle', centre: { x: 0.5, y: 1 }, start: { x: 1, y: 1.2 }, direction: -1 } } }],
    ['five-bar', { mode: 'fk', path: { from: [30 * deg, 120 * deg], to: [-60.5 * deg, 90 * deg] } }],
    ['3rrr', { mode: 'ik', path: { shape: { kind: 'segment', from: { x: 1, y: 0.6 }, to: { x: 1.2, y: 0.8 } }, phi: [10 * deg, 370 * deg] } }],
    ['3rrr', { mode: 'ik', path: { shape: { kind: 'polyline', points: [{ x: 1, y: 0.6 }, { x: 1.1, y: 0.7 }, { x: 1.25, y: 0.65 }] }, phi: [0, 0] } }],
    ['3rrr', { mode: 'fk', path: { from: [30 * deg, 120 * deg, 200 * deg], to: [40 * deg, 100 * deg, -150 * deg] } }],
  ] as const)('%s %j', (robot, def) => {
    const value = pathQueryValue(def);
    // Written as is in a link: no character needs percent-encoding.
    expect(encodeURIComponent(value)).toBe(value);
    const parsed = parsePathQuery(value, robot);
    expect(parsed.ok).toBe(true);
    if (!parsed.ok) return;
    const close = (a: unknown, b: unknown): void => {
      if (typeof a === 'number') expect(Math.abs(a - (b as number))).toBeLessThan(1e-9);
      else if (a && typeof a === 'object') {
        expect(Object.keys(a).sort()).toEqual(Object.keys(b as object).sort());
        for (const [k, v] of Object.entries(a)) close(v, (b as Record<string, unknown>)[k]);
      } else expect(a).toBe(b);
    };
    close(parsed.value, def);
  });
});

describe('freehand paths', () => {
  const pointArb = fc.record({ x: uniformArb(-3, 3), y: uniformArb(-3, 3) });

  test('Douglas–Peucker keeps every vertex within its tolerance, and both ends', () => {
    fc.assert(
      fc.property(fc.array(pointArb, { minLength: 2, maxLength: 60 }), uniformArb(0, 0.5), (points, tolerance) => {
        const simplified = simplifyPolyline(points, tolerance);
        expect(simplified[0]).toBe(points[0]);
        expect(simplified[simplified.length - 1]).toBe(points[points.length - 1]);
        for (const p of points) expect(distanceToPolyline(p, simplified)).toBeLessThanOrEqual(tolerance + 1e-12);
      }),
      { seed: 1316, numRuns: 150 },
    );
  });

  test('a 2 000-point trace fits in 64 points, a link under 2 000 characters, and stays near the trace', () => {
    // A wobbly spiral in the 3RRR's reach, as a finger draws it.
    const trace = Array.from({ length: 2000 }, (_, i) => {
      const t = i / 1999;
      const r = 0.05 + 0.3 * t + 0.01 * Math.sin(97 * t);
      return { x: 1 + r * Math.cos(12 * t), y: 0.6 + r * Math.sin(12 * t) };
    });
    const value = pathQueryValue({ mode: 'ik', path: { shape: { kind: 'polyline', points: trace }, phi: [0.17, 0.17] } });
    const parsed = parsePathQuery(value, '3rrr');
    if (!parsed.ok || parsed.value.mode !== 'ik' || parsed.value.path.shape.kind !== 'polyline') throw new Error(`refused: ${value}`);
    const kept = parsed.value.path.shape.points;
    expect(kept.length).toBeLessThanOrEqual(MAX_LINK_POINTS);
    const t = THREE_RRR_DEFAULT;
    const link = `https://example.org/m-parola/?${threeRRRQuery(t, t.theta, t.target, t.workingModes)}&lang=es&path=${encodeURIComponent(value)}`;
    expect(link.length).toBeLessThan(2000);
    // Within 2 % of the trace's size everywhere, both ways.
    const worst = Math.max(...trace.map((p) => distanceToPolyline(p, kept)));
    expect(worst).toBeLessThan(0.02 * 0.7);
    expect(Math.max(...kept.map((p) => distanceToPolyline(p, trace)))).toBeLessThan(1e-4);
  });

  test('a short trace is kept whole (to 4 decimals)', () => {
    const points = [{ x: 0.123456, y: 1 }, { x: 0.5, y: 1.25 }, { x: 1, y: 1 }];
    const parsed = parsePathQuery(pathQueryValue({ mode: 'ik', path: { shape: { kind: 'polyline', points } } }), 'five-bar');
    expect(parsed).toMatchObject({ ok: true, value: { path: { shape: { points: [{ x: 0.1235, y: 1 }, points[1], points[2]] } } } });
  });
});

describe('bad values are refused with a notice naming the key', () => {
  test.each([
    ['five-bar', 'seg_1_2_3', 'noticePath'],
    ['five-bar', 'seg_1_x_3_4', 'noticeNotNumber'],
    ['five-bar', 'seg_1_2_3_400', 'noticeOutOfRange'],
    ['five-bar', 'line_1_2_3_4', 'noticePath'],
    ['five-bar', 'circ_1_1_1_1_1', 'noticePath'],
    ['five-bar', 'circ_0_0_1_1_2', 'noticePath'],
    ['five-bar', 'seg_0_1_1_1~phi_0_10', 'noticePath'],
    ['five-bar', 'joint_1_2_3_4_5_6', 'noticePath'],
    ['five-bar', 'joint_1_2_3_999', 'noticeOutOfRange'],
    ['five-bar', 'poly_1_1', 'noticePath'],
    ['five-bar', `poly${'_1_1'.repeat(65)}`, 'noticePath'],
    ['3rrr', 'seg_1_1_2_2~phi_10', 'noticePath'],
    ['3rrr', 'seg_1_1_2_2~phi_10_NaN', 'noticeNotNumber'],
    ['3rrr', 'seg_1_1_2_2~phi_0_0~x', 'noticePath'],
    ['3rrr', 'joint_1_2_3_4', 'noticePath'],
    ['3rrr', '', 'noticePath'],
  ] as const)('%s %s', (robot, raw, id) => {
    const parsed = parsePathQuery(raw, robot);
    expect(parsed.ok).toBe(false);
    if (!parsed.ok) {
      expect(parsed.notice.id).toBe(id);
      expect(parsed.notice.values.key).toBe('path');
    }
  });
});
