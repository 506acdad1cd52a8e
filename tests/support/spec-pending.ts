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
];

/** Time demos that do not have the CLI section's Added energy channels yet, with the issue that adds them. */
export const PENDING_ENERGY: Readonly<Record<string, number>> = {};

/**
 * Added blocks that stand outside their demo's section in the spec text, and the demo they belong to: the absorber's
 * `P1`, `P2`, `peaks` block sits under "# Demos beyond the original set", before that part's first demo (its
 * x1, x2, F and c2 are the absorber's).
 */
export const STRAY_ADDITIONS: readonly { starts: string; section: string }[] = [
  { starts: 'derived: `frf` also has `P1`', section: 'absorber' },
];
