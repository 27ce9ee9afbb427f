// Browser tests of the monitor: a real `manobra serve` on an ephemeral port with the shipped
// missions and maps, the page in headless Chromium driven by playwright-core.
//   node monitor_test.mjs CASE   (CASE: live, scene, path, obstacles, abort, replay)
// Environment: MANOBRA_EXE (the binary), MANOBRA_SOURCE_DIR, OUT_DIR (screenshots).
// Every wait is bounded; the service and the browser are ended whatever happens.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { createRequire } from 'node:module';

const source = process.env.MANOBRA_SOURCE_DIR;
const exe = process.env.MANOBRA_EXE;
const out_dir = process.env.OUT_DIR || path.join(source, 'out', 'web');
const chromium_path = process.env.CHROMIUM || '/usr/bin/chromium';
const which = process.argv[2];

function fail(message) {
  console.error(`FAIL ${which}: ${message}`);
  process.exitCode = 1;
}

const web = path.join(source, 'service', 'web');
if (!fs.existsSync(chromium_path) || !fs.existsSync(path.join(web, 'node_modules', 'playwright-core'))) {
  console.error(`FAIL: ${fs.existsSync(chromium_path) ? '' : `no Chromium at ${chromium_path}; `}` +
    `${fs.existsSync(path.join(web, 'node_modules')) ? '' : 'no service/web/node_modules; '}` +
    'run scripts/install-deps.sh (it installs chromium and runs npm ci in service/web)');
  process.exit(1);
}
const { chromium } = createRequire(path.join(web, 'package.json'))('playwright-core');

// The whole case is bounded: a hang fails it and ends what it started.
const overall = setTimeout(() => { fail('took longer than 150 s'); cleanup().then(() => process.exit(1)); },
  150_000);

const scratch = fs.mkdtempSync(path.join(os.tmpdir(), `manobra_web_${which}_`));
let server = null, browser = null, user_dir = null;

async function cleanup() {
  if (browser) await browser.close().catch(() => {});
  browser = null;
  if (server && server.exitCode === null) {
    server.kill('SIGTERM');
    const killer = setTimeout(() => server.kill('SIGKILL'), 5000);
    await new Promise((r) => server.once('exit', r));
    clearTimeout(killer);
  }
  fs.rmSync(scratch, { recursive: true, force: true });
}

function start_server() {
  return new Promise((resolve, reject) => {
    server = spawn(exe, ['serve', '--listen', '127.0.0.1:0', '--root', path.join(source, 'missions'),
      '--maps', path.join(source, 'maps'), '--store', path.join(scratch, 'runs.db'),
      '--heartbeat', '1'], { stdio: ['ignore', 'pipe', 'inherit'] });
    let text = '';
    const timer = setTimeout(() => reject(new Error(`no URL from manobra serve: ${text}`)), 30_000);
    server.stdout.on('data', (d) => {
      text += d;
      const m = /open (http:\/\/\S+)/.exec(text);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    });
    server.on('exit', (code) => reject(new Error(`manobra serve exited ${code}: ${text}`)));
  });
}

async function api(url, method, route, body) {
  const u = new URL(url);
  const token = /token=([0-9a-f]+)/.exec(u.hash)[1];
  const r = await fetch(`${u.origin}${route}`, {
    method, headers: { Authorization: `Bearer ${token}`, 'Content-Type': 'application/json' },
    body: body ? JSON.stringify(body) : undefined, signal: AbortSignal.timeout(20_000),
  });
  return r.json();
}

async function wait_for(what, fn, seconds) {
  const until = Date.now() + seconds * 1000;
  for (;;) {
    const v = await fn();
    if (v) return v;
    if (Date.now() > until) throw new Error(`timed out after ${seconds} s waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 100));
  }
}

async function open_page(url) {
  user_dir = path.join(scratch, 'chromium');
  browser = await chromium.launchPersistentContext(user_dir, {
    executablePath: chromium_path, headless: true, timeout: 30_000,
    viewport: { width: 1400, height: 860 },
    args: ['--headless', '--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader',
      '--use-angle=swiftshader', '--disable-background-networking', '--disable-component-update',
      '--disable-sync', '--no-first-run'],
  });
  const page = browser.pages()[0] || await browser.newPage();
  page.setDefaultTimeout(30_000);
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('response', (r) => { if (r.status() >= 400) errors.push(`${r.status()} ${r.url()}`); });
  await page.goto(url);
  await page.waitForFunction(() => window.monitor !== undefined);
  return { page, errors };
}

const shot = async (page, name) => {
  fs.mkdirSync(out_dir, { recursive: true });
  await page.screenshot({ path: path.join(out_dir, `${name}.png`) });
};

async function submit_from_page(page, fields) {
  const f = page.locator('#submit');
  if (fields.mission) await f.locator('[name=mission]').fill(fields.mission);
  if (fields.map) await f.locator('[name=map]').selectOption(fields.map);
  if (fields.clock) await f.locator('[name=clock]').selectOption(fields.clock);
  if (fields.until) await f.locator('[name=until]').fill(String(fields.until));
  await f.locator('button[type=submit]').click();
  const text = await wait_for('the submission', async () => {
    const t = await page.locator('#submit-result').textContent();
    return t ? t : null;
  }, 30);
  const m = /run (\d+) submitted/.exec(text);
  if (!m) throw new Error(`not submitted: ${text}`);
  return Number(m[1]);
}

const cases = {
  // A shipped mission submitted from the page: the token leaves the address bar, the graph is
  // drawn, and its lit maneuver changes while the run is still running (approach, traverse, …).
  async live(url) {
    const { page, errors } = await open_page(url);
    if (page.url().includes('token=')) fail(`the token stays in the address bar: ${page.url()}`);
    // Every change of the lit set, however fast the events come.
    await page.evaluate(() => {
      window.lit_history = [];
      new MutationObserver(() => {
        const lit = window.monitor.graph.lit().sort().join(',');
        const h = window.lit_history;
        if (lit && h[h.length - 1] !== lit) h.push(lit);
      }).observe(document.getElementById('graph'),
        { attributes: true, attributeFilter: ['class'], subtree: true });
    });
    const id = await submit_from_page(page, { mission: 'planning/tunnel_inspection.mis',
      map: 'tunnel.bt', clock: 'realtime', until: 120 });
    await page.waitForSelector('#graph svg g.node');
    const history = await wait_for('the lit maneuver to change', async () => {
      const h = await page.evaluate(() => window.lit_history);
      return new Set(h).size >= 2 ? h : null;
    }, 90);
    const state = (await api(url, 'GET', `/api/v1/runs/${id}`)).state;
    if (state !== 'running') fail(`the run was ${state} when the graph changed: not live`);
    console.log(`lit in turn: ${history.join(' | ')}`);
    await shot(page, 'monitor-live');
    await api(url, 'POST', `/api/v1/runs/${id}/abort`);
    if (errors.length) fail(`errors in the page: ${errors.join('; ')}`);
  },

  // The 3-D view: the canvas differs from the empty scene once the map and the run are drawn.
  async scene(url) {
    const { page, errors } = await open_page(url);
    await page.waitForTimeout(500);
    const empty = await page.locator('#scene-canvas').screenshot();
    const id = await submit_from_page(page, { mission: 'planning/warehouse_patrol.mis',
      map: 'warehouse.bt', clock: 'simulated', until: 0 });
    await page.waitForFunction(() => /voxels/.test(document.getElementById('scene-info').textContent),
      null, { timeout: 60_000 });
    await wait_for('the run to end', async () =>
      (await api(url, 'GET', `/api/v1/runs/${id}`)).state !== 'running', 120);
    // Software WebGL drawing the warehouse's voxels on a loaded machine takes seconds a frame:
    // the waits for a frame are generous.
    await page.waitForFunction(() => window.monitor.scene.path_points.length > 2, null,
      { timeout: 90_000 });
    await page.waitForTimeout(500);
    const drawn = await page.locator('#scene-canvas').screenshot({ timeout: 90_000 });
    // Under the warehouse's roof: the voxels up to 40 % of its height, the path in view.
    await page.locator('#ceiling').evaluate((r) => { r.value = '40'; r.dispatchEvent(new Event('input')); });
    await page.waitForTimeout(500);
    if (Buffer.compare(empty, drawn) === 0) fail('the canvas is the empty scene');
    const info = await page.locator('#scene-info').textContent();
    if (!/^[1-9][0-9]* voxels/.test(info)) fail(`no voxels drawn: ${info}`);
    await shot(page, 'monitor-scene');
    // The picture of docs/monitor.png: the run scrubbed back to the second aisle's sweep.
    await page.waitForSelector('#replay:not([hidden])', { timeout: 30_000 });
    await page.locator('#scrubber').evaluate((r) => {
      const at = window.monitor.events.findIndex((e) => e.event === 'maneuver_enter' &&
        e.maneuver === 'aisle_2/suction_on');
      r.value = String(at + 1);
      r.dispatchEvent(new Event('input'));
    });
    await page.waitForTimeout(500);
    await shot(page, 'monitor');
    // A line per flown leg, those planned up to the scrubbed event only.
    const legs = await page.evaluate(() => {
      const m = window.monitor;
      const upto = Number(document.getElementById('scrubber').value);
      const planned = m.events.slice(0, upto).filter((e) => e.event === 'plan' && e.path).length;
      return { drawn: m.scene.legs.length, planned };
    });
    if (legs.planned < 2 || legs.drawn !== legs.planned)
      fail(`${legs.drawn} legs drawn after ${legs.planned} planned paths`);
    if (errors.length) fail(`errors in the page: ${errors.join('; ')}`);
  },

  // The planned path per leg and the vehicle along it, live: in a real-time run each `plan`
  // draws its path (the canvas differs from the same scene without the legs), and the marker
  // moves along the current leg between the run's events; "follow" keeps it in view.
  async path(url) {
    const { page, errors } = await open_page(url);
    const id = await submit_from_page(page, { mission: 'planning/warehouse_patrol.mis',
      map: 'warehouse.bt', clock: 'realtime', until: 120 });
    await page.waitForFunction(() => /voxels/.test(document.getElementById('scene-info').textContent),
      null, { timeout: 60_000 });
    // The voxels hidden: software WebGL on a loaded machine takes seconds for a frame of the
    // warehouse's boxes, and the marker is drawn at most once a frame.
    await page.evaluate(() => { window.monitor.scene.voxels.visible = false; window.monitor.scene.draw(); });
    await wait_for('a leg being flown', () => page.evaluate(() => window.monitor.scene.current !== null), 60);
    // Between two looks in the page with no event in between, the marker moved, and lies on
    // the leg (the looks run in the page: a loaded machine's page answers a round trip slowly).
    const moved = await (await page.waitForFunction(() => {
      const m = window.monitor, s = m.scene;
      if (!s.current) return false;
      const p = s.vehicle.position.clone();
      const now = { events: m.events.length, leg: s.current, p };
      const prev = window.last_look;
      window.last_look = now;
      if (!prev || prev.events !== now.events || prev.leg !== now.leg) return false;
      const d = prev.p.distanceTo(p);
      if (d < 0.05) return false;
      let off = Infinity;  // distance from the leg's polyline
      for (let i = 1; i < s.current.points.length; ++i) {
        const a = s.current.points[i - 1], b = s.current.points[i];
        const ab = b.clone().sub(a), l2 = ab.lengthSq();
        const k = l2 > 0 ? Math.min(1, Math.max(0, p.clone().sub(a).dot(ab) / l2)) : 0;
        off = Math.min(off, a.clone().addScaledVector(ab, k).distanceTo(p));
      }
      return { d, off };
    }, null, { timeout: 60_000, polling: 100 })).jsonValue();
    if (!(moved.off < 0.05)) fail(`the vehicle is ${moved.off} m off its leg`);
    const state = (await api(url, 'GET', `/api/v1/runs/${id}`)).state;
    if (state !== 'running') fail(`the run was ${state} when the vehicle moved: not live`);
    await page.locator('#follow').check();
    await wait_for('the view to follow the vehicle', () => page.evaluate(() => {
      const s = window.monitor.scene;
      return s.current !== null && s.controls.target.distanceTo(s.vehicle.position) < 1e-6;
    }), 30);
    await page.locator('#follow').uncheck();
    // The same view with and without the legs, drawn and read in one task (the marker moves on
    // its own clock): the planned paths are drawn.
    const frames = await page.evaluate(() => {
      const s = window.monitor.scene;
      const frame = (legs) => {
        s.planned.visible = legs;
        s.renderer.render(s.scene, s.camera);
        return s.renderer.domElement.toDataURL('image/png');
      };
      const out = { without: frame(false), with_legs: frame(true) };
      s.draw();
      return out;
    });
    if (frames.without === frames.with_legs) fail('the planned path is not drawn');
    await shot(page, 'monitor-path');
    await api(url, 'POST', `/api/v1/runs/${id}/abort`);
    if (errors.length) fail(`errors in the page: ${errors.join('; ')}`);
  },

  // Dropped obstacles: the forest transit submitted from the page with its scenario; the boxes
  // the run added are drawn (the canvas differs without them), the sphere it took away again is
  // gone, and scrubbing back to before it vanished shows it.
  async obstacles(url) {
    const { page, errors } = await open_page(url);
    await page.locator('#submit [name=scenario]').fill('planning/forest_transit.scenario.yaml');
    const id = await submit_from_page(page, { mission: 'planning/forest_transit.mis',
      map: 'forest.bt', clock: 'simulated', until: 0 });
    await wait_for('the run to end', async () =>
      (await api(url, 'GET', `/api/v1/runs/${id}`)).state !== 'running', 120);
    const shapes = () => page.evaluate(() =>
      window.monitor.scene.obstacles.children.map((o) => o.geometry.type).sort().join(','));
    await wait_for('the two boxes', async () => (await shapes()) === 'BoxGeometry,BoxGeometry', 90);
    const frames = await page.evaluate(() => {
      const s = window.monitor.scene;
      s.voxels.visible = false;  // software WebGL: the map's boxes are not what this is about
      const frame = (shown) => {
        s.obstacles.visible = shown;
        s.renderer.render(s.scene, s.camera);
        return s.renderer.domElement.toDataURL('image/png');
      };
      const out = { without: frame(false), with_obstacles: frame(true) };
      s.voxels.visible = true;
      s.draw();
      return out;
    });
    if (frames.without === frames.with_obstacles) fail('the obstacles are not drawn');
    await page.waitForSelector('#replay:not([hidden])', { timeout: 30_000 });
    await page.locator('#scrubber').evaluate((r) => {
      const at = window.monitor.events.findIndex((e) => e.event === 'obstacle' &&
        e.shape === 'sphere' && e.message === 'removed');
      r.value = String(at);  // the events before the sphere's removal
      r.dispatchEvent(new Event('input'));
    });
    await wait_for('the sphere again', async () => (await shapes()).includes('SphereGeometry'), 60);
    await shot(page, 'monitor-obstacles');
    if (errors.length) fail(`errors in the page: ${errors.join('; ')}`);
  },

  // Abort from the page: the run ends aborted, its trace with mission_end.
  async abort(url) {
    const { page, errors } = await open_page(url);
    // A map-less mission of 130 s in real time: software WebGL drawing a big map's voxels can
    // keep a loaded machine's page busy for seconds, which is not what this test is about.
    const id = await submit_from_page(page, { mission: 'vacuum_robot.mis', clock: 'realtime',
      until: 200 });
    await page.waitForFunction(() => window.monitor.events.length > 2, null, { timeout: 30_000 });
    await page.locator('#abort').click({ timeout: 30_000 });
    await page.waitForFunction(() => /aborted/.test(document.getElementById('run-state').textContent),
      null, { timeout: 30_000 });
    const run = await api(url, 'GET', `/api/v1/runs/${id}`);
    if (run.state !== 'aborted') fail(`the run is ${run.state}`);
    await page.waitForFunction(() => window.monitor.events.some((e) => e.event === 'mission_end'),
      null, { timeout: 30_000 });
    await shot(page, 'monitor-aborted');
    if (errors.length) fail(`errors in the page: ${errors.join('; ')}`);
  },

  // Replay a finished run: at max speed every event of the trace is applied in order; scrubbing
  // back to an early event lights what was lit then.
  async replay(url) {
    const { page, errors } = await open_page(url);
    const id = await submit_from_page(page, { mission: 'vacuum_robot.mis', clock: 'simulated' });
    await wait_for('the run to end', async () =>
      !['queued', 'running'].includes((await api(url, 'GET', `/api/v1/runs/${id}`)).state), 60);
    await page.waitForSelector('#replay:not([hidden])', { timeout: 30_000 });
    const total = await page.evaluate(() => window.monitor.events.length);
    const u = new URL(url);
    const trace = await (await fetch(`${u.origin}/api/v1/runs/${id}/trace`, {
      headers: { Authorization: `Bearer ${/token=([0-9a-f]+)/.exec(u.hash)[1]}` } })).text();
    const lines = trace.split('\n').filter((l) => l).length;
    if (total !== lines) fail(`the page has ${total} events, the trace ${lines}`);
    await page.evaluate(() => { window.monitor.applied = 0; });
    await page.locator('#replay button[data-speed="0"]').click();
    await page.waitForFunction(() => document.getElementById('status').textContent === 'replay done',
      null, { timeout: 60_000 });
    const applied = await page.evaluate(() => window.monitor.applied);
    if (applied !== lines) fail(`the replay applied ${applied} of ${lines} events`);
    // Scrub to just after the first maneuver_enter: exactly that maneuver is lit.
    const first = trace.split('\n').findIndex((l) => l.includes('"maneuver_enter"')) + 1;
    await page.locator('#scrubber').evaluate((s, v) => {
      s.value = String(v);
      s.dispatchEvent(new Event('input'));
    }, first);
    const lit = await page.evaluate(() => window.monitor.graph.lit());
    if (lit.length !== 1) fail(`after event ${first} the graph lights ${JSON.stringify(lit)}`);
    const time = await page.locator('#replay-time').textContent();
    if (!time.includes(`event ${first} of ${lines}`)) fail(`the scrubber shows ${time}`);
    await page.locator('#replay button[data-speed="10"]').click();
    await page.waitForFunction(() => document.getElementById('status').textContent === 'replay done',
      null, { timeout: 60_000 });
    await shot(page, 'monitor-replay');
    if (errors.length) fail(`errors in the page: ${errors.join('; ')}`);
  },
};

try {
  if (!cases[which]) throw new Error(`no case ${which} (${Object.keys(cases).join(', ')})`);
  const url = await start_server();
  await cases[which](url);
} catch (e) {
  fail(e.stack || String(e));
} finally {
  clearTimeout(overall);
  await cleanup();
}
if (!process.exitCode) console.log(`PASS ${which}`);
