// The 3RRR's rounds of the idle-time JIT warm-up (src/model/warmUp.ts): a throwaway model driven through a crank and an elbow drag in forward mode and a platform move in inverse mode.
import { wiggle, type WarmUp } from '../../../model/warmUp';
import { ThreeRRRModel } from './ThreeRRRModel';

export const threeRRRWarmUp: WarmUp = () => {
  const three = new ThreeRRRModel();
  return (k) => {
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
  };
};
