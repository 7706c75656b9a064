// report.html's script: draws the site map, the replay, the (s, t) diagram and
// the charts from the inline JSON (id "sitesim-data"; docs/report.md lists its
// keys). Vanilla JS, no network. With ?selftest=1 (or #selftest) it exercises
// the page and writes the outcome into #selftest-result for the browser test.
(function () {
  'use strict';
  const began = performance.now();
  const D = JSON.parse(document.getElementById('sitesim-data').textContent);
  const SVGNS = 'http://www.w3.org/2000/svg';  // the SVG namespace name, never fetched
  const $ = (id) => document.getElementById(id);

  // ---- small helpers -------------------------------------------------------
  function el(tag, attrs, parent) {
    const e = document.createElementNS(SVGNS, tag);
    for (const k in attrs) e.setAttribute(k, attrs[k]);
    if (parent) parent.appendChild(e);
    return e;
  }
  function text(parent, x, y, s, attrs) {
    const t = el('text', Object.assign({ x: x, y: y }, attrs || {}), parent);
    t.textContent = s;
    return t;
  }
  function clear(node) { while (node.firstChild) node.removeChild(node.firstChild); }
  function fmtTime(t) {
    const s = Math.max(0, Math.round(t));
    const d = Math.floor(s / 86400), h = Math.floor((s % 86400) / 3600);
    const m = Math.floor((s % 3600) / 60), sec = s % 60;
    const p2 = (v) => String(v).padStart(2, '0');
    return (d > 0 ? d + 'd ' : '') + p2(h) + ':' + p2(m) + ':' + p2(sec);
  }
  function round(v, k) { const f = Math.pow(10, k || 0); return Math.round(v * f) / f; }
  // Largest i with a[i * stride] <= t (or -1): binary search on a sorted key.
  function floorIndex(n, key, t) {
    let lo = 0, hi = n - 1, ans = -1;
    while (lo <= hi) {
      const mid = (lo + hi) >> 1;
      if (key(mid) <= t) { ans = mid; lo = mid + 1; } else { hi = mid - 1; }
    }
    return ans;
  }
  function niceTicks(lo, hi, count) {
    const span = Math.max(hi - lo, 1e-9), raw = span / count;
    const mag = Math.pow(10, Math.floor(Math.log10(raw)));
    const step = [1, 2, 5, 10].map((f) => f * mag).find((s) => s >= raw) || raw;
    const out = [];
    for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9; v += step) out.push(round(v, 6));
    return out;
  }
  function timeTicks(lo, hi, count) {
    const steps = [1, 5, 10, 30, 60, 300, 600, 1800, 3600, 7200, 21600, 43200, 86400, 172800, 604800];
    const raw = Math.max(hi - lo, 1) / count;
    const step = steps.find((s) => s >= raw) || Math.ceil(raw / 604800) * 604800;
    const out = [];
    for (let v = Math.ceil(lo / step) * step; v <= hi; v += step) out.push(v);
    return out;
  }

  // ---- geometry of the site map -------------------------------------------
  const B = D.site.boundary;
  const minX = Math.min(...B.map((p) => p[0])), maxX = Math.max(...B.map((p) => p[0]));
  const minY = Math.min(...B.map((p) => p[1])), maxY = Math.max(...B.map((p) => p[1]));
  const diag = Math.hypot(maxX - minX, maxY - minY) || 1;
  const margin = diag * 0.03, fontSize = diag / 90, markR = diag / 160;
  // The site's y axis points up; SVG's points down.
  const labelAttrs = (scale) => ({ class: 'label', 'font-size': round(fontSize * scale, 3), 'stroke-width': round(fontSize * 0.25, 3) });
  const X = (x) => round(x, 2), Y = (y) => round(maxY + minY - y, 2);
  const ptsAttr = (pts) => pts.map((p) => X(p[0]) + ',' + Y(p[1])).join(' ');
  const pathD = (pts) => pts.map((p, i) => (i ? 'L' : 'M') + X(p[0]) + ' ' + Y(p[1])).join('');

  const endTime = Math.max(D.makespan, ...D.windows.map((w) => w[1]), 1);
  const trips = D.trips;
  const tripPathKey = trips.map((t) => JSON.stringify(t.path));

  const map = $('map');
  // A long thin site gets the whole page width (not the text column's), so
  // that it is drawn large enough to read (2:1 and wider).
  if (maxX - minX > 2 * (maxY - minY)) $('map-section').classList.add('wide');
  map.setAttribute('viewBox', [minX - margin, minY - margin, maxX - minX + 2 * margin,
    maxY - minY + 2 * margin].map((v) => round(v, 2)).join(' '));
  const layer = {};
  ['boundary', 'roadmap', 'obstacles', 'routes', 'paths', 'conflicts', 'points', 'moving'].forEach((k) => {
    layer[k] = el('g', { id: 'layer-' + k }, map);
  });
  el('polygon', { class: 'boundary', points: ptsAttr(B) }, layer.boundary);
  D.site.points.forEach((p) => {
    el('circle', { class: 'point', cx: X(p.xy[0]), cy: Y(p.xy[1]), r: markR * 0.6 }, layer.points);
    text(layer.points, X(p.xy[0]) + markR, Y(p.xy[1]) - markR, p.name, labelAttrs(0.85));
  });
  D.routes.forEach((r) => {
    const pts = r.closed ? r.points.concat([r.points[0]]) : r.points;
    const e = el('path', { class: 'route', d: pathD(pts) }, layer.routes);
    el('title', {}, e).textContent = r.kind + ' ' + r.id;
  });

  // ---- epochs: obstacles, roadmap, worker paths, conflicts ------------------
  let currentEpoch = -1;
  let selectedTrip = -1;
  const epochSelect = $('epoch-select');
  D.epochs.forEach((e, i) => {
    const o = document.createElement('option');
    o.value = String(i);
    o.textContent = 'epoch ' + i + ' (from ' + fmtTime(e.start) + ')';
    epochSelect.appendChild(o);
  });
  function epochAt(t) { return Math.max(0, floorIndex(D.epochs.length, (i) => D.epochs[i].start, t)); }

  function drawObstacles(ep) {
    clear(layer.obstacles);
    const present = new Set(ep ? ep.present : D.site.obstacles.map((o, i) => i));
    D.site.obstacles.forEach((o, i) => {
      const on = present.has(i);
      const g = el('g', { class: 'obstacle-group' }, layer.obstacles);
      el('polygon', { class: on ? 'obstacle' : 'obstacle absent', points: ptsAttr(o.polygon), 'data-index': i }, g);
      const cx = o.polygon.reduce((a, p) => a + p[0], 0) / o.polygon.length;
      const cy = o.polygon.reduce((a, p) => a + p[1], 0) / o.polygon.length;
      text(g, X(cx), Y(cy), o.id + (on ? '' : ' (absent)'),
        Object.assign(labelAttrs(1), { 'text-anchor': 'middle', 'dominant-baseline': 'middle' }));
    });
  }
  function drawRoadmap(ep) {
    clear(layer.roadmap);
    const lay = ep ? D.layouts[ep.layout] : null;
    if (!lay || !lay.roadmap) return;
    const v = lay.roadmap.vertices;
    const d = lay.roadmap.edges.map((e) => 'M' + X(v[e[0]][0]) + ' ' + Y(v[e[0]][1]) +
      'L' + X(v[e[1]][0]) + ' ' + Y(v[e[1]][1])).join('');
    el('path', { class: 'roadmap', d: d, 'data-edges': lay.roadmap.edges.length }, layer.roadmap);
  }
  function drawPaths(index) {
    clear(layer.paths);
    const seen = new Map();
    trips.forEach((t, i) => {
      if (t.epoch !== index || t.path.length < 2 || seen.has(tripPathKey[i])) return;
      seen.set(tripPathKey[i], i);
      const e = el('path', { class: 'path', d: pathD(t.path), 'data-trip': i }, layer.paths);
      el('title', {}, e).textContent = 'worker path of ' + t.worker + ' (click for the (s, t) diagram)';
      e.addEventListener('click', () => selectTrip(tripOnPath(i)));
    });
    highlightPath();
  }
  // The trip on the same path that is under way now, else the clicked one.
  function tripOnPath(i) {
    const t = replay.time;
    const now = trips.findIndex((tr, j) => tripPathKey[j] === tripPathKey[i] && tr.depart <= t && t <= tripEnd(tr));
    return now >= 0 ? now : i;
  }
  const markers = [];
  function drawConflicts(ep) {
    clear(layer.conflicts);
    markers.length = 0;
    D.conflicts.forEach((c) => {
      if (ep && (c[3] < ep.start || c[3] >= ep.end) && !(c[3] === ep.end && ep === D.epochs[D.epochs.length - 1])) return;
      const m = el('circle', { class: c[2] ? 'marker residual' : 'marker', cx: X(c[6]), cy: Y(c[7]), r: markR }, layer.conflicts);
      const body = c[1] >= 0 ? bodyName(c[1]) : '?';
      el('title', {}, m).textContent = (c[2] ? 'executed plan' : 'naive walk') + ': trip ' + c[0] + ' vs ' + body +
        ' at ' + fmtTime(c[3]) + ', min separation ' + c[5];
      markers.push({ c: c, e: m, on: false });
    });
  }
  function selectEpoch(index) {
    if (index === currentEpoch) return;
    currentEpoch = index;
    epochSelect.value = String(index);
    const ep = D.epochs[index];
    drawObstacles(ep);
    drawRoadmap(ep);
    drawPaths(index);
    drawConflicts(ep);
    const lay = ep ? D.layouts[ep.layout] : null;
    $('epoch-info').textContent = ep ? fmtTime(ep.start) + ' to ' + fmtTime(ep.end) + ', ' + ep.present.length +
      ' obstacles' + (lay && lay.roadmap ? ', roadmap ' + lay.roadmap.edges.length + ' edges' : ', roadmap not embedded') : '';
  }
  epochSelect.addEventListener('change', () => selectEpoch(Number(epochSelect.value)));
  ['roadmap', 'routes', 'paths', 'conflicts'].forEach((k) => {
    $('show-' + k).addEventListener('change', (ev) => { layer[k].style.display = ev.target.checked ? '' : 'none'; });
  });

  // ---- replay --------------------------------------------------------------
  function tripEnd(t) { return Math.max(t.depart, t.arrive, t.naive_arrive); }
  // A reversing box's zone behind it, shaded while it reverses.
  const zoneDots = D.bodies.map((b) => b.reversing_zone
    ? el('polygon', { class: 'zone', visibility: 'hidden' }, layer.moving) : null);
  // True when t lies in one of the body's reversing spans (flat [t0, t1, ...]).
  function reversingAt(b, t) {
    const r = b.reversing;
    if (!r) return false;
    for (let j = 0; j < r.length; j += 2) if (r[j] <= t && t < r[j + 1]) return true;
    return false;
  }
  const bodyDots = D.bodies.map((b) => {
    const c = b.footprint
      ? el('polygon', { class: 'body ' + b.kind, visibility: 'hidden' }, layer.moving)
      : el('circle', { class: 'body ' + b.kind, r: round(b.radius, 2), visibility: 'hidden' }, layer.moving);
    el('title', {}, c).textContent = b.id;
    return c;
  });
  // A box body's heading at t: the direction of its travel (the opposite
  // while it reverses); standing, the last travel's; before any travel, the
  // first travel's (docs/spacetime.md).
  function bodyHeading(b, t) {
    const k = b.knots, n = k.length / 3;
    const dir = (j) => {
      const s = reversingAt(b, 0.5 * (k[3 * j] + k[3 * j + 3])) ? -1 : 1;
      return [s * (k[3 * j + 4] - k[3 * j + 1]), s * (k[3 * j + 5] - k[3 * j + 2])];
    };
    const moving = (j) => k[3 * j + 3] > k[3 * j] && (k[3 * j + 4] !== k[3 * j + 1] || k[3 * j + 5] !== k[3 * j + 2]);
    let i = Math.min(floorIndex(n, (j) => k[3 * j], t), n - 2);
    for (let j = i; j >= 0; j--) if (moving(j)) return dir(j);
    for (let j = Math.max(i, 0); j < n - 1; j++) if (moving(j)) return dir(j);
    return [1, 0];
  }
  // The rectangle [lo, hi] along the heading x [-w, w] across, at p.
  function boxPoints(b, p, t, lo, hi) {
    const d = bodyHeading(b, t), m = Math.hypot(d[0], d[1]) || 1, hx = d[0] / m, hy = d[1] / m;
    const a = b.footprint[0] / 2, w = b.footprint[1] / 2;
    const f = lo === undefined ? a : hi, r = lo === undefined ? -a : lo;
    return [[f, w], [r, w], [r, -w], [f, -w]]
      .map(([x, y]) => X(p[0] + hx * x - hy * y) + ',' + Y(p[1] + hy * x + hx * y)).join(' ');
  }
  const workerDots = trips.map((t) => {
    const w = D.workers.find((x) => x.id === t.worker);
    const c = el('circle', { class: 'worker', r: Math.max(w ? w.radius : 0.5, markR * 0.7), visibility: 'hidden' }, layer.moving);
    el('title', {}, c).textContent = t.worker + ' (trip ' + t.index + ')';
    return c;
  });
  const workerShown = trips.map(() => false);
  function windowAt(t) {
    const i = floorIndex(D.windows.length, (k) => D.windows[k][0], t);
    return i >= 0 && t <= D.windows[i][1] ? i : -1;
  }
  function bodyPosition(b, t) {
    const k = b.knots, n = k.length / 3;
    if (n === 0) return null;
    const i = floorIndex(n, (j) => k[3 * j], t);
    if (i < 0) return [k[1], k[2]];
    if (i >= n - 1) return [k[3 * n - 2], k[3 * n - 1]];
    const t0 = k[3 * i], t1 = k[3 * i + 3];
    const f = t1 > t0 ? (t - t0) / (t1 - t0) : 1;
    return [k[3 * i + 1] + f * (k[3 * i + 4] - k[3 * i + 1]), k[3 * i + 2] + f * (k[3 * i + 5] - k[3 * i + 2])];
  }
  // Position and STOP/MOVE state of a trip's executed plan at time t, from
  // its knots (the rows of trajectories.csv): stopped between equal knots.
  function workerState(i, t) {
    const k = trips[i].trajectory, n = k.length / 3;
    if (n < 2 || t < k[0] || t > k[3 * n - 3]) return null;
    const j = Math.min(Math.max(0, floorIndex(n, (m) => k[3 * m], t)), n - 2);
    return { p: bodyPosition({ knots: k }, t), stop: k[3 * j + 1] === k[3 * j + 4] && k[3 * j + 2] === k[3 * j + 5] };
  }
  // The executed plan in the (s, t) plane: s is the distance walked along its knots.
  function trajectorySt(tr) {
    const k = tr.trajectory, out = [];
    let s = 0;
    for (let j = 0; 3 * j < k.length; j++) {
      if (j) s += Math.hypot(k[3 * j + 1] - k[3 * j - 2], k[3 * j + 2] - k[3 * j - 1]);
      out.push([s, k[3 * j]]);
    }
    return out;
  }
  // ---- machines: excavators and tower cranes (docs/report.md, "Machines") ----
  // Each part is the planner's rounded rectangle (a core grown by a radius;
  // planning/machine_motion.h) at the heading angle and hook radius
  // interpolated between the machine's knots (both move linearly between them).
  const machines = D.machines || [];
  const machineLayer = el('g', { id: 'layer-machines' });
  map.insertBefore(machineLayer, layer.moving);
  const partNames = { tail: 'house and counterweight (tail)', boom: 'boom and stick', load: 'load on the hook',
    drop_zone: 'drop zone under the load' };
  function bodyName(i) {
    const b = D.bodies[i];
    return !b ? '?' : b.part ? b.id + ' (' + b.part + ')' : b.id;
  }
  const machineViews = machines.map((m) => {
    const g = el('g', { class: 'machine ' + m.kind, visibility: 'hidden', 'data-machine': m.id }, machineLayer);
    const zones = el('g', {}, g);
    const v = { g: g, parts: [], jib: null, hook: null };
    if (m.kind === 'crane') {
      v.jib = el('line', { class: 'jib' }, g);
      el('title', {}, v.jib).textContent = m.id + ': jib (' + m.jib + ' ' + D.unit + ')';
    }
    const solids = el('g', {}, g);
    m.parts.forEach((p) => {
      const e = el('rect', { class: 'part ' + p.part.replace('_', '-'), 'data-part': p.part }, p.part === 'drop_zone' ? zones : solids);
      el('title', {}, e).textContent = m.id + ': ' + (partNames[p.part] || p.part) + ' (' + m.kind + ')';
      v.parts.push({ p: p, e: e, shown: true });
    });
    if (m.kind === 'crane') {
      v.hook = el('circle', { class: 'hook', r: round(markR * 0.6, 3) }, g);
      el('title', {}, v.hook).textContent = m.id + ': hook (trolley)';
    }
    const px = m.pivot[0], py = m.pivot[1];
    const pv = el('rect', { class: 'pivot', x: round(X(px) - markR, 2), y: round(Y(py) - markR, 2),
      width: round(2 * markR, 2), height: round(2 * markR, 2) }, g);
    el('title', {}, pv).textContent = m.id + ': ' + (m.kind === 'crane' ? 'mast' : 'base (fixed)');
    text(g, round(X(px) + 1.5 * markR, 2), round(Y(py) + 3 * markR, 2), m.id, labelAttrs(0.85));
    return v;
  });
  if (machines.length) {
    const lg = document.querySelector('#map-section .legend');
    [['machine', 'machine part (tail, boom, load)'], ['drop-zone', 'drop zone while a load is carried']].forEach((k) => {
      const sw = document.createElement('span');
      sw.className = 'sw ' + k[0];
      lg.appendChild(sw);
      lg.appendChild(document.createTextNode(k[1] + ' '));
    });
  }
  // Heading angle (degrees), hook radius and whether a load hangs at time t.
  function machineState(m, t) {
    const k = m.knots, n = k.length / 4;
    if (n === 0) return null;
    const i = Math.max(0, floorIndex(n, (j) => k[4 * j], t));
    if (i >= n - 1) return { angle: k[4 * n - 3], radius: k[4 * n - 2], loaded: k[4 * n - 1] === 1 };
    const t0 = k[4 * i], t1 = k[4 * i + 4];
    const f = t1 > t0 ? Math.min(Math.max((t - t0) / (t1 - t0), 0), 1) : 1;
    return { angle: k[4 * i + 1] + f * (k[4 * i + 5] - k[4 * i + 1]), radius: k[4 * i + 2] + f * (k[4 * i + 6] - k[4 * i + 2]),
      loaded: k[4 * i + 3] === 1 };
  }
  // A part's centre (site coordinates) and heading angle in state s.
  function partPose(m, p, s) {
    const a = s.angle * Math.PI / 180, d = p.offset + (p.on_hook ? s.radius : 0);
    return { x: m.pivot[0] + Math.cos(a) * d, y: m.pivot[1] + Math.sin(a) * d, angle: s.angle };
  }
  function drawMachines(t, inWindow) {
    machines.forEach((m, mi) => {
      const v = machineViews[mi], s = inWindow ? machineState(m, t) : null;
      v.g.setAttribute('visibility', s ? 'visible' : 'hidden');
      if (!s) return;
      const a = s.angle * Math.PI / 180, ux = Math.cos(a), uy = Math.sin(a);
      if (v.jib) {
        v.jib.setAttribute('x1', X(m.pivot[0])); v.jib.setAttribute('y1', Y(m.pivot[1]));
        v.jib.setAttribute('x2', X(m.pivot[0] + ux * m.jib)); v.jib.setAttribute('y2', Y(m.pivot[1] + uy * m.jib));
        v.hook.setAttribute('cx', X(m.pivot[0] + ux * s.radius)); v.hook.setAttribute('cy', Y(m.pivot[1] + uy * s.radius));
      }
      v.parts.forEach((q) => {
        // A crane's load and its drop zone exist only while it is carried.
        const on = !q.p.on_hook || s.loaded;
        if (on !== q.shown) { q.e.setAttribute('visibility', on ? 'visible' : 'hidden'); q.shown = on; }
        if (!on) return;
        const c = partPose(m, q.p, s), L = q.p.ha + q.p.radius, W = q.p.hb + q.p.radius, cx = X(c.x), cy = Y(c.y);
        q.e.setAttribute('x', round(cx - L, 2)); q.e.setAttribute('y', round(cy - W, 2));
        q.e.setAttribute('width', round(2 * L, 2)); q.e.setAttribute('height', round(2 * W, 2));
        q.e.setAttribute('rx', round(q.p.radius, 2));
        // The site's y axis points up: a counter-clockwise angle is a negative SVG rotation.
        q.e.setAttribute('transform', 'rotate(' + round(-c.angle, 2) + ' ' + cx + ' ' + cy + ')');
      });
    });
  }
  const replay = { time: 0, playing: false, last: 0 };
  const slider = $('slider');
  slider.max = String(endTime);
  slider.step = 'any';
  function setTime(t, fromSlider) {
    replay.time = Math.min(Math.max(t, 0), endTime);
    if (!fromSlider) slider.value = String(replay.time);
    $('clock').textContent = fmtTime(replay.time);
    selectEpoch(epochAt(replay.time));
    const w = windowAt(replay.time);
    D.bodies.forEach((b, i) => {
      const p = w >= 0 ? bodyPosition(b, replay.time) : null;
      bodyDots[i].setAttribute('visibility', p ? 'visible' : 'hidden');
      if (p && b.footprint) bodyDots[i].setAttribute('points', boxPoints(b, p, replay.time));
      else if (p) { bodyDots[i].setAttribute('cx', X(p[0])); bodyDots[i].setAttribute('cy', Y(p[1])); }
      if (zoneDots[i]) {
        const on = p && reversingAt(b, replay.time);
        zoneDots[i].setAttribute('visibility', on ? 'visible' : 'hidden');
        const a = b.footprint[0] / 2;
        if (on) zoneDots[i].setAttribute('points', boxPoints(b, p, replay.time, -a - b.reversing_zone, -a));
      }
    });
    drawMachines(replay.time, w >= 0);
    trips.forEach((tr, i) => {
      const st = workerState(i, replay.time);
      if (!st && !workerShown[i]) return;
      workerShown[i] = !!st;
      workerDots[i].setAttribute('visibility', st ? 'visible' : 'hidden');
      if (!st) return;
      const p = st.p;
      workerDots[i].setAttribute('cx', X(p[0]));
      workerDots[i].setAttribute('cy', Y(p[1]));
      workerDots[i].setAttribute('class', st.stop ? 'worker stopped' : 'worker');
    });
    // Touch only the markers whose state changes: a month holds thousands.
    markers.forEach((m) => {
      const on = m.c[3] - 2 <= replay.time && replay.time <= m.c[4] + 2;
      if (on === m.on) return;
      m.on = on;
      m.e.setAttribute('class', (m.c[2] ? 'marker residual' : 'marker') + (on ? ' flash' : ''));
      m.e.setAttribute('r', on ? markR * 2.2 : markR);
    });
    $('replay-info').textContent = w >= 0
      ? 'replay window ' + (w + 1) + ' of ' + D.windows.length + ' (' + fmtTime(D.windows[w][0]) + ' to ' + fmtTime(D.windows[w][1]) + ')'
      : 'between replay windows: equipment motion is embedded only around the embedded trips (see the note at the top)';
    drawNowLines();
  }
  function nextWindowStart(t) {
    const w = D.windows.find((x) => x[0] > t + 1e-6);
    return w ? w[0] : null;
  }
  slider.addEventListener('input', () => setTime(Number(slider.value), true));
  $('next-window').addEventListener('click', () => { const n = nextWindowStart(replay.time); if (n !== null) setTime(n); });
  function frame(now) {
    if (!replay.playing) return;
    const dt = Math.min(0.25, (now - replay.last) / 1000);
    replay.last = now;
    let t = replay.time + dt * Number($('speed').value);
    // Skip the gaps between replay windows so a month-long project stays watchable.
    if (windowAt(t) < 0) { const n = nextWindowStart(t); t = n === null ? endTime : n; }
    setTime(t);
    if (replay.time >= endTime) { togglePlay(false); return; }
    requestAnimationFrame(frame);
  }
  function togglePlay(on) {
    replay.playing = on;
    $('play').textContent = on ? 'Pause' : 'Play';
    if (on) { replay.last = performance.now(); requestAnimationFrame(frame); }
  }
  $('play').addEventListener('click', () => togglePlay(!replay.playing));

  // ---- trips: list and (s, t) diagram --------------------------------------
  const rows = [];
  const tbody = document.querySelector('#trips tbody');
  trips.forEach((t, i) => {
    const tr = document.createElement('tr');
    tr.setAttribute('data-trip', String(i));
    [t.index, t.worker, fmtTime(t.depart), t.status, round(t.wait, 1), t.naive_conflicts + ' / ' + t.residual_conflicts]
      .forEach((v) => { const td = document.createElement('td'); td.textContent = String(v); tr.appendChild(td); });
    tr.addEventListener('click', () => selectTrip(i));
    tbody.appendChild(tr);
    rows.push(tr);
  });
  function highlightPath() {
    const key = selectedTrip >= 0 ? tripPathKey[selectedTrip] : null;
    layer.paths.querySelectorAll('path').forEach((p) => {
      p.setAttribute('class', key !== null && tripPathKey[Number(p.getAttribute('data-trip'))] === key ? 'path selected' : 'path');
    });
  }
  function selectTrip(i) {
    selectedTrip = i;
    rows.forEach((r, j) => r.classList.toggle('selected', j === i));
    setTime(trips[i].depart);
    highlightPath();
    drawSt(i);
  }
  function drawSt(i) {
    const svg = $('st'), t = trips[i];
    clear(svg);
    const W = 820, H = 440, L = 60, R = 20, T = 14, Bm = 40;
    svg.setAttribute('viewBox', '0 0 ' + W + ' ' + H);
    $('st-title').textContent = '(s, t) diagram of trip #' + t.index + ': ' + t.worker + ', departs ' + fmtTime(t.depart) +
      ', ' + t.status + (t.reason ? ' (' + t.reason + ')' : '') + ', waits ' + round(t.wait, 1) + ' s';
    if (!t.st || t.path.length < 2) { text(svg, L, H / 2, 'no path: nothing to draw', { class: 'tick' }); return; }
    const sMax = Math.max(t.length, 1e-6), t0 = t.depart, t1 = Math.max(t.st.t_max, t0 + 1);
    const sx = (s) => round(L + (W - L - R) * s / sMax, 2), ty = (v) => round(H - Bm - (H - T - Bm) * (v - t0) / (t1 - t0), 2);
    niceTicks(0, sMax, 8).forEach((v) => {
      el('line', { class: 'grid', x1: sx(v), x2: sx(v), y1: T, y2: H - Bm }, svg);
      text(svg, sx(v), H - Bm + 14, String(v), { class: 'tick', 'text-anchor': 'middle' });
    });
    niceTicks(0, t1 - t0, 6).forEach((v) => {
      el('line', { class: 'grid', x1: L, x2: W - R, y1: ty(t0 + v), y2: ty(t0 + v) }, svg);
      text(svg, L - 6, ty(t0 + v) + 4, String(v), { class: 'tick', 'text-anchor': 'end' });
    });
    text(svg, (L + W - R) / 2, H - 6, 's: distance along the path (' + D.unit + ')', { class: 'tick', 'text-anchor': 'middle' });
    text(svg, 14, (T + H - Bm) / 2, 't - depart (s)', { class: 'tick', 'text-anchor': 'middle', transform: 'rotate(-90 14 ' + (T + H - Bm) / 2 + ')' });
    const regions = el('g', { class: 'regions' }, svg);
    t.st.pieces.forEach((p) => {
      const pts = [];
      for (let k = 0; k + 1 < p.st.length; k += 2) pts.push(sx(p.st[k]) + ',' + ty(p.st[k + 1]));
      const e = el('polygon', { class: 'region', points: pts.join(' ') }, regions);
      el('title', {}, e).textContent = 'forbidden by ' + bodyName(p.body);
    });
    el('line', { class: 'naive', x1: sx(0), y1: ty(t0), x2: sx(t.length), y2: ty(t0 + t.length / t.st.speed) }, svg);
    if (t.trajectory.length >= 6) {
      const e = el('polyline', { class: 'plan', points: trajectorySt(t).map((v) => sx(v[0]) + ',' + ty(v[1])).join(' ') }, svg);
      el('title', {}, e).textContent = 'executed plan (chosen of ' + t.alternatives + ' candidate' +
        (t.alternatives === 1 ? '' : 's') + '), arrives ' + fmtTime(t.arrive);
    }
    el('rect', { class: 'axis', x: L, y: T, width: W - L - R, height: H - T - Bm }, svg);
  }

  // ---- charts ----------------------------------------------------------------
  const CW = 1000, CL = 150, CR = 20;
  const cx = (t) => round(CL + (CW - CL - CR) * t / endTime, 2);
  function timeAxis(svg, top, bottom) {
    timeTicks(0, endTime, 8).forEach((v) => {
      el('line', { class: 'grid', x1: cx(v), x2: cx(v), y1: top, y2: bottom }, svg);
      text(svg, cx(v), bottom + 14, fmtTime(v), { class: 'tick', 'text-anchor': 'middle' });
    });
  }
  function nowLine(svg, top, bottom) {
    const l = el('line', { class: 'now', x1: 0, x2: 0, y1: top, y2: bottom }, svg);
    nowLines.push(l);
  }
  const nowLines = [];
  function drawNowLines() {
    nowLines.forEach((l) => { l.setAttribute('x1', cx(replay.time)); l.setAttribute('x2', cx(replay.time)); });
  }
  function drawGantt() {
    const svg = $('gantt'), rowH = 22, top = 8, n = D.activities.length, bottom = top + Math.max(n, 1) * rowH;
    svg.setAttribute('viewBox', '0 0 ' + CW + ' ' + (bottom + 24));
    timeAxis(svg, top, bottom);
    D.epochs.forEach((e) => el('line', { class: 'grid', x1: cx(e.start), x2: cx(e.start), y1: top, y2: bottom, 'stroke-dasharray': '3 3' }, svg));
    D.activities.forEach((a, i) => {
      const y = top + i * rowH;
      text(svg, CL - 8, y + rowH * 0.65, a.id, { class: 'tick', 'text-anchor': 'end' });
      if (!a.started) return;
      const r = el('rect', { class: a.finished ? 'bar gantt' : 'bar gantt unfinished', x: cx(a.start), y: y + 4,
        width: Math.max(1, cx(a.finish) - cx(a.start)), height: rowH - 8 }, svg);
      el('title', {}, r).textContent = a.id + ': ' + fmtTime(a.start) + ' to ' + fmtTime(a.finish) + (a.cycles ? ', ' + a.cycles + ' cycles' : '') +
        (a.down_time ? ', ' + fmtTime(a.down_time) + ' of unit time in repair' : '');
    });
    nowLine(svg, top, bottom);
  }
  // Naive-walk and executed-plan conflicts side by side in each time bin,
  // both from the baseline: the two kinds are compared, never summed.
  function drawConflictChart() {
    const svg = $('conflict-chart'), h = D.conflict_histogram, top = 24, bottom = 176;
    svg.setAttribute('viewBox', '0 0 ' + CW + ' ' + (bottom + 24));
    const peak = Math.max(1, ...h.naive, ...h.residual);
    const y = (v) => round(bottom - (bottom - top) * v / peak, 2);
    timeAxis(svg, top, bottom);
    niceTicks(0, peak, 4).filter((v) => Number.isInteger(v)).forEach((v) => text(svg, CL - 8, y(v) + 4, String(v), { class: 'tick', 'text-anchor': 'end' }));
    text(svg, 8, top + 12, 'conflicts per ' + fmtTime(h.bin_width), { class: 'tick' });
    [['naive', 'naive walk'], ['residual', 'executed plan']].forEach((k, i) => {
      const lx = CL + 10 + i * 130;
      el('rect', { class: 'bar ' + k[0] + ' key', x: lx, y: 6, width: 12, height: 10 }, svg);
      text(svg, lx + 16, 15, k[1], { class: 'tick' });
    });
    h.naive.forEach((v, i) => {
      const x0 = cx(i * h.bin_width), x1 = cx((i + 1) * h.bin_width), half = Math.max(0.5, (x1 - x0 - 1) / 2);
      const r = h.residual[i];
      const bar = (kind, n, x) => {
        const b = el('rect', { class: 'bar ' + kind, x: round(x, 2), y: y(n), width: round(half, 2), height: round(bottom - y(n), 2) }, svg);
        el('title', {}, b).textContent = n + (kind === 'naive' ? ' on naive walks' : ' in executed plans') + ' from ' +
          fmtTime(i * h.bin_width) + ' to ' + fmtTime((i + 1) * h.bin_width);
      };
      if (v) bar('naive', v, x0);
      if (r) bar('residual', r, x0 + half);
    });
    el('line', { class: 'axis', x1: CL, x2: CW - CR, y1: bottom, y2: bottom }, svg);
    nowLine(svg, top, bottom);
  }
  function drawWaitChart() {
    const svg = $('wait-chart'), rowH = 24, top = 8, n = D.workers.length, bottom = top + Math.max(n, 1) * rowH;
    svg.setAttribute('viewBox', '0 0 ' + CW + ' ' + (bottom + 24));
    const peak = Math.max(1, ...D.workers.map((w) => w.total_wait));
    const wx = (v) => round(CL + (CW - CL - CR - 220) * v / peak, 2);
    niceTicks(0, peak, 6).forEach((v) => {
      el('line', { class: 'grid', x1: wx(v), x2: wx(v), y1: top, y2: bottom }, svg);
      text(svg, wx(v), bottom + 14, v + ' s', { class: 'tick', 'text-anchor': 'middle' });
    });
    D.workers.forEach((w, i) => {
      const yy = top + i * rowH;
      text(svg, CL - 8, yy + rowH * 0.65, w.id, { class: 'tick', 'text-anchor': 'end' });
      el('rect', { class: 'bar wait', x: CL, y: yy + 4, width: Math.max(0.5, wx(w.total_wait) - CL), height: rowH - 8 }, svg);
      text(svg, wx(w.total_wait) + 6, yy + rowH * 0.65, round(w.total_wait, 1) + ' s in ' + w.trips + ' trips (mean ' +
        round(w.mean_wait, 1) + ' s; ' + w.naive_conflicts + ' naive / ' + w.residual_conflicts + ' residual conflicts)', { class: 'tick' });
    });
  }

  drawGantt();
  drawConflictChart();
  drawWaitChart();
  selectEpoch(0);
  setTime(D.windows.length ? D.windows[0][0] : 0);
  const initMs = performance.now() - began;

  // ---- self-test (browser test) ----------------------------------------------
  function fire(node, type) { node.dispatchEvent(new MouseEvent(type, { bubbles: true, cancelable: true })); }
  function slideTo(t) { slider.value = String(t); slider.dispatchEvent(new Event('input', { bubbles: true })); }
  // Two times in one window at which some body stands at different places.
  function movingSample() {
    for (let b = 0; b < D.bodies.length; b++) {
      const k = D.bodies[b].knots;
      for (let i = 0; i + 5 < k.length; i += 3) {
        const moved = Math.hypot(k[i + 4] - k[i + 1], k[i + 5] - k[i + 2]);
        if (k[i + 3] > k[i] && moved > 1e-3 && windowAt(k[i]) >= 0 && windowAt(k[i]) === windowAt(k[i + 3])) {
          return { body: b, ta: k[i], tb: k[i + 3] };
        }
      }
    }
    return null;
  }
  // Every machine is drawn in its windows and its parts turn: between two
  // knots of one window whose angles differ, the drawn rotation follows the
  // interpolated angle; a crane's load is hidden while the hook is empty.
  function machinesSelftest() {
    return machines.every((m, mi) => {
      const k = m.knots, v = machineViews[mi];
      for (let i = 0; i + 7 < k.length; i += 4) {
        if (k[i + 4] > k[i] && k[i + 5] !== k[i + 1] && windowAt(k[i]) >= 0 && windowAt(k[i]) === windowAt(k[i + 4])) {
          const part = v.parts.find((q) => !q.p.on_hook || k[i + 3] === 1);
          if (!part) continue;
          const angleAt = (f) => {
            slideTo(k[i] + f * (k[i + 4] - k[i]));
            const tr = /rotate\(([-0-9.e]+) /.exec(part.e.getAttribute('transform') || '');
            return v.g.getAttribute('visibility') === 'visible' && part.e.getAttribute('visibility') !== 'hidden' && tr ? -Number(tr[1]) : NaN;
          };
          const a1 = angleAt(0.25), a3 = angleAt(0.75);
          const want = (f) => k[i + 1] + f * (k[i + 5] - k[i + 1]);
          if (!(Math.abs(a1 - want(0.25)) < 0.02 && Math.abs(a3 - want(0.75)) < 0.02)) return false;
          const empty = m.kind === 'crane' ? k.findIndex((x, j) => j % 4 === 3 && x === 0 && j + 1 < k.length &&
            k[j + 1] > k[j - 3] && windowAt(k[j - 3]) >= 0 && windowAt(k[j - 3]) === windowAt(k[j + 1])) : -1;
          if (empty >= 0) {
            slideTo(0.5 * (k[empty - 3] + k[empty + 1]));
            if (v.parts.some((q) => q.p.on_hook && q.e.getAttribute('visibility') !== 'hidden')) return false;
          }
          return true;
        }
      }
      return false;  // no swing in any window: nothing was shown turning
    });
  }
  function selftest() {
    const r = {};
    const ep0 = D.epochs[0];
    r.map = layer.boundary.querySelector('polygon') !== null &&
      layer.obstacles.querySelectorAll('polygon.obstacle:not(.absent)').length === (ep0 ? ep0.present.length : D.site.obstacles.length) &&
      layer.obstacles.querySelectorAll('text').length === D.site.obstacles.length &&
      (!D.layouts.length || !D.layouts[0].roadmap || D.layouts[0].roadmap.edges.length === 0 ||
        (layer.roadmap.querySelector('path') || { getAttribute: () => '' }).getAttribute('d').length > 0);
    r.epochs = epochSelect.options.length === D.epochs.length;
    if (D.epochs.length > 1) {
      epochSelect.value = '1';
      epochSelect.dispatchEvent(new Event('change'));
      r.epoch_switch = layer.obstacles.querySelectorAll('polygon.obstacle:not(.absent)').length === D.epochs[1].present.length;
      epochSelect.value = '0';
      epochSelect.dispatchEvent(new Event('change'));
    }
    const mv = movingSample();
    if (mv) {
      slideTo(mv.ta);
      const a = [bodyDots[mv.body].getAttribute('cx'), bodyDots[mv.body].getAttribute('cy')];
      const va = bodyDots[mv.body].getAttribute('visibility');
      slideTo(mv.tb);
      const b = [bodyDots[mv.body].getAttribute('cx'), bodyDots[mv.body].getAttribute('cy')];
      r.replay = va === 'visible' && (a[0] !== b[0] || a[1] !== b[1]) && $('clock').textContent === fmtTime(mv.tb);
    } else {
      r.replay = D.bodies.every((b) => b.machine !== undefined);  // machines' parts: r.machines
    }
    const walker = trips.findIndex((t) => t.path.length >= 2 && t.trajectory.length >= 6);
    if (walker >= 0) {
      const t = trips[walker], end = t.trajectory[t.trajectory.length - 3];
      slideTo(t.depart + 0.25 * (end - t.depart));
      const p1 = workerDots[walker].getAttribute('cx') + ',' + workerDots[walker].getAttribute('cy');
      const vis = workerDots[walker].getAttribute('visibility');
      slideTo(t.depart + 0.75 * (end - t.depart));
      const p2 = workerDots[walker].getAttribute('cx') + ',' + workerDots[walker].getAttribute('cy');
      r.worker_walks = vis === 'visible' && p1 !== p2;
      fire(rows[walker], 'click');
      r.trip_click = $('st').querySelector('polyline.plan') !== null && $('st-title').textContent.indexOf('#' + t.index) >= 0 &&
        rows[walker].classList.contains('selected');
      r.st_regions = $('st').querySelectorAll('polygon.region').length === t.st.pieces.length;
      const onMap = layer.paths.querySelector('path');
      if (onMap) {
        $('st').innerHTML = '';
        fire(onMap, 'click');
        r.map_click = $('st').querySelector('polyline.plan') !== null;
      }
    }
    r.gantt = $('gantt').querySelectorAll('rect.gantt').length === D.activities.filter((a) => a.started).length;
    r.charts = $('wait-chart').querySelectorAll('rect.wait').length === D.workers.length &&
      $('conflict-chart').querySelectorAll('rect.bar:not(.key)').length > 0 === (D.conflict_histogram.naive.concat(D.conflict_histogram.residual).some((v) => v > 0));
    // The two kinds of conflicts stand side by side on the baseline, never stacked.
    r.conflicts_by_kind = Array.from($('conflict-chart').querySelectorAll('rect.bar:not(.key)')).every((b) =>
      Math.abs(Number(b.getAttribute('y')) + Number(b.getAttribute('height')) - 176) < 0.01);
    if (machines.length) r.machines = machinesSelftest();
    r.thinning_note = ($('thinning') || { textContent: '' }).textContent.indexOf('tolerance') >= 0;
    const ok = Object.keys(r).every((k) => r[k] === true);
    // Cost of one replay frame (setTime) over the windows: a figure for docs, not a check.
    const frames = 300, t0 = performance.now();
    for (let k = 0; k < frames; k++) {
      const w = D.windows[k % D.windows.length];
      setTime(w[0] + (w[1] - w[0]) * ((k * 0.37) % 1));
    }
    const info = { init_ms: round(initMs, 1), frame_ms: round((performance.now() - t0) / frames, 3), bodies: D.bodies.length,
      trips: trips.length, markers: markers.length };
    const out = $('selftest-result');
    out.textContent = 'SELFTEST ' + (ok ? 'PASS' : 'FAIL') + ' ' + JSON.stringify(r) + ' info ' + JSON.stringify(info);
    out.hidden = false;
  }
  const wanted = /[?&]trip=(\d+)/.exec(location.search);
  if (wanted) {
    const i = trips.findIndex((t) => t.index === Number(wanted[1]));
    if (i >= 0) selectTrip(i);
  }
  // ?t=SECONDS: open the replay at that time (screenshots, links).
  const at = /[?&]t=([0-9]+(?:\.[0-9]+)?)/.exec(location.search);
  if (at) setTime(Number(at[1]));
  if (/[?&]selftest=1\b/.test(location.search) || location.hash === '#selftest') {
    try { selftest(); } catch (e) { $('selftest-result').textContent = 'SELFTEST FAIL exception ' + e; $('selftest-result').hidden = false; }
  }
})();
