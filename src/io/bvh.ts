import {
  DecorumError,
  JOINT_COUNT,
  JOINT_NAMES,
  multiply,
  type Quat,
  type Recording,
  rotate,
  type Vec3,
} from '../core/index.js';
import { buildRecording, sourceFrames } from './build-recording.js';
import type { BvhNameProfile } from './bvh-names.js';
import { BVH_NAME_PROFILES, resolveBvhNames } from './bvh-names.js';
import type { Axis } from './euler.js';
import { eulerToQuat } from './euler.js';
import { GrowableFloat32, GrowableFloat64 } from './growable.js';
import { PLACEABLE, placeMissingJoints } from './place-missing-joints.js';
import type { TextSink } from './text-input.js';
import { LineSplitter } from './text-input.js';
import { plural, WarningLog } from './warnings.js';

/**
 * BVH motion capture, read line by line:
 * - Each joint's CHANNELS line is honoured as written: any subset and order of X/Y/Zposition and
 *   X/Y/Zrotation, so 6-channel joints and orders like "Zrotation Xrotation Yrotation" work. Rotations
 *   apply in the listed order (first listed outermost, see euler.ts); a joint's position channels
 *   replace its OFFSET on those axes (Blender's reading).
 * - Units: the rest skeleton's size decides between m, cm and mm (whichever makes it nearest 1.7 m),
 *   unless `unitScale` (metres per unit) is given. The axes are BVH's usual Y up, facing +Z, which is our
 *   world frame already.
 * - Joint names map to our 25 through bvh-names.ts (extendable); joints no rule finds and that can be
 *   placed from neighbours (hand tips, thumbs, ...) get confidence 0.5; others are an error.
 * - Frames: the `Frame Time` rate is resampled to 30 fps when it differs. A motion line with the wrong
 *   number of values or a value that is not a finite number is a bad frame (no body); fewer lines than
 *   `Frames:` says is a truncated file (error).
 */
export interface BvhReadOptions {
  /** Metres per BVH unit; detected from the skeleton's size when omitted. */
  unitScale?: number;
  /** Name profiles to try, most specific first (default BVH_NAME_PROFILES). */
  profiles?: readonly BvhNameProfile[];
}

interface BvhJoint {
  name: string;
  parent: number;
  offset: Vec3;
  /** Channel kinds in file order: 0-2 = X/Y/Z position, 3-5 = X/Y/Z rotation. */
  channels: number[];
  /** Index of this joint's first value in a motion line. */
  channelStart: number;
  children: number[];
  /** End Site offset, when the joint has one. */
  end: Vec3 | null;
}

/** End Sites shorter than this (metres) say nothing about where the bone points. */
const MIN_END_SITE_M = 0.01;
/** Length given to a leaf that has none: skull base to crown (the Head rule takes half of it, mid-head). */
const FALLBACK_END_M = 0.2;

const CHANNEL_KINDS = ['xposition', 'yposition', 'zposition', 'xrotation', 'yrotation', 'zrotation'];
const AXES: readonly Axis[] = ['X', 'Y', 'Z'];

enum S {
  Hierarchy,
  Frames,
  FrameTime,
  Motion,
}

export class BvhReader implements TextSink<Recording> {
  private readonly log: WarningLog;
  private readonly lines = new LineSplitter((l, n) => this.line(l, n));
  private state = S.Hierarchy;
  private readonly hierarchy: { text: string; line: number }[] = [];
  private joints: BvhJoint[] = [];
  private channelCount = 0;
  private declaredFrames = 0;
  private frameTime = 0;
  private frames = 0;
  private lastLine = 0;
  private names: ({ bvhIndex: number; along: number } | null)[] = [];
  private readonly missing = new Set<number>();
  private scale = 1;
  /** Per BVH joint: the End Site to use in place of a missing or zero-length one (source units), or null. */
  private fallbackEnd: (Vec3 | null)[] = [];
  private readonly times = new GrowableFloat64();
  private readonly present: number[] = [];
  /** 75 values (world metres) per motion frame. */
  private readonly poses = new GrowableFloat32();
  private readonly values: number[] = [];
  /** World position (source units) of every BVH joint and of its child-or-end-site target. */
  private world = new Float64Array(0);
  private readonly pose = new Float64Array(JOINT_COUNT * 3);

  constructor(
    private readonly file: string,
    private readonly options: BvhReadOptions = {},
  ) {
    this.log = new WarningLog(file);
  }

  write(text: string): void {
    this.lines.write(text);
  }

  private fail(message: string, line?: number, field?: string, frame?: number): DecorumError {
    return new DecorumError(message, { file: this.file, line, field, frame });
  }

  private line(raw: string, lineNo: number): void {
    const text = raw.trim();
    if (text === '') return;
    this.lastLine = lineNo;
    switch (this.state) {
      case S.Hierarchy:
        if (/^MOTION$/i.test(text)) {
          this.parseHierarchy();
          this.mapJoints();
          this.state = S.Frames;
        } else this.hierarchy.push({ text, line: lineNo });
        return;
      case S.Frames: {
        const m = /^Frames:\s*(\S+)$/i.exec(text);
        if (!m || !/^\d+$/.test(m[1]!)) {
          throw this.fail(`expected "Frames: <count>", got ${JSON.stringify(text.slice(0, 30))}`, lineNo, 'Frames');
        }
        this.declaredFrames = Number(m[1]);
        this.state = S.FrameTime;
        return;
      }
      case S.FrameTime: {
        const m = /^Frame\s+Time:\s*(\S+)$/i.exec(text);
        const t = m ? Number(m[1]) : NaN;
        if (!(t > 0) || !Number.isFinite(t)) {
          const got = JSON.stringify(text.slice(0, 30));
          throw this.fail(`expected "Frame Time: <seconds>", got ${got}`, lineNo, 'Frame Time');
        }
        // 0.0333333 means 30 fps: snap near-integer rates so long files do not drift off the grid.
        const fps = 1 / t;
        this.frameTime = Math.abs(fps - Math.round(fps)) < 0.01 ? 1 / Math.round(fps) : t;
        this.state = S.Motion;
        return;
      }
      case S.Motion:
        this.motion(text, lineNo);
    }
  }

  private parseHierarchy(): void {
    // Tokens, except that a ROOT/JOINT name is the rest of its line (3ds Max writes "Bip01 L Thigh").
    const tokens: { t: string; line: number }[] = [];
    for (const { text, line } of this.hierarchy) {
      const named = /^(ROOT|JOINT)\s+(.+?)\s*(\{)?$/i.exec(text);
      if (named) {
        tokens.push({ t: named[1]!.toUpperCase(), line }, { t: named[2]!, line });
        if (named[3]) tokens.push({ t: '{', line });
        continue;
      }
      const end = /^End\s+Site\s*(\{)?$/i.exec(text);
      if (end) {
        tokens.push({ t: 'END SITE', line });
        if (end[1]) tokens.push({ t: '{', line });
        continue;
      }
      for (const t of text.replace(/([{}])/g, ' $1 ').split(/\s+/)) if (t) tokens.push({ t, line });
    }
    let k = 0;
    const lastLine = (): number => tokens[Math.min(k, tokens.length - 1)]?.line ?? this.lastLine;
    const next = (what: string): string => {
      const tok = tokens[k++];
      if (!tok) throw this.fail(`the hierarchy ends early: expected ${what}`, this.lastLine);
      return tok.t;
    };
    const expect = (word: string): void => {
      const t = next(`"${word}"`);
      if (t.toUpperCase() !== word)
        throw this.fail(`expected "${word}", got ${JSON.stringify(t)}`, tokens[k - 1]!.line);
    };
    const num = (field: string): number => {
      const t = next(`a number (${field})`);
      const v = Number(t);
      if (!Number.isFinite(v))
        throw this.fail(`${field} must be a number, got ${JSON.stringify(t)}`, tokens[k - 1]!.line, field);
      return v;
    };
    const vec = (field: string): Vec3 => [num(field), num(field), num(field)];

    const joint = (parent: number): number => {
      const name = next('a joint name');
      const index = this.joints.length;
      const j: BvhJoint = { name, parent, offset: [0, 0, 0], channels: [], channelStart: 0, children: [], end: null };
      this.joints.push(j);
      if (parent >= 0) this.joints[parent]!.children.push(index);
      expect('{');
      for (;;) {
        const t = next('"}"').toUpperCase();
        if (t === 'OFFSET') j.offset = vec(`${name} OFFSET`);
        else if (t === 'CHANNELS') {
          const n = num(`${name} CHANNELS`);
          if (!Number.isInteger(n) || n < 0 || n > 6) {
            throw this.fail(`${name}: a joint has 0 to 6 channels, got ${n}`, tokens[k - 1]!.line, 'CHANNELS');
          }
          j.channelStart = this.channelCount;
          for (let c = 0; c < n; c++) {
            const ch = next('a channel name');
            const kind = CHANNEL_KINDS.indexOf(ch.toLowerCase());
            if (kind < 0)
              throw this.fail(`${name}: unknown channel ${JSON.stringify(ch)}`, tokens[k - 1]!.line, 'CHANNELS');
            j.channels.push(kind);
          }
          this.channelCount += n;
        } else if (t === 'JOINT') joint(index);
        else if (t === 'END SITE') {
          expect('{');
          expect('OFFSET');
          const o = vec(`${name} End Site OFFSET`);
          j.end ??= o;
          expect('}');
        } else if (t === '}') return index;
        else throw this.fail(`unexpected ${JSON.stringify(t)} in joint ${name}`, lastLine());
      }
    };

    if (tokens[0]?.t.toUpperCase() !== 'HIERARCHY')
      throw this.fail('not a BVH file: no HIERARCHY', tokens[0]?.line ?? 1);
    k = 1;
    while (k < tokens.length) {
      expect('ROOT');
      joint(-1);
    }
    if (!this.joints.length) throw this.fail('the BVH hierarchy has no ROOT', tokens[0]!.line);
    this.hierarchy.length = 0;
  }

  private motion(text: string, lineNo: number): void {
    const frame = this.frames++;
    if (frame >= this.declaredFrames) return;
    const v = text.split(/\s+/);
    this.times.push(frame * this.frameTime);
    const bad = (field: string, message: string): void => {
      this.log.badFrame({ line: lineNo, frame, field, message });
      this.present.push(0);
      this.poses.reserve(JOINT_COUNT * 3);
    };
    if (v.length !== this.channelCount)
      return bad('', `${v.length} values, expected ${this.channelCount} (one per channel)`);
    this.values.length = 0;
    for (let i = 0; i < v.length; i++) {
      const x = Number(v[i]);
      if (!Number.isFinite(x)) {
        const j = this.joints.find((jt) => i >= jt.channelStart && i < jt.channelStart + jt.channels.length)!;
        const ch = CHANNEL_KINDS[j.channels[i - j.channelStart]!]!;
        return bad(`${j.name} ${ch}`, `not a finite number: ${JSON.stringify(v[i]!.slice(0, 20))}`);
      }
      this.values.push(x);
    }
    this.present.push(1);
    this.forwardKinematics(this.values);
    const out = this.world;
    const pose = this.pose;
    for (let j = 0; j < JOINT_COUNT; j++) {
      const r = this.names[j];
      if (!r) continue;
      const b = r.bvhIndex * 6;
      for (let k = 0; k < 3; k++)
        pose[j * 3 + k] = (out[b + k]! + (out[b + 3 + k]! - out[b + k]!) * r.along) * this.scale;
    }
    if (this.missing.size) placeMissingJoints(pose, this.missing);
    const at = this.poses.reserve(JOINT_COUNT * 3);
    this.poses.data.set(pose, at);
  }

  /** Fills this.world for one frame's channel values. */
  private forwardKinematics(values: readonly number[]): void {
    const n = this.joints.length;
    const out = this.world;
    const W: Quat[] = new Array<Quat>(n);
    for (let i = 0; i < n; i++) {
      const j = this.joints[i]!;
      const t: Vec3 = [j.offset[0], j.offset[1], j.offset[2]];
      const axes: Axis[] = [];
      const angles: number[] = [];
      for (let c = 0; c < j.channels.length; c++) {
        const kind = j.channels[c]!;
        const x = values[j.channelStart + c]!;
        if (kind < 3) t[kind] = x;
        else {
          axes.push(AXES[kind - 3]!);
          angles.push(x);
        }
      }
      const local = eulerToQuat(axes, angles);
      let p: Vec3;
      if (j.parent < 0) {
        W[i] = local;
        p = t;
      } else {
        const Wp = W[j.parent]!;
        W[i] = multiply(Wp, local);
        const d = rotate(Wp, t);
        const o = j.parent * 6;
        p = [out[o]! + d[0], out[o + 1]! + d[1], out[o + 2]! + d[2]];
      }
      out[i * 6] = p[0];
      out[i * 6 + 1] = p[1];
      out[i * 6 + 2] = p[2];
    }
    // Targets once every joint is placed: a joint's first child, else its End Site, else itself.
    for (let i = 0; i < n; i++) {
      const j = this.joints[i]!;
      let q: Vec3;
      if (j.children.length) {
        const c = j.children[0]!;
        q = [out[c * 6]!, out[c * 6 + 1]!, out[c * 6 + 2]!];
      } else if (j.end || this.fallbackEnd[i]) {
        // A leaf without a usable End Site (zero length) gets one along its own rest direction, turned by
        // its own rotation: a head then keeps its tilt instead of collapsing onto the skull base.
        const d = rotate(W[i]!, this.fallbackEnd[i] ?? j.end!);
        q = [out[i * 6]! + d[0], out[i * 6 + 1]! + d[1], out[i * 6 + 2]! + d[2]];
      } else q = [out[i * 6]!, out[i * 6 + 1]!, out[i * 6 + 2]!];
      out[i * 6 + 3] = q[0];
      out[i * 6 + 4] = q[1];
      out[i * 6 + 5] = q[2];
    }
  }

  end(): Recording {
    this.lines.end();
    if (this.state === S.Hierarchy) {
      if (this.joints.length || this.hierarchy.length)
        throw this.fail('truncated: the file ends before MOTION', this.lastLine);
      throw this.fail('empty BVH file');
    }
    if (this.state !== S.Motion)
      throw this.fail('truncated: the file ends before "Frames:" and "Frame Time:"', this.lastLine);
    if (this.frames < this.declaredFrames) {
      const message = `truncated: "Frames: ${this.declaredFrames}" but the file ends after ${this.frames} frames`;
      throw this.fail(message, this.lastLine, undefined, this.frames);
    }
    if (this.frames > this.declaredFrames) {
      const extra = plural(this.frames - this.declaredFrames, 'motion line');
      this.log.note(`${extra} after the declared ${this.declaredFrames} frames ignored`);
    }
    if (this.declaredFrames === 0) throw this.fail('the BVH has 0 frames', undefined, 'Frames');

    const n = this.declaredFrames;
    const src = sourceFrames(n);
    src.times.set(this.times.view());
    src.positions.set(this.poses.view());
    for (let f = 0; f < n; f++) {
      if (!this.present[f]) continue;
      src.present[f] = 1;
      for (let j = 0; j < JOINT_COUNT; j++) src.confidence[f * JOINT_COUNT + j] = this.missing.has(j) ? 0.5 : 1;
    }
    return buildRecording(src, { format: 'bvh', bodiesSeen: ['0'], bodyChosen: '0' }, this.log);
  }

  /** Our 25 joints in the BVH skeleton, and its units; right after the hierarchy, before any frame. */
  private mapJoints(): void {
    const bvhNames = this.joints.map((j) => j.name);
    const { profile, joints: names } = resolveBvhNames(bvhNames, this.options.profiles ?? BVH_NAME_PROFILES);
    names.forEach((r, j) => {
      if (r) return;
      if (!PLACEABLE.includes(JOINT_NAMES[j]!)) {
        throw this.fail(
          `no BVH joint for ${JOINT_NAMES[j]} (joints: ${bvhNames.join(', ')}); add its name to the BVH name table`,
          undefined,
          JOINT_NAMES[j],
        );
      }
      this.missing.add(j);
    });
    if (this.missing.size) {
      const placed = [...this.missing].map((j) => JOINT_NAMES[j]).join(', ');
      this.log.note(`no BVH joint for ${placed}: placed from neighbouring joints (confidence 0.5)`);
    }
    if (profile !== 'kinect') this.log.note(`BVH joint names read with the "${profile}" name table`);
    this.names = names;
    this.scale = this.options.unitScale ?? this.detectUnits();
    this.fallbackEnd = this.joints.map((j, i) => {
      const used = names.some((r) => r && r.bvhIndex === i && r.along > 0);
      const endLength = j.end ? Math.hypot(j.end[0], j.end[1], j.end[2]) * this.scale : 0;
      if (!used || j.children.length || endLength >= MIN_END_SITE_M) return null;
      const n = Math.hypot(j.offset[0], j.offset[1], j.offset[2]);
      const dir: Vec3 = n > 0 ? [j.offset[0] / n, j.offset[1] / n, j.offset[2] / n] : [0, 1, 0];
      this.log.note(
        `${j.name} has no usable End Site: its end placed ${FALLBACK_END_M} m along its own rest direction, turned with it`,
      );
      return [
        dir[0] * (FALLBACK_END_M / this.scale),
        dir[1] * (FALLBACK_END_M / this.scale),
        dir[2] * (FALLBACK_END_M / this.scale),
      ] as Vec3;
    });
    this.world = new Float64Array(this.joints.length * 6);
  }

  /** Metres per unit: m, cm or mm, whichever puts the rest skeleton's largest extent nearest 1.7 m. */
  private detectUnits(): number {
    const rest: Vec3[] = [];
    const lo: Vec3 = [Infinity, Infinity, Infinity];
    const hi: Vec3 = [-Infinity, -Infinity, -Infinity];
    const grow = (p: Vec3): void => {
      for (let k = 0; k < 3; k++) {
        lo[k] = Math.min(lo[k]!, p[k]!);
        hi[k] = Math.max(hi[k]!, p[k]!);
      }
    };
    this.joints.forEach((j, i) => {
      const base = j.parent >= 0 ? rest[j.parent]! : ([0, 0, 0] as Vec3);
      rest[i] = [base[0] + j.offset[0], base[1] + j.offset[1], base[2] + j.offset[2]];
      grow(rest[i]!);
      if (j.end) grow([rest[i]![0] + j.end[0], rest[i]![1] + j.end[1], rest[i]![2] + j.end[2]]);
    });
    const extent = Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
    if (!(extent > 0)) return 1;
    const units: [string, number][] = [
      ['m', 1],
      ['cm', 0.01],
      ['mm', 0.001],
    ];
    const misfit = (u: [string, number]): number => Math.abs(Math.log((extent * u[1]) / 1.7));
    const [name, s] = units.reduce((best, u) => (misfit(u) < misfit(best) ? u : best));
    this.log.note(`BVH units taken as ${name} (rest skeleton ${Math.round(extent * s * 100) / 100} m across)`);
    return s;
  }
}

export function readBvhText(text: string, file = 'input.bvh', options?: BvhReadOptions): Recording {
  const r = new BvhReader(file, options);
  r.write(text);
  return r.end();
}
