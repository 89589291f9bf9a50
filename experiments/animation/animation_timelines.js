// The timelines of experiments::AnimationPage under the frame views, each with a cursor at the
// current time (part of the page's script; see animation_page.js).

let plots = [];  // {canvas, ctx, width, spec, low, high, X (t to u), Y (value to v), background}

function PlotSpecs() {
  const run = runs[state.selected];
  const all = (key, dash) => runs.map((r) => ({ run: r, values: key(r), colour: r.colour, dash }));
  const cables = (prefix, dash) => [0, 1, 2, 3].map((i) => (
    { run, values: run.c[prefix + (i + 1)], colour: kCableColours[i], dash }));
  const run_keys = runs.map((r) => ({ text: r.label, colour: r.colour }));
  const cable_keys = (prefix) => [0, 1, 2, 3].map((i) => ({ text: prefix + (i + 1), colour: kCableColours[i] }));
  return [
    { title: 'position error |(x, y) - (x_d, y_d)| [mm]', lines: all((r) => r.error_mm, []), floor: 0,
      keys: run_keys },
    { title: 'tensions [N] of ' + run.label + ' (dotted: limits)', lines: cables('tau', []),
      limits: [robot.tension_min_n, robot.tension_max_n], floor: 0, keys: cable_keys('tau') },
    { title: 'sliders [m] of ' + run.label + ' (dashed: commands; dotted: travel)',
      lines: cables('ls', []).concat(cables('ls_cmd', [4, 3])), limits: [robot.slider_min_m, robot.slider_max_m],
      keys: cable_keys('ls') },
    { title: 'kappa (solid) and lambda (dashed)',
      lines: all((r) => r.c.kappa, []).concat(all((r) => r.c.lambda, [4, 3])), keys: run_keys },
  ];
}

const kGutter = 52, kPlotHeight = 118, kPlotTop = 18, kPlotBottom = 18;

function NiceStep(span, count) {
  const raw = span / count, power = Math.pow(10, Math.floor(Math.log10(raw)));
  return [1, 2, 5, 10].map((m) => m * power).find((s) => s >= raw) || 10 * power;
}

function BuildTimelines() {
  page.timelines.textContent = '';
  const width = Math.max(480, page.timelines.clientWidth || 900);
  plots = PlotSpecs().map((spec) => {
    const canvas = document.createElement('canvas');
    page.timelines.appendChild(canvas);
    const ctx = CanvasFor(canvas, width, kPlotHeight);
    let low = Infinity, high = -Infinity;
    spec.lines.forEach((line) => line.values.forEach((v) => { low = Math.min(low, v); high = Math.max(high, v); }));
    (spec.limits || []).forEach((v) => { low = Math.min(low, v); high = Math.max(high, v); });
    if (spec.floor !== undefined) low = Math.min(low, spec.floor);
    if (!(high > low)) high = low + 1;
    const pad = 0.06 * (high - low);
    const plot = { canvas, ctx, width, spec, low: spec.floor === low ? low : low - pad, high: high + pad };
    plot.X = (t) => kGutter + (t - t_start) / Math.max(t_end - t_start, 1e-9) * (width - kGutter - 10);
    plot.Y = (v) => kPlotTop + (plot.high - v) / (plot.high - plot.low) * (kPlotHeight - kPlotTop - kPlotBottom);
    DrawPlot(plot);
    plot.background = ctx.getImageData(0, 0, canvas.width, canvas.height);
    const seek = (event) => {
      const box = canvas.getBoundingClientRect();
      const f = (event.clientX - box.left - kGutter) / (width - kGutter - 10);
      Seek(t_start + Math.min(1, Math.max(0, f)) * (t_end - t_start));
    };
    canvas.addEventListener('pointerdown', (event) => {
      canvas.setPointerCapture(event.pointerId);
      Pause();
      seek(event);
    });
    canvas.addEventListener('pointermove', (event) => { if (event.buttons) seek(event); });
    return plot;
  });
}

function DrawPlot(plot) {
  const { ctx, width, spec } = plot;
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, width, kPlotHeight);
  ctx.font = '11px sans-serif';
  ctx.fillStyle = '#222222';
  ctx.textAlign = 'left';
  ctx.textBaseline = 'top';
  ctx.fillText(spec.title, kGutter, 2);
  let key_u = kGutter + ctx.measureText(spec.title).width + 14;
  spec.keys.forEach((key) => {
    ctx.fillStyle = key.colour;
    ctx.fillText(key.text, key_u, 2);
    key_u += ctx.measureText(key.text).width + 10;
  });
  ctx.fillStyle = '#222222';
  ctx.strokeStyle = '#e4e4e4';
  ctx.lineWidth = 1;
  ctx.textAlign = 'right';
  ctx.textBaseline = 'middle';
  const step = NiceStep(plot.high - plot.low, 3);
  for (let v = Math.ceil(plot.low / step) * step; v <= plot.high; v += step) {
    ctx.beginPath(); ctx.moveTo(kGutter, plot.Y(v)); ctx.lineTo(width - 10, plot.Y(v)); ctx.stroke();
    ctx.fillText(+v.toPrecision(6) + '', kGutter - 4, plot.Y(v));
  }
  ctx.textAlign = 'center';
  ctx.textBaseline = 'top';
  const t_step = NiceStep(t_end - t_start || 1, 8);
  for (let t = Math.ceil(t_start / t_step) * t_step; t <= t_end + 1e-9; t += t_step) {
    ctx.fillText(+t.toPrecision(6) + ' s', plot.X(t), kPlotHeight - kPlotBottom + 3);
  }
  ctx.setLineDash([2, 3]);
  ctx.strokeStyle = '#777777';
  (spec.limits || []).forEach((v) => {
    ctx.beginPath(); ctx.moveTo(kGutter, plot.Y(v)); ctx.lineTo(width - 10, plot.Y(v)); ctx.stroke();
  });
  spec.lines.forEach((line) => {
    ctx.strokeStyle = line.colour;
    ctx.lineWidth = 1.3;
    ctx.setLineDash(line.dash);
    ctx.beginPath();
    line.values.forEach((v, k) => {
      const u = plot.X(line.run.c.time[k]), w = plot.Y(v);
      if (k === 0) ctx.moveTo(u, w); else ctx.lineTo(u, w);
    });
    ctx.stroke();
  });
  ctx.setLineDash([]);
}

function DrawCursors() {
  plots.forEach((plot) => {
    plot.ctx.putImageData(plot.background, 0, 0);
    plot.ctx.strokeStyle = '#000000';
    plot.ctx.lineWidth = 1;
    plot.ctx.beginPath();
    plot.ctx.moveTo(plot.X(state.t), kPlotTop - 2);
    plot.ctx.lineTo(plot.X(state.t), kPlotHeight - kPlotBottom);
    plot.ctx.stroke();
  });
}
