// The report's script (vanilla JavaScript, no library; after common.js,
// whose RH it uses): reads the run's
// data from the #report-data element, moves the network and the plots'
// cursors to the step k of the slider, and draws the plots in SVG.
// The network's edges and agents are in the page already; a step sets
// each edge's data-status (the style sheet draws each status) and each
// agent's data-x and fill, on the colour scale of agent_color in Rust
// (color.rs): viridis from the anchors data.scale.anchors, the same
// interpolation and rounding, over the run's smallest to largest state;
// and it draws the step's link clusters again, as clusters_svg in Rust
// (html.rs) draws those of step 0.
(function () {
  "use strict";
  var D = JSON.parse(document.getElementById("report-data").textContent);
  var finite = RH.finite, el = RH.el, fmt = RH.fmt, ticks = RH.ticks, rgb = RH.rgb;
  var STATUS = ["up", "recovered", "normal", "strong"];
  var K = D.status.length;
  var slider = document.getElementById("step");
  var shown = document.getElementById("k");
  var play = document.getElementById("play");
  var edgeEls = document.querySelectorAll("#network [data-edge]");
  var agentEls = document.querySelectorAll("#network [data-agent]");
  var clustersEl = document.getElementById("clusters");
  var clusterLayer = document.getElementById("link-clusters");
  var haloR = clusterLayer ? clusterLayer.getAttribute("data-r") : "0";
  // Each agent's centre, as the page places it; each edge's two agents (0-based).
  var centre = Array.prototype.map.call(agentEls, function (a) {
    return [a.getAttribute("cx"), a.getAttribute("cy")];
  });
  var ends = D.edges.map(function (label) {
    return label.split("-").map(function (v) {
      return Number(v) - 1;
    });
  });
  var charts = [];



  // agent_rgb in Rust: viridis at t = (x - min) / (max - min), clamped
  // (1/2 when min = max); the missing colour for a state that is not a number.
  function color(x) {
    var s = D.scale;
    if (!finite(x)) {
      return rgb(s.missing);
    }
    return RH.viridis(s.anchors, s.max > s.min ? (x - s.min) / (s.max - s.min) : 0.5);
  }



  function clusterText(c) {
    if (!c) {
      return "";
    }
    var sets = c.map(function (g) {
      return "{" + g.join(",") + "}";
    });
    return c.length + (c.length === 1 ? " component: " : " components: ") + sets.join(" ");
  }

  // The halos of the link clusters of step k: for each cluster of two or
  // more agents, a g.cluster in the next tint with a disc per agent and a
  // band per edge of G^D_k between two of its agents.
  function drawClusters(k) {
    if (!clusterLayer) {
      return;
    }
    var codes = D.status[k] || "";
    var tints = D.scale.tints;
    var member = [];
    var frag = document.createDocumentFragment();
    var drawn = 0;
    (D.clusters[k] || []).forEach(function (c) {
      if (c.length < 2) {
        return;
      }
      var tint = rgb(tints[drawn % tints.length]);
      drawn += 1;
      var g = el("g", { class: "cluster", "data-agents": c.join(" "), fill: tint, stroke: tint }, frag);
      c.forEach(function (a) {
        member[a - 1] = g;
        el("circle", { cx: centre[a - 1][0], cy: centre[a - 1][1], r: haloR }, g);
      });
    });
    ends.forEach(function (p, e) {
      var code = codes.charAt(e);
      var g = member[p[0]];
      if ((code === "0" || code === "1") && g && g === member[p[1]]) {
        var a = centre[p[0]], b = centre[p[1]];
        el("line", { x1: a[0], y1: a[1], x2: b[0], y2: b[1] }, g);
      }
    });
    clusterLayer.textContent = "";
    clusterLayer.appendChild(frag);
  }

  function show(k) {
    k = Math.max(0, Math.min(Math.max(K - 1, 0), k | 0));
    slider.value = String(k);
    shown.textContent = String(k);
    var codes = D.status[k] || "";
    for (var e = 0; e < edgeEls.length; e++) {
      edgeEls[e].setAttribute("data-status", STATUS[Number(codes.charAt(e)) || 0]);
    }
    var x = D.x[k] || [];
    for (var i = 0; i < agentEls.length; i++) {
      var a = agentEls[i];
      var v = x[i];
      var text = finite(v) ? String(v) : "NaN";
      a.setAttribute("data-x", text);
      a.setAttribute("fill", color(v));
      var title = a.querySelector("title");
      if (title) {
        title.textContent = "agent " + (i + 1) + ": x = " + text;
      }
    }
    clustersEl.textContent = clusterText(D.clusters[k]);
    drawClusters(k);
    charts.forEach(function (c) {
      c.cursor(k);
    });
  }


  // A line chart in the svg of id `id`: spec.series lists {name, color,
  // pts: [[k, v], ...], dots}, spec.bars lists brackets {k, lo, hi, color};
  // x runs over 0..spec.xmax, y over the data (or spec.ymin..spec.ymax).
  function chart(id, spec) {
    var svg = document.getElementById(id);
    if (!svg) {
      return;
    }
    var W = 640, H = 250, L = 64, R = 14, T = 10, B = 36;
    svg.setAttribute("viewBox", "0 0 " + W + " " + H);
    var values = [];
    spec.series.forEach(function (s) {
      s.pts.forEach(function (p) {
        if (finite(p[1])) {
          values.push(p[1]);
        }
      });
    });
    (spec.bars || []).forEach(function (b) {
      [b.lo, b.hi].forEach(function (v) {
        if (finite(v)) {
          values.push(v);
        }
      });
    });
    var lo = spec.ymin !== undefined ? spec.ymin : Math.min.apply(null, values.length ? values : [0]);
    var hi = spec.ymax !== undefined ? spec.ymax : Math.max.apply(null, values.length ? values : [1]);
    if (!(hi > lo)) {
      var pad = Math.abs(lo) > 0 ? Math.abs(lo) * 0.1 : 1;
      lo -= pad;
      hi += pad;
    } else if (spec.ymin === undefined) {
      var margin = (hi - lo) * 0.05;
      lo -= margin;
      hi += margin;
    }
    var xmax = Math.max(spec.xmax, 1);
    function sx(k) {
      return L + ((W - L - R) * k) / xmax;
    }
    function sy(v) {
      return T + ((H - T - B) * (hi - v)) / (hi - lo);
    }
    ticks(lo, hi, 5).forEach(function (t) {
      el("line", { class: "grid", x1: L, x2: W - R, y1: sy(t), y2: sy(t) }, svg);
      el("text", { x: L - 6, y: sy(t) + 4, "text-anchor": "end" }, svg).textContent = fmt(t);
    });
    ticks(0, xmax, 10).forEach(function (t) {
      if (Math.round(t) === t) {
        el("line", { class: "axis", x1: sx(t), x2: sx(t), y1: H - B, y2: H - B + 4 }, svg);
        el("text", { x: sx(t), y: H - B + 16, "text-anchor": "middle" }, svg).textContent = String(t);
      }
    });
    el("line", { class: "axis", x1: L, x2: L, y1: T, y2: H - B }, svg);
    el("line", { class: "axis", x1: L, x2: W - R, y1: H - B, y2: H - B }, svg);
    el("text", { x: (L + W - R) / 2, y: H - 4, "text-anchor": "middle" }, svg).textContent = "time step k";
    (spec.bars || []).forEach(function (b) {
      if (finite(b.lo) && finite(b.hi)) {
        var x = sx(b.k);
        var style = { stroke: b.color, "stroke-width": 2 };
        el("line", Object.assign({ x1: x, x2: x, y1: sy(b.lo), y2: sy(b.hi) }, style), svg);
        el("line", Object.assign({ x1: x - 5, x2: x + 5, y1: sy(b.lo), y2: sy(b.lo) }, style), svg);
        el("line", Object.assign({ x1: x - 5, x2: x + 5, y1: sy(b.hi), y2: sy(b.hi) }, style), svg);
        el("title", {}, svg.lastChild).textContent = "game at k = " + b.k + ": [" + fmt(b.lo) + ", " + fmt(b.hi) + "]";
      }
    });
    spec.series.forEach(function (s) {
      var d = "";
      var pen = false;
      s.pts.forEach(function (p) {
        if (finite(p[1])) {
          d += (pen ? "L" : "M") + sx(p[0]).toFixed(1) + " " + sy(p[1]).toFixed(1);
          pen = true;
        } else {
          pen = false;
        }
      });
      if (d) {
        var path = el("path", { class: "series", d: d, stroke: s.color }, svg);
        el("title", {}, path).textContent = s.name;
      }
      if (s.dots) {
        s.pts.forEach(function (p) {
          if (finite(p[1])) {
            var c = el("circle", { cx: sx(p[0]), cy: sy(p[1]), r: 3, fill: s.color }, svg);
            el("title", {}, c).textContent = s.name + " at k = " + p[0] + ": " + fmt(p[1]);
          }
        });
      }
    });
    var cursor = el("line", { class: "cursor", x1: sx(0), x2: sx(0), y1: T, y2: H - B }, svg);
    svg.addEventListener("click", function (ev) {
      var r = svg.getBoundingClientRect();
      if (r.width > 0) {
        var px = ((ev.clientX - r.left) / r.width) * W;
        show(Math.round(((px - L) / (W - L - R)) * xmax));
      }
    });
    var legend = document.getElementById(id + "-legend");
    if (legend && spec.legend) {
      spec.legend.forEach(function (item) {
        var span = document.createElement("span");
        span.style.setProperty("--c", item.color);
        span.textContent = item.name;
        legend.appendChild(span);
      });
    }
    charts.push({
      cursor: function (k) {
        cursor.setAttribute("x1", sx(k));
        cursor.setAttribute("x2", sx(k));
      },
    });
  }

  var palette = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22"];
  var steps = D.x.length - 1;
  var first = D.x[0] || [];
  var states = [];
  for (var i = 0; i < D.n; i++) {
    states.push({
      name: "agent " + (i + 1),
      color: color(first[i]),
      pts: D.x.map(function (row, k) {
        return [k, row[i]];
      }),
    });
  }
  chart("plot-states", {
    series: states,
    xmax: steps,
    legend: D.n <= 12 ? states.map(function (s) { return { name: s.name + " (colour of x_i[0])", color: s.color }; }) : null,
  });

  function perStep(values) {
    return values.map(function (v, k) {
      return [k, v];
    });
  }
  var energy = [
    { name: "attacker e_A[k]", color: "#d62728", pts: perStep(D.ea), dots: K <= 60 },
    { name: "defender e_D[k]", color: "#1f77b4", pts: perStep(D.ed), dots: K <= 60 },
  ];
  chart("plot-energy", { series: energy, xmax: Math.max(K - 1, steps), legend: energy });

  var games = [];
  var bars = [];
  var legend = [];
  [undefined, "attacker", "defender"].forEach(function (player, p) {
    var mine = D.games.filter(function (g) {
      return g.player === player;
    });
    if (!mine.length) {
      return;
    }
    var name = player ? player + "'s game" : "game value U^A";
    var c = ["#333", "#d62728", "#1f77b4"][p];
    var pts = mine.map(function (g) {
      return [g.k, finite(g.v) ? g.v : finite(g.lo) && finite(g.hi) ? (g.lo + g.hi) / 2 : NaN];
    });
    games.push({ name: name, color: c, pts: pts, dots: mine.some(function (g) { return finite(g.v); }) });
    mine.forEach(function (g) {
      if (finite(g.lo) || finite(g.hi)) {
        bars.push({ k: g.k, lo: g.lo, hi: g.hi, color: c });
      }
    });
    legend.push({ name: bars.length ? name + " (bracket [L, U], midpoint joined)" : name, color: c });
  });
  chart("plot-games", { series: games, bars: bars, xmax: Math.max(K - 1, steps), legend: legend });

  if (D.beliefs.length) {
    var beliefs = D.beliefs.map(function (b, j) {
      return { name: b.label, color: palette[j % palette.length], pts: perStep(b.p), dots: K <= 60 };
    });
    chart("plot-beliefs", { series: beliefs, xmax: Math.max(K - 1, steps), ymin: 0, ymax: 1, legend: beliefs });
  }

  var timer = null;
  function stop() {
    if (timer !== null) {
      clearInterval(timer);
      timer = null;
    }
    play.textContent = "play";
  }
  play.addEventListener("click", function () {
    if (timer !== null) {
      stop();
      return;
    }
    if (Number(slider.value) >= K - 1) {
      show(0);
    }
    play.textContent = "pause";
    timer = setInterval(function () {
      var k = Number(slider.value) + 1;
      if (k > K - 1) {
        stop();
      } else {
        show(k);
      }
    }, 700);
  });
  slider.addEventListener("input", function () {
    stop();
    show(Number(slider.value));
  });
  // A page opened as report.html#k=5 starts at step 5.
  var start = /(?:^#|&)k=(\d+)/.exec(window.location.hash);
  show(start ? Number(start[1]) : 0);
})();
