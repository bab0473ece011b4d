// The report of an LQR run (Mazal et al., sim/lqr/lqr_simulation_output.hpp): relative state, the pitch schedule of
// both satellites, the relative position.
import { linesPanel } from '../panels/fleet_panels.js';
import { parseCsv } from '../lib/csv.js';
import { el, fmt, notice, panel } from '../lib/dom.js';
import { CHIEF_COLOUR, DEPUTY_COLOUR } from '../lib/palette.js';
import { parseUtc } from '../lib/time.js';
import { json } from './report.js';

export function renderLqrReport(main, files, title) {
  const summary = json(files, 'summary.json');
  const steps = parseCsv(files['steps.csv']).filter((s) => Number.isFinite(parseUtc(s.utc)));
  const flat = summary ? Object.entries(summary).filter(([, v]) => typeof v !== 'object' || v === null) : [];
  main.append(panel('summary', `LQR simulation ${title}`, !summary ? notice('no-data', 'No summary.json in the output.', '') : null,
    el('dl', { class: 'facts' }, flat.map(([k, v]) => [el('dt', {}, k), el('dd', {}, typeof v === 'number' ? fmt(v, 4) : String(v))]))));
  if (!steps.length) {
    main.append(notice('no-data', 'No steps:', 'steps.csv is missing or empty.'));
    return;
  }
  const t = (s) => parseUtc(s.utc);
  const line = (id, name, colour, key, dash) => ({ id, name, colour, dash, data: steps.map((s) => [t(s), s[key]]) });
  main.append(el('div', { class: 'grid' }, [
    linesPanel('delta-theta', 'Relative angle delta theta (Mazal Eq. 11)', { series: [line('dtheta', 'delta theta', CHIEF_COLOUR, 'delta_theta_deg')],
      yName: 'delta theta [deg]', label: 'delta theta', unit: 'deg', digits: 4, emptyText: '' }),
    linesPanel('delta-a', 'Semi-major axis difference delta a (Mazal Eq. 12)', { series: [line('da', 'delta a', CHIEF_COLOUR, 'delta_a_m')],
      yName: 'delta a [m]', label: 'delta a', unit: 'm', digits: 2, emptyText: '' }),
    linesPanel('pitch', 'Pitch schedule beta of both satellites', { series: [line('beta-chaser', 'chaser', CHIEF_COLOUR, 'beta_chaser_deg'),
      line('beta-target', 'target', DEPUTY_COLOUR, 'beta_target_deg', [6, 3])], yName: 'pitch beta [deg]', label: 'beta', unit: 'deg', digits: 2, emptyText: '' }),
    linesPanel('distance', 'Distance between the satellites', { series: [line('distance', 'distance', CHIEF_COLOUR, 'distance_km')],
      yName: 'distance [km]', label: 'distance', unit: 'km', digits: 3, emptyText: '' }),
  ]));
}
