import * as THREE from 'three';

/**
 * Builds smooth skinned surfaces for the code-made avatar: lofts (rings of superellipses along an axis,
 * closed at the ends by single pole vertices so normals stay smooth) with per-vertex colours and bone
 * weights from functions of the rest position. Everything is in rest (T-pose) world coordinates.
 */
export type V3 = [number, number, number];
export type RGB = [number, number, number];
/** (bone index, weight) pairs; normalised and cut to the four largest when written. */
export type Influences = [number, number][];

export interface Station {
  /** Distance along the axis, metres. */
  s: number;
  /** Half extent along u and v. 0 and 0 closes the surface with a pole. */
  ru: number;
  rv: number;
  /** Centre offset along u and v. */
  cu?: number;
  cv?: number;
  /** Superellipse exponent: 2 is an ellipse, larger is boxier. */
  n?: number;
}

export interface Axis {
  origin: V3;
  /** Unit direction of the loft. */
  dir: V3;
  /** Unit vector perpendicular to dir; v = dir x u. */
  u: V3;
}

export interface SurfaceStyle {
  color: (p: V3) => RGB;
  weights: (p: V3) => Influences;
}

export class SkinBuilder {
  private pos: number[] = [];
  private nrm: number[] = [];
  private col: number[] = [];
  private idx: number[] = [];
  private ji: number[] = [];
  private jw: number[] = [];

  /** A loft through the stations, `radial` vertices per ring; stations are resampled smoothly. */
  loft(axis: Axis, stations: readonly Station[], radial: number, style: SurfaceStyle, ringsPerMetre = 220): void {
    const rings = resample(stations, ringsPerMetre);
    const v = cross(axis.dir, axis.u);
    const geo: number[] = [];
    const faces: number[] = [];
    const ringStart: number[] = [];
    const isPole: boolean[] = [];
    for (const st of rings) {
      const c = add3(axis.origin, scale3(axis.dir, st.s));
      const center = add3(add3(c, scale3(axis.u, st.cu ?? 0)), scale3(v, st.cv ?? 0));
      ringStart.push(geo.length / 3);
      if (st.ru < 1e-6 && st.rv < 1e-6) {
        isPole.push(true);
        geo.push(...center);
        continue;
      }
      isPole.push(false);
      const e = 2 / (st.n ?? 2);
      for (let k = 0; k < radial; k++) {
        const th = (k / radial) * Math.PI * 2;
        const cs = Math.cos(th);
        const sn = Math.sin(th);
        const a = Math.sign(cs) * Math.abs(cs) ** e * st.ru;
        const b = Math.sign(sn) * Math.abs(sn) ** e * st.rv;
        geo.push(...add3(add3(center, scale3(axis.u, a)), scale3(v, b)));
      }
    }
    for (let r = 0; r + 1 < rings.length; r++) {
      const a0 = ringStart[r]!;
      const b0 = ringStart[r + 1]!;
      for (let k = 0; k < radial; k++) {
        const k1 = (k + 1) % radial;
        if (isPole[r] && isPole[r + 1]) continue;
        if (isPole[r]) faces.push(a0, b0 + k1, b0 + k);
        else if (isPole[r + 1]) faces.push(a0 + k, a0 + k1, b0);
        else faces.push(a0 + k, a0 + k1, b0 + k1, a0 + k, b0 + k1, b0 + k);
      }
    }
    this.addIndexed(geo, faces, style);
  }

  /**
   * A capsule from a to b whose rounded ends are spheres centred on the two points, so a joint turning
   * inside it shows no gap. `flat` squashes the v extent (hands), `up` picks the u direction.
   */
  capsule(
    a: V3,
    b: V3,
    ra: number,
    rb: number,
    style: SurfaceStyle,
    opts: { radial?: number; flat?: number; up?: V3; n?: number; ringsPerMetre?: number } = {},
  ): void {
    const d = sub3(b, a);
    const L = len3(d);
    const dir = scale3(d, 1 / L);
    const u = perpendicular(dir, opts.up);
    const flat = opts.flat ?? 1;
    const st: Station[] = [];
    const capRings = 7;
    for (let i = 0; i <= capRings; i++) {
      const t = (i / capRings) * (Math.PI / 2);
      const r = ra * Math.sin(t);
      st.push({ s: -ra * Math.cos(t), ru: r, rv: r * flat, n: opts.n });
    }
    for (let i = 0; i <= capRings; i++) {
      const t = (i / capRings) * (Math.PI / 2);
      const r = rb * Math.cos(t);
      st.push({ s: L + rb * Math.sin(t), ru: r, rv: r * flat, n: opts.n });
    }
    this.loft({ origin: a, dir, u }, st, opts.radial ?? 24, style, opts.ringsPerMetre ?? 120);
  }

  /** An ellipsoid with radii along the world axes. */
  ellipsoid(c: V3, r: V3, style: SurfaceStyle, radial = 28): void {
    const st: Station[] = [];
    const rings = 16;
    for (let i = 0; i <= rings; i++) {
      const t = (i / rings) * Math.PI;
      st.push({ s: -r[1] * Math.cos(t), ru: r[0] * Math.sin(t), rv: r[2] * Math.sin(t) });
    }
    // axis up, u = +X, v = up x u = -Z: radii ru -> x, rv -> z
    this.loft({ origin: c, dir: [0, 1, 0], u: [1, 0, 0] }, st, radial, style, 0);
  }

  /** A grid surface from rows of points (rows going up, columns left to right seen from the front). */
  grid(rows: readonly (readonly V3[])[], style: SurfaceStyle): void {
    const geo: number[] = [];
    const faces: number[] = [];
    const cols = rows[0]?.length ?? 0;
    for (const row of rows) for (const p of row) geo.push(...p);
    for (let r = 0; r + 1 < rows.length; r++) {
      for (let c = 0; c + 1 < cols; c++) {
        const a = r * cols + c;
        faces.push(a, a + 1, a + cols + 1, a, a + cols + 1, a + cols);
      }
    }
    this.addIndexed(geo, faces, style);
  }

  /** Any indexed triangle mesh (three geometry), e.g. a torus for a collar. */
  addGeometry(g: THREE.BufferGeometry, style: SurfaceStyle): void {
    const p = g.getAttribute('position');
    const geo: number[] = [];
    for (let i = 0; i < p.count; i++) geo.push(p.getX(i), p.getY(i), p.getZ(i));
    const faces = g.index ? Array.from(g.index.array) : [...Array(p.count).keys()];
    this.addIndexed(geo, faces, style, g.getAttribute('normal') as THREE.BufferAttribute | undefined);
  }

  private addIndexed(geo: number[], faces: number[], style: SurfaceStyle, normals?: THREE.BufferAttribute): void {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(geo, 3));
    g.setIndex(faces);
    if (normals) g.setAttribute('normal', normals);
    else g.computeVertexNormals();
    const n = g.getAttribute('normal');
    const base = this.pos.length / 3;
    for (let i = 0; i < geo.length / 3; i++) {
      const p: V3 = [geo[i * 3]!, geo[i * 3 + 1]!, geo[i * 3 + 2]!];
      this.pos.push(...p);
      this.nrm.push(n.getX(i), n.getY(i), n.getZ(i));
      this.col.push(...style.color(p));
      const w = normaliseInfluences(style.weights(p));
      for (let k = 0; k < 4; k++) {
        this.ji.push(w[k]?.[0] ?? 0);
        this.jw.push(w[k]?.[1] ?? 0);
      }
    }
    for (const f of faces) this.idx.push(base + f);
    g.dispose();
  }

  build(): THREE.BufferGeometry {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.Float32BufferAttribute(this.pos, 3));
    g.setAttribute('normal', new THREE.Float32BufferAttribute(this.nrm, 3));
    g.setAttribute('color', new THREE.Float32BufferAttribute(this.col, 3));
    g.setAttribute('skinIndex', new THREE.Uint16BufferAttribute(this.ji, 4));
    g.setAttribute('skinWeight', new THREE.Float32BufferAttribute(this.jw, 4));
    g.setIndex(this.idx);
    g.computeBoundingSphere();
    return g;
  }
}

function normaliseInfluences(w: Influences): Influences {
  const merged = new Map<number, number>();
  for (const [b, x] of w) if (x > 1e-4) merged.set(b, (merged.get(b) ?? 0) + x);
  const top = [...merged.entries()].sort((a, b) => b[1] - a[1]).slice(0, 4);
  const sum = top.reduce((s, [, x]) => s + x, 0);
  return sum > 0 ? top.map(([b, x]) => [b, x / sum]) : [[0, 1]];
}

/** The station at distance s along a loft, interpolated as the loft does. */
export function stationAt(st: readonly Station[], s: number): Station {
  for (let i = 0; i + 1 < st.length; i++) {
    const a = st[i]!;
    const b = st[i + 1]!;
    if (s > b.s && i + 2 < st.length) continue;
    const t = Math.min(1, Math.max(0, (s - a.s) / (b.s - a.s)));
    const p0 = st[i - 1] ?? a;
    const p3 = st[i + 2] ?? b;
    const cr = (f: (x: Station) => number): number => catmull(f(p0), f(a), f(b), f(p3), t);
    return {
      s,
      ru: cr((x) => x.ru),
      rv: cr((x) => x.rv),
      cu: cr((x) => x.cu ?? 0),
      cv: cr((x) => x.cv ?? 0),
      n: cr((x) => x.n ?? 2),
    };
  }
  return { ...st[st.length - 1]! };
}

/** Smooth resampling of the stations (Catmull-Rom on radii and offsets), by arc length. */
function resample(st: readonly Station[], perMetre: number): Station[] {
  if (perMetre <= 0 || st.length < 3) return [...st];
  const out: Station[] = [];
  for (let i = 0; i + 1 < st.length; i++) {
    const a = st[i]!;
    const b = st[i + 1]!;
    const p0 = st[i - 1] ?? a;
    const p3 = st[i + 2] ?? b;
    const steps = Math.max(1, Math.ceil((b.s - a.s) * perMetre));
    for (let k = 0; k < steps; k++) {
      const t = k / steps;
      const cr = (f: (x: Station) => number): number => catmull(f(p0), f(a), f(b), f(p3), t);
      const pole = k === 0 && a.ru < 1e-6 && a.rv < 1e-6;
      out.push({
        s: a.s + (b.s - a.s) * t,
        ru: pole
          ? 0
          : Math.max(
              0.001,
              cr((x) => x.ru),
            ),
        rv: pole
          ? 0
          : Math.max(
              0.001,
              cr((x) => x.rv),
            ),
        cu: cr((x) => x.cu ?? 0),
        cv: cr((x) => x.cv ?? 0),
        n: cr((x) => x.n ?? 2),
      });
    }
  }
  out.push({ ...st[st.length - 1]! });
  return out;
}

function catmull(p0: number, p1: number, p2: number, p3: number, t: number): number {
  const t2 = t * t;
  const t3 = t2 * t;
  return 0.5 * (2 * p1 + (-p0 + p2) * t + (2 * p0 - 5 * p1 + 4 * p2 - p3) * t2 + (-p0 + 3 * p1 - 3 * p2 + p3) * t3);
}

export const add3 = (a: V3, b: V3): V3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const sub3 = (a: V3, b: V3): V3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
export const scale3 = (a: V3, s: number): V3 => [a[0] * s, a[1] * s, a[2] * s];
export const dot3 = (a: V3, b: V3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const len3 = (a: V3): number => Math.hypot(a[0], a[1], a[2]);
export const cross = (a: V3, b: V3): V3 => [
  a[1] * b[2] - a[2] * b[1],
  a[2] * b[0] - a[0] * b[2],
  a[0] * b[1] - a[1] * b[0],
];

function perpendicular(dir: V3, hint?: V3): V3 {
  let h: V3 = hint ?? (Math.abs(dir[1]) < 0.9 ? [0, 1, 0] : [0, 0, 1]);
  if (Math.abs(dot3(h, dir)) > 0.99) h = [1, 0, 0];
  const u = sub3(h, scale3(dir, dot3(h, dir)));
  return scale3(u, 1 / len3(u));
}

/** Smooth 0 -> 1 between e0 and e1 (either order). */
export function smooth(e0: number, e1: number, x: number): number {
  const t = Math.min(1, Math.max(0, (x - e0) / (e1 - e0)));
  return t * t * (3 - 2 * t);
}
