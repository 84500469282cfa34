// Idle-time JIT warm-up: drives throwaway models through the paths a drag takes, so the first real drag is not slow.
//
// A JavaScript engine compiles a function to fast code only after it has run a number of times; until then a geometry
// drag's first frames run the curve code in the interpreter and can take longer than a frame on a slow phone
// (measured: the first five frames of a five-bar B1 drag at 4× CPU throttling took up to 18 ms, the rest ~4 ms).
// Running the same code on models nobody shows, in idle time after load, moves that cost out of the student's first drag.
import type { Vec2 } from '../core';
import { FiveBarModel } from '../robots/fiveBar/model/FiveBarModel';
import { ThreeRRRModel } from '../robots/threeRRR/model/ThreeRRRModel';

/** One warm-up step: a small change to a throwaway model and a read of what a frame would draw (its size, returned). */
export type WarmUpStep = () => number;

/** The steps, in order; each is cheap (about a frame's kinematics), so an idle callback can run a few at a time. */
export function warmUpSteps(rounds = 12): WarmUpStep[] {
  const five = new FiveBarModel();
  const three = new ThreeRRRModel();
  const steps: WarmUpStep[] = [];
  const wiggle = (p: Vec2, k: number, size: number): Vec2 => ({ x: p.x + size * Math.cos(k), y: p.y + size * Math.sin(k) });
  for (let k = 0; k < rounds; k++) {
    steps.push(() => {
      const p = five.posture;
      five.setTheta(p.theta[0] + 0.01, p.theta[1] - 0.01);
      five.moveB1(wiggle(five.posture.B1, k, 0.01));
      five.moveB2(wiggle(five.posture.B2, k, 0.01));
      const drawn = five.workspace.length + five.jointSingularCurves.length;
      five.setMode(k % 2 === 0 ? 'ik' : 'fk');
      return drawn + five.taskSingularCurves.length;
    });
    steps.push(() => {
      const p = three.posture;
      three.setMode('fk');
      three.setTheta([p.theta[0] + 0.01, p.theta[1], p.theta[2] - 0.01]);
      const chain = k % 3 === 0 ? 0 : k % 3 === 1 ? 1 : 2;
      const elbows = [three.posture.D, three.posture.E, three.posture.F] as const;
      three.moveElbow(chain, wiggle(elbows[chain], k, 0.005));
      const drawn = three.roots.length + three.workspace.length + (three.singularityAid ? 1 : 0);
      three.setMode('ik');
      const pose = three.posture.pose;
      if (pose) three.setTarget({ x: pose.x + 0.002, y: pose.y, phi: pose.phi + 0.002 });
      return drawn + three.workspace.length;
    });
  }
  return steps;
}
