// The same theta histories in polar form (Planet Fig. 14): angle = theta, radius = time since the first sample, the
// slots as radial lines.
import { wrap360 } from '../lib/angles.js';
import { satelliteStyle } from '../lib/palette.js';
import { formatUtc, formatUtcDate, MS_PER_DAY } from '../lib/time.js';
import { baseOption, escapeHtml } from './echarts.js';

export function polarOption({ satellites }) {
  let t0 = Infinity;
  let t1 = -Infinity;
  for (const s of satellites) {
    for (const list of [s.past, s.predicted, s.slots]) {
      for (const [t] of list || []) {
        t0 = Math.min(t0, t);
        t1 = Math.max(t1, t);
      }
    }
  }
  const days = (t) => (t - t0) / MS_PER_DAY;
  const rmax = Math.max(days(t1), 1e-3);
  const series = [];
  for (const s of satellites) {
    const { colour } = satelliteStyle(s.index);
    const common = { name: s.name, coordinateSystem: 'polar', type: 'line', showSymbol: false, itemStyle: { color: colour } };
    if (s.past && s.past.length) {
      series.push({ ...common, id: `${s.name}/OD`, data: s.past.map(([t, d]) => [days(t), wrap360(d), t]),
        lineStyle: { width: 1.5, color: colour } });
    }
    if (s.predicted && s.predicted.length) {
      series.push({ ...common, id: `${s.name}/predicted`, data: s.predicted.map(([t, d]) => [days(t), wrap360(d), t]),
        lineStyle: { width: 2, type: [6, 4], color: colour } });
    }
    const slot = s.slots && s.slots.length ? s.slots[s.slots.length - 1][1] : null;
    if (slot !== null && Number.isFinite(slot)) {
      series.push({ ...common, id: `${s.name}/slot`, data: [[0, wrap360(slot)], [rmax, wrap360(slot)]],
        lineStyle: { width: 1, type: [1, 3], color: colour }, silent: true, tooltip: { show: false } });
    }
  }
  return {
    ...baseOption(),
    legend: { top: 4, type: 'scroll', data: satellites.map((s) => s.name) },
    polar: { center: ['50%', '56%'], radius: '72%' },
    angleAxis: { type: 'value', min: 0, max: 360, interval: 45, startAngle: 90, clockwise: false,
      axisLabel: { formatter: '{value} deg' } },
    radiusAxis: { type: 'value', min: 0, max: Number(rmax.toPrecision(3)), axisLabel: { formatter: '{value} d' } },
    title: { text: `radius: days since ${formatUtcDate(t0)} 00:00 UTC (t = ${formatUtc(t0)})`, left: 0, bottom: 0,
      textStyle: { fontSize: 12, fontWeight: 'normal', color: '#555' } },
    tooltip: {
      trigger: 'item', confine: true,
      formatter: (p) => `<b>${escapeHtml(p.seriesName)}</b> - ${escapeHtml((p.seriesId || '').split('/').pop())}<br>${
        formatUtc(p.value[2])}<br>theta = ${Number(p.value[1]).toFixed(3)} deg`,
    },
    series,
  };
}
