// The replay page (linecrew view) in headless Chromium: the demo's page loads without console
// errors or network requests, shows every UAV and every Gantt bar, shows the trace's positions
// and charges at three cursor times, jumps on an event-log click, plays on the keyboard, fits a
// phone, shows plans, keeps hostile ids as text, and a 20-UAV hour loads (its load time is
// printed, and checked against 2 s with LINECREW_BROWSER_TIMING=1).
// Screenshots go to LINECREW_BROWSER_OUT. Run by run_browser_tests.sh.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { execFileSync } from "node:child_process";
import { mkdirSync, readFileSync, statSync, writeFileSync } from "node:fs";
import { join } from "node:path";
import { pathToFileURL } from "node:url";
import { Browser } from "./cdp.mjs";

const CLI = process.env.LINECREW_CLI;
const EXAMPLE = process.env.LINECREW_EXAMPLE;
const OUT = process.env.LINECREW_BROWSER_OUT;
const CHROMIUM = process.env.LINECREW_CHROMIUM || "/usr/bin/chromium";
const DEMO = join(OUT, "demo");

let browser;

function run(program, args, cwd = OUT) {
  return execFileSync(program, args, { cwd, encoding: "utf8", maxBuffer: 1 << 28 });
}

/** State records of a trace, by UAV, in time order. */
function statesOf(tracePath) {
  const byUav = new Map();
  for (const line of readFileSync(tracePath, "utf8").split("\n")) {
    if (!line.trim()) continue;
    const r = JSON.parse(line);
    if (r.type !== "state") continue;
    if (!byUav.has(r.uav)) byUav.set(r.uav, []);
    byUav.get(r.uav).push(r);
  }
  return byUav;
}

/** Bars of the same chart drawn by `linecrew gantt` (an independent route to the same count). */
function cliGanttBars(scenario, input) {
  const svg = run(CLI, ["gantt", scenario, input]);
  return (svg.match(/<rect class="bar /g) || []).length;
}

async function open(url, width = 1280, height = 720, mobile = false) {
  const page = await browser.newPage();
  await page.viewport(width, height, mobile, mobile ? 2 : 1);
  await page.goto(url);
  await page.waitFor("document.documentElement.dataset.lcReady === 'true' || !document.getElementById('lc-error').hidden");
  return page;
}

function save(name, png) {
  writeFileSync(join(OUT, name), png);
}

before(() => {
  mkdirSync(DEMO, { recursive: true });
  run(EXAMPLE, [], DEMO);  // writes powerline_mission.html beside its trace and scenario
  run(CLI, ["plan", join(DEMO, "powerline_scenario.json"), "-o", join(OUT, "plan.json")]);
  run(CLI, ["view", join(DEMO, "powerline_scenario.json"), join(OUT, "plan.json"), "-o", join(OUT, "plan.html")]);
  return Browser.launch(CHROMIUM).then((b) => { browser = b; });
});

after(async () => { if (browser) await browser.close(); });

const demoUrl = () => pathToFileURL(join(DEMO, "powerline_mission.html")).href;

test("the demo's page loads without errors or network and shows every UAV and Gantt bar", async () => {
  const page = await open(demoUrl());
  assert.deepEqual(page.errors(), []);
  assert.equal(await page.eval("document.getElementById('lc-error').hidden"), true);
  // A self-contained page asks for nothing but itself.
  assert.deepEqual(page.requests, [demoUrl()]);
  const states = statesOf(join(DEMO, "powerline_trace.jsonl"));
  const scenario = JSON.parse(readFileSync(join(DEMO, "powerline_scenario.json"), "utf8"));
  assert.equal(states.size, scenario.uavs.length);
  assert.equal(await page.eval("document.querySelectorAll('#lc-map .lc-uav-marker').length"), states.size);
  assert.equal(await page.eval("document.querySelectorAll('#lc-uavs .lc-uav').length"), states.size);
  const bars = cliGanttBars(join(DEMO, "powerline_scenario.json"), join(DEMO, "powerline_trace.jsonl"));
  assert.ok(bars > 20, "the demo has many bars");
  assert.equal(await page.eval("document.querySelectorAll('#lc-gantt rect.bar').length"), bars);
  const replans = readFileSync(join(DEMO, "powerline_trace.jsonl"), "utf8").split("\n")
    .filter((l) => l.includes('"type":"replan"')).length;
  assert.equal(await page.eval("document.querySelectorAll('#lc-gantt line.marker').length"), replans);
  assert.equal(await page.eval("document.querySelectorAll('#lc-gantt .lc-cursor').length"), 1);
  assert.equal(await page.eval("document.querySelectorAll('#lc-map .lc-worker').length"), scenario.world.workers.length);
  assert.equal(await page.eval("document.querySelectorAll('#lc-log li').length"),
    await page.eval("window.lcViewer.data.events.length"));
  await page.eval("window.lcViewer.seek(430)");
  save("viewer-1280x720.png", await page.screenshot());
  save("viewer-1280x720-full.png", await page.screenshot(true));
});

test("scrubbing to three times shows the trace's positions and charges", async () => {
  const page = await open(demoUrl());
  const states = statesOf(join(DEMO, "powerline_trace.jsonl"));
  const data = await page.eval("({ d: window.lcViewer.data.decimation, f: window.lcViewer.data.map.frame })");
  assert.equal(data.d.position_tolerance, 0.05, "the demo fits the budget at the finest tolerance");
  // Rounding: stored values to 0.01, shown to 0.01 (positions) and 0.1 (charges).
  const posTol = data.d.position_tolerance + 0.011;
  const any = [...states.values()][0];
  const end = any[any.length - 1].t;
  // In flight around t: the samples before and after it are more than a metre apart.
  const inFlight = (list, i) => i > 0 && i + 1 < list.length &&
    list[i - 1].pos.some((v, k) => Math.abs(v - list[i + 1].pos[k]) > 1);
  const moving = (t) => [...states.values()].some((list) => inFlight(list, list.findIndex((s) => s.t === t)));
  const times = [];
  for (const share of [0.07, 0.4, 0.75]) {
    let t = Math.round(end * share);
    while (!moving(t) && t < end) t += 1;  // a time when some UAV is in flight
    times.push(t);
  }
  for (const t of times) {
    await page.eval(`(() => { const s = document.getElementById('lc-scrub'); s.value = '${t}';
      s.dispatchEvent(new Event('input', { bubbles: true })); })()`);
    assert.equal(await page.eval("window.lcViewer.time()"), t);
    const shown = await page.eval(`[...document.querySelectorAll('#lc-uavs .lc-uav')].map((c) => ({
      uav: c.dataset.uav, pos: c.querySelector('.lc-position').textContent,
      charge: c.querySelector('.lc-charge-value').textContent,
      marker: document.querySelector('#lc-map .lc-uav-marker[data-uav="' + c.dataset.uav + '"]').getAttribute('transform') }))`);
    assert.equal(shown.length, states.size);
    let flying = 0;
    for (const card of shown) {
      const record = states.get(card.uav).find((s) => s.t === t);
      assert.ok(record, `trace has ${card.uav} at ${t}`);
      const pos = card.pos.match(/-?\d+\.\d+/g).map(Number);
      record.pos.forEach((v, k) => assert.ok(Math.abs(pos[k] - v) <= posTol,
        `${card.uav} at t=${t}: axis ${k} shown ${pos[k]}, trace ${v}`));
      const [charge, capacity] = card.charge.match(/-?\d+(\.\d+)?/g).map(Number);
      assert.ok(Math.abs(charge - record.charge) <= data.d.charge_tolerance * capacity + 0.06,
        `${card.uav} at t=${t}: charge shown ${charge}, trace ${record.charge}`);
      // The marker stands where the shown position is on the map.
      const [mx, my] = card.marker.match(/-?\d+(\.\d+)?/g).map(Number);
      assert.ok(Math.abs(mx - (data.f.ox + (pos[0] - data.f.min_x) * data.f.scale)) < 0.1);
      assert.ok(Math.abs(my - (data.f.oy + (data.f.max_y - pos[1]) * data.f.scale)) < 0.1);
      if (inFlight(states.get(card.uav), states.get(card.uav).indexOf(record))) flying++;
    }
    assert.ok(flying >= 1, `some UAV moves at t=${t}`);
    const readout = await page.eval("document.getElementById('lc-time').textContent");
    const m = Math.floor(t / 60);
    assert.ok(readout.startsWith(`${m}:${String(t - 60 * m).padStart(2, "0")}.0`), readout);
  }
  assert.deepEqual(page.errors(), []);
});

test("clicking an event-log entry moves the cursor to its time", async () => {
  const page = await open(demoUrl());
  await page.eval("window.lcViewer.seek(0)");
  const entry = await page.eval(`(() => {
    const li = [...document.querySelectorAll('#lc-log li')].find((e) => e.textContent.includes('battery fault on'));
    li.id = 'lc-test-entry'; return Number(li.dataset.t); })()`);
  assert.ok(entry > 0);
  await page.click("#lc-test-entry button");
  assert.equal(await page.eval("window.lcViewer.time()"), entry);
  assert.equal(Number(await page.eval("document.getElementById('lc-scrub').value")), entry);
  assert.equal(await page.eval("document.querySelector('#lc-log li.lc-current').dataset.t"), String(entry));
  assert.deepEqual(page.errors(), []);
});

test("the keyboard plays, pauses, steps and jumps", async () => {
  const page = await open(demoUrl());
  await page.eval("document.activeElement.blur(); window.lcViewer.seek(100)");
  await page.press("ArrowRight", "ArrowRight", 39);
  assert.equal(await page.eval("window.lcViewer.time()"), 101);
  await page.press(" ", "Space", 32);
  assert.equal(await page.eval("window.lcViewer.playing()"), true);
  await page.waitFor("window.lcViewer.time() > 102");  // animation frames move the cursor
  await page.press(" ", "Space", 32);
  assert.equal(await page.eval("window.lcViewer.playing()"), false);
  const t = await page.eval("window.lcViewer.time()");
  await new Promise((r) => setTimeout(r, 300));
  assert.equal(await page.eval("window.lcViewer.time()"), t, "paused");
  await page.press("End", "End", 35);
  assert.equal(await page.eval("window.lcViewer.time()"), await page.eval("window.lcViewer.data.t1"));
  await page.press("Home", "Home", 36);
  await page.press("n", "KeyN", 78);
  assert.equal(await page.eval("window.lcViewer.time()"), await page.eval(
    "window.lcViewer.data.events.map((e) => e[0]).find((t) => t > window.lcViewer.data.t0 + 1e-6)"));
  assert.deepEqual(page.errors(), []);
});

test("the page fits a phone-sized viewport", async () => {
  const page = await open(demoUrl(), 390, 844, true);
  await page.eval("window.lcViewer.seek(430)");
  assert.ok(await page.eval("document.documentElement.scrollWidth <= window.innerWidth"), "no sideways scrolling");
  assert.equal(await page.eval("getComputedStyle(document.querySelector('.lc-main')).gridTemplateColumns.split(' ').length"), 1);
  save("viewer-phone.png", await page.screenshot(true));
  assert.deepEqual(page.errors(), []);
});

test("a plan file shows the planned timeline", async () => {
  const page = await open(pathToFileURL(join(OUT, "plan.html")).href);
  assert.deepEqual(page.errors(), []);
  const plan = JSON.parse(readFileSync(join(OUT, "plan.json"), "utf8"));
  assert.equal(await page.eval("window.lcViewer.data.source"), "plan");
  assert.equal(await page.eval("document.querySelectorAll('#lc-map .lc-uav-marker').length"),
    JSON.parse(readFileSync(join(DEMO, "powerline_scenario.json"), "utf8")).uavs.length);
  assert.equal(await page.eval("document.querySelectorAll('#lc-gantt rect.bar').length"),
    cliGanttBars(join(DEMO, "powerline_scenario.json"), join(OUT, "plan.json")));
  assert.equal(await page.eval("document.querySelectorAll('#lc-log li[data-category=fault]').length"), 0);
  // Mid-flight of the first UAV with steps, the marker flies.
  const first = plan.uavs.find((u) => u.steps.length > 0);
  await page.eval(`window.lcViewer.seek(${first.steps[0].start} - 0.5)`);
  const state = await page.eval(`document.querySelector('#lc-uavs .lc-uav[data-uav="${first.uav}"]').dataset.state`);
  assert.ok(["flying", "hovering", "working"].includes(state), state);
  save("viewer-plan.png", await page.screenshot());
});

test("ids with markup stay text", async () => {
  const hostile = '</script><img src=x onerror="window.lcHacked=1">&amp;';
  const scenario = JSON.parse(readFileSync(join(DEMO, "powerline_scenario.json"), "utf8"));
  const old = scenario.uavs[0].id;
  scenario.uavs[0].id = hostile;
  scenario.name = "<b>site</b> </script>";
  writeFileSync(join(OUT, "hostile.json"), JSON.stringify(scenario));
  const trace = readFileSync(join(DEMO, "powerline_trace.jsonl"), "utf8")
    .split(JSON.stringify(old)).join(JSON.stringify(hostile));
  writeFileSync(join(OUT, "hostile.jsonl"), trace);
  run(CLI, ["view", join(OUT, "hostile.json"), join(OUT, "hostile.jsonl"), "-o", join(OUT, "hostile.html")]);
  const page = await open(pathToFileURL(join(OUT, "hostile.html")).href);
  assert.deepEqual(page.errors(), []);
  assert.equal(await page.eval("document.querySelectorAll('img').length"), 0);
  assert.equal(await page.eval("window.lcHacked === undefined"), true);
  assert.equal(await page.eval("document.querySelector('#lc-uavs .lc-uav strong').textContent"), hostile);
  assert.equal(await page.eval("document.getElementById('lc-title').textContent"), scenario.name);
  assert.equal(await page.eval("document.title"), scenario.name + " - mission replay");
  assert.equal(await page.eval("document.querySelectorAll('script').length"), 2);
});

test("a 20-UAV, one-hour mission loads (time measured; < 2 s asserted with LINECREW_BROWSER_TIMING=1)", async () => {
  const dir = join(OUT, "big");
  mkdirSync(dir, { recursive: true });
  run(CLI, ["generate", "--uavs", "20", "--tasks", "200", "--seed", "3", "--arrival-spread", "2400", "-o", join(dir, "big.json")]);
  run(CLI, ["simulate", join(dir, "big.json"), "-o", join(dir, "big.jsonl")]);
  run(CLI, ["view", join(dir, "big.json"), join(dir, "big.jsonl"), "-o", join(dir, "big.html")]);
  const states = statesOf(join(dir, "big.jsonl"));
  const end = Math.max(...[...states.values()].map((l) => l[l.length - 1].t));
  assert.equal(states.size, 20);
  assert.ok(end >= 3600, `the mission lasts an hour or more (${end} s)`);
  const started = Date.now();
  const page = await open(pathToFileURL(join(dir, "big.html")).href);
  const wall = Date.now() - started;
  const ready = await page.eval("window.lcViewer.readyMs");
  assert.deepEqual(page.errors(), []);
  assert.equal(await page.eval("document.querySelectorAll('#lc-map .lc-uav-marker').length"), 20);
  const size = statSync(join(dir, "big.html")).size;
  const trace = statSync(join(dir, "big.jsonl")).size;
  const timings = await page.eval("window.lcViewer.timings");
  console.log(`20 UAVs x ${Math.round(end)} s: trace ${trace} bytes, page ${size} bytes, ` +
    `ready ${ready.toFixed(0)} ms after navigation start (${wall} ms from the test's navigate to ready); ` +
    `stages ${JSON.stringify(timings, (k, v) => (typeof v === "number" ? Math.round(v) : v))}`);
  // A wall-clock figure on a shared machine is a measurement, not a unit test: the < 2 s target
  // is asserted only when asked for (LINECREW_BROWSER_TIMING=1, on an otherwise idle machine).
  if (process.env.LINECREW_BROWSER_TIMING === "1") assert.ok(ready < 2000, `ready after ${ready} ms`);
  await page.eval(`window.lcViewer.seek(${Math.round(end / 2)})`);
  save("viewer-20uav.png", await page.screenshot());
});
