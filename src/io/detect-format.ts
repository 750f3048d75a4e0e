/** The formats readRecording understands, by the name that ends up in RecordingInfo.format. */
export type FormatId = 'azure-json' | 'kinectreader-csv' | 'ntu-skeleton' | 'bvh';

export const FORMAT_NAMES: Record<FormatId, string> = {
  'azure-json': 'Azure Kinect offline_processor JSON',
  'kinectreader-csv': 'KinectReader CSV',
  'ntu-skeleton': 'NTU RGB+D .skeleton',
  bvh: 'BVH',
};

/** Characters of the file's start that detection looks at. */
export const DETECT_CHARS = 64 * 1024;

/**
 * Which format a file is, from its first characters only (never its name, which users get wrong):
 * - `{` and an offline_processor key (bone_list, frames, joint_names, body_id) -> Azure Kinect JSON
 * - `HIERARCHY` -> BVH
 * - a first line of comma-separated values starting with an integer -> KinectReader CSV
 * - a first line with one integer, then another line with one integer -> NTU .skeleton
 * Returns null for anything else (including other JSON).
 */
export function detectFormat(head: string): FormatId | null {
  const text = head.replace(/^\uFEFF/, '').trimStart();
  if (text.startsWith('{')) return /"(bone_list|frames|joint_names|body_id)"\s*:/.test(text) ? 'azure-json' : null;
  if (/^HIERARCHY\b/i.test(text)) return 'bvh';
  const lines = text
    .split(/\r?\n/)
    .map((l) => l.trim())
    .filter((l) => l.length > 0);
  const first = lines[0] ?? '';
  if (/^-?\d+\s*,/.test(first) && first.split(',').length >= 5) return 'kinectreader-csv';
  if (/^\d+$/.test(first) && (lines.length === 1 ? first === '0' : /^\d+$/.test(lines[1]!))) return 'ntu-skeleton';
  return null;
}

/** Why detection failed, for the error message. */
export function describeUnknown(head: string): string {
  const text = head.replace(/^\uFEFF/, '').trimStart();
  if (!text) return 'the file is empty';
  // eslint-disable-next-line no-control-regex
  if (/[\u0000-\u0008\u000e-\u001f]/.test(text.slice(0, 4096)) || text.includes('\uFFFD')) {
    return 'unknown format: the file is binary (a .mkv needs Azure Kinect offline_processor first)';
  }
  if (text.startsWith('{') || text.startsWith('[')) {
    return 'unknown format: JSON, but not Azure Kinect offline_processor output (no "frames", "joint_names" or "bone_list")';
  }
  return `unknown format: expected ${Object.values(FORMAT_NAMES).join(', ')}`;
}
