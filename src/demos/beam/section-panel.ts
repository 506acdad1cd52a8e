/**
 * Rectangular-section helper: width b and depth h (mm, h in the plane of bending) set A = b·h and
 * I = b·h³/12 through the page's parameters. The boxes always show the rectangle equivalent to the current
 * A and I (h = √(12 I/A), b = A/h), so a preset or a slider change reads back as a b × h section.
 */
import type { PanelSpec } from '../../shell/panel.ts';
import { checkValue, parseNumber, type ParamDesc } from '../../core/param.ts';
import { formatValue } from '../../core/format.ts';
import { h, uid } from '../../dom/html.ts';
import { beam, type BeamDerived, type BeamParams } from './definition.ts';

const desc = (key: 'A' | 'I'): ParamDesc => beam.params.find((d) => d.key === key)!;

const four = (x: number): string => String(Number(x.toPrecision(4)));

/** A (m²) and I (m⁴) of a b × h rectangle given in mm. */
export function rectangleSection(bMm: number, hMm: number): { A: number; I: number } {
  return { A: (bMm * hMm) / 1e6, I: (bMm * hMm ** 3) / 12 / 1e12 };
}

/** The b × h rectangle (mm) with this A and I. */
export function equivalentRectangle(A: number, I: number): { b: number; h: number } {
  // Root by root: 12·I/A under- or overflows at valid extremes (I = 5e-324 m⁴ with A = 1e3 m²), h does not.
  const hM = (Math.sqrt(12) * Math.sqrt(I)) / Math.sqrt(A);
  return { b: (A / hM) * 1e3, h: hM * 1e3 };
}

/** A box's text: the value to four digits, or empty where the rectangle's side is beyond the doubles. */
const shown = (x: number): string => (Number.isFinite(x) && x > 0 ? four(x) : '');


export const sectionPanel: PanelSpec<BeamParams, BeamDerived> = {
  id: 'section',
  title: 'Rectangular section',
  place: 'info',
  build(el, api) {
    const box = (label: string, key: string): { wrap: HTMLElement; input: HTMLInputElement } => {
      const id = uid(`sec-${key}`);
      const input = h('input', { id, type: 'text', inputmode: 'decimal', class: 'num', size: 6, 'data-section': key, autocomplete: 'off', spellcheck: 'false' });
      return { input, wrap: h('div', { class: 'beam-section-field' }, h('label', { for: id }, label, h('span', { class: 'unit' }, ' [mm]')), input) };
    };
    const b = box('Width b', 'b');
    const d = box('Depth h', 'h');
    const apply = h('button', { type: 'button', class: 'btn', 'data-action': 'set-section' }, 'Set A and I');
    const out = h('p', { class: 'beam-section-out', 'aria-live': 'polite' });
    const msg = h('p', { class: 'control-msg', 'aria-live': 'polite' });
    el.append(
      h('p', { class: 'beam-hint' }, 'h is the depth in the plane of bending (the drawing\'s up–down).'),
      h('div', { class: 'beam-section-row' }, b.wrap, h('span', { class: 'beam-times', 'aria-hidden': 'true' }, '×'), d.wrap, apply),
      out, msg);
    const read = (): { A: number; I: number } | null => {
      const bv = parseNumber(b.input.value), hv = parseNumber(d.input.value);
      if (bv === null || hv === null || !(bv > 0) || !(hv > 0)) return null;
      return rectangleSection(bv, hv);
    };
    const preview = (): void => {
      const s = read();
      out.textContent = s ? `A = b·h = ${formatValue(s.A)} m², I = b·h³/12 = ${formatValue(s.I)} m⁴` : 'b and h must be positive numbers (mm).';
    };
    // A box that does not hold a positive number says so (aria-invalid, as the parameter boxes do) and keeps
    // what was typed for correction; the next valid value or parameter change clears it.
    const flag = (): void => {
      for (const i of [b.input, d.input]) {
        const v = parseNumber(i.value);
        if (v === null || !(v > 0)) i.setAttribute('aria-invalid', 'true'); else i.removeAttribute('aria-invalid');
      }
    };
    const commit = (): void => {
      const s = read();
      flag();
      if (!s) { msg.textContent = 'b and h must be positive numbers in mm.'; return; }
      const bad = (['A', 'I'] as const).map((k) => checkValue(desc(k), s[k])).find((c) => !c.ok);
      if (bad && !bad.ok) { msg.textContent = bad.message; return; }
      msg.textContent = '';
      api.setParams({ A: s.A, I: s.I });
    };
    for (const i of [b.input, d.input]) {
      i.addEventListener('input', preview);
      i.addEventListener('keydown', (e) => { if (e.key === 'Enter') { e.preventDefault(); commit(); } });
    }
    apply.addEventListener('click', commit);
    return {
      update(p) {
        const r = equivalentRectangle(p.A, p.I);
        for (const [i, v] of [[b.input, r.b], [d.input, r.h]] as const) {
          if (document.activeElement === i) continue;
          i.value = shown(v);
          i.removeAttribute('aria-invalid');
        }
        preview();
      },
    };
  },
};
