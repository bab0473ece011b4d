// Colour-blind-safe colours. Satellites: the Okabe-Ito palette (Okabe & Ito 2008, "Color Universal Design"), in an
// order that keeps the low-contrast yellow last; beyond eight satellites the colours repeat with another dash.
// Sequential data (time along a trajectory): viridis (van der Walt & Smith), perceptually uniform and readable with
// every common colour-vision deficiency.
export const OKABE_ITO = ['#E69F00', '#56B4E9', '#009E73', '#D55E00', '#0072B2', '#CC79A7', '#000000', '#F0E442'];

export const VIRIDIS = ['#440154', '#482878', '#3E4989', '#31688E', '#26828E', '#1F9E89', '#35B779', '#6ECE58',
  '#B5DE2B', '#FDE725'];

export const STATUS_COLOURS = { good: '#009E73', warn: '#E69F00', bad: '#D55E00', neutral: '#6b6b6b' };

/// Commanded modes on the timeline.
export const MODE_COLOURS = { high_drag: '#D55E00', pitch: '#0072B2', yaw: '#CC79A7' };

/// Operations on the timeline: ground-station contacts, the uplink of the plan in force, drag-mode blackouts.
export const OPS_COLOURS = { contact: '#0072B2', uplink: '#000000', blackout: 'rgba(60, 60, 60, 0.28)' };

/// The two satellites of a maneuver.
export const CHIEF_COLOUR = '#0072B2';
export const DEPUTY_COLOUR = '#D55E00';

const DASHES = ['solid', [8, 3], [2, 2], [10, 3, 2, 3]];

export function satelliteStyle(index) {
  return {
    colour: OKABE_ITO[index % OKABE_ITO.length],
    dash: DASHES[Math.floor(index / OKABE_ITO.length) % DASHES.length],
  };
}
