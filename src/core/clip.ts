/**
 * A user-given string made safe to quote in a one-line message: control characters (line breaks, tabs, NUL…),
 * bidirectional controls (U+202A–U+202E, U+2066–U+2069, U+200E/F, U+061C) that could reorder the message around
 * them, and zero-width or invisible characters (U+200B–U+200D, U+2060, U+FEFF, U+00AD) shown as escapes, and at
 * most 40 characters kept.
 */
const UNSAFE = /[\u0000-\u001f\u007f-\u009f\u00ad\u061c\u200b-\u200f\u2028-\u202e\u2060-\u2069\ufeff]/g;

export function clip(s: string): string {
  const one = s.replace(UNSAFE, (c) => `\\u${c.charCodeAt(0).toString(16).padStart(4, '0')}`);
  return one.length > 40 ? `${one.slice(0, 40)}…` : one;
}
