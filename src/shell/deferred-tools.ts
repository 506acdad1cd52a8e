/**
 * The deferred tools: the second classic script of every page (assets/tools-<hash>.js, one file for all pages),
 * loaded on first use by src/shell/deferred.ts. Only what a student opens belongs here — nothing in this file's
 * imports may be on screen when a page loads — and the postMessage API, which only a framed page loads (at once). The script publishes the tools on window.vibrationLabTools; it
 * carries its own copy of the small helpers it shares with the page (h, msg, formatValue), which hold no state
 * but uid's counter (kept on the window, src/dom/html.ts).
 */
import { exportDialog } from './export-dialog.ts';
import { embedDialog } from './embed-dialog.ts';
import { displayDialog } from './display-dialog.ts';
import { attachDataTable } from './data-table.ts';
import { installEmbedApi, postHeight } from './embed-api.ts';
import { peakMarks } from '../plots/peak-marks.ts';
import { settlingMarks } from '../plots/settling-marks.ts';
import { crosshair } from '../plots/crosshair.ts';
import { keptRuns } from './kept-runs.ts';

const tools = { exportDialog, embedDialog, displayDialog, attachDataTable, installEmbedApi, postHeight, peakMarks, settlingMarks, crosshair, keptRuns };

export type Tools = typeof tools;

declare global {
  interface Window { vibrationLabTools?: Tools }
}

window.vibrationLabTools = tools;
