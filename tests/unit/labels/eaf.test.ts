import { describe, expect, it } from 'vitest';
import { DecorumError } from '../../../src/core/errors.js';
import { eafToLabels, labelsToEaf } from '../../../src/labels/eaf.js';
import { annotators, frameMask, partMask, type LabelFile } from '../../../src/labels/label-file.js';
import { childrenNamed, escapeXml, parseXml } from '../../../src/labels/xml.js';

const LABELS: LabelFile = {
  version: 1,
  frameCount: 300,
  fps: 30,
  segments: [
    {
      start: 45,
      end: 90,
      label: 'inappropriate',
      parts: ['right_arm', 'head'],
      annotator: 'Kim <K&K>',
      note: 'scratches nose | twice',
    },
    { start: 100, end: 131, label: 'inappropriate', annotator: 'Kim <K&K>' },
    { start: 50, end: 95, label: 'inappropriate', parts: ['right_arm'], annotator: 'lee' },
    { start: 200, end: 210, label: 'inappropriate' },
  ],
};

describe('ELAN .eaf export', () => {
  it('writes a well-formed EAF 3.0 document: time slots in ms, one tier per annotator, resolvable refs', () => {
    const xml = labelsToEaf(LABELS, { date: '2025-01-02T03:04:05Z', author: 'decorum', mediaUrl: 'rec.json' });
    const doc = parseXml(xml, 'out.eaf');
    expect(doc.name).toBe('ANNOTATION_DOCUMENT');
    expect(doc.attrs).toMatchObject({ FORMAT: '3.0', VERSION: '3.0', DATE: '2025-01-02T03:04:05Z', AUTHOR: 'decorum' });
    expect(doc.attrs['xsi:noNamespaceSchemaLocation']).toBe('http://www.mpi.nl/tools/elan/EAFv3.0.xsd');
    // The schema's element order: HEADER, TIME_ORDER, TIER*, LINGUISTIC_TYPE*.
    const order = doc.children.map((c) => c.name);
    expect(order).toEqual(['HEADER', 'TIME_ORDER', 'TIER', 'TIER', 'TIER', 'LINGUISTIC_TYPE']);
    expect(doc.children[0]!.attrs.TIME_UNITS).toBe('milliseconds');

    const slots = childrenNamed(doc.children[1]!, 'TIME_SLOT');
    const ms = new Map(slots.map((s) => [s.attrs.TIME_SLOT_ID!, Number(s.attrs.TIME_VALUE)]));
    expect(ms.size).toBe(slots.length); // ids unique
    const values = slots.map((s) => Number(s.attrs.TIME_VALUE));
    expect(values).toEqual([...values].sort((a, b) => a - b));
    expect(values).toContain(1500); // frame 45 at 30 fps
    expect(values).toContain(4367); // frame 131 -> 4366.67 ms, rounded

    const tiers = childrenNamed(doc, 'TIER');
    expect(tiers.map((t) => [t.attrs.TIER_ID, t.attrs.ANNOTATOR])).toEqual([
      ['labels', undefined],
      ['Kim <K&K>', 'Kim <K&K>'],
      ['lee', 'lee'],
    ]);
    const lt = doc.children[5]!.attrs.LINGUISTIC_TYPE_ID;
    const ids = new Set<string>();
    for (const t of tiers) {
      expect(t.attrs.LINGUISTIC_TYPE_REF).toBe(lt);
      for (const ann of childrenNamed(t, 'ANNOTATION')) {
        const a = childrenNamed(ann, 'ALIGNABLE_ANNOTATION')[0]!;
        expect(ids.has(a.attrs.ANNOTATION_ID!)).toBe(false);
        ids.add(a.attrs.ANNOTATION_ID!);
        expect(ms.get(a.attrs.TIME_SLOT_REF1!)).toBeLessThan(ms.get(a.attrs.TIME_SLOT_REF2!)!);
      }
    }
    const kim = childrenNamed(tiers[1]!, 'ANNOTATION').map((a) => a.children[0]!.children[0]!.text);
    expect(kim).toEqual(['head, right_arm | scratches nose | twice', 'inappropriate']);
    const lastId = childrenNamed(doc.children[0]!, 'PROPERTY').find(
      (p) => p.attrs.NAME === 'lastUsedAnnotationId',
    )!.text;
    expect(Number(lastId)).toBe(4);
  });

  it('converts back to the same masks, annotators and notes', () => {
    const { labels, warnings } = eafToLabels(labelsToEaf(LABELS), 'x.eaf');
    expect(warnings).toEqual([]);
    expect(labels.frameCount).toBe(300);
    expect(annotators(labels)).toEqual(annotators(LABELS));
    for (const a of annotators(LABELS)) {
      expect([...frameMask(labels, { annotator: a })]).toEqual([...frameMask(LABELS, { annotator: a })]);
      expect([...partMask(labels, { annotator: a })]).toEqual([...partMask(LABELS, { annotator: a })]);
    }
    expect(labels.segments.find((s) => s.start === 45)!.note).toBe('scratches nose | twice');
    // An empty file is valid too.
    const empty = eafToLabels(labelsToEaf({ version: 1, frameCount: 9, fps: 25, segments: [] }));
    expect(empty.labels).toEqual({ version: 1, frameCount: 9, fps: 25, segments: [] });
  });

  it('reads an ELAN-made file: free-text values, dependent tiers and unaligned slots are handled', () => {
    const elan = `<?xml version="1.0" encoding="UTF-8"?>
<!-- made in ELAN 6.7 -->
<ANNOTATION_DOCUMENT AUTHOR="" DATE="2024-05-01T10:00:00+02:00" FORMAT="3.0" VERSION="3.0"
    xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://www.mpi.nl/tools/elan/EAFv3.0.xsd">
    <HEADER MEDIA_FILE="" TIME_UNITS="milliseconds">
        <MEDIA_DESCRIPTOR MEDIA_URL="file:///clip.mp4" MIME_TYPE="video/mp4"/>
        <PROPERTY NAME="URN">urn:nl-mpi-tools-elan-eaf:0c0e</PROPERTY>
    </HEADER>
    <TIME_ORDER>
        <TIME_SLOT TIME_SLOT_ID="ts1" TIME_VALUE="1000"/>
        <TIME_SLOT TIME_SLOT_ID="ts2" TIME_VALUE="2000"/>
        <TIME_SLOT TIME_SLOT_ID="ts3"/>
        <TIME_SLOT TIME_SLOT_ID="ts4" TIME_VALUE="3000"/>
        <TIME_SLOT TIME_SLOT_ID="ts5" TIME_VALUE='3040'/>
    </TIME_ORDER>
    <TIER LINGUISTIC_TYPE_REF="default-lt" TIER_ID="gestures">
        <ANNOTATION>
            <ALIGNABLE_ANNOTATION ANNOTATION_ID="a1" TIME_SLOT_REF1="ts1" TIME_SLOT_REF2="ts2">
                <ANNOTATION_VALUE>touches face &amp; hair</ANNOTATION_VALUE>
            </ALIGNABLE_ANNOTATION>
        </ANNOTATION>
        <ANNOTATION>
            <ALIGNABLE_ANNOTATION ANNOTATION_ID="a2" TIME_SLOT_REF1="ts2" TIME_SLOT_REF2="ts3">
                <ANNOTATION_VALUE>left_arm</ANNOTATION_VALUE>
            </ALIGNABLE_ANNOTATION>
        </ANNOTATION>
        <ANNOTATION>
            <ALIGNABLE_ANNOTATION ANNOTATION_ID="a3" TIME_SLOT_REF1="ts4" TIME_SLOT_REF2="ts5">
                <ANNOTATION_VALUE><![CDATA[left_leg right_leg | <crossed>]]></ANNOTATION_VALUE>
            </ALIGNABLE_ANNOTATION>
        </ANNOTATION>
    </TIER>
    <TIER LINGUISTIC_TYPE_REF="ref" PARENT_REF="gestures" TIER_ID="comments">
        <ANNOTATION><REF_ANNOTATION ANNOTATION_ID="a9" ANNOTATION_REF="a1"><ANNOTATION_VALUE>x</ANNOTATION_VALUE></REF_ANNOTATION></ANNOTATION>
    </TIER>
    <TIER LINGUISTIC_TYPE_REF="default-lt" TIER_ID="t2" ANNOTATOR="Noor">
        <ANNOTATION>
            <ALIGNABLE_ANNOTATION ANNOTATION_ID="a4" TIME_SLOT_REF1="ts4" TIME_SLOT_REF2="ts2">
                <ANNOTATION_VALUE>head</ANNOTATION_VALUE>
            </ALIGNABLE_ANNOTATION>
        </ANNOTATION>
        <ANNOTATION>
            <ALIGNABLE_ANNOTATION ANNOTATION_ID="a5" TIME_SLOT_REF1="ts1" TIME_SLOT_REF2="ts4">
                <ANNOTATION_VALUE>head, torso</ANNOTATION_VALUE>
            </ALIGNABLE_ANNOTATION>
        </ANNOTATION>
    </TIER>
    <LINGUISTIC_TYPE GRAPHIC_REFERENCES="false" LINGUISTIC_TYPE_ID="default-lt" TIME_ALIGNABLE="true"/>
</ANNOTATION_DOCUMENT>`;
    const { labels, warnings } = eafToLabels(elan, 'elan.eaf', { frameCount: 120 });
    expect(labels.fps).toBe(30);
    expect(labels.segments).toEqual([
      { start: 30, end: 60, label: 'inappropriate', annotator: 'gestures', note: 'touches face & hair' },
      { start: 30, end: 90, label: 'inappropriate', parts: ['head', 'torso'], annotator: 'Noor' },
      {
        start: 90,
        end: 91,
        label: 'inappropriate',
        parts: ['left_leg', 'right_leg'],
        annotator: 'gestures',
        note: '<crossed>',
      },
    ]);
    expect(warnings).toHaveLength(3);
    expect(warnings.join('\n')).toMatch(/a2 has an unaligned time slot/);
    expect(warnings.join('\n')).toMatch(/"comments" depends on "gestures"/);
    expect(warnings.join('\n')).toMatch(/a4 is shorter than a frame/);
    // Without a frame count, the last annotation's end is the length.
    expect(eafToLabels(elan, 'elan.eaf').labels.frameCount).toBe(91);
  });

  it('rejects broken and hostile files with the file and line', () => {
    const err = (text: string, re: RegExp) => {
      let e: unknown;
      try {
        eafToLabels(text, 'b.eaf');
      } catch (x) {
        e = x;
      }
      expect(e).toBeInstanceOf(DecorumError);
      expect((e as Error).message).toMatch(re);
    };
    const doc = (body: string) =>
      `<ANNOTATION_DOCUMENT><HEADER/><TIME_ORDER><TIME_SLOT TIME_SLOT_ID="ts1" TIME_VALUE="0"/><TIME_SLOT TIME_SLOT_ID="ts2" TIME_VALUE="500"/></TIME_ORDER>${body}</ANNOTATION_DOCUMENT>`;
    err('<ANNOTATION_DOCUMENT>\n<HEADER>\n</TIER>', /^b\.eaf, line 3: not well-formed XML: <\/TIER> closes <HEADER>/);
    err('<ANNOTATION_DOCUMENT><HEADER/>', /<ANNOTATION_DOCUMENT> \(line 1\) is never closed/);
    err('<html/>', /not an ELAN file/);
    err('{"version":1}', /text outside the root element/);
    err(
      doc(
        '<TIER TIER_ID="t"><ANNOTATION><ALIGNABLE_ANNOTATION ANNOTATION_ID="a" TIME_SLOT_REF1="ts1" TIME_SLOT_REF2="ts9"/></ANNOTATION></TIER>',
      ),
      /TIME_SLOT_REF2 "ts9" names no TIME_SLOT/,
    );
    err(doc('<TIER TIER_ID="t"/><TIER TIER_ID="t"/>'), /TIER_ID "t" is used twice/);
    err(doc('').replace('TIME_VALUE="0"', 'TIME_VALUE="-5"'), /TIME_VALUE must be whole milliseconds/);
    err(doc('').replace('<HEADER/>', '<HEADER TIME_UNITS="NTSC-frames"/>'), /TIME_UNITS "NTSC-frames"/);
    // No entity expansion: a billion-laughs DOCTYPE is skipped and its entity is unknown.
    err(
      '<!DOCTYPE d [<!ENTITY lol "lol"><!ENTITY lol2 "&lol;&lol;">]>\n<ANNOTATION_DOCUMENT>&lol2;</ANNOTATION_DOCUMENT>',
      /line 2: not well-formed XML: unknown entity &lol2;/,
    );
    err(
      doc(
        '<TIER TIER_ID="t"><ANNOTATION><ALIGNABLE_ANNOTATION ANNOTATION_ID="a" TIME_SLOT_REF1="ts1" TIME_SLOT_REF2="ts2"/></ANNOTATION></TIER>',
      ).replace('<HEADER/>', '<HEADER><PROPERTY NAME="decorum:frameCount">10</PROPERTY></HEADER>'),
      /reach frame 15 but the recording has 10 frames/,
    );
  });
});

describe('XML reader', () => {
  it('reads attributes, entities, CDATA and comments and tracks lines', () => {
    const el = parseXml(
      `<?xml version="1.0"?>\n<a x='1' y="&lt;&#65;&#x42;&quot;">\n  <!-- c -->\n  <b>t&amp;u<![CDATA[<v>]]></b>\n  <c/>\n</a>`,
    );
    expect(el.attrs).toEqual({ x: '1', y: '<AB"' });
    expect(el.children.map((c) => [c.name, c.line, c.text])).toEqual([
      ['b', 4, 't&u<v>'],
      ['c', 5, ''],
    ]);
    expect(() => parseXml('<a b="1" b="2"/>')).toThrow(/appears twice/);
    expect(() => parseXml('<a>1 & 2</a>')).toThrow(/"&" that starts no entity/);
    expect(() => parseXml('<a/><b/>')).toThrow(/a second root element/);
    expect(() => parseXml('<a>' + '<b>'.repeat(300))).toThrow(/nested deeper/);
  });

  it('escapes what it writes so any annotator name survives', () => {
    const name = `Ann "A" <a&b> 'x'\ttab\nline`;
    expect(parseXml(`<t n="${escapeXml(name)}">${escapeXml(name)}</t>`)).toMatchObject({
      attrs: { n: name },
      text: name,
    });
  });
});
