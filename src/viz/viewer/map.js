// The site map: the library's SVG map (towers, wires, stations, depots, task places) with the
// workers, each UAV's heading trail and its marker drawn over it at the cursor time. A UAV's
// colour is its map path colour; its state is the marker's shape.
LC.TRAIL_SECONDS = 60;

/** Marker shapes by state, centred on (0, 0), about 16 px across; `flying` points north. */
LC.stateShape = function (state, colour) {
  const g = LC.svg("g", { class: "lc-shape lc-shape-" + state });
  const body = { fill: colour, stroke: "#000000", "stroke-width": "1" };
  const add = (tag, attributes) => g.appendChild(LC.svg(tag, Object.assign({}, body, attributes)));
  switch (state) {
    case "flying":
      add("path", { d: "M0,-9 L6.5,7 L0,3.5 L-6.5,7 z" });
      break;
    case "working":
      add("path", { d: "M0,-9 L2.6,-3.2 L8.6,-2.8 L4,1.2 L5.3,7.3 L0,4 L-5.3,7.3 L-4,1.2 L-8.6,-2.8 L-2.6,-3.2 z" });
      break;
    case "hovering":
      add("circle", { r: "9", fill: "none", stroke: colour, "stroke-width": "1.6", "stroke-dasharray": "3,2" });
      add("circle", { r: "5.5" });
      break;
    case "landed":
      add("rect", { x: "-5.5", y: "-5.5", width: "11", height: "11" });
      break;
    case "charging":
      add("rect", { x: "-6", y: "-6", width: "12", height: "12" });
      add("path", { d: "M1.5,-5 L-3,0.8 L0,0.8 L-1.5,5 L3,-0.8 L0,-0.8 z", fill: "#F0E442", "stroke-width": "0.6" });
      break;
    case "emergency":
      add("path", { d: "M0,-9 L9,7 L-9,7 z", stroke: "#D55E00", "stroke-width": "2.5" });
      add("path", { d: "M0,-3 L0,2 M0,4 L0,5", stroke: "#FFFFFF", "stroke-width": "2", fill: "none" });
      break;
    default:  // failed
      add("path", { d: "M-7,-7 L7,7 M7,-7 L-7,7", stroke: "#000000", "stroke-width": "5", fill: "none" });
      add("path", { d: "M-7,-7 L7,7 M7,-7 L-7,7", stroke: colour, "stroke-width": "2.6", fill: "none" });
  }
  return g;
};

/** What each state means, for legends and tooltips. */
LC.STATE_TEXT = {
  flying: "flying (points along its heading)",
  working: "working (image, monitor, hand-over, tool)",
  hovering: "hovering (airborne wait)",
  landed: "landed",
  charging: "charging at a station",
  emergency: "emergency (agent protocol: land and wait for a plan)",
  failed: "failed (down)",
};

LC.Map = class {
  constructor(container, legend, data) {
    this.data = data;
    this.frame = data.map.frame;
    this.svg = LC.parseSvg(data.map.svg);
    this.svg.setAttribute("role", "img");
    this.svg.setAttribute("aria-label", "Site map with the UAVs and workers at the cursor time");
    // The library sizes its picture in pixels; the page scales it to the panel.
    this.svg.removeAttribute("width");
    this.svg.removeAttribute("height");
    container.appendChild(this.svg);
    const overlay = LC.svg("g", { class: "lc-overlay" });
    this.svg.appendChild(overlay);
    this.trails = LC.svg("g", { class: "lc-trails" });
    this.people = LC.svg("g", { class: "lc-workers" });
    this.markers = LC.svg("g", { class: "lc-markers" });
    overlay.append(this.trails, this.people, this.markers);
    this.workers = (data.workers || []).map((w) => this.makeWorker(w));
    this.uavs = data.uavs.map((u) => this.makeUav(u));
    this.buildLegend(legend);
  }

  px(x) { return this.frame.ox + (x - this.frame.min_x) * this.frame.scale; }
  py(y) { return this.frame.oy + (this.frame.max_y - y) * this.frame.scale; }

  makeWorker(worker) {
    // The library's worker glyph (svg_map.cpp), drawn where the worker is at the cursor.
    const g = LC.svg("g", { class: "worker lc-worker", "data-worker": worker.id, stroke: "#D55E00",
      "stroke-width": "1.6", fill: "none", "stroke-linecap": "round" });
    g.appendChild(LC.svg("circle", { cx: "0", cy: "-6", r: "2.6", fill: "#D55E00" }));
    g.appendChild(LC.svg("path", { d: "M0,-3 L0,3 M-4,-1 L4,-1 M-3.5,8 L0,3 L3.5,8" }));
    const label = LC.svg("text", { x: "7", y: "12", "font-size": "10", "font-weight": "bold",
      fill: "#000000", stroke: "none" });
    label.textContent = worker.id;
    const title = LC.svg("title");
    g.append(label, title);
    this.people.appendChild(g);
    return { worker, g, title };
  }

  makeUav(uav) {
    const trail = LC.svg("polyline", { class: "lc-trail", fill: "none", stroke: uav.colour,
      "stroke-width": "2.2", "stroke-opacity": "0.7", "stroke-linejoin": "round" });
    this.trails.appendChild(trail);
    const g = LC.svg("g", { class: "lc-uav-marker", "data-uav": uav.id });
    const title = LC.svg("title");
    const label = LC.svg("text", { x: "9", y: "-7", "font-size": "9", "font-weight": "bold",
      fill: "#000000", stroke: "#FFFFFF", "stroke-width": "2.5", "paint-order": "stroke" });
    label.textContent = uav.id;
    g.append(title, label);
    this.markers.appendChild(g);
    return { uav, trail, g, title, label, shape: null, state: null, heading: 0 };
  }

  buildLegend(legend) {
    for (const state of this.data.states) {
      const item = LC.el("span", { title: LC.STATE_TEXT[state] || state });
      const icon = LC.svg("svg", { width: "20", height: "20", viewBox: "-10 -10 20 20", "aria-hidden": "true" });
      icon.appendChild(LC.stateShape(state, "#777777"));
      item.append(icon, document.createTextNode(state));
      legend.appendChild(item);
    }
    const trail = LC.el("span", { title: "where the UAV flew in the last " + LC.TRAIL_SECONDS + " s" });
    const icon = LC.svg("svg", { width: "22", height: "12", "aria-hidden": "true" });
    icon.appendChild(LC.svg("line", { x1: "1", y1: "6", x2: "21", y2: "6", stroke: "#777777", "stroke-width": "2.2" }));
    trail.append(icon, document.createTextNode("trail (" + LC.TRAIL_SECONDS + " s)"));
    legend.appendChild(trail);
  }

  /** Heading in degrees clockwise from north (screen up), from the motion around t. */
  heading(track, t, previous) {
    const a = LC.interpolate(track, 4, t - 0.5);
    const b = LC.interpolate(track, 4, t + 0.5);
    if (!a || !b) return previous;
    const dx = b[0] - a[0];
    const dy = b[1] - a[1];
    if (Math.hypot(dx, dy) < 1e-3) return previous;
    return (Math.atan2(dx, dy) * 180) / Math.PI;
  }

  trailPoints(track, t, now) {
    const from = t - LC.TRAIL_SECONDS;
    const points = [];
    const start = Math.max(0, LC.lastIndex(track, 4, from) + 1);
    const first = LC.interpolate(track, 4, from);
    if (first) points.push(this.px(first[0]).toFixed(1) + "," + this.py(first[1]).toFixed(1));
    for (let i = start; i * 4 < track.length && track[i * 4] <= t; i++) {
      points.push(this.px(track[i * 4 + 1]).toFixed(1) + "," + this.py(track[i * 4 + 2]).toFixed(1));
    }
    points.push(this.px(now[0]).toFixed(1) + "," + this.py(now[1]).toFixed(1));
    return points.join(" ");
  }

  /** Draws everything at time t; `status(uav)` gives the UAV's state and tooltip text. */
  update(t, status) {
    for (const w of this.workers) {
      const p = LC.interpolate(w.worker.pos, 4, t);
      if (!p) continue;
      w.g.setAttribute("transform", "translate(" + this.px(p[0]).toFixed(2) + "," + this.py(p[1]).toFixed(2) + ")");
      w.title.textContent = "worker " + w.worker.id + " at (" + LC.fixed(p[0], 1) + ", " + LC.fixed(p[1], 1) + ", " + LC.fixed(p[2], 1) + ") m";
    }
    for (const m of this.uavs) {
      const p = LC.interpolate(m.uav.pos, 4, t);
      m.g.setAttribute("visibility", p ? "visible" : "hidden");
      if (!p) continue;
      const s = status(m.uav);
      if (s.state !== m.state) {
        if (m.shape) m.shape.remove();
        m.shape = LC.stateShape(s.state, m.uav.colour);
        m.g.insertBefore(m.shape, m.label);
        m.state = s.state;
      }
      m.heading = this.heading(m.uav.pos, t, m.heading);
      const x = this.px(p[0]);
      const y = this.py(p[1]);
      m.g.setAttribute("transform", "translate(" + x.toFixed(2) + "," + y.toFixed(2) + ")");
      m.shape.setAttribute("transform", s.state === "flying" ? "rotate(" + m.heading.toFixed(1) + ")" : "");
      m.g.setAttribute("data-x", LC.fixed(p[0], 2));
      m.g.setAttribute("data-y", LC.fixed(p[1], 2));
      m.g.setAttribute("data-z", LC.fixed(p[2], 2));
      m.g.setAttribute("data-state", s.state);
      m.title.textContent = s.text;
      m.trail.setAttribute("points", this.trailPoints(m.uav.pos, t, p));
    }
  }
};
