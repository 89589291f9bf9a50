// The frame views of experiments::AnimationPage: each run drawn on the robot at one sample (the
// page's script is animation_frame_view.js, animation_timelines.js and animation_page.js in one
// scope; see animation_page.js).

// The view transform of animation_page.h: the frame fills the canvas less a margin, y up.
function ViewTransform(pixels) {
  const margin = data.view.margin_px;
  const scale = (pixels - 2 * margin) / robot.frame_side_m;
  return { pixels, scale, U: (x) => margin + x * scale, V: (y) => pixels - margin - y * scale };
}

function TensionColour(tau) {
  const stops = [[59, 76, 192], [170, 170, 170], [180, 4, 38]];
  const f = Math.min(1, Math.max(0, (tau - robot.tension_min_n) / (robot.tension_max_n - robot.tension_min_n)));
  const [a, b, w] = f < 0.5 ? [stops[0], stops[1], 2 * f] : [stops[1], stops[2], 2 * f - 1];
  return 'rgb(' + a.map((v, i) => Math.round(v + w * (b[i] - v))).join(',') + ')';
}
function TensionWidth(tau) {
  const f = Math.min(1, Math.max(0, (tau - robot.tension_min_n) / (robot.tension_max_n - robot.tension_min_n)));
  return data.view.cable_width_min_px + f * (data.view.cable_width_max_px - data.view.cable_width_min_px);
}

// The anchor of cable i at slider position ls: on its rail, between the ends of the travel.
function Anchor(i, ls) {
  const rail = robot.rails[i];
  const f = (ls - robot.slider_min_m) / (robot.slider_max_m - robot.slider_min_m);
  return [rail.start[0] + f * (rail.end[0] - rail.start[0]), rail.start[1] + f * (rail.end[1] - rail.start[1])];
}

function CanvasFor(element, css_width, css_height) {
  const ratio = window.devicePixelRatio || 1;
  element.width = Math.round(css_width * ratio);
  element.height = Math.round(css_height * ratio);
  element.style.width = css_width + 'px';
  element.style.height = css_height + 'px';
  const ctx = element.getContext('2d');
  ctx.setTransform(ratio, 0, 0, ratio, 0, 0);
  return ctx;
}

function DrawFrame(ctx, view) {
  ctx.fillStyle = '#ffffff';
  ctx.fillRect(0, 0, view.pixels, view.pixels);
  ctx.strokeStyle = '#333333';
  ctx.lineWidth = 1;
  const side_px = robot.frame_side_m * view.scale;
  ctx.strokeRect(view.U(0), view.V(robot.frame_side_m), side_px, side_px);
  ctx.lineCap = 'round';
  robot.rails.forEach((rail, i) => {
    ctx.strokeStyle = '#c8c8c8';
    ctx.lineWidth = 6;
    ctx.beginPath();
    ctx.moveTo(view.U(rail.start[0]), view.V(rail.start[1]));
    ctx.lineTo(view.U(rail.end[0]), view.V(rail.end[1]));
    ctx.stroke();
    // The rail's number, just inside the frame beside the middle of the rail.
    const middle = [(rail.start[0] + rail.end[0]) / 2, (rail.start[1] + rail.end[1]) / 2];
    const centre = robot.frame_side_m / 2;
    const inward = [centre - middle[0], centre - middle[1]];
    const length = Math.hypot(inward[0], inward[1]) || 1;
    ctx.fillStyle = '#888888';
    ctx.font = '11px sans-serif';
    ctx.textAlign = 'center';
    ctx.textBaseline = 'middle';
    ctx.fillText(String(i + 1), view.U(middle[0]) + 14 * inward[0] / length,
                 view.V(middle[1]) - 14 * inward[1] / length);
  });
  ctx.lineCap = 'butt';
}

function DrawPath(ctx, view, xs, ys, last, style, width, dash) {
  ctx.strokeStyle = style;
  ctx.lineWidth = width;
  ctx.setLineDash(dash);
  ctx.beginPath();
  for (let k = 0; k <= last; ++k) {
    if (k === 0) ctx.moveTo(view.U(xs[k]), view.V(ys[k])); else ctx.lineTo(view.U(xs[k]), view.V(ys[k]));
  }
  ctx.stroke();
  ctx.setLineDash([]);
}

// A carriage: a rectangle along its rail, centred on the anchor.
function Carriage(ctx, view, i, at, length, width) {
  const rail = robot.rails[i];
  const angle = -Math.atan2(rail.end[1] - rail.start[1], rail.end[0] - rail.start[0]);
  ctx.save();
  ctx.translate(view.U(at[0]), view.V(at[1]));
  ctx.rotate(angle);
  ctx.beginPath();
  ctx.rect(-length / 2, -width / 2, length, width);
  ctx.restore();
}

// One run at sample k, in two layers: on `base` the cables and the platform, on `top` (a
// transparent canvas above) the paths, which stay visible over the platform, and the carriages.
// `record` (when given) receives what was drawn, in CSS pixels.
function DrawRun(base, top, view, run, k, overlaid, record) {
  const c = run.c;
  const x = c.x[k], y = c.y[k], phi = c.phi[k];
  const cos = Math.cos(phi), sin = Math.sin(phi);
  const Body = (b) => [x + cos * b[0] - sin * b[1], y + sin * b[0] + cos * b[1]];
  const cables = [];
  let ctx = base;
  for (let i = 0; i < 4; ++i) {
    const tau = c['tau' + (i + 1)][k];
    const anchor = Anchor(i, c['ls' + (i + 1)][k]);
    const attachment = Body(robot.rails[i].attachment);
    const width = TensionWidth(tau);
    ctx.strokeStyle = TensionColour(tau);
    ctx.lineWidth = width;
    ctx.beginPath();
    ctx.moveTo(view.U(anchor[0]), view.V(anchor[1]));
    ctx.lineTo(view.U(attachment[0]), view.V(attachment[1]));
    ctx.stroke();
    cables.push({ attachment: [view.U(attachment[0]), view.V(attachment[1])], width });
  }
  const half = [robot.platform_width_m / 2, robot.platform_height_m / 2];
  const corners = [[-1, -1], [1, -1], [1, 1], [-1, 1]].map(([sx, sy]) => {
    const p = Body([sx * half[0], sy * half[1]]);
    return [view.U(p[0]), view.V(p[1])];
  });
  ctx.beginPath();
  corners.forEach(([u, v], n) => (n === 0 ? ctx.moveTo(u, v) : ctx.lineTo(u, v)));
  ctx.closePath();
  ctx.globalAlpha = overlaid ? 0.45 : 1;
  ctx.fillStyle = overlaid ? run.colour : Css(kPlatformFill);
  ctx.fill();
  ctx.globalAlpha = 1;
  ctx.strokeStyle = overlaid ? run.colour : '#1b2b3b';
  ctx.lineWidth = 1;
  ctx.stroke();
  ctx.fillStyle = '#1b2b3b';
  cables.forEach((cable) => {
    ctx.beginPath();
    ctx.arc(cable.attachment[0], cable.attachment[1], 2, 0, 2 * Math.PI);
    ctx.fill();
  });
  ctx = top;
  DrawPath(ctx, view, c.x_d, c.y_d, c.time.length - 1, overlaid ? '#999999' : '#555555', 1.2, [5, 4]);
  DrawPath(ctx, view, c.x, c.y, k, run.colour, 1.6, []);
  // The desired position now: a small cross.
  const ud = view.U(c.x_d[k]), vd = view.V(c.y_d[k]);
  ctx.strokeStyle = '#555555';
  ctx.lineWidth = 1;
  ctx.beginPath();
  ctx.moveTo(ud - 4, vd); ctx.lineTo(ud + 4, vd); ctx.moveTo(ud, vd - 4); ctx.lineTo(ud, vd + 4);
  ctx.stroke();
  const carriages = [], ghosts = [];
  for (let i = 0; i < 4; ++i) {
    const ghost = Anchor(i, c['ls_cmd' + (i + 1)][k]);
    Carriage(ctx, view, i, ghost, 14, 9);
    ctx.strokeStyle = 'rgb(110,130,170)';
    ctx.lineWidth = 1;
    ctx.setLineDash([3, 2]);
    ctx.stroke();
    ctx.setLineDash([]);
    ghosts.push([view.U(ghost[0]), view.V(ghost[1])]);
  }
  for (let i = 0; i < 4; ++i) {
    const anchor = Anchor(i, c['ls' + (i + 1)][k]);
    Carriage(ctx, view, i, anchor, 12, 7);
    ctx.fillStyle = overlaid ? run.colour : Css(CarriageFill(i));
    ctx.fill();
    carriages.push([view.U(anchor[0]), view.V(anchor[1])]);
  }
  if (record) {
    Object.assign(record, { corners, carriages, ghosts, cables });
  }
}

let views = [];  // {base, top (canvases and contexts), view, members (run indices), note}

function BuildViews() {
  page.views.textContent = '';
  views = [];
  const groups = state.layout === 'overlay' ? [runs.map((run, r) => r)] : runs.map((run, r) => [r]);
  const pixels = state.layout === 'overlay' ? data.view.overlay_pixels : data.view.pixels;
  groups.forEach((members) => {
    const figure = document.createElement('figure');
    figure.className = 'view';
    const caption = document.createElement('figcaption');
    members.forEach((r) => {
      const label = document.createElement('span');
      label.className = 'run-label';
      label.style.color = runs[r].colour;
      label.textContent = runs[r].label;
      label.title = runs[r].description;
      label.addEventListener('click', () => Select(r));
      caption.appendChild(label);
    });
    const note = document.createElement('span');
    note.className = 'note';
    caption.appendChild(note);
    const layers = document.createElement('div');
    layers.className = 'layers';
    const base = document.createElement('canvas'), top = document.createElement('canvas');
    layers.append(base, top);
    figure.append(caption, layers);
    page.views.appendChild(figure);
    views.push({ base: { canvas: base, ctx: CanvasFor(base, pixels, pixels) },
                 top: { canvas: top, ctx: CanvasFor(top, pixels, pixels) },
                 view: ViewTransform(pixels), members, note });
  });
}

function DrawViews(records) {
  views.forEach((v) => {
    DrawFrame(v.base.ctx, v.view);
    v.top.ctx.clearRect(0, 0, v.view.pixels, v.view.pixels);
    const overlaid = v.members.length > 1 || state.layout === 'overlay';
    const ended = [];
    v.members.forEach((r) => {
      const run = runs[r];
      const k = SampleAt(run, state.t);
      if (state.t > run.c.time[run.c.time.length - 1]) ended.push(run.label);
      DrawRun(v.base.ctx, v.top.ctx, v.view, run, k, overlaid, records ? (records[r] = { sample: k }) : null);
    });
    v.note.textContent = ended.length ? ' (' + ended.join(', ') + ': log ended)' : '';
  });
}
