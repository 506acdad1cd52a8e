/** W₋₁(z), −1/e < z < 0, by Halley's iteration: the closed form of a critically damped run's settling time. */
export function lambertWm1(z: number): number {
  let w = Math.log(-z) - Math.log(-Math.log(-z));
  for (let i = 0; i < 50; i++) {
    const ew = Math.exp(w), f = w * ew - z;
    w -= f / (ew * (w + 1) - ((w + 2) * f) / (2 * w + 2));
  }
  return w;
}
