"""Training and calibration of the reliability autoencoder."""
import math
import time

import numpy as np
import torch

from data import gather_windows, padded_windows, window_ends
from nets import ReliabilityAE


def feature_stats(split, std_floor):
    """Per-channel mean and std over the tracked, appropriate training frames; std is floored so that a
    channel that hardly moves in training (hand tips, thumbs) cannot turn sensor jitter into huge errors."""
    keep = (~split.bad) & (split.tracked > 0.5)
    x = split.features[keep].astype(np.float64)
    return x.mean(0).astype(np.float32), np.maximum(x.std(0), std_floor).astype(np.float32)


def appropriate_windows(split, window, real_weight):
    """Window end indices for training, the real recordings repeated `real_weight` times so their few
    frames still count beside the generator's many."""
    synth = window_ends(split, window, True, source='synth')
    real = window_ends(split, window, True, source='labanotation')
    return np.concatenate([synth] + [real] * real_weight)


def train_autoencoder(train, val, mean, std, cfg, log):
    torch.manual_seed(cfg['seed'])
    rng = np.random.default_rng(cfg['seed'])
    model = ReliabilityAE(mean, std, window=cfg['window'], score_frames=cfg['score_frames'])
    ends = appropriate_windows(train, cfg['window'], cfg['real_weight'])
    val_ends = window_ends(val, cfg['window'], True)
    val_ends = val_ends[rng.permutation(len(val_ends))[:cfg['val_windows']]]
    xv = torch.from_numpy(gather_windows(val.features, val_ends, cfg['window']))
    feats = torch.from_numpy(train.features)
    opt = torch.optim.Adam(model.parameters(), lr=cfg['lr'])
    steps = cfg['steps']
    sched = torch.optim.lr_scheduler.LambdaLR(opt, lambda s: 0.5 * (1 + math.cos(math.pi * min(s, steps) / steps)))
    offs = torch.arange(-cfg['window'] + 1, 1)
    best = (float('inf'), None)
    t0 = time.time()
    history = []
    for step in range(1, steps + 1):
        model.train()
        b = torch.from_numpy(ends[rng.integers(0, len(ends), cfg['batch'])])
        x = feats[b[:, None] + offs[None, :]]
        if cfg['noise'] > 0:  # sensor-like jitter on the input only: a denoising autoencoder
            xin = x + torch.randn_like(x) * cfg['noise'] * model.std
        else:
            xin = x
        z = model.normalise(x)
        r = model.reconstruct(model.normalise(xin))
        loss = ((r - z) ** 2).mean()
        opt.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        opt.step()
        sched.step()
        if step % cfg['eval_every'] == 0 or step == steps:
            vl = validation_loss(model, xv)
            history.append({'step': step, 'train_loss': loss.item(), 'val_loss': vl})
            log(f'  ae step {step}/{steps} train {loss.item():.4f} val {vl:.4f} ({time.time() - t0:.0f}s)')
            if vl < best[0]:
                best = (vl, {k: v.clone() for k, v in model.state_dict().items()})
    model.load_state_dict(best[1])
    return model, {'steps': steps, 'best_val_loss': best[0], 'history': history,
                   'train_windows': int(len(ends)), 'seconds': time.time() - t0}


@torch.no_grad()
def validation_loss(model, xv, chunk=2048):
    model.eval()
    tot = 0.0
    for i in range(0, len(xv), chunk):
        z = model.normalise(xv[i:i + chunk])
        tot += float(((model.reconstruct(z) - z) ** 2).mean()) * len(z)
    return tot / max(1, len(xv))


@torch.no_grad()
def raw_scores(model, windows, chunk=4096):
    """Per-joint scores (before joint_scale is set, i.e. with the current scale) for windows (B, T, 75)."""
    model.eval()
    out = []
    for i in range(0, len(windows), chunk):
        s, _ = model(torch.from_numpy(np.ascontiguousarray(windows[i:i + chunk])))
        out.append(s.numpy())
    return np.concatenate(out) if out else np.zeros((0, 25), np.float32)


def recording_scores(model, split, rec):
    """Scores for every frame of one recording, windows padded at the start as at run time."""
    w = padded_windows(split.features, rec['start'], rec['start'] + rec['frames'], model.window)
    return raw_scores(model, w)


def set_joint_scale(model, train, cfg, rng):
    ends = appropriate_windows(train, cfg['window'], 1)
    ends = ends[rng.permutation(len(ends))[:cfg['scale_windows']]]
    model.joint_scale.fill_(1.0)
    s = raw_scores(model, gather_windows(train.features, ends, cfg['window']))
    model.joint_scale.copy_(torch.from_numpy(np.maximum(s.mean(0), 1e-6)).reshape(1, 25))


def calibrate(model, val, target_rate, log):
    """Per-joint thresholds at one common percentile q of the held-out appropriate frames' scores, q chosen
    (bisection) so that at most `target_rate` of those frames have any joint over its threshold, in the
    synthetic and in the real calibration recordings alike."""
    groups = {}
    for r, _ in val.recording_slices(appropriate=True):
        groups.setdefault(r['source'], []).append(recording_scores(model, val, r))
    groups = {k: np.concatenate(v) for k, v in groups.items()}
    pooled = np.concatenate(list(groups.values()))

    def rates(q):
        thr = np.percentile(pooled, q, axis=0)
        return thr, {k: float((s > thr).any(1).mean()) for k, s in groups.items()}

    lo, hi = 90.0, 100.0
    for _ in range(30):
        mid = (lo + hi) / 2
        _, r = rates(mid)
        if max(r.values()) > target_rate:
            lo = mid
        else:
            hi = mid
    thr, r = rates(hi)
    log(f'  thresholds at percentile {hi:.3f}: flag rate {r}')
    return thr.astype(np.float32), {'percentile': hi, 'target_rate': target_rate, 'rates': r,
                                    'frames': {k: int(len(s)) for k, s in groups.items()}}
