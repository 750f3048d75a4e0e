import { locale, t } from '../i18n/i18n.js';

/**
 * An error message in the reader's language, as far as the app owns its words. Messages arrive as text
 * (from the worker, the readers, the link decoder), most of them a DecorumError's "where: what", e.g.
 * 'walk.json, frame 12, field "bodies": expected an array'. The where (file, line, frame, field) is the
 * app's and is translated; the what is translated when it is one of the app's own messages, and otherwise
 * (a reader's or a library's detail) shown as written, labelled as untranslated outside English. In
 * English the text is exactly the message.
 */
export interface ErrorWhere {
  file?: string;
  line?: number;
  frame?: number;
  field?: string;
}

export interface DescribedError {
  /** The translated location, '' when the message names none. */
  where: string;
  /** The translated separator between where and what (': '), '' without a where. */
  sep: string;
  /** The what: translated when the app owns it, else as written. */
  detail: string;
  /** Set when the detail is shown as written and the language is not English (the banner says so). */
  untranslatedLabel: string;
}

/** Splits a DecorumError message into its where (see src/core/errors.ts formatWhere) and its detail. */
export function splitWhere(message: string): { where: ErrorWhere | null; detail: string } {
  const colon = message.indexOf(': ');
  if (colon <= 0) return { where: null, detail: message };
  const parts = message.slice(0, colon).split(', ');
  const where: ErrorWhere = {};
  // From the end: field, frame, line (that order, each at most once); what is left is the file name.
  let i = parts.length;
  const last = (): string => parts[i - 1]!;
  let m: RegExpExecArray | null;
  if (i > 0 && (m = /^field "(.*)"$/.exec(last()))) (where.field = m[1]!), i--;
  if (i > 0 && (m = /^frame (\d+)$/.exec(last()))) (where.frame = Number(m[1])), i--;
  if (i > 0 && (m = /^line (\d+)$/.exec(last()))) (where.line = Number(m[1])), i--;
  const file = parts.slice(0, i).join(', ');
  const located = where.field !== undefined || where.frame !== undefined || where.line !== undefined;
  // Without a line, frame or field the prefix is a location only when it looks like a file name;
  // "Unexpected token: x" is a message, not a file called "Unexpected token".
  if (file) {
    if (!located && !/\.[A-Za-z0-9]{1,10}$/.test(file)) return { where: null, detail: message };
    where.file = file;
  } else if (!located) return { where: null, detail: message };
  return { where, detail: message.slice(colon + 2) };
}

export function whereText(w: ErrorWhere): string {
  const parts: string[] = [];
  if (w.file) parts.push(w.file);
  if (w.line !== undefined) parts.push(t('error.where.line', { line: w.line }));
  if (w.frame !== undefined) parts.push(t('error.where.frame', { frame: w.frame }));
  if (w.field !== undefined) parts.push(t('error.where.field', { field: w.field }));
  return parts.join(t('error.where.sep'));
}

/** The app's own messages (worker, scoring client, links), by their English text. */
const OWN: readonly [RegExp, (m: RegExpExecArray) => string][] = [
  [/^HTTP (\d{3})$/, (m) => t('error.msg.http', { status: m[1]! })],
  [/^the file holds no frames$/, () => t('error.msg.noFrames')],
  [/^the scoring worker failed to start$/, () => t('error.msg.workerStart')],
  [/^the linked recording did not open$/, () => t('error.msg.linkedNotOpen')],
];

export function describeError(message: string): DescribedError {
  const { where, detail } = splitWhere(message);
  let text: string | null = null;
  for (const [re, fn] of OWN) {
    const m = re.exec(detail);
    if (m) {
      text = fn(m);
      break;
    }
  }
  const w = where ? whereText(where) : '';
  return {
    where: w,
    sep: w ? t('error.where.end') : '',
    detail: text ?? detail,
    // Text with Japanese in it is the app's own (translated before it was thrown).
    untranslatedLabel:
      text === null && locale() !== 'en' && !/[\u3040-\u30ff\u3400-\u9fff]/.test(detail) ? t('error.untranslated') : '',
  };
}
