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


def build_library(split, mean, std, k=27, seed=27, min_len=30, max_len=90, smooth=9, sigma=1.5,
                  idle_scenarios=(), sample_stride=2):
    """Returns a list of dicts: name, scenario, recording, start, length, idle, frames (length x 75)."""
    recs = [(r, s) for r, s in split.recording_slices(appropriate=True) if r['source'] == 'synth']
    if not recs:  # no generator data (only real recordings): use what there is
        recs = list(split.recording_slices(appropriate=True))
    z = (split.features - mean) / std
    sample = np.concatenate([np.arange(s.start, s.stop, sample_stride) for _, s in recs])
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
            continue  # an empty cluster after smoothing: fewer than k segments, said in the card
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
        frames = gaussian_smooth(split.features[a:b].astype(np.float64), sigma).astype(np.float32)
        scen = r['scenario']
        n = counters.get(scen, 0)
        counters[scen] = n + 1
        motion = float(np.abs(np.diff((frames - mean) / std, axis=0)).mean()) if b - a > 1 else 0.0
        segments.append({
            'name': f'{scen}-{chr(ord("a") + n)}' if n < 26 else f'{scen}-{n}',
            'scenario': scen, 'recording': r['name'], 'start': int(a - r['start']), 'length': int(b - a),
            'cluster': int(c), 'idle': scen in idle_scenarios, 'motion': motion, 'frames': frames,
        })
    return segments
