// Polylines packed into two typed arrays and back, so a worker hands them to the page as transferred buffers instead of a structured clone of thousands of small objects.
import type { Vec2 } from '../core';

/** Every point's x and y in order (`xy`), and how many points each polyline has (`lengths`). */
export type PackedPolylines = { xy: Float64Array; lengths: Int32Array };

export function packPolylines(lines: readonly (readonly Vec2[])[]): PackedPolylines {
  const lengths = Int32Array.from(lines, (line) => line.length);
  const xy = new Float64Array(2 * lengths.reduce((sum, n) => sum + n, 0));
  let at = 0;
  for (const line of lines) {
    for (const p of line) {
      xy[at++] = p.x;
      xy[at++] = p.y;
    }
  }
  return { xy, lengths };
}

/** The polylines of packPolylines, or [] if the arrays do not agree (a damaged message draws nothing, never NaN). */
export function unpackPolylines({ xy, lengths }: PackedPolylines): Vec2[][] {
  const total = lengths.reduce((sum, n) => sum + n, 0);
  if (xy.length !== 2 * total || lengths.some((n) => n < 0)) return [];
  const lines: Vec2[][] = [];
  let at = 0;
  for (const n of lengths) {
    const line: Vec2[] = [];
    for (let i = 0; i < n; i++, at += 2) line.push({ x: xy[at] as number, y: xy[at + 1] as number });
    lines.push(line);
  }
  return lines;
}
