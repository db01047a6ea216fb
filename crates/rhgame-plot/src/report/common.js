// What the scripts of both report pages (page.js, sweep.js) share, as the
// object RH: SVG elements, numbers as text, round ticks and the viridis
// scale of color.rs (its anchors given by the page's data, interpolated
// linearly in RGB and rounded per channel as there).
var RH = (function () {
  "use strict";
  var NS = "http://www.w3.org/2000/svg";

  function finite(v) {
    return typeof v === "number" && isFinite(v);
  }

  // An SVG element with the attributes `attrs` (and the text `text`),
  // appended to `parent` when given.
  function el(name, attrs, parent, text) {
    var e = document.createElementNS(NS, name);
    Object.keys(attrs).forEach(function (a) {
      e.setAttribute(a, attrs[a]);
    });
    if (text !== undefined) {
      e.textContent = text;
    }
    if (parent) {
      parent.appendChild(e);
    }
    return e;
  }

  // A number for a label: at most 4 decimals, exponent notation when very
  // small or large; a value that is not finite as JavaScript writes it.
  function fmt(v) {
    if (!finite(v)) {
      return String(v);
    }
    var a = Math.abs(v);
    if (a !== 0 && (a < 1e-3 || a >= 1e6)) {
      return v.toExponential(2);
    }
    return String(Math.round(v * 1e4) / 1e4);
  }

  // Round ticks over [lo, hi], at most about `count` of them: a step of 1,
  // 2 or 5 times a power of ten.
  function ticks(lo, hi, count) {
    var span = hi - lo;
    if (!(span > 0)) {
      return [lo];
    }
    var step = Math.pow(10, Math.floor(Math.log(span / count) / Math.LN10));
    [1, 2, 5, 10].some(function (m) {
      if (span / (step * m) <= count) {
        step *= m;
        return true;
      }
      return false;
    });
    var out = [];
    for (var t = Math.ceil(lo / step) * step; t <= hi + step * 1e-9; t += step) {
      out.push(Math.abs(t) < step * 1e-9 ? 0 : t);
    }
    return out;
  }

  function rgb(c) {
    return "rgb(" + c.join(",") + ")";
  }

  // viridis_rgb in Rust: the colour at t in [0, 1] (clamped; 0 when t is
  // not finite) between the two anchors around it, as `rgb(r,g,b)`.
  function viridis(anchors, t) {
    var segments = anchors.length - 1;
    var pos = (finite(t) ? Math.min(1, Math.max(0, t)) : 0) * segments;
    var base = Math.min(Math.floor(pos), segments - 1);
    var frac = pos - base;
    var lo = anchors[base], hi = anchors[base + 1];
    return rgb([0, 1, 2].map(function (i) {
      return Math.round(lo[i] + (hi[i] - lo[i]) * frac);
    }));
  }

  return { NS: NS, finite: finite, el: el, fmt: fmt, ticks: ticks, rgb: rgb, viridis: viridis };
})();
