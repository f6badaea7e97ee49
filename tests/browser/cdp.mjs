// A minimal Chrome DevTools Protocol client over --remote-debugging-pipe: starts the system
// Chromium headless (no browser download, no network: every background service is off and the
// pages are local files), attaches to one page and sends commands to it.
import { spawn } from "node:child_process";
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";

const FLAGS = [
  "--headless",
  "--no-sandbox",
  "--disable-gpu",
  "--disable-quic",
  "--no-first-run",
  "--no-default-browser-check",
  "--disable-background-networking",
  "--disable-component-update",
  "--disable-sync",
  "--disable-extensions",
  "--disable-default-apps",
  "--disable-features=Translate,MediaRouter,OptimizationHints",
  "--mute-audio",
  "--hide-scrollbars",
  "--remote-debugging-pipe",
];

export class Browser {
  /** Starts Chromium; `executable` defaults to /usr/bin/chromium. */
  static async launch(executable = "/usr/bin/chromium") {
    const profile = mkdtempSync(join(tmpdir(), "linecrew-chromium-"));
    const child = spawn(executable, [...FLAGS, `--user-data-dir=${profile}`, "about:blank"], {
      stdio: ["ignore", "ignore", "pipe", "pipe", "pipe"],
    });
    const browser = new Browser(child, profile);
    await browser.send("Target.setDiscoverTargets", { discover: true });
    return browser;
  }

  constructor(child, profile) {
    this.child = child;
    this.profile = profile;
    this.nextId = 1;
    this.pending = new Map();
    this.listeners = [];
    this.stderr = "";
    this.exited = false;
    child.stderr.on("data", (chunk) => { this.stderr = (this.stderr + chunk).slice(-20000); });
    child.on("exit", () => {
      this.exited = true;
      for (const { reject } of this.pending.values()) reject(new Error("chromium exited:\n" + this.stderr));
      this.pending.clear();
    });
    let buffer = "";
    child.stdio[4].on("data", (chunk) => {
      buffer += chunk.toString("utf8");
      let end;
      while ((end = buffer.indexOf("\0")) >= 0) {
        const message = JSON.parse(buffer.slice(0, end));
        buffer = buffer.slice(end + 1);
        this.dispatch(message);
      }
    });
  }

  dispatch(message) {
    if (message.id !== undefined) {
      const waiter = this.pending.get(message.id);
      if (!waiter) return;
      this.pending.delete(message.id);
      if (message.error) waiter.reject(new Error(waiter.method + ": " + message.error.message));
      else waiter.resolve(message.result);
      return;
    }
    for (const listener of this.listeners) listener(message);
  }

  /** Sends a command (to the page session when `sessionId` is given); resolves with its result. */
  send(method, params = {}, sessionId = undefined, timeoutMs = 30000) {
    if (this.exited) return Promise.reject(new Error("chromium is not running:\n" + this.stderr));
    const id = this.nextId++;
    const message = { id, method, params };
    if (sessionId) message.sessionId = sessionId;
    return new Promise((resolve, reject) => {
      const timer = setTimeout(() => {
        this.pending.delete(id);
        reject(new Error(method + ": no answer within " + timeoutMs + " ms"));
      }, timeoutMs);
      this.pending.set(id, {
        method,
        resolve: (v) => { clearTimeout(timer); resolve(v); },
        reject: (e) => { clearTimeout(timer); reject(e); },
      });
      this.child.stdio[3].write(JSON.stringify(message) + "\0");
    });
  }

  /** Opens a new page (tab) and attaches to it. */
  async newPage() {
    const { targetId } = await this.send("Target.createTarget", { url: "about:blank" });
    const { sessionId } = await this.send("Target.attachToTarget", { targetId, flatten: true });
    const page = new Page(this, sessionId, targetId);
    await page.init();
    return page;
  }

  /** Stops Chromium (the process this client started, by its id) and removes its profile. */
  async close() {
    if (!this.exited) {
      try { await this.send("Browser.close", {}, undefined, 5000); } catch { /* killed below */ }
      await new Promise((resolve) => {
        if (this.exited) return resolve();
        const timer = setTimeout(() => { this.child.kill("SIGKILL"); }, 5000);
        this.child.once("exit", () => { clearTimeout(timer); resolve(); });
      });
    }
    rmSync(this.profile, { recursive: true, force: true });
  }
}

export class Page {
  constructor(browser, sessionId, targetId) {
    this.browser = browser;
    this.sessionId = sessionId;
    this.targetId = targetId;
    this.console = [];     // {type, text}
    this.exceptions = [];  // text
    this.requests = [];    // URLs the page asked for
    this.loadWaiters = [];
    browser.listeners.push((m) => { if (m.sessionId === sessionId) this.onEvent(m); });
  }

  async init() {
    await Promise.all([
      this.send("Page.enable"),
      this.send("Runtime.enable"),
      this.send("Log.enable"),
      this.send("Network.enable"),
    ]);
  }

  send(method, params = {}, timeoutMs = 30000) {
    return this.browser.send(method, params, this.sessionId, timeoutMs);
  }

  onEvent({ method, params }) {
    if (method === "Runtime.consoleAPICalled") {
      const text = params.args.map((a) => (a.value !== undefined ? String(a.value) : a.description || a.type)).join(" ");
      this.console.push({ type: params.type, text });
    } else if (method === "Runtime.exceptionThrown") {
      const d = params.exceptionDetails;
      this.exceptions.push((d.exception && d.exception.description) || d.text);
    } else if (method === "Log.entryAdded") {
      this.console.push({ type: params.entry.level, text: params.entry.text, source: params.entry.source });
    } else if (method === "Network.requestWillBeSent") {
      this.requests.push(params.request.url);
    } else if (method === "Page.loadEventFired") {
      for (const resolve of this.loadWaiters.splice(0)) resolve();
    }
  }

  /** Console errors and uncaught exceptions so far. */
  errors() {
    return [
      ...this.console.filter((c) => c.type === "error").map((c) => "console: " + c.text),
      ...this.exceptions.map((e) => "exception: " + e),
    ];
  }

  async viewport(width, height, mobile = false, scale = 1) {
    await this.send("Emulation.setDeviceMetricsOverride", { width, height, deviceScaleFactor: scale, mobile });
  }

  async goto(url, timeoutMs = 30000) {
    const loaded = new Promise((resolve, reject) => {
      this.loadWaiters.push(resolve);
      setTimeout(() => reject(new Error("page did not load within " + timeoutMs + " ms")), timeoutMs);
    });
    const result = await this.send("Page.navigate", { url });
    if (result.errorText) throw new Error("navigation failed: " + result.errorText);
    await loaded;
  }

  /** Evaluates an expression in the page and returns its (JSON) value. */
  async eval(expression) {
    const result = await this.send("Runtime.evaluate", { expression, returnByValue: true, awaitPromise: true });
    if (result.exceptionDetails) {
      const d = result.exceptionDetails;
      throw new Error("evaluation failed: " + ((d.exception && d.exception.description) || d.text));
    }
    return result.result.value;
  }

  async waitFor(expression, timeoutMs = 10000) {
    const until = Date.now() + timeoutMs;
    while (Date.now() < until) {
      if (await this.eval(expression)) return;
      await new Promise((r) => setTimeout(r, 50));
    }
    throw new Error("timed out waiting for " + expression);
  }

  /** A real mouse click at the centre of the first element matching `selector`. */
  async click(selector) {
    const box = await this.eval(`(() => {
      const e = document.querySelector(${JSON.stringify(selector)});
      if (!e) return null;
      e.scrollIntoView({ block: "center", inline: "center" });
      const r = e.getBoundingClientRect();
      return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
    })()`);
    if (!box) throw new Error("no element " + selector);
    for (const type of ["mouseMoved", "mousePressed", "mouseReleased"]) {
      await this.send("Input.dispatchMouseEvent", { type, x: box.x, y: box.y, button: "left", clickCount: 1 });
    }
  }

  /** A real key press (key names as in KeyboardEvent.key; text keys like " " or "k"). */
  async press(key, code, keyCode) {
    const text = key.length === 1 ? key : undefined;
    const common = { key, code, windowsVirtualKeyCode: keyCode, nativeVirtualKeyCode: keyCode };
    await this.send("Input.dispatchKeyEvent", { type: text ? "keyDown" : "rawKeyDown", text, ...common });
    await this.send("Input.dispatchKeyEvent", { type: "keyUp", ...common });
  }

  /** Saves a PNG screenshot of the viewport (or the whole page with fullPage). */
  async screenshot(fullPage = false) {
    const params = { format: "png", captureBeyondViewport: fullPage };
    if (fullPage) {
      const { cssContentSize } = await this.send("Page.getLayoutMetrics");
      params.clip = { x: 0, y: 0, width: cssContentSize.width, height: cssContentSize.height, scale: 1 };
    }
    const { data } = await this.send("Page.captureScreenshot", params);
    return Buffer.from(data, "base64");
  }
}
