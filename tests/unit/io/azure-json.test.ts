import { readFileSync } from 'node:fs';
import { DEFINED_JOINTS } from '../../../src/core/skeleton/joint-definition.js';
import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { J, JOINT_COUNT, JOINT_NAMES } from '../../../src/core/skeleton/joints.js';
import { readAzureJsonText } from '../../../src/io/azure-json.js';
import { collectText, writeAzureJson } from '../../../src/io/azure-json-writer.js';
import { readRecording } from '../../../src/io/read-recording.js';

const FIXTURES = new URL('../../fixtures/', import.meta.url);
const TWO_BODIES = readFileSync(new URL('azure-two-bodies.json', FIXTURES), 'utf8');

interface AzureBody {
  body_id: number;
  joint_positions: (number | null | string)[][];
  confidence_level?: number[];
}
interface AzureDoc {
  frames: { bodies: AzureBody[]; timestamp_usec: number | string; num_bodies: number; frame_id: number }[];
  joint_names: string[];
}
const doc = (): AzureDoc => JSON.parse(TWO_BODIES) as AzureDoc;
const text = (d: AzureDoc): string => JSON.stringify(d, null, 4);

/** The mapping as formats.md and the issue describe it, written out independently of the reader. */
const AZURE_NAME: Record<string, string> = {
  SpineBase: 'PELVIS',
  SpineMid: 'SPINE_NAVEL',
  SpineShoulder: 'SPINE_CHEST',
  Neck: 'NECK',
  Head: 'HEAD',
  ShoulderLeft: 'SHOULDER_LEFT',
  ElbowLeft: 'ELBOW_LEFT',
  WristLeft: 'WRIST_LEFT',
  HandLeft: 'HAND_LEFT',
  HandTipLeft: 'HANDTIP_LEFT',
  ThumbLeft: 'THUMB_LEFT',
  ShoulderRight: 'SHOULDER_RIGHT',
  ElbowRight: 'ELBOW_RIGHT',
  WristRight: 'WRIST_RIGHT',
  HandRight: 'HAND_RIGHT',
  HandTipRight: 'HANDTIP_RIGHT',
  ThumbRight: 'THUMB_RIGHT',
  HipLeft: 'HIP_LEFT',
  KneeLeft: 'KNEE_LEFT',
  AnkleLeft: 'ANKLE_LEFT',
  FootLeft: 'FOOT_LEFT',
  HipRight: 'HIP_RIGHT',
  KneeRight: 'KNEE_RIGHT',
  AnkleRight: 'ANKLE_RIGHT',
  FootRight: 'FOOT_RIGHT',
};

const pos = (rec: { positions: Float32Array }, f: number, j: number): number[] =>
  Array.from(rec.positions.subarray((f * 25 + j) * 3, (f * 25 + j) * 3 + 3));

function error(fn: () => unknown): DecorumError {
  try {
    fn();
  } catch (e) {
    if (e instanceof DecorumError) return e;
    throw e;
  }
  throw new Error('expected a DecorumError');
}

describe('Azure Kinect JSON reader', () => {
  it('maps 32 -> 25 joints, mm -> m and camera -> world for the main body', () => {
    const rec = readAzureJsonText(TWO_BODIES, 'two.json');
    const d = doc();
    expect(rec.frameCount).toBe(4);
    expect(rec.info).toMatchObject({
      format: 'azure-json',
      bodiesSeen: ['1', '7'],
      bodyChosen: '7',
      resampled: false,
      sourceFps: 30,
    });
    for (let f = 0; f < 4; f++) {
      const body = d.frames[f]!.bodies.find((b) => b.body_id === 7)!;
      JOINT_NAMES.forEach((name, j) => {
        // The trunk points follow the one joint definition instead (joint-definition.test.ts).
        if (DEFINED_JOINTS.includes(j)) return;
        const [x, y, z] = body.joint_positions[d.joint_names.indexOf(AZURE_NAME[name]!)] as number[];
        const got = pos(rec, f, j);
        expect(got[0]).toBeCloseTo(x! / 1000, 6);
        expect(got[1]).toBeCloseTo(-y! / 1000, 6);
        expect(got[2]).toBeCloseTo(-z! / 1000, 6);
      });
    }
    // World frame: up is +Y, the performer's left is +X, and the raised forearm comes forward (+Z).
    expect(pos(rec, 0, J.Head)[1]!).toBeGreaterThan(pos(rec, 0, J.SpineBase)[1]! + 0.5);
    expect(pos(rec, 0, J.ShoulderLeft)[0]!).toBeGreaterThan(pos(rec, 0, J.ShoulderRight)[0]!);
    expect(pos(rec, 3, J.WristRight)[2]! - pos(rec, 0, J.WristRight)[2]!).toBeGreaterThan(0.2);
  });

  it('turns confidence_level 0..3 into confidence, 1 where the file has none', () => {
    const rec = readAzureJsonText(TWO_BODIES);
    expect(rec.confidence[J.HandLeft]).toBe(0.5); // LOW
    expect(rec.confidence[J.HandTipLeft]).toBe(0); // NONE
    expect(rec.confidence[J.ElbowLeft]).toBe(1); // MEDIUM
    const d = doc();
    for (const f of d.frames) for (const b of f.bodies) delete b.confidence_level;
    expect(Array.from(readAzureJsonText(text(d)).confidence).every((c) => c === 1)).toBe(true);
  });

  it('keeps the chosen body by body_id, whatever the order of bodies in a frame', () => {
    const d = doc();
    d.frames[2]!.bodies.reverse();
    d.frames[1]!.bodies = d.frames[1]!.bodies.filter((b) => b.body_id !== 7);
    const rec = readAzureJsonText(text(d));
    expect(rec.info.bodyChosen).toBe('7');
    expect(Array.from(rec.present)).toEqual([1, 0, 1, 1]);
    expect(pos(rec, 2, J.SpineBase)[0]).toBeCloseTo(0.2, 6);
    expect(rec.info.warnings.some((w) => /2 bodies seen/.test(w))).toBe(true);
  });

  it('chooses by tracking time before motion: a ghost seen briefly does not win', () => {
    const d = doc();
    // Body 7 appears in one frame only, so still body 1 (4 frames) is the performer.
    for (const f of d.frames.slice(1)) f.bodies = f.bodies.filter((b) => b.body_id !== 7);
    const rec = readAzureJsonText(text(d));
    expect(rec.info.bodyChosen).toBe('1');
    expect(pos(rec, 0, J.SpineBase)[0]).toBeCloseTo(-1, 6);
  });

  it('gives the same recording however the stream is chunked', async () => {
    const bytes = new TextEncoder().encode(TWO_BODIES);
    async function* oneByteAtATime(): AsyncGenerator<Uint8Array> {
      for (let i = 0; i < bytes.length; i += 997) yield bytes.subarray(i, i + 997);
    }
    const a = await readRecording({ name: 'x', data: oneByteAtATime() });
    const b = readAzureJsonText(TWO_BODIES);
    expect(a.positions).toEqual(b.positions);
    expect(a.confidence).toEqual(b.confidence);
  });

  /** The fixture with only body 7, so bad frames cannot change which body is chosen. */
  const oneBody = (): AzureDoc => {
    const d = doc();
    for (const f of d.frames) f.bodies = f.bodies.filter((b) => b.body_id === 7);
    return d;
  };

  it('treats a few bad frames as no body and says where', () => {
    const d = oneBody();
    d.frames[1]!.bodies[0]!.joint_positions[5]![1] = null; // what nlohmann writes for NaN
    d.frames[2]!.bodies[0]!.joint_positions.pop(); // wrong joint count
    d.frames[3]!.bodies[0]!.joint_positions[2]![0] = '12.5'; // wrong type
    const rec = readAzureJsonText(text(d), 'bad.json');
    expect(Array.from(rec.present)).toEqual([1, 0, 0, 0]);
    const w = rec.info.warnings.join('\n');
    expect(w).toMatch(
      /frame 1, field "bodies\[0\]\.joint_positions\[5\]\[1\]": body 7: coordinate is null \(NaN or missing\)/,
    );
    expect(w).toMatch(
      /frame 2, field "bodies\[0\]\.joint_positions": body 7: wrong joint count: 31 joint positions, expected 32/,
    );
    expect(w).toMatch(
      /frame 3, field "bodies\[0\]\.joint_positions\[2\]\[0\]": body 7: coordinate is the string "12.5"/,
    );
  });

  it('reports NaN and Infinity literals, bad timestamps and bad confidence levels per frame', () => {
    const d = oneBody();
    d.frames[1]!.timestamp_usec = 'soon';
    d.frames[2]!.bodies[0]!.joint_positions[0]![2] = 123456.5;
    d.frames[3]!.bodies[0]!.joint_positions[1]![0] = 654321.5;
    const rec = readAzureJsonText(text(d).replace('123456.5', 'NaN').replace('654321.5', '-Infinity'));
    const w = rec.info.warnings.join('\n');
    expect(w).toMatch(/frame 1, field "timestamp_usec": timestamp_usec must be a number, got the string "soon"/);
    expect(w).toMatch(/frame 2, field "bodies\[0\]\.joint_positions\[0\]\[2\]": body 7: coordinate is NaN/);
    expect(w).toMatch(/frame 3, field "bodies\[0\]\.joint_positions\[1\]\[0\]": body 7: coordinate is -Infinity/);
    expect(Array.from(rec.present)).toEqual([1, 0, 0, 0]);
    // The frame without a timestamp keeps its place in time (interpolated), it is not dropped.
    expect(rec.frameCount).toBe(4);

    const c = oneBody();
    c.frames[2]!.bodies[0]!.confidence_level![4] = 5;
    const withBadLevel = readAzureJsonText(text(c));
    expect(withBadLevel.info.warnings.join()).toMatch(
      /frame 2, field "bodies\[0\]\.confidence_level\[4\]": body 7: confidence level must be 0..3, got 5/,
    );
    expect(Array.from(withBadLevel.present)).toEqual([1, 1, 0, 1]);
  });

  it('fails on whole-file problems with file, frame and field', () => {
    const cut = error(() => readAzureJsonText(TWO_BODIES.slice(0, Math.floor(TWO_BODIES.length * 0.6)), 'cut.json'));
    expect(cut.message).toMatch(/^cut\.json, line \d+, frame \d: truncated JSON/);

    const nobody = doc();
    for (const f of nobody.frames) f.bodies = [];
    expect(error(() => readAzureJsonText(text(nobody), 'empty.json')).message).toBe('empty.json: no body in any frame');

    const allBad = doc();
    for (const f of allBad.frames) for (const b of f.bodies) b.joint_positions = [];
    const e = error(() => readAzureJsonText(text(allBad), 'bad.json'));
    expect(e.message).toMatch(/no body in any frame \(first problem: body 1: wrong joint count: 0/);
    expect(e.where).toMatchObject({ file: 'bad.json', frame: 0, field: 'bodies[0].joint_positions' });

    expect(error(() => readAzureJsonText('{"joint_names": []}', 'x.json')).message).toMatch(/no "frames" array/);
    expect(error(() => readAzureJsonText('{"frames": []}', 'x.json')).message).toMatch(/"frames" array is empty/);
    expect(error(() => readAzureJsonText('{"frames": {"a": 1}}', 'x.json')).message).toMatch(
      /"frames" must be an array/,
    );
    const names = doc();
    names.joint_names[0] = 'HIPS';
    expect(error(() => readAzureJsonText(text(names), 'x.json')).message).toMatch(/joint_names has no PELVIS/);
  });

  it('resamples a 15 fps recording to 30 fps', () => {
    const rec = readAzureJsonText(readFileSync(new URL('azure-15fps.json', FIXTURES), 'utf8'));
    expect(rec.frameCount).toBe(15);
    expect(rec.info).toMatchObject({ resampled: true, sourceFps: 15 });
    expect(rec.info.warnings.join()).toMatch(/resampled from 15 fps/);
    // Every odd frame is halfway between its neighbours.
    for (let j = 0; j < JOINT_COUNT; j++) {
      const mid = pos(rec, 3, j).map((v, k) => v - (pos(rec, 2, j)[k]! + pos(rec, 4, j)[k]!) / 2);
      for (const m of mid) expect(Math.abs(m)).toBeLessThan(1e-6);
    }
  });
});

describe('Azure Kinect JSON writer', () => {
  const rec = readAzureJsonText(TWO_BODIES, 'two.json');

  it('writes the offline_processor shape: sorted keys, 32 joints, 31 bones, w-first unit quaternions', () => {
    const out = JSON.parse(collectText(writeAzureJson(rec))) as Record<string, unknown> & AzureDoc;
    expect(Object.keys(out)).toEqual(['bone_list', 'frames', 'joint_names', 'k4abt_sdk_version', 'source_file']);
    expect(out.joint_names).toEqual(doc().joint_names);
    expect((out.bone_list as unknown[]).length).toBe(31);
    const f0 = out.frames[0]!;
    expect(Object.keys(f0)).toEqual(['bodies', 'frame_id', 'num_bodies', 'timestamp_usec']);
    const body = f0.bodies[0]! as AzureBody & { joint_orientations: number[][] };
    expect(Object.keys(body)).toEqual(['body_id', 'confidence_level', 'joint_orientations', 'joint_positions']);
    expect(body.body_id).toBe(7);
    expect(body.joint_positions.length).toBe(32);
    for (const q of body.joint_orientations) expect(Math.hypot(...q)).toBeCloseTo(1, 5);
    // Upright and facing the camera: the pelvis frame is the identity.
    const pelvis = body.joint_orientations[0]!;
    expect(pelvis[0]).toBeCloseTo(1, 5);
    // Mapped joints come back in camera millimetres.
    const src = doc().frames[0]!.bodies[1]!;
    for (const [ours, name] of Object.entries(AZURE_NAME)) {
      if (DEFINED_JOINTS.includes(JOINT_NAMES.indexOf(ours as (typeof JOINT_NAMES)[number]))) continue; // placed by the definition
      const i = out.joint_names.indexOf(name);
      (body.joint_positions[i] as number[]).forEach((v, k) =>
        expect(v).toBeCloseTo(src.joint_positions[i]![k] as number, 2),
      );
    }
  });

  it('streams one chunk per frame and reads back the same recording', () => {
    const chunks = [...writeAzureJson(rec)];
    expect(chunks.length).toBe(rec.frameCount + 2);
    for (const compact of [false, true]) {
      const back = readAzureJsonText(collectText(writeAzureJson(rec, { pretty: !compact })));
      expect(back.frameCount).toBe(rec.frameCount);
      for (let i = 0; i < rec.positions.length; i++)
        expect(Math.abs(back.positions[i]! - rec.positions[i]!)).toBeLessThan(1e-5);
      expect(back.confidence).toEqual(rec.confidence);
    }
  });

  it('writes frames without a body as num_bodies 0 and no bodies', () => {
    const d = doc();
    d.frames[1]!.bodies = [];
    const gap = readAzureJsonText(text(d));
    const out = JSON.parse(collectText(writeAzureJson(gap))) as AzureDoc;
    expect(out.frames[1]).toMatchObject({ bodies: [], num_bodies: 0, frame_id: 1 });
    expect(out.frames[1]!.timestamp_usec).toBe(33333);
  });
});
