/**
 * Keeps an SVG's text readable however far its viewBox is scaled down: sets --vb-px, viewBox units per CSS px,
 * on the SVG whenever its box changes, and the stylesheet sizes every text at least 11px × --vb-px
 * (app.css: --min-text), which renders at 11 CSS px or more. The viewBox is scaled as preserveAspectRatio's
 * default (meet) does: by the smaller of the two ratios.
 */
export function keepTextReadable(svg: SVGSVGElement, width: number, height: number): void {
  const set = (w: number, h: number): void => {
    const scale = Math.min(w / width, h / height);
    if (scale > 0 && Number.isFinite(scale)) svg.style.setProperty('--vb-px', (1 / scale).toFixed(4));
  };
  new ResizeObserver((entries) => { for (const e of entries) set(e.contentRect.width, e.contentRect.height); }).observe(svg);
}

/**
 * The size in viewBox units of scene text set at `px` (its stylesheet size), at least 11 CSS px as the
 * stylesheet makes it: for a scene to judge whether a label fits. Read from the SVG's own style: no layout.
 */
export function textUnits(svg: SVGSVGElement, px: number): number {
  const vb = Number(svg.style.getPropertyValue('--vb-px')) || 1;
  return Math.max(px, 11 * vb);
}
