/** Static HTML of the site chrome, the demo pages and the gallery, rendered at build time. */
import type { AnyDemo as DemoModel } from '../src/core/demo-model.ts';
import { CATEGORY_TITLES, type Category, type DemoText } from '../src/core/demo-text.ts';
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';

import { renderTexIn, tex } from './tex.ts';
import { msg } from '../src/core/i18n/messages.ts';
import { pageIds } from './page-list.ts';
import { verificationBody } from './verification-page.ts';

/** Read from package.json here (the app's src/core/version.ts imports the JSON, which Node's loader of this config warns about). */
const VERSION: string = (JSON.parse(readFileSync(resolve(import.meta.dirname, '../package.json'), 'utf8')) as { version: string }).version;

export const CSP = [
  "default-src 'self'",
  "connect-src 'none'",
  "img-src 'self' data: blob:",
  "style-src 'self' 'unsafe-inline'",
  "script-src 'self'",
  "font-src 'self'",
  "object-src 'none'",
  "base-uri 'none'",
  "form-action 'none'",
].join('; ');

export function esc(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

export function headExtras(model: DemoModel | undefined, isBuild: boolean): string {
  const desc = model?.text?.summary ?? 'Interactive demonstrations of mechanical vibrations: free and forced SDOF, pendulums, beams, multi-degree-of-freedom chains, suspensions and absorbers.';
  const csp = isBuild ? `<meta http-equiv="Content-Security-Policy" content="${CSP}">\n` : '';
  return `${csp}<meta name="description" content="${esc(desc)}">
<meta name="color-scheme" content="light dark">
<link rel="icon" href="data:,">`;
}

function header(current: string): string {
  return `<header class="site-header" data-chrome>
  <a class="brand" href="index.html"><span class="brand-mark" aria-hidden="true">∿</span> Vibration Lab</a>
  <span class="crumb">${esc(current)}</span>
</header>`;
}

function footer(): string {
  return `<footer class="site-footer" data-chrome>
  <span>Vibration Lab <span class="version">v${esc(VERSION)}</span></span>
  <span>Open source (MIT). The topics follow the 2012 Mathematica CDF vibration demonstrations that these pages replace.</span>
  <span>No cookies, no tracking, no requests leave this page.</span>
  <span><a href="verification.html">How the demos are checked</a></span>
</footer>`;
}

/** The verification page: the published evidence inside the site chrome. */
export function verificationPage(): string {
  return `${header('How the demos are checked')}
<main class="gallery verification-page" id="main">
${verificationBody()}
</main>
${footer()}`;
}

/** The "Try this" prompts, in the HTML (src/shell/teaching-panel.ts wires each button to its prompt's setting). */
function tryThis(tries: NonNullable<DemoText['tryThis']>, drag?: string): string {
  if (!tries.length && !drag) return '';
  const hint = drag ? `<p class="try-drag">${esc(drag)}</p>` : '';
  const items = tries.map((tt, i) => `<li><p>${esc(tt.text)}</p><button type="button" class="btn btn-try" data-try="${i}">${msg.setItUp}</button></li>`).join('');
  return `<section class="try-this" aria-labelledby="try-h"><h2 id="try-h">${msg.tryThis}</h2>${hint}${items ? `<ol class="try-list">${items}</ol>` : ''}</section>`;
}

export function demoBody(model: DemoModel): string {
  const t = model.text;
  if (!t) throw new Error(`demo ${model.id} has no text`);
  // Focusable, so a formula wider than its column can be scrolled from the keyboard too.
  const eqs = t.equations.map((e, i) => `<div class="eq" tabindex="0" role="group" aria-label="Equation ${i + 1}">${tex(e, true)}</div>`).join('\n');
  const diffs = t.differences.map((d) => `<li>${renderTexIn(d)}</li>`).join('\n');
  return `${header(model.title)}
<main class="demo" id="main" data-demo="${esc(model.id)}">
  <div class="demo-head">
    <h1>${esc(model.title)}</h1>
    <p class="summary">${esc(t.summary)}</p>
    <div class="toolbar" id="toolbar"></div>
  </div>
  <div id="notices" class="notices" role="status" aria-live="polite"></div>
  <p id="status" class="status" role="status" aria-live="polite"></p>
  <p id="scene-description" class="visually-hidden" aria-live="polite"></p>
  <div class="layout">
    <section class="controls" id="controls" aria-label="${msg.parameters}"></section>
    <section class="stage" aria-label="${msg.simulation}">
      <div id="scene" class="scene"></div>
      <div id="transport" class="transport"></div>
      <div id="plots" class="plots"></div>
      <div id="teaching" class="teaching">${tryThis(t.tryThis ?? [], t.drag)}</div>
    </section>
    <aside class="info">
      <section class="readouts-box" aria-labelledby="readouts-h"><h2 id="readouts-h">${msg.results}</h2><div id="readouts"></div></section>
      <section class="equations" aria-labelledby="eq-h"><h2 id="eq-h">${msg.equations}</h2>${eqs}</section>
      <details class="about" id="about">
        <summary>${msg.about}</summary>
        <div class="about-body">${renderTexIn(t.about)}</div>
        <h3>${msg.differences}</h3>
        <ul class="differences">${diffs}</ul>
        <p class="verified"><a href="verification.html#ev-ref">How this demo is checked</a> against independent exact answers.</p>
      </details>
    </aside>
  </div>
</main>
${t.instructor ? `<template id="instructor-note">${renderTexIn(t.instructor)}</template>` : ''}
${footer()}`;
}

export function galleryBody(list: readonly DemoModel[]): string {
  const cats = Object.keys(CATEGORY_TITLES) as Category[];
  const sections = cats.map((c) => {
    const items = list.filter((d) => d.text?.category === c && pageExists(d.id));
    if (!items.length) return '';
    const cards = items.map((d) => `<li class="card">
      <a href="${esc(d.id)}.html">
        <span class="card-drawing" aria-hidden="true">${cardSvg(d.text?.card ?? '')}</span>
        <span class="card-title">${esc(d.title)}</span>
        <span class="card-summary">${esc(d.text?.summary ?? '')}</span>
        <span class="card-topics">${(d.text?.topics ?? []).map((x) => `<span class="topic">${esc(x)}</span>`).join(' ')}</span>
      </a></li>`).join('\n');
    return `<section class="gallery-section" aria-labelledby="cat-${c}"><h2 id="cat-${c}">${CATEGORY_TITLES[c]}</h2><ul class="cards">${cards}</ul></section>`;
  }).join('\n');
  return `${header(msg.gallery)}
<main class="gallery" id="main">
  <div class="intro">
    <h1>Vibration Lab</h1>
    <p>Interactive demonstrations for a first course in mechanical vibrations. Every curve is solved to high accuracy
    and checked against exact solutions; every page works in a browser, inside a course page, or offline from a folder.</p>
  </div>
  ${sections}
</main>
${footer()}`;
}

function cardSvg(inner: string): string {
  return `<svg viewBox="0 0 120 80" width="120" height="80" focusable="false">${inner}</svg>`;
}

function pageExists(id: string): boolean {
  return pageIds.includes(id);
}
