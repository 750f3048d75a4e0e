/**
 * Error notices: their titles, where in a file, and the app's own messages in the reader's language.
 * English and Japanese; src/app/i18n/strings.ts merges them into the app's one dictionary.
 */
export const errorEn = {
  'error.title': 'Could not open that file',
  'error.sampleTitle': 'Could not load the sample',
  'error.vrmTitle': 'Could not load that avatar',
  'error.modelsTitle': 'The models could not be loaded',
  'error.scoringTitle': 'Scoring stopped',
  'error.labelsTitle': 'Label mode could not start',
  'error.kept': 'The current recording keeps playing.',
  'error.dismiss': 'Dismiss',
  'error.where.line': 'line {line}',
  'error.where.frame': 'frame {frame}',
  'error.where.field': 'field "{field}"',
  'error.where.sep': ', ',
  'error.where.end': ': ',
  'error.untranslated': 'Details (in English):',
  'error.msg.http': 'HTTP {status}',
  'error.msg.noFrames': 'the file holds no frames',
  'error.msg.workerStart': 'the scoring worker failed to start',
  'error.msg.linkedNotOpen': 'the linked recording did not open',
  'error.noSampleTitle': 'No such sample',
  'error.noSample': 'There is no built-in sample called “{id}”; the default sample opened instead.',
} as const;

/** Exactly the English keys: a missing or extra one does not compile. */
export const errorJa: { readonly [K in keyof typeof errorEn]: string } = {
  'error.title': 'ファイルを開けませんでした',
  'error.sampleTitle': 'サンプルを読み込めませんでした',
  'error.vrmTitle': 'アバターを読み込めませんでした',
  'error.modelsTitle': 'モデルを読み込めませんでした',
  'error.scoringTitle': '評価が停止しました',
  'error.labelsTitle': 'ラベルモードを開始できませんでした',
  'error.kept': '現在の記録はそのまま再生を続けます。',
  'error.dismiss': '閉じる',
  'error.where.line': '{line} 行目',
  'error.where.frame': 'フレーム {frame}',
  'error.where.field': '項目「{field}」',
  'error.where.sep': '、',
  'error.where.end': ': ',
  'error.untranslated': '詳細（英語のまま）:',
  'error.msg.http': 'サーバーが HTTP {status} を返しました',
  'error.msg.noFrames': 'フレームがひとつもありません',
  'error.msg.workerStart': '評価ワーカーを起動できませんでした',
  'error.msg.linkedNotOpen': 'リンク先の記録を開けませんでした',
  'error.noSampleTitle': 'そのサンプルはありません',
  'error.noSample': '「{id}」という内蔵サンプルはありません。代わりに既定のサンプルを開きました。',
};
