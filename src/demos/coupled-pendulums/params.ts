/**
 * The beats setting that coupled-pendulums' preset, prompts and assignment share: equal bobs, a weak spring and the default
 * geometry, every key that sets the beat period given, so that its duration shows one whole beat wherever the
 * page was before. Here Tbeat = 2π/(ω₂ − ω₁) = 150.5 s (the full transfer at 75 s, the return at 150 s), so a
 * 160 s run shows a whole beat; the spec's default tEnd of 80 s shows half of one (beats.test.ts checks both).
 */
export const BEATS = { model: 'linear', m1: 1, m2: 1, k: 0.1, L: 9, a: 6, g: 9.81, theta10: 0, theta20: 0.1, tEnd: 160 } as const;

/** The keys that set the linear beat period (with `BEATS` these make a setting's beat independent of the page). */
export const BEAT_KEYS = ['m1', 'm2', 'k', 'L', 'a', 'g'] as const;
