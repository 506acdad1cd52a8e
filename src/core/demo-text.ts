/**
 * The static text of a demo: rendered into its page at build time (KaTeX included), shown in the gallery.
 * Strings are our own trusted HTML; `$…$` is inline TeX and `$$…$$` display TeX.
 */
export type Category = 'sdof' | 'continuous' | 'mdof' | 'applications';

export const CATEGORY_TITLES: Readonly<Record<Category, string>> = {
  sdof: 'Single degree of freedom',
  continuous: 'Continuous systems',
  mdof: 'Several degrees of freedom',
  applications: 'Applications',
};

export interface TryThis {
  /** The prompt: predict, then check. */
  text: string;
  /** The parameters the prompt's button sets. */
  params: Readonly<Record<string, number | string>>;
}

/**
 * The instructor note's ready assignment: the setting its link opens with, what the link locks (the keys the
 * assignment holds fixed) and what the students are asked to vary (never locked). Every key is a parameter key.
 */
export interface Assignment {
  /** The setting the link opens with (keys not given keep their defaults). */
  params: Readonly<Record<string, number | string>>;
  /** The keys the assignment holds fixed: the link locks exactly these. */
  fixed: readonly string[];
  /** The keys the students vary to answer it: never locked. */
  varies: readonly string[];
}

export interface DemoText {
  /** One line for the gallery card and the page's description. */
  summary: string;
  topics: readonly string[];
  category: Category;
  /** Display equations of motion (TeX). */
  equations: readonly string[];
  /** "About this model": assumptions and notes (HTML with $TeX$). */
  about: string;
  /** Where the 2012 CDF original was wrong or limited, and what we do instead (HTML with $TeX$). */
  differences: readonly string[];
  tryThis?: readonly TryThis[];
  /** What the drawing and the plots let you drag on this page, said first in "Try this" (plain text). */
  drag?: string;
  /** Instructor note: learning goals and a suggested assignment (HTML). */
  instructor?: string;
  /** The note's assignment, from which its link is built (required with `instructor`: a unit test checks it). */
  assignment?: Assignment;
  /** The gallery card's line drawing: inner SVG of a 120×80 box (src/demos/<id>/card.ts). */
  card: string;
}
