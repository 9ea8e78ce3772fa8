/**
 * The compile state of one preview, shared by the node previews (PreviewService) and the
 * main preview: the current stage (the latest compile, its program perhaps still linking)
 * and the good one (the last that linked, which is drawn). A new stage replaces the
 * current one; once its program links it becomes the good one; when it fails, or a
 * compile produces nothing, the good one stays and is drawn. Programs come from the
 * ProgramCache and are released when no slot holds them.
 */
import type { CachedProgram, CachedProgramState, ProgramCache } from './ProgramCache';

/** A compiled stage: anything holding one cached program. */
export interface SlotStage {
  readonly program: CachedProgram;
}

/** Current and last good stage of one preview; see the file comment. */
export class ProgramSlot<S extends SlotStage> {
  private currentStage: S | null = null;
  private goodStage: S | null = null;

  constructor(private readonly cache: ProgramCache) {}

  /** The latest compiled stage (its program may be pending or failed). */
  get current(): S | null {
    return this.currentStage;
  }

  /** The last stage whose program linked: what is drawn. */
  get good(): S | null {
    return this.goodStage;
  }

  /** Whether the current program is still compiling or linking. */
  get pending(): boolean {
    return this.currentStage?.program.state === 'pending';
  }

  /** Makes `stage` current; the stage it replaces is released unless it is the good one. Call settle() unless it is pending. */
  adopt(stage: S): void {
    const current = this.currentStage;
    if (current && current !== this.goodStage && current !== stage) this.cache.release(current.program);
    this.currentStage = stage;
  }

  /**
   * A compile failed: the current stage goes back to the good one. A program still linking
   * belongs to an earlier graph: settling it later would show that graph as if it were this one.
   */
  fallBack(): void {
    const current = this.currentStage;
    if (current && current !== this.goodStage) this.cache.release(current.program);
    this.currentStage = this.goodStage;
  }

  /** Asks the cache about a pending current program; true when it just finished (then call settle()). */
  poll(): boolean {
    const current = this.currentStage;
    return current !== null && current.program.state === 'pending' && this.cache.update(current.program) !== 'pending';
  }

  /** The current program's state; a ready one becomes the good stage (the old good one released). */
  settle(): CachedProgramState | null {
    const current = this.currentStage;
    if (!current) return null;
    if (current.program.state === 'ready' && this.goodStage !== current) {
      if (this.goodStage) this.cache.release(this.goodStage.program);
      this.goodStage = current;
    }
    return current.program.state;
  }

  /** The GL context came back: an unfinished current program is dropped. True when the preview must compile again. */
  restored(): boolean {
    const current = this.currentStage;
    if (!current || current.program.state === 'ready') return false;
    this.fallBack();
    return true;
  }

  /** Both stages (once each when they are the same), for updating their uniforms. */
  stages(): S[] {
    return [...new Set([this.currentStage, this.goodStage])].filter((s): s is S => s !== null);
  }

  /** Releases both programs; the slot is empty afterwards. */
  release(): void {
    for (const stage of this.stages()) this.cache.release(stage.program);
    this.currentStage = null;
    this.goodStage = null;
  }
}
