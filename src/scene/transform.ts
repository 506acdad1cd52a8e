/** Model-to-view helpers shared by the scenes. */

/**
 * A display gain for displacements: the largest expected |x| is drawn as `targetPx` pixels, but never more
 * than `maxGain`× real size and never less than real size if that already fits.
 */
export function displayGain(amplitude: number, targetPx: number, pxPerMetre: number, maxGain = 1e6): number {
  if (!(amplitude > 0) || !Number.isFinite(amplitude)) return 1;
  const g = targetPx / (amplitude * pxPerMetre);
  return Math.min(Math.max(g, 1e-9), maxGain);
}
