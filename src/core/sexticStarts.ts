// Aberth starting points next to every root of the 3RRR sextic in t = tan(ψ/2), so that Aberth needs about one correction per root.
//
// Why: from points on a circle Aberth–Ehrlich spends ~7 sweeps (~39 corrections per call on the reference cases)
// finding its way to the roots; started next to every root it needs about one correction each, and these starts
// cost less than two sweeps. Aberth still refines all six roots together against the sextic itself, so its stopping
// test and its keeping of near-double roots apart (DESIGN.md §3, trap 2) are unchanged. But a misplaced start is not
// harmless: a complex pair given two real starts (a Halley stall beside a local extremum of p, or a pair a few 1e-6
// off the axis just past a singularity) stays on the real axis, where Aberth cannot settle. threeRRRForward therefore
// caps the sweeps from these starts and solves again from cold starts when the cap is reached.
//  1. The sign of the sextic on GRID points ψ_k brackets every real root alone in its cell. P(ψ) = p(t)/(1 + t²)³ has
//     the sign of p and is continuous through ψ = π, so the cell across t = ±∞ is searched too, in u = 1/t.
//  2. Each bracket is narrowed by Halley's method, safeguarded by bisection (it never leaves its cell).
//  3. The other roots (complex ones, and real pairs that shared a cell) are those of what is left: with four real
//     roots, a quadratic whose sum and product of roots Vieta gives; with two, the deflated quartic (Ferrari).
//  4. With no real root bracketed, the deepest minimum of |P| on the grid marks the pair nearest the real axis:
//     Bairstow's method refines that quadratic factor, and its quartic quotient gives the other four.
// Should any of this fail (Bairstow not converging, a non-finite start), the caller starts from circles instead.

/** Cells of the ψ grid: 15° each, so two real roots share a cell only when they are closer than that. */
const GRID = 24;
/** t_k = tan(ψ_k/2) for ψ_k = −π + (k + ½)·2π/GRID, increasing in k; the cell from ψ_{GRID−1} to ψ_0 + 2π wraps through t = ∞. */
const GRID_T = Float64Array.from({ length: GRID }, (_, k) => Math.tan((-Math.PI + ((k + 0.5) * 2 * Math.PI) / GRID) / 2));
/** Halley steps per bracket at most; each step at least halves the bracket, and near the root triples its digits. */
const REFINE_STEPS = 8;
/** A step below this (relative to |t|) leaves the root accurate to ~(1e-4)³ (cubic convergence): Aberth does the rest. */
const REFINE_DONE = 1e-4;

/** cos⁶(ψ_k/2) = 1/(1 + t_k²)³: P(ψ_k) = p(t_k)·GRID_W[k] is continuous in ψ, so neighbouring values compare. */
const GRID_W = Float64Array.from(GRID_T, (t) => 1 / (1 + t * t) ** 3);
/** Bairstow iterations at most: from the grid's parabola four in five calls converge within six, all but ~0.5% within twenty. */
const BAIRSTOW_STEPS = 20;
/** A Bairstow correction below this (relative to the factor's coefficients) has converged. */
const BAIRSTOW_DONE = 1e-10;

const values = new Float64Array(GRID);
/** The sextic with the real roots found so far divided out (ascending). */
const rest = new Float64Array(7);
/** The sextic with its coefficients reversed: the polynomial in u = 1/t, for the cell through t = ∞. */
const reversed = new Float64Array(7);

/**
 * The root of the degree-6 polynomial a in the bracket lo < hi, where a(lo) = fLo and a(hi) = fHi have opposite
 * signs: regula falsi for the first point, then Halley's method (cubic convergence: two or three steps from there),
 * bisecting whenever a step would leave the bracket.
 */
function rootInBracket(a: Float64Array, lo: number, hi: number, fLo: number, fHi: number): number {
  const a0 = a[0] as number, a1 = a[1] as number, a2 = a[2] as number, a3 = a[3] as number;
  const a4 = a[4] as number, a5 = a[5] as number, a6 = a[6] as number;
  // Coefficients of p′ and p″/2, so the three Horner chains run side by side.
  const d2 = 2 * a2, d3 = 3 * a3, d4 = 4 * a4, d5 = 5 * a5, d6 = 6 * a6;
  const h4 = 6 * a4, h5 = 10 * a5, h6 = 15 * a6;
  const loNegative = fLo < 0;
  let x = lo - (fLo * (hi - lo)) / (fHi - fLo);
  for (let k = 0; k < REFINE_STEPS; k++) {
    const p = a0 + x * (a1 + x * (a2 + x * (a3 + x * (a4 + x * (a5 + x * a6)))));
    if (p === 0) return x;
    const d = a1 + x * (d2 + x * (d3 + x * (d4 + x * (d5 + x * d6))));
    const h = a2 + x * (d3 + x * (h4 + x * (h5 + x * h6)));
    if ((p < 0) === loNegative) lo = x;
    else hi = x;
    let next = x - (p * d) / (d * d - p * h);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const step = next - x;
    x = next;
    if (Math.abs(step) <= REFINE_DONE * Math.abs(x)) break;
  }
  return x;
}

/**
 * rest ← rest/(t − r) for a root r of rest (degree deg), the remainder dropped. Forward from the top when r is
 * smaller than the typical root (|r|⁶ below mean6, the product of the six root moduli), backward from the constant
 * term otherwise: each direction is stable for its kind of root (Wilkinson, Rounding Errors in Algebraic Processes).
 */
function divideOut(deg: number, r: number, mean6: number): void {
  const r2 = r * r;
  if (r2 * r2 * r2 <= mean6) {
    let carry = rest[deg] as number;
    for (let k = deg - 1; k >= 0; k--) {
      const v = rest[k] as number;
      rest[k] = carry;
      carry = v + r * carry;
    }
  } else {
    let previous = -(rest[0] as number) / r;
    rest[0] = previous;
    for (let k = 1; k < deg; k++) {
      previous = (previous - (rest[k] as number)) / r;
      rest[k] = previous;
    }
  }
  rest[deg] = 0;
}

/** Both roots of t² + a1·t + a0 into re/im at `at`, without cancellation. */
function monicQuadraticRoots(a1: number, a0: number, re: Float64Array, im: Float64Array, at: number): void {
  const half = -0.5 * a1;
  const disc = half * half - a0;
  if (disc >= 0) {
    const big = half + (half < 0 ? -Math.sqrt(disc) : Math.sqrt(disc));
    re[at] = big;
    re[at + 1] = big === 0 ? 0 : a0 / big;
    im[at] = 0;
    im[at + 1] = 0;
  } else {
    const spread = Math.sqrt(-disc);
    re[at] = half;
    re[at + 1] = half;
    im[at] = spread;
    im[at + 1] = -spread;
  }
}

/** The largest real root of m³ + b·m² + c·m + d (Cardano, or Viète's trigonometric form), polished by one Newton step. */
function largestCubicRoot(b: number, c: number, d: number): number {
  const p = c - (b * b) / 3;
  const q = ((2 / 27) * b * b - c / 3) * b + d;
  const disc = 0.25 * q * q + (p * p * p) / 27;
  let x: number;
  if (disc >= 0) {
    const u = Math.cbrt(-0.5 * q - (q < 0 ? -Math.sqrt(disc) : Math.sqrt(disc)));
    x = u === 0 ? 0 : u - p / (3 * u);
  } else {
    const r = Math.sqrt(-p / 3);
    x = 2 * r * Math.cos(Math.acos(Math.max(-1, Math.min(1, (-0.5 * q) / (r * r * r)))) / 3);
  }
  let m = x - b / 3;
  const f = ((m + b) * m + c) * m + d;
  const df = (3 * m + 2 * b) * m + c;
  if (df !== 0) m -= f / df;
  return m;
}

/**
 * The four roots of t⁴ + b·t³ + c·t² + d·t + e into re/im at `at`, by Ferrari: the depressed quartic y⁴ + p·y² + q·y + r
 * (t = y − b/4) is (y² + p/2 + m)² − (s·y − q/(2s))² with s = √(2m) for the largest root m of the resolvent cubic
 * m³ + p·m² + (p²/4 − r)·m − q²/8: a product of two real quadratics.
 */
function monicQuarticRoots(b: number, c: number, d: number, e: number, re: Float64Array, im: Float64Array, at: number): void {
  const b2 = b * b;
  const p = c - 0.375 * b2;
  const q = d - 0.5 * b * c + 0.125 * b2 * b;
  const r = e - 0.25 * b * d + 0.0625 * b2 * c - (3 / 256) * b2 * b2;
  const m = largestCubicRoot(p, 0.25 * p * p - r, -0.125 * q * q);
  const s = Math.sqrt(Math.max(0, 2 * m));
  if (s > 1e-9 * (Math.sqrt(Math.abs(p)) + 1e-300)) {
    const k = q / (2 * s);
    monicQuadraticRoots(-s, 0.5 * p + m + k, re, im, at);
    monicQuadraticRoots(s, 0.5 * p + m - k, re, im, at + 2);
  } else {
    // q ≈ 0: biquadratic y⁴ + p·y² + r, so y² = w for the roots w of w² + p·w + r, y = ±√w (complex square roots).
    monicQuadraticRoots(p, r, re, im, at);
    for (let k = 1; k >= 0; k--) {
      const wr = re[at + k] as number;
      const wi = im[at + k] as number;
      const modulus = Math.hypot(wr, wi);
      const yr = Math.sqrt(Math.max(0, 0.5 * (modulus + wr)));
      const yi = (wi < 0 ? -1 : 1) * Math.sqrt(Math.max(0, 0.5 * (modulus - wr)));
      re[at + 2 * k] = yr;
      im[at + 2 * k] = yi;
      re[at + 2 * k + 1] = -yr;
      im[at + 2 * k + 1] = -yi;
    }
  }
  const shift = -0.25 * b;
  for (let k = at; k < at + 4; k++) re[k] = (re[k] as number) + shift;
}

/** The quadratic factor t² − r·t − s found by bairstow, and the quartic quotient q0 + q1·t + … + q4·t⁴. */
const factor = { r: 0, s: 0, q0: 0, q1: 0, q2: 0, q3: 0, q4: 0 };

/**
 * Bairstow's method: Newton's method on (r, s) for the remainder of a (degree 6) divided by t² − r·t − s, from
 * (r, s), into `factor`. False when it does not converge: the caller then starts from circles.
 */
function bairstow(a: Float64Array, r: number, s: number): boolean {
  const a0 = a[0] as number, a1 = a[1] as number, a2 = a[2] as number, a3 = a[3] as number;
  const a4 = a[4] as number, a5 = a[5] as number, a6 = a[6] as number;
  for (let k = 0; k < BAIRSTOW_STEPS; k++) {
    // a = (t² − r·t − s)·(b6·t⁴ + … + b2) + b1·(t − r) + b0, and c_k = ∂b_{k−1}/∂r = ∂b_{k−2}/∂s.
    const b6 = a6;
    const b5 = a5 + r * b6;
    const b4 = a4 + r * b5 + s * b6;
    const b3 = a3 + r * b4 + s * b5;
    const b2 = a2 + r * b3 + s * b4;
    const b1 = a1 + r * b2 + s * b3;
    const b0 = a0 + r * b1 + s * b2;
    const c5 = b5 + r * b6;
    const c4 = b4 + r * c5 + s * b6;
    const c3 = b3 + r * c4 + s * c5;
    const c2 = b2 + r * c3 + s * c4;
    const c1 = b1 + r * c2 + s * c3;
    const det = c2 * c2 - c1 * c3;
    const dr = (b0 * c3 - b1 * c2) / det;
    const ds = (b1 * c1 - b0 * c2) / det;
    if (!Number.isFinite(dr) || !Number.isFinite(ds)) return false;
    r += dr;
    s += ds;
    if (Math.abs(dr) + Math.abs(ds) <= BAIRSTOW_DONE * (Math.abs(r) + Math.abs(s))) {
      // The quotient at the converged (r, s).
      factor.r = r;
      factor.s = s;
      factor.q4 = a6;
      factor.q3 = a5 + r * a6;
      factor.q2 = a4 + r * factor.q3 + s * a6;
      factor.q1 = a3 + r * factor.q2 + s * factor.q3;
      factor.q0 = a2 + r * factor.q1 + s * factor.q2;
      return true;
    }
  }
  return false;
}

/**
 * Starts when no real root is bracketed (all roots complex, or real ones only in pairs sharing a cell): the deepest
 * minimum of |P| on the grid marks the pair of roots nearest the real axis. A parabola through it and its neighbours
 * places that pair (ψ* ± i·γ, or ψ* ± γ when the parabola dips through zero between grid points), Bairstow refines
 * the quadratic factor, and the quartic quotient gives the other four roots. Works in u = 1/t when the pair lies
 * beyond ψ = ±π/2, where t is large.
 */
function pairStarts(c: Float64Array, re: Float64Array, im: Float64Array): boolean {
  let kMin = 0;
  let yMin = Infinity;
  for (let k = 0; k < GRID; k++) {
    const y = Math.abs((values[k] as number) * (GRID_W[k] as number));
    if (y < yMin) {
      yMin = y;
      kMin = k;
    }
  }
  const yBefore = Math.abs((values[(kMin + GRID - 1) % GRID] as number) * (GRID_W[(kMin + GRID - 1) % GRID] as number));
  const yAfter = Math.abs((values[(kMin + 1) % GRID] as number) * (GRID_W[(kMin + 1) % GRID] as number));
  // y ≈ y0 + slope·x + curve·x² with x = ψ − ψ_kMin, in units of the grid step h.
  const curve = 0.5 * (yAfter + yBefore) - yMin;
  if (!(curve > 0)) return false;
  const slope = 0.5 * (yAfter - yBefore);
  const h = (2 * Math.PI) / GRID;
  const psi = -Math.PI + (kMin + 0.5) * h - (h * slope) / (2 * curve);
  const bottom = yMin - (slope * slope) / (4 * curve);
  const halfWidth = h * Math.sqrt(Math.abs(bottom) / curve);
  const flip = Math.abs(psi) > 0.5 * Math.PI;
  // In u = 1/t = tan((π − ψ)/2) the pair lies at |ψ′| < π/2, where the parametrisation is tame.
  const centre = Math.tan(0.5 * (flip ? (psi > 0 ? Math.PI : -Math.PI) - psi : psi));
  const spread = 0.5 * halfWidth * (1 + centre * centre);
  const product = bottom > 0 ? centre * centre + spread * spread : centre * centre - spread * spread;
  let a = c;
  if (flip) {
    for (let j = 0; j <= 6; j++) reversed[j] = c[6 - j] as number;
    a = reversed;
  }
  if (!bairstow(a, 2 * centre, -product)) return false;
  monicQuadraticRoots(-factor.r, -factor.s, re, im, 0);
  const inv4 = 1 / factor.q4;
  monicQuarticRoots(factor.q3 * inv4, factor.q2 * inv4, factor.q1 * inv4, factor.q0 * inv4, re, im, 2);
  if (flip) {
    for (let k = 0; k < 6; k++) {
      const x = re[k] as number;
      const y = im[k] as number;
      const m2 = x * x + y * y;
      re[k] = x / m2;
      im[k] = -y / m2;
    }
  }
  return true;
}

/**
 * Starting points for all six roots of the sextic c (ascending in t, c[6] ≠ 0) into re/im. Returns false, writing
 * nothing usable, in the rare case that no start could be computed; the caller then starts from circles.
 */
export function sexticStarts(c: Float64Array, re: Float64Array, im: Float64Array): boolean {
  // The grid is symmetric (t_{GRID−1−k} = −t_k), so p(±t) = E(t²) ± t·O(t²) from its even and odd parts: half the work.
  const c0 = c[0] as number, c1 = c[1] as number, c2 = c[2] as number, c3 = c[3] as number;
  const c4 = c[4] as number, c5 = c[5] as number, c6 = c[6] as number;
  let negative = 0; // bit k set when p(t_k) < 0
  for (let k = GRID / 2; k < GRID; k++) {
    const t = GRID_T[k] as number;
    const s = t * t;
    const even = c0 + s * (c2 + s * (c4 + s * c6));
    const odd = t * (c1 + s * (c3 + s * c5));
    const plus = even + odd;
    const minus = even - odd;
    values[k] = plus;
    values[GRID - 1 - k] = minus;
    negative |= (plus < 0 ? 1 << k : 0) | (minus < 0 ? 1 << (GRID - 1 - k) : 0);
  }
  // Bit k of `changes`: the sign changes from t_k to t_{k+1}; bit GRID − 1: across t = ∞, from t_{GRID−1} to t_0.
  const changes = (negative ^ ((negative >>> 1) | ((negative & 1) << (GRID - 1)))) & ((1 << GRID) - 1);
  let found = 0;
  for (let bits = changes; bits !== 0 && found < 6; bits &= bits - 1) {
    const k = 31 - Math.clz32(bits & -bits);
    if (k < GRID - 1) {
      re[found] = rootInBracket(c, GRID_T[k] as number, GRID_T[k + 1] as number, values[k] as number, values[k + 1] as number);
    } else {
      // u = 1/t runs from 1/t_0 < 0 up to 1/t_{GRID−1} > 0 across t = ∞, and u⁶·p(1/u) has the sign of p.
      for (let j = 0; j <= 6; j++) reversed[j] = c[6 - j] as number;
      re[found] = 1 / rootInBracket(reversed, 1 / (GRID_T[0] as number), 1 / (GRID_T[GRID - 1] as number), values[0] as number, values[GRID - 1] as number);
    }
    im[found] = 0;
    found++;
  }
  // A trigonometric polynomial of degree 3 in ψ changes sign an even number of times, at most 6.
  if (found % 2 === 1) return false;
  if (found === 0 && !pairStarts(c, re, im)) return false;
  const inv6 = 1 / c6;
  if (found === 2) {
    for (let k = 0; k <= 6; k++) rest[k] = c[k] as number;
    // |c0/c6| is the product of the six root moduli: a root below their geometric mean is divided out from the top.
    const mean6 = Math.abs(c0 * inv6);
    divideOut(6, re[0] as number, mean6);
    divideOut(5, re[1] as number, mean6);
    const inv4 = 1 / (rest[4] as number);
    monicQuarticRoots((rest[3] as number) * inv4, (rest[2] as number) * inv4, (rest[1] as number) * inv4, (rest[0] as number) * inv4, re, im, 2);
  } else if (found === 4) {
    // The last two roots from Vieta: their sum and product follow from the sextic's and the four real roots'.
    const r0 = re[0] as number, r1 = re[1] as number, r2 = re[2] as number, r3 = re[3] as number;
    monicQuadraticRoots(c5 * inv6 + r0 + r1 + r2 + r3, (c0 * inv6) / (r0 * r1 * r2 * r3), re, im, 4);
  }
  let check = 0;
  for (let k = 0; k < 6; k++) check += (re[k] as number) + (im[k] as number);
  return Number.isFinite(check);
}
