// Round trip of the polylines a worker packs for the page (src/view/polylinePack.ts).
import { describe, expect, it } from 'vitest';
import { packPolylines, unpackPolylines } from '../../src/view/polylinePack';

describe('packPolylines / unpackPolylines', () => {
  it('gives back the same polylines, empty ones and exact coordinates included', () => {
    const lines = [
      [{ x: 0.1, y: -2.5 }, { x: Math.PI, y: 1e-300 }, { x: -0, y: 7 }],
      [],
      [{ x: 1 / 3, y: -1 / 7 }],
    ];
    const packed = packPolylines(lines);
    expect(Array.from(packed.lengths)).toEqual([3, 0, 1]);
    expect(packed.xy.length).toBe(8);
    expect(unpackPolylines(packed)).toEqual(lines);
  });

  it('packs nothing into empty arrays and back', () => {
    const packed = packPolylines([]);
    expect(packed.xy.length).toBe(0);
    expect(unpackPolylines(packed)).toEqual([]);
  });

  it('draws nothing from arrays that do not agree', () => {
    expect(unpackPolylines({ xy: new Float64Array(3), lengths: Int32Array.from([2]) })).toEqual([]);
    expect(unpackPolylines({ xy: new Float64Array(2), lengths: Int32Array.from([2, -1]) })).toEqual([]);
  });
});
