/**
 * The one model-to-view transform of a scene: model metres (y up) to SVG pixels (y down).
 * Scenes of small motions use an exaggeration factor for displacements and say so with a scale bar.
 */
export interface ViewTransform {
  /** px per model metre for lengths (geometry). */
  readonly scale: number;
  x(m: number): number;
  y(m: number): number;
  len(m: number): number;
}

export function viewTransform(originX: number, originY: number, scale: number): ViewTransform {
  return {
    scale,
    x: (m) => originX + m * scale,
    y: (m) => originY - m * scale,
    len: (m) => m * scale,
  };
}

/**
 * A display gain for displacements: the largest expected |x| is drawn as `targetPx` pixels, but never more
 * than `maxGain`× real size and never less than real size if that already fits.
 */
export function displayGain(amplitude: number, targetPx: number, pxPerMetre: number, maxGain = 1e6): number {
  if (!(amplitude > 0) || !Number.isFinite(amplitude)) return 1;
  const g = targetPx / (amplitude * pxPerMetre);
  return Math.min(Math.max(g, 1e-9), maxGain);
}
