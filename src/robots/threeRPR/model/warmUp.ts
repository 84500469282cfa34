// The 3-RPR's rounds of the idle-time JIT warm-up (src/model/warmUp.ts): a throwaway model driven through a leg drag in forward mode and a platform move and turn in inverse mode.
import type { WarmUp } from '../../../model/warmUp';
import { ThreeRPRModel } from './ThreeRPRModel';

export const threeRPRWarmUp: WarmUp = () => {
  const three = new ThreeRPRModel();
  return (k) => {
    three.setMode('fk');
    const leg = (k % 3) as 0 | 1 | 2;
    const rho = three.posture.rho;
    three.setLeg(leg, rho[leg] + (k % 2 === 0 ? 0.002 : -0.002));
    const drawn = three.roots.length + three.workspace.length;
    three.setMode('ik');
    const pose = three.posture.pose;
    if (pose) three.setTarget({ x: pose.x + 0.002, y: pose.y, phi: pose.phi + 0.002 });
    return drawn + three.workspace.length;
  };
};
