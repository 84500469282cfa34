// The six root rows of a legs-triangle robot's interaction table (DESIGN.md §5): a disc per forward root in p2's complex φ plane, tapped to show that solution in forward mode.
import type { Catalogue } from '../../i18n/en';
import type { LegsTriangleModel } from '../../model/legsTriangleModel';
import type { HandleDecl, RobotModel } from '../robot';

/** Root `slot`'s row; `hint`: the tap's words in the robot's catalogue. */
export function rootRow<M extends LegsTriangleModel<unknown> & RobotModel>(slot: number, hint: (text: Catalogue) => string): HandleDecl<M> {
  return {
    name: `root${String(slot + 1)}`,
    kind: 'root',
    panel: 'p2',
    // Its place in the plane (Re φ, Im φ); the panel fans out discs that would hide each other.
    at: (m) => {
      const r = m.roots[slot];
      return r ? { x: r.phi.re, y: r.phi.im } : { x: Number.NaN, y: Number.NaN };
    },
    fk: {
      tap: (m) => {
        m.chooseRoot(slot);
      },
      when: (m) => m.roots[slot] !== undefined,
      hint,
    },
    ik: { tap: () => undefined, when: () => false, hint },
  };
}

/** All six. */
export const rootRows = <M extends LegsTriangleModel<unknown> & RobotModel>(hint: (text: Catalogue) => string): HandleDecl<M>[] =>
  [0, 1, 2, 3, 4, 5].map((slot) => rootRow<M>(slot, hint));
