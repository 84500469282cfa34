// The five-bar's rounds of the idle-time JIT warm-up (src/model/warmUp.ts): a throwaway model driven through a crank, B1 and B2 drag and a mode switch.
import { wiggle, type WarmUp } from '../../../model/warmUp';
import { FiveBarModel } from './FiveBarModel';

export const fiveBarWarmUp: WarmUp = () => {
  const five = new FiveBarModel();
  return (k) => {
    const p = five.posture;
    five.setTheta(p.theta[0] + 0.01, p.theta[1] - 0.01);
    five.moveB1(wiggle(five.posture.B1, k, 0.01));
    five.moveB2(wiggle(five.posture.B2, k, 0.01));
    const drawn = five.workspace.length + five.jointSingularCurves.length;
    five.setMode(k % 2 === 0 ? 'ik' : 'fk');
    return drawn + five.taskSingularCurves.length;
  };
};
