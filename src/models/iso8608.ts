/**
 * Road roughness classes of ISO 8608:2016 ("Mechanical vibration — Road surface profiles — Reporting of
 * measured data"), Table 1 (the same values as in ISO 8608:1995).
 *
 *   n   spatial frequency (cycles/m), n0 = 0.1 cycles/m the reference spatial frequency
 *   Gd  one-sided displacement power spectral density of the road height (m²/(cycles/m) = m³)
 *   Gd(n) = Gd(n0) · (n/n0)^(−w), waviness w = 2 (the standard's simplified profile)
 *
 * Each class is a band of Gd(n0): A < 32e-6, B 32–128e-6, C 128–512e-6, D 512–2048e-6, E 2048–8192e-6 m³,
 * with the geometric means 16, 64, 256, 1024 and 4096 · 1e-6 m³ used to synthesize a class's road
 * (ISO 8608 Table 1; the n⁻² form goes back to Dodds & Robson, J. Sound Vib. 31 (1973) 175–183).
 * Classes F–H exist in the standard but describe off-road tracks and are not offered.
 *
 * The standard reports the PSD over 0.011 ≤ n ≤ 2.83 cycles/m (wavelengths 91 m down to 0.35 m);
 * our random road uses exactly that band.
 */

export const ROAD_CLASSES = ['A', 'B', 'C', 'D', 'E'] as const;
export type RoadClass = (typeof ROAD_CLASSES)[number];

/** Reference spatial frequency n0 (cycles/m). */
export const N0 = 0.1;
/** Waviness exponent of the standard's simplified profile. */
export const WAVINESS = 2;
/** The band of spatial frequencies (cycles/m) of the standard's classification and of our random road. */
export const N_MIN = 0.011;
export const N_MAX = 2.83;

/** Gd(n0) in m³: the class's lower bound, geometric mean and upper bound (ISO 8608 Table 1). */
export const CLASS_LEVELS: Readonly<Record<RoadClass, { lower: number; mean: number; upper: number }>> = {
  A: { lower: 0, mean: 16e-6, upper: 32e-6 },
  B: { lower: 32e-6, mean: 64e-6, upper: 128e-6 },
  C: { lower: 128e-6, mean: 256e-6, upper: 512e-6 },
  D: { lower: 512e-6, mean: 1024e-6, upper: 2048e-6 },
  E: { lower: 2048e-6, mean: 4096e-6, upper: 8192e-6 },
};

export function isRoadClass(s: string): s is RoadClass {
  return (ROAD_CLASSES as readonly string[]).includes(s);
}

/** Gd(n) (m³) of a class at its geometric-mean level. */
export function roadPsd(cls: RoadClass, n: number): number {
  return CLASS_LEVELS[cls].mean * Math.pow(n / N0, -WAVINESS);
}

/**
 * ∫_a^b Gd(n) dn (m²): the height variance the band [a, b] contributes. With w = 2 the integral is
 * Gd(n0) n0² (1/a − 1/b), written as Gd(n0) n0² (b − a)/(ab) to avoid cancellation in narrow bands.
 */
export function bandVariance(cls: RoadClass, a: number, b: number): number {
  return CLASS_LEVELS[cls].mean * N0 * N0 * ((b - a) / (a * b));
}
