// Age of the latest OD per satellite against the fleet's limit (od_max_age_s): a cycle refuses stale OD.
import { STATUS_COLOURS } from '../lib/palette.js';
import { formatDuration, formatUtc } from '../lib/time.js';
import { baseOption, escapeHtml } from './echarts.js';

/// rows: [{satellite, age_s, status, latest_epoch_ms}] (with OD only), limit_s
export function freshnessOption({ rows, limitS }) {
  const hours = (s) => s / 3600;
  const colour = { fresh: STATUS_COLOURS.good, stale: STATUS_COLOURS.bad, disabled: STATUS_COLOURS.neutral };
  const option = baseOption();
  return {
    ...option,
    grid: { ...option.grid, left: 110, top: 24, bottom: 48, right: 90 },
    tooltip: {
      trigger: 'item', confine: true,
      formatter: (p) => `<b>${escapeHtml(p.name)}</b><br>latest OD ${formatUtc(p.data.epoch)}<br>age ${formatDuration(
        p.data.age_s)} (${p.data.status})`,
    },
    xAxis: { type: 'value', name: 'age of the latest OD [h]', nameLocation: 'middle', nameGap: 30, min: 0,
      max: (v) => Math.max(v.max, hours(limitS)) * 1.1 },
    yAxis: { type: 'category', data: rows.map((r) => r.satellite), inverse: true },
    series: [{
      id: 'od-age', name: 'OD age', type: 'bar', barMaxWidth: 22,
      data: rows.map((r) => ({ value: hours(r.age_s), name: r.satellite, epoch: r.latest_epoch_ms, age_s: r.age_s,
        status: r.status, itemStyle: { color: colour[r.status] || STATUS_COLOURS.neutral } })),
      label: { show: true, position: 'right', formatter: (p) => `${p.data.status} (${formatDuration(p.data.age_s)})` },
      markLine: { symbol: 'none', silent: true, data: [{ xAxis: hours(limitS), name: 'limit' }],
        label: { formatter: `limit ${formatDuration(limitS)}`, position: 'start' }, lineStyle: { color: STATUS_COLOURS.bad, type: 'dashed' } },
    }],
  };
}
