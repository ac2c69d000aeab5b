// One plot of the report, drawn by uPlot: its series from a table's columns, axis labels with
// units, a legend with hover read-outs (uPlot's own), marked points (an optimum) and shaded x
// ranges (a feasible region) drawn in uPlot's draw hook, and the 3D view's current time as a line
// over the plot (an element moved, not a redraw: the slider stays quick on long runs).
import uPlot from 'uplot';
import { column } from './tables.js';

export const kPalette = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf',
  '#bcbd22', '#7f7f7f'];

// Tick labels that stay distinct at any scale: plain up to 6 significant digits between 1e-3 and
// 1e5, in exponent form beyond (uPlot's own would print 0 for every tick of a 1e-5 m error).
function tickLabels(u, splits) {
  return splits.map((v) => {
    if (v === 0) return '0';
    const magnitude = Math.abs(v);
    return magnitude >= 1e-3 && magnitude < 1e5 ? String(Number(v.toPrecision(6))) : v.toExponential(1);
  });
}

function axisLabel(axis) {
  return axis.unit ? `${axis.label} (${axis.unit})` : axis.label;
}

// A value's position on the canvas, in canvas pixels.
function valueAt(u, value, scaleKey) {
  return u.valToPos(value, scaleKey, true);
}

export class PlotView {
  constructor(container, spec, table) {
    this.spec = spec;
    this.time = null;
    const figure = document.createElement('figure');
    figure.className = 'plot';
    figure.dataset.plot = spec.id;
    container.append(figure);

    const xs = spec.x.values ?? column(table, spec.x.column);
    // spec.mask names a column whose zero rows are gaps in every series (a sweep's infeasible samples).
    const kept = spec.mask ? column(table, spec.mask).map((m) => m !== 0) : null;
    const masked = (values) => (kept ? values.map((v, r) => (kept[r] ? v : null)) : values);
    const data = [xs, ...spec.series.map((s) => (s.values ? s.values : masked(column(table, s.column))))];
    const series = [{ label: axisLabel(spec.x), value: (u, v) => (v === null || v === undefined ? '--' : v.toPrecision(6)) }];
    spec.series.forEach((s, k) => series.push({
      label: s.label,
      stroke: s.color ?? kPalette[k % kPalette.length],
      width: 1.5,
      dash: s.dashed ? [6, 4] : undefined,
      scale: s.right ? 'y2' : 'y',
      points: { show: xs.length < 60 },
      value: (u, v) => (v === null || v === undefined ? '--' : v.toPrecision(4)),
    }));
    const axes = [{ label: axisLabel(spec.x), values: tickLabels },
      { label: axisLabel(spec.y), scale: 'y', size: 70, values: tickLabels }];
    if (spec.y2) axes.push({ label: axisLabel(spec.y2), scale: 'y2', side: 1, grid: { show: false }, size: 70, values: tickLabels });
    const width = Math.max(320, Math.min(container.clientWidth || 640, 640));
    this.plot = new uPlot({
      title: spec.title,
      width,
      height: 260,
      scales: { x: { time: false } },
      series,
      axes,
      cursor: spec.time ? { sync: { key: 'time' } } : {},
      legend: { live: true },
      hooks: { draw: [(u) => this.drawOverlays(u)], setScale: [() => this.placeMarker()] },
    }, data, figure);
    if (spec.time) {
      this.marker = document.createElement('div');
      this.marker.className = 'time-marker';
      this.plot.over.append(this.marker);
    }
  }

  /// The 3D view's time, marked on plots against time.
  markTime(time) {
    if (!this.spec.time) return;
    this.time = time;
    this.placeMarker();
    this.plot.root.dataset.markedTime = String(time);
  }

  placeMarker() {
    if (!this.marker || this.time === null) return;
    const x = this.plot.valToPos(this.time, 'x');
    this.marker.style.display = x >= 0 && x <= this.plot.over.clientWidth ? 'block' : 'none';
    this.marker.style.left = `${x}px`;
  }

  drawOverlays(u) {
    const { ctx } = u;
    const { top, height } = u.bbox;
    ctx.save();
    for (const band of this.spec.bands ?? []) {
      const x0 = valueAt(u, band.from, 'x');
      const x1 = valueAt(u, band.to, 'x');
      ctx.fillStyle = band.color ?? 'rgba(44, 160, 44, 0.12)';
      ctx.fillRect(Math.min(x0, x1), top, Math.abs(x1 - x0), height);
    }
    (this.spec.marks ?? []).forEach((mark, k) => {
      // A marked x (a vertical line, labelled at the top) or a marked point (labelled beside it).
      const x = valueAt(u, mark.x, 'x');
      ctx.strokeStyle = mark.color ?? '#000';
      ctx.fillStyle = mark.color ?? '#000';
      ctx.font = `${12 * devicePixelRatio}px sans-serif`;
      if (!mark.point) {
        ctx.setLineDash([4, 3]);
        ctx.lineWidth = 1.5;
        ctx.beginPath();
        ctx.moveTo(x, top);
        ctx.lineTo(x, top + height);
        ctx.stroke();
        ctx.setLineDash([]);
      }
      if (mark.y !== undefined) {
        const y = valueAt(u, mark.y, 'y');
        ctx.beginPath();
        ctx.arc(x, y, 5 * devicePixelRatio, 0, 2 * Math.PI);
        ctx.fill();
        if (mark.point) ctx.fillText(mark.label, x + 8 * devicePixelRatio, y + 4 * devicePixelRatio);
      }
      if (!mark.point) ctx.fillText(mark.label, x + 4 * devicePixelRatio, top + 14 * (k + 1) * devicePixelRatio);
    });
    ctx.restore();
  }
}
