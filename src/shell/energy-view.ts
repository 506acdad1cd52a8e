/**
 * The energy view every page gets whose demo has the spec's energy channels (KE, PE, Ediss, Ein): a time plot of
 * the four and the bar view at the scrubber's time. Generic over the registry: nothing per demo.
 */
import type { ChannelDesc } from '../core/trajectory.ts';
import { hasEnergyChannels } from '../core/energy-channels.ts';
import type { PlotView } from '../plots/plot-view.ts';
import { timePlot } from '../plots/time-plot.ts';
import { energyBars } from '../plots/energy-bars.ts';
import { deferredReadingKit } from './deferred-reading-kit.ts';

export function energyViews(container: HTMLElement, channels: readonly ChannelDesc[]): PlotView[] {
  if (!hasEnergyChannels(channels.map((c) => c.key))) return [];
  return [
    timePlot(container, {
      kind: 'time', id: 'energy', title: 'Energy', y: { label: 'Energy', unit: 'J' },
      series: [{ channel: 'KE', label: 'KE' }, { channel: 'PE', label: 'PE' }, { channel: 'Ediss', label: 'E_diss' }, { channel: 'Ein', label: 'E_in' }],
    }, deferredReadingKit),
    energyBars(container),
  ];
}
