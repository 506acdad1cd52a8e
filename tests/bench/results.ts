/** The shape of bench/results.json and of the bench's options (see main.ts). */
import type { Params } from '../../src/core/param.ts';
import type { LatencyRun } from './browser-latency.ts';
import type { DragRun } from './browser-drag.ts';
import type { AnimationRun } from './browser-animation.ts';
import type { LoadRun } from './browser-load.ts';
import type { ProfileSummary } from './browser-profile.ts';
import type { ModelTiming } from './model-timing.ts';
import type { HeavyResult, SolveCost } from './heavy-settings.ts';
import type { WpRow } from './work-precision.ts';
import type { BuildSize } from './sizes.ts';
import type { Machine } from './machine.ts';
import type { Verdict } from './budgets.ts';

export type Phase = 'latency' | 'drag' | 'animation' | 'load' | 'size' | 'wp' | 'heavy';
export const ALL_PHASES: readonly Phase[] = ['size', 'latency', 'drag', 'animation', 'load', 'wp', 'heavy'];

export interface BenchOptions {
  root: string;
  dist: string;
  /** The build served over http, e.g. http://127.0.0.1:4321/courses/vib/ */
  httpBase: string;
  /** An unminified build of the same sources, for profiles where a budget is over (optional). */
  profileDist?: string;
  phases: readonly Phase[];
  /** Only these pages (default: every page of the build). */
  pages?: readonly string[];
  changes: number;
  animSeconds: number;
  loads: number;
  referenceFile: string;
  chromiumPath: string;
  /** Stop starting new measurements so the run ends within about this many seconds. */
  deadlineSeconds: number;
  build: { mode: string; rebuilt: boolean; seconds: number };
  log(msg: string): void;
}

export interface PageResult {
  page: string;
  demo: boolean;
  notes: string[];
  latency?: { normal: LatencyRun; throttled: LatencyRun };
  /** Dragging the scene's first body and the first plot marker (null: the page has none). */
  drag?: { object: DragRun | null; marker: DragRun | null };
  /** The pure part (derive + solve + sampling) of the same changes in Node. */
  model?: ModelTiming;
  animation?: AnimationRun;
  load?: { file: LoadRun; http: LoadRun };
  profile?: { slider?: ProfileSummary; animation?: ProfileSummary; load?: ProfileSummary };
}

export interface DemoHeavy {
  demo: string;
  kind: string;
  hasPage: boolean;
  slider?: HeavyResult;
  valid?: HeavyResult;
  named: { label: string; params: Params; cost: SolveCost; expectTruncated?: boolean; ok: boolean }[];
}

export interface Results {
  schema: 1;
  date: string;
  seconds: number;
  machine: Machine;
  build: BenchOptions['build'] & { dist: string };
  settings: { changes: number; throttle: number; animSeconds: number; loads: number; viewport: string };
  budgets: Verdict[];
  pages: PageResult[];
  size?: BuildSize & { composition?: Record<string, { group: string; bytes: number; share: number }[]> };
  workPrecision?: WpRow[];
  heavy?: DemoHeavy[];
  notes: string[];
}

