// Apache ECharts, only the parts the views use (tree-shaken), and the one place charts are mounted: every chart is
// registered in window.dragfleet.charts under its id, its element carries data-chart=<id> plus the number of series
// and of data points it was given (data-series, data-points), and it follows its container's size.
import * as echarts from 'echarts/core';
import { BarChart, CustomChart, LineChart, ScatterChart } from 'echarts/charts';
import {
  AriaComponent, DataZoomComponent, GridComponent, LegendComponent, MarkLineComponent, PolarComponent,
  TitleComponent, TooltipComponent, VisualMapComponent,
} from 'echarts/components';
import { CanvasRenderer } from 'echarts/renderers';

import { OKABE_ITO } from '../lib/palette.js';
import { axisTimeLabel, formatUtc } from '../lib/time.js';

echarts.use([BarChart, CustomChart, LineChart, ScatterChart, AriaComponent, DataZoomComponent, GridComponent,
  LegendComponent, MarkLineComponent, PolarComponent, TitleComponent, TooltipComponent, VisualMapComponent,
  CanvasRenderer]);

function registry() {
  window.dragfleet = window.dragfleet || {};
  window.dragfleet.charts = window.dragfleet.charts || {};
  return window.dragfleet.charts;
}

/// Options every chart shares: UTC, no animation (charts appear at once and identically), readable text, the
/// palette, ARIA descriptions generated from the data.
export function baseOption() {
  return {
    useUTC: true,
    animation: false,
    color: OKABE_ITO,
    textStyle: { fontFamily: 'system-ui, -apple-system, "Segoe UI", Roboto, sans-serif', fontSize: 13 },
    aria: { enabled: true },
    grid: { left: 72, right: 24, top: 44, bottom: 64, containLabel: false },
    tooltip: { trigger: 'item', confine: true },
  };
}

export function timeAxis(name = 'time (UTC)', extra = {}) {
  return {
    type: 'time',
    name,
    nameLocation: 'middle',
    nameGap: 40,
    axisLabel: { formatter: (v) => axisTimeLabel(v), hideOverlap: true },
    splitLine: { show: true, lineStyle: { color: '#eee' } },
    ...extra,
  };
}

export function valueAxis(name, extra = {}) {
  return {
    type: 'value',
    name,
    nameLocation: 'middle',
    nameGap: 52,
    scale: true,
    splitLine: { lineStyle: { color: '#eee' } },
    ...extra,
  };
}

/// Tooltip body for a point of a time series: series name (the satellite), UTC time, value with unit.
export function timeTooltip(label, unit, digits = 3) {
  return (p) => {
    const [t, v] = p.value;
    const value = Number.isFinite(v) ? v.toFixed(digits) : '-';
    return `<b>${escapeHtml(p.seriesName)}</b>${p.seriesId && p.seriesId.includes('/') ? ` (${escapeHtml(
      p.seriesId.split('/')[1])})` : ''}<br>${formatUtc(t)}<br>${label} = ${value} ${unit}`;
  };
}

export function escapeHtml(s) {
  return String(s).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c]);
}

function countPoints(option) {
  let points = 0;
  const series = [].concat(option.series || []);
  for (const s of series) points += Array.isArray(s.data) ? s.data.filter((d) => d !== null && !(Array.isArray(d) && d[1] === null)).length : 0;
  return { series: series.length, points };
}

/// Mounts a chart into a new element (returned). `meta` is kept next to the chart for tests and tooltips.
export function mountChart(id, option, { height = 340, meta = {}, label = '' } = {}) {
  const node = document.createElement('div');
  node.className = 'chart';
  node.style.height = `${height}px`;
  node.dataset.chart = id;
  if (label) node.setAttribute('aria-label', label);
  node.setAttribute('role', 'img');
  const { series, points } = countPoints(option);
  node.dataset.series = String(series);
  node.dataset.points = String(points);
  const charts = registry();
  if (charts[id]) {
    try {
      charts[id].instance.dispose();
    } catch (e) { /* the old element is gone */ }
  }
  // The element must be in the document with its size before ECharts measures it: initialise on the next frame if
  // the caller has not attached it yet.
  const entry = { id, node, meta, instance: null, option };
  charts[id] = entry;
  const init = () => {
    if (entry.instance || !node.isConnected) return false;
    entry.instance = echarts.init(node, null, { renderer: 'canvas' });
    entry.instance.setOption(option, { notMerge: true });
    if (typeof ResizeObserver !== 'undefined') {
      const ro = new ResizeObserver(() => entry.instance && !entry.instance.isDisposed() && entry.instance.resize());
      ro.observe(node);
    }
    node.dataset.rendered = 'true';
    return true;
  };
  entry.init = init;
  queueMicrotask(() => {
    if (!init()) requestAnimationFrame(() => init());
  });
  return node;
}

/// Initialises every chart attached since (views call this after putting their panels into the document).
export function initPending() {
  for (const entry of Object.values(registry())) if (!entry.instance && entry.node.isConnected) entry.init();
}

/// Drops the charts whose elements have left the document.
export function disposeDetached() {
  const charts = registry();
  for (const [id, entry] of Object.entries(charts)) {
    if (!entry.node.isConnected) {
      if (entry.instance && !entry.instance.isDisposed()) entry.instance.dispose();
      delete charts[id];
    }
  }
}

/// What a chart holds, read back from ECharts itself (tests use it: the chart must carry the data, not only the
/// view's variables).
export function chartSummary(id) {
  const entry = registry()[id];
  if (!entry || !entry.instance) return null;
  const opt = entry.instance.getOption();
  return {
    id,
    meta: entry.meta,
    series: (opt.series || []).map((s) => ({
      id: s.id,
      name: s.name,
      type: s.type,
      points: (s.data || []).filter((d) => d !== null && d !== undefined && !(Array.isArray(d) && d[1] === null) &&
        !(d && Array.isArray(d.value) && d.value[1] === null)).length,
      data: s.data,
      markLines: s.markLine && s.markLine.data ? s.markLine.data.length : 0,
    })),
  };
}

export { echarts };
