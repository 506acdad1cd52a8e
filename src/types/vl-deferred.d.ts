/** build/deferred-tools-plugin.ts: the deferred tools' script name (build), or the tools themselves (dev server). */
declare module 'virtual:vl-deferred' {
  import type { Tools } from '../shell/deferred-tools.ts';
  /** The tools, bundled into the page (dev server only); null in a build. */
  export const bundledTools: Tools | null;
  /** The tools' script file name, in the folder of the page's own script ('' on the dev server). */
  export const toolsFile: string;
}
