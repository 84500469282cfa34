// The `roots` key of a legs-triangle robot's link (3RRR, 3-RPR): the six forward roots' numbers listed in a history-free order, so a link rebuilds the numbering the lab had (issue 10 §2).
//
// The lab numbers the roots by continuity (legsTriangleRoots.ts), so the numbers depend on how the student got there. A link
// cannot replay that history; it lists instead, for the roots sorted by a rule that only looks at the roots themselves,
// which number each one had. The rule has to survive a link's rounding (angles to ~1e-10): it sorts by Re φ alone, not
// real roots first, because near a singularity a pair of close real roots may come back as a close complex pair; a
// conjugate pair (equal Re φ, up to rounding) is ordered by Im φ; and the circle of Re φ is cut just above −π, so a root
// at φ = π, which rounding may turn into −π, stays last. Two roots can still swap places in the list only when they
// agree to about 1e-5 rad (near a double root rounding moves them by its square root), where their drawings agree too.
import { wrapAngle, type Complex } from '../core';
import { notice } from './notice';
import { radians, type Parsed } from './queryValues';
import type { TrackedRoot } from './legsTriangleModel';

/** Roots whose Re φ differ by at most this (radians) are ordered by Im φ: a conjugate pair, as the solver rounds it. */
export const SAME_RE = 1e-6;

/** Re φ on the circle cut at −π + SAME_RE: a root at −π (up to rounding) counts as +π. */
function sortKey(re: number): number {
  const w = wrapAngle(re);
  return w <= -Math.PI + SAME_RE ? w + 2 * Math.PI : w;
}

/** Indices of `phis` in link order: by Re φ from −180° to 180°; roots with the same Re φ (to SAME_RE) by Im φ, negative first. */
export function linkOrder(phis: readonly Complex[]): number[] {
  const key = phis.map((p) => sortKey(p.re));
  const at = (i: number): number => key[i] ?? 0;
  const im = (i: number): number => phis[i]?.im ?? 0;
  const order = phis.map((_, i) => i).sort((a, b) => at(a) - at(b));
  // Runs of neighbours with the same Re φ are sorted by Im φ.
  for (let start = 0; start < order.length; ) {
    let end = start + 1;
    while (end < order.length && at(order[end] ?? 0) - at(order[end - 1] ?? 0) <= SAME_RE) end++;
    if (end - start > 1) {
      const run = order.slice(start, end).sort((a, b) => im(a) - im(b));
      order.splice(start, run.length, ...run);
    }
    start = end;
  }
  return order;
}

/** The `roots` value: the roots' numbers (slot + 1) in link order, e.g. "125634"; "" when there are no roots. */
export function rootOrderKey(roots: readonly TrackedRoot[]): string {
  if (roots.length !== 6) return '';
  return linkOrder(roots.map((r) => r.phi)).map((i) => String((roots[i]?.slot ?? 0) + 1)).join('');
}

/** Reads a `roots` value: six digits 1–6, each once. The value is the slots (0-based) in link order. */
export function parseRootOrder(key: string, raw: string): Parsed<number[]> {
  const text = raw.trim();
  if (!/^[1-6]{6}$/.test(text) || new Set(text).size !== 6) return { ok: false, notice: notice('noticeRootOrder', { key, raw: text }) };
  return { ok: true, value: Array.from(text, (c) => Number(c) - 1) };
}

/**
 * Im φ of the chosen root in a link (degrees). It grows without bound only as a root nears t = ±i, where the solver's
 * digits are gone anyway; the lab writes at most this, and compares roots with Im φ clipped to it.
 */
export const PHI_IM_RANGE = { min: -3600, max: 3600 } as const;
const PHI_IM_MAX = radians(PHI_IM_RANGE.max);
export const clipIm = (p: Complex): Complex => ({ re: p.re, im: Math.max(-PHI_IM_MAX, Math.min(PHI_IM_MAX, p.im)) });
