// The mission graph: the DOT `manobra graph` writes, laid out in the page by Graphviz (WASM),
// the active maneuver of every sequence lit and the transition taken flashed.
//
// The DOT names a maneuver's node m<index>; a trace names it by sequence and path
// ("survey/leg1"). The DOT is read to map one onto the other: a sequence is a cluster
// "cluster_s<i>" labelled "sequence NAME", a maneuver holding sub-maneuvers a cluster
// "cluster_c<index>" (its node inside), an action's sub-maneuvers a cluster "cluster_a<i>".
import { Graphviz } from '@hpcc-js/wasm-graphviz';

let graphviz = null;

function unescape_label(text) {
  return text.replace(/\\n/g, '\n').replace(/\\(["\\])/g, '$1');
}

/// Node ids by "sequence\u0000path", and each list's END node by its list's cluster.
export function map_nodes(dot) {
  const nodes = new Map();
  const stack = [];  // {kind, id, label}
  for (const raw of dot.split('\n')) {
    const line = raw.trim();
    let m = /^subgraph cluster_([sca])(\d+) \{$/.exec(line);
    if (m) { stack.push({ kind: m[1], id: `${m[1]}${m[2]}`, label: '' }); continue; }
    if (line === '}' && stack.length) { stack.pop(); continue; }
    m = /^label="((?:[^"\\]|\\.)*)";$/.exec(line);
    if (m && stack.length && !stack[stack.length - 1].label) {
      stack[stack.length - 1].label = unescape_label(m[1]);
      continue;
    }
    m = /^m(\d+) \[label="((?:[^"\\]|\\.)*)"/.exec(line);
    if (!m) continue;
    const name = unescape_label(m[2]).split('\n')[0];
    const seq = stack.find((c) => c.kind === 's');
    const outer = stack.filter((c) => c.kind === 'c' && c.id !== `c${m[1]}`).map((c) => c.label);
    const path = [...outer, name].join('/');
    nodes.set(`${seq ? seq.label.replace(/^sequence /, '') : 'main'}\u0000${path}`, `m${m[1]}`);
  }
  return nodes;
}

export class GraphView {
  constructor(element) {
    this.el = element;
    this.nodes = new Map();
    this.active = new Map();  // sequence -> Set of node ids
  }

  async show(dot) {
    if (!graphviz) graphviz = await Graphviz.load();
    this.el.innerHTML = graphviz.layout(dot, 'svg', 'dot');
    this.nodes = map_nodes(dot);
    this.by_title = new Map();
    for (const g of this.el.querySelectorAll('g.node, g.edge')) {
      const t = g.querySelector('title');
      if (t) this.by_title.set(t.textContent, g);
    }
    this.reset();
  }

  clear() {
    this.el.innerHTML = '';
    this.nodes = new Map();
    this.by_title = new Map();
    this.active = new Map();
  }

  reset() {
    this.active = new Map();
    for (const g of this.el.querySelectorAll('.active, .flash')) g.classList.remove('active', 'flash');
  }

  node(sequence, path) {
    return this.nodes.get(`${sequence || 'main'}\u0000${path}`);
  }

  /// A trace event, in order.
  apply(e) {
    if (e.event === 'maneuver_enter' || e.event === 'maneuver_exit') {
      const id = this.node(e.sequence, e.maneuver);
      if (!id) return;
      const set = this.active.get(e.sequence) || new Set();
      if (e.event === 'maneuver_enter') set.add(id); else set.delete(id);
      this.active.set(e.sequence, set);
      const g = this.by_title.get(id);
      if (g) g.classList.toggle('active', e.event === 'maneuver_enter');
    } else if (e.event === 'transition') {
      this.flash(e);
    }
  }

  flash(e) {
    const from = this.node(e.sequence, e.maneuver);
    if (!from) return;
    let to = e.target === 'ABORT' ? 'abort' : null;
    if (e.target && e.target !== 'END' && e.target !== 'ABORT') to = this.node(e.sequence, e.target);
    let edge = null;
    for (const [title, g] of this.by_title) {
      if (!g.classList.contains('edge') || !title.startsWith(`${from}->`)) continue;
      const head = title.slice(from.length + 2);
      const fits = to ? head === to : head.endsWith('_end');
      if (!fits) continue;
      const text = g.querySelector('text');
      edge = g;
      if (!text || text.textContent.split(' ')[0] === e.transition) break;
    }
    if (!edge) return;
    edge.classList.add('flash');
    setTimeout(() => edge.classList.remove('flash'), 800);
  }

  /// The lit node ids, for a look from outside (the page's tests).
  lit() {
    return [...this.el.querySelectorAll('g.node.active title')].map((t) => t.textContent);
  }
}
