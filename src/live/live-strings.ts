import { locale } from '../app/i18n/i18n.js';

/**
 * The live view's text, English and Japanese, following the app's language (src/app/i18n). Kept
 * beside the live modules so the live view can change without touching the app's dictionary.
 */
const en = {
  'live.title': 'Live camera',
  'live.start': 'Live camera',
  'live.startLabel': 'Drive the avatar from a webcam',
  'live.stop': 'Stop camera',
  'live.name': 'Live camera',
  'live.camera': 'Camera',
  'live.cameraDefault': 'Default camera',
  'live.cameraUnnamed': 'Camera {n}',
  'live.model': 'Pose model',
  'live.model.full': 'Full',
  'live.model.note': 'Only the “full” pose landmarker ships with the app; “lite” and “heavy” are not included.',
  'live.delegate': 'Runs on',
  'live.delegate.GPU': 'GPU (CPU if none)',
  'live.delegate.CPU': 'CPU',
  'live.record': 'Record skeleton',
  'live.recordStop': 'Stop and save',
  'live.recording': 'Recording {time}',
  'live.recordFull': 'The take reached {minutes} minutes and was stopped.',
  'live.saved': 'Saved {file} ({frames} frames).',
  'live.openTake': 'Open the take',
  'live.privacy': 'Camera images stay in this browser. Only the skeleton is used, and only the skeleton is recorded.',
  'live.stats': '{camera} fps camera · {pose} fps pose · {latency} ms to avatar',
  'live.statsDetail': 'pose {detect} ms · pipeline {step} ms · buffer {buffer} ms · {dropped} frames dropped',
  'live.retry': 'Try again',
  'live.state.off': 'Camera off',
  'live.state.starting': 'Starting the camera…',
  'live.state.loading': 'Loading pose estimation…',
  'live.state.running': 'Camera on',
  'live.state.denied': 'Camera access is blocked. Allow the camera for this page and it will start by itself.',
  'live.state.no-camera': 'No camera found. Connect one and it will start by itself.',
  'live.state.busy': 'The camera is in use by another program. Trying again…',
  'live.state.lost': 'The camera was disconnected. Waiting for it to come back…',
  'live.state.hidden': 'Paused while the page is hidden.',
  'live.state.unsupported': 'This browser cannot use a camera here (it needs https or localhost).',
  'live.state.poseError': 'Pose estimation could not start: {message}',
  'live.state.modelsError': 'The models could not be loaded: {message}',
  'live.person.none': 'Nobody in view: the avatar plays idle motion.',
  'live.person.seen': 'Following the person in view.',
} as const;

export type LiveStringKey = keyof typeof en;

const ja: { readonly [K in LiveStringKey]: string } = {
  'live.title': 'ライブカメラ',
  'live.start': 'ライブカメラ',
  'live.startLabel': 'Web カメラでアバターを動かす',
  'live.stop': 'カメラ停止',
  'live.name': 'ライブカメラ',
  'live.camera': 'カメラ',
  'live.cameraDefault': '既定のカメラ',
  'live.cameraUnnamed': 'カメラ {n}',
  'live.model': '姿勢推定モデル',
  'live.model.full': 'Full',
  'live.model.note': 'アプリに同梱している姿勢推定モデルは「full」だけです (「lite」と「heavy」は含みません)。',
  'live.delegate': '実行先',
  'live.delegate.GPU': 'GPU (なければ CPU)',
  'live.delegate.CPU': 'CPU',
  'live.record': '骨格を記録',
  'live.recordStop': '止めて保存',
  'live.recording': '記録中 {time}',
  'live.recordFull': '記録が {minutes} 分に達したので止めました。',
  'live.saved': '{file} を保存しました ({frames} フレーム)。',
  'live.openTake': '記録を開く',
  'live.privacy': 'カメラの画像はこのブラウザの外に出ません。使うのも記録するのも骨格だけです。',
  'live.stats': 'カメラ {camera} fps · 姿勢 {pose} fps · アバターまで {latency} ms',
  'live.statsDetail': '姿勢推定 {detect} ms · パイプライン {step} ms · バッファ {buffer} ms · 落としたフレーム {dropped}',
  'live.retry': 'もう一度',
  'live.state.off': 'カメラ停止中',
  'live.state.starting': 'カメラを起動しています…',
  'live.state.loading': '姿勢推定を準備しています…',
  'live.state.running': 'カメラ作動中',
  'live.state.denied': 'カメラへのアクセスがブロックされています。このページにカメラを許可すると自動で始まります。',
  'live.state.no-camera': 'カメラが見つかりません。つなぐと自動で始まります。',
  'live.state.busy': 'カメラは他のプログラムが使っています。もう一度試しています…',
  'live.state.lost': 'カメラが外れました。戻るのを待っています…',
  'live.state.hidden': 'ページが隠れている間は止めています。',
  'live.state.unsupported': 'このブラウザではここでカメラを使えません (https か localhost が必要です)。',
  'live.state.poseError': '姿勢推定を始められません: {message}',
  'live.state.modelsError': 'モデルを読み込めません: {message}',
  'live.person.none': '誰も映っていません: アバターは待機の動きをしています。',
  'live.person.seen': '映っている人の動きに追従しています。',
};

export function lt(key: LiveStringKey, params?: Record<string, string | number>): string {
  let s: string = (locale() === 'ja' ? ja : en)[key];
  if (params) for (const [k, v] of Object.entries(params)) s = s.split(`{${k}}`).join(String(v));
  return s;
}
