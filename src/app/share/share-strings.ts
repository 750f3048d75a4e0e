/**
 * Replay links: making one, and opening one (asking first for a recording on another site).
 * English and Japanese; src/app/i18n/strings.ts merges them into the app's one dictionary.
 */
export const shareEn = {
  'share.title': 'Share',
  'share.from': 'From (s)',
  'share.to': 'to (s)',
  'share.auto': 'auto',
  'share.around': 'Fit around the playhead',
  'share.aroundLabel': 'Fill in the longest clip around the playhead that fits in a link',
  'share.copy': 'Copy link',
  'share.copyLabel': 'Copy a link to this clip with its settings, labels and playhead',
  'share.back': 'Back to the whole recording',
  'share.linkLabel': 'Replay link',
  'share.copied': 'Link copied ({chars} characters). You are now watching the clip exactly as it opens from the link.',
  'share.copyManually':
    'The link ({chars} characters) is in the field below: select it and copy. You are now watching the clip as it opens from the link.',
  'share.tooLong': 'Even one frame does not fit in a {max}-character link.',
  'share.tooLongRange':
    'That clip needs {chars} characters; a link holds {max}. About {seconds} s around the playhead fit: choose a shorter range.',
  'share.badRange': 'Choose a range inside the recording (0 to {total} s), with "to" after "from".',
  'share.makeError': 'Could not make a link',
  'share.openError': 'Could not open that replay link',
  'share.clipName': '{name}, {from}–{to} s (shared)',
  'share.unnamed': 'Shared recording',
  'share.confirm.title': 'Load a recording from another site?',
  'share.confirm.body': 'This link plays a recording stored on {host}. Decorum only contacts that site if you say so.',
  'share.confirm.load': 'Load it',
  'share.confirm.cancel': 'Cancel',
} as const;

/** Exactly the English keys: a missing or extra one does not compile. */
export const shareJa: { readonly [K in keyof typeof shareEn]: string } = {
  'share.title': '共有',
  'share.from': '開始（秒）',
  'share.to': '終了（秒）',
  'share.auto': '自動',
  'share.around': '再生位置の前後に合わせる',
  'share.aroundLabel': 'リンクに収まる最長の区間を再生位置の前後で入力します',
  'share.copy': 'リンクをコピー',
  'share.copyLabel': 'この区間を設定・ラベル・再生位置ごと共有するリンクをコピーします',
  'share.back': '録画全体に戻る',
  'share.linkLabel': 'リプレイリンク',
  'share.copied':
    'リンクをコピーしました（{chars} 文字）。いまはリンクから開いたときとまったく同じ区間を表示しています。',
  'share.copyManually':
    'リンク（{chars} 文字）を下の欄に表示しました。選択してコピーしてください。いまはリンクから開いた区間を表示しています。',
  'share.tooLong': '1 フレームでも {max} 文字のリンクに収まりません。',
  'share.tooLongRange':
    'この区間には {chars} 文字が必要ですが、リンクは {max} 文字までです。再生位置の前後約 {seconds} 秒なら収まります。短い区間を選んでください。',
  'share.badRange': '録画の範囲内（0〜{total} 秒）で、終了を開始より後にしてください。',
  'share.makeError': 'リンクを作れませんでした',
  'share.openError': 'このリプレイリンクを開けませんでした',
  'share.clipName': '{name}、{from}〜{to} 秒（共有）',
  'share.unnamed': '共有された録画',
  'share.confirm.title': '別のサイトから録画を読み込みますか？',
  'share.confirm.body':
    'このリンクは {host} にある録画を再生します。許可したときだけ、Decorum はそのサイトに接続します。',
  'share.confirm.load': '読み込む',
  'share.confirm.cancel': 'キャンセル',
};
