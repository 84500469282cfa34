// What both legs-triangle robots (3RRR, 3-RPR) write the same way in their declarations: a link read that numbers or follows the forward roots, the branch line's root part, and the notices of the forward roots (each robot's own words).
import type { Notice } from '../../model/notice';
import type { LegsTriangleModel } from '../../model/legsTriangleModel';
import { fill } from '../robotKit';
import type { LabNotice, QueryRead } from '../robot';

/** A robot's link reader: its state, the numbers of the roots in link order, and whether only the joints changed. */
type RootsQueryParse<S> = (params: URLSearchParams, base: S) => { state: S; notices: Notice[]; slotsInLinkOrder: number[] | null; followJoints: boolean };

/** The declaration's query.read: the link's state applied with its roots' numbers, or followed when only the joints changed. */
export function rootsQueryRead<S>(
  parse: RootsQueryParse<S>,
): (params: URLSearchParams, model: { readonly state: S; apply(state: S, slotsInLinkOrder: readonly number[] | null, followJoints: boolean): void }) => QueryRead<S> {
  return (params, model) => {
    const { state, notices, slotsInLinkOrder, followJoints } = parse(params, model.state);
    return {
      state,
      notices,
      apply: () => {
        model.apply(state, slotsInLinkOrder, followJoints);
      },
    };
  };
}

/** The words these lines need, in the robot's own catalogue (its joints named: "turn the cranks", "slide the legs"). */
export type RootLineWords = Record<'rootLine' | 'rootKindReal' | 'rootKindComplex' | 'fkComplex' | 'fkComplexChosen' | 'fkNoReal' | 'fkDegenerate' | 'ikFromLastReal', string>;

/** What these lines read of the model, beyond the shared p2 views' interface. */
type RootsModel = LegsTriangleModel<unknown> & {
  readonly posture: { readonly reason: string };
  readonly chosenTurnedComplex: boolean;
  readonly startedFromLastReal: boolean;
};

/** The branch line's root part ("Solution: root 4 of 6, real (4 real)"; none in inverse mode) and its data-* for tests. */
export function rootLine(model: RootsModel, text: RootLineWords): { part: string | null; data: Record<'root' | 'rootReal' | 'realCount', string> } {
  const chosen = model.chosenRoot;
  const realCount = model.roots.filter((r) => r.real).length;
  return {
    part: chosen ? fill(text.rootLine, { n: String(chosen.slot + 1), kind: chosen.real ? text.rootKindReal : text.rootKindComplex, count: String(realCount) }) : null,
    data: {
      root: chosen ? String(chosen.slot + 1) : '',
      rootReal: chosen ? String(chosen.real) : '',
      realCount: model.state.mode === 'fk' ? String(realCount) : '',
    },
  };
}

/**
 * The notice of the forward roots, first of the robot's notices: the cusp loop's word while the lab is as the loop left
 * it; a complex root ("met another one at a singularity" only when it did, a root tapped or loaded complex is said to be
 * complex); a degenerate design; inverse mode started from the last real posture. Null when none of them holds.
 */
export function rootsNotice(model: RootsModel, text: RootLineWords, cusp: { readonly text: string } | null, still: boolean): LabNotice | null {
  if (cusp) return { message: cusp.text, info: true, still };
  const reason = model.posture.reason;
  if (reason === 'fk-complex') {
    const realCount = model.roots.filter((r) => r.real).length;
    return { message: model.chosenTurnedComplex ? text.fkComplex : realCount === 0 ? text.fkNoReal : text.fkComplexChosen, still };
  }
  if (reason === 'fk-degenerate') return { message: text.fkDegenerate, still };
  // Only in inverse mode, where the posture closes (it is the last real one): no robot's open-posture notice can hold then.
  if (model.startedFromLastReal) return { message: text.ikFromLastReal, info: true, still };
  return null;
}
