/**
 * Opening a recording: the sample menu, the file button, dropping a file.
 * English and Japanese; src/app/i18n/strings.ts merges them into the app's one dictionary.
 */
export const openEn = {
  'open.sample': 'Sample',
  'open.sampleLabel': 'Built-in sample',
  'open.file': 'Open file…',
  'open.fileLabel': 'Open a recording file (Azure Kinect JSON, KinectReader CSV, NTU .skeleton, BVH)',
  'open.drop': 'Drop a recording to open it',
  'open.reading': 'Reading {name}…',
  'open.custom': 'File: {name}',
  'open.live': 'Live camera',
  'open.notes': 'Reading notes: {count}',
  'open.group.generated': 'Generated scenarios',
  'open.group.real': 'Real Kinect v2 recordings',
} as const;

/** Exactly the English keys: a missing or extra one does not compile. */
export const openJa: { readonly [K in keyof typeof openEn]: string } = {
  'open.sample': 'サンプル',
  'open.sampleLabel': '内蔵サンプル',
  'open.file': 'ファイルを開く…',
  'open.fileLabel': '記録ファイルを開く（Azure Kinect JSON、KinectReader CSV、NTU .skeleton、BVH）',
  'open.drop': 'ここに記録ファイルをドロップして開く',
  'open.reading': '{name} を読み込み中…',
  'open.custom': 'ファイル: {name}',
  'open.live': 'ライブカメラ',
  'open.notes': '読み込みメモ {count} 件',
  'open.group.generated': '生成したシナリオ',
  'open.group.real': '実際の Kinect v2 記録',
};
