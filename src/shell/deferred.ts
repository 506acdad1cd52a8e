/**
 * Deferred loading (issue 14: JS per page ≤ 40 KB gzip before the first frame). The tools a student opens on use
 * (src/shell/deferred-tools.ts lists them) are not in the page's script but in a second classic script, loaded
 * the first time one is used: a `<script src>` inserted into the page, naming a file in the folder of the page's
 * own script. That is the one mechanism, and it works wherever the page does — over http at a sub path, in a
 * cross-origin iframe and from file:// — under the page's CSP (script-src 'self'): no dynamic import, no module
 * script, no fetch, no eval. The script publishes its tools on window.vibrationLabTools; the build names it
 * (build/deferred-tools-plugin.ts); the dev server bundles the tools into the page instead.
 * A tool that must work at once when the page opens (say from a link's key) calls `loadTools()` during mount.
 */
import { bundledTools, toolsFile } from 'virtual:vl-deferred';
import type { Tools } from './deferred-tools.ts';

/** The page's own script, read while it runs (null on the dev server, whose scripts are modules). */
const own = document.currentScript instanceof HTMLScriptElement ? document.currentScript.src : '';
let loading: Promise<Tools> | null = null;

/** The tools, loading their script on the first call (a failed load is tried again on the next call). */
export function loadTools(): Promise<Tools> {
  if (bundledTools) return Promise.resolve(bundledTools);
  loading ??= new Promise<Tools>((resolve, reject) => {
    const s = document.createElement('script');
    s.src = new URL(toolsFile, own || document.baseURI).href;
    s.onload = s.onerror = () => {
      if (window.vibrationLabTools) { resolve(window.vibrationLabTools); return; }
      loading = null;
      s.remove();
      reject(new Error(`could not load ${toolsFile}`));
    };
    document.head.append(s);
  });
  return loading;
}

/**
 * A tool made once, on first use: `get(use)` runs `use` with it — at once when it is made, else when the script
 * has loaded. A failed load is reported through `failed` (a status line), never thrown into an event handler.
 */
export function deferredTool<T>(make: (t: Tools) => T, failed: (message: string) => void): (use: (tool: T) => void) => void {
  let made: T | null = null;
  return (use) => {
    if (made) { use(made); return; }
    loadTools().then((t) => { made ??= make(t); use(made); }, (e: unknown) => failed(e instanceof Error ? e.message : String(e)));
  };
}

/**
 * A stand-in control (a button the page shows until the tools are loaded): its first press loads them, `make`
 * builds the real tool and returns the nodes that take the stand-in's place and the real control, which is then
 * pressed for the student (the focus follows it).
 */
export function onFirstPress(button: HTMLButtonElement, make: (t: Tools) => { nodes: Node[]; press: HTMLElement | null }): void {
  button.addEventListener('click', () => {
    const focused = document.activeElement === button;
    loadTools().then((t) => {
      const { nodes, press } = make(t);
      button.replaceWith(...nodes);
      press?.click();
      if (focused) press?.focus();
    }, () => {});
  }, { once: true });
}
