// The event log: crew requests, faults, replans with their triggers, task fates and the end,
// in time order. Entries up to the cursor are shown as past, the latest one highlighted and
// kept in view; a click on an entry jumps there; categories can be hidden.
LC.CATEGORY_TEXT = {
  crew: "crew requests",
  fault: "faults",
  replan: "replans",
  task: "task fates",
  step: "steps (planned, halted)",
  end: "end",
};

LC.Log = class {
  constructor(list, filters, data, onSeek) {
    this.list = list;
    this.entries = data.events.map((e) => this.makeEntry(e));
    // One listener for every entry: a click on an entry's button jumps to its time.
    list.addEventListener("click", (event) => {
      const li = event.target.closest("li.lc-event");
      if (li && list.contains(li)) onSeek(Number(li.dataset.t));
    });
    this.times = data.events.map((e) => e[0]);
    this.current = -1;  // the highlighted entry
    this.drawn = null;  // the entry index the past / future classes were drawn for
    const categories = [...new Set(data.events.map((e) => e[1]))];
    // In traces, steps taken away by replans are many and rarely interesting: shown on demand.
    const hidden = data.source === "trace" ? ["step"] : [];
    for (const category of categories) {
      const box = LC.el("input", { type: "checkbox", "data-category": category });
      box.checked = !hidden.includes(category);
      const apply = () => {
        for (const e of this.entries) if (e.category === category) e.li.hidden = !box.checked;
        this.drawn = null;
        if (this.t !== undefined) this.update(this.t);
      };
      box.addEventListener("change", apply);
      if (!box.checked) apply();
      const label = LC.el("label");
      label.append(box, document.createTextNode(" " + (LC.CATEGORY_TEXT[category] || category)));
      filters.appendChild(label);
    }
  }

  makeEntry(event) {
    const [t, category, uav, text] = event;
    const li = LC.el("li", { class: "lc-event lc-future", "data-t": String(t), "data-category": category });
    if (uav) li.setAttribute("data-uav", uav);
    const button = LC.el("button", { type: "button", title: "jump to " + LC.formatTime(t) + ": " + text });
    button.append(LC.el("span", { class: "lc-t" }, LC.formatTime(t)),
      LC.el("span", { class: "lc-cat lc-cat-" + category }, category),
      LC.el("span", { class: "lc-text" }, text));
    li.appendChild(button);
    this.list.appendChild(li);
    return { li, category, t };
  }

  /** Index of the last entry at or before t (-1: none). */
  indexAt(t) {
    let lo = 0;
    let hi = this.times.length - 1;
    if (hi < 0 || this.times[0] > t + 1e-6) return -1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (this.times[mid] <= t + 1e-6) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  /** Time of the next (dir 1) or previous (dir -1) visible entry from t, or null. */
  neighbour(t, dir) {
    const visible = this.entries.filter((e) => !e.li.hidden);
    if (dir > 0) {
      const next = visible.find((e) => e.t > t + 1e-6);
      return next ? next.t : null;
    }
    const before = visible.filter((e) => e.t < t - 1e-6);
    return before.length ? before[before.length - 1].t : null;
  }

  update(t) {
    this.t = t;
    const index = this.indexAt(t);
    if (index === this.drawn) return;
    const full = this.drawn === null;
    const lo = full ? 0 : Math.min(index, this.drawn) + 1;
    const hi = full ? this.entries.length - 1 : Math.max(index, this.drawn);
    for (let i = Math.max(0, lo); i <= hi && i < this.entries.length; i++) {
      this.entries[i].li.classList.toggle("lc-future", i > index);
    }
    this.drawn = index;
    let visible = index;
    while (visible >= 0 && this.entries[visible].li.hidden) visible--;  // the latest shown entry
    if (this.current >= 0) this.entries[this.current].li.classList.remove("lc-current");
    this.current = visible;
    if (visible >= 0) {
      const li = this.entries[visible].li;
      li.classList.add("lc-current");
      // Keep the latest entry in view inside the log only (never scroll the page).
      const top = li.offsetTop;  // the list is the offset parent (position: relative)
      if (top < this.list.scrollTop || top + li.offsetHeight > this.list.scrollTop + this.list.clientHeight) {
        this.list.scrollTop = Math.max(0, top - this.list.clientHeight / 2);
      }
    }
  }
};
