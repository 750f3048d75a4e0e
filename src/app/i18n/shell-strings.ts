/**
 * The words of the whole shell: the app's name, the language switch, lists and times (i18n.ts formats
 * them), and the body's parts and joints, which every feature names.
 * English and Japanese; src/app/i18n/strings.ts merges them into the app's one dictionary.
 */
export const shellEn = {
  'app.title': 'Decorum',
  'app.tagline': 'Keeps a tracked avatar polite',
  'app.loading': 'Loading…',
  'app.skip': 'Skip to the player',

  'lang.label': 'Language',

  'list.sep': ', ',

  'time.oneFrame': '{time} (1 frame)',
  'time.frames': '{time} ({count} frames)',

  'part.head': 'Head',
  'part.torso': 'Torso',
  'part.left_arm': 'Left arm',
  'part.right_arm': 'Right arm',
  'part.left_leg': 'Left leg',
  'part.right_leg': 'Right leg',

  'joint.SpineBase': 'Pelvis',
  'joint.SpineMid': 'Mid spine',
  'joint.Neck': 'Neck',
  'joint.Head': 'Head',
  'joint.ShoulderLeft': 'Left shoulder',
  'joint.ElbowLeft': 'Left elbow',
  'joint.WristLeft': 'Left wrist',
  'joint.HandLeft': 'Left hand',
  'joint.ShoulderRight': 'Right shoulder',
  'joint.ElbowRight': 'Right elbow',
  'joint.WristRight': 'Right wrist',
  'joint.HandRight': 'Right hand',
  'joint.HipLeft': 'Left hip',
  'joint.KneeLeft': 'Left knee',
  'joint.AnkleLeft': 'Left ankle',
  'joint.FootLeft': 'Left foot',
  'joint.HipRight': 'Right hip',
  'joint.KneeRight': 'Right knee',
  'joint.AnkleRight': 'Right ankle',
  'joint.FootRight': 'Right foot',
  'joint.SpineShoulder': 'Upper spine',
  'joint.HandTipLeft': 'Left fingertips',
  'joint.ThumbLeft': 'Left thumb',
  'joint.HandTipRight': 'Right fingertips',
  'joint.ThumbRight': 'Right thumb',
} as const;

/** Exactly the English keys: a missing or extra one does not compile. */
export const shellJa: { readonly [K in keyof typeof shellEn]: string } = {
  'app.title': 'Decorum',
  'app.tagline': 'トラッキングしたアバターを、いつも礼儀正しく',
  'app.loading': '読み込み中…',
  'app.skip': 'プレーヤーへ移動',

  'lang.label': '言語',

  'list.sep': '、',

  'time.oneFrame': '{time}（1 フレーム）',
  'time.frames': '{time}（{count} フレーム）',

  'part.head': '頭',
  'part.torso': '胴体',
  'part.left_arm': '左腕',
  'part.right_arm': '右腕',
  'part.left_leg': '左脚',
  'part.right_leg': '右脚',

  'joint.SpineBase': '骨盤',
  'joint.SpineMid': '背骨中央',
  'joint.Neck': '首',
  'joint.Head': '頭',
  'joint.ShoulderLeft': '左肩',
  'joint.ElbowLeft': '左肘',
  'joint.WristLeft': '左手首',
  'joint.HandLeft': '左手',
  'joint.ShoulderRight': '右肩',
  'joint.ElbowRight': '右肘',
  'joint.WristRight': '右手首',
  'joint.HandRight': '右手',
  'joint.HipLeft': '左股関節',
  'joint.KneeLeft': '左膝',
  'joint.AnkleLeft': '左足首',
  'joint.FootLeft': '左足',
  'joint.HipRight': '右股関節',
  'joint.KneeRight': '右膝',
  'joint.AnkleRight': '右足首',
  'joint.FootRight': '右足',
  'joint.SpineShoulder': '背骨上部',
  'joint.HandTipLeft': '左指先',
  'joint.ThumbLeft': '左親指',
  'joint.HandTipRight': '右指先',
  'joint.ThumbRight': '右親指',
};
