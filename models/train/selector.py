"""Training of the segment selector. Target for a history ending at frame t: the library segment that holds
the frame nearest (channel-scaled L1, as eq. 2) to the frame that follows, t+1 (in the smoothed-over
`lookahead` frames sense: the mean of frames t+1..t+lookahead, which keeps noise from deciding)."""
import math
import time

import numpy as np
import torch

from data import window_ends
from nets import Selector


def nearest_segment(targets, library, scale, chunk=2048):
    """targets (N, 75) -> index of the segment holding the nearest frame (L1 / scale)."""
    lib = torch.from_numpy(np.concatenate([s['frames'] for s in library]) / scale)
    owner = torch.from_numpy(np.concatenate([np.full(s['length'], i) for i, s in enumerate(library)]))
    out = []
    for i in range(0, len(targets), chunk):
        d = torch.cdist(torch.from_numpy(targets[i:i + chunk] / scale), lib, p=1)
        out.append(owner[d.argmin(1)])
    return torch.cat(out).numpy()


def selector_examples(split, library, scale, window, lookahead, stride):
    ends = window_ends(split, window + lookahead, True, stride=stride) - lookahead
    nxt = np.stack([split.features[ends + i] for i in range(1, lookahead + 1)]).mean(0)
    return ends, nearest_segment(nxt.astype(np.float32), library, scale)


def train_selector(train, val, library, mean, std, cfg, log):
    torch.manual_seed(cfg['seed'])
    rng = np.random.default_rng(cfg['seed'])
    W = cfg['window']
    ends, target = selector_examples(train, library, std, W, cfg['lookahead'], cfg['stride'])
    vends, vtarget = selector_examples(val, library, std, W, cfg['lookahead'], cfg['stride'])
    K = len(library)
    model = Selector(mean, std, K, window=W, hidden=cfg['hidden'])
    feats = torch.from_numpy(train.features)
    vfeats = torch.from_numpy(val.features)
    offs = torch.arange(-W + 1, 1)
    opt = torch.optim.Adam(model.parameters(), lr=cfg['lr'])
    steps = cfg['steps']
    sched = torch.optim.lr_scheduler.LambdaLR(opt, lambda s: 0.5 * (1 + math.cos(math.pi * min(s, steps) / steps)))
    yt = torch.from_numpy(target)
    t0 = time.time()
    best = (-1.0, None)
    history = []
    for step in range(1, steps + 1):
        model.train()
        i = torch.from_numpy(rng.integers(0, len(ends), cfg['batch']))
        x = feats[torch.from_numpy(ends)[i][:, None] + offs[None, :]]
        x = x + torch.randn_like(x) * cfg['noise'] * model.std
        loss = torch.nn.functional.cross_entropy(model.logits(x), yt[i])
        opt.zero_grad()
        loss.backward()
        opt.step()
        sched.step()
        if step % cfg['eval_every'] == 0 or step == steps:
            acc = accuracy(model, vfeats, vends, vtarget, offs)
            history.append({'step': step, 'train_loss': loss.item(), 'val_accuracy': acc})
            log(f'  selector step {step}/{steps} loss {loss.item():.3f} val top-1 {acc:.3f} ({time.time() - t0:.0f}s)')
            if acc > best[0]:
                best = (acc, {k: v.clone() for k, v in model.state_dict().items()})
    model.load_state_dict(best[1])
    counts = np.bincount(target, minlength=K)
    return model, {'steps': steps, 'val_top1': best[0], 'history': history, 'examples': int(len(ends)),
                   'val_examples': int(len(vends)), 'chance_top1': float(counts.max() / counts.sum()),
                   'seconds': time.time() - t0}


@torch.no_grad()
def accuracy(model, feats, ends, target, offs, chunk=4096):
    model.eval()
    hit = 0
    for i in range(0, len(ends), chunk):
        e = torch.from_numpy(ends[i:i + chunk])
        p = model(feats[e[:, None] + offs[None, :]])
        hit += int((p.argmax(1).numpy() == target[i:i + chunk]).sum())
    return hit / max(1, len(ends))
