/**
 * Where the time goes when a budget is over: the V8 sampling profiler (DevTools Profiler domain, 100 µs) during
 * slider steps or playback on an unminified build of the page, self time aggregated by function and by source
 * module / package (module-map.ts maps the bundle's lines back to modules).
 */
import type { CDPSession } from '@playwright/test';
import { groupOf, moduleAt, type ModuleMap } from './module-map.ts';

interface ProfileNode { id: number; callFrame: { functionName: string; url: string; lineNumber: number }; children?: number[] }
interface Profile { nodes: ProfileNode[]; samples: number[]; timeDeltas: number[]; startTime: number; endTime: number }

export interface ProfileSummary {
  totalMs: number;
  /** Self time of the busiest functions (ms, share of the non-idle time). */
  functions: { name: string; module: string; ms: number; share: number }[];
  groups: { group: string; ms: number; share: number }[];
}

export async function startProfile(cdp: CDPSession): Promise<void> {
  await cdp.send('Profiler.enable');
  await cdp.send('Profiler.setSamplingInterval', { interval: 100 });
  await cdp.send('Profiler.start');
}

/** Stop and aggregate; `maps` gives the module map of a script URL (by its file name), if known. */
export async function stopProfile(cdp: CDPSession, maps: (url: string) => ModuleMap | null, top = 12): Promise<ProfileSummary> {
  const { profile } = (await cdp.send('Profiler.stop')) as unknown as { profile: Profile };
  await cdp.send('Profiler.disable');
  const byId = new Map(profile.nodes.map((n) => [n.id, n]));
  const self = new Map<number, number>();
  profile.samples.forEach((id, i) => self.set(id, (self.get(id) ?? 0) + (profile.timeDeltas[i] ?? 0) / 1000));
  const fn = new Map<string, { name: string; module: string; ms: number }>();
  const grp = new Map<string, number>();
  let busy = 0;
  for (const [id, ms] of self) {
    const cf = byId.get(id)!.callFrame;
    if (cf.functionName === '(idle)') continue;
    busy += ms;
    const map = cf.url ? maps(cf.url) : null;
    const module = map ? moduleAt(map, cf.lineNumber) : cf.url ? cf.url.replace(/^.*\//, '') : cf.functionName || '(native)';
    const group = map ? groupOf(module) : /^\(.*\)$/.test(cf.functionName) ? cf.functionName : module;
    const key = `${cf.functionName}|${module}|${cf.lineNumber}`;
    const e = fn.get(key) ?? { name: cf.functionName || '(anonymous)', module, ms: 0 };
    e.ms += ms;
    fn.set(key, e);
    grp.set(group, (grp.get(group) ?? 0) + ms);
  }
  const share = (ms: number): number => (busy > 0 ? ms / busy : 0);
  return {
    totalMs: busy,
    functions: [...fn.values()].sort((a, b) => b.ms - a.ms).slice(0, top).map((e) => ({ ...e, share: share(e.ms) })),
    groups: [...grp].map(([group, ms]) => ({ group, ms, share: share(ms) })).sort((a, b) => b.ms - a.ms).slice(0, top),
  };
}
