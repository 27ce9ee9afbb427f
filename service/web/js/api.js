// The service's API: the token taken once from the URL fragment (#token=…) and kept in
// sessionStorage, requests with Authorization: Bearer, event streams with ?token= (an
// EventSource cannot set headers).
const KEY = 'manobra.token';

export function take_token() {
  const m = /(?:^#|&)token=([0-9A-Za-z]+)/.exec(location.hash);
  if (m) {
    sessionStorage.setItem(KEY, m[1]);
    history.replaceState(null, '', location.pathname + location.search);
  }
  return sessionStorage.getItem(KEY) || '';
}

const token = () => sessionStorage.getItem(KEY) || '';

export class ApiError extends Error {
  constructor(status, body) {
    super(body && body.error ? `${body.error}: ${body.detail || ''}` : `HTTP ${status}`);
    this.status = status;
    this.body = body;
  }
}

export async function call(method, path, body) {
  const init = { method, headers: { Authorization: `Bearer ${token()}` } };
  if (body !== undefined) {
    init.headers['Content-Type'] = 'application/json';
    init.body = JSON.stringify(body);
  }
  const r = await fetch(path, init);
  if (!r.ok) {
    let j = null;
    try { j = await r.json(); } catch (_) { /* not JSON */ }
    throw new ApiError(r.status, j);
  }
  return r;
}

export const get_json = async (path) => (await call('GET', path)).json();
export const get_text = async (path) => (await call('GET', path)).text();
export const post_json = async (path, body) => (await call('POST', path, body)).json();

/// The run's events as they come: on_event(name, seq, line) for each trace line, on_end(state).
export function watch(id, on_event, on_end) {
  const src = new EventSource(`/api/v1/runs/${id}/events?token=${encodeURIComponent(token())}`);
  const names = ['mission_start', 'maneuver_enter', 'maneuver_exit', 'action_start', 'action_end',
    'action_halt', 'transition', 'exec', 'var_set', 'error', 'call_overrun', 'mission_end',
    // what the shipped actions add; the rest of a run comes from its trace when it ends
    'plan', 'plan_failed', 'replan', 'arrived', 'collision', 'waypoint', 'lights'];
  const seen = new Set();
  const handler = (e) => {
    const seq = Number(e.lastEventId);
    if (seen.has(seq)) return;  // an EventSource that reconnects resumes after the last id
    seen.add(seq);
    on_event(seq, e.data);
  };
  src.onmessage = handler;
  for (const n of names) src.addEventListener(n, handler);
  src.addEventListener('end', (e) => {
    src.close();
    let state = '';
    try { state = JSON.parse(e.data).state; } catch (_) { /* keep '' */ }
    on_end(state);
  });
  return { close: () => src.close() };
}
