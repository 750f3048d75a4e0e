import { J, JOINT_COUNT } from '../core/index.js';

/**
 * The child that continues each joint's chain (SpineBase -> SpineMid, Wrist -> Hand, ...), -1 for the
 * leaves. Writers that give a joint one rotation (BVH, Azure orientations) use the bone towards this
 * child; the other children of a branching joint (hips, shoulders, thumbs) hang off it.
 */
export const PRIMARY_CHILD: readonly number[] = (() => {
  const c = new Array<number>(JOINT_COUNT).fill(-1);
  c[J.SpineBase] = J.SpineMid;
  c[J.SpineMid] = J.SpineShoulder;
  c[J.SpineShoulder] = J.Neck;
  c[J.Neck] = J.Head;
  for (const s of ['Left', 'Right'] as const) {
    c[J[`Shoulder${s}`]] = J[`Elbow${s}`];
    c[J[`Elbow${s}`]] = J[`Wrist${s}`];
    c[J[`Wrist${s}`]] = J[`Hand${s}`];
    c[J[`Hand${s}`]] = J[`HandTip${s}`];
    c[J[`Hip${s}`]] = J[`Knee${s}`];
    c[J[`Knee${s}`]] = J[`Ankle${s}`];
    c[J[`Ankle${s}`]] = J[`Foot${s}`];
  }
  return c;
})();
