// The shared time cursor: play / pause, speed, scrubbing and keyboard shortcuts. Every view
// draws from the cursor time through one render(t, playing) callback.
LC.Player = class {
  constructor(data, render) {
    this.t0 = data.t0;
    this.t1 = data.t1 > data.t0 ? data.t1 : data.t0 + 1;
    this.t = this.t0;
    this.playing = false;
    this.render = render;
    this.playButton = document.getElementById("lc-play");
    this.speedSelect = document.getElementById("lc-speed");
    this.scrub = document.getElementById("lc-scrub");
    this.readout = document.getElementById("lc-time");
    this.speed = parseFloat(this.speedSelect.value);
    this.scrub.min = String(this.t0);
    this.scrub.max = String(this.t1);
    this.frame = this.frame.bind(this);
  }

  /** Moves the cursor to t (clamped to the mission) and redraws at once. */
  seek(t) {
    const value = Number(t);
    if (!Number.isFinite(value)) return;
    this.t = Math.min(this.t1, Math.max(this.t0, value));
    this.draw();
  }

  draw() {
    this.scrub.value = String(this.t);
    this.scrub.setAttribute("aria-valuetext", LC.formatTime(this.t) + " of " + LC.formatTime(this.t1));
    this.readout.textContent = LC.formatTime(this.t) + " / " + LC.formatTime(this.t1, 0);
    this.render(this.t, this.playing);
  }

  play() {
    if (this.playing) return;
    if (this.t >= this.t1) this.t = this.t0;
    this.playing = true;
    this.last = null;
    this.playButton.textContent = "\u275A\u275A";
    this.playButton.setAttribute("aria-label", "Pause");
    requestAnimationFrame(this.frame);
  }

  pause() {
    this.playing = false;
    this.playButton.textContent = "\u25B6";
    this.playButton.setAttribute("aria-label", "Play");
    this.draw();
  }

  toggle() { if (this.playing) this.pause(); else this.play(); }

  frame(now) {
    if (!this.playing) return;
    if (this.last !== null) {
      // At most a quarter second of wall time per frame, so a hidden tab does not leap ahead.
      const wall = Math.min(0.25, (now - this.last) / 1000);
      this.t = Math.min(this.t1, this.t + wall * this.speed);
    }
    this.last = now;
    if (this.t >= this.t1) { this.pause(); return; }
    this.draw();
    requestAnimationFrame(this.frame);
  }

  setSpeed(speed) {
    this.speed = speed;
    this.speedSelect.value = String(speed);
  }

  /** One step up (dir 1) or down (dir -1) the speed list. */
  stepSpeed(dir) {
    const options = [...this.speedSelect.options].map((o) => parseFloat(o.value));
    const i = options.indexOf(this.speed);
    const next = options[Math.min(options.length - 1, Math.max(0, (i < 0 ? 1 : i) + dir))];
    this.setSpeed(next);
  }

  /** Wires the toolbar and the keyboard; `neighbour(t, dir)` finds the next / previous event. */
  bind(neighbour) {
    this.playButton.addEventListener("click", () => this.toggle());
    document.getElementById("lc-back").addEventListener("click", () => this.seek(this.t - 10));
    document.getElementById("lc-fwd").addEventListener("click", () => this.seek(this.t + 10));
    this.speedSelect.addEventListener("change", () => { this.speed = parseFloat(this.speedSelect.value); });
    this.scrub.addEventListener("input", () => this.seek(parseFloat(this.scrub.value)));
    const help = document.getElementById("lc-help");
    const helpButton = document.getElementById("lc-help-button");
    const toggleHelp = () => {
      help.hidden = !help.hidden;
      helpButton.setAttribute("aria-expanded", String(!help.hidden));
    };
    helpButton.addEventListener("click", toggleHelp);
    document.addEventListener("keydown", (event) => {
      if (event.ctrlKey || event.metaKey || event.altKey) return;
      const target = event.target;
      const typing = target && (target.tagName === "SELECT" || (target.tagName === "INPUT" && target.type !== "range"));
      if (typing) return;
      const onScrub = target === this.scrub;
      const big = event.shiftKey ? 10 : 1;
      const jump = (t) => { if (t !== null) this.seek(t); };
      switch (event.key) {
        case " ": case "k": case "K":
          if (target && target.tagName === "BUTTON" && event.key === " ") return;  // the button's own click
          this.toggle(); break;
        case "ArrowLeft": this.seek(this.t - big); break;
        case "ArrowRight": this.seek(this.t + big); break;
        case "Home": this.seek(this.t0); break;
        case "End": this.seek(this.t1); break;
        case "+": case "=": this.stepSpeed(1); break;
        case "-": case "_": this.stepSpeed(-1); break;
        case "n": case "N": jump(neighbour(this.t, 1)); break;
        case "p": case "P": jump(neighbour(this.t, -1)); break;
        case "?": toggleHelp(); break;
        default: return;
      }
      if (onScrub || event.key === " " || event.key.startsWith("Arrow") || event.key === "Home" || event.key === "End") {
        event.preventDefault();
      }
    });
  }
};
