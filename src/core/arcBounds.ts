// Bounding box of workspace boundary arcs: the rectangle a dexterity map must cover to see the whole workspace.
import type { Arc } from './annulusBoundary';

export type Bounds = { xMin: number; xMax: number; yMin: number; yMax: number };

const QUARTER = Math.PI / 2;

/** Smallest axis-aligned box holding every arc (end points and the axis extremes the arcs pass), or null for no arcs. */
export function arcsBounds(arcs: readonly Arc[]): Bounds | null {
  if (arcs.length === 0) return null;
  let xMin = Infinity, xMax = -Infinity, yMin = Infinity, yMax = -Infinity;
  const take = (arc: Arc, angle: number): void => {
    const x = arc.center.x + arc.radius * Math.cos(angle);
    const y = arc.center.y + arc.radius * Math.sin(angle);
    xMin = Math.min(xMin, x);
    xMax = Math.max(xMax, x);
    yMin = Math.min(yMin, y);
    yMax = Math.max(yMax, y);
  };
  for (const arc of arcs) {
    take(arc, arc.start);
    take(arc, arc.end);
    // Quarter turns k·π/2 inside (start, end): the arc's extreme points along x and y.
    for (let k = Math.ceil(arc.start / QUARTER); k * QUARTER < arc.end; k++) take(arc, k * QUARTER);
  }
  return { xMin, xMax, yMin, yMax };
}
