// theta(t) per satellite against its slot (Planet Fig. 11): the past from OD (osculating theta at the OD epochs and
// the estimator's per-cycle fits), the future the plan predicts (dashed), the slot assigned to each satellite as a
// dotted line, and "now".
import { displayCut, windowedSeries } from '../lib/angles.js';
import { satelliteStyle } from '../lib/palette.js';
import { formatUtc } from '../lib/time.js';
import { baseOption, escapeHtml, timeAxis, valueAxis } from './echarts.js';

/// satellites: [{name, index, reference, past: [[t_ms, deg]], estimates: [[t_ms, deg, sigma_deg|null]],
///   predicted: [[t_ms, deg]], slots: [[t_ms, deg]]}]; markers: [{t, label}]
export function thetaOption({ satellites, markers = [] }) {
  const all = [];
  for (const s of satellites) {
    for (const list of [s.past, s.estimates, s.predicted, s.slots]) for (const p of list || []) all.push(p[1]);
  }
  const cut = displayCut(all);
  const series = [];
  for (const s of satellites) {
    const { colour, dash } = satelliteStyle(s.index);
    const common = { name: s.name, itemStyle: { color: colour }, emphasis: { focus: 'series' } };
    if (s.past && s.past.length) {
      series.push({ ...common, id: `${s.name}/OD`, type: 'line', data: windowedSeries(s.past, cut), showSymbol: s.past.length < 80,
        symbolSize: 4, lineStyle: { width: 1.5, type: dash, color: colour }, connectNulls: false });
    }
    if (s.estimates && s.estimates.length) {
      series.push({ ...common, id: `${s.name}/estimate`, type: 'scatter', symbol: 'diamond', symbolSize: 8,
        data: s.estimates.map(([t, d, sigma]) => ({ value: [t, windowedSeries([[t, d]], cut)[0][1]], sigma })) });
    }
    if (s.predicted && s.predicted.length) {
      series.push({ ...common, id: `${s.name}/predicted`, type: 'line', data: windowedSeries(s.predicted, cut), showSymbol: false,
        lineStyle: { width: 2, type: [6, 4], color: colour }, connectNulls: false });
    }
    if (s.slots && s.slots.length) {
      series.push({ ...common, id: `${s.name}/slot`, type: 'line', step: 'end', data: windowedSeries(s.slots, cut), showSymbol: false,
        lineStyle: { width: 1.5, type: [1, 3], color: colour, opacity: 0.9 }, connectNulls: false,
        endLabel: { show: true, formatter: () => `slot ${s.name}`, color: colour, fontSize: 11 } });
    }
  }
  if (series.length && markers.length) {
    series[0].markLine = {
      symbol: 'none', silent: true, animation: false,
      lineStyle: { color: '#555', type: 'solid', width: 1 },
      label: { formatter: (p) => p.name, position: 'insideEndTop', color: '#333' },
      data: markers.map((m) => ({ xAxis: m.t, name: m.label })),
    };
  }
  const option = baseOption();
  return {
    ...option,
    grid: { ...option.grid, right: 96, bottom: 78 },
    legend: { top: 4, type: 'scroll', data: satellites.map((s) => s.name) },
    tooltip: {
      trigger: 'item', confine: true,
      formatter: (p) => {
        const v = Array.isArray(p.value) ? p.value : p.data && p.data.value;
        const kind = p.seriesId ? p.seriesId.split('/').pop() : '';
        const sigma = p.data && p.data.sigma ? ` (1-sigma ${p.data.sigma.toFixed(3)} deg)` : '';
        return `<b>${escapeHtml(p.seriesName)}</b> - ${escapeHtml(kind)}<br>${formatUtc(v[0])}<br>theta = ${
          Number(v[1]).toFixed(3)} deg${sigma}`;
      },
    },
    xAxis: timeAxis('time (UTC)', { nameGap: 34 }),
    yAxis: valueAxis('relative angle theta [deg]', { axisLabel: { formatter: '{value}' } }),
    dataZoom: [{ type: 'inside', filterMode: 'none' }, { type: 'slider', filterMode: 'none', height: 16, bottom: 4 }],
    series,
  };
}
