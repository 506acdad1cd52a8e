/** Build-time KaTeX: `$$…$$` display and `$…$` inline TeX inside our own HTML strings. */
import katex from 'katex';

export function tex(src: string, display = false): string {
  return katex.renderToString(src, { displayMode: display, throwOnError: true, output: 'htmlAndMathml', strict: 'ignore' });
}

/** Render every $$…$$ and $…$ in a trusted HTML string (a literal dollar is written \$). */
export function renderTexIn(html: string): string {
  return html
    .replace(/\$\$([\s\S]+?)\$\$/g, (_m, t: string) => tex(t, true))
    .replace(/(^|[^\\])\$([^$]+?)\$/g, (_m, pre: string, t: string) => pre + tex(t, false))
    .replace(/\\\$/g, '$');
}
