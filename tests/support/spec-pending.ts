/**
 * The parts of ../shared/spec/demos.md that are not built yet, in one place. The spec-conformance test checks
 * every demo section whose demo is registered and every "Added" block not listed here; it fails on a section or
 * block that is neither built nor listed, and on a listed one that is built already (remove it from here).
 */

/** Spec sections (demo ids) with no registered demo yet, and the issue that adds each. */
export const PENDING_SECTIONS: Readonly<Record<string, number>> = {
  forced: 19,
  friction: 19,
  duffing: 20,
  chain: 20,
};

/**
 * "Added" blocks not built yet: the section they are in ('cli' for the CLI section) and the first words after
 * "Added", with the issue that builds them.
 */
export const PENDING_ADDITIONS: readonly { section: string; starts: string; issue: number }[] = [
  { section: 'cli', starts: 'energy channels', issue: 21 },
  { section: 'base', starts: 'derived: `frf`', issue: 21 },
  { section: 'pendulum', starts: 'damped and driven', issue: 21 },
  { section: 'two-dof', starts: 'harmonic force', issue: 21 },
  { section: 'two-dof', starts: 'channels: `eta1`', issue: 21 },
  { section: 'three-dof', starts: 'the harmonic force', issue: 21 },
  { section: 'coupled-pendulums', starts: 'derived: `frf` also has `P1`', issue: 21 },
  { section: 'quarter-car', starts: 'derived: `frf` also has `A`', issue: 21 },
];
