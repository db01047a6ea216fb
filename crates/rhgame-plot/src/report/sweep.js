// The sweep report's script (vanilla JavaScript, no library; after
// common.js, whose RH it uses): reads the
// aggregate from the #sweep-data element and draws, for the result column
// of #column, a line of its mean over the axis of #x with a band of +-1 std,
// or with a second axis in #x2 a heatmap of the mean on the viridis scale
// (the anchors of color.rs's VIRIDIS, interpolated linearly in RGB as
// there). The axes neither chosen nor determined by the chosen ones (and
// the other fixed ones) are fixed at the value of a selector each. Every
// point or cell carries data-point (aggregate.csv's point) and data-value
// (its mean, as String(mean) writes it: the shortest text that reads back
// as the same number).
(function () {
  "use strict";
  var D = JSON.parse(document.getElementById("sweep-data").textContent);
  var finite = RH.finite, el = RH.el, short = RH.fmt;
  // The heatmap's colour at t in [0, 1]; round ticks, about five.
  function viridis(t) {
    return RH.viridis(D.viridis, t);
  }
  function ticks(lo, hi) {
    return RH.ticks(lo, hi, 5);
  }
  var W = 900, H = 520;
  var columnSel = document.getElementById("column");
  var xSel = document.getElementById("x");
  var x2Sel = document.getElementById("x2");
  var fixedEl = document.getElementById("fixed");
  var plot = document.getElementById("plot");
  var tooltip = document.getElementById("tooltip");
  var linksEl = document.getElementById("case-links");
  var linksNote = document.getElementById("links-note");
  var caption = document.getElementById("caption");
  // The value each fixed axis is fixed at, by axis name.
  var fixedValues = {};
  var byPoint = {};
  D.points.forEach(function (p) {
    byPoint[p.point] = p;
  });

  function number(v) {
    return v === null ? NaN : v;
  }


  function axisIndex(name) {
    for (var i = 0; i < D.axes.length; i++) {
      if (D.axes[i].name === name) {
        return i;
      }
    }
    return -1;
  }

  function resultIndex(name) {
    for (var i = 0; i < D.results.length; i++) {
      if (D.results[i].name === name) {
        return i;
      }
    }
    return 0;
  }

  // True when the values of axis col follow from those of the axes `by`.
  function determined(by, col) {
    var seen = {};
    return D.points.every(function (p) {
      var key = JSON.stringify(by.map(function (b) {
        return p.values[b];
      }));
      if (!Object.prototype.hasOwnProperty.call(seen, key)) {
        seen[key] = p.values[col];
      }
      return seen[key] === p.values[col];
    });
  }

  function isNumber(text) {
    return text.trim() !== "" && isFinite(Number(text));
  }

  // The distinct values of axis i among points, ordered as numbers when
  // they all are, else in the order of the sweep.
  function distinct(points, i) {
    var out = [];
    points.forEach(function (p) {
      if (out.indexOf(p.values[i]) < 0) {
        out.push(p.values[i]);
      }
    });
    if (out.every(isNumber)) {
      out.sort(function (a, b) {
        return Number(a) - Number(b);
      });
    }
    return out;
  }

  // The axes to fix for axes x and x2 (x2 < 0: none): each other axis
  // that the chosen ones and the axes fixed before it do not determine.
  function fixedAxes(x, x2) {
    var by = x2 < 0 ? [x] : [x, x2];
    var fixed = [];
    D.axes.forEach(function (_, i) {
      if (by.indexOf(i) < 0 && !determined(by, i)) {
        fixed.push(i);
        by = by.concat([i]);
      }
    });
    return fixed;
  }





  function range(values) {
    var f = values.filter(finite);
    if (f.length === 0) {
      return [0, 1];
    }
    var lo = Math.min.apply(null, f), hi = Math.max.apply(null, f);
    if (lo === hi) {
      return [lo - 0.5, hi + 0.5];
    }
    return [lo, hi];
  }

  function describe(p) {
    return D.axes.map(function (a, i) {
      return a.name + " = " + p.values[i];
    }).join(", ");
  }

  // A link around `child` to the point's first case report, if it has one.
  function linked(p, parent) {
    if (p.reports.length === 0) {
      return parent;
    }
    var a = el("a", { href: p.reports[0].href, class: "case-link" }, parent);
    return a;
  }

  var M = { left: 80, right: 130, top: 16, bottom: 64 };

  function axisTitles(xText, yText) {
    el("text", { x: M.left + (W - M.left - M.right) / 2, y: H - 12, class: "title", "text-anchor": "middle" }, plot, xText);
    el("text", {
      x: 16, y: M.top + (H - M.top - M.bottom) / 2, class: "title", "text-anchor": "middle",
      transform: "rotate(-90 16 " + (M.top + (H - M.top - M.bottom) / 2) + ")"
    }, plot, yText);
  }

  function heatmap(points, x, x2, col) {
    var xs = distinct(points, x), ys = distinct(points, x2);
    var pw = W - M.left - M.right, ph = H - M.top - M.bottom;
    var cw = pw / Math.max(1, xs.length), ch = ph / Math.max(1, ys.length);
    var means = points.map(function (p) {
      return number(p.stats[col][0]);
    });
    var r = means.filter(finite);
    var lo = r.length ? Math.min.apply(null, r) : 0, hi = r.length ? Math.max.apply(null, r) : 1;
    var cells = el("g", { class: "cells" }, plot);
    points.forEach(function (p) {
      var mean = number(p.stats[col][0]);
      var ix = xs.indexOf(p.values[x]), iy = ys.indexOf(p.values[x2]);
      var t = hi > lo ? (mean - lo) / (hi - lo) : 0.5;
      var parent = linked(p, cells);
      el("rect", {
        class: p.reports.length ? "cell has-reports" : "cell",
        x: M.left + ix * cw, y: M.top + ph - (iy + 1) * ch, width: cw, height: ch,
        fill: finite(mean) ? viridis(t) : "rgb(200,200,200)",
        "data-point": p.point, "data-value": String(mean)
      }, parent);
    });
    var every = function (n) {
      return Math.max(1, Math.ceil(n / 12));
    };
    xs.forEach(function (v, i) {
      if (i % every(xs.length) === 0) {
        el("text", { x: M.left + (i + 0.5) * cw, y: M.top + ph + 16, "text-anchor": "middle" }, plot, v);
      }
    });
    ys.forEach(function (v, i) {
      if (i % every(ys.length) === 0) {
        el("text", { x: M.left - 6, y: M.top + ph - (i + 0.5) * ch, "text-anchor": "end", "dominant-baseline": "middle" }, plot, v);
      }
    });
    axisTitles(D.axes[x].label, D.axes[x2].label);
    // The colour bar.
    var defs = el("defs", {}, plot);
    var grad = el("linearGradient", { id: "viridis", x1: "0", y1: "1", x2: "0", y2: "0" }, defs);
    D.viridis.forEach(function (c, i) {
      el("stop", { offset: String(i / 8), "stop-color": "rgb(" + c.join(",") + ")" }, grad);
    });
    var bx = W - M.right + 24;
    el("rect", { id: "colorbar", x: bx, y: M.top, width: 18, height: ph, fill: "url(#viridis)", stroke: "#444" }, plot);
    el("text", { x: bx + 24, y: M.top + 8, class: "bar-max" }, plot, short(hi));
    el("text", { x: bx + 24, y: M.top + ph, class: "bar-min" }, plot, short(lo));
    el("text", {
      x: bx + 60, y: M.top + ph / 2, class: "title", "text-anchor": "middle",
      transform: "rotate(-90 " + (bx + 60) + " " + (M.top + ph / 2) + ")"
    }, plot, "mean " + D.results[col].name);
  }

  function lines(points, x, col) {
    var values = distinct(points, x);
    var numeric = values.every(isNumber);
    var at = function (p) {
      return numeric ? Number(p.values[x]) : values.indexOf(p.values[x]);
    };
    var sorted = points.slice().sort(function (a, b) {
      return at(a) - at(b);
    });
    var pw = W - M.left - M.right, ph = H - M.top - M.bottom;
    var xr = numeric ? range(sorted.map(at)) : [-0.5, values.length - 0.5];
    if (numeric) {
      var xpad = (xr[1] - xr[0]) * 0.03;
      xr = [xr[0] - xpad, xr[1] + xpad];
    }
    var bandValues = [];
    sorted.forEach(function (p) {
      var s = p.stats[col], mean = number(s[0]), std = number(s[1]);
      bandValues.push(mean, mean - (finite(std) ? std : 0), mean + (finite(std) ? std : 0));
    });
    var yr = range(bandValues);
    var pad = (yr[1] - yr[0]) * 0.05;
    yr = [yr[0] - pad, yr[1] + pad];
    var sx = function (v) {
      return M.left + (v - xr[0]) / (xr[1] - xr[0]) * pw;
    };
    var sy = function (v) {
      return M.top + ph - (v - yr[0]) / (yr[1] - yr[0]) * ph;
    };
    ticks(yr[0], yr[1]).forEach(function (t) {
      el("line", { class: "grid", x1: M.left, x2: M.left + pw, y1: sy(t), y2: sy(t) }, plot);
      el("text", { x: M.left - 6, y: sy(t), "text-anchor": "end", "dominant-baseline": "middle" }, plot, short(t));
    });
    if (numeric) {
      ticks(xr[0], xr[1]).forEach(function (t) {
        el("text", { x: sx(t), y: M.top + ph + 16, "text-anchor": "middle" }, plot, short(t));
      });
    } else {
      values.forEach(function (v, i) {
        el("text", { x: sx(i), y: M.top + ph + 16, "text-anchor": "middle" }, plot, v);
      });
    }
    el("rect", { class: "frame", x: M.left, y: M.top, width: pw, height: ph }, plot);
    var ok = sorted.filter(function (p) {
      return finite(number(p.stats[col][0]));
    });
    var upper = [], lower = [], line = [];
    ok.forEach(function (p) {
      var s = p.stats[col], mean = number(s[0]), std = finite(number(s[1])) ? number(s[1]) : 0;
      upper.push(sx(at(p)) + "," + sy(mean + std));
      lower.unshift(sx(at(p)) + "," + sy(mean - std));
      line.push(sx(at(p)) + "," + sy(mean));
    });
    if (ok.length > 0) {
      el("polygon", { class: "band", points: upper.concat(lower).join(" ") }, plot);
      el("polyline", { class: "mean", points: line.join(" ") }, plot);
    }
    var g = el("g", { class: "points" }, plot);
    sorted.forEach(function (p) {
      var mean = number(p.stats[col][0]);
      var parent = linked(p, g);
      el("circle", {
        class: p.reports.length ? "point has-reports" : "point",
        cx: sx(at(p)), cy: finite(mean) ? sy(mean) : M.top + ph, r: p.reports.length ? 6 : 4.5,
        "data-point": p.point, "data-value": String(mean)
      }, parent);
    });
    axisTitles(D.axes[x].label, "mean " + D.results[col].name + " +- 1 std");
  }

  function option(select, value, text) {
    var o = document.createElement("option");
    o.value = value;
    o.textContent = text;
    select.appendChild(o);
  }

  // Rebuilds the selectors of the fixed axes, keeping the values chosen.
  function fixedSelectors(fixed) {
    while (fixedEl.firstChild) {
      fixedEl.removeChild(fixedEl.firstChild);
    }
    fixed.forEach(function (i) {
      var name = D.axes[i].name;
      var values = distinct(D.points, i);
      if (values.indexOf(fixedValues[name]) < 0) {
        fixedValues[name] = values[0];
      }
      var label = document.createElement("label");
      label.textContent = name + " = ";
      var s = document.createElement("select");
      s.id = "fixed-" + i;
      s.setAttribute("data-axis", name);
      values.forEach(function (v) {
        option(s, v, v);
      });
      s.value = fixedValues[name];
      s.addEventListener("change", function () {
        fixedValues[name] = s.value;
        draw();
      });
      label.appendChild(s);
      fixedEl.appendChild(label);
    });
  }

  function caseLinks(points) {
    while (linksEl.firstChild) {
      linksEl.removeChild(linksEl.firstChild);
    }
    var with_ = points.filter(function (p) {
      return p.reports.length > 0;
    });
    var total = D.points.reduce(function (n, p) {
      return n + p.reports.length;
    }, 0);
    linksNote.textContent = with_.length > 0
      ? "A point or cell with case reports (outlined) opens its first on a click."
      : total > 0
        ? "No case report in this view; the sweep has " + total + " elsewhere."
        : "No case reports: rhgame sweep --case-reports CASES writes them.";
    with_.forEach(function (p) {
      var li = document.createElement("li");
      li.appendChild(document.createTextNode("point " + p.point + " (" + describe(p) + "): "));
      p.reports.forEach(function (r, k) {
        if (k > 0) {
          li.appendChild(document.createTextNode(", "));
        }
        var a = document.createElement("a");
        a.href = r.href;
        a.textContent = "case " + r.case;
        li.appendChild(a);
      });
      linksEl.appendChild(li);
    });
  }

  function draw() {
    var x = axisIndex(xSel.value);
    if (x < 0) {
      x = 0;
    }
    var x2 = x2Sel.value === "" ? -1 : axisIndex(x2Sel.value);
    if (x2 === x) {
      x2 = -1;
      x2Sel.value = "";
    }
    var col = resultIndex(columnSel.value);
    var fixed = fixedAxes(x, x2);
    fixedSelectors(fixed);
    var points = D.points.filter(function (p) {
      return fixed.every(function (i) {
        return p.values[i] === fixedValues[D.axes[i].name];
      });
    });
    while (plot.firstChild) {
      plot.removeChild(plot.firstChild);
    }
    tooltip.hidden = true;
    var what = "mean " + D.results[col].name + " (" + D.results[col].label + ") over the initial states";
    if (x2 >= 0) {
      heatmap(points, x, x2, col);
      caption.textContent = what + ", over " + D.axes[x].name + " and " + D.axes[x2].name;
    } else {
      lines(points, x, col);
      caption.textContent = what + " +- 1 std, over " + D.axes[x].name;
    }
    caseLinks(points);
  }

  function showTip(event) {
    var target = event.target.closest ? event.target.closest("[data-point]") : null;
    if (!target) {
      tooltip.hidden = true;
      return;
    }
    var p = byPoint[target.getAttribute("data-point")];
    var s = p.stats[resultIndex(columnSel.value)];
    var lines_ = [
      describe(p) + " (point " + p.point + ")",
      "mean " + String(number(s[0])),
      "std " + String(number(s[1])),
      "min " + String(number(s[2])),
      "max " + String(number(s[3])),
      "cases " + p.cases
    ];
    if (p.reports.length > 0) {
      lines_.push("case reports: " + p.reports.map(function (r) {
        return r.case;
      }).join(", ") + " (click: case " + p.reports[0].case + ")");
    }
    tooltip.textContent = lines_.join("\n");
    tooltip.hidden = false;
    var x = event.clientX + 14, y = event.clientY + 14;
    var box = tooltip.getBoundingClientRect();
    if (x + box.width > window.innerWidth) {
      x = Math.max(0, event.clientX - 14 - box.width);
    }
    if (y + box.height > window.innerHeight) {
      y = Math.max(0, event.clientY - 14 - box.height);
    }
    tooltip.style.left = x + "px";
    tooltip.style.top = y + "px";
  }

  plot.addEventListener("mousemove", showTip);
  plot.addEventListener("mouseleave", function () {
    tooltip.hidden = true;
  });
  [columnSel, xSel, x2Sel].forEach(function (s) {
    s.addEventListener("change", draw);
  });
  // At first: the first axis across, and the first axis it does not
  // determine as the second (none when there is none).
  var second = -1;
  for (var i = 1; i < D.axes.length && second < 0; i++) {
    if (!determined([0], i)) {
      second = i;
    }
  }
  x2Sel.value = second < 0 ? "" : D.axes[second].name;
  draw();
})();
