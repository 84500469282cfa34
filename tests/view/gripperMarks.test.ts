// The marks at the gripper: a bounded ellipse is drawn to scale along its axis; an unbounded one stays finite on screen and says "→ ∞"; the rotation gauge says so at a type-2 singularity.
import { describe, expect, test } from 'vitest';
import { drawEllipse, drawGauge } from '../../src/view/dexterity/gripperMarks';
import type { Sketch } from '../../src/view/vectorSketch';

/** A Sketch that records the points and texts drawn. */
function recorder(): { ctx: Sketch; points: [number, number][]; texts: string[] } {
  const points: [number, number][] = [];
  const texts: string[] = [];
  const ctx = {
    beginPath() {}, closePath() {}, stroke() {}, fill() {}, save() {}, restore() {}, setLineDash() {}, rect() {}, strokeRect() {}, fillRect() {},
    moveTo(x: number, y: number) { points.push([x, y]); },
    lineTo(x: number, y: number) { points.push([x, y]); },
    arc(x: number, y: number, r: number, a: number, b: number) { points.push([x + r * Math.cos(a), y + r * Math.sin(a)], [x + r * Math.cos(b), y + r * Math.sin(b)]); },
    fillText(t: string, x: number, y: number) { texts.push(t); points.push([x, y]); },
    strokeStyle: '', fillStyle: '', lineWidth: 1, lineCap: 'butt', lineJoin: 'miter', font: '', textAlign: 'left', textBaseline: 'alphabetic', globalAlpha: 1,
  } as unknown as Sketch;
  return { ctx, points, texts };
}

const centre = { x: 200, y: 150 };

describe('drawEllipse', () => {
  test('a bounded ellipse: its farthest point is the major semi-axis × scale along its angle (y up in the model, down on screen)', () => {
    const { ctx, points, texts } = recorder();
    drawEllipse(ctx, centre, { major: 0.5, minor: 0.2, angle: Math.PI / 6, unbounded: false }, 100, 2000, '#000', [], 'v');
    expect(texts).toEqual(['v']);
    const far = points.slice(0, -1).reduce((best, p) => (Math.hypot(p[0] - centre.x, p[1] - centre.y) > Math.hypot(best[0] - centre.x, best[1] - centre.y) ? p : best));
    expect(Math.hypot(far[0] - centre.x, far[1] - centre.y)).toBeCloseTo(50, 6);
    // Either end of the major axis: the direction modulo a half turn.
    expect(Math.sin(Math.atan2(-(far[1] - centre.y), far[0] - centre.x) - Math.PI / 6)).toBeCloseTo(0, 6);
  });

  test.each([
    [{ major: Infinity, minor: 0.3, angle: 0.4, unbounded: true }],
    [{ major: Infinity, minor: Infinity, angle: 0, unbounded: true }],
    [{ major: 1e300, minor: 1e-300, angle: -1.2, unbounded: false }],
  ])('%o is cut at the reach, finite, and labelled → ∞', (e) => {
    const { ctx, points, texts } = recorder();
    drawEllipse(ctx, centre, e, 100, 1500, '#000', [], 'f');
    expect(texts).toEqual(['f → ∞']);
    for (const [x, y] of points) {
      expect(Number.isFinite(x) && Number.isFinite(y)).toBe(true);
      expect(Math.hypot(x - centre.x, y - centre.y)).toBeLessThanOrEqual(1500 * Math.SQRT2 + 1);
    }
  });
});

describe('drawGauge', () => {
  test('finite turns draw an arc of ± that angle; an infinite one says → ∞ and stays finite', () => {
    const finite = recorder();
    drawGauge(finite.ctx, centre, 0.5, '#000');
    expect(finite.texts).toEqual(['φ̇']);
    const infinite = recorder();
    drawGauge(infinite.ctx, centre, Infinity, '#000');
    expect(infinite.texts).toEqual(['φ̇ → ∞']);
    for (const [x, y] of infinite.points) expect(Number.isFinite(x) && Number.isFinite(y)).toBe(true);
  });
});
