/**
 * Series styles: colour (a CSS custom property per theme) *and* dash, so series differ without colour too.
 */
export interface SeriesStyle {
  color: string;
  dash: string;
  width: number;
}

const DASHES = ['', '7 4', '2 3', '10 3 2 3', '4 4', '1 2'];

export function seriesStyle(i: number): SeriesStyle {
  return { color: `var(--series-${(i % 6) + 1})`, dash: DASHES[i % DASHES.length], width: 2 };
}

export const FAINT: SeriesStyle = { color: 'var(--faint)', dash: '3 3', width: 1.25 };
