// Test oracle for condition numbers, independent of the core: exact dyadic (BigInt) arithmetic on the matrix entries, singular values from the characteristic polynomial of MᵀM.
//
// Every double is a dyadic rational n·2^e, so sums and products of them are exact in BigInt. For a given matrix M
// (entries built exactly from double inputs), σ² are the roots of det(λ − MᵀM): for 2×2 in closed form with an
// integer square root carried to 128 extra bits, for 3×3 located by Newton in double and then confirmed by an exact
// sign change of the cubic in a bracket of relative width ≤ 1e-12 (bisected further in exact arithmetic). The result
// is κ of the exactly rounded inputs, to ~1e-13 relative: far below the 1e-9 the core must meet.

export type Dyadic = { n: bigint; e: number };

export function dyadic(x: number): Dyadic {
  if (!Number.isFinite(x)) throw new RangeError(`not finite: ${x}`);
  if (x === 0) return { n: 0n, e: 0 };
  let m = x;
  let e = 0;
  // Doubling is exact; at most 1074 steps for a subnormal.
  while (!Number.isInteger(m)) {
    m *= 2;
    e--;
  }
  return { n: BigInt(m), e };
}

export const add = (a: Dyadic, b: Dyadic): Dyadic => {
  if (a.e === b.e) return { n: a.n + b.n, e: a.e };
  return a.e > b.e ? { n: (a.n << BigInt(a.e - b.e)) + b.n, e: b.e } : { n: a.n + (b.n << BigInt(b.e - a.e)), e: a.e };
};
export const neg = (a: Dyadic): Dyadic => ({ n: -a.n, e: a.e });
export const sub = (a: Dyadic, b: Dyadic): Dyadic => add(a, neg(b));
export const mul = (a: Dyadic, b: Dyadic): Dyadic => ({ n: a.n * b.n, e: a.e + b.e });
export const sum = (...xs: Dyadic[]): Dyadic => xs.reduce(add, { n: 0n, e: 0 });
export const sign = (a: Dyadic): number => (a.n > 0n ? 1 : a.n < 0n ? -1 : 0);
export const abs = (a: Dyadic): Dyadic => (a.n < 0n ? neg(a) : a);
const half = (a: Dyadic): Dyadic => ({ n: a.n, e: a.e - 1 });

const bitLength = (n: bigint): number => (n === 0n ? 0 : (n < 0n ? -n : n).toString(2).length);

/** a/b as the nearest double (a, b ≠ 0 for b), to ~2^-60 relative. */
export function ratio(a: Dyadic, b: Dyadic): number {
  if (b.n === 0n) throw new RangeError('division by zero');
  if (a.n === 0n) return 0;
  // Scale so the integer quotient has ~80 bits, whichever of a and b is the longer.
  const shift = 80 + bitLength(b.n) - bitLength(a.n);
  const q = shift >= 0 ? (a.n << BigInt(shift)) / b.n : a.n / (b.n << BigInt(-shift));
  return scaleByPowerOfTwo(Number(q), a.e - b.e - shift);
}

export const toNumber = (a: Dyadic): number => ratio(a, { n: 1n, e: 0 });

/** x·2^k without overflow or underflow in the intermediate power of two. */
function scaleByPowerOfTwo(x: number, k: number): number {
  let v = x;
  let r = k;
  while (r > 1000) {
    v *= 2 ** 1000;
    r -= 1000;
  }
  while (r < -1000) {
    v *= 2 ** -1000;
    r += 1000;
  }
  return v * 2 ** r;
}

function isqrt(n: bigint): bigint {
  if (n < 2n) return n;
  let x = 1n << BigInt(Math.ceil(bitLength(n) / 2));
  for (;;) {
    const y = (x + n / x) >> 1n;
    if (y >= x) return x;
    x = y;
  }
}

/** √a to ~2^-128 relative (a ≥ 0). */
function sqrt(a: Dyadic): Dyadic {
  let { n, e } = a;
  if (e % 2 !== 0) {
    n <<= 1n;
    e -= 1;
  }
  return { n: isqrt(n << 256n), e: e / 2 - 128 };
}

export type DyadicMatrix = Dyadic[][];

export const toDyadicMatrix = (m: readonly (readonly number[])[]): DyadicMatrix => m.map((row) => row.map(dyadic));

const at = (m: DyadicMatrix, i: number, j: number): Dyadic => {
  const v = m[i]?.[j];
  if (!v) throw new RangeError(`no entry ${i}, ${j}`);
  return v;
};

export function matMul(a: DyadicMatrix, b: DyadicMatrix): DyadicMatrix {
  const n = a.length;
  const p = (b[0] ?? []).length;
  return Array.from({ length: n }, (_, i) => Array.from({ length: p }, (_, j) => sum(...b.map((_, k) => mul(at(a, i, k), at(b, k, j))))));
}

const minor2 = (m: DyadicMatrix, r0: number, r1: number, c0: number, c1: number): Dyadic =>
  sub(mul(at(m, r0, c0), at(m, r1, c1)), mul(at(m, r0, c1), at(m, r1, c0)));

export function det(m: DyadicMatrix): Dyadic {
  if (m.length === 2) return minor2(m, 0, 1, 0, 1);
  return sum(
    mul(at(m, 0, 0), minor2(m, 1, 2, 1, 2)),
    neg(mul(at(m, 0, 1), minor2(m, 1, 2, 0, 2))),
    mul(at(m, 0, 2), minor2(m, 1, 2, 0, 1)),
  );
}

/** Adjugate of a 2×2 or 3×3 matrix (transposed cofactors), exact. */
export function adjugate(m: DyadicMatrix): DyadicMatrix {
  if (m.length === 2) {
    return [
      [at(m, 1, 1), neg(at(m, 0, 1))],
      [neg(at(m, 1, 0)), at(m, 0, 0)],
    ];
  }
  const others = [
    [1, 2],
    [0, 2],
    [0, 1],
  ] as const;
  return [0, 1, 2].map((i) =>
    [0, 1, 2].map((j) => {
      // adj[i][j] = (−1)^{i+j}·minor of m without row j and column i.
      const [r0, r1] = others[j] as readonly [number, number];
      const [c0, c1] = others[i] as readonly [number, number];
      const minor = minor2(m, r0, r1, c0, c1);
      return (i + j) % 2 === 0 ? minor : neg(minor);
    }),
  );
}

const frobenius2 = (m: DyadicMatrix): Dyadic => sum(...m.flat().map((v) => mul(v, v)));

/** κ = σmax/σmin of an exact 2×2 matrix; Infinity when it is singular. */
export function exactKappa2(m: DyadicMatrix): number {
  const d = det(m);
  if (d.n === 0n) return Infinity;
  const t = frobenius2(m);
  // σ1² + σ2² = t, σ1σ2 = |d|: κ = σ1²/|d| = (t + √(t² − 4d²))/(2|d|).
  const s = sqrt(sub(mul(t, t), mul({ n: 4n, e: 0 }, mul(d, d))));
  return ratio(add(t, s), mul({ n: 2n, e: 0 }, abs(d)));
}

/** Coefficients of det(λ − MᵀM) = λ³ − c2·λ² + c1·λ − c0 for a 3×3 M: c2 = |M|², c1 = |adj M|², c0 = det(M)². */
function characteristic3(m: DyadicMatrix): { c2: Dyadic; c1: Dyadic; c0: Dyadic } {
  const d = det(m);
  return { c2: frobenius2(m), c1: frobenius2(adjugate(m)), c0: mul(d, d) };
}

/** Finds the root of the cubic near `estimate`, confirmed by an exact sign change, to ~1e-15 relative; null if unconfirmed. */
function confirmRoot(p: (x: Dyadic) => number, estimate: number): Dyadic | null {
  for (const width of [1e-13, 1e-11, 1e-9, 1e-7]) {
    let lo = dyadic(estimate * (1 - width));
    let hi = dyadic(estimate * (1 + width));
    const sLo = p(lo);
    const sHi = p(hi);
    if (sLo === 0) return lo;
    if (sHi === 0) return hi;
    if (sLo === sHi) continue;
    // Bisect in exact arithmetic until the bracket is below 1e-16 relative.
    for (let k = 0; k < 40 && (toNumber(sub(hi, lo)) > 1e-16 * estimate); k++) {
      const mid = half(add(lo, hi));
      const s = p(mid);
      if (s === 0) return mid;
      if (s === sLo) lo = mid;
      else hi = mid;
    }
    return half(add(lo, hi));
  }
  return null;
}

/**
 * κ = σmax/σmin of an exact 3×3 matrix (Infinity when singular), or null when the smallest and middle (or largest)
 * eigenvalues of MᵀM are too close for the oracle to separate (then the caller compares elsewhere).
 */
export function exactKappa3(m: DyadicMatrix): number | null {
  const { c2, c1, c0 } = characteristic3(m);
  if (c0.n === 0n) return Infinity;
  const p = (x: Dyadic): number => {
    const x2 = mul(x, x);
    return sign(sum(mul(x2, x), neg(mul(c2, x2)), mul(c1, x), neg(c0)));
  };
  const C2 = toNumber(c2), C1 = toNumber(c1), C0 = toNumber(c0);
  const f = (x: number): number => ((x - C2) * x + C1) * x - C0;
  const df = (x: number): number => (3 * x - 2 * C2) * x + C1;
  // Newton from below the smallest root (c0/c1 ≤ λmin; p is concave and rising there) and from above the largest
  // (c2 ≥ λmax; convex and rising there): both converge monotonically.
  let small = C0 / C1;
  let large = C2;
  for (let k = 0; k < 200; k++) {
    const stepSmall = f(small) / df(small);
    const stepLarge = f(large) / df(large);
    if (Number.isFinite(stepSmall)) small -= stepSmall;
    if (Number.isFinite(stepLarge)) large -= stepLarge;
  }
  const lambdaMin = confirmRoot(p, small);
  const lambdaMax = confirmRoot(p, large);
  if (!lambdaMin || !lambdaMax) return null;
  return Math.sqrt(ratio(lambdaMax, lambdaMin));
}
