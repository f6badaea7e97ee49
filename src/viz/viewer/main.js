// Builds the page from the embedded data and ties the views to the cursor. A failure is shown
// on the page (and reported on the console) instead of leaving a blank page.
LC.start = function () {
  // Milliseconds each stage of the start took (shown to scripts as lcViewer.timings).
  const timings = {};
  let mark = performance.now();
  const lap = (name) => { const now = performance.now(); timings[name] = now - mark; mark = now; };
  const data = LC.readData();
  lap("data");
  if (data.format !== "linecrew-viewer") throw new Error("the embedded data is not linecrew viewer data");
  document.getElementById("lc-title").textContent = data.title;
  const source = data.source === "plan" ? "planned timeline (no faults)" : "simulated execution";
  document.getElementById("lc-subtitle").textContent = source + " - " + data.uavs.length + " UAVs, " +
    LC.formatTime(data.t0, 0) + " to " + LC.formatTime(data.t1, 0) + " - " + data.events.length + " events";
  document.getElementById("lc-gantt-heading").textContent =
    data.source === "plan" ? "Planned timeline" : "Execution timeline";
  if (data.missing && data.missing.length) {
    const note = document.getElementById("lc-missing");
    note.textContent = "Not in this " + data.source + ": " + data.missing.join("; ") + ".";
    note.hidden = false;
  }
  LC.showSummary(data);

  let player = null;
  const seek = (t) => player.seek(t);
  const map = new LC.Map(document.getElementById("lc-map"), document.getElementById("lc-map-legend"), data);
  lap("map");
  const gantt = new LC.Gantt(document.getElementById("lc-gantt"), data, seek);
  lap("gantt");
  const uavs = new LC.Uavs(document.getElementById("lc-uavs"), data, seek);
  lap("uavs");
  const log = new LC.Log(document.getElementById("lc-log"), document.getElementById("lc-log-filters"), data, seek);
  lap("log");
  const status = (uav) => LC.uavStatus(data, uav, player.t);
  player = new LC.Player(data, (t, playing) => {
    map.update(t, status);
    gantt.update(t, playing);
    uavs.update(t);
    log.update(t);
  });
  player.bind((t, dir) => log.neighbour(t, dir));
  let zoom = 1;
  const zoomLevel = document.getElementById("lc-zoom-level");
  const setZoom = (z) => { zoom = gantt.setZoom(z); zoomLevel.textContent = zoom + "\u00D7"; };
  document.getElementById("lc-zoom-in").addEventListener("click", () => setZoom(zoom * 2));
  document.getElementById("lc-zoom-out").addEventListener("click", () => setZoom(zoom / 2));
  player.seek(data.t0);
  lap("first frame");
  // For scripts and tests: read-only access plus the same seek the controls use.
  window.lcViewer = {
    data,
    seek: (t) => player.seek(t),
    time: () => player.t,
    playing: () => player.playing,
    play: () => player.play(),
    pause: () => player.pause(),
    ready: true,
    readyMs: performance.now(),  // since navigation start: the load-time measure
    timings,
  };
  document.documentElement.setAttribute("data-lc-ready", "true");
};

LC.showSummary = function (data) {
  const s = data.summary;
  const footer = document.getElementById("lc-summary");
  const parts = [];
  if (s) {
    if (s.mission_time !== undefined) parts.push("mission time " + LC.formatTime(s.mission_time));
    if (s.makespan !== undefined) parts.push("makespan " + LC.formatTime(s.makespan));
    if (s.tasks) parts.push("tasks: " + Object.entries(s.tasks).map(([k, v]) => v + " " + k).join(", "));
    if (s.replans !== undefined) parts.push(s.replans + " replans");
    if (s.energy_used !== undefined) parts.push("energy used " + s.energy_used);
    if (s.distance !== undefined) parts.push("distance " + s.distance + " m");
  }
  const d = data.decimation;
  if (d) {
    parts.push(d.kept_points + " track points kept (positions within " + d.position_tolerance + " m, charges within " +
      LC.fixed(d.charge_tolerance * 100, 3) + " % of capacity" + (d.input_samples ? ", from " + d.input_samples + " state samples" : "") + ")");
  }
  footer.textContent = parts.join(" - ");
};

try {
  LC.start();
} catch (error) {
  const box = document.getElementById("lc-error");
  box.textContent = "The replay could not start: " + (error && error.message ? error.message : String(error));
  box.hidden = false;
  console.error(error);
}
