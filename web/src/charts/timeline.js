// The commanded-mode timeline: one row per satellite, a bar per command window (high-drag windows, pitch or yaw
// schedules), low drag (the safe mode) elsewhere. Operations overlaid on each row (issue 24): the satellite's
// ground-station contacts as a thin strip under its bar, the contact its newest commands go up at (a triangle at
// the instant they take effect), and drag-mode blackouts as grey boxes over the row.
import { MODE_COLOURS, OPS_COLOURS } from '../lib/palette.js';
import { formatDuration, formatUtc } from '../lib/time.js';
import { baseOption, echarts, escapeHtml, timeAxis } from './echarts.js';

const MODE_NAMES = { high_drag: 'high drag', pitch: 'pitch schedule', yaw: 'yaw schedule' };

/// A bar of a row: `fraction` of the row's height, centred `offset` row heights below the row's centre.
function barRenderer(fraction, offset = 0) {
  return (params, api) => {
    const row = api.value(0);
    const start = api.coord([api.value(1), row]);
    const end = api.coord([api.value(2), row]);
    const rowHeight = api.size([0, 1])[1];
    const height = rowHeight * fraction;
    const shape = echarts.graphic.clipRectByRect(
      { x: start[0], y: start[1] + offset * rowHeight - height / 2, width: Math.max(end[0] - start[0], 1.5), height },
      { x: params.coordSys.x, y: params.coordSys.y, width: params.coordSys.width, height: params.coordSys.height });
    return shape && { type: 'rect', transition: [], shape, style: api.style() };
  };
}

const renderItem = barRenderer(0.62);

/// The overlay series: contacts [{satellite, station, start, end, max_elevation_deg}], uplinks [{satellite,
/// station, effective, rise, set}], blackouts [{satellite, start, end, reason}] (times in ms).
function operationsSeries(rowOf, { contacts, uplinks, blackouts }) {
  const series = [];
  const rowsOf = (items) => items.filter((c) => rowOf.has(c.satellite));
  if (contacts.length) {
    series.push({ id: 'contacts', name: 'ground-station contact', type: 'custom', renderItem: barRenderer(0.14, 0.4),
      encode: { x: [1, 2], y: 0 }, clip: true, itemStyle: { color: OPS_COLOURS.contact },
      data: rowsOf(contacts).map((c) => ({ value: [rowOf.get(c.satellite), c.start, c.end], contact: c })) });
  }
  if (blackouts.length) {
    series.push({ id: 'blackouts', name: 'blackout (drag mode fixed)', type: 'custom', renderItem: barRenderer(0.9),
      encode: { x: [1, 2], y: 0 }, clip: true, itemStyle: { color: OPS_COLOURS.blackout },
      data: rowsOf(blackouts).map((b) => ({ value: [rowOf.get(b.satellite), b.start, b.end], blackout: b })) });
  }
  if (uplinks.length) {
    series.push({ id: 'uplinks', name: 'uplink (commands in force from)', type: 'scatter', symbol: 'triangle',
      symbolSize: 11, itemStyle: { color: OPS_COLOURS.uplink }, z: 5,
      data: rowsOf(uplinks).map((u) => ({ value: [u.effective, rowOf.get(u.satellite)], uplink: u })) });
  }
  return series;
}

function tooltipText(p) {
  const d = p.data;
  if (d.contact) {
    const c = d.contact;
    return `<b>${escapeHtml(c.satellite)}</b> - contact with ${escapeHtml(c.station)}<br>${formatUtc(c.start)}<br>to ${
      formatUtc(c.end)} (${formatDuration((c.end - c.start) / 1000)})${Number.isFinite(c.max_elevation_deg)
      ? `<br>highest elevation ${c.max_elevation_deg.toFixed(1)} deg` : ''}`;
  }
  if (d.uplink) {
    const u = d.uplink;
    return `<b>${escapeHtml(u.satellite)}</b> - commands uplinked at ${escapeHtml(u.station)}<br>pass ${formatUtc(u.rise)} to ${
      formatUtc(u.set)}<br>in force from ${formatUtc(u.effective)}<br>(before: the commands already on board)`;
  }
  if (d.blackout) {
    const b = d.blackout;
    return `<b>${escapeHtml(b.satellite)}</b> - blackout${b.reason ? ` (${escapeHtml(b.reason)})` : ''}<br>${formatUtc(b.start)}<br>to ${
      formatUtc(b.end)}: no high drag`;
  }
  const w = d.window;
  const ack = w.acknowledged === undefined ? '' : w.acknowledged ? '<br>acknowledged (uploaded)' : '<br>not acknowledged yet';
  const duty = Number.isFinite(w.duty) && w.duty < 1 ? `<br>duty cycle ${(100 * w.duty).toFixed(0)} %` : '';
  const plan = w.plan_version !== undefined ? `<br>plan version ${w.plan_version}` : '';
  return `<b>${escapeHtml(w.satellite)}</b> - ${escapeHtml(MODE_NAMES[w.kind] || w.kind)}<br>${formatUtc(w.start)}<br>to ${
    formatUtc(w.end)} (${formatDuration((w.end - w.start) / 1000)})${duty}${plan}${ack}`;
}

/// rows: satellite names; windows: [{satellite, start, end (ms), kind, plan_version, acknowledged, duty}]; the
/// operations overlays (operationsSeries) are optional.
export function timelineOption({ rows, windows, from, to, now, contacts = [], uplinks = [], blackouts = [] }) {
  const rowOf = new Map(rows.map((r, k) => [r, k]));
  const data = windows.filter((w) => rowOf.has(w.satellite)).map((w, k) => ({
    value: [rowOf.get(w.satellite), w.start, w.end, k],
    window: w,
    itemStyle: { color: MODE_COLOURS[w.kind] || '#555', opacity: w.acknowledged === false ? 0.55 : 1,
      borderColor: w.acknowledged === false ? '#333' : undefined, borderType: 'dashed', borderWidth: w.acknowledged === false ? 1 : 0 },
  }));
  const kinds = [...new Set(windows.map((w) => w.kind))];
  const ops = operationsSeries(rowOf, { contacts, uplinks, blackouts });
  const option = baseOption();
  return {
    ...option,
    grid: { ...option.grid, left: 110, top: 36, bottom: 78 },
    legend: { top: 4, data: [...kinds.map((k) => ({ name: MODE_NAMES[k] || k, itemStyle: { color: MODE_COLOURS[k] } })),
      ...ops.map((o) => o.name)] },
    tooltip: { trigger: 'item', confine: true, formatter: tooltipText },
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
      ...ops,
    ],
  };
}
