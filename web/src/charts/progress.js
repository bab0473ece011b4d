// Solver progress: the objective and the constraint violation (infeasibility, log scale) per iteration.
import { CHIEF_COLOUR, DEPUTY_COLOUR } from '../lib/palette.js';
import { baseOption } from './echarts.js';

/// points: [{iteration, objective, infeasibility}]; xName: "Ipopt iteration" | "mesh iteration"; objectiveName
export function progressOption({ points, xName = 'iteration', objectiveName = 'objective' }) {
  const inf = points.filter((p) => Number.isFinite(p.infeasibility) && p.infeasibility > 0);
  const option = baseOption();
  return {
    ...option,
    grid: { ...option.grid, right: 72 },
    legend: { top: 4, data: [objectiveName, 'infeasibility'] },
    tooltip: { trigger: 'axis', confine: true },
    xAxis: { type: 'value', name: xName, nameLocation: 'middle', nameGap: 30, minInterval: 1 },
    yAxis: [
      { type: 'value', name: objectiveName, nameLocation: 'middle', nameGap: 56, scale: true, splitLine: { lineStyle: { color: '#eee' } } },
      { type: 'log', name: 'infeasibility [-]', nameLocation: 'middle', nameGap: 52, position: 'right' },
    ],
    series: [
      { id: 'objective', name: objectiveName, type: 'line', data: points.map((p) => [p.iteration, p.objective]),
        showSymbol: points.length < 40, itemStyle: { color: CHIEF_COLOUR }, lineStyle: { color: CHIEF_COLOUR } },
      { id: 'infeasibility', name: 'infeasibility', type: 'line', yAxisIndex: 1, data: inf.map((p) => [p.iteration, p.infeasibility]),
        showSymbol: points.length < 40, itemStyle: { color: DEPUTY_COLOUR }, lineStyle: { color: DEPUTY_COLOUR, type: [6, 3] } },
    ],
  };
}
