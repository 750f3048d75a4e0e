/**
 * Bad input: always says where (file, frame, field) so a user can find the problem. The CLI prints the
 * message on one line and exits 2; the app shows it and keeps the current recording.
 */
export class DecorumError extends Error {
  override name = 'DecorumError';
  constructor(
    message: string,
    readonly where: { file?: string; frame?: number; field?: string; line?: number } = {},
  ) {
    super(formatWhere(where) + message);
  }
}

function formatWhere(w: DecorumError['where']): string {
  const parts: string[] = [];
  if (w.file) parts.push(w.file);
  if (w.line !== undefined) parts.push(`line ${w.line}`);
  if (w.frame !== undefined) parts.push(`frame ${w.frame}`);
  if (w.field) parts.push(`field "${w.field}"`);
  return parts.length ? parts.join(', ') + ': ' : '';
}
