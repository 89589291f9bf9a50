// The player of experiments::AnimationPage (see animation_page.h for what it draws, the view
// transform and the probe): the data, the controls, the probe and the start. The page runs
// animation_frame_view.js, animation_timelines.js and this file, in that order, as one strict-mode
// function, so they share its scope; it loads nothing.

const page = {
  error: document.getElementById('error'),
  probe: document.getElementById('probe'),
  play: document.getElementById('play'),
  speed: document.getElementById('speed'),
  scrubber: document.getElementById('scrubber'),
  time: document.getElementById('time'),
  layout: document.getElementById('layout'),
  selected: document.getElementById('selected'),
  views: document.getElementById('views'),
  timelines: document.getElementById('timelines'),
  legend: document.getElementById('legend'),
};

// An error shows on the page and in the probe, so that a test sees it rather than a silent page.
function ShowError(message) {
  page.error.hidden = false;
  page.error.textContent = 'rcdpr animation: ' + message;
  page.probe.textContent = JSON.stringify({ error: message });
}
window.addEventListener('error', (event) => ShowError(event.message));

const data = JSON.parse(document.getElementById('rcdpr-data').textContent);
const robot = data.robot;
const kRunColours = ['#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2', '#7f7f7f',
  '#bcbd22', '#17becf'];
const kCableColours = ['#e6550d', '#3182bd', '#31a354', '#756bb1'];
// Exact colours the probe looks for in the canvas: nothing else is painted in them.
const kPlatformFill = [64, 96, 128];
const CarriageFill = (i) => [20, 30 + i, 60];
const Css = (rgb) => 'rgb(' + rgb.join(',') + ')';

const runs = data.runs.map((run, r) => {
  const c = run.columns;
  const error_mm = c.x.map((x, k) => 1000 * Math.hypot(x - c.x_d[k], c.y[k] - c.y_d[k]));
  return { label: run.label, description: run.description, c, error_mm, colour: kRunColours[r % kRunColours.length] };
});
const t_start = Math.min(...runs.map((run) => run.c.time[0]));
const t_end = Math.max(...runs.map((run) => run.c.time[run.c.time.length - 1]));
const state = { t: t_start, playing: false, speed: 1, layout: 'side', selected: 0, wall_ms: 0, timer: null };

// The last sample at or before t (the first before the log starts).
function SampleAt(run, t) {
  const times = run.c.time;
  let low = 0, high = times.length - 1;
  if (t <= times[0]) return 0;
  while (low < high) {
    const middle = (low + high + 1) >> 1;
    if (times[middle] <= t) low = middle; else high = middle - 1;
  }
  return low;
}

// ---- the legend and the controls ----

function BuildLegend() {
  const bar = document.createElement('canvas');
  const ctx = CanvasFor(bar, 120, 12);
  for (let n = 0; n < 120; ++n) {
    ctx.fillStyle = TensionColour(robot.tension_min_n + n / 119 * (robot.tension_max_n - robot.tension_min_n));
    ctx.fillRect(n, 0, 1, 12);
  }
  const item = (text) => { const span = document.createElement('span'); span.textContent = text; return span; };
  page.legend.append(item('cable tension (colour and width): ' + robot.tension_min_n + ' N'), bar,
    item(robot.tension_max_n + ' N'), item('dashed: desired path, +: desired now'), item('solid: actual trace'),
    item('filled carriage: realised slider, dashed box: its command'));
}

function ShowTime() {
  page.time.textContent = 't = ' + state.t.toFixed(3) + ' s / ' + t_end.toFixed(3) + ' s';
  page.scrubber.value = String(state.t);
}

function Draw(records) {
  DrawViews(records);
  DrawCursors();
  ShowTime();
}

function Seek(t) {
  state.t = Math.min(t_end, Math.max(t_start, t));
  Draw();
}

function Pause() {
  clearTimeout(state.timer);
  state.playing = false;
  page.play.textContent = 'Play';
}

// Playing advances by the wall time between ticks of a 60 Hz timer (timers rather than animation
// frames: a headless browser's virtual time runs timers exactly but gives few frames).
const kTick_ms = 1000 / 60;

function Play() {
  if (state.t >= t_end) state.t = t_start;
  state.playing = true;
  state.wall_ms = performance.now();
  page.play.textContent = 'Pause';
  clearTimeout(state.timer);
  state.timer = setTimeout(Step, kTick_ms);
}

function Step() {
  const now_ms = performance.now();
  state.t += (now_ms - state.wall_ms) / 1000 * state.speed;
  state.wall_ms = now_ms;
  if (state.t >= t_end) {
    state.t = t_end;
    Pause();
  }
  Draw();
  if (state.playing) state.timer = setTimeout(Step, kTick_ms);
}

function Select(r) {
  state.selected = r;
  page.selected.value = String(r);
  BuildTimelines();
  Draw();
}

function SetLayout(layout) {
  state.layout = layout;
  page.layout.value = layout;
  BuildViews();
  Draw();
}

function StepSample(direction) {
  Pause();
  const run = runs[state.selected];
  const k = SampleAt(run, state.t) + direction;
  Seek(run.c.time[Math.min(run.c.time.length - 1, Math.max(0, k))]);
}

// ---- the probe: what the page drew, and what the canvas shows ----

// The centroid and principal axis of the pixels of colour rgb in a layer.
function Moments(layer, pixels, rgb) {
  const image = layer.ctx.getImageData(0, 0, layer.canvas.width, layer.canvas.height);
  const ratio = layer.canvas.width / pixels;
  let n = 0, su = 0, sv = 0, suu = 0, svv = 0, suv = 0;
  for (let p = 0, q = 0; p < image.data.length; p += 4, ++q) {
    if (image.data[p] !== rgb[0] || image.data[p + 1] !== rgb[1] || image.data[p + 2] !== rgb[2] ||
        image.data[p + 3] !== 255) continue;
    const u = (q % image.width + 0.5) / ratio, w = (Math.floor(q / image.width) + 0.5) / ratio;
    ++n; su += u; sv += w; suu += u * u; svv += w * w; suv += u * w;
  }
  if (n === 0) return { pixels: 0 };
  const mu = su / n, mv = sv / n;
  const cuu = suu / n - mu * mu, cvv = svv / n - mv * mv, cuv = suv / n - mu * mv;
  return { pixels: n, centre: [mu, mv], axis: 0.5 * Math.atan2(2 * cuv, cuu - cvv) };
}

function Probe(t) {
  Pause();
  SetLayout('side');
  state.t = Math.min(t_end, Math.max(t_start, t));
  const records = {};
  Draw(records);
  const lines = [JSON.stringify({ time_s: state.t, time_shown: page.time.textContent, runs: runs.length,
    device_pixel_ratio: window.devicePixelRatio || 1 })];
  runs.forEach((run, r) => {
    const drawn = records[r];
    const v = views[r];
    const painted = { platform: Moments(v.base, v.view.pixels, kPlatformFill),
                      carriages: [0, 1, 2, 3].map((i) => Moments(v.top, v.view.pixels, CarriageFill(i))) };
    const line = { run: r, label: run.label, sample: drawn.sample, sample_time_s: run.c.time[drawn.sample],
      painted_platform_pixels: painted.platform.pixels };
    if (painted.platform.pixels) {
      Object.assign(line, { painted_centre_u: painted.platform.centre[0], painted_centre_v: painted.platform.centre[1],
        painted_axis: painted.platform.axis });
    }
    for (let i = 0; i < 4; ++i) {
      const n = i + 1, cable = drawn.cables[i], carriage = painted.carriages[i];
      Object.assign(line, {
        ['drawn_corner' + n + '_u']: drawn.corners[i][0], ['drawn_corner' + n + '_v']: drawn.corners[i][1],
        ['drawn_carriage' + n + '_u']: drawn.carriages[i][0], ['drawn_carriage' + n + '_v']: drawn.carriages[i][1],
        ['drawn_ghost' + n + '_u']: drawn.ghosts[i][0], ['drawn_ghost' + n + '_v']: drawn.ghosts[i][1],
        ['drawn_attachment' + n + '_u']: cable.attachment[0], ['drawn_attachment' + n + '_v']: cable.attachment[1],
        ['drawn_cable' + n + '_width']: cable.width, ['painted_carriage' + n + '_pixels']: carriage.pixels });
      if (carriage.pixels) {
        line['painted_carriage' + n + '_u'] = carriage.centre[0];
        line['painted_carriage' + n + '_v'] = carriage.centre[1];
      }
    }
    lines.push(JSON.stringify(line));
  });
  page.probe.textContent = lines.join('\n');
}

// ---- start ----

document.getElementById('title').textContent = data.title;
runs.forEach((run, r) => {
  const option = document.createElement('option');
  option.value = String(r);
  option.textContent = run.label;
  page.selected.appendChild(option);
});
page.scrubber.min = String(t_start);
page.scrubber.max = String(t_end);
page.scrubber.addEventListener('input', () => { Pause(); Seek(Number(page.scrubber.value)); });
page.play.addEventListener('click', () => (state.playing ? Pause() : Play()));
page.speed.addEventListener('change', () => { state.speed = Number(page.speed.value); });
page.layout.addEventListener('change', () => SetLayout(page.layout.value));
page.selected.addEventListener('change', () => Select(Number(page.selected.value)));
document.addEventListener('keydown', (event) => {
  // (A focused control handles its own keys: space on the Play button clicks it.)
  if (['SELECT', 'INPUT', 'BUTTON'].includes(event.target.tagName)) return;
  if (event.key === ' ') { event.preventDefault(); state.playing ? Pause() : Play(); }
  if (event.key === 'ArrowRight') StepSample(1);
  if (event.key === 'ArrowLeft') StepSample(-1);
});
let resize_timer = null;
window.addEventListener('resize', () => {
  clearTimeout(resize_timer);
  resize_timer = setTimeout(() => { BuildTimelines(); Draw(); }, 150);
});
BuildLegend();
const options = new URLSearchParams(location.hash.slice(1));
state.layout = options.get('layout') === 'overlay' ? 'overlay' : 'side';
page.layout.value = state.layout;
BuildViews();
BuildTimelines();
if (options.has('probe')) {
  Probe(Number(options.get('probe')));
} else {
  Seek(options.has('t') ? Number(options.get('t')) : t_start);
  if (options.has('play')) Play();
}
