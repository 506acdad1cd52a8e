/**
 * The instructor note's assignment link, built from the demo's `assignment`: its setting, locking only the keys
 * the assignment holds fixed, so that what the students must vary stays free. A relative link (it works on a
 * host, in an LMS file area and from the unzipped folder alike); the Embed button turns it into iframe code.
 */
import type { DemoModel } from './demo-model.ts';
import { defaults, type Params } from './param.ts';
import { serializeQuery } from './query.ts';

export interface AssignmentLink {
  /** `<id>.html?…&embed=1&lock=…`. */
  href: string;
  /** The locked keys (the assignment's `fixed`, in its order). */
  lock: string[];
  /** The keys the students vary. */
  varies: string[];
}

/** The link, or null when the demo has no assignment. */
export function assignmentLink(model: DemoModel): AssignmentLink | null {
  const a = model.text?.assignment;
  if (!a) return null;
  const known = (k: string): boolean => model.params.some((d) => d.key === k);
  const lock = a.fixed.filter((k) => known(k) && !a.varies.includes(k));
  const params = { ...defaults(model.params), ...a.params } as Params;
  const q = serializeQuery(model, { params, t: null, embed: true, lock, hideControls: false, options: {} });
  return { href: `${model.id}.html?${q}`, lock, varies: a.varies.filter(known) };
}
