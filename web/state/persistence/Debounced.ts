/** Runs `task` once `delay` ms after the last `schedule()`; `flush()` runs a pending one at once. */
export class Debounced {
  private timer: ReturnType<typeof setTimeout> | null = null;

  constructor(private readonly task: () => void, private readonly delay: number) {}

  schedule(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = setTimeout(() => this.flush(), this.delay);
  }

  /** Runs the pending task now (nothing when none is pending). */
  flush(): void {
    if (this.timer === null) return;
    clearTimeout(this.timer);
    this.timer = null;
    this.task();
  }

  cancel(): void {
    if (this.timer !== null) clearTimeout(this.timer);
    this.timer = null;
  }
}
