import { DecorumError, JOINT_COUNT, type Recording } from '../core/index.js';
import { AZURE_CONFIDENCE, AZURE_FOR_JOINT, AZURE_JOINT_COUNT, AZURE_JOINT_NAMES, MM } from './azure-joints.js';
import { BodyTracks, chooseMainBody } from './body-tracks.js';
import { buildRecording, sourceFrames } from './build-recording.js';
import { JsonItemStream } from './json-stream.js';
import type { TextSink } from './text-input.js';
import { kind, plural, WarningLog } from './warnings.js';

/**
 * Reader for Azure Kinect Body Tracking offline_processor JSON (see azure-joints.ts for the joint
 * mapping and axes). The document streams through JsonItemStream one frame at a time; every body is
 * kept by body_id in its 32 source joints (mm, camera space) until the end, when the main performer is
 * chosen and mapped. Needs ~0.5 KB per body per frame, against ~13 KB of JSON.
 *
 * Used per frame: timestamp_usec, bodies[].body_id, bodies[].joint_positions, optional
 * bodies[].confidence_level. joint_orientations are not read: features come from positions for every
 * source. A malformed body is dropped from its frame (warning); a malformed frame becomes no body.
 */
export class AzureJsonReader implements TextSink<Recording> {
  private readonly tracks = new BodyTracks(AZURE_JOINT_COUNT);
  private readonly parser: JsonItemStream;
  private readonly log: WarningLog;
  private jointNames: unknown;
  private numBodiesMismatch = 0;
  private readonly pos = new Float64Array(AZURE_JOINT_COUNT * 3);
  private readonly conf = new Float64Array(AZURE_JOINT_COUNT);

  constructor(private readonly file: string) {
    this.log = new WarningLog(file);
    this.parser = new JsonItemStream(
      'frames',
      {
        onItem: (v, i) => this.frame(v, i),
        onTopKey: (k, v) => {
          if (k === 'frames') throw new DecorumError('"frames" must be an array', { file, field: 'frames' });
          if (k === 'joint_names') this.jointNames = v;
        },
      },
      file,
    );
  }

  write(text: string): void {
    this.parser.write(text);
  }

  end(): Recording {
    this.parser.end();
    if (!this.parser.streamSeen) {
      const message = 'not an Azure Kinect offline_processor JSON: no "frames" array';
      throw new DecorumError(message, { file: this.file, field: 'frames' });
    }
    if (this.tracks.frameCount === 0)
      throw new DecorumError('the "frames" array is empty', { file: this.file, field: 'frames' });
    const index = this.sourceIndex();
    const choice = chooseMainBody(this.tracks);
    if (!choice) throw this.log.noBodyError();
    if (choice.note) this.log.note(choice.note);
    if (this.numBodiesMismatch) {
      const n = plural(this.numBodiesMismatch, 'frame');
      this.log.note(`num_bodies disagrees with the bodies array in ${n}; the array was used`);
    }

    const n = this.tracks.frameCount;
    const src = sourceFrames(n);
    src.times.set(this.tracks.times.view());
    const t = choice.track;
    const P = AZURE_JOINT_COUNT * 3;
    for (let k = 0; k < t.frames.length; k++) {
      const f = t.frames.data[k]!;
      src.present[f] = 1;
      for (let j = 0; j < JOINT_COUNT; j++) {
        const a = index[j]!;
        const o = (f * JOINT_COUNT + j) * 3;
        src.positions[o] = t.positions.data[k * P + a * 3]! / MM;
        src.positions[o + 1] = -t.positions.data[k * P + a * 3 + 1]! / MM;
        src.positions[o + 2] = -t.positions.data[k * P + a * 3 + 2]! / MM;
        src.confidence[f * JOINT_COUNT + j] = t.confidence.data[k * AZURE_JOINT_COUNT + a]!;
      }
    }
    return buildRecording(
      src,
      { format: 'azure-json', bodiesSeen: [...this.tracks.bodies.keys()], bodyChosen: t.id },
      this.log,
    );
  }

  /** Position in the file's joint list of the Azure joint behind each of our 25 (joint_names wins). */
  private sourceIndex(): number[] {
    const names = this.jointNames;
    if (names === undefined) return [...AZURE_FOR_JOINT];
    const field = 'joint_names';
    if (!Array.isArray(names) || names.length !== AZURE_JOINT_COUNT || !names.every((s) => typeof s === 'string')) {
      throw new DecorumError(`joint_names must list ${AZURE_JOINT_COUNT} names`, { file: this.file, field });
    }
    const upper = names.map((s: string) => s.toUpperCase().replace('SPINE_NAVAL', 'SPINE_NAVEL'));
    return AZURE_FOR_JOINT.map((a) => {
      const i = upper.indexOf(AZURE_JOINT_NAMES[a]!);
      if (i < 0) throw new DecorumError(`joint_names has no ${AZURE_JOINT_NAMES[a]}`, { file: this.file, field });
      return i;
    });
  }

  private frame(v: unknown, index: number): void {
    if (!isRecord(v)) {
      this.tracks.addFrame(NaN);
      this.log.badFrame({ frame: index, message: `a frame must be an object, got ${kind(v)}` });
      return;
    }
    const ts = v.timestamp_usec;
    const ok = typeof ts === 'number' && Number.isFinite(ts);
    this.tracks.addFrame(ok ? ts / 1e6 : NaN);
    if (!ok) {
      this.log.badFrame({
        frame: index,
        field: 'timestamp_usec',
        message: `timestamp_usec must be a number, got ${kind(ts)}`,
      });
      return;
    }
    const bodies = v.bodies;
    if (!Array.isArray(bodies)) {
      this.log.badFrame({ frame: index, field: 'bodies', message: `bodies must be an array, got ${kind(bodies)}` });
      return;
    }
    if (typeof v.num_bodies === 'number' && v.num_bodies !== bodies.length) this.numBodiesMismatch++;
    for (let b = 0; b < bodies.length; b++) {
      const problem = this.body(bodies[b], b);
      if (problem) {
        this.log.badFrame({ frame: index, ...problem });
        continue;
      }
      const id = bodyId((bodies[b] as Record<string, unknown>).body_id)!;
      if (!this.tracks.addBody(id, this.pos, this.conf)) {
        const message = `body_id ${id} appears twice in the frame; the second was ignored`;
        this.log.badFrame({ frame: index, field: `bodies[${b}].body_id`, message });
      }
    }
  }

  /** Checks one body and leaves its joints in this.pos / this.conf; returns the problem if any. */
  private body(b: unknown, i: number): { field: string; message: string } | null {
    const at = `bodies[${i}]`;
    if (!isRecord(b)) return { field: at, message: `a body must be an object, got ${kind(b)}` };
    const id = bodyId(b.body_id);
    if (id === null)
      return { field: `${at}.body_id`, message: `body_id must be a number or string, got ${kind(b.body_id)}` };
    const jp = b.joint_positions;
    const field = `${at}.joint_positions`;
    if (!Array.isArray(jp)) return { field, message: `body ${id}: joint_positions must be an array, got ${kind(jp)}` };
    if (jp.length !== AZURE_JOINT_COUNT) {
      return {
        field,
        message: `body ${id}: wrong joint count: ${jp.length} joint positions, expected ${AZURE_JOINT_COUNT}`,
      };
    }
    for (let j = 0; j < AZURE_JOINT_COUNT; j++) {
      const p = jp[j];
      if (!Array.isArray(p) || p.length !== 3) {
        return { field: `${field}[${j}]`, message: `body ${id}: a joint position must be [x, y, z], got ${kind(p)}` };
      }
      for (let k = 0; k < 3; k++) {
        const x = p[k];
        const where = `${field}[${j}][${k}]`;
        if (typeof x !== 'number') {
          const hint = x === null ? ' (NaN or missing)' : '';
          return { field: where, message: `body ${id}: coordinate is ${kind(x)}${hint}, expected a number` };
        }
        if (!Number.isFinite(x)) return { field: where, message: `body ${id}: coordinate is ${x}` };
        this.pos[j * 3 + k] = x;
      }
    }
    const cl = b.confidence_level;
    if (cl === undefined) {
      this.conf.fill(1);
      return null;
    }
    const cf = `${at}.confidence_level`;
    if (!Array.isArray(cl) || cl.length !== AZURE_JOINT_COUNT) {
      return { field: cf, message: `body ${id}: confidence_level must list ${AZURE_JOINT_COUNT} levels` };
    }
    for (let j = 0; j < AZURE_JOINT_COUNT; j++) {
      const c = cl[j];
      if (typeof c !== 'number' || !Number.isInteger(c) || c < 0 || c > 3) {
        return { field: `${cf}[${j}]`, message: `body ${id}: confidence level must be 0..3, got ${kind(c)}` };
      }
      this.conf[j] = AZURE_CONFIDENCE[c]!;
    }
    return null;
  }
}

export function readAzureJsonText(text: string, file = 'input.json'): Recording {
  const r = new AzureJsonReader(file);
  r.write(text);
  return r.end();
}

const isRecord = (v: unknown): v is Record<string, unknown> => typeof v === 'object' && v !== null && !Array.isArray(v);

function bodyId(v: unknown): string | null {
  if (typeof v === 'number' && Number.isFinite(v)) return String(v);
  if (typeof v === 'string' && v.length > 0) return v;
  return null;
}
