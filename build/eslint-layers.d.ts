/** Types of the layer rule (build/eslint-layers.js) for its test. */
export function layerOf(rel: string): string | null;
export function violation(from: string, to: string): string | null;
declare const plugin: { rules: Record<string, unknown> };
export default plugin;
