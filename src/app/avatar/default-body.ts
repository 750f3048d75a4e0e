import * as THREE from 'three';
import { DEFAULT_BONE_LENGTH, J, JOINT_COUNT, PARENT, type PartName, REST_DIRECTION } from '../../core/index.js';
import type { Influences, RGB, Station, SurfaceStyle, V3 } from './skin-builder.js';
import { add3, dot3, len3, scale3, SkinBuilder, smooth, stationAt, sub3 } from './skin-builder.js';

/**
 * The built-in avatar's body, made in code: a receptionist in a navy uniform jacket with a coral scarf,
 * grey trousers and dark shoes. One skinned geometry per body part (so a part can be tinted when it is
 * replaced), all bound to one skeleton whose bone j is the segment PARENT[j] -> j of our 25 joints, sitting
 * at joint PARENT[j] (bone SpineBase is the pelvis). Weights blend across each joint over about one limb
 * radius, so elbows and knees bend smoothly instead of hinging.
 */

/** Height of the shoe sole below the ankle joint: the avatar's ankles sit this high off the floor. */
export const SOLE_DEPTH = 0.085;

export const BONE_LENGTH: readonly number[] = DEFAULT_BONE_LENGTH;

/** Rest (T-pose) world position of each joint, feet on y = 0. */
export const REST_POSITION: readonly V3[] = (() => {
  const P: V3[] = new Array(JOINT_COUNT);
  const hipDrop = -REST_DIRECTION[J.HipLeft]![1] * BONE_LENGTH[J.HipLeft]!;
  P[J.SpineBase] = [0, hipDrop + BONE_LENGTH[J.KneeLeft]! + BONE_LENGTH[J.AnkleLeft]! + SOLE_DEPTH, 0];
  const order = [...Array(JOINT_COUNT).keys()].filter((j) => j !== J.SpineBase);
  const visit = (j: number): void => {
    const p = PARENT[j]!;
    if (p >= 0 && !P[j]) {
      if (!P[p]) visit(p);
      P[j] = add3(P[p]!, scale3(REST_DIRECTION[j]! as V3, BONE_LENGTH[j]!));
    }
  };
  order.forEach(visit);
  return P;
})();

const srgb = (hex: number): RGB => {
  const c = new THREE.Color().setHex(hex);
  return [c.r, c.g, c.b];
};
const mix = (a: RGB, b: RGB, t: number): RGB => [
  a[0] + (b[0] - a[0]) * t,
  a[1] + (b[1] - a[1]) * t,
  a[2] + (b[2] - a[2]) * t,
];

export const PALETTE = {
  jacket: srgb(0x22385c),
  jacketDark: srgb(0x1a2b47),
  shirt: srgb(0xf4f1ea),
  scarf: srgb(0xe06b5a),
  trousers: srgb(0x4a505c),
  shoes: srgb(0x2b2220),
  sole: srgb(0x1a1514),
  skin: srgb(0xf0c4a2),
  blush: srgb(0xf2a08e),
  hair: srgb(0x3a2a23),
  button: srgb(0xd9b45a),
};

const P = REST_POSITION;
const at = (j: number): V3 => P[j]!;

/** Weights for a point on the segment bone `bone` (from joint PARENT[bone] to joint bone), blending
 * into the neighbouring segments within `blend` metres of each end. */
function segmentWeights(
  bone: number,
  parentBone: number | null,
  childBone: number | null,
  blendA: number,
  blendB: number,
) {
  const a = at(PARENT[bone]!);
  const b = at(bone);
  const d = sub3(b, a);
  const L = len3(d);
  const dir = scale3(d, 1 / L);
  return (p: V3): Influences => {
    const s = dot3(sub3(p, a), dir);
    const wp = parentBone === null ? 0 : 1 - smooth(-blendA, blendA, s);
    const wc = childBone === null ? 0 : smooth(-blendB, blendB, s - L);
    const self = Math.max(0, 1 - wp - wc);
    const w: Influences = [[bone, self]];
    if (parentBone !== null) w.push([parentBone, wp]);
    if (childBone !== null) w.push([childBone, wc]);
    return w;
  };
}

/**
 * Weights along a chain of bones laid end to end on one axis: bone i+1 takes over from bone i around
 * distance `ends[i]` from `origin`, over +-widths[i].
 */
function chainWeights(
  origin: V3,
  dir: V3,
  bones: readonly number[],
  ends: readonly number[],
  widths: readonly number[],
) {
  return (p: V3): Influences => {
    const s = dot3(sub3(p, origin), dir);
    const out: Influences = [];
    let carried = 1;
    for (let i = 0; i < bones.length; i++) {
      const next = i < ends.length ? smooth(ends[i]! - widths[i]!, ends[i]! + widths[i]!, s) : 1;
      const w = i < ends.length ? carried * (1 - next) : carried;
      out.push([bones[i]!, w]);
      carried -= w;
    }
    return out;
  };
}

/**
 * A limb: a round loft through (distance, radius) pairs, closed at both ends by hemispheres centred on the
 * first and last point, so the joint at either end turns inside a ball.
 */
function limb(
  b: SkinBuilder,
  origin: V3,
  dir: V3,
  u: V3,
  profile: readonly [number, number][],
  radial: number,
  style: SurfaceStyle,
): void {
  const st: Station[] = [];
  const [s0, r0] = profile[0]!;
  const [s1, r1] = profile[profile.length - 1]!;
  const cap = 6;
  for (let i = 0; i < cap; i++) {
    const t = (i / cap) * (Math.PI / 2);
    st.push({ s: s0 - r0 * Math.cos(t), ru: r0 * Math.sin(t), rv: r0 * Math.sin(t) });
  }
  for (const [s, r] of profile) st.push({ s, ru: r, rv: r });
  for (let i = 1; i <= cap; i++) {
    const t = (i / cap) * (Math.PI / 2);
    st.push({ s: s1 + r1 * Math.sin(t), ru: r1 * Math.cos(t), rv: r1 * Math.cos(t) });
  }
  b.loft({ origin, dir, u }, st, radial, style, 160);
}

const rigid = (bone: number) => (): Influences => [[bone, 1]];
const solid = (c: RGB) => (): RGB => c;

export interface BodyPart {
  part: PartName;
  geometry: THREE.BufferGeometry;
}

export function buildBody(): BodyPart[] {
  return [
    { part: 'torso', geometry: torso() },
    { part: 'head', geometry: head() },
    { part: 'left_arm', geometry: arm('Left', 1) },
    { part: 'right_arm', geometry: arm('Right', -1) },
    { part: 'left_leg', geometry: leg('Left', 1) },
    { part: 'right_leg', geometry: leg('Right', -1) },
  ];
}

function torso(): THREE.BufferGeometry {
  const sb = at(J.SpineBase);
  const yM = at(J.SpineMid)[1];
  const yS = at(J.SpineShoulder)[1];
  const b = new SkinBuilder();
  // Height above the pelvis, half width, half depth, forward offset, squareness.
  const rows: [number, number, number, number, number][] = [
    [-0.125, 0, 0, 0, 2],
    [-0.118, 0.07, 0.05, 0, 2],
    [-0.1, 0.13, 0.09, 0, 2.2],
    [-0.07, 0.163, 0.106, 0, 2.4],
    [-0.03, 0.175, 0.112, 0, 2.5],
    [0.05, 0.166, 0.106, 0, 2.5],
    [0.13, 0.152, 0.102, 0.004, 2.4],
    [0.22, 0.16, 0.112, 0.01, 2.4],
    [0.31, 0.176, 0.122, 0.016, 2.5],
    [0.39, 0.188, 0.118, 0.012, 2.7],
    [0.45, 0.19, 0.106, 0.006, 2.8],
    [0.49, 0.186, 0.094, 0, 2.8],
    [0.52, 0.173, 0.082, 0, 2.6],
    [0.54, 0.14, 0.07, 0, 2.3],
    [0.555, 0.085, 0.058, 0, 2],
    [0.565, 0.05, 0.046, 0, 2],
    [0.57, 0, 0, 0, 2],
  ];
  const stations = rows.map(([s, ru, rv, fwd, n]) => ({ s, ru, rv, cv: -fwd, n }));
  const style: SurfaceStyle = {
    color: (p) => torsoColor(p, sb[1]),
    weights: (p) => {
      const y = p[1];
      const h1 = smooth(sb[1] - 0.02, sb[1] + 0.12, y);
      const h2 = smooth(yM - 0.09, yM + 0.09, y);
      const w: Influences = [
        [J.SpineBase, 1 - h1],
        [J.SpineMid, h1 * (1 - h2)],
      ];
      let upper = h1 * h2;
      const side = p[0] >= 0 ? 'Left' : 'Right';
      const clav = smooth(0.07, 0.17, Math.abs(p[0])) * smooth(yS - 0.15, yS - 0.03, y) * 0.85;
      w.push([J[`Shoulder${side}`], upper * clav]);
      upper *= 1 - clav;
      const neck = smooth(yS + 0.0, yS + 0.04, y) * 0.6;
      w.push([J.Neck, upper * neck], [J.SpineShoulder, upper * (1 - neck)]);
      // The seat of the trousers follows the thigh a little, so a raised leg does not tear the pelvis.
      const thigh = smooth(sb[1] - 0.04, sb[1] - 0.14, y) * smooth(0.0, 0.07, Math.abs(p[0])) * 0.5;
      w.push([J[`Knee${side}`], thigh]);
      const keep = 1 - thigh;
      return w.map(([bone, x]) => [bone, bone === J[`Knee${side}`] ? x : x * keep]);
    },
  };
  // u = +X (width), v = up x X = -Z: cv = -forward.
  b.loft({ origin: sb, dir: [0, 1, 0], u: [1, 0, 0] }, stations, 80, style, 130);

  shirtFront(b, stations, sb);

  // Collar and scarf knot: a soft ring round the neck base and a knot at the front.
  const collar = new THREE.TorusGeometry(0.064, 0.019, 12, 48);
  collar.rotateX(Math.PI / 2);
  collar.scale(1.05, 1, 0.95);
  collar.translate(0, yS + 0.036, 0.004);
  b.addGeometry(collar, {
    color: solid(PALETTE.scarf),
    weights: () => [
      [J.SpineShoulder, 0.6],
      [J.Neck, 0.4],
    ],
  });
  b.ellipsoid(
    [0, yS + 0.004, 0.08],
    [0.026, 0.022, 0.018],
    { color: solid(PALETTE.scarf), weights: rigid(J.SpineShoulder) },
    16,
  );
  for (const [y, z] of [
    [0.2, 0.118],
    [0.29, 0.134],
  ] as const) {
    b.ellipsoid(
      [0, sb[1] + y, z],
      [0.009, 0.009, 0.006],
      { color: solid(PALETTE.button), weights: rigid(y < 0.25 ? J.SpineMid : J.SpineShoulder) },
      12,
    );
  }
  collar.dispose();
  return b.build();
}

/**
 * The shirt showing in the jacket's V and the lapel edges: thin patches lying just on the torso's front
 * surface (vertex colours alone would draw the diagonal edges as steps).
 */
function shirtFront(b: SkinBuilder, stations: readonly Station[], sb: V3): void {
  const surfaceZ = (x: number, y: number, lift: number): number => {
    const st = stationAt(stations, y);
    const e = st.n ?? 2;
    const zr = st.rv * Math.max(0, 1 - Math.abs(x / st.ru) ** e) ** (1 / e);
    return -(st.cv ?? 0) + zr + lift;
  };
  const y0 = 0.33;
  const y1 = 0.535;
  const half = (y: number): number => Math.min(0.55 * stationAt(stations, y).ru, Math.max(0.002, (y - y0) * 0.5));
  const rows = (from: (y: number) => number, to: (y: number) => number, lift: number): V3[][] => {
    const out: V3[][] = [];
    for (let i = 0; i <= 24; i++) {
      const y = y0 + ((y1 - y0) * i) / 24;
      const row: V3[] = [];
      for (let k = 0; k <= 12; k++) {
        const x = from(y) + ((to(y) - from(y)) * k) / 12;
        row.push([x, sb[1] + y, surfaceZ(x, y, lift)]);
      }
      out.push(row);
    }
    return out;
  };
  const weights = (p: V3): Influences => {
    const h = smooth(sb[1] + 0.36, sb[1] + 0.5, p[1]);
    return [
      [J.SpineMid, 0.3 * (1 - h)],
      [J.SpineShoulder, 1 - 0.3 * (1 - h)],
    ];
  };
  b.grid(
    rows(
      (y) => -half(y),
      (y) => half(y),
      0.0025,
    ),
    { color: solid(PALETTE.shirt), weights },
  );
  for (const s of [1, -1]) {
    const inner = (y: number): number => s * half(y);
    const outer = (y: number): number => s * (half(y) + 0.011);
    b.grid(s > 0 ? rows(inner, outer, 0.004) : rows(outer, inner, 0.004), {
      color: solid(PALETTE.jacketDark),
      weights,
    });
  }
}

function torsoColor(p: V3, sbY: number): RGB {
  const y = p[1] - sbY;
  if (y < -0.1) return PALETTE.trousers;
  // A darker band at the hem and a slightly darker back give the jacket some form.
  if (y < -0.078) return PALETTE.jacketDark;
  return p[2] < -0.05 ? mix(PALETTE.jacket, PALETTE.jacketDark, 0.35) : PALETTE.jacket;
}

function head(): THREE.BufferGeometry {
  const b = new SkinBuilder();
  const ss = at(J.SpineShoulder);
  const nk = at(J.Neck);
  const hd = at(J.Head);
  b.capsule(add3(ss, [0, 0.01, -0.005]), add3(hd, [0, -0.05, -0.01]), 0.047, 0.045, {
    color: solid(PALETTE.skin),
    weights: (p) => {
      const t = smooth(ss[1] + 0.01, nk[1] + 0.03, p[1]);
      const low = smooth(ss[1] + 0.03, ss[1] - 0.01, p[1]);
      return [
        [J.SpineShoulder, low],
        [J.Neck, (1 - low) * (1 - t)],
        [J.Head, (1 - low) * t],
      ];
    },
  });
  const c: V3 = HEAD_CENTER;
  b.ellipsoid(
    c,
    HEAD_RADII,
    {
      color: (p) => {
        // Rosy cheeks on the skin.
        const dl = len3(sub3(p, add3(c, [0.055, -0.03, 0.08])));
        const dr = len3(sub3(p, add3(c, [-0.055, -0.03, 0.08])));
        return mix(PALETTE.skin, PALETTE.blush, 0.55 * (1 - smooth(0.0, 0.03, Math.min(dl, dr))));
      },
      weights: rigid(J.Head),
    },
    40,
  );
  for (const s of [1, -1]) {
    b.ellipsoid(
      add3(c, [s * (HEAD_RADII[0] - 0.002), -0.008, -0.005]),
      [0.014, 0.026, 0.018],
      { color: solid(PALETTE.skin), weights: rigid(J.Head) },
      14,
    );
  }
  hair(b, c);
  return b.build();
}

export const HEAD_CENTER: V3 = add3(at(J.Head), [0, -0.014, 0.008]);
export const HEAD_RADII: V3 = [0.104, 0.124, 0.11];

/**
 * Hair: a shell over the head from the crown down to a hairline that is a smooth function of the angle
 * round the head (a side-swept fringe in front, above the ears, down to the nape behind), so its edge is
 * a clean curve; plus a low bun at the back.
 */
function hair(b: SkinBuilder, c: V3): void {
  const cols = 96;
  const rows = 28;
  const hairline = (phi: number): number => {
    // Polar angle from the crown where the hair ends; phi = 0 is the face, +-pi the back of the head.
    const back = (1 - Math.cos(phi)) / 2; // 0 in front, 1 behind
    const ears = Math.exp(-(((Math.abs(phi) - Math.PI / 2) / 0.45) ** 2));
    const fringe = Math.exp(-((phi / 0.9) ** 2));
    const sweep = 0.24 * Math.sin(phi) * fringe + 0.03 * Math.sin(phi * 9) * fringe;
    return 1.38 + 0.8 * back ** 1.6 - 0.15 * ears - 0.07 * fringe + sweep;
  };
  const geo: number[] = [...add3(c, [0, HEAD_RADII[1] + 0.012, 0])];
  for (let r = 1; r <= rows; r++) {
    const t = r / rows;
    for (let k = 0; k < cols; k++) {
      const phi = (k / cols) * Math.PI * 2 - Math.PI;
      const pol = hairline(phi) * t;
      const lift = 0.012 - 0.008 * t ** 2; // fuller on top, hugging the head at the hairline
      geo.push(
        c[0] + (HEAD_RADII[0] + lift) * Math.sin(pol) * Math.sin(phi),
        c[1] + (HEAD_RADII[1] + lift) * Math.cos(pol),
        c[2] + (HEAD_RADII[2] + lift) * Math.sin(pol) * Math.cos(phi),
      );
    }
  }
  const faces: number[] = [];
  const ring = (r: number, k: number): number => 1 + (r - 1) * cols + (k % cols);
  for (let k = 0; k < cols; k++) faces.push(0, ring(1, k + 1), ring(1, k));
  for (let r = 1; r < rows; r++) {
    for (let k = 0; k < cols; k++)
      faces.push(ring(r, k), ring(r, k + 1), ring(r + 1, k + 1), ring(r, k), ring(r + 1, k + 1), ring(r + 1, k));
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(geo, 3));
  g.setIndex(faces);
  b.addGeometry(g, { color: solid(PALETTE.hair), weights: rigid(J.Head) });
  g.dispose();
  b.ellipsoid(
    add3(c, [0, -0.02, -0.115]),
    [0.045, 0.04, 0.035],
    { color: solid(PALETTE.hair), weights: rigid(J.Head) },
    20,
  );
}

function arm(side: 'Left' | 'Right', s: number): THREE.BufferGeometry {
  const b = new SkinBuilder();
  const sh = at(J[`Shoulder${side}`]);
  const wr = at(J[`Wrist${side}`]);
  const hd = at(J[`Hand${side}`]);
  const tip = at(J[`HandTip${side}`]);
  const thumb = at(J[`Thumb${side}`]);
  const clav = J[`Shoulder${side}`];
  const upper = J[`Elbow${side}`];
  const fore = J[`Wrist${side}`];
  const palm = J[`Hand${side}`];
  const fingers = J[`HandTip${side}`];
  const thumbBone = J[`Thumb${side}`];
  const sleeve = (p: V3): RGB => {
    const along = (p[0] - wr[0]) * s;
    if (along > -0.012) return PALETTE.skin;
    if (along > -0.03) return PALETTE.shirt; // cuff
    return PALETTE.jacket;
  };
  // Upper arm and forearm are one surface, weighted across the elbow, so a bent arm stays smooth.
  const L1 = BONE_LENGTH[upper]!;
  const L2 = BONE_LENGTH[fore]!;
  limb(
    b,
    sh,
    [s, 0, 0],
    [0, 0, 1],
    [
      [0, 0.054],
      [0.06, 0.052],
      [0.16, 0.047],
      [L1, 0.043],
      [L1 + 0.07, 0.042],
      [L1 + L2 - 0.05, 0.035],
      [L1 + L2 - 0.004, 0.033],
    ],
    32,
    {
      color: sleeve,
      weights: chainWeights(sh, [s, 0, 0], [clav, upper, fore, palm], [0, L1, L1 + L2], [0.035, 0.055, 0.03]),
    },
  );
  // Mitten hand: palm down in the T-pose, so it is flat in Y and wide in Z.
  const mitten = segmentWeights(palm, fore, fingers, 0.03, 0.03);
  b.loft(
    { origin: wr, dir: [s, 0, 0], u: [0, 0, 1] },
    [
      { s: -0.012, ru: 0, rv: 0 },
      { s: -0.006, ru: 0.026, rv: 0.016 },
      { s: 0.02, ru: 0.036, rv: 0.02 },
      { s: 0.07, ru: 0.042, rv: 0.019 },
      { s: 0.11, ru: 0.04, rv: 0.016 },
      { s: 0.14, ru: 0.032, rv: 0.013 },
      { s: 0.155, ru: 0.018, rv: 0.009 },
      { s: 0.16, ru: 0, rv: 0 },
    ],
    24,
    { color: solid(PALETTE.skin), weights: mitten },
  );
  void hd;
  void tip;
  const thumbBase = add3(wr, [s * 0.025, -0.004, 0.022]);
  const thumbTip = add3(thumb, [s * 0.012, -0.006, 0.006]);
  b.capsule(
    thumbBase,
    thumbTip,
    0.014,
    0.011,
    {
      color: solid(PALETTE.skin),
      weights: (p) => {
        const t = smooth(
          0,
          1,
          dot3(sub3(p, thumbBase), sub3(thumbTip, thumbBase)) / len3(sub3(thumbTip, thumbBase)) ** 2,
        );
        return [
          [palm, 1 - 0.6 * t],
          [thumbBone, 0.6 * t],
        ];
      },
    },
    { radial: 12 },
  );
  return b.build();
}

function leg(side: 'Left' | 'Right', s: number): THREE.BufferGeometry {
  void s;
  const b = new SkinBuilder();
  const hip = at(J[`Hip${side}`]);
  const an = at(J[`Ankle${side}`]);
  const thigh = J[`Knee${side}`];
  const shin = J[`Ankle${side}`];
  const foot = J[`Foot${side}`];
  // Thigh and shin: one surface from the hip to the ankle, weighted across the knee.
  const top = add3(hip, [0, 0.045, 0]);
  const k = 0.045 + BONE_LENGTH[thigh]!;
  const a = k + BONE_LENGTH[shin]!;
  limb(
    b,
    top,
    [0, -1, 0],
    [1, 0, 0],
    [
      [0, 0.09],
      [0.12, 0.082],
      [0.3, 0.068],
      [k - 0.02, 0.056],
      [k + 0.04, 0.054],
      [k + 0.12, 0.055],
      [a - 0.1, 0.045],
      [a - 0.01, 0.041],
    ],
    32,
    {
      color: solid(PALETTE.trousers),
      weights: chainWeights(top, [0, -1, 0], [J.SpineBase, thigh, shin, foot], [0.03, k, a], [0.06, 0.065, 0.035]),
    },
  );
  // Shoe: a rounded, flat-soled loft along +Z from heel to toe.
  const soleY = an[1] - SOLE_DEPTH;
  const shoe: SurfaceStyle = {
    color: (p) => (p[1] < soleY + 0.012 ? PALETTE.sole : PALETTE.shoes),
    weights: (p) => {
      const up = smooth(an[1] - 0.03, an[1] + 0.01, p[1]);
      return [
        [foot, 1 - 0.5 * up],
        [shin, 0.5 * up],
      ];
    },
  };
  const h = (top: number): { rv: number; cv: number } => ({
    rv: (top - soleY) / 2,
    cv: soleY + (top - soleY) / 2 - an[1],
  });
  const st = [
    { s: -0.07, ru: 0, rv: 0, cv: -0.045 },
    { s: -0.066, ru: 0.03, ...h(an[1] - 0.02), n: 2.6 },
    { s: -0.045, ru: 0.042, ...h(an[1] + 0.0), n: 3 },
    { s: 0.0, ru: 0.045, ...h(an[1] + 0.005), n: 3 },
    { s: 0.06, ru: 0.048, ...h(an[1] - 0.035), n: 3 },
    { s: 0.12, ru: 0.046, ...h(an[1] - 0.05), n: 3 },
    { s: 0.16, ru: 0.036, ...h(an[1] - 0.055), n: 2.6 },
    { s: 0.178, ru: 0.02, ...h(an[1] - 0.058), n: 2.2 },
    { s: 0.182, ru: 0, rv: 0, cv: soleY + 0.014 - an[1] },
  ];
  // dir +Z, u = +X, v = Z x X = +Y: rv is the height, cv the vertical centre relative to the ankle.
  b.loft({ origin: an, dir: [0, 0, 1], u: [1, 0, 0] }, st, 32, shoe, 200);
  return b.build();
}

/** Heel and toe points of each foot (rest world), for keeping the soles on the floor. */
export function soleContacts(): { bone: number; point: V3 }[] {
  return (['Left', 'Right'] as const).flatMap((side) => {
    const an = at(J[`Ankle${side}`]);
    return [
      { bone: J[`Foot${side}`], point: [an[0], 0, an[2] - 0.06] as V3 },
      { bone: J[`Foot${side}`], point: [an[0], 0, an[2] + 0.16] as V3 },
    ];
  });
}
