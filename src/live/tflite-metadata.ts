/**
 * Reading and adding a named metadata buffer of a TFLite model (a FlatBuffer, schema tflite/schema.fbs),
 * for the lite pose bundle (pose-models.ts): MediaPipe Tasks reads an image model's input normalization
 * from its "TFLITE_METADATA" buffer and refuses a model without one, and Google's lite landmark model
 * ships (in @mediapipe/pose) without it. No FlatBuffer library reads a schema it has no generated code
 * for, and only a few fields matter here, so they are read by hand.
 *
 * Layout facts used: the file starts with the root table's offset and the "TFL3" identifier; a table
 * starts with a signed offset back to its vtable (u16 vtable size, u16 table size, u16 field offsets);
 * references are unsigned 32-bit offsets from where they are stored and so point forward. Model fields:
 * 0 version, 1 operator_codes, 2 subgraphs, 3 description, 4 buffers, 5 metadata_buffer, 6 metadata,
 * 7 signature_defs. Metadata: 0 name, 1 buffer (index). Buffer: 0 data [ubyte], 1 offset, 2 size.
 */

const IDENT = 'TFL3';
const MODEL_FIELDS = 8;
const F_BUFFERS = 4;
const F_METADATA = 6;

export class TfliteFormatError extends Error {}

class Reader {
  readonly view: DataView;
  constructor(readonly bytes: Uint8Array) {
    this.view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  }
  u32(at: number): number {
    if (at < 0 || at + 4 > this.bytes.length) throw new TfliteFormatError(`offset ${at} is outside the model`);
    return this.view.getUint32(at, true);
  }
  i32(at: number): number {
    if (at < 0 || at + 4 > this.bytes.length) throw new TfliteFormatError(`offset ${at} is outside the model`);
    return this.view.getInt32(at, true);
  }
  u16(at: number): number {
    if (at < 0 || at + 2 > this.bytes.length) throw new TfliteFormatError(`offset ${at} is outside the model`);
    return this.view.getUint16(at, true);
  }
  /** Where a table's field is stored (0: absent). */
  field(table: number, id: number): number {
    const vtable = table - this.i32(table);
    const size = this.u16(vtable);
    const slot = 4 + 2 * id;
    if (slot + 2 > size) return 0;
    const off = this.u16(vtable + slot);
    return off ? table + off : 0;
  }
  /** The target of a reference stored at `at`. */
  ref(at: number): number {
    return at + this.u32(at);
  }
  /** A vector of tables at a field: the tables' positions. */
  tables(table: number, id: number): number[] {
    const at = this.field(table, id);
    if (!at) return [];
    const vec = this.ref(at);
    const n = this.u32(vec);
    return Array.from({ length: n }, (_, k) => this.ref(vec + 4 + 4 * k));
  }
  string(at: number): string {
    const s = this.ref(at);
    return new TextDecoder().decode(this.bytes.subarray(s + 4, s + 4 + this.u32(s)));
  }
}

function root(r: Reader): number {
  if (r.bytes.length < 8 || new TextDecoder().decode(r.bytes.subarray(4, 8)) !== IDENT) {
    throw new TfliteFormatError('not a TFLite model (no "TFL3" identifier)');
  }
  return r.ref(0);
}

/** Each buffer's bytes, by index (a view into the model; empty for an empty buffer). */
export function tfliteBuffers(model: Uint8Array): Uint8Array[] {
  const r = new Reader(model);
  return r.tables(root(r), F_BUFFERS).map((b) => {
    const offset = r.field(b, 1);
    if (offset && (r.u32(offset) || r.u32(offset + 4))) {
      // Buffers stored outside the FlatBuffer (models over 2 GB) sit at absolute file offsets.
      throw new TfliteFormatError('buffers outside the FlatBuffer are not supported');
    }
    const data = r.field(b, 0);
    if (!data) return new Uint8Array(0);
    const v = r.ref(data);
    return model.subarray(v + 4, v + 4 + r.u32(v));
  });
}

/** The model's metadata entries: name -> buffer index. */
export function tfliteMetadataNames(model: Uint8Array): Map<string, number> {
  const r = new Reader(model);
  const out = new Map<string, number>();
  for (const m of r.tables(root(r), F_METADATA)) {
    const name = r.field(m, 0);
    const buffer = r.field(m, 1);
    out.set(name ? r.string(name) : '', buffer ? r.u32(buffer) : 0);
  }
  return out;
}

/** The bytes of the metadata buffer called `name`, or null. */
export function tfliteMetadata(model: Uint8Array, name = 'TFLITE_METADATA'): Uint8Array | null {
  const index = tfliteMetadataNames(model).get(name);
  if (index === undefined) return null;
  const buffers = tfliteBuffers(model);
  if (index >= buffers.length)
    throw new TfliteFormatError(`metadata "${name}" names buffer ${index} of ${buffers.length}`);
  return buffers[index]!;
}

/** Appends bytes to a growing list, each at an alignment, and says where. */
class Writer {
  private readonly parts: Uint8Array[] = [];
  length = 0;
  align(n: number): void {
    const pad = (n - (this.length % n)) % n;
    if (pad) this.bytes(new Uint8Array(pad));
  }
  bytes(b: Uint8Array): number {
    const at = this.length;
    this.parts.push(b);
    this.length += b.length;
    return at;
  }
  concat(): Uint8Array {
    const out = new Uint8Array(this.length);
    let o = 0;
    for (const p of this.parts) {
      out.set(p, o);
      o += p.length;
    }
    return out;
  }
}

/**
 * The model with a metadata buffer `name` holding `data` (one of that name already there is replaced).
 * Everything else, weights and graph, stays byte for byte: the old FlatBuffer is kept whole after a new
 * root Model table (forward references reach it; shifted by a multiple of 16, its buffers keep their
 * alignment), whose buffers and metadata vectors are the old ones plus the new entry.
 */
export function withTfliteMetadata(model: Uint8Array, name: string, data: Uint8Array): Uint8Array {
  const r = new Reader(model);
  const oldRoot = root(r);
  tfliteBuffers(model); // refuses external buffers, whose absolute offsets a shift would break
  const buffers = r.tables(oldRoot, F_BUFFERS);
  const metadata = r.tables(oldRoot, F_METADATA).filter((m) => {
    const n = r.field(m, 0);
    return !(n && r.string(n) === name);
  });
  // Positions in the new file are known only once the prefix is laid out, so it is laid out twice:
  // first to measure it, then for real with the old file's shift (a multiple of 16).
  const layout = (shift: number): Uint8Array => {
    const w = new Writer();
    const u32 = (v: number): Uint8Array => {
      const b = new Uint8Array(4);
      new DataView(b.buffer).setUint32(0, v, true);
      return b;
    };
    const header = new Uint8Array(8);
    header.set(new TextEncoder().encode(IDENT), 4);
    w.bytes(header);
    // Model vtable and table: every field an offset (or version) in 4 bytes.
    const vtable = new Uint8Array(4 + 2 * MODEL_FIELDS);
    const vt = new DataView(vtable.buffer);
    const present: number[] = [];
    for (let id = 0; id < MODEL_FIELDS; id++) {
      if (id === F_BUFFERS || id === F_METADATA || r.field(oldRoot, id)) present.push(id);
    }
    vt.setUint16(0, vtable.length, true);
    vt.setUint16(2, 4 + 4 * present.length, true);
    present.forEach((id, k) => vt.setUint16(4 + 2 * id, 4 + 4 * k, true));
    w.align(4);
    const vtAt = w.bytes(vtable);
    w.align(4);
    const table = new Uint8Array(4 + 4 * present.length);
    const tableAt = w.bytes(table);
    const tv = new DataView(table.buffer);
    tv.setInt32(0, tableAt - vtAt, true);
    new DataView(header.buffer).setUint32(0, tableAt, true);
    // The vectors and the new tables, each after what refers to it.
    const buffersVec = new Uint8Array(4 + 4 * (buffers.length + 1));
    const buffersAt = w.bytes(buffersVec);
    const metaVec = new Uint8Array(4 + 4 * (metadata.length + 1));
    const metaAt = w.bytes(metaVec);
    // Metadata table {name, buffer}.
    const metaVt = new Uint8Array([8, 0, 12, 0, 4, 0, 8, 0]);
    const metaVtAt = w.bytes(metaVt);
    const metaTable = new Uint8Array(12);
    const metaTableAt = w.bytes(metaTable);
    const mt = new DataView(metaTable.buffer);
    mt.setInt32(0, metaTableAt - metaVtAt, true);
    mt.setUint32(8, buffers.length, true);
    const nameBytes = new TextEncoder().encode(name);
    const str = new Uint8Array(4 + nameBytes.length + 1);
    new DataView(str.buffer).setUint32(0, nameBytes.length, true);
    str.set(nameBytes, 4);
    const strAt = w.bytes(str);
    mt.setUint32(4, strAt - (metaTableAt + 4), true);
    // Buffer table {data}.
    w.align(4);
    const bufVt = new Uint8Array([6, 0, 8, 0, 4, 0]);
    const bufVtAt = w.bytes(bufVt);
    w.align(4);
    const bufTable = new Uint8Array(8);
    const bufTableAt = w.bytes(bufTable);
    const bt = new DataView(bufTable.buffer);
    bt.setInt32(0, bufTableAt - bufVtAt, true);
    // The data's bytes 16-aligned, as the TFLite builder aligns buffers.
    while ((w.length + 4) % 16) w.bytes(new Uint8Array(1));
    const dataAt = w.bytes(u32(data.length));
    w.bytes(data);
    bt.setUint32(4, dataAt - (bufTableAt + 4), true);
    w.align(16);
    const base = Math.max(shift, w.length);
    if (base > w.length) w.bytes(new Uint8Array(base - w.length));
    // Fill in the references now that the old file's place (base) is known.
    const old = (at: number): number => base + at;
    present.forEach((id, k) => {
      const slot = tableAt + 4 + 4 * k;
      let target: number;
      if (id === F_BUFFERS) target = buffersAt;
      else if (id === F_METADATA) target = metaAt;
      else if (id === 0) {
        tv.setUint32(4 + 4 * k, r.u32(r.field(oldRoot, 0)), true);
        return;
      } else target = old(r.ref(r.field(oldRoot, id)));
      tv.setUint32(4 + 4 * k, target - slot, true);
    });
    const bv = new DataView(buffersVec.buffer);
    bv.setUint32(0, buffers.length + 1, true);
    buffers.forEach((b, k) => bv.setUint32(4 + 4 * k, old(b) - (buffersAt + 4 + 4 * k), true));
    bv.setUint32(4 + 4 * buffers.length, bufTableAt - (buffersAt + 4 + 4 * buffers.length), true);
    const mv = new DataView(metaVec.buffer);
    mv.setUint32(0, metadata.length + 1, true);
    metadata.forEach((m, k) => mv.setUint32(4 + 4 * k, old(m) - (metaAt + 4 + 4 * k), true));
    mv.setUint32(4 + 4 * metadata.length, metaTableAt - (metaAt + 4 + 4 * metadata.length), true);
    w.bytes(model);
    return w.concat();
  };
  const measured = layout(0).length - model.length;
  return layout(measured);
}
