/**
 * The parts of ../shared/spec/demos.md that are not built yet, in one place. The spec-conformance test checks
 * every demo section whose demo is registered and every "Added" block not listed here; it fails on a section or
 * block that is neither built nor listed. A registered demo is checked whatever this list says (registering it
 * is the one step); an Added block stays listed until its issue builds it.
 */

/** Spec sections (demo ids) with no registered demo yet, and the issue that adds each. */
export const PENDING_SECTIONS: Readonly<Record<string, number>> = {
};

/**
 * "Added" blocks not built yet: the section they are in ('cli' for the CLI section) and the first words after
 * "Added", with the issue that builds them.
 */
export const PENDING_ADDITIONS: readonly { section: string; starts: string; issue: number }[] = [
  { section: 'cli', starts: 'energy channels', issue: 21 },
  { section: 'base', starts: 'derived: `frf`', issue: 21 },
  { section: 'coupled-pendulums', starts: 'derived: `frf` also has `P1`', issue: 21 },
  { section: 'quarter-car', starts: 'derived: `frf` also has `A`', issue: 21 },
];
