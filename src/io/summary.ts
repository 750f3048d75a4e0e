import type { Recording } from '../core/index.js';

/** What `decorum inspect` prints and the app can show: a recording's facts as plain JSON. */
export interface RecordingSummary {
  file: string | null;
  format: string;
  frames: number;
  fps: number;
  duration_s: number;
  source_fps: number;
  bodies_seen: string[];
  body_chosen: string | null;
  frames_without_body: number;
  resampled: boolean;
  warnings: string[];
}

export function summarizeRecording(rec: Recording): RecordingSummary {
  let absent = 0;
  for (let i = 0; i < rec.frameCount; i++) if (!rec.present[i]) absent++;
  return {
    file: rec.info.source ?? null,
    format: rec.info.format,
    frames: rec.frameCount,
    fps: rec.fps,
    duration_s: Math.round((rec.frameCount / rec.fps) * 1000) / 1000,
    source_fps: rec.info.sourceFps,
    bodies_seen: rec.info.bodiesSeen,
    body_chosen: rec.info.bodyChosen,
    frames_without_body: absent,
    resampled: rec.info.resampled,
    warnings: rec.info.warnings,
  };
}
