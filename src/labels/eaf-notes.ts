/**
 * What an exported .eaf says about its media. Decorum's recordings are skeleton files (Azure Kinect JSON,
 * KinectReader CSV, NTU .skeleton, BVH), never video, and ELAN plays only audio and video: a
 * MEDIA_DESCRIPTOR pointing at the .json would make ELAN look for a file it cannot play. So the export
 * names no media and says, in an XML comment ELAN keeps to itself, which recording it labels and how to
 * open it in ELAN (README, "Label files").
 */
export function eafNotes(eaf: string, recordingName: string): string {
  // "--" may not appear inside an XML comment.
  const name = recordingName
    .replace(/[\u0000-\u001f\u007f]/g, ' ')
    .replace(/-{2,}/g, '-')
    .slice(0, 200);
  const comment =
    `<!--\n` +
    `  Decorum labels of "${name}" (a skeleton recording, not a video: ELAN cannot play it).\n` +
    `  This file links no media. ELAN opens it as it is (File > Open...): the tiers and their time-aligned\n` +
    `  annotations show on ELAN's timeline, in milliseconds from the recording's first frame.\n` +
    `  To watch the motion beside the tiers, link a video of the same take in ELAN (Edit > Linked Files...,\n` +
    `  Add...); its first frame must be the recording's first frame.\n` +
    `-->\n`;
  const decl = /^<\?xml[^>]*\?>\n?/.exec(eaf);
  return decl ? decl[0] + (decl[0].endsWith('\n') ? '' : '\n') + comment + eaf.slice(decl[0].length) : comment + eaf;
}
