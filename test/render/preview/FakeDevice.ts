/** A Device that records calls instead of drawing: lets the cache and scheduler be tested in Node. */
import type {
  Device,
  DeviceStats,
  DrawParams,
  MeshData,
  MeshHandle,
  ProgramHandle,
  ProgramResult,
  TargetFormat,
  TargetHandle,
} from '../../../src/render/Device';

export class FakeDevice implements Device {
  readonly info = { kind: 'fake', renderer: 'fake', version: 'fake', maxTextureSize: 4096, maxRenderbufferSize: 4096 };
  compiles = 0;
  links = 0;
  drawCount = 0;
  readonly live = new Map<number, { vs: string; fs: string }>();
  readonly deleted: number[] = [];
  readonly drawsLog: DrawParams[] = [];
  /** Fragment sources containing this marker fail to compile. */
  failMarker = '#error';
  private next = 1;

  get stats(): DeviceStats {
    return { shaderCompiles: this.compiles, programLinks: this.links, draws: this.drawCount };
  }
  createProgram(vs: string, fs: string): ProgramResult {
    this.compiles += 2;
    this.links++;
    if (fs.includes(this.failMarker))
      return { ok: false, error: { stage: 'fragment', log: 'ERROR: 0:3: syntax error' } };
    const id = this.next++;
    this.live.set(id, { vs, fs });
    return { ok: true, program: { id } };
  }
  deleteProgram(p: ProgramHandle): void {
    this.live.delete(p.id);
    this.deleted.push(p.id);
  }
  createMesh(_m: MeshData): MeshHandle {
    return { id: this.next++ };
  }
  deleteMesh(): void {}
  createTarget(width: number, height: number, format: TargetFormat): TargetHandle {
    return { id: this.next++, width, height, format };
  }
  deleteTarget(): void {}
  draw(params: DrawParams): void {
    this.drawCount++;
    this.drawsLog.push(params);
  }
  readPixels(t: TargetHandle): Uint8Array | Float32Array {
    return t.format === 'rgba32f' ? new Float32Array(t.width * t.height * 4) : new Uint8Array(t.width * t.height * 4);
  }
  dispose(): void {}
}
