/**
 * The reading tools a time plot builds under and over itself — the peaks (with the log decrement), the settling
 * time and the crosshair — handed to timePlot by its caller, so that a page's script need not carry them: the
 * shell hands over stand-ins that load them on first use (src/shell/deferred-reading-kit.ts).
 */
import type { peakMarks } from './peak-marks.ts';
import type { settlingMarks } from './settling-marks.ts';
import type { crosshair } from './crosshair.ts';

export interface ReadingKit {
  peakMarks: typeof peakMarks;
  settlingMarks: typeof settlingMarks;
  crosshair: typeof crosshair;
}
