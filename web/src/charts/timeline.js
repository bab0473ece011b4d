// The commanded-mode timeline: one row per satellite, a bar per command window (high-drag windows, pitch or yaw
// schedules), low drag (the safe mode) elsewhere.
import { MODE_COLOURS } from '../lib/palette.js';
import { formatDuration, formatUtc } from '../lib/time.js';
import { baseOption, echarts, escapeHtml, timeAxis } from './echarts.js';

const MODE_NAMES = { high_drag: 'high drag', pitch: 'pitch schedule', yaw: 'yaw schedule' };

function renderItem(params, api) {
  const row = api.value(0);
  const start = api.coord([api.value(1), row]);
  const end = api.coord([api.value(2), row]);
  const height = api.size([0, 1])[1] * 0.62;
  const shape = echarts.graphic.clipRectByRect(
    { x: start[0], y: start[1] - height / 2, width: Math.max(end[0] - start[0], 1.5), height },
    { x: params.coordSys.x, y: params.coordSys.y, width: params.coordSys.width, height: params.coordSys.height });
  return shape && { type: 'rect', transition: [], shape, style: api.style() };
}

/// rows: satellite names; windows: [{satellite, start, end (ms), kind, plan_version, acknowledged, duty}]
export function timelineOption({ rows, windows, from, to, now }) {
  const rowOf = new Map(rows.map((r, k) => [r, k]));
  const data = windows.filter((w) => rowOf.has(w.satellite)).map((w, k) => ({
    value: [rowOf.get(w.satellite), w.start, w.end, k],
    window: w,
    itemStyle: { color: MODE_COLOURS[w.kind] || '#555', opacity: w.acknowledged === false ? 0.55 : 1,
      borderColor: w.acknowledged === false ? '#333' : undefined, borderType: 'dashed', borderWidth: w.acknowledged === false ? 1 : 0 },
  }));
  const kinds = [...new Set(windows.map((w) => w.kind))];
  const option = baseOption();
  return {
    ...option,
    grid: { ...option.grid, left: 110, top: 36, bottom: 78 },
    legend: { top: 4, data: kinds.map((k) => ({ name: MODE_NAMES[k] || k, itemStyle: { color: MODE_COLOURS[k] } })) },
    tooltip: {
      trigger: 'item', confine: true,
      formatter: (p) => {
        const w = p.data.window;
        const ack = w.acknowledged === undefined ? '' : w.acknowledged ? '<br>acknowledged (uploaded)' : '<br>not acknowledged yet';
        const duty = Number.isFinite(w.duty) && w.duty < 1 ? `<br>duty cycle ${(100 * w.duty).toFixed(0)} %` : '';
        const plan = w.plan_version !== undefined ? `<br>plan version ${w.plan_version}` : '';
        return `<b>${escapeHtml(w.satellite)}</b> - ${escapeHtml(MODE_NAMES[w.kind] || w.kind)}<br>${formatUtc(w.start)}<br>to ${
          formatUtc(w.end)} (${formatDuration((w.end - w.start) / 1000)})${duty}${plan}${ack}`;
      },
    },
    xAxis: timeAxis('time (UTC)', { min: from, max: to, nameGap: 34 }),
    yAxis: { type: 'category', data: rows, inverse: true, name: 'satellite', nameLocation: 'start',
      axisTick: { show: false }, splitLine: { show: true, lineStyle: { color: '#eee' } } },
    dataZoom: [{ type: 'inside', filterMode: 'weakFilter' }, { type: 'slider', filterMode: 'weakFilter', height: 16, bottom: 4 }],
    series: [
      { id: 'windows', name: kinds.length === 1 ? (MODE_NAMES[kinds[0]] || kinds[0]) : 'commands', type: 'custom', renderItem,
        encode: { x: [1, 2], y: 0 }, data, clip: true,
        markLine: Number.isFinite(now) ? { symbol: 'none', silent: true, data: [{ xAxis: now, name: 'now' }],
          label: { formatter: 'now' }, lineStyle: { color: '#000', type: 'solid' } } : undefined },
      ...kinds.slice(1).map((k) => ({ name: MODE_NAMES[k] || k, type: 'custom', renderItem, data: [] })),
    ],
  };
}
