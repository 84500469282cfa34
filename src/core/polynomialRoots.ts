// All complex roots of a real polynomial by the Aberth–Ehrlich iteration (Aberth 1973; Ehrlich 1967), allocation-free on the hot path.
//
// Why Aberth–Ehrlich and not Durand–Kerner: it converges cubically to simple roots, simultaneously for all roots and
// without deflation, so a pair of real roots 1e-4 apart stays two roots instead of being merged (DESIGN.md §3, trap 2).
// Initial guesses follow Bini (1996, "Numerical computation of polynomial zeros by means of Aberth's method"): circles
// whose radii come from the upper convex hull of the Newton polygon (k, log|c_k|), so roots of very different
// magnitudes start near their own circle. Stopping follows the same paper: a root is frozen once |p(z)| is below the
// rounding-error bound of its Horner evaluation, i.e. once it is as good as double precision can tell.

export type Complex = { re: number; im: number };

const EPS = 2.220446049250313e-16;
/** |p(z)| ≤ STOP·Σ|c_k||z|^k: z is an exact root of a polynomial whose coefficients moved by ~STOP relative. */
const STOP = 16 * EPS;
/** Angular offset of the initial circle points; irrational in π so no guess starts on the real axis (Bini 1996). */
const OFFSET = 0.4;
/**
 * A root whose Aberth correction is below FREEZE·|z| is frozen after that correction: convergence is cubic near a
 * simple root, so the correction already carried it to rounding level, and re-evaluating it would only confirm that.
 */
const FREEZE = 1e-10;
/** The Newton step |p/p′| must also be below NEWTON_FREEZE·|z| for a small correction to freeze a root. */
const NEWTON_FREEZE = 1e-6;
/** Below NEAR·|z| a root is close enough that the rounding-error stopping test is worth evaluating. */
const NEAR = 1e-3;
/** |p|² and |u|² inside (TINY, HUGE) divide directly; outside it Smith's scaled division avoids under/overflow. */
const TINY = 1e-290;
const HUGE = 1e290;

let doneBuffer = new Uint8Array(16);
let nearBuffer = new Uint8Array(16);
let absBuffer = new Float64Array(17);
let logBuffer = new Float64Array(17);

/**
 * Initial guesses on circles from the upper convex hull of the Newton polygon {(k, log|c_k|)}: the hull edge from
 * k_i to k_j carries k_j − k_i roots of modulus about (|c_{k_i}|/|c_{k_j}|)^{1/(k_j − k_i)} (Bini 1996, §3).
 * Requires c[n] ≠ 0.
 */
export function aberthInitialGuesses(c: ArrayLike<number>, n: number, re: Float64Array, im: Float64Array): void {
  if (logBuffer.length < n + 1) logBuffer = new Float64Array(n + 1);
  const logs = logBuffer;
  for (let k = 0; k <= n; k++) logs[k] = Math.log(Math.abs(c[k] as number)); // −Infinity for a zero coefficient
  let placed = 0;
  let i = 0;
  // Zero low-order coefficients are roots at 0: they start on a small circle inside the first hull circle.
  while (i < n && c[i] === 0) i++;
  const zeros = i;
  while (i < n) {
    // Next hull vertex after i: the j > i with the largest slope (log|c_j| − log|c_i|)/(j − i).
    const li = logs[i] as number;
    let best = n;
    let bestSlope = -Infinity;
    for (let j = i + 1; j <= n; j++) {
      const slope = ((logs[j] as number) - li) / (j - i);
      if (slope >= bestSlope) {
        bestSlope = slope;
        best = j;
      }
    }
    placeOnCircle(re, im, placed, best - i, Math.exp(-bestSlope), n, i);
    placed += best - i;
    i = best;
  }
  const inner = 1e-3 * (placed > 0 ? Math.min(1, Math.hypot(re[0] as number, im[0] as number)) : 1);
  placeOnCircle(re, im, placed, zeros, inner, n, 0);
}

/**
 * Unit directions e(OFFSET + 2πi/n + 2πk/count), k < count, computed once per (n, i, count): trig calls cost a tenth
 * of a sextic solve. Degrees up to 31 are cached; higher ones are computed each time.
 */
const directionCache: (Float64Array | undefined)[] = [];

function directions(n: number, i: number, count: number): Float64Array {
  const cacheable = n < 32;
  const key = (n * 32 + i) * 32 + count;
  let d = cacheable ? directionCache[key] : undefined;
  if (!d) {
    d = new Float64Array(2 * count);
    const start = OFFSET + (2 * Math.PI * i) / n;
    for (let k = 0; k < count; k++) {
      const angle = start + (2 * Math.PI * k) / count;
      d[2 * k] = Math.cos(angle);
      d[2 * k + 1] = Math.sin(angle);
    }
    if (cacheable) directionCache[key] = d;
  }
  return d;
}

/** count points radius·e(OFFSET + 2πi/n + 2πk/count) into re/im from index `from`. */
function placeOnCircle(re: Float64Array, im: Float64Array, from: number, count: number, radius: number, n: number, i: number): void {
  if (count === 0) return;
  const d = directions(n, i, count);
  for (let k = 0; k < count; k++) {
    re[from + k] = radius * (d[2 * k] as number);
    im[from + k] = radius * (d[2 * k + 1] as number);
  }
}

/**
 * Aberth–Ehrlich iteration in Gauss–Seidel form (each new root is used at once) for
 * p(z) = c[0] + c[1]·z + … + c[n]·z^n with real coefficients and c[n] ≠ 0.
 * The n roots, with multiplicity, are written to re[0..n−1], im[0..n−1]. Pass `warmStart` to iterate from the values
 * already in re/im instead of fresh initial guesses. Returns the number of sweeps used (maxIterations when some
 * root did not meet the stopping test — the roots are then the best estimates, never NaN).
 */
export function aberthEhrlich(
  c: ArrayLike<number>,
  n: number,
  re: Float64Array,
  im: Float64Array,
  maxIterations = 60,
  warmStart = false,
): number {
  if (n === 1) {
    re[0] = -(c[0] as number) / (c[1] as number);
    im[0] = 0;
    return 0;
  }
  if (!warmStart) aberthInitialGuesses(c, n, re, im);
  if (doneBuffer.length < n) {
    doneBuffer = new Uint8Array(n);
    nearBuffer = new Uint8Array(n);
  }
  const near = nearBuffer;
  if (absBuffer.length < n + 1) absBuffer = new Float64Array(n + 1);
  const done = doneBuffer;
  const abs = absBuffer;
  // One loop for the flags and |c_k|: TypedArray.fill is a builtin call, dearer than six stores.
  for (let k = 0; k < n; k++) {
    near[k] = 0;
    done[k] = 0;
    abs[k] = Math.abs(c[k] as number);
  }
  abs[n] = Math.abs(c[n] as number);
  const cn = c[n] as number;
  const c0 = c[0] as number;
  const absCn = Math.abs(cn);
  let sweep = 0;
  while (sweep < maxIterations) {
    sweep++;
    let active = 0;
    for (let i = 0; i < n; i++) {
      if (done[i] === 1) continue;
      const zr = re[i] as number;
      const zi = im[i] as number;
      // p(z) and p′(z) by dividing p by the real quadratic (ζ − z)(ζ − z̄) = ζ² − sζ + q (Knuth, TAOCP 2, §4.6.4):
      // p = (ζ² − sζ + q)·Q + b1·ζ + (c0 − q·b2), so p(z) = b1·z + c0 − q·b2 and p′(z) = (z − z̄)·Q(z) + b1, with Q(z)
      // from the same division of Q. Real arithmetic throughout: half the work of complex Horner.
      const s2 = 2 * zr;
      const q = zr * zr + zi * zi;
      let b1 = cn;
      let b2 = 0;
      let d1 = 0;
      let d2 = 0;
      for (let k = n - 1; k >= 1; k--) {
        // (c_k − q·b2) does not wait for b1: written this way the dependency chain is one multiply-add per step.
        const b = (c[k] as number) - q * b2 + s2 * b1;
        const d = b1 - q * d2 + s2 * d1;
        b2 = b1;
        b1 = b;
        d2 = d1;
        d1 = d;
      }
      // Now b1, b2 are b_1, b_2 of p's division and d1, d2 are d_0, d_1 of Q's: Q(z) = d_0 − d_1·z̄... written out:
      const qr = d1 - d2 * zr;
      const qi = d2 * zi;
      const pr = b1 * zr + c0 - q * b2;
      const pi = b1 * zi;
      const dr = b1 - 2 * zi * qi;
      const di = 2 * zi * qr;
      const p2 = pr * pr + pi * pi;
      const modulus = Math.sqrt(q);
      if (p2 === 0) {
        done[i] = 1;
        continue;
      }
      if (near[i] === 1) {
        // Σ|c_k||z|^k bounds the rounding error of evaluating p at z: the stopping test (Bini 1996). Only worth
        // computing once the root is close (its last correction was small).
        let bound = absCn;
        for (let k = n - 1; k >= 0; k--) bound = bound * modulus + (abs[k] as number);
        if (p2 <= STOP * STOP * bound * bound) {
          done[i] = 1;
          continue;
        }
      }
      active++;
      // ratio = p′/p, then the Aberth correction w = 1 / (p′/p − Σ_{j≠i} 1/(z_i − z_j)).
      let ur: number;
      let ui: number;
      if (p2 > TINY && p2 < HUGE) {
        const inv = 1 / p2;
        ur = (dr * pr + di * pi) * inv;
        ui = (di * pr - dr * pi) * inv;
      } else if (Math.abs(pr) >= Math.abs(pi)) {
        // Smith's division keeps p′/p finite when |p|² would underflow (roots of tiny modulus).
        const f = pi / pr;
        const den = pr + pi * f;
        ur = (dr + di * f) / den;
        ui = (di - dr * f) / den;
      } else {
        const f = pr / pi;
        const den = pi + pr * f;
        ur = (dr * f + di) / den;
        ui = (di * f - dr) / den;
      }
      // |p′/p|²: the Newton step is its inverse square root (used by the freeze test below).
      const newton2 = ur * ur + ui * ui;
      for (let j = 0; j < n; j++) {
        if (j === i) continue;
        const er = zr - (re[j] as number);
        const ei = zi - (im[j] as number);
        const e2 = er * er + ei * ei;
        if (e2 === 0) continue;
        if (e2 > TINY) {
          // One division per pair, not two: divisions are the slowest step of the sweep.
          const inv = 1 / e2;
          ur -= er * inv;
          ui += ei * inv;
        } else {
          // Roots a denormal distance apart: 1/e2 would overflow where er/e2 does not.
          ur -= er / e2;
          ui += ei / e2;
        }
      }
      if ((ur === 0 && ui === 0) || !Number.isFinite(ur) || !Number.isFinite(ui)) {
        // A stationary point of the Aberth function: nudge the root off it (a rare tie, never a NaN).
        re[i] = zr + 1e-8 * (1 + modulus);
        im[i] = zi + 1e-8 * (1 + modulus);
        continue;
      }
      // w = 1/u, again directly or by Smith's method.
      let wr: number;
      let wi: number;
      const u2 = ur * ur + ui * ui;
      if (u2 > TINY && u2 < HUGE) {
        const inv = 1 / u2;
        wr = ur * inv;
        wi = -ui * inv;
      } else if (Math.abs(ur) >= Math.abs(ui)) {
        const f = ui / ur;
        const den = ur + ui * f;
        wr = 1 / den;
        wi = -f / den;
      } else {
        const f = ur / ui;
        const den = ui + ur * f;
        wr = f / den;
        wi = -1 / den;
      }
      re[i] = zr - wr;
      im[i] = zi - wi;
      const w2 = wr * wr + wi * wi;
      // A tiny correction means convergence only if the Newton step is small too: two estimates that collided away
      // from any root also get a tiny correction (the repulsion 1/(z_i − z_j) dominates), and must not freeze there.
      if (w2 <= FREEZE * FREEZE * q && newton2 * NEWTON_FREEZE * NEWTON_FREEZE * q >= 1) done[i] = 1;
      else if (w2 <= NEAR * NEAR * q) near[i] = 1;
    }
    if (active === 0) break;
  }
  return sweep;
}

/**
 * All roots of p(z) = coefficients[0] + coefficients[1]·z + … (ascending powers, real), with multiplicity.
 * Exactly-zero leading coefficients lower the degree (those roots are at infinity and are not returned); exactly-zero
 * trailing coefficients are roots at 0. The zero polynomial and constants have no roots: [] is returned.
 */
export function polynomialRoots(coefficients: readonly number[]): Complex[] {
  for (const [k, v] of coefficients.entries()) {
    if (!Number.isFinite(v)) throw new RangeError(`coefficients[${k}] must be a finite number (got ${String(v)})`);
  }
  let top = coefficients.length - 1;
  while (top >= 0 && coefficients[top] === 0) top--;
  let low = 0;
  while (low < top && coefficients[low] === 0) low++;
  const roots: Complex[] = [];
  for (let k = 0; k < low; k++) roots.push({ re: 0, im: 0 });
  const n = top - low;
  if (n <= 0) return top < 0 ? [] : roots;
  const c = new Float64Array(coefficients.slice(low, top + 1));
  const re = new Float64Array(n);
  const im = new Float64Array(n);
  aberthEhrlich(c, n, re, im, 200);
  for (let k = 0; k < n; k++) roots.push({ re: re[k] as number, im: im[k] as number });
  return roots;
}

/** p(z) for real ascending coefficients at a complex z, by Horner. */
export function evaluatePolynomial(coefficients: ArrayLike<number>, z: Complex): Complex {
  let pr = 0;
  let pi = 0;
  for (let k = coefficients.length - 1; k >= 0; k--) {
    const npr = pr * z.re - pi * z.im + (coefficients[k] as number);
    pi = pr * z.im + pi * z.re;
    pr = npr;
  }
  return { re: pr, im: pi };
}
