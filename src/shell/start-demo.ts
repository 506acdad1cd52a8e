/** Page entry: mount the demo and expose its read-only handle for the embed API and the tests. */
import type { AnyView } from './demo-view.ts';
import { mountDemo, type DemoHandle } from './mount-demo.ts';

declare global {
  interface Window { vibrationLab?: DemoHandle }
}

export function startDemo(view: AnyView): void {
  const go = (): void => { window.vibrationLab = mountDemo(view); };
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', go, { once: true });
  else go();
}
