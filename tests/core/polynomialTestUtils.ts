// Shared helpers for the polynomial tests: polynomials from their roots, real roots, conjugate pairs, distance.
import type { Complex } from '../../src/core';

/** Ascending coefficients of lead·Π (z − r) for real or conjugate-paired roots (the product is real). */
export function fromRoots(roots: readonly Complex[], lead = 1): number[] {
  let re = [lead];
  let im = [0];
  for (const r of roots) {
    const nre = new Array<number>(re.length + 1).fill(0);
    const nim = new Array<number>(re.length + 1).fill(0);
    re.forEach((v, k) => {
      const w = im[k] as number;
      nre[k + 1] = (nre[k + 1] as number) + v;
      nim[k + 1] = (nim[k + 1] as number) + w;
      nre[k] = (nre[k] as number) - (v * r.re - w * r.im);
      nim[k] = (nim[k] as number) - (v * r.im + w * r.re);
    });
    re = nre;
    im = nim;
  }
  return re;
}

export const dist = (a: Complex, b: Complex): number => Math.hypot(a.re - b.re, a.im - b.im);
export const real = (...xs: number[]): Complex[] => xs.map((re) => ({ re, im: 0 }));
export const pair = (re: number, im: number): Complex[] => [
  { re, im },
  { re, im: -im },
];
