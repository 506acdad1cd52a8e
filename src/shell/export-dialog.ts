/** The "Export" dialog: CSV of the time series, SVG and PNG of the scene and of each plot, all offline. */
import { msg } from '../core/i18n/tool-messages.ts';
import { h } from '../dom/html.ts';
import { dialog } from '../ui/dialog.ts';
import { exportCsv, exportShapeCsv } from '../core/export-csv.ts';
import { sampleGrid } from '../core/trajectory.ts';
import { download } from './download.ts';
import { standaloneSvg, svgToPng } from './svg-export.ts';
import type { ShellContext } from './context.ts';

function csvStep(tEnd: number): number {
  return tEnd <= 50 ? 0.01 : Number((tEnd / 5000).toPrecision(2));
}

export function exportDialog(ctx: ShellContext): { open(): void } {
  const dlg = dialog(msg.exportTitle, 'dialog-export');
  const note = h('p', { class: 'dialog-msg', role: 'status' });
  const base = (): string => `vibration-lab-${ctx.model.id}`;
  const targets = (): { name: string; label: string; svg: SVGSVGElement }[] => [
    { name: 'scene', label: msg.drawing, svg: ctx.stage.svg },
    ...ctx.plots.map((p) => ({ name: p.id, label: p.root.querySelector('.plot-title')?.textContent ?? p.id, svg: p.root.querySelector('svg')! })),
  ];
  const list = h('ul', { class: 'export-list' });
  const build = (): void => {
    list.replaceChildren();
    const model = ctx.model;
    if (model.kind === 'shape') {
      // The beam exports its shape over x, as the CLI prints it (not the animation's time series).
      const b = h('button', { type: 'button', class: 'btn', 'data-export': 'csv' }, msg.shapeCsv);
      b.addEventListener('click', () => {
        const shape = model.shape(ctx.params(), 101);
        download(new Blob([exportShapeCsv(model, ctx.params(), shape)], { type: 'text/csv' }), `${base()}.csv`);
        note.textContent = msg.savedShape(shape.x.length);
      });
      list.append(h('li', {}, b));
    } else {
      const b = h('button', { type: 'button', class: 'btn', 'data-export': 'csv' }, msg.csv);
      b.addEventListener('click', () => {
        const tr = ctx.traj();
        const dt = csvStep(tr.tEnd);
        const s = sampleGrid(tr, dt);
        const truncation = tr.truncated ? { reason: tr.truncated, tReached: tr.tReached } : null;
        // Kept runs on the same grid (empty past the time a run was solved to).
        const kept = ctx.ghosts().map((g, i) => {
          const series: Record<string, number[]> = {};
          for (const c of g.traj.channels) series[c] = s.t.map((ti) => (ti <= g.traj.tReached ? g.traj.at(ti)[c] : NaN));
          return { name: `run ${i + 1}`, params: g.params, series };
        });
        download(new Blob([exportCsv(model, ctx.params(), s.t, s.series, truncation, kept)], { type: 'text/csv' }), `${base()}.csv`);
        note.textContent = msg.savedRows(s.t.length, dt) + (truncation ? ` ${msg.savedTruncated}` : '');
      });
      list.append(h('li', {}, b));
    }
    for (const tg of targets()) {
      const svgB = h('button', { type: 'button', class: 'btn', 'data-export': `svg-${tg.name}` }, 'SVG');
      const pngB = h('button', { type: 'button', class: 'btn', 'data-export': `png-${tg.name}` }, 'PNG');
      svgB.addEventListener('click', () => {
        download(new Blob([standaloneSvg(tg.svg)], { type: 'image/svg+xml' }), `${base()}-${tg.name}.svg`);
        note.textContent = msg.savedAs(tg.label, 'SVG');
      });
      pngB.addEventListener('click', async () => {
        const box = tg.svg.viewBox.baseVal;
        try {
          const png = await svgToPng(standaloneSvg(tg.svg), box.width || tg.svg.clientWidth, box.height || tg.svg.clientHeight);
          download(png, `${base()}-${tg.name}.png`);
          note.textContent = msg.savedAs(tg.label, 'PNG');
        } catch (e) {
          note.textContent = msg.pngFailed(e instanceof Error ? e.message : String(e));
        }
      });
      list.append(h('li', {}, h('span', { class: 'export-label' }, tg.label), svgB, pngB));
    }
  };
  dlg.body.append(h('p', {}, msg.exportNote), list, note);
  return { open() { build(); note.textContent = ''; dlg.open(); } };
}
