import { DecorumError, PART_NAMES, type PartName } from '../core/index.js';
import {
  MAX_LABEL_FRAMES,
  annotators,
  sortParts,
  sortSegments,
  validateLabelFile,
  type LabelFile,
  type LabelSegment,
} from './label-file.js';
import { childrenNamed, escapeXml, parseXml, type XmlElement } from './xml.js';

/**
 * ELAN .eaf (EAF 3.0) for gesture researchers: one tier per annotator, one ALIGNABLE_ANNOTATION per
 * inappropriate segment, times in milliseconds. The annotation value is the parts, then " | " and the
 * note when there is one: "right_arm, head | scratching the nose"; "inappropriate" alone = whole body.
 * Frame count and fps travel as HEADER PROPERTYs so the file converts back exactly.
 */
const LINGUISTIC_TYPE = 'decorum-label';
const UNNAMED_TIER = 'labels';
const PROP_FRAMES = 'decorum:frameCount';
const PROP_FPS = 'decorum:fps';

export interface EafExportOptions {
  /** ISO date-time for the DATE attribute (the core never reads the clock); defaults to the epoch. */
  date?: string;
  author?: string;
  /** The recording's file name, written as the MEDIA_DESCRIPTOR so ELAN can show it beside the tiers. */
  mediaUrl?: string;
}

export function labelsToEaf(file: LabelFile, opts: EafExportOptions = {}): string {
  const msOf = (frame: number) => Math.round((frame * 1000) / file.fps);
  const times = [...new Set(file.segments.flatMap((s) => [msOf(s.start), msOf(s.end)]))].sort((a, b) => a - b);
  const slot = new Map(times.map((t, k) => [t, `ts${k + 1}`]));
  const names = annotators(file);
  // The unnamed annotator's tier must not collide with someone called "labels".
  const unnamedTier = names.includes(UNNAMED_TIER) ? `${UNNAMED_TIER}-unnamed` : UNNAMED_TIER;
  let annotationId = 0;
  const tiers = (names.length ? names : ['']).map((name) => {
    const segs = sortSegments(file.segments.filter((s) => (s.annotator ?? '') === name));
    const body = segs.map((s) => {
      const id = `a${++annotationId}`;
      return (
        `        <ANNOTATION>\n` +
        `            <ALIGNABLE_ANNOTATION ANNOTATION_ID="${id}" TIME_SLOT_REF1="${slot.get(msOf(s.start))}" TIME_SLOT_REF2="${slot.get(msOf(s.end))}">\n` +
        `                <ANNOTATION_VALUE>${escapeXml(annotationValue(s))}</ANNOTATION_VALUE>\n` +
        `            </ALIGNABLE_ANNOTATION>\n` +
        `        </ANNOTATION>\n`
      );
    });
    const attrs = `TIER_ID="${escapeXml(name || unnamedTier)}"${name ? ` ANNOTATOR="${escapeXml(name)}"` : ''} LINGUISTIC_TYPE_REF="${LINGUISTIC_TYPE}"`;
    return body.length ? `    <TIER ${attrs}>\n${body.join('')}    </TIER>\n` : `    <TIER ${attrs}/>\n`;
  });
  const media = opts.mediaUrl
    ? `        <MEDIA_DESCRIPTOR MEDIA_URL="${escapeXml(opts.mediaUrl)}" MIME_TYPE="application/json"/>\n`
    : '';
  return (
    `<?xml version="1.0" encoding="UTF-8"?>\n` +
    `<ANNOTATION_DOCUMENT AUTHOR="${escapeXml(opts.author ?? '')}" DATE="${escapeXml(opts.date ?? '1970-01-01T00:00:00Z')}" FORMAT="3.0" VERSION="3.0"` +
    ` xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.mpi.nl/tools/elan/EAFv3.0.xsd">\n` +
    `    <HEADER MEDIA_FILE="" TIME_UNITS="milliseconds">\n` +
    media +
    `        <PROPERTY NAME="${PROP_FRAMES}">${file.frameCount}</PROPERTY>\n` +
    `        <PROPERTY NAME="${PROP_FPS}">${file.fps}</PROPERTY>\n` +
    `        <PROPERTY NAME="lastUsedAnnotationId">${annotationId}</PROPERTY>\n` +
    `    </HEADER>\n` +
    (times.length
      ? `    <TIME_ORDER>\n${times.map((t) => `        <TIME_SLOT TIME_SLOT_ID="${slot.get(t)}" TIME_VALUE="${t}"/>\n`).join('')}    </TIME_ORDER>\n`
      : `    <TIME_ORDER/>\n`) +
    tiers.join('') +
    `    <LINGUISTIC_TYPE LINGUISTIC_TYPE_ID="${LINGUISTIC_TYPE}" TIME_ALIGNABLE="true" GRAPHIC_REFERENCES="false"/>\n` +
    `</ANNOTATION_DOCUMENT>\n`
  );
}

function annotationValue(s: LabelSegment): string {
  const parts = s.parts?.length ? sortParts(s.parts).join(', ') : 'inappropriate';
  return s.note ? `${parts} | ${s.note}` : parts;
}

/** "right_arm, head | note" -> parts + note. Text that names no parts is all note (whole body). */
function readValue(value: string): { parts: PartName[]; note: string } {
  const bar = value.indexOf('|');
  const head = (bar >= 0 ? value.slice(0, bar) : value).trim();
  const rest = bar >= 0 ? value.slice(bar + 1).trim() : '';
  const words = head.split(/[\s,;]+/).filter(Boolean);
  const isLabelWord = (w: string) => w === 'inappropriate' || w === 'all';
  if (words.length && words.every((w) => PART_NAMES.includes(w as PartName) || isLabelWord(w))) {
    return { parts: words.filter((w): w is PartName => PART_NAMES.includes(w as PartName)), note: rest };
  }
  return { parts: [], note: value.trim() };
}

export interface EafImportOptions {
  /** Default: the file's decorum:frameCount property, else the last annotation's end. */
  frameCount?: number;
  /** Default: the file's decorum:fps property, else 30. */
  fps?: number;
}

export interface EafImport {
  labels: LabelFile;
  /** What was skipped (annotations with unaligned time slots, dependent tiers, ...). */
  warnings: string[];
}

/**
 * Reads an .eaf: every time-aligned annotation on a top-level tier becomes an inappropriate segment of
 * that tier's annotator (ANNOTATOR, else the tier id). Dependent tiers and unaligned annotations are
 * skipped with a warning; anything malformed throws a DecorumError naming the line.
 */
export function eafToLabels(text: string, fileName = 'labels.eaf', opts: EafImportOptions = {}): EafImport {
  const doc = parseXml(text, fileName);
  const fail = (msg: string, el?: XmlElement, field?: string): never => {
    throw new DecorumError(msg, { file: fileName, ...(el ? { line: el.line } : {}), ...(field ? { field } : {}) });
  };
  if (doc.name !== 'ANNOTATION_DOCUMENT')
    fail(`not an ELAN file: the root element is <${doc.name}>, not <ANNOTATION_DOCUMENT>`, doc);
  const warnings: string[] = [];
  const header = childrenNamed(doc, 'HEADER')[0];
  const units = header?.attrs.TIME_UNITS ?? 'milliseconds';
  if (units !== 'milliseconds') fail(`TIME_UNITS "${units}" (only milliseconds are read)`, header, 'TIME_UNITS');
  const props = new Map((header ? childrenNamed(header, 'PROPERTY') : []).map((p) => [p.attrs.NAME ?? '', p] as const));
  const numProp = (name: string): number | undefined => {
    const p = props.get(name);
    if (!p) return undefined;
    const v = Number(p.text.trim());
    if (!p.text.trim() || !Number.isFinite(v))
      fail(`PROPERTY ${name} must be a number, got "${p.text.trim()}"`, p, name);
    return v;
  };
  const fps = opts.fps ?? numProp(PROP_FPS) ?? 30;
  if (!(fps > 0 && fps <= 1000)) fail(`fps must be in (0, 1000], got ${fps}`, props.get(PROP_FPS), PROP_FPS);

  const slots = new Map<string, number | undefined>();
  const order = childrenNamed(doc, 'TIME_ORDER')[0];
  if (!order) fail('no TIME_ORDER element', doc);
  for (const ts of childrenNamed(order!, 'TIME_SLOT')) {
    const id = ts.attrs.TIME_SLOT_ID;
    if (!id) fail('a TIME_SLOT without TIME_SLOT_ID', ts, 'TIME_SLOT_ID');
    if (slots.has(id!)) fail(`TIME_SLOT_ID "${id}" is used twice`, ts, 'TIME_SLOT_ID');
    const v = ts.attrs.TIME_VALUE;
    if (v !== undefined && !/^\d+$/.test(v.trim()))
      fail(`TIME_VALUE must be whole milliseconds >= 0, got "${v}"`, ts, 'TIME_VALUE');
    slots.set(id!, v === undefined ? undefined : Number(v));
  }

  const frameOf = (ms: number) => Math.round((ms * fps) / 1000);
  const segments: LabelSegment[] = [];
  const tierIds = new Set<string>();
  for (const tier of childrenNamed(doc, 'TIER')) {
    const id = tier.attrs.TIER_ID;
    if (!id) fail('a TIER without TIER_ID', tier, 'TIER_ID');
    if (tierIds.has(id!)) fail(`TIER_ID "${id}" is used twice`, tier, 'TIER_ID');
    tierIds.add(id!);
    if (tier.attrs.PARENT_REF !== undefined) {
      warnings.push(
        `tier "${id}" depends on "${tier.attrs.PARENT_REF}" and was skipped (only top-level tiers are labels)`,
      );
      continue;
    }
    const annotator =
      tier.attrs.ANNOTATOR !== undefined
        ? tier.attrs.ANNOTATOR.trim()
        : id === UNNAMED_TIER || id === `${UNNAMED_TIER}-unnamed`
          ? ''
          : id!;
    for (const ann of childrenNamed(tier, 'ANNOTATION')) {
      for (const a of ann.children) {
        if (a.name !== 'ALIGNABLE_ANNOTATION') {
          warnings.push(`tier "${id}", line ${a.line}: <${a.name}> skipped (not time-aligned)`);
          continue;
        }
        const ref1 = a.attrs.TIME_SLOT_REF1;
        const ref2 = a.attrs.TIME_SLOT_REF2;
        if (!ref1 || !slots.has(ref1)) fail(`TIME_SLOT_REF1 "${ref1 ?? ''}" names no TIME_SLOT`, a, 'TIME_SLOT_REF1');
        if (!ref2 || !slots.has(ref2)) fail(`TIME_SLOT_REF2 "${ref2 ?? ''}" names no TIME_SLOT`, a, 'TIME_SLOT_REF2');
        const t1 = slots.get(ref1!);
        const t2 = slots.get(ref2!);
        if (t1 === undefined || t2 === undefined) {
          warnings.push(
            `tier "${id}", line ${a.line}: annotation ${a.attrs.ANNOTATION_ID ?? ''} has an unaligned time slot, skipped`,
          );
          continue;
        }
        const start = frameOf(t1);
        const end = frameOf(t2);
        if (end <= start) {
          warnings.push(
            `tier "${id}", line ${a.line}: annotation ${a.attrs.ANNOTATION_ID ?? ''} is shorter than a frame (${t1}-${t2} ms), skipped`,
          );
          continue;
        }
        if (end > MAX_LABEL_FRAMES)
          fail(`annotation ends at ${t2} ms, past the longest recording read`, a, 'TIME_SLOT_REF2');
        const value = childrenNamed(a, 'ANNOTATION_VALUE')[0]?.text ?? '';
        const { parts, note } = readValue(value);
        const seg: LabelSegment = { start, end, label: 'inappropriate' };
        if (parts.length) seg.parts = parts;
        if (annotator) seg.annotator = annotator;
        if (note) seg.note = note;
        segments.push(seg);
      }
    }
  }
  const lastEnd = segments.reduce((m, s) => Math.max(m, s.end), 0);
  const frameCount = opts.frameCount ?? numProp(PROP_FRAMES) ?? lastEnd;
  if (lastEnd > frameCount) {
    fail(`annotations reach frame ${lastEnd} but the recording has ${frameCount} frames`, undefined, 'frameCount');
  }
  return {
    labels: validateLabelFile({ version: 1, frameCount, fps, segments: sortSegments(segments) }, fileName),
    warnings,
  };
}
