// Per-UAV cards: state, charge (meter, value, and the charge over the whole mission with the
// reserve line and the cursor), position, current step and task, tool, plan version,
// mission-tree status and link, all at the cursor time.
LC.CHART_W = 300;
LC.CHART_H = 34;

/** What a UAV is doing at time t, from its tracks (fields missing from the data read as "-"). */
LC.uavStatus = function (data, uav, t) {
  const state = data.states[LC.stepValue(uav.state, t, 0)] || "hovering";
  const charge = LC.interpolate(uav.charge, 2, t);
  const pos = LC.interpolate(uav.pos, 4, t);
  const step = LC.stepValue(uav.step, t, "");
  const task = LC.stepValue(uav.task, t, "");
  const status = {
    state,
    charge: charge ? charge[0] : null,
    pos,
    step,
    task,
    tool: LC.stepValue(uav.tool, t, ""),
    version: LC.stepValue(uav.version, t, null),
    tree: LC.stepValue(uav.tree, t, null),
    active: LC.stepValue(uav.active, t, null),
    link: LC.stepValue(uav.link, t, "ok"),
  };
  const parts = [uav.id + ": " + state];
  if (status.charge !== null) parts.push("charge " + LC.fixed(status.charge, 1) + " of " + uav.capacity);
  if (task) parts.push((step ? step + " " : "") + task);
  if (status.link === "lost") parts.push("link lost");
  status.text = parts.join(", ");
  return status;
};

LC.Uavs = class {
  constructor(container, data, onSeek) {
    this.data = data;
    this.cards = data.uavs.map((uav) => this.makeCard(container, uav, onSeek));
  }

  makeCard(container, uav, onSeek) {
    const card = LC.el("article", { class: "lc-uav", "data-uav": uav.id, "aria-label": "UAV " + uav.id });
    card.style.setProperty("--lc-uav", uav.colour);
    const header = LC.el("header");
    const swatch = LC.svg("svg", { width: "18", height: "18", viewBox: "-10 -10 20 20", "aria-hidden": "true" });
    header.append(swatch, LC.el("strong", {}, uav.id), LC.el("span", { class: "lc-muted" }, uav.type));
    const state = LC.el("span", { class: "lc-state" });
    header.appendChild(state);
    const meterRow = LC.el("div", { class: "lc-charge-row" });
    const meter = LC.el("meter", { min: "0", max: String(uav.capacity || 1), low: String(uav.reserve || 0),
      optimum: String(uav.capacity || 1), "aria-label": "charge of " + uav.id });
    meter.style.width = "45%";
    const value = LC.el("span", { class: "lc-charge-value" });
    meterRow.append(meter, document.createTextNode(" "), value);
    const chart = this.makeChart(uav, onSeek);
    const list = LC.el("dl");
    const field = (name) => {
      list.append(LC.el("dt", {}, name));
      const dd = LC.el("dd", { class: "lc-" + name.replace(/\s+/g, "-") });
      list.append(dd);
      return dd;
    };
    const fields = { task: field("task"), position: field("position"), tool: field("tool"),
      plan: field("plan"), tree: field("tree"), link: field("link") };
    card.append(header, meterRow, chart.svg, list);
    container.appendChild(card);
    return { uav, card, swatch, state, meter, value, chart, fields, shape: null };
  }

  /** The charge over the mission with the reserve dashed and a cursor line; click to jump. */
  makeChart(uav, onSeek) {
    const t0 = this.data.t0;
    const t1 = this.data.t1 > t0 ? this.data.t1 : t0 + 1;
    const cap = uav.capacity > 0 ? uav.capacity : Math.max(1, ...uav.charge.filter((_, i) => i % 2));
    const x = (t) => ((t - t0) / (t1 - t0)) * LC.CHART_W;
    const y = (c) => LC.CHART_H - 2 - (Math.max(0, Math.min(cap, c)) / cap) * (LC.CHART_H - 4);
    const svg = LC.svg("svg", { class: "lc-charge-chart", viewBox: "0 0 " + LC.CHART_W + " " + LC.CHART_H,
      preserveAspectRatio: "none", role: "img",
      "aria-label": "charge of " + uav.id + " over the mission, reserve " + uav.reserve });
    svg.appendChild(LC.svg("rect", { width: String(LC.CHART_W), height: String(LC.CHART_H), fill: "#F7F7F7" }));
    const points = [];
    for (let i = 0; i + 1 < uav.charge.length; i += 2) {
      points.push(x(uav.charge[i]).toFixed(2) + "," + y(uav.charge[i + 1]).toFixed(2));
    }
    const title = LC.svg("title");
    title.textContent = "charge of " + uav.id + " (reserve " + uav.reserve + " dashed); click to jump";
    svg.append(title,
      LC.svg("line", { x1: "0", x2: String(LC.CHART_W), y1: y(uav.reserve).toFixed(2), y2: y(uav.reserve).toFixed(2),
        stroke: "#D55E00", "stroke-width": "1", "stroke-dasharray": "4,3", "vector-effect": "non-scaling-stroke" }),
      LC.svg("polyline", { points: points.join(" "), fill: "none", stroke: uav.colour, "stroke-width": "1.6",
        "vector-effect": "non-scaling-stroke" }));
    const cursor = LC.svg("line", { y1: "0", y2: String(LC.CHART_H), stroke: "#000000", "stroke-width": "1.5",
      "vector-effect": "non-scaling-stroke" });
    svg.appendChild(cursor);
    const axis = { x0: 0, x1: LC.CHART_W, t0, t1 };
    svg.addEventListener("click", (event) => onSeek(LC.timeAtClick(svg, axis, event)));
    return { svg, cursor, x };
  }

  update(t) {
    for (const c of this.cards) {
      const s = LC.uavStatus(this.data, c.uav, t);
      if (s.state !== c.shapeState) {
        c.swatch.replaceChildren(LC.stateShape(s.state, c.uav.colour));
        c.shapeState = s.state;
      }
      c.state.textContent = s.state;
      c.state.classList.toggle("lc-bad", s.state === "emergency" || s.state === "failed");
      c.card.setAttribute("data-state", s.state);
      if (s.charge !== null) {
        c.meter.value = s.charge;
        const share = c.uav.capacity > 0 ? " (" + Math.round((100 * s.charge) / c.uav.capacity) + " %)" : "";
        c.value.textContent = LC.fixed(s.charge, 1) + " / " + c.uav.capacity + share;
        c.card.setAttribute("data-charge", LC.fixed(s.charge, 2));
      }
      const cx = c.chart.x(Math.min(this.data.t1, Math.max(this.data.t0, t))).toFixed(2);
      c.chart.cursor.setAttribute("x1", cx);
      c.chart.cursor.setAttribute("x2", cx);
      c.fields.task.textContent = s.task ? (s.step ? s.step + " " : "") + s.task : (s.step || "-");
      c.fields.position.textContent = s.pos
        ? "(" + LC.fixed(s.pos[0], 2) + ", " + LC.fixed(s.pos[1], 2) + ", " + LC.fixed(s.pos[2], 2) + ") m" : "-";
      c.fields.tool.textContent = s.tool || "none";
      c.fields.plan.textContent = s.version === null ? "-" : "v" + s.version;
      c.fields.tree.textContent = s.tree === null ? "not in the data"
        : s.tree + (s.active ? " - " + s.active : "");
      c.fields.link.textContent = s.link === "lost" ? "lost (planner hears nothing)" : "ok";
    }
  }
};
