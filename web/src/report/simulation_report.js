// The report of a phasing simulation (dragfleet simulate, sim/simulation_output.hpp): theta vs slots per day, polar,
// the high-drag windows in force, altitude, high-drag fraction, BC estimates, cycles.
import { bcPanel, linesPanel, thetaPanels, timelinePanel } from '../panels/fleet_panels.js';
import { parseCsv } from '../lib/csv.js';
import { el, fmt, notice, panel, table } from '../lib/dom.js';
import { formatUtc, MS_PER_DAY, parseUtc } from '../lib/time.js';
import { json } from './report.js';

function summaryPanel(summary, scenario, cycles) {
  const facts = summary ? [
    ['scenario', summary.scenario], ['satellites', summary.satellites], ['days simulated', summary.days], ['seed', summary.seed],
    ['phased', summary.phased ? `yes, in ${fmt(summary.phasing_time_days, 1, 'd')} (${fmt(summary.phasing_time_over_lower_bound, 2)} x the lower bound)` : 'no'],
    ['lower bound', fmt(summary.lower_bound_days, 1, 'd')],
    ['slot error on the last day (max)', fmt(summary.final_max_slot_error_deg, 3, 'deg')],
    ['worst overshoot past a slot', fmt(summary.max_overshoot_deg, 3, 'deg')],
    ['altitude loss (max / mean)', `${fmt(summary.altitude_loss_km && summary.altitude_loss_km.max, 3)} / ${fmt(summary.altitude_loss_km && summary.altitude_loss_km.mean, 3)} km`],
    ['cycles (total / refused / failed)', summary.cycles ? `${summary.cycles.total} / ${summary.cycles.refused} / ${summary.cycles.failed}` : '-'],
    ['epoch', scenario && scenario.epoch ? formatUtc(parseUtc(scenario.epoch)) : '-'],
  ] : [];
  const bad = cycles.filter((c) => c.status !== 'planned');
  return panel('summary', `Simulation ${summary ? summary.scenario : ''}`,
    scenario && scenario.description ? el('p', {}, scenario.description) : null,
    !summary ? notice('no-data', 'No summary.json in the output.', '') : null,
    bad.length ? el('div', { class: 'notice notice-warning', role: 'alert', dataset: { message: 'refused-cycles' } },
      el('strong', {}, `${bad.length} cycle(s) not planned:`), el('span', {}, ` ${bad.slice(0, 3).map((c) => `day ${c.day} ${c.status}: ${c.message}`).join('; ')}`)) : null,
    el('dl', { class: 'facts' }, facts.map(([k, v]) => [el('dt', {}, k), el('dd', {}, String(v))])));
}

export function renderSimulationReport(main, files) {
  const summary = json(files, 'summary.json');
  const scenario = json(files, 'scenario.json');
  const daily = parseCsv(files['daily.csv']);
  const cycles = parseCsv(files['cycles.csv']);
  const commands = parseCsv(files['commands.csv']);
  const epoch = parseUtc(scenario && scenario.epoch);
  const t = (day) => epoch + day * MS_PER_DAY;
  main.append(summaryPanel(summary, scenario, cycles));
  if (!daily.length || !Number.isFinite(epoch)) {
    main.append(notice('no-data', 'No daily data:', !daily.length ? 'daily.csv is missing or empty.' : 'the scenario has no epoch.'));
    return;
  }
  const names = [...new Set(daily.map((d) => d.satellite))];
  const refByDay = new Map(cycles.map((c) => [c.day, c.reference]));
  const sats = names.map((name, index) => {
    const rows = daily.filter((d) => d.satellite === name);
    const reference = [...refByDay.values()].every((r) => r === name) && refByDay.size > 0;
    return {
      name, index, reference,
      past: rows.map((d) => [t(d.day), d.theta_deg]),
      estimates: [],
      predicted: [],
      slots: rows.filter((d) => Number.isFinite(d.slot_deg) && d.slot_deg >= 0).map((d) => [t(d.day), d.slot_deg]),
    };
  });
  const panels = [...thetaPanels({ satellites: sats, emptyText: 'daily.csv has no theta.',
    note: `Truth theta of each satellite at the end of each simulated day relative to the reference (${[...new Set(refByDay.values())].join(', ') || '?'}; positive ahead); dotted = assigned slot (slot_deg of daily.csv).` })];
  // The windows of a cycle are in force until the next cycle replaces them.
  const cycleDays = [...new Set(cycles.map((c) => c.day))].sort((a, b) => a - b);
  const nextCycle = (day) => {
    const later = cycleDays.find((d) => d > day);
    return later === undefined ? Infinity : t(later);
  };
  const windows = [];
  for (const c of commands) {
    const start = parseUtc(c.start_utc);
    const end = Math.min(parseUtc(c.end_utc), nextCycle(c.day));
    if (end > start) windows.push({ satellite: c.satellite, start, end, kind: 'high_drag', duty: c.duty });
  }
  const lastDay = Math.max(...daily.map((d) => d.day));
  panels.push(timelinePanel({ rows: names, windows, from: epoch, to: t(lastDay + 1), now: NaN,
    emptyText: 'no cycle issued a high-drag window (commands.csv is empty).',
    note: 'High-drag windows as flown: each cycle\'s windows until the next cycle replaced them (commands.csv).' }));
  panels.push(linesPanel('altitude', 'Altitude per satellite', {
    series: names.map((name, index) => ({ id: `${name}/altitude`, name, index, data: daily.filter((d) => d.satellite === name).map((d) => [t(d.day), d.altitude_km]) })),
    yName: 'altitude [km]', label: 'altitude', unit: 'km', digits: 3, emptyText: 'daily.csv has no altitude.' }));
  panels.push(linesPanel('high-drag-fraction', 'High-drag fraction per day', {
    series: names.map((name, index) => ({ id: `${name}/hdf`, name, index, step: 'end', data: daily.filter((d) => d.satellite === name).map((d) => [t(d.day), 100 * d.high_drag_fraction]) })),
    yName: 'time in high drag [%]', label: 'high drag', unit: '%', digits: 1, emptyText: 'daily.csv has no high-drag fraction.' }));
  panels.push(bcPanel({
    series: names.map((name, index) => {
      const rows = daily.filter((d) => d.satellite === name);
      return { name, index, low: rows.filter((d) => Number.isFinite(d.bc_low_estimate_kg_m2)).map((d) => [t(d.day), d.bc_low_estimate_kg_m2]),
        high: rows.filter((d) => Number.isFinite(d.bc_high_estimate_kg_m2)).map((d) => [t(d.day), d.bc_high_estimate_kg_m2]) };
    }),
    emptyText: 'daily.csv has no BC estimates.',
    note: 'The controller\'s BC estimates from the observed decay (the truth BCs differ by design).' }));
  if (cycles.length) {
    panels.push(panel('cycles', 'Cycles', table(['day', 'UTC', 'status', 'reference', 'predicted phasing [d]', 'lower bound [d]', 'CPU [s]', 'message'],
      cycles.map((c) => el('tr', { class: c.status !== 'planned' ? 'row-alert' : '' }, [c.day, formatUtc(t(c.day)), c.status, c.reference,
        fmt(c.predicted_phasing_days, 1), fmt(c.lower_bound_days, 1), fmt(c.cpu_s, 3), c.message].map((v) => el('td', {}, String(v))))),
      { class: 'cycles' })));
  }
  main.append(el('div', { class: 'grid' }, panels));
}
