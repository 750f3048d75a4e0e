"""Segment library: appropriate training motion split into K segments by pose similarity.

How: k-means (k-means++ seeding, fixed seed) on the per-channel-normalised poses of the appropriate
synthetic training frames; each frame's cluster label is smoothed over time with a majority filter
(`smooth` frames) so sensor noise does not chop runs; per cluster the longest contiguous run inside one
recording becomes that cluster's segment, centred and clipped to at most `max_len` frames and grown to at
least `min_len` frames inside its recording. The stored frames are lightly smoothed over time (Gaussian,
sigma `sigma` frames) because they are played back on the avatar. Names: "<scenario>-<a, b, c...>"."""
import numpy as np


def kmeans(x, k, seed, iters=40):
    rng = np.random.default_rng(seed)
    n = x.shape[0]
    centres = [x[rng.integers(n)]]
    d2 = ((x - centres[0]) ** 2).sum(1)
    for _ in range(1, k):
        c = x[rng.choice(n, p=d2 / d2.sum())]
        centres.append(c)
        d2 = np.minimum(d2, ((x - c) ** 2).sum(1))
    c = np.stack(centres)
    for _ in range(iters):
        lab = assign(x, c)
        new = np.stack([x[lab == i].mean(0) if np.any(lab == i) else c[i] for i in range(k)])
        if np.allclose(new, c, atol=1e-6):
            break
        c = new
    return c, assign(x, c)


def assign(x, c, chunk=8192):
    out = np.empty(x.shape[0], dtype=np.int64)
    cc = (c ** 2).sum(1)
    for i in range(0, x.shape[0], chunk):
        xs = x[i:i + chunk]
        d = cc[None, :] - 2 * xs @ c.T
        out[i:i + chunk] = d.argmin(1)
    return out


def majority_filter(lab, width, k):
    if width <= 1:
        return lab
    onehot = np.eye(k, dtype=np.float32)[lab]
    kernel = np.ones(width, dtype=np.float32)
    counts = np.stack([np.convolve(onehot[:, i], kernel, mode='same') for i in range(k)], axis=1)
    return counts.argmax(1)


def gaussian_smooth(x, sigma):
    if sigma <= 0:
        return x
    r = int(3 * sigma)
    w = np.exp(-0.5 * (np.arange(-r, r + 1) / sigma) ** 2)
    w /= w.sum()
    xp = np.concatenate([np.repeat(x[:1], r, 0), x, np.repeat(x[-1:], r, 0)])
    return np.stack([np.convolve(xp[:, c], w, mode='valid') for c in range(x.shape[1])], axis=1)


def build_library(split, mean, std, kinds, k=27, seed=27, min_len=30, max_len=90, smooth=9, sigma=1.0,
                  per_kind=4000, exclude=('gesture',)):
    """Returns a list of dicts: name, scenario, recording, start, length, idle, frames (length x 75).

    Sources: the appropriate synthetic training recordings made in the floor-aligned 'room' view (so a
    segment's root tilt is the performer's, not a camera's), noise-free (`clean`) features. The k-means
    sample takes at most `per_kind` frames of each behaviour (idle counting as one), so the clusters are not
    all variants of standing idle. A segment is named after the behaviour most of its frames belong to
    ("idle" when none) and is idle when no behaviour moves the body in it. Scenarios in `exclude` are left
    out: the free gestures are random arm poses, variety for the autoencoder, not motion to show a customer
    (played in a loop they look like fidgeting)."""
    recs = [(r, s) for r, s in split.recording_slices(appropriate=True)
            if r['source'] == 'synth' and r.get('view') == 'room' and r['scenario'] not in exclude]
    if not recs:  # no room-view generator data (e.g. only real recordings): use what there is
        recs = list(split.recording_slices(appropriate=True))
    rng = np.random.default_rng(seed)
    x = split.clean
    z = (x - mean) / std
    rows = np.concatenate([np.arange(s.start, s.stop) for _, s in recs])
    act = split.activity[rows].astype(np.int64)
    sample = np.concatenate([rng.permutation(rows[act == a])[:per_kind] for a in np.unique(act)])
    centres, _ = kmeans(z[sample], k, seed)
    best = [None] * k  # (length, recording, start, stop) of the longest run per cluster
    for r, s in recs:
        lab = majority_filter(assign(z[s], centres), smooth, k)
        start = 0
        for t in range(1, len(lab) + 1):
            if t == len(lab) or lab[t] != lab[start]:
                c = lab[start]
                if best[c] is None or t - start > best[c][0]:
                    best[c] = (t - start, r, s.start + start, s.start + t)
                start = t
    segments = []
    counters = {}
    for c in range(k):
        if best[c] is None:
            continue  # a cluster that never wins a run after smoothing: fewer than k segments, said in the card
        _, r, a, b = best[c]
        lo, hi = r['start'], r['start'] + r['frames']
        if b - a > max_len:
            mid = (a + b) // 2
            a, b = mid - max_len // 2, mid - max_len // 2 + max_len
        while b - a < min_len and (a > lo or b < hi):
            if a > lo:
                a -= 1
            if b - a < min_len and b < hi:
                b += 1
        frames = gaussian_smooth(x[a:b].astype(np.float64), sigma).astype(np.float32)
        seg_act = split.activity[a:b].astype(np.int64)
        moving = seg_act[seg_act >= 0]
        kind = kinds[int(np.bincount(moving).argmax())] if len(moving) * 2 > len(seg_act) else 'idle'
        n = counters.get(kind, 0)
        counters[kind] = n + 1
        motion = float(np.abs(np.diff((frames - mean) / std, axis=0)).mean()) if b - a > 1 else 0.0
        segments.append({
            'name': f'{kind}-{chr(ord("a") + n)}' if n < 26 else f'{kind}-{n}',
            'scenario': r['scenario'], 'recording': r['name'], 'start': int(a - r['start']), 'length': int(b - a),
            'cluster': int(c), 'idle': bool(len(moving) == 0), 'motion': motion, 'frames': frames,
        })
    return segments
