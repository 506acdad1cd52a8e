/**
 * The invariants every demo's outputs must satisfy for any valid parameters, written once and applied to
 * every model in the registry: no NaN or Infinity anywhere (a value that does not exist is null, with a
 * note), and trajectories that are finite on [0, tReached] or end in a clean truncation.
 */
import type { DemoModel, Derived, DerivedValue } from '../../src/core/demo-model.ts';
import type { Params } from '../../src/core/param.ts';
import type { Trajectory } from '../../src/core/trajectory.ts';

/** Every problem found in a derived value, as "path: what" lines (empty when it is clean). */
export function derivedProblems(value: DerivedValue | undefined, path: string, out: string[] = []): string[] {
  if (value === undefined) out.push(`${path}: missing`);
  else if (typeof value === 'number') {
    if (!Number.isFinite(value)) out.push(`${path}: ${value}`);
  } else if (Array.isArray(value)) {
    value.forEach((v: DerivedValue, i: number) => derivedProblems(v, `${path}[${i}]`, out));
  } else if (value !== null && typeof value === 'object') {
    for (const [k, v] of Object.entries(value)) derivedProblems(v as DerivedValue, `${path}.${k}`, out);
  } else if (typeof value !== 'string' && typeof value !== 'boolean' && value !== null) {
    out.push(`${path}: unexpected ${typeof value}`);
  }
  return out;
}

function containsNull(value: DerivedValue): boolean {
  if (value === null) return true;
  if (Array.isArray(value)) return value.some((v: DerivedValue) => containsNull(v));
  if (typeof value === 'object') return Object.values(value).some((v) => containsNull(v as DerivedValue));
  return false;
}

/** derive(p): every descriptor's key present, everything finite, and a note whenever something is null. */
export function checkDerived(model: DemoModel, p: Params): Derived {
  const d = model.derive(p);
  const problems: string[] = [];
  for (const desc of model.derived) derivedProblems(d.values[desc.key], desc.key, problems);
  for (const [k, v] of Object.entries(d.values)) {
    if (!model.derived.some((desc) => desc.key === k)) derivedProblems(v, k, problems);
  }
  if (!Array.isArray(d.notes) || d.notes.some((n) => typeof n !== 'string' || n.trim() === '')) problems.push('notes: not a list of sentences');
  const nulls = Object.entries(d.values).filter(([, v]) => containsNull(v)).map(([k]) => k);
  if (nulls.length && d.notes.length === 0) problems.push(`${nulls.join(', ')}: null without a note`);
  if (problems.length) throw new Error(`${model.id}.derive: ${problems.join('; ')}`);
  return d;
}

/** `count` times spread over [t0, tReached], both ends included, plus a few just inside them. */
export function sampleTimes(traj: Trajectory, count: number): number[] {
  const { t0, tReached } = traj;
  const ts = [t0, tReached];
  for (let i = 1; i < count - 1; i++) ts.push(t0 + ((tReached - t0) * i) / (count - 1));
  const span = tReached - t0;
  ts.push(t0 + span * 1e-9, tReached - span * 1e-9);
  return ts;
}

/** The trajectory contract: finite channels on [t0, tReached], or a clean truncation. */
export function checkTrajectory(model: DemoModel, p: Params, traj: Trajectory, samples = 40): void {
  const fail = (why: string): never => { throw new Error(`${model.id}.solve: ${why}`); };
  // Channels may depend on the parameters (chain's x1…xN): the contract is the model's channelsFor(p).
  const keys = (model.channelsFor?.(p) ?? model.channels).map((c) => c.key);
  if (traj.channels.join() !== keys.join()) fail(`channels ${traj.channels.join()} are not the descriptors' ${keys.join()}`);
  if (traj.t0 !== 0) fail(`t0 = ${traj.t0}, not 0`);
  if (typeof p.tEnd === 'number' && traj.tEnd !== p.tEnd) fail(`tEnd = ${traj.tEnd}, not the parameter's ${p.tEnd}`);
  if (!(Number.isFinite(traj.tReached) && traj.tReached >= traj.t0 && traj.tReached <= traj.tEnd)) {
    fail(`tReached = ${traj.tReached} is not in [t0, tEnd] = [${traj.t0}, ${traj.tEnd}]`);
  }
  if (traj.truncated === false) {
    if (traj.tReached !== traj.tEnd) fail(`not truncated but tReached = ${traj.tReached} < tEnd = ${traj.tEnd}`);
  } else {
    if (typeof traj.truncated !== 'string' || traj.truncated.trim() === '') fail(`truncated is ${JSON.stringify(traj.truncated)}, not a reason`);
    if (!(traj.tReached < traj.tEnd)) fail(`truncated ("${traj.truncated}") but tReached = tEnd = ${traj.tEnd}`);
  }
  const absent = new Set(traj.absent ?? []);
  for (const k of absent) if (!keys.includes(k)) fail(`absent channel ${k} is not a channel`);
  const notes = absent.size ? model.derive(p).notes.join(' ') : '';
  for (const k of absent) if (!notes.includes(k)) fail(`channel ${k} is absent but no note of derive() names it`);
  // Outside [t0, tReached] at() clamps; it must stay finite there too (the scrubber can ask for any t).
  const ts = [...sampleTimes(traj, samples), -1, traj.tEnd, traj.tEnd * 2 + 1];
  for (const t of ts) {
    const f = traj.at(t);
    if (!Number.isFinite(f.t)) fail(`at(${t}).t = ${f.t}`);
    for (const k of keys) {
      const v = f[k];
      // An absent channel (Trajectory.absent: beyond the doubles for these parameters) is NaN throughout.
      if (absent.has(k)) { if (!Number.isNaN(v)) fail(`at(${t}).${k} = ${v}, but ${k} is listed as absent`); }
      else if (typeof v !== 'number' || !Number.isFinite(v)) fail(`at(${t}).${k} = ${v} (tReached ${traj.tReached}, truncated: ${traj.truncated})`);
    }
  }
}
