// The report page: reads the run the coopdyn executable embedded (a JSON block: the summary, the
// tables, the scene), lays out the header, the summary's numbers, the 3D view with its time
// controls and the plots, and keeps the plots' time marker on the view's time.
import 'uplot/dist/uPlot.min.css';
import './report.css';
import { plotsFor } from './plots.js';
import { PlotView } from './plot_view.js';
import { SceneView } from './scene_view.js';
import { TimeControls } from './time_controls.js';

const kAnalysisTitles = {
  simulation: 'Simulation',
  control: 'Closed-loop control',
  load_distribution: 'Load distribution',
  mobile_lift: 'Mobile lift',
  general_contacts: 'General contacts (hybrid motion/force control)',
};

function element(tag, attributes = {}, children = []) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes)) {
    if (key === 'text') node.textContent = value;
    else node.setAttribute(key, value);
  }
  for (const child of children) node.append(child);
  return node;
}

function header(data) {
  const summary = data.summary;
  return element('header', {}, [
    element('h1', { text: `${summary.scenario ?? 'run'}` }),
    element('p', { class: 'subtitle', text: `${kAnalysisTitles[data.analysis]} · coopdyn ${data.coopdyn_version}` +
      (summary.status ? ` · ${summary.status}` : '') }),
  ]);
}

// The summary's scalar entries as a table, each value exactly as the JSON has it; the rest
// (per-robot lists, nested records) as the JSON text below.
function summaryPanel(summary) {
  const rows = [];
  const nested = {};
  for (const [key, value] of Object.entries(summary)) {
    if (value === null || ['number', 'string', 'boolean'].includes(typeof value)) {
      rows.push(element('tr', { 'data-key': key }, [
        element('th', { text: key.replaceAll('_', ' ') }),
        element('td', { class: 'value', text: value === null ? '—' : String(value) }),
      ]));
    } else {
      nested[key] = value;
    }
  }
  const details = element('details', {}, [element('summary', { text: 'the rest of the summary (JSON)' }),
    element('pre', { text: JSON.stringify(nested, null, 2) })]);
  return element('section', { id: 'summary', class: 'panel' }, [
    element('h2', { text: 'Summary' }), element('table', {}, [element('tbody', {}, rows)]), details]);
}

function render(data) {
  const root = document.getElementById('report');
  root.append(header(data));
  const layout = element('div', { class: 'layout' });
  root.append(layout);

  const plots = [];
  const scene = data.scene;
  let controls = null;
  if (scene && (scene.chains.length || scene.bodies.length)) {
    const panel = element('section', { id: 'scene', class: 'panel' }, [element('h2', { text: '3D view' })]);
    layout.append(panel);
    const view = new SceneView(panel, scene);
    if (scene.times.length > 1) {
      controls = new TimeControls(panel, scene.times, (frame, time) => {
        view.setFrame(frame);
        for (const plot of plots) plot.markTime(time);
      });
    }
    window.coopdynReport = { view, controls };
  }
  layout.append(summaryPanel(data.summary));

  const grid = element('section', { id: 'plots' });
  root.append(element('h2', { text: 'Plots' }), grid);
  // A table edited by hand (a column missing) costs its plot, not the page.
  for (const spec of plotsFor(data)) {
    try {
      plots.push(new PlotView(grid, spec, data.tables[spec.table]));
    } catch (error) {
      grid.append(element('figure', { class: 'plot missing', text: `${spec.title}: not drawn (${error.message})` }));
    }
  }
  if (controls) controls.emit();
  document.body.dataset.ready = 'true';
}

render(JSON.parse(document.getElementById('coopdyn-data').textContent));
