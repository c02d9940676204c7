// swarmform replay viewer: plays the runs embedded in this page (script.swarmform-run, format
// "swarmform-replay-1") on canvases, in sync. No network, no library.
(function () {
  'use strict';
  var errors = [];
  window.addEventListener('error', function (e) { errors.push(String(e.message)); });

  var COLORS = { agent: '#56b4e9', entered: '#009e73', informed: '#e69f00', failed: '#d55e00', cell: '#d8d8d8',
    obstacle: '#000000', moving: '#e8830f', unknown: 'rgba(120,120,120,0.3)', path: '#3070ff', oldPath: 'rgba(48,112,255,0.3)', start: '#1a9e1a', goal: '#d02020', trail: '31,95,191' };
  var TRAIL_S = 2.0;          // trail length, seconds
  var TRAIL_BUCKETS = 6;      // alpha steps of a trail
  var MAX_TRAILS = 400;       // agents with a trail (evenly chosen) above this many
  var DOT_AGENTS = 5000;      // above: agents drawn as squares (fast), below: discs to scale

  function bytes(b64) {
    var bin = atob(b64), u = new Uint8Array(bin.length);
    for (var i = 0; i < bin.length; i++) u[i] = bin.charCodeAt(i);
    return u;
  }

  function decodeRun(d) {
    var raw = bytes(d.pos), q = d.quant, k, m;
    var xy = new Float32Array(raw.length / 2);
    if (new Uint8Array(new Uint16Array([1]).buffer)[0] === 1) {  // little-endian: read the int16s in place
      var s16 = new Int16Array(raw.buffer, 0, xy.length);
      for (k = 0, m = xy.length; k < m; k += 2) { xy[k] = q.cx + s16[k] * q.step; xy[k + 1] = q.cy + s16[k + 1] * q.step; }
    } else {
      var view = new DataView(raw.buffer);
      for (k = 0, m = xy.length; k < m; k += 2) {
        xy[k] = q.cx + view.getInt16(2 * k, true) * q.step;
        xy[k + 1] = q.cy + view.getInt16(2 * k + 2, true) * q.step;
      }
    }
    d.xy = xy;
    d.frames = d.t.length;
    d.enteredBits = bytes(d.entered);
    d.informedBits = bytes(d.informed);
    // Per agent: the time it failed (Infinity: never) and whether it vanished (then it is not drawn).
    d.failedAt = new Float64Array(d.n).fill(Infinity);
    d.vanishes = new Uint8Array(d.n);
    (d.failed || []).forEach(function (f) {
      if (f.agent < d.n && f.t < d.failedAt[f.agent]) { d.failedAt[f.agent] = f.t; d.vanishes[f.agent] = f.kind === 'vanish' ? 1 : 0; }
    });
    // Dynamic runs: each moving obstacle's pose per frame (anchor x, y and theta, int16), each timed one's
    // presence per frame (bits), and the adopted plans with their times.
    d.dynObstacles = (d.obstacles || []).map(function (o) {
      if (o.pose) {
        var rawPose = bytes(o.pose), dv = new DataView(rawPose.buffer);
        o.xyt = new Float32Array(rawPose.length / 2);
        for (var j = 0; j < o.xyt.length; j += 3) {
          o.xyt[j] = q.cx + dv.getInt16(2 * j, true) * q.step;
          o.xyt[j + 1] = q.cy + dv.getInt16(2 * j + 2, true) * q.step;
          o.xyt[j + 2] = dv.getInt16(2 * j + 4, true) * d.theta_step;
        }
      }
      if (o.present) o.presentBits = bytes(o.present);
      return o;
    });
    d.stride = Math.ceil(d.n / 8);
    d.trailAgents = [];
    var every = Math.max(1, Math.ceil(d.n / MAX_TRAILS));
    for (var i = 0; i < d.n; i += every) d.trailAgents.push(i);
    return d;
  }

  var runs = Array.prototype.map.call(document.querySelectorAll('script.swarmform-run'), function (e) {
    return decodeRun(JSON.parse(e.textContent));
  });
  if (!runs.length) throw new Error('no run data in this page');
  // The figures' palette and agent colours come with the data (report/plot.h), so page and figures agree.
  var PALETTE = runs[0].palette || ['#0072b2', '#e69f00', '#009e73', '#d55e00', '#cc79a7', '#56b4e9', '#000000', '#f0e442'];
  if (runs[0].colors) Object.keys(runs[0].colors).forEach(function (k) { COLORS[k] = runs[0].colors[k]; });
  [['blue', COLORS.agent], ['green', COLORS.entered]].forEach(function (sw) {
    Array.prototype.forEach.call(document.querySelectorAll('.sw.' + sw[0]), function (e) { e.style.background = sw[1]; });
  });
  Array.prototype.forEach.call(document.querySelectorAll('.sw.ring'), function (e) { e.style.borderColor = COLORS.informed; });
  var t0 = Infinity, t1 = -Infinity;
  runs.forEach(function (r) { t0 = Math.min(t0, r.t[0]); t1 = Math.max(t1, r.t[r.frames - 1]); });
  var state = { t: t0, playing: false, speed: 1, zoom: 1, panX: 0, panY: 0, follow: false, last: 0 };

  // Where time t falls in a run: frame k with t[k] <= t < t[k+1] and the fraction towards k+1.
  function locate(r, t) {
    var lo = 0, hi = r.frames - 1;
    if (t <= r.t[0]) return { k: 0, f: 0 };
    if (t >= r.t[hi]) return { k: hi, f: 0 };
    while (hi - lo > 1) { var mid = (lo + hi) >> 1; if (r.t[mid] <= t) lo = mid; else hi = mid; }
    return { k: lo, f: (t - r.t[lo]) / (r.t[lo + 1] - r.t[lo]) };
  }
  function agentAt(r, loc, i) {
    var a = 2 * (loc.k * r.n + i);
    var x = r.xy[a], y = r.xy[a + 1];
    if (loc.f > 0) { var b = a + 2 * r.n; x += (r.xy[b] - x) * loc.f; y += (r.xy[b + 1] - y) * loc.f; }
    return [x, y];
  }
  function bit(bits, offset, i) { return (bits[offset + (i >> 3)] >> (i & 7)) & 1; }
  // A dynamic obstacle at a frame: [anchor x, anchor y, theta] (between frames: interpolated) and
  // whether it is there.
  function obstaclePose(o, loc) {
    if (!o.xyt) return [o.anchor[0], o.anchor[1], 0];
    var a = 3 * loc.k, x = o.xyt[a], y = o.xyt[a + 1], th = o.xyt[a + 2];
    if (loc.f > 0 && a + 5 < o.xyt.length) {
      var dth = o.xyt[a + 5] - th;
      dth -= 2 * Math.PI * Math.round(dth / (2 * Math.PI));
      x += (o.xyt[a + 3] - x) * loc.f; y += (o.xyt[a + 4] - y) * loc.f; th += dth * loc.f;
    }
    return [x, y, th];
  }
  function obstaclePresent(o, loc) { return o.presentBits ? bit(o.presentBits, 0, loc.k) === 1 : true; }
  // The adopted plan the swarm follows at time t: the last one started by then (-1: none).
  function planAt(r, t) {
    var k = -1;
    (r.plans || []).forEach(function (p, i) { if (p.t <= t) k = i; });
    return k;
  }

  // ---- layout ----
  var views = document.getElementById('views');
  var note = [];
  runs.forEach(function (r) {
    var fig = document.createElement('figure');
    var cap = document.createElement('figcaption');
    cap.textContent = r.title + ' \u2014 ' + r.subtitle;
    var c = document.createElement('canvas');
    c.className = 'map';
    fig.appendChild(c); fig.appendChild(cap); views.appendChild(fig);
    r.canvas = c; r.ctx = c.getContext('2d');
    if (r.decimation > 1)
      note.push(r.name + ': decimated in time for size, 1 in ' + r.decimation + ' recorded frames shown (' +
                r.frames + ' of ' + r.recorded_frames + ')');
  });
  document.getElementById('note').textContent = note.join('; ');
  // dynamic runs: the legend's keys for moving and unknown obstacles and earlier plans, when there are any
  function anyRun(f) { return runs.some(f); }
  document.getElementById('legend-moving').hidden = !anyRun(function (r) { return r.dynObstacles.some(function (o) { return !!o.xyt; }); });
  document.getElementById('legend-unknown').hidden = !anyRun(function (r) { return r.dynObstacles.some(function (o) { return !o.known; }); });
  document.getElementById('legend-plans').hidden = !anyRun(function (r) { return r.plans && r.plans.length > 1; });
  var b = runs[0].bounds, bw = Math.max(b[2] - b[0], 1e-3), bh = Math.max(b[3] - b[1], 1e-3);
  // The maps share the window's width and most of its height (the metrics strip and controls below);
  // MARGIN leaves room for the axes' tick labels.
  var MARGIN = { l: 52, r: 14, t: 12, b: 40 };
  function sizeCanvases() {
    var nr = runs.length, availW = Math.max(300, (window.innerWidth || 900) - 40);
    var availH = Math.max(300, (window.innerHeight || 800) - 150);  // title, controls and legend
    var m = document.getElementById('metrics');
    // Landscape: the maps as tall as the window, the metrics beside them when that leaves room.
    var h = availH, w = Math.floor((h - MARGIN.t - MARGIN.b) * bw / bh) + MARGIN.l + MARGIN.r;
    var wmax = Math.floor((availW - 10 * (nr - 1)) / nr);
    if (w > wmax) { w = wmax; h = Math.floor((w - MARGIN.l - MARGIN.r) * bh / bw) + MARGIN.t + MARGIN.b; }
    var side = availW - (nr * w + 10 * (nr - 1)) - 12;
    if (side >= 380) {
      m.width = side; m.height = Math.min(h, 420);
    } else {
      // Portrait or several runs: the metrics below, the maps what is left of the height.
      var hmax = Math.max(300, availH - 270);
      if (h > hmax) { h = hmax; w = Math.max(200, Math.floor((h - MARGIN.t - MARGIN.b) * bw / bh) + MARGIN.l + MARGIN.r); }
      m.width = Math.max(600, Math.min(availW, nr * w + 10 * (nr - 1))); m.height = 260;
    }
    runs.forEach(function (r) { r.canvas.width = w; r.canvas.height = h; });
  }
  sizeCanvases();

  // World -> canvas: scale s pixels per metre, y up.
  function transform(c) {
    var aw = c.width - MARGIN.l - MARGIN.r, ah = c.height - MARGIN.t - MARGIN.b;
    var s = Math.min(aw / bw, ah / bh) * state.zoom;
    var cx = b[0] + bw / 2 + state.panX, cy = b[1] + bh / 2 + state.panY;
    return { s: s, ox: MARGIN.l + aw / 2 - cx * s, oy: MARGIN.t + ah / 2 + cy * s };
  }
  // 1, 2 or 5 times a power of ten near x.
  function niceStep(x) {
    var e = Math.pow(10, Math.floor(Math.log10(x))), f = x / e;
    return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * e;
  }
  // Axes in metres along the visible map's left and bottom edges, and a scale bar.
  function drawAxes(g, c, T) {
    var xa = (MARGIN.l - T.ox) / T.s, xb = (c.width - MARGIN.r - T.ox) / T.s;
    var ya = (T.oy - (c.height - MARGIN.b)) / T.s, yb = (T.oy - MARGIN.t) / T.s;
    var step = niceStep(Math.max(xb - xa, yb - ya) / 6), v;
    g.fillStyle = '#fff';
    g.fillRect(0, 0, MARGIN.l, c.height); g.fillRect(0, c.height - MARGIN.b, c.width, MARGIN.b);
    g.strokeStyle = '#444'; g.lineWidth = 1; g.fillStyle = '#222'; g.font = '12px sans-serif';
    g.strokeRect(MARGIN.l, MARGIN.t, c.width - MARGIN.l - MARGIN.r, c.height - MARGIN.t - MARGIN.b);
    g.textAlign = 'center';
    for (v = Math.ceil(xa / step) * step; v <= xb + 1e-9; v += step) {
      var X = px(T, v);
      g.beginPath(); g.moveTo(X, c.height - MARGIN.b); g.lineTo(X, c.height - MARGIN.b + 5); g.stroke();
      g.fillText(String(+v.toPrecision(6)), X, c.height - MARGIN.b + 17);
    }
    g.fillText('x (m)', MARGIN.l + (c.width - MARGIN.l - MARGIN.r) / 2, c.height - 6);
    g.textAlign = 'right';
    for (v = Math.ceil(ya / step) * step; v <= yb + 1e-9; v += step) {
      var Y = py(T, v);
      g.beginPath(); g.moveTo(MARGIN.l - 5, Y); g.lineTo(MARGIN.l, Y); g.stroke();
      g.fillText(String(+v.toPrecision(6)), MARGIN.l - 7, Y + 4);
    }
    g.save(); g.translate(12, MARGIN.t + (c.height - MARGIN.t - MARGIN.b) / 2); g.rotate(-Math.PI / 2);
    g.textAlign = 'center'; g.fillText('y (m)', 0, 0); g.restore();
    // scale bar: a nice length near a fifth of the visible width, bottom right inside the map
    var len = niceStep((xb - xa) / 5), x1 = c.width - MARGIN.r - 14, x0 = x1 - len * T.s, y0 = c.height - MARGIN.b - 14;
    g.fillStyle = 'rgba(255,255,255,0.85)'; g.fillRect(x0 - 8, y0 - 20, x1 - x0 + 16, 28);
    g.strokeStyle = '#000'; g.lineWidth = 3;
    g.beginPath(); g.moveTo(x0, y0); g.lineTo(x1, y0); g.stroke();
    g.lineWidth = 1.5; g.beginPath(); g.moveTo(x0, y0 - 5); g.lineTo(x0, y0 + 4); g.moveTo(x1, y0 - 5); g.lineTo(x1, y0 + 4); g.stroke();
    g.fillStyle = '#000'; g.textAlign = 'center'; g.fillText(String(+len.toPrecision(6)) + ' m', (x0 + x1) / 2, y0 - 8);
    g.textAlign = 'left';
  }
  function px(T, x) { return T.ox + x * T.s; }
  function py(T, y) { return T.oy - y * T.s; }

  function drawRun(r) {
    var c = r.canvas, g = r.ctx, loc = locate(r, state.t), i, p;
    if (state.follow) {
      var sx = 0, sy = 0;
      for (i = 0; i < r.n; i++) { p = agentAt(r, loc, i); sx += p[0]; sy += p[1]; }
      if (r.n && r === runs[0]) { state.panX = sx / r.n - (b[0] + bw / 2); state.panY = sy / r.n - (b[1] + bh / 2); }
    }
    var T = transform(c);
    r.view = T;
    g.setTransform(1, 0, 0, 1, 0, 0);
    g.fillStyle = '#ffffff'; g.fillRect(0, 0, c.width, c.height);
    g.strokeStyle = '#999'; g.lineWidth = 1;
    g.strokeRect(px(T, b[0]), py(T, b[3]), bw * T.s, bh * T.s);
    // shape cells at this frame's formation pose (the cells are given at the final pose r.pose)
    var cellX = function (x, y) { return px(T, x); }, cellY = function (x, y) { return py(T, y); };
    if (r.frame_pose) {
      var fp = 3 * loc.k, dth = r.frame_pose[fp + 2] - r.pose[2], cs = Math.cos(dth), sn = Math.sin(dth);
      var fx = r.frame_pose[fp], fy = r.frame_pose[fp + 1];
      cellX = function (x, y) { return px(T, fx + cs * (x - r.pose[0]) - sn * (y - r.pose[1])); };
      cellY = function (x, y) { return py(T, fy + sn * (x - r.pose[0]) + cs * (y - r.pose[1])); };
    }
    g.fillStyle = COLORS.cell;
    g.beginPath();
    r.cells.forEach(function (q) {
      g.moveTo(cellX(q[0], q[1]), cellY(q[0], q[1])); g.lineTo(cellX(q[2], q[3]), cellY(q[2], q[3]));
      g.lineTo(cellX(q[4], q[5]), cellY(q[4], q[5])); g.lineTo(cellX(q[6], q[7]), cellY(q[6], q[7])); g.closePath();
    });
    g.fill();
    // obstacles
    g.fillStyle = COLORS.obstacle;
    r.polygons.forEach(function (poly) {
      g.beginPath();
      poly.forEach(function (v, j) { if (j) g.lineTo(px(T, v[0]), py(T, v[1])); else g.moveTo(px(T, v[0]), py(T, v[1])); });
      g.closePath(); g.fill();
    });
    r.circles.forEach(function (o) {
      if (o[2] > 0) { g.beginPath(); g.arc(px(T, o[0]), py(T, o[1]), o[2] * T.s, 0, 2 * Math.PI); g.fill(); }
      else { var h = Math.max(2, r.point_size * T.s) / 2; g.fillRect(px(T, o[0]) - h, py(T, o[1]) - h, 2 * h, 2 * h); }
    });
    // planned path (dynamic runs: the plan followed now bold, earlier ones faded), start, goal
    if (r.plans) {
      var cur = planAt(r, state.t);
      r.planShown = cur;
      for (var pi = 0; pi <= cur; pi++) {
        g.strokeStyle = pi === cur ? COLORS.path : COLORS.oldPath; g.lineWidth = pi === cur ? 2.5 : 1.2;
        g.beginPath();
        r.plans[pi].path.forEach(function (v, j) { if (j) g.lineTo(px(T, v[0]), py(T, v[1])); else g.moveTo(px(T, v[0]), py(T, v[1])); });
        g.stroke();
      }
    } else if (r.path.length) {
      g.strokeStyle = COLORS.path; g.lineWidth = 2; g.beginPath();
      r.path.forEach(function (v, j) { if (j) g.lineTo(px(T, v[0]), py(T, v[1])); else g.moveTo(px(T, v[0]), py(T, v[1])); });
      g.stroke();
    }
    // moving, timed and unknown obstacles at this frame's pose, over the path (dynamic runs): moving ones orange,
    // unknown ones dashed until an agent discovers them, absent ones not drawn
    r.obstacleDrawn = [];
    r.dynObstacles.forEach(function (o) {
      if (!obstaclePresent(o, loc)) { r.obstacleDrawn.push(null); return; }
      var P = obstaclePose(o, loc), cs = Math.cos(P[2]), sn = Math.sin(P[2]);
      var X = function (v) { return px(T, P[0] + cs * (v[0] - o.anchor[0]) - sn * (v[1] - o.anchor[1])); };
      var Y = function (v) { return py(T, P[1] + sn * (v[0] - o.anchor[0]) + cs * (v[1] - o.anchor[1])); };
      g.beginPath();
      o.polygons.forEach(function (poly) {
        poly.forEach(function (v, j) { if (j) g.lineTo(X(v), Y(v)); else g.moveTo(X(v), Y(v)); });
        g.closePath();
      });
      o.circles.forEach(function (ci) {
        var cx = X(ci), cy = Y(ci);
        if (ci[2] > 0) { g.moveTo(cx + ci[2] * T.s, cy); g.arc(cx, cy, ci[2] * T.s, 0, 2 * Math.PI); }
        else { var h = Math.max(2, r.point_size * T.s) / 2; g.rect(cx - h, cy - h, 2 * h, 2 * h); }
      });
      var hidden = !o.known && !(o.discovered !== undefined && state.t >= o.discovered);
      if (hidden) {
        g.fillStyle = COLORS.unknown; g.fill();
        g.strokeStyle = COLORS.obstacle; g.lineWidth = 1.5; g.setLineDash([6, 4]); g.stroke(); g.setLineDash([]);
      } else {
        g.fillStyle = o.xyt ? COLORS.moving : COLORS.obstacle; g.fill();
      }
      r.obstacleDrawn.push([px(T, P[0]), py(T, P[1])]);
    });
    [[r.start, COLORS.start, 'start'], [r.goal, COLORS.goal, 'goal']].forEach(function (sg) {
      var X = px(T, sg[0][0]), Y = py(T, sg[0][1]);
      g.fillStyle = sg[1]; g.strokeStyle = '#000'; g.lineWidth = 1; g.beginPath(); g.arc(X, Y, 6, 0, 2 * Math.PI); g.fill(); g.stroke();
      g.fillStyle = '#000'; g.font = 'bold 12px sans-serif'; g.fillText(sg[2], X + 9, Y - 7);
    });
    // fading trails: the last TRAIL_S seconds, older segments lighter
    var kFirst = locate(r, state.t - TRAIL_S).k;
    if (loc.k > kFirst) {
      g.lineWidth = 1;
      for (var bucket = 0; bucket < TRAIL_BUCKETS; bucket++) {
        var kb0 = kFirst + Math.floor((loc.k - kFirst) * bucket / TRAIL_BUCKETS);
        var kb1 = kFirst + Math.floor((loc.k - kFirst) * (bucket + 1) / TRAIL_BUCKETS);
        if (kb1 <= kb0) continue;
        g.strokeStyle = 'rgba(' + COLORS.trail + ',' + (0.08 + 0.5 * (bucket + 1) / TRAIL_BUCKETS).toFixed(3) + ')';
        g.beginPath();
        r.trailAgents.forEach(function (a) {
          for (var k = kb0; k <= kb1; k++) {
            var o = 2 * (k * r.n + a), X = px(T, r.xy[o]), Y = py(T, r.xy[o + 1]);
            if (k === kb0) g.moveTo(X, Y); else g.lineTo(X, Y);
          }
        });
        g.stroke();
      }
    }
    // agents: to scale (at least 2 px), green once entered at this frame's formation pose (the
    // metrics' rule), a vermillion cross once failed (a vanished agent is not drawn), an orange ring
    // when informed
    var rad = Math.max(2, r.body_radius * T.s), eo = loc.k * r.stride;
    r.enteredDrawn = 0;
    r.drawn = new Float32Array(2 * r.n).fill(NaN);
    var groups = [[COLORS.agent, 0], [COLORS.entered, 1], [COLORS.failed, 2]];
    var agentClass = function (j) {
      if (state.t >= r.failedAt[j]) return r.vanishes[j] ? -1 : 2;
      return bit(r.enteredBits, eo, j);
    };
    groups.forEach(function (grp) {
      g.fillStyle = grp[0]; g.beginPath();
      for (var j = 0; j < r.n; j++) {
        if (agentClass(j) !== grp[1]) continue;
        var q = agentAt(r, loc, j), X = px(T, q[0]), Y = py(T, q[1]);
        r.drawn[2 * j] = X; r.drawn[2 * j + 1] = Y;
        if (grp[1] === 1) r.enteredDrawn++;
        if (r.n > DOT_AGENTS) g.rect(X - rad, Y - rad, 2 * rad, 2 * rad);
        else { g.moveTo(X + rad, Y); g.arc(X, Y, rad, 0, 2 * Math.PI); }
      }
      g.fill();
    });
    if (r.n <= DOT_AGENTS) {
      var ring = rad + Math.max(1.5, rad / 3);
      g.strokeStyle = COLORS.informed; g.lineWidth = Math.max(1.5, rad / 2.5); g.beginPath();
      for (var j2 = 0; j2 < r.n; j2++) {
        if (!bit(r.informedBits, 0, j2) || isNaN(r.drawn[2 * j2])) continue;
        g.moveTo(r.drawn[2 * j2] + ring, r.drawn[2 * j2 + 1]);
        g.arc(r.drawn[2 * j2], r.drawn[2 * j2 + 1], ring, 0, 2 * Math.PI);
      }
      g.stroke();
    }
    // failed agents: a cross over the disc, readable at any zoom
    var cross = Math.max(4, rad * 1.3);
    g.strokeStyle = '#000'; g.lineWidth = 1.5; g.beginPath();
    for (var j3 = 0; j3 < r.n; j3++) {
      if (state.t < r.failedAt[j3] || r.vanishes[j3] || isNaN(r.drawn[2 * j3])) continue;
      var fx = r.drawn[2 * j3], fy = r.drawn[2 * j3 + 1];
      g.moveTo(fx - cross, fy - cross); g.lineTo(fx + cross, fy + cross); g.moveTo(fx - cross, fy + cross); g.lineTo(fx + cross, fy - cross);
    }
    g.stroke();
    drawAxes(g, c, T);
    g.fillStyle = '#222'; g.font = '14px sans-serif';
    g.fillText('t = ' + state.t.toFixed(2) + ' s   entered ' + r.enteredDrawn + ' / ' + r.n, MARGIN.l + 8, MARGIN.t + 18);
  }

  // ---- metrics plot with a cursor ----
  var mc = document.getElementById('metrics'), mg = mc.getContext('2d');
  var DASHES = [[], [6, 3], [2, 2], [8, 2, 2, 2]];
  // Line colours as in fig_metrics: the rate panel's series take the palette in order, the own-scale
  // panel's continue after them.
  function lineColour(r, s) {
    var rates = r.metrics.series.filter(function (x) { return x.panel === 'rates'; });
    var own = r.metrics.series.filter(function (x) { return x.panel === 'own'; });
    var k = s.panel === 'rates' ? rates.indexOf(s) : rates.length + own.indexOf(s);
    return PALETTE[k % PALETTE.length];
  }
  function drawMetrics() {
    var W = mc.width, H = mc.height, L = 50, R = 150, pw = W - L - R;
    mg.setTransform(1, 0, 0, 1, 0, 0);
    mg.fillStyle = '#fff'; mg.fillRect(0, 0, W, H);
    var panels = [{ key: 'rates', top: 10, h: (H - 40) * 0.6 }, { key: 'own', top: 20 + (H - 40) * 0.6, h: (H - 40) * 0.4 }];
    function X(t) { return L + (t - t0) / Math.max(t1 - t0, 1e-9) * pw; }
    panels.forEach(function (pn) {
      var lo = 0, hi = 1;
      if (pn.key === 'own') {
        hi = -Infinity; lo = Infinity;
        runs.forEach(function (r) { r.metrics.series.forEach(function (s) {
          if (s.panel === 'own') s.values.forEach(function (v) { hi = Math.max(hi, v); lo = Math.min(lo, v); });
        }); });
        if (!isFinite(hi)) { lo = 0; hi = 1; }
        lo = Math.min(lo, 0); if (hi <= lo) hi = lo + 1;
      }
      mg.strokeStyle = '#999'; mg.lineWidth = 1; mg.setLineDash([]);
      mg.strokeRect(L, pn.top, pw, pn.h);
      mg.fillStyle = '#444'; mg.font = '11px sans-serif';
      mg.fillText(String(+hi.toPrecision(3)), 4, pn.top + 10); mg.fillText(String(+lo.toPrecision(3)), 4, pn.top + pn.h);
      var row = 0;
      runs.forEach(function (r, ri) {
        r.metrics.series.forEach(function (s) {
          if (s.panel !== pn.key) return;
          mg.strokeStyle = lineColour(r, s); mg.setLineDash(DASHES[ri % DASHES.length]); mg.lineWidth = 1.5;
          mg.beginPath();
          s.values.forEach(function (v, k) {
            var x = X(r.metrics.t[k]), y = pn.top + pn.h - (v - lo) / (hi - lo) * pn.h;
            if (k) mg.lineTo(x, y); else mg.moveTo(x, y);
          });
          mg.stroke();
          mg.setLineDash([]); mg.fillStyle = mg.strokeStyle;
          mg.fillText(s.label + (s.unit ? ' (' + s.unit + ')' : '') + (runs.length > 1 ? ' [' + (ri + 1) + ']' : ''),
                      L + pw + 8, pn.top + 12 + 13 * row++);
        });
      });
    });
    mg.fillStyle = '#444'; mg.fillText(t0.toFixed(1) + ' s', L, H - 6); mg.fillText(t1.toFixed(1) + ' s', L + pw - 30, H - 6);
    mg.strokeStyle = '#d02020'; mg.lineWidth = 1.5; mg.setLineDash([]);
    mg.beginPath(); mg.moveTo(X(state.t), 4); mg.lineTo(X(state.t), H - 16); mg.stroke();
  }

  // ---- controls ----
  var slider = document.getElementById('slider'), timeLabel = document.getElementById('time');
  var playButton = document.getElementById('play');
  slider.min = t0; slider.max = t1; slider.step = Math.max((t1 - t0) / 10000, 1e-4);
  function draw() {
    runs.forEach(drawRun);
    drawMetrics();
    slider.value = state.t;
    timeLabel.textContent = 't = ' + state.t.toFixed(2) + ' s';
    playButton.innerHTML = state.playing ? '&#10074;&#10074; pause' : '&#9654; play';
  }
  function setTime(t) { state.t = Math.min(t1, Math.max(t0, +t || 0)); draw(); }
  function remember() {
    if (history.replaceState) history.replaceState(null, '', '#t=' + state.t.toFixed(2) + (selftestWanted() ? '&selftest' : ''));
  }
  function tick() {
    if (!state.playing) return;
    var now = performance.now();
    state.t += (now - state.last) / 1000 * state.speed;
    state.last = now;
    if (state.t >= t1) { state.t = t1; state.playing = false; remember(); }
    draw();
    if (state.playing) setTimeout(tick, 16);
  }
  function play(on) {
    state.playing = on;
    if (on) { if (state.t >= t1) state.t = t0; state.last = performance.now(); setTimeout(tick, 16); }
    else remember();
    draw();
  }
  function stepFrame(dir) {
    var r = runs[0], loc = locate(r, state.t), k = loc.k + (dir > 0 ? 1 : (loc.f > 0 ? 0 : -1));
    state.playing = false;
    setTime(r.t[Math.max(0, Math.min(r.frames - 1, k))]);
    remember();
  }
  function zoomBy(f) { state.zoom = Math.min(200, Math.max(0.2, state.zoom * f)); draw(); }
  playButton.onclick = function () { play(!state.playing); };
  document.getElementById('back').onclick = function () { stepFrame(-1); };
  document.getElementById('fwd').onclick = function () { stepFrame(1); };
  document.getElementById('speed').onchange = function (e) { state.speed = +e.target.value; };
  slider.oninput = function () { state.playing = false; setTime(+slider.value); };
  slider.onchange = remember;
  document.getElementById('zoomin').onclick = function () { zoomBy(1.25); };
  document.getElementById('zoomout').onclick = function () { zoomBy(0.8); };
  document.getElementById('reset').onclick = function () { state.zoom = 1; state.panX = state.panY = 0; draw(); };
  var followBox = document.getElementById('follow');
  followBox.onchange = function () { state.follow = followBox.checked; draw(); };
  document.addEventListener('keydown', function (e) {
    if (e.target.tagName === 'INPUT' && e.target.type !== 'checkbox') return;
    if (e.key === ' ') { play(!state.playing); e.preventDefault(); }
    else if (e.key === 'ArrowRight') stepFrame(1);
    else if (e.key === 'ArrowLeft') stepFrame(-1);
    else if (e.key === '+' || e.key === '=') zoomBy(1.25);
    else if (e.key === '-') zoomBy(0.8);
    else if (e.key === '0') document.getElementById('reset').onclick();
    else if (e.key === 'f') { followBox.checked = !followBox.checked; followBox.onchange(); }
  });
  runs.forEach(function (r) {
    var c = r.canvas, drag = null;
    c.addEventListener('mousedown', function (e) { drag = [e.clientX, e.clientY]; });
    window.addEventListener('mouseup', function () { drag = null; });
    window.addEventListener('mousemove', function (e) {
      if (!drag || !r.view) return;
      state.panX -= (e.clientX - drag[0]) / r.view.s; state.panY += (e.clientY - drag[1]) / r.view.s;
      drag = [e.clientX, e.clientY]; draw();
    });
    c.addEventListener('wheel', function (e) { e.preventDefault(); zoomBy(e.deltaY < 0 ? 1.15 : 1 / 1.15); }, { passive: false });
  });

  // ---- the URL fragment: #t=10.5 (and &selftest) ----
  function fragment() {
    var out = {};
    location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
      var p = kv.split('='); if (p[0]) out[p[0]] = p.length > 1 ? decodeURIComponent(p[1]) : '';
    });
    return out;
  }
  function selftestWanted() { return 'selftest' in fragment(); }
  window.addEventListener('hashchange', function () { var f = fragment(); if ('t' in f) setTime(parseFloat(f.t)); });
  var start = fragment();
  setTime('t' in start ? parseFloat(start.t) : t0);
  var loadMs = performance.now();

  // ---- self-test (#selftest): results as JSON in #selftest-result, read by the CI test ----
  window.swarmformReplay = { runs: runs, state: state, setTime: setTime, play: play, draw: draw, locate: locate,
    planAt: planAt, obstaclePose: obstaclePose };
  function pixelsOf(r) { return r.ctx.getImageData(0, 0, r.canvas.width, r.canvas.height).data; }
  function publish(out) {
    out.errors = errors;
    var pre = document.getElementById('selftest-result');
    pre.textContent = JSON.stringify(out);
    pre.hidden = false;
    document.title = 'selftest done';
  }
  function selftest() {
    if ('loadonly' in start) {  // only how long loading took (large pages); the DOM dump without the data
      Array.prototype.forEach.call(document.querySelectorAll('script.swarmform-run'), function (e) { e.remove(); });
      publish({ load_ms: loadMs, n: runs[0].n, runs: runs.length, frames: runs[0].frames, decimation: runs[0].decimation });
      return;
    }
    var r = runs[0], at = "at" in start ? parseFloat(start.at) : Math.min(20, t1), out = { load_ms: loadMs, n: r.n, runs: runs.length,
      frames: r.frames, decimation: r.decimation, t_range: [t0, t1] };
    setTime(t0); var a = pixelsOf(r), drawn0 = r.obstacleDrawn.slice(), plan0 = r.planShown;
    setTime(at); var c = pixelsOf(r), drawn1 = r.obstacleDrawn.slice(), plan1 = r.planShown;
    // dynamic runs: where each moving / timed / unknown obstacle's anchor is drawn at t0 and at `at`,
    // the colour there, and the plan shown at both times
    if (r.plans) out.plan_shown = [plan0, plan1];
    if (r.dynObstacles.length) {
      var rgbAt = function (img, p) {
        if (!p) return null;
        var o = 4 * (Math.round(p[1]) * r.canvas.width + Math.round(p[0]));
        return [img[o], img[o + 1], img[o + 2]];
      };
      out.obstacles = r.dynObstacles.map(function (o, oi) {
        return { name: o.name, moves: !!o.xyt, at0: drawn0[oi], at1: drawn1[oi], rgb0: rgbAt(a, drawn0[oi]),
                 rgb1: rgbAt(c, drawn1[oi]), rgb1_at0: rgbAt(c, drawn0[oi]) };
      });
    }
    // pixels that differ inside the box around the agents' drawn positions at both times
    var minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
    [t0, at].forEach(function (t) {
      var loc = locate(r, t), T = transform(r.canvas);
      for (var i = 0; i < r.n; i++) {
        var p = agentAt(r, loc, i), X = px(T, p[0]), Y = py(T, p[1]);
        minX = Math.min(minX, X); maxX = Math.max(maxX, X); minY = Math.min(minY, Y); maxY = Math.max(maxY, Y);
      }
    });
    var W = r.canvas.width, H = r.canvas.height, diff = 0, x0 = Math.max(0, Math.floor(minX) - 3),
      x1 = Math.min(W - 1, Math.ceil(maxX) + 3), y0 = Math.max(0, Math.floor(minY) - 3), y1 = Math.min(H - 1, Math.ceil(maxY) + 3);
    for (var y = y0; y <= y1; y++) for (var x = x0; x <= x1; x++) {
      var o = 4 * (y * W + x);
      if (a[o] !== c[o] || a[o + 1] !== c[o + 1] || a[o + 2] !== c[o + 2]) diff++;
    }
    out.diff_pixels = diff;
    out.agent_box = [x0, y0, x1, y1];
    // where each of the first agents is drawn at `at`, the view transform and the colour there
    setTime(at);
    out.at = state.t;
    out.view = r.view;
    // the agents drawn "entered" at `at` and the frame they come from (its recorded time)
    out.entered_drawn = r.enteredDrawn;
    out.frame_t = r.t[locate(r, state.t).k];
    out.canvas = [W, H];
    out.agents = [];
    for (var i = 0; i < Math.min(r.n, 5); i++) {
      var X = Math.round(r.drawn[2 * i]), Y = Math.round(r.drawn[2 * i + 1]), q = 4 * (Y * W + X);
      out.agents.push({ i: i, px: r.drawn[2 * i], py: r.drawn[2 * i + 1], rgb: [c[q], c[q + 1], c[q + 2]] });
    }
    // play advances time
    setTime(t0);
    out.play_from = state.t;
    play(true);
    setTimeout(function () {
      out.play_to = state.t;
      out.playing = state.playing;
      play(false);
      publish(out);
    }, 500);
  }
  if (selftestWanted()) selftest();
})();
