// The report of a 3D formation maneuver plan (dragfleet plan3d): the panels of maneuver_panels.js from the CSV
// profiles, the verification and the solver's mesh history; a failed plan shows its status and message.
import { mountChart } from '../charts/echarts.js';
import { progressOption } from '../charts/progress.js';
import { maneuverPanels } from '../panels/maneuver_panels.js';
import { parseCsv } from '../lib/csv.js';
import { el, fmt, notice, panel, table } from '../lib/dom.js';
import { formatUtc, parseUtc } from '../lib/time.js';
import { json } from './report.js';

export function renderManeuverReport(main, files, title) {
  const result = json(files, 'result.json');
  const request = json(files, 'request.json');
  if (!result) {
    main.append(notice('failed', 'No result:', 'result.json is missing or unreadable.'));
    return;
  }
  const epoch = parseUtc(request && request.epoch_utc);
  const ok = result.status === 'optimal' || result.status === 'acceptable';
  const v = result.verification || {};
  const facts = [
    ['status', result.status], ['message', result.message || '-'],
    ['epoch', Number.isFinite(epoch) ? formatUtc(epoch) : 'unknown (no request)'],
    ['t_f', fmt(result.t_f_h, 3, 'h')], ['chief decay delta a_C', fmt(result.delta_a_chief_m, 2, 'm')],
    ['Ipopt iterations', result.ipopt_iterations], ['mesh iterations', result.mesh_iterations],
    ['max defect', fmt(result.max_defect, 10)], ['terminal formation error', fmt(result.terminal_formation_error_m, 4, 'm')],
    ['re-integration error', fmt(v.reintegration_error_m, 3, 'm')],
    ['truth-model formation error', v.truth_model_formation_error_m === null || v.truth_model_formation_error_m === undefined ? 'not run' : fmt(v.truth_model_formation_error_m, 2, 'm')],
    ['planning time', fmt(result.t_plan_s, 1, 's')],
  ];
  main.append(panel('summary', `Maneuver ${result.name || title}`,
    ok ? null : el('div', { class: 'notice notice-failed alarm', role: 'alert', dataset: { message: 'failed' } },
      el('strong', {}, `The planner did not find a plan: ${result.status}.`), el('span', {}, ` ${result.message || ''}`)),
    el('dl', { class: 'facts' }, facts.map(([k, val]) => [el('dt', {}, k), el('dd', {}, String(val))]))));
  const mesh = (result.mesh_history || []).map((m) => ({ iteration: m.mesh_iteration, objective: m.objective_m, infeasibility: m.max_error_estimate }));
  const panels = [];
  if (mesh.length) {
    panels.push(panel('progress', 'Solver progress per mesh iteration', el('p', { class: 'note' }, 'objective (chief decay, m) and the largest collocation error estimate of each mesh.'),
      mountChart('progress', progressOption({ points: mesh, xName: 'mesh iteration', objectiveName: 'objective [m]' }), { height: 280, meta: { points: mesh.length } }),
      table(['mesh', 'intervals', 'points', 'status', 'Ipopt iterations', 'objective [m]', 'error estimate', 'solve [s]'],
        result.mesh_history.map((m) => [m.mesh_iteration, m.intervals, m.collocation_points, m.status, m.ipopt_iterations, fmt(m.objective_m, 4),
          fmt(m.max_error_estimate, 4), fmt(m.solve_s, 2)].map(String)))));
  }
  const yaw = parseCsv(files['yaw_profiles.csv']);
  const rel = parseCsv(files['relative_trajectory.csv']);
  const truth = parseCsv(files['truth_relative_trajectory.csv']);
  if (!ok) {
    // A failed solve is not a plan: its last iterate stays in the CSV files but is not drawn as one.
    main.append(el('div', { class: 'grid' }, panels));
    main.append(notice('failed', 'No plan to plot:', `the planner ended with status ${result.status}${yaw.length
      ? '; the last iterate is in the CSV files of this directory, it is not a feasible plan.' : '.'}`));
    return;
  }
  const t0 = Number.isFinite(epoch) ? epoch : 0;
  const at = (s) => t0 + 1000 * s;
  const point = (r) => ({ t_h: r.t_s / 3600, x_m: r.x_radial_m, y_m: r.y_along_track_m, z_m: r.z_cross_track_m });
  const a0 = rel.length ? rel[0].chief_mean_a_m : NaN;
  panels.push(...maneuverPanels({
    chief: 'chief', deputy: 'deputy',
    yaw: { chief: yaw.map((r) => [at(r.t_s), r.psi_chief_deg]), deputy: yaw.map((r) => [at(r.t_s), r.psi_deputy_deg]) },
    aoa: { chief: yaw.map((r) => [at(r.t_s), r.aoa_chief_deg]), deputy: yaw.map((r) => [at(r.t_s), r.aoa_deputy_deg]) },
    trajectory: rel.map(point), truth: truth.length ? truth.map(point) : null,
    decay: rel.filter((r) => Number.isFinite(r.chief_mean_a_m)).map((r) => [at(r.t_s), r.chief_mean_a_m - a0]),
    missing: { trajectory: 'relative_trajectory.csv is missing.', aoa: 'yaw_profiles.csv is missing.', decay: 'relative_trajectory.csv has no chief_mean_a_m.', yaw: 'yaw_profiles.csv is missing.' },
  }));
  main.append(el('div', { class: 'grid' }, panels));
}
