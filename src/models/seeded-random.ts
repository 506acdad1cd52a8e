/**
 * A small seeded pseudo-random generator: mulberry32 (Tommy Ettinger, 2017; public domain), a 32-bit
 * state advanced by a Weyl increment 0x6D2B79F5 and mixed by two multiply-xorshift rounds. It passes
 * PractRand to about 2^32 outputs, far more than a road needs (a few hundred numbers).
 *
 * Why our own: Math.random cannot be seeded, and a road must be the same for the same seed on every machine
 * and in every browser (the share link carries the seed). All arithmetic is 32-bit integer (Math.imul, >>>),
 * so the sequence is exact and platform independent.
 *
 *   seed: an integer 0 … 2³¹ (any integer is reduced mod 2³²); next() returns a double in [0, 1).
 */

export type Uniform = () => number;

export function mulberry32(seed: number): Uniform {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
