// Which plots a run gets, by kind, from its tables' column names (docs/report.md lists them):
// each a spec { id, title, table, x, y, y2?, series: [{ column | values, label, dashed?, right? }],
// time?, marks?, bands? } that PlotView draws.
import { column, hasColumn, unitOf } from './tables.js';
import { kPalette } from './plot_view.js';

const kTime = { column: 'time_s', label: 'time', unit: 's' };

function timePlot(id, title, table, series, y, extra = {}) {
  return { id, title, table, time: true, x: kTime, series, y, ...extra };
}

// The robots a table names: the prefixes of its "<robot>.j<k>." columns, in order.
function robotsOf(table) {
  const robots = [];
  for (const name of table.columns) {
    const match = /^(.+)\.j\d+\./.exec(name);
    if (match && !robots.includes(match[1])) robots.push(match[1]);
  }
  return robots;
}

function matching(table, pattern) {
  return table.columns.filter((name) => pattern.test(name));
}

function escaped(text) {
  return text.replace(/[.*+?^${}()|[\]\\]/g, '\\$&');
}

function jointLabel(name) {
  const match = /\.j(\d+)\./.exec(name);
  return match ? `joint ${Number(match[1])}` : name;  // counted from 0, as the CSV columns and every message
}

function torquePlots(tables, file, tauPattern) {
  const table = tables[file];
  if (!table) return [];
  return robotsOf(table).map((robot) => {
    const columns = matching(table, new RegExp(`^${escaped(robot)}\\.j\\d+\\.${tauPattern}$`));
    const units = [...new Set(columns.map(unitOf))].filter((u) => u);
    return timePlot(`torques-${robot}`, `Joint torques: ${robot}`, file,
      columns.map((c) => ({ column: c, label: jointLabel(c) })), { label: 'τ', unit: units.join(' or ') || 'N·m' });
  });
}

function energyPlot(tables, file, frictionWork) {
  const table = tables[file];
  const kinetic = column(table, 'kinetic_J');
  const potential = column(table, 'potential_J');
  const work = column(table, 'work_J');
  const heat = frictionWork ? column(table, 'friction_work_J') : kinetic.map(() => 0);
  const balance = kinetic.map((k, r) => k + potential[r] + heat[r] - work[r]);
  const series = [
    { column: 'kinetic_J', label: 'kinetic' },
    { column: 'potential_J', label: 'potential' },
    { column: 'work_J', label: 'work of the joint torques' },
  ];
  if (frictionWork) series.push({ column: 'friction_work_J', label: 'heat of sliding' });
  series.push({ values: balance, label: frictionWork ? 'E + heat − work (constant)' : 'E − work (constant)', dashed: true });
  return timePlot('energy', 'Energy balance', file, series, { label: 'energy', unit: 'J' });
}

function cooperativePlots(tables) {
  const plots = torquePlots(tables, 'joints.csv', 'tau_(Nm|N)');
  const wrenches = tables['contact_wrenches.csv'];
  const magnitudes = robotsOfWrenches(wrenches).map((robot) => {
    const [fx, fy, fz] = ['x', 'y', 'z'].map((a) => column(wrenches, `${robot}.f${a}_N`));
    return { values: fx.map((x, r) => Math.hypot(x, fy[r], fz[r])), label: robot };
  });
  plots.push(timePlot('contact-forces', 'Contact force on the object (magnitude)', 'contact_wrenches.csv', magnitudes,
    { label: '|f|', unit: 'N' }));
  const internal = tables['internal_forces.csv'];
  const tensions = matching(internal, /\.tension_N$/);
  if (tensions.length) {
    plots.push(timePlot('internal-forces', 'Internal forces between the grasps', 'internal_forces.csv', [
      ...tensions.map((c) => ({ column: c, label: `${c.replace('.tension_N', '')} tension` })),
      ...matching(internal, /\.twist_Nm$/).map((c) => ({ column: c, label: `${c.replace('.twist_Nm', '')} twist`, right: true, dashed: true })),
    ], { label: 'tension', unit: 'N' }, { y2: { label: 'twist', unit: 'N·m' } }));
  }
  plots.push(timePlot('closure', 'Closure error', 'energy.csv', [
    { column: 'closure_position_m', label: 'position' },
    { column: 'closure_angle_rad', label: 'angle', right: true, dashed: true },
  ], { label: 'position error', unit: 'm' }, { y2: { label: 'angle error', unit: 'rad' } }));
  plots.push(energyPlot(tables, 'energy.csv', false));
  return plots;
}

function robotsOfWrenches(table) {
  return matching(table, /\.fx_N$/).map((c) => c.replace('.fx_N', ''));
}

// A measured quantity against its reference: solid and dashed in one colour per component.
function againstReference(components) {
  const series = [];
  components.forEach(([measured, reference, label], k) => {
    series.push({ column: measured, label, color: kPalette[k % kPalette.length] });
    series.push({ column: reference, label: `${label} reference`, color: kPalette[k % kPalette.length], dashed: true });
  });
  return series;
}

function controlPlots(tables) {
  const object = tables['control_object.csv'];
  const plots = [timePlot('tracking', 'Object tracking error', 'control_object.csv', [
    { column: 'position_error_m', label: 'position' },
    { column: 'orientation_error_rad', label: 'orientation', right: true, dashed: true },
  ], { label: 'position error', unit: 'm' }, { y2: { label: 'orientation error', unit: 'rad' } })];
  plots.push(timePlot('object-path', "The object's centre of mass: reference and true", 'control_object.csv',
    againstReference(['x', 'y', 'z'].map((a) => [`true_p${a}_m`, `reference_p${a}_m`, a])), { label: 'position', unit: 'm' }));
  const robots = matching(object, /\.internal_force_fx_N$/).map((c) => c.replace('.internal_force_fx_N', ''));
  for (const robot of robots) {
    plots.push(timePlot(`internal-${robot}`, `Internal force against its reference: ${robot}`, 'control_object.csv',
      againstReference(['x', 'y', 'z'].map((a) => [`${robot}.internal_force_f${a}_N`,
        `${robot}.internal_force_reference_f${a}_N`, `f${a}`])), { label: 'internal force', unit: 'N' }));
  }
  for (const robot of robots) {
    const squeeze = matching(object, new RegExp(`^${escaped(robot)}\\.squeeze_(?!reference_)`));
    const forces = squeeze.filter((c) => c.endsWith('_N'));
    if (!forces.length) continue;
    plots.push(timePlot(`squeeze-${robot}`, `Squeeze at the centre of mass against its reference: ${robot}`,
      'control_object.csv', againstReference(forces.map((c) => [c, c.replace('.squeeze_', '.squeeze_reference_'),
        c.replace(`${robot}.squeeze_`, '').replace(/_N$/, '')])), { label: 'squeeze force', unit: 'N' }));
  }
  return [...plots, ...cooperativePlots(tables)];
}

const kCriteria = { single: 'one arm alone', min_torque: 'minimum torque', min_power: 'minimum input power', limited: 'within the limits' };

function loadDistributionPlots(tables) {
  const torques = tables['distribution.csv'];
  const plots = [];
  for (const robot of robotsOf(torques)) {
    const joints = [...new Set(matching(torques, new RegExp(`^${escaped(robot)}\\.j\\d+\\.tau_`))
      .map((c) => /\.j(\d+)\./.exec(c)[1]))];
    for (const j of joints) {
      const columns = matching(torques, new RegExp(`^${escaped(robot)}\\.j${j}\\.tau_(.+)_Nm$`));
      plots.push(timePlot(`torque-${robot}-${j}`, `Torque of ${robot} joint ${j}`, 'distribution.csv',
        columns.map((c) => {
          const criterion = /\.tau_(.+)_Nm$/.exec(c)[1];
          return { column: c, label: kCriteria[criterion] ?? criterion };
        }), { label: 'τ', unit: 'N·m' }));
    }
  }
  const power = tables['power.csv'];
  const criterionOf = (c) => kCriteria[c.split('.')[0]] ?? c.split('.')[0];
  plots.push(timePlot('input-power', 'Net input power of the joints', 'power.csv', [
    ...matching(power, /\.net_input_power_W$/).map((c) => ({ column: c, label: criterionOf(c) })),
    { column: 'object_power_W', label: 'delivered to the object', dashed: true, color: '#000' },
  ], { label: 'power', unit: 'W' }));
  plots.push(timePlot('absolute-power', 'Absolute joint power Σ|τ q̇|', 'power.csv',
    matching(power, /\.absolute_joint_power_W$/).map((c) => ({ column: c, label: criterionOf(c) })), { label: 'power', unit: 'W' }));
  return plots;
}

// Contiguous runs of x where every tipping fraction is within ±1: the tipping-feasible region.
function feasibleBands(table, xColumn) {
  const xs = column(table, xColumn);
  const tipping = matching(table, /\.tipping_fraction$/).map((c) => column(table, c));
  const bands = [];
  let from = null;
  xs.forEach((x, r) => {
    const ok = tipping.every((t) => Math.abs(t[r]) <= 1);
    if (ok && from === null) from = x;
    if (!ok && from !== null) {
      bands.push({ from, to: xs[r - 1], label: 'tipping-feasible' });
      from = null;
    }
  });
  if (from !== null) bands.push({ from, to: xs[xs.length - 1], label: 'tipping-feasible' });
  return bands;
}

function limitLines(table) {
  const rows = table.rows;
  return [
    { values: new Array(rows).fill(1), label: 'tipping limit +1', color: '#555', dashed: true },
    { values: new Array(rows).fill(-1), label: 'tipping limit −1', color: '#555', dashed: true },
  ];
}

// Fig. 4: each robot's ground force in its friction cone (F_x, F_y; |F_x| ≤ μ F_y) and, standing,
// in its tipping cone (M/l, F_y; |M| ≤ l F_y), for the static lift and the dynamic one.
function conePlots(summary) {
  const plots = [];
  const dynamic = summary.dynamic_lift;
  summary.robots.forEach((robot, i) => {
    const lifts = [{ label: 'static lift', traction: summary.traction_force_N[i], normal: summary.normal_force_N[i],
      tipping: summary.tipping_fraction[i], color: '#d62728' }];
    if (dynamic && dynamic.on_ground !== false) {  // a dynamic lift past lift-off has no point in a cone
      const traction = dynamic.traction_force_N[i];
      lifts.push({ label: 'dynamic lift', traction, normal: dynamic.normal_force_N?.[i] ?? traction / dynamic.friction_required[i],
        tipping: dynamic.tipping_fraction[i], color: '#1f77b4' });
    }
    const available = summary.friction_available?.[i];
    const mu = available ?? summary.friction_required[i];
    const cone = (slope, reach) => ({ values: [reach / slope, 0, reach / slope] });
    const reach = 1.3 * Math.max(...lifts.map((l) => Math.max(Math.abs(l.traction), l.normal * mu)));
    const points = (x) => lifts.map((l) => ({ x: x(l), y: l.normal, label: l.label, color: l.color, point: true }));
    plots.push({ id: `friction-cone-${robot}`, title: `Friction cone of ${robot} (Fig. 4)`,
      x: { label: 'traction F_x', unit: 'N', values: [-reach, 0, reach] }, y: { label: 'normal force F_y', unit: 'N' },
      series: [{ ...cone(mu, reach), label: `cone edge, μ ${available !== null && available !== undefined ? 'available' : 'required'} ${mu.toFixed(3)}` }],
      marks: points((l) => l.traction) });
    if (summary.tipping_fraction[i] !== null) {
      const moments = lifts.map((l) => Math.abs((l.tipping ?? 0) * l.normal));
      const tipReach = 1.3 * Math.max(...moments, ...lifts.map((l) => l.normal));
      plots.push({ id: `tipping-cone-${robot}`, title: `Tipping cone of ${robot} (Fig. 4)`,
        x: { label: 'ground moment M/l', unit: 'N', values: [-tipReach, 0, tipReach] }, y: { label: 'normal force F_y', unit: 'N' },
        series: [{ ...cone(1, tipReach), label: 'cone edge, |M| = l F_y' }],
        marks: points((l) => (l.tipping ?? 0) * l.normal) });
    }
  });
  return plots;
}

function mobileLiftPlots(tables, summary) {
  const plots = conePlots(summary);
  const robotOf = (c) => c.split('.')[0];
  const sweep = tables['acceleration_sweep.csv'];
  if (sweep) {
    const x = { column: 'a_over_g', label: 'forward acceleration a/g', unit: '' };
    const mask = hasColumn(sweep, 'on_ground') ? 'on_ground' : undefined;  // samples past lift-off are gaps
    plots.push({ id: 'acceleration-friction', title: 'Friction required against acceleration (Fig. 5)', table: 'acceleration_sweep.csv',
      x, mask, y: { label: 'μ required', unit: '' },
      series: matching(sweep, /\.friction_required$/).map((c) => ({ column: c, label: robotOf(c) })) });
    const tipping = matching(sweep, /\.tipping_fraction$/);
    if (tipping.length) {
      plots.push({ id: 'acceleration-tipping', title: 'Tipping fraction against acceleration', table: 'acceleration_sweep.csv',
        x, mask, y: { label: 'tipping fraction M/(l F_y)', unit: '' },
        series: [...tipping.map((c) => ({ column: c, label: robotOf(c) })), ...limitLines(sweep)] });
    }
    if (hasColumn(sweep, 'traction_ratio')) {
      plots.push({ id: 'acceleration-traction', title: 'Traction ratio |F_x,front| / |F_x,rear| against acceleration',
        table: 'acceleration_sweep.csv', x, mask, y: { label: 'traction ratio', unit: '' },
        series: [{ column: 'traction_ratio', label: 'traction ratio' }] });
    }
  }
  const shares = tables['share_sweep.csv'];
  if (shares) {
    const x = { column: 'share', label: "rear robot's traction share", unit: '' };
    const bands = feasibleBands(shares, 'share');
    const marks = [];
    if (typeof summary.best_share === 'number') {
      marks.push({ x: summary.best_share, y: summary.best_friction, label: `optimum ${summary.best_share.toFixed(3)}`, color: '#d62728' });
    }
    if (typeof summary.equal_friction_share === 'number') {
      marks.push({ x: summary.equal_friction_share, label: 'equal friction', color: '#555' });
    }
    plots.push({ id: 'share-friction', title: 'Friction required against the traction share (Fig. 7)', table: 'share_sweep.csv',
      x, y: { label: 'μ required', unit: '' }, bands, marks,
      series: matching(shares, /\.friction_required$/).map((c) => ({ column: c, label: robotOf(c) })) });
    plots.push({ id: 'share-tipping', title: 'Tipping fraction against the traction share (Fig. 8)', table: 'share_sweep.csv',
      x, y: { label: 'tipping fraction M/(l F_y)', unit: '' }, bands, marks: marks.map(({ y, ...m }) => m),
      series: [...matching(shares, /\.tipping_fraction$/).map((c) => ({ column: c, label: robotOf(c) })), ...limitLines(shares)] });
  }
  return plots;
}

function generalContactPlots(tables) {
  const file = 'general_contact.csv';
  const motion = tables[file];
  const plots = [];
  const sliding = matching(motion, /\.normal_force_N$/).map((c) => c.replace('.normal_force_N', ''));
  for (const robot of sliding) {
    plots.push(timePlot(`normal-${robot}`, `Normal force against its reference: ${robot}`, file,
      againstReference([[`${robot}.normal_force_N`, `${robot}.normal_force_reference_N`, 'normal force']]),
      { label: 'normal force', unit: 'N' }));
    plots.push(timePlot(`path-${robot}`, `Tool path on the surface against its reference: ${robot}`, file,
      againstReference(['s1', 's2'].map((s) => [`${robot}.${s}_m`, `${robot}.${s}_reference_m`, s])),
      { label: 'surface coordinate', unit: 'm' }));
    plots.push(timePlot(`friction-${robot}`, `Friction on the workpiece: ${robot}`, file, [
      { column: `${robot}.friction_1_N`, label: 'along s1' }, { column: `${robot}.friction_2_N`, label: 'along s2' }],
    { label: 'friction', unit: 'N' }));
  }
  plots.push(timePlot('workpiece', "The workpiece's centre of mass: reference and true", file,
    againstReference(['x', 'y', 'z'].map((a) => [`true_p${a}_m`, `reference_p${a}_m`, a])), { label: 'position', unit: 'm' }));
  plots.push(timePlot('contact-error', 'Contact constraint error', file, [{ column: 'contact_error_m', label: 'largest error' }],
    { label: 'error', unit: 'm' }));
  plots.push(energyPlot(tables, file, true));
  return [...plots, ...torquePlots(tables, 'general_contact_joints.csv', 'tau')];
}

export function plotsFor(data) {
  const { tables, summary } = data;
  switch (data.analysis) {
    case 'simulation': return cooperativePlots(tables);
    case 'control': return controlPlots(tables);
    case 'load_distribution': return loadDistributionPlots(tables);
    case 'mobile_lift': return mobileLiftPlots(tables, summary);
    case 'general_contacts': return generalContactPlots(tables);
    default: return [];
  }
}
