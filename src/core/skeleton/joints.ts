/**
 * The canonical skeleton: Kinect v2's 25 joints, in JointType order and names, so every research
 * dataset and the paper's 75-value pose (25 joints x 3 rotation values) line up without a table.
 */
export const JOINT_NAMES = [
  'SpineBase',
  'SpineMid',
  'Neck',
  'Head',
  'ShoulderLeft',
  'ElbowLeft',
  'WristLeft',
  'HandLeft',
  'ShoulderRight',
  'ElbowRight',
  'WristRight',
  'HandRight',
  'HipLeft',
  'KneeLeft',
  'AnkleLeft',
  'FootLeft',
  'HipRight',
  'KneeRight',
  'AnkleRight',
  'FootRight',
  'SpineShoulder',
  'HandTipLeft',
  'ThumbLeft',
  'HandTipRight',
  'ThumbRight',
] as const;

export type JointName = (typeof JOINT_NAMES)[number];
export const JOINT_COUNT = 25;
export const FEATURE_SIZE = JOINT_COUNT * 3;

/** Joint index by name, e.g. J.HandRight === 11. */
export const J = Object.fromEntries(JOINT_NAMES.map((n, i) => [n, i])) as { readonly [K in JointName]: number };

/** Parent of each joint (-1 for the root, SpineBase). The 24 bones are (PARENT[j], j). */
export const PARENT: readonly number[] = [
  -1,
  J.SpineBase,
  J.SpineShoulder,
  J.Neck,
  J.SpineShoulder,
  J.ShoulderLeft,
  J.ElbowLeft,
  J.WristLeft,
  J.SpineShoulder,
  J.ShoulderRight,
  J.ElbowRight,
  J.WristRight,
  J.SpineBase,
  J.HipLeft,
  J.KneeLeft,
  J.AnkleLeft,
  J.SpineBase,
  J.HipRight,
  J.KneeRight,
  J.AnkleRight,
  J.SpineMid,
  J.HandLeft,
  J.WristLeft,
  J.HandRight,
  J.WristRight,
];

/** Joints ordered so that every parent comes before its children (for FK and encoding). */
export const TOPOLOGICAL_ORDER: readonly number[] = (() => {
  const order: number[] = [];
  const visit = (j: number): void => {
    order.push(j);
    PARENT.forEach((p, c) => {
      if (p === j) visit(c);
    });
  };
  visit(J.SpineBase);
  return order;
})();

export const CHILDREN: readonly (readonly number[])[] = JOINT_NAMES.map((_, j) =>
  PARENT.flatMap((p, c) => (p === j ? [c] : [])),
);

/** The six body parts that are flagged and replaced as units. */
export const PART_NAMES = ['head', 'torso', 'left_arm', 'right_arm', 'left_leg', 'right_leg'] as const;
export type PartName = (typeof PART_NAMES)[number];
export const PART_COUNT = 6;

export const PART_JOINTS: { readonly [K in PartName]: readonly number[] } = {
  head: [J.Neck, J.Head],
  torso: [J.SpineBase, J.SpineMid, J.SpineShoulder],
  left_arm: [J.ShoulderLeft, J.ElbowLeft, J.WristLeft, J.HandLeft, J.HandTipLeft, J.ThumbLeft],
  right_arm: [J.ShoulderRight, J.ElbowRight, J.WristRight, J.HandRight, J.HandTipRight, J.ThumbRight],
  left_leg: [J.HipLeft, J.KneeLeft, J.AnkleLeft, J.FootLeft],
  right_leg: [J.HipRight, J.KneeRight, J.AnkleRight, J.FootRight],
};

/** Part index of each joint. */
export const JOINT_PART: readonly number[] = JOINT_NAMES.map((_, j) =>
  PART_NAMES.findIndex((p) => PART_JOINTS[p].includes(j)),
);

/** Left/right counterpart of each joint (itself on the midline), for mirroring motion. */
export const MIRROR: readonly number[] = JOINT_NAMES.map((n, j) => {
  const m = n.includes('Left') ? n.replace('Left', 'Right') : n.replace('Right', 'Left');
  const i = JOINT_NAMES.indexOf(m as JointName);
  return i >= 0 ? i : j;
});
