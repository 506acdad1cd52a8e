/**
 * Checks dopri5's tolerances before any step. A zero, negative or non-finite tolerance makes the error norm
 * infinite or NaN on the first step, which the integrator would otherwise report, far from the cause, as
 * "non-finite state"; a wrong-length atol array would silently read undefined as NaN. So they are
 * programming errors, thrown as a RangeError that names the option.
 */

function positiveFinite(v: unknown): v is number {
  return typeof v === 'number' && Number.isFinite(v) && v > 0;
}

/** rtol, checked. */
export function checkedRtol(rtol: number): number {
  if (!positiveFinite(rtol)) throw new RangeError(`dopri5: rtol must be a positive finite number, got ${String(rtol)}`);
  return rtol;
}

/** atol as one positive finite value per component (a scalar is repeated). */
export function checkedAtol(atol: number | ArrayLike<number>, n: number): Float64Array {
  const out = new Float64Array(n);
  if (typeof atol === 'number') {
    if (!positiveFinite(atol)) throw new RangeError(`dopri5: atol must be a positive finite number, got ${String(atol)}`);
    out.fill(atol);
    return out;
  }
  if (atol.length !== n) {
    throw new RangeError(`dopri5: atol must be a number or have one entry per component (${n}), got ${atol.length} entries`);
  }
  for (let i = 0; i < n; i++) {
    const a = atol[i];
    if (!positiveFinite(a)) throw new RangeError(`dopri5: atol[${i}] must be a positive finite number, got ${String(a)}`);
    out[i] = a;
  }
  return out;
}

/** errorDimension (the leading components the error norm sees) as an integer in [1, n]; all n when absent. */
export function checkedErrorDimension(ne: number | undefined, n: number): number {
  if (ne === undefined) return n;
  if (!Number.isInteger(ne) || ne < 1 || ne > Math.max(1, n)) {
    throw new RangeError(`dopri5: errorDimension must be an integer from 1 to ${n}, got ${String(ne)}`);
  }
  return ne;
}
