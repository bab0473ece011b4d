// The one entry point of the bundle: a report page carries its data in #dragfleet-report-data; any other page is the
// dashboard served by dragfleetd.
import './style.css';
import { chartSummary } from './charts/echarts.js';
import { startDashboard } from './dashboard/app.js';
import { startReport } from './report/report.js';

window.dragfleet = window.dragfleet || {};
window.dragfleet.chartSummary = chartSummary;

function boot() {
  const data = document.getElementById('dragfleet-report-data');
  if (data) startReport(JSON.parse(data.textContent));
  else startDashboard();
}

if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', boot);
else boot();
