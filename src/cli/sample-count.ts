/**
 * The CLI's sample-count limit, said exactly: how many samples t_i = i·dt, i = 0 … ⌊tEnd/dt + 1e-9⌋ (the spec's
 * grid, gridCount) the asked --dt gives, that nothing was printed, and the smallest three-digit --dt that fits.
 */
import { gridCount } from '../core/trajectory.ts';
import { clip } from '../core/clip.ts';

/** The most samples one call prints (about 50 MB of JSON), so no argument can hang the command. */
export const MAX_SAMPLES = 1_000_000;

/** The refusal for a --dt that gives more than MAX_SAMPLES samples over tEnd, or null when it fits. */
export function sampleCountError(dtRaw: string, dt: number, tEnd: number): string | null {
  const count = gridCount(tEnd, dt);
  if (count <= MAX_SAMPLES) return null;
  return `--dt=${clip(dtRaw)} over tEnd = ${tEnd} s gives ${countText(tEnd, dt, count)} samples, more than the `
    + `${MAX_SAMPLES.toLocaleString('en-US')} one run prints, so nothing was printed; use --dt=${dtText(smallestDt(tEnd))} or larger`;
}

/** The count itself while a double holds it exactly (below 2^53), else its order of magnitude from logarithms. */
export function countText(tEnd: number, dt: number, count: number): string {
  if (count <= Number.MAX_SAFE_INTEGER) return count.toLocaleString('en-US');
  const e = Math.log10(tEnd) - Math.log10(dt);
  const exp = Math.floor(e);
  return `about ${(10 ** (e - exp)).toFixed(1)}×10^${exp}`;
}

/** A dt as typed: 5.01e-6 rather than 0.00000501. */
function dtText(dt: number): string {
  return dt < 1e-3 || dt >= 1e6 ? dt.toExponential().replace('e+', 'e') : String(dt);
}

/** The smallest dt with three significant digits whose grid over tEnd holds at most MAX_SAMPLES samples. */
export function smallestDt(tEnd: number): number {
  const exact = tEnd / (MAX_SAMPLES - 1);
  const unit = 10 ** (Math.floor(Math.log10(exact)) - 2);
  let dt = Number((Math.ceil(exact / unit - 1e-9) * unit).toPrecision(3));
  while (gridCount(tEnd, dt) > MAX_SAMPLES) dt = Number((dt + unit).toPrecision(3));
  return dt;
}
