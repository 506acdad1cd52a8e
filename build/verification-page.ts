/**
 * The verification page (verification.html): the evidence the tests produce, rendered into static HTML at build
 * time from tests/evidence/*.json (no fetch, nothing from ../shared at run time: it works from disk like every
 * page). src/cli/check-reference.test.ts and tests/evidence/solver-evidence.test.ts fail when the published
 * numbers drift from what the code gives.
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { PublishedReferences, ReferenceRow } from '../tests/evidence/reference-lines.ts';
import type { SolverEvidence } from '../tests/evidence/solver-evidence.ts';

const dir = resolve(import.meta.dirname, '../tests/evidence');

function esc(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

function sci(x: number): string {
  return x === 0 ? '0' : x.toExponential(1).replace('e-', '×10⁻').replace('e+', '×10^').replace(/⁻(\d+)/, (_m, d: string) => `⁻${[...d].map((c) => '⁰¹²³⁴⁵⁶⁷⁸⁹'[Number(c)]).join('')}`);
}

/** The tolerance each published quantity is held to (the checker's rules). */
function tolerance(row: ReferenceRow, name: string): string {
  if (row.demo === 'beam') return name === 'betaL' ? '10⁻¹⁰ (relative)' : name === 'phi' ? '10⁻⁹ (absolute)' : '10⁻⁹ (relative)';
  return '10⁻⁶';
}

function referenceTables(pub: PublishedReferences): string {
  const systems = [...new Set(pub.rows.map((r) => r.system))].sort();
  return systems.map((s) => {
    const rows = pub.rows.filter((r) => r.system === s);
    const demo = rows[0]?.demo ?? '';
    const m = pub.methods[s];
    const body = rows.map((r) => `<tr><td>${esc(r.label)}</td><td>${r.errors.map(([n, e]) => `<span class="ev-pair"><span class="ev-name">${esc(n)}</span> ${sci(e)}</span>`).join(' ')}</td><td>${r.errors.map(([n]) => tolerance(r, n)).filter((x, i, a) => a.indexOf(x) === i).join(', ')}</td><td class="${r.ok ? 'ev-ok' : 'ev-fail'}">${r.ok ? 'passes' : 'FAILS'}</td></tr>`).join('\n');
    return `<section class="ev-system" aria-labelledby="ev-${s}">
  <h3 id="ev-${s}">${esc(s)} — <a href="${esc(demo)}.html">${esc(demo)}</a></h3>
  <p class="ev-method"><strong>Compared with:</strong> ${esc(m?.method ?? '')} <span class="ev-file">(${esc(m?.file ?? '')})</span></p>
  <div class="ev-scroll" tabindex="0" role="group" aria-label="Errors of system ${esc(s)}"><table class="ev-table">
    <thead><tr><th scope="col">case</th><th scope="col">our error per channel</th><th scope="col">tolerance</th><th scope="col">result</th></tr></thead>
    <tbody>${body}</tbody></table></div>
</section>`;
  }).join('\n');
}

function solverTables(ev: SolverEvidence): string {
  const ar = ev.arenstorf.map((a) => `<tr><td>${sci(a.rtol)} / ${sci(a.atol)}</td><td>${a.ours.evaluations}, ${a.ours.steps}, ${a.ours.rejected}</td><td>${a.fortran.evaluations}, ${a.fortran.steps}, ${a.fortran.rejected}</td></tr>`).join('');
  const en = ev.energy.map((e) => `<tr><td><a href="${esc(e.demo)}.html">${esc(e.demo)}</a></td><td>${esc(e.setting)}, ${e.tEnd.toPrecision(3)} s</td><td>${sci(e.drift)}</td></tr>`).join('');
  const bm = ev.beam.map((b) => `<tr><td>${esc(b.bc)}</td><td>${b.mode}</td><td>${b.ours.toFixed(9)}</td><td>${b.literature.toFixed(8)}</td><td>${sci(Math.abs(b.ours - b.literature) / b.literature)}</td></tr>`).join('');
  return `<section aria-labelledby="ev-solver"><h2 id="ev-solver">The integrator against Hairer's dopri5.f</h2>
<p>One period of the Arenstorf orbit (a classic test of adaptive step-size control). Equal counts mean the same
initial step, error norm and accept/reject decision at every step as the Fortran reference code (as wrapped by SciPy).</p>
<div class="ev-scroll" tabindex="0" role="group" aria-label="Step counts"><table class="ev-table"><thead><tr><th scope="col">rtol / atol</th><th scope="col">ours: evaluations, accepted, rejected</th><th scope="col">dopri5.f</th></tr></thead><tbody>${ar}</tbody></table></div></section>
<section aria-labelledby="ev-energy"><h2 id="ev-energy">Energy of the undamped demos</h2>
<p>Largest change of the total energy over the run, relative to the largest kinetic energy (the physics conserves it exactly).</p>
<div class="ev-scroll" tabindex="0" role="group" aria-label="Energy drift"><table class="ev-table"><thead><tr><th scope="col">demo</th><th scope="col">run</th><th scope="col">drift</th></tr></thead><tbody>${en}</tbody></table></div></section>
<section aria-labelledby="ev-beam"><h2 id="ev-beam">Beam roots β<sub>n</sub>L against the literature</h2>
<p>Our roots of the frequency equations beside the values tabulated by Blevins (<i>Formulas for Natural Frequency and Mode Shape</i>, table 8-1).</p>
<div class="ev-scroll" tabindex="0" role="group" aria-label="Beam roots"><table class="ev-table"><thead><tr><th scope="col">end conditions</th><th scope="col">mode</th><th scope="col">ours</th><th scope="col">literature</th><th scope="col">relative difference</th></tr></thead><tbody>${bm}</tbody></table></div></section>`;
}

export function verificationBody(): string {
  const pub = JSON.parse(readFileSync(resolve(dir, 'reference-errors.json'), 'utf8')) as PublishedReferences;
  const ev = JSON.parse(readFileSync(resolve(dir, 'solver-evidence.json'), 'utf8')) as SolverEvidence;
  const worst = Math.max(...pub.rows.filter((r) => r.demo !== 'beam').flatMap((r) => r.errors.map(([, e]) => e)));
  return `<div class="intro verification">
  <h1>How the demos are checked</h1>
  <p>Every curve on these pages comes from our own Dormand–Prince 5(4) integrator (relative tolerance 10⁻¹⁰) or a
  closed form. Each is compared, by the command-line tool that prints the same numbers as the pages, with
  independent answers computed in high precision by other means — closed forms and elliptic functions in mpmath,
  modal superposition, a Taylor-series integrator — none of them from our code. The error is the largest
  difference over the reference's time grid divided by the largest value of that channel; the promise is 10⁻⁶.
  Worst time-history error today: <strong>${sci(worst)}</strong> over ${pub.rows.length} compared cases.
  These numbers are regenerated by the test suite, which fails if they change.</p>
</div>
${solverTables(ev)}
<section aria-labelledby="ev-ref"><h2 id="ev-ref">Every reference case</h2>
${referenceTables(pub)}
</section>`;
}
