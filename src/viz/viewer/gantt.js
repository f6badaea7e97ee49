// The timeline: the library's Gantt SVG (the same encoding as `linecrew gantt`: bars by kind,
// relays, synchronised starts, replans as vermillion markers) with the cursor line over it.
// Clicking it jumps there; the zoom widens the picture inside a scrolling panel.
LC.Gantt = class {
  constructor(container, data, onSeek) {
    this.axis = data.gantt.axis;
    this.container = container;
    this.svg = LC.parseSvg(data.gantt.svg);
    const box = this.svg.viewBox.baseVal;
    this.svg.removeAttribute("width");
    this.svg.removeAttribute("height");
    this.svg.setAttribute("role", "img");
    this.svg.setAttribute("aria-label", "Gantt chart of what each UAV does over time; every bar has a tooltip");
    this.cursor = LC.svg("line", { class: "lc-cursor", x1: "0", x2: "0", y1: String(box.y),
      y2: String(box.y + box.height), stroke: "#000000", "stroke-width": "2", "pointer-events": "none" });
    this.svg.appendChild(this.cursor);
    container.appendChild(this.svg);
    this.zoom = 1;
    this.svg.addEventListener("click", (event) => onSeek(LC.timeAtClick(this.svg, this.axis, event)));
  }

  /** Widens (factor > 1) or narrows the picture, keeping the cursor in view. */
  setZoom(zoom) {
    this.zoom = Math.min(64, Math.max(1, zoom));
    this.svg.style.width = this.zoom * 100 + "%";
    this.follow();
    return this.zoom;
  }

  x(t) {
    const a = this.axis;
    return a.x0 + ((t - a.t0) / (a.t1 - a.t0)) * (a.x1 - a.x0);
  }

  follow() {
    if (this.zoom <= 1) return;
    const box = this.svg.viewBox.baseVal;
    const px = (this.x(this.t || 0) / box.width) * this.svg.clientWidth;
    const view = this.container.clientWidth;
    if (px < this.container.scrollLeft || px > this.container.scrollLeft + view) {
      this.container.scrollLeft = Math.max(0, px - view / 2);
    }
  }

  update(t, playing) {
    this.t = t;
    const x = this.x(Math.min(this.axis.t1, Math.max(this.axis.t0, t))).toFixed(2);
    this.cursor.setAttribute("x1", x);
    this.cursor.setAttribute("x2", x);
    if (playing) this.follow();
  }
};
