// The runs list (refreshed), the submit form and the run's buttons.
import { ApiError, get_json, post_json } from './api.js';

const ACTIVE = new Set(['queued', 'running']);
export const is_active = (state) => ACTIVE.has(state);

export class RunsList {
  constructor(table, on_select) {
    this.body = table.tBodies[0];
    this.on_select = on_select;
    this.selected = null;
  }

  async refresh() {
    const j = await get_json('/api/v1/runs?limit=100');
    this.body.innerHTML = '';
    for (const r of j.runs) {
      const row = this.body.insertRow();
      row.dataset.id = r.id;
      row.dataset.state = r.state;
      if (r.id === this.selected) row.classList.add('selected');
      const cells = [r.id, r.state, r.mission, r.map, (r.started || r.created || '').replace('T', ' '),
        r.result];
      for (const c of cells) row.insertCell().textContent = c === undefined ? '' : String(c);
      row.cells[1].className = `state-${r.state}`;
      row.cells[2].title = r.mission;
      row.onclick = () => this.select(r.id);
    }
    return j.runs;
  }

  select(id) {
    this.selected = id;
    for (const row of this.body.rows) row.classList.toggle('selected', Number(row.dataset.id) === id);
    this.on_select(id);
  }
}

/// The form's fields as a submission body (empty fields left out).
export function submission(form) {
  const f = new FormData(form);
  const body = {};
  const text = (f.get('mission_text') || '').trim();
  if (text) body.mission_text = text; else if (f.get('mission')) body.mission = f.get('mission');
  for (const k of ['map', 'vehicle', 'scenario']) if (f.get(k)) body[k] = f.get(k);
  if (f.get('seed') !== '' && f.get('seed') !== null) body.seed = Number(f.get('seed'));
  if (f.get('until')) body.until = Number(f.get('until'));
  body.clock = f.get('clock') || 'simulated';
  if (f.get('speed') && body.clock === 'realtime') body.speed = Number(f.get('speed'));
  return body;
}

/// Submits; the new run's id, or throws ApiError (with the load errors' diagnostics on 422).
export async function submit(form) {
  return (await post_json('/api/v1/runs', submission(form))).id;
}

/// abort, pause or resume: the answer's text for the page ("not supported" where the service
/// has no such route).
export async function control(id, what) {
  try {
    await post_json(`/api/v1/runs/${id}/${what}`, {});
    return `${what}: asked`;
  } catch (e) {
    if (e instanceof ApiError && e.status === 404 && what !== 'abort') return `${what}: not supported`;
    if (e instanceof ApiError && e.status === 409) return `${what}: the run has already ended`;
    return `${what}: ${e.message}`;
  }
}
