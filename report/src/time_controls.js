// Play, pause, a time slider over the scene's frames and a playback speed; calls
// onFrame(frame, time) whenever the shown frame changes.
const kSpeeds = [0.1, 0.25, 0.5, 1, 2, 4];

export class TimeControls {
  constructor(container, times, onFrame) {
    this.times = times;
    this.onFrame = onFrame;
    this.frame = 0;
    this.playing = false;

    const bar = document.createElement('div');
    bar.className = 'time-controls';
    this.button = document.createElement('button');
    this.button.type = 'button';
    this.button.id = 'play';
    this.button.textContent = 'Play';
    this.button.addEventListener('click', () => (this.playing ? this.pause() : this.play()));

    this.slider = document.createElement('input');
    this.slider.type = 'range';
    this.slider.id = 'time-slider';
    this.slider.min = '0';
    this.slider.max = String(times.length - 1);
    this.slider.value = '0';
    this.slider.setAttribute('aria-label', 'time');
    this.slider.addEventListener('input', () => {
      this.pause();
      this.show(Number(this.slider.value));
    });

    this.speed = document.createElement('select');
    this.speed.id = 'speed';
    this.speed.setAttribute('aria-label', 'playback speed');
    for (const s of kSpeeds) {
      const option = document.createElement('option');
      option.value = String(s);
      option.textContent = `${s}×`;
      option.selected = s === 1;
      this.speed.append(option);
    }

    this.readout = document.createElement('output');
    this.readout.id = 'time-readout';
    bar.append(this.button, this.slider, this.speed, this.readout);
    container.append(bar);
  }

  /// Shows a frame: the slider, the read-out, and the caller's view.
  show(frame) {
    this.frame = Math.max(0, Math.min(this.times.length - 1, frame));
    this.slider.value = String(this.frame);
    const time = this.times[this.frame];
    this.readout.textContent = `t = ${time.toFixed(3)} s`;
    this.onFrame(this.frame, time);
  }

  emit() {
    this.show(this.frame);
  }

  play() {
    if (this.frame >= this.times.length - 1) this.show(0);
    this.playing = true;
    this.button.textContent = 'Pause';
    const startWall = performance.now();
    const startTime = this.times[this.frame];
    const step = (now) => {
      if (!this.playing) return;
      const t = startTime + ((now - startWall) / 1000) * Number(this.speed.value);
      let frame = this.frame;
      while (frame + 1 < this.times.length && this.times[frame + 1] <= t) ++frame;
      if (frame !== this.frame) this.show(frame);
      if (frame >= this.times.length - 1) this.pause();
      else requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  }

  pause() {
    this.playing = false;
    this.button.textContent = 'Play';
  }
}
