// Undo and redo over whole lab states: one step per gesture, tap, typed value, preset, reset, mode or robot switch (issue 10 §7).

/** A state the lab can go back to exactly. */
export type Snapshot = {
  /** Equal keys are the same state (the link query, robot included): no step is recorded between them. */
  key: string;
  /**
   * Changes of this part (robot, mode, a preset or reset) are the discrete ones that Back and Forward move between;
   * other changes (drags, taps, typed values) replace the current browser history entry.
   */
  discrete: string;
  /** Puts the lab back as it was when the snapshot was taken (no rounding). */
  restore: () => void;
};

export type StepKind = 'none' | 'step' | 'discrete';

/** Steps kept; the oldest are dropped beyond it. */
const LIMIT = 200;

export class UndoHistory {
  private settled: Snapshot;
  private readonly undos: Snapshot[] = [];
  private readonly redos: Snapshot[] = [];
  private restoring = false;

  constructor(private readonly take: () => Snapshot) {
    this.settled = take();
  }

  get canUndo(): boolean {
    return this.undos.length > 0;
  }

  get canRedo(): boolean {
    return this.redos.length > 0;
  }

  /**
   * The state may have changed. While a gesture is in progress (`busy`) nothing is recorded: the whole gesture becomes
   * one step when it ends (call again then). Returns what was recorded.
   */
  changed(busy: boolean): StepKind {
    if (busy || this.restoring) return 'none';
    const now = this.take();
    if (now.key === this.settled.key && now.discrete === this.settled.discrete) return 'none';
    this.undos.push(this.settled);
    if (this.undos.length > LIMIT) this.undos.shift();
    this.redos.length = 0;
    const kind: StepKind = now.discrete !== this.settled.discrete ? 'discrete' : 'step';
    this.settled = now;
    return kind;
  }

  /**
   * The state was corrected, not changed by the student (a link's value refused once the code that reads it loaded):
   * what is on screen now is the settled state, with no step to undo back to the refused value.
   */
  corrected(): void {
    if (!this.restoring) this.settled = this.take();
  }

  /** Back one step; false when there is none (or a gesture is in progress). */
  undo(busy = false): boolean {
    return this.move(this.undos, this.redos, busy);
  }

  /** Forward one undone step; false when there is none. */
  redo(busy = false): boolean {
    return this.move(this.redos, this.undos, busy);
  }

  private move(from: Snapshot[], to: Snapshot[], busy: boolean): boolean {
    if (busy) return false;
    // A change not yet recorded (the frame after a tap) is recorded first, so undo takes back that one.
    this.changed(false);
    const target = from.pop();
    if (!target) return false;
    to.push(this.settled);
    this.restoring = true;
    try {
      target.restore();
    } finally {
      this.restoring = false;
    }
    // Taken again after restoring: the key of what is now on screen, with a fresh restore for it.
    this.settled = this.take();
    return true;
  }
}
