// The monitor: wires the runs list, the graph, the 3-D view, the timeline and the replay to the
// service's API and event streams.
import { ApiError, call, get_json, get_text, take_token, watch } from './api.js';
import { GraphView } from './graph.js';
import { Replay } from './replay.js';
import { RunsList, control, is_active, submit } from './runs.js';
import { SceneView, parse_flown } from './scene.js';
import { Timeline } from './timeline.js';

const $ = (id) => document.getElementById(id);
const status = (text) => { $('status').textContent = text; };

const monitor = {
  graph: new GraphView($('graph')),
  scene: null,
  timeline: new Timeline($('timeline'), $('filter-sequence'), $('filter-kind'), $('variables'),
    $('diagnostics')),
  run: null,       // the selected run's JSON
  events: [],      // its trace events so far
  seen: new Set(), // their line numbers
  flown: [],
  watcher: null,
  applied: 0,
};
window.monitor = monitor;  // for a look from the console (and the page's tests)

try {
  monitor.scene = new SceneView($('scene-canvas'), $('scene-info'));
} catch (e) {
  $('scene-info').textContent = `no WebGL: ${e.message}`;
}

function apply(e, live = true) {
  monitor.graph.apply(e);
  if (monitor.scene) monitor.scene.apply(e);
  monitor.timeline.apply(e, live);
  monitor.applied += 1;
}

function reset_views() {
  monitor.graph.reset();
  if (monitor.scene) monitor.scene.reset_run();
  monitor.timeline.reset();
}

/// The vehicle at mission time t from the flown path (replay), or along the current leg's
/// planned path where the run left no flown path.
function vehicle_at(t, seeking) {
  if (seeking) monitor.timeline.render();
  if (!monitor.scene) return;
  const s = monitor.scene;
  if (monitor.flown.length === 0) { s.at_time(t); return; }
  const until = monitor.flown.filter((p) => p.t <= t);
  if (seeking || until.length < s.path_points.length) s.clear_flown();
  s.move_along(until.slice(s.path_points.length));
}

const replay = new Replay($('replay'), $('scrubber'), $('replay-time'), {
  reset: reset_views,
  apply,
  at: vehicle_at,
  done: () => status('replay done'),
});

function on_line(seq, line) {
  if (monitor.seen.has(seq)) return;
  let e;
  try { e = JSON.parse(line); } catch (_) { return; }
  e.seq = seq;
  monitor.seen.add(seq);
  monitor.events.push(e);
  if (!replay.playing()) apply(e, true);
}

async function finished(id) {
  if (!monitor.run || monitor.run.id !== id) return;
  // Events of kinds the stream was not listening for: the trace has every line.
  try {
    const lines = (await get_text(`/api/v1/runs/${id}/trace`)).split('\n');
    lines.forEach((line, i) => { if (line) on_line(i + 1, line); });
    monitor.events.sort((a, b) => a.seq - b.seq);
  } catch (_) { /* no trace */ }
  if (monitor.run.map) {
    try {
      monitor.flown = parse_flown(await get_text(`/api/v1/runs/${id}/flown.csv`));
      if (monitor.scene) monitor.scene.show_flown(monitor.flown);
    } catch (_) { monitor.flown = []; }
  }
  replay.load(monitor.events);
  await show_run_state(id);
}

async function show_run_state(id) {
  const r = await get_json(`/api/v1/runs/${id}`);
  if (!monitor.run || monitor.run.id !== id) return r;
  monitor.run = r;
  $('run-state').textContent = `${r.state}${r.result ? ` · ${r.result}` : ''}`;
  $('run-state').className = `state-${r.state}`;
  const active = is_active(r.state);
  const realtime = r.request && r.request.clock === 'realtime';
  $('abort').disabled = !active;
  $('pause').hidden = !(active && realtime);
  $('resume').hidden = !(active && realtime);
  note_live_clock(r);
  const p = r.live && r.live.progress;
  $('progress').textContent = p ? Object.entries(p).map(([k, v]) =>
    `${k.replace(/_/g, ' ')} ${typeof v === 'number' ? v.toFixed(1) : v}`).join(' · ') : '';
  return r;
}

/// A live run's mission time between its events: the service's estimate (the clock of
/// `live.progress` while a leg is flown, else the last event's time), then the wall clock at the
/// run's real-time factor for a real-time run. The vehicle moves along its leg by it.
const live_clock = { t: null, wall: 0, rate: 0 };
monitor.live_clock = live_clock;

function note_live_clock(r) {
  const live = r.live, s = monitor.scene;
  live_clock.t = null;
  if (!is_active(r.state) || !live || !s) return;
  const p = live.progress;
  const flying = p && p.phase === 'flying' && s.current && typeof p.eta === 'number' &&
    s.current.key === `${p.sequence || ''}|${p.maneuver || ''}|${p.action || ''}`;
  const t = flying ? s.current.t + s.current.duration - p.eta : live.t;
  if (typeof t !== 'number') return;
  const realtime = r.request && r.request.clock === 'realtime';
  Object.assign(live_clock, { t, wall: performance.now(),
    rate: realtime && r.state === 'running' ? Number(r.request.speed) || 1 : 0 });
  if (!replay.playing()) s.at_time(t);
}

// Every half second (drawn less often where a frame takes long: SceneView.draw_soon).
setInterval(() => {
  if (live_clock.t === null || live_clock.rate === 0 || replay.playing() || !monitor.scene) return;
  monitor.scene.at_time(live_clock.t + (live_clock.rate * (performance.now() - live_clock.wall)) / 1000);
}, 500);

async function select(id) {
  if (monitor.watcher) monitor.watcher.close();
  replay.load([]);
  Object.assign(monitor, { events: [], seen: new Set(), flown: [], applied: 0 });
  live_clock.t = null;
  monitor.graph.clear();
  if (monitor.scene) { monitor.scene.reset_run(); monitor.scene.clear_map(); }
  monitor.timeline.reset();
  monitor.run = { id };
  $('run-title').textContent = `run ${id}`;
  const r = await show_run_state(id);
  $('run-title').textContent = `run ${id}: ${r.mission}`;
  try {
    await monitor.graph.show(await get_text(`/api/v1/runs/${id}/graph.dot`));
  } catch (e) {
    $('graph').textContent = `no graph: ${e.message}`;
  }
  if (r.map && monitor.scene) {
    try {
      const v = await call('GET', `/api/v1/maps/${encodeURIComponent(r.map)}/voxels`);
      monitor.scene.show_voxels(await v.arrayBuffer(), v.headers.get('X-Manobra-Depth'));
      monitor.scene.set_ceiling(Number($('ceiling').value) / 100);
    } catch (e) {
      $('scene-info').textContent = `no voxels: ${e.message}`;
    }
  }
  if (monitor.run.id !== id) return;
  monitor.watcher = watch(id, on_line, () => finished(id));
}

const runs = new RunsList($('runs'), (id) => select(id).catch((e) => status(e.message)));

async function refresh() {
  try {
    await runs.refresh();
    if (monitor.run && monitor.run.id && is_active(monitor.run.state)) await show_run_state(monitor.run.id);
    status('');
  } catch (e) {
    status(e instanceof ApiError && e.status === 401
      ? 'no token: open the URL manobra serve printed (…/#token=…)' : e.message);
  }
}

$('submit').onsubmit = async (ev) => {
  ev.preventDefault();
  $('submit-result').textContent = '';
  try {
    const id = await submit($('submit'));
    $('submit-result').textContent = `run ${id} submitted`;
    await runs.refresh();
    runs.select(id);
  } catch (e) {
    $('submit-result').textContent = e.message;
    if (e instanceof ApiError && e.body && e.body.diagnostics) {
      monitor.timeline.reset();
      monitor.timeline.show_diagnostics(e.body.diagnostics);
    }
  }
};

for (const what of ['abort', 'pause', 'resume'])
  $(what).onclick = async () => {
    if (!monitor.run || !monitor.run.id) return;
    $('control-result').textContent = await control(monitor.run.id, what);
    await show_run_state(monitor.run.id);
  };

$('ceiling').oninput = () => { if (monitor.scene) monitor.scene.set_ceiling(Number($('ceiling').value) / 100); };
$('follow').onchange = () => { if (monitor.scene) monitor.scene.follow = $('follow').checked; };

async function start() {
  if (!take_token()) status('no token: open the URL manobra serve printed (…/#token=…)');
  try {
    const maps = await get_json('/api/v1/maps');
    for (const m of maps.maps) $('submit').elements.map.add(new Option(m.name, m.name));
  } catch (_) { /* shown by refresh */ }
  await refresh();
  setInterval(refresh, 2000);
  const want = /run=(\d+)/.exec(location.search);
  if (want) runs.select(Number(want[1]));
}

start();
