"use strict";
// Shared helpers of the replay page: the embedded data, lookups on its tracks, formatting and
// DOM builders. Every later file of the page uses `LC`. Text from the data only ever reaches
// the page through textContent or attributes (never as markup), except the two SVG pictures,
// which the library writes escaped.
const LC = {};

LC.SVG_NS = "http://www.w3.org/2000/svg";

/** The viewer data embedded in the page (docs/viz.md, "Viewer data"). */
LC.readData = function () {
  const element = document.getElementById("lc-data");
  return JSON.parse(element.textContent);
};

/**
 * Index of the last point of a flat track [t, v..., t, v...] (`stride` numbers per point) whose
 * time is <= t; -1 before the first point.
 */
LC.lastIndex = function (flat, stride, t) {
  let lo = 0;
  let hi = Math.floor(flat.length / stride) - 1;
  if (hi < 0 || flat[0] > t) return -1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (flat[mid * stride] <= t) lo = mid; else hi = mid - 1;
  }
  return lo;
};

/** The values of a piecewise-linear flat track at time t (held before the first and after the last point). */
LC.interpolate = function (flat, stride, t) {
  const dims = stride - 1;
  const count = Math.floor(flat.length / stride);
  if (count === 0) return null;
  const i = LC.lastIndex(flat, stride, t);
  if (i < 0) return flat.slice(1, stride);
  if (i >= count - 1) return flat.slice((count - 1) * stride + 1, count * stride);
  const a = i * stride;
  const b = a + stride;
  const span = flat[b] - flat[a];
  const f = span > 0 ? (t - flat[a]) / span : 0;
  const out = new Array(dims);
  for (let d = 1; d <= dims; d++) out[d - 1] = flat[a + d] + (flat[b + d] - flat[a + d]) * f;
  return out;
};

/** The value of a step track [t, value, ...] at time t (its first value before it starts). */
LC.stepValue = function (flat, t, fallback) {
  if (!flat || flat.length < 2) return fallback;
  const i = LC.lastIndex(flat, 2, t);
  return flat[(i < 0 ? 0 : i) * 2 + 1];
};

/** "m:ss.s" (or "h:mm:ss.s") for a time in seconds. */
LC.formatTime = function (seconds, decimals) {
  const places = decimals === undefined ? 1 : decimals;
  const unit = Math.pow(10, places);
  const total = Math.round(Math.abs(seconds) * unit) / unit;
  const h = Math.floor(total / 3600);
  const m = Math.floor((total - h * 3600) / 60);
  const s = (total - h * 3600 - m * 60).toFixed(places).padStart(places > 0 ? 3 + places : 2, "0");
  const mm = h > 0 ? String(m).padStart(2, "0") : String(m);
  return (seconds < 0 && total > 0 ? "-" : "") + (h > 0 ? h + ":" : "") + mm + ":" + s;
};

/** A number with fixed decimals, "-0.0" shown as "0.0". */
LC.fixed = function (value, decimals) {
  const text = Number(value).toFixed(decimals);
  return /^-0(\.0*)?$/.test(text) ? text.slice(1) : text;
};

/** An HTML element with attributes and optional text. */
LC.el = function (tag, attributes, text) {
  const element = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes || {})) element.setAttribute(name, value);
  if (text !== undefined) element.textContent = text;
  return element;
};

/** An SVG element with attributes. */
LC.svg = function (tag, attributes) {
  const element = document.createElementNS(LC.SVG_NS, tag);
  for (const [name, value] of Object.entries(attributes || {})) element.setAttribute(name, value);
  return element;
};

/** Parses a picture the library wrote (escaped SVG markup) into an element. */
LC.parseSvg = function (markup) {
  const doc = new DOMParser().parseFromString(markup, "image/svg+xml");
  const root = doc.documentElement;
  if (root.nodeName !== "svg") throw new Error("embedded picture is not an SVG");
  return document.importNode(root, true);
};

/** Time of a click on an SVG picture drawn with a linear time axis {x0, x1, t0, t1}. */
LC.timeAtClick = function (svg, axis, event) {
  const point = svg.createSVGPoint();
  point.x = event.clientX;
  point.y = event.clientY;
  const local = point.matrixTransform(svg.getScreenCTM().inverse());
  const f = (local.x - axis.x0) / (axis.x1 - axis.x0);
  return axis.t0 + Math.min(1, Math.max(0, f)) * (axis.t1 - axis.t0);
};
