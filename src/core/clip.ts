/**
 * A user-given string made safe to quote in a one-line message: control characters (line breaks, tabs, NUL…)
 * shown as escapes, and at most 40 characters kept.
 */
export function clip(s: string): string {
  const one = s.replace(/[\u0000-\u001f\u007f\u2028\u2029]/g, (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`);
  return one.length > 40 ? `${one.slice(0, 40)}…` : one;
}
