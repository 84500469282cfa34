// Idle-time JIT warm-up: drives throwaway models through the paths a drag takes, so the first real drag is not slow.
//
// A JavaScript engine compiles a function to fast code only after it has run a number of times; until then a geometry
// drag's first frames run the curve code in the interpreter and can take longer than a frame on a slow phone
// (measured: the first five frames of a five-bar B1 drag at 4× CPU throttling took up to 18 ms, the rest ~4 ms).
// Running the same code on models nobody shows, in idle time after load, moves that cost out of the student's first drag.
// Each robot brings its own rounds (src/robots/<robot>/model/warmUp.ts, issue 21); this interleaves them.

import type { Vec2 } from '../core';

/** A point moved by `size` in direction k (radians): the small changes the rounds make. */
export const wiggle = (p: Vec2, k: number, size: number): Vec2 => ({ x: p.x + size * Math.cos(k), y: p.y + size * Math.sin(k) });

/** One warm-up step: a small change to a throwaway model and a read of what a frame would draw (its size, returned). */
export type WarmUpStep = () => number;

/** A robot's warm-up: makes its throwaway model and returns its round k (a step, about a frame's kinematics). */
export type WarmUp = () => (k: number) => number;

/** The steps, in order, the robots' rounds interleaved; each is cheap, so an idle callback can run a few at a time. */
export function warmUpSteps(robots: readonly WarmUp[], rounds = 12): WarmUpStep[] {
  const models = robots.map((warmUp) => warmUp());
  const steps: WarmUpStep[] = [];
  for (let k = 0; k < rounds; k++) {
    for (const round of models) steps.push(() => round(k));
  }
  return steps;
}
