// The run's events (filterable by sequence and kind), its variables with their changes, and its
// diagnostics (errors and failed actions from the trace, load errors from a refused submission).
const SHOWN = 2000;  // the newest events listed at once

/// A value as the list shows it: a list of points (a plan's path) by its count only.
function shown(v) {
  if (typeof v === 'string') return v;
  if (Array.isArray(v) && v.length > 0 && Array.isArray(v[0])) return `(${v.length} points)`;
  return JSON.stringify(v);
}

function text_of(e) {
  const skip = new Set(['t', 'event', 'sequence', 'seq']);
  return Object.entries(e).filter(([k]) => !skip.has(k))
    .map(([k, v]) => `${k}=${shown(v)}`).join(' ');
}

export class Timeline {
  constructor(list, seq_filter, kind_filter, variables, diagnostics) {
    this.list = list;
    this.seq_filter = seq_filter;
    this.kind_filter = kind_filter;
    this.variables = variables;
    this.diagnostics = diagnostics;
    this.seq_filter.onchange = () => this.render();
    this.kind_filter.onchange = () => this.render();
    this.reset();
  }

  reset() {
    this.events = [];
    this.sequences = new Set();
    this.kinds = new Set();
    this.vars = new Map();  // name -> {value, t, changes}
    this.list.innerHTML = '';
    this.variables.innerHTML = '';
    this.diagnostics.innerHTML = '';
    for (const s of [this.seq_filter, this.kind_filter]) while (s.options.length > 1) s.remove(1);
  }

  add_option(select, set, value) {
    if (!value || set.has(value)) return;
    set.add(value);
    select.add(new Option(value, value));
  }

  matches(e) {
    const s = this.seq_filter.value, k = this.kind_filter.value;
    return (!s || e.sequence === s) && (!k || e.event === k);
  }

  item(e) {
    const li = document.createElement('li');
    li.value = e.seq;
    li.className = `kind-${e.event}`;
    li.textContent = `${e.t}s ${e.event}${e.sequence ? ` [${e.sequence}]` : ''} ${text_of(e)}`;
    return li;
  }

  render() {
    this.list.innerHTML = '';
    const shown = this.events.filter((e) => this.matches(e)).slice(-SHOWN);
    const frag = document.createDocumentFragment();
    for (const e of shown) frag.appendChild(this.item(e));
    this.list.appendChild(frag);
  }

  /// A trace event, in order (e.seq its line number).
  apply(e, live = true) {
    this.events.push(e);
    this.add_option(this.seq_filter, this.sequences, e.sequence);
    this.add_option(this.kind_filter, this.kinds, e.event);
    if (live && this.matches(e)) {
      this.list.appendChild(this.item(e));
      while (this.list.childElementCount > SHOWN) this.list.firstElementChild.remove();
      this.list.parentElement.scrollTop = this.list.parentElement.scrollHeight;
    }
    if (e.event === 'var_set') this.set_variable(e);
    if (e.event === 'error' || e.event === 'call_overrun' ||
        (e.event === 'action_end' && e.status === 'failed') || e.event === 'collision' ||
        e.event === 'plan_failed')
      this.diagnostic('error', `${e.t}s ${e.event} ${e.sequence || ''} ${e.maneuver || ''}: ` +
        `${e.message || e.action || ''}`);
    if (e.event === 'mission_end') this.diagnostic(e.result === 'completed' ? 'ok' : 'error',
      `${e.result}: ${e.message || ''}`);
  }

  set_variable(e) {
    const v = this.vars.get(e.var) || { changes: 0 };
    v.changes += v.value === undefined || v.value === e.value ? 0 : 1;
    v.value = e.value;
    v.t = e.t;
    this.vars.set(e.var, v);
    let row = this.variables.querySelector(`tr[data-var="${CSS.escape(e.var)}"]`);
    if (!row) {
      row = this.variables.insertRow();
      row.dataset.var = e.var;
      row.insertCell().textContent = e.var;
      row.insertCell();
      row.insertCell();
    }
    row.cells[1].textContent = String(v.value);
    row.cells[1].classList.add('changed');
    setTimeout(() => row.cells[1].classList.remove('changed'), 600);
    row.cells[2].textContent = `${v.changes} changes, last ${v.t}s`;
  }

  diagnostic(cls, text) {
    const li = document.createElement('li');
    li.className = cls;
    li.textContent = text;
    this.diagnostics.appendChild(li);
  }

  /// Load errors of a refused submission (422).
  show_diagnostics(list) {
    for (const d of list || [])
      this.diagnostic('error', typeof d === 'string' ? d : `${d.file || ''}:${d.line || ''}:` +
        `${d.column || ''}: ${d.message || JSON.stringify(d)}`);
  }
}
