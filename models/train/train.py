"""Trains both models from the exported data and writes the ONNX files, the segment library, the parity
references and the training half of model-card.json (src/training/evaluate.ts adds the evaluation).

    python models/train/train.py --data models/build/data --out models [--quick]
"""
import argparse
import json
import os
import platform
import sys
import time

import numpy as np
import onnx
import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from data import Split, load_manifest, padded_windows  # noqa: E402
from export import export_reliability, export_selector, write_library, write_parity  # noqa: E402
from library import build_library  # noqa: E402
from reliability import calibrate, feature_stats, recording_scores, set_joint_scale, train_autoencoder  # noqa: E402
from selector import train_selector  # noqa: E402

FULL = {
    'seed': 20240601, 'std_floor': 0.05,
    'ae': {'window': 30, 'score_frames': 10, 'batch': 256, 'lr': 2e-3, 'steps': 6000, 'eval_every': 500,
           'real_weight': 10, 'noise': 0.0, 'val_windows': 6000, 'scale_windows': 20000},
    'target_rate': 0.01,
    'library': {'k': 27, 'min_len': 30, 'max_len': 90, 'smooth': 9, 'sigma': 1.5},
    'selector': {'window': 10, 'lookahead': 3, 'stride': 2, 'hidden': 64, 'batch': 256, 'lr': 2e-3,
                 'steps': 3000, 'eval_every': 500, 'noise': 0.05},
}
QUICK = {
    **FULL,
    'ae': {**FULL['ae'], 'steps': 60, 'eval_every': 30, 'val_windows': 500, 'scale_windows': 2000},
    'library': {**FULL['library'], 'k': 6},
    'selector': {**FULL['selector'], 'steps': 40, 'eval_every': 20},
}


def auc(scores, labels):
    """Area under the ROC (Mann-Whitney, ties counted half)."""
    pos, neg = scores[labels], scores[~labels]
    if len(pos) == 0 or len(neg) == 0:
        return None
    order = np.argsort(np.concatenate([pos, neg]), kind='mergesort')
    ranks = np.empty(len(order))
    allv = np.concatenate([pos, neg])[order]
    i = 0
    while i < len(allv):
        j = i
        while j + 1 < len(allv) and allv[j + 1] == allv[i]:
            j += 1
        ranks[order[i:j + 1]] = (i + j) / 2 + 1
        i = j + 1
    return float((ranks[:len(pos)].sum() - len(pos) * (len(pos) + 1) / 2) / (len(pos) * len(neg)))


def validation_report(model, val, thr, log):
    """Development check on the VALIDATION split (never the test split): per scenario, frame level."""
    out = {}
    for r, s in val.recording_slices():
        sc = recording_scores(model, val, r) / thr
        frame = sc.max(1)
        bad = val.bad[s]
        row = out.setdefault(r['scenario'], {'score': [], 'bad': []})
        row['score'].append(frame)
        row['bad'].append(bad)
    report = {}
    for scen, row in sorted(out.items()):
        score, bad = np.concatenate(row['score']), np.concatenate(row['bad'])
        flag = score > 1
        tp, fp = int((flag & bad).sum()), int((flag & ~bad).sum())
        fn, tn = int((~flag & bad).sum()), int((~flag & ~bad).sum())
        report[scen] = {'tp': tp, 'fp': fp, 'tn': tn, 'fn': fn, 'auc': auc(score, bad),
                        'recall': tp / max(1, tp + fn), 'precision': tp / max(1, tp + fp),
                        'accuracy': (tp + tn) / max(1, tp + tn + fp + fn)}
        m = report[scen]
        log(f'  val {scen:28s} rec {m["recall"]:.2f} prec {m["precision"]:.2f} acc {m["accuracy"]:.2f} '
            f'auc {m["auc"] if m["auc"] is None else round(m["auc"], 3)} flagged {(tp + fp) / max(1, len(score)):.3f}')
    return report


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--data', required=True)
    ap.add_argument('--out', required=True)
    ap.add_argument('--quick', action='store_true')
    ap.add_argument('--threads', type=int, default=2)
    args = ap.parse_args()
    cfg = QUICK if args.quick else FULL
    torch.set_num_threads(args.threads)
    torch.manual_seed(cfg['seed'])
    np.random.seed(cfg['seed'] % 2**32)
    rng = np.random.default_rng(cfg['seed'])
    log = lambda s: print(s, flush=True)  # noqa: E731
    t0 = time.time()
    os.makedirs(args.out, exist_ok=True)

    manifest = load_manifest(args.data)
    train, val = Split(args.data, manifest, 'train'), Split(args.data, manifest, 'validation')
    log(f'data: train {len(train.features)} frames, validation {len(val.features)} frames')
    mean, std = feature_stats(train, cfg['std_floor'])

    log('reliability autoencoder')
    ae, ae_info = train_autoencoder(train, val, mean, std, {**cfg['ae'], 'seed': cfg['seed']}, log)
    set_joint_scale(ae, train, cfg['ae'], rng)
    thresholds, calib = calibrate(ae, val, cfg['target_rate'], log)
    val_report = validation_report(ae, val, thresholds, log)

    log('segment library')
    segments = build_library(train, mean, std, seed=cfg['seed'] % 100000, idle_scenarios=set(manifest.get('idleScenarios', [])),
                             **cfg['library'])
    log(f'  {len(segments)} segments: ' + ', '.join(f'{s["name"]}({s["length"]})' for s in segments))

    log('selector')
    sel, sel_info = train_selector(train, val, segments, mean, std, {**cfg['selector'], 'seed': cfg['seed']}, log)

    log('export')
    rel_io = export_reliability(ae, os.path.join(args.out, 'reliability.onnx'))
    sel_io = export_selector(sel, os.path.join(args.out, 'selector.onnx'))
    lib = write_library(segments, os.path.join(args.out, 'library.bin'))
    # parity references: real validation windows (not zeros), so the LSTM states are exercised
    real = next((r for r, _ in val.recording_slices(source='labanotation')), val.recordings[0])
    w = padded_windows(val.features, real['start'], real['start'] + real['frames'], ae.window)
    write_parity(ae, sel, np.ascontiguousarray(w[[40, 120]]), np.ascontiguousarray(w[[40, 120], -sel.window:]),
                 os.path.join(args.out, 'parity'))

    card = {
        'name': 'decorum-models',
        'format': 1,
        'quick': bool(args.quick),
        'versions': {'python': platform.python_version(), 'torch': torch.__version__.split('+')[0],
                     'onnx': onnx.__version__, 'numpy': np.__version__, 'opset': rel_io['opset']},
        'jointNames': manifest['jointNames'],
        'partNames': manifest['partNames'],
        'featureSize': 75,
        'features': {
            'source': 'encodePose (src/core/features/pose-features.ts): 25 joints x 3 rotation-vector values, radians',
            'untrackedFrames': 'repeat the last tracked pose; before any, the first tracked pose',
            'normalisation': 'z = (x - mean) / std per channel, inside both ONNX graphs; std floored',
            'mean': [float(v) for v in mean], 'std': [float(v) for v in std], 'stdFloor': cfg['std_floor'],
        },
        'reliability': {
            **rel_io,
            'architecture': 'LSTM(75->64) -> LSTM(64->32), last state = code -> repeated 30x -> LSTM(32->64) -> Linear(64->75)',
            'window': ae.window,
            'scoreFrames': ae.score_frames,
            'windowPadding': 'before a full window exists, the first frame is repeated in front',
            'score': ('z=(x-mean)/std; e=(decoder(z)-z)^2; raw_j = mean of e over the last scoreFrames frames '
                      'and joint j\'s 3 channels; score_j = raw_j / jointScale_j (ONNX output "scores")'),
            'jointScale': [float(v) for v in ae.joint_scale.reshape(-1)],
            'training': {**{k: v for k, v in cfg['ae'].items()}, **{k: v for k, v in ae_info.items() if k != 'history'},
                         'loss': 'MSE over the whole window, normalised units', 'optimiser': 'Adam, cosine decay',
                         'history': ae_info['history']},
        },
        'thresholds': {
            'joint': [float(v) for v in thresholds],
            'rule': 'joint j is unsuitable when score_j > joint[j]',
            'calibration': {**calib, 'how': ('one common percentile q of the per-joint scores on held-out appropriate '
                                             'validation frames, q the lowest with at most targetRate of frames '
                                             'having any joint over, in synthetic and real recordings alike')},
        },
        'library': {
            **lib,
            'K': len(segments),
            'requestedK': cfg['library']['k'],
            'channelScale': [float(v) for v in std],
            'method': ('k-means (k-means++, fixed seed) on normalised poses of appropriate synthetic training frames; '
                       f'cluster labels majority-filtered over {cfg["library"]["smooth"]} frames; the longest '
                       f'contiguous run per cluster, clipped to {cfg["library"]["min_len"]}..{cfg["library"]["max_len"]} '
                       f'frames; frames Gaussian-smoothed (sigma {cfg["library"]["sigma"]})'),
        },
        'selector': {
            **sel_io,
            'architecture': f'LSTM(75->{cfg["selector"]["hidden"]}) on the last {sel.window} output poses -> Linear -> softmax',
            'window': sel.window,
            'target': (f'the segment holding the frame nearest (L1 / channelScale) to the mean of the next '
                       f'{cfg["selector"]["lookahead"]} frames'),
            'training': {**cfg['selector'], **{k: v for k, v in sel_info.items() if k != 'history'},
                         'history': sel_info['history']},
        },
        'data': {
            'manifestVersion': manifest['version'],
            'generator': manifest.get('generator'),
            'splits': {name: {
                'frames': m['frames'],
                'sha256': {k: m[k]['sha256'] for k in ('features', 'parts', 'tracked')},
                'recordings': [{k: r[k] for k in ('name', 'source', 'scenario', 'seed', 'bodySeed', 'seconds', 'frames',
                                                  'inappropriateFrames') if k in r} for r in m['recordings']],
            } for name, m in manifest['splits'].items()},
        },
        'validation': val_report,
        'seed': cfg['seed'],
        'trainingSeconds': round(time.time() - t0, 1),
    }
    with open(os.path.join(args.out, 'model-card.json'), 'w', encoding='utf-8') as f:
        json.dump(card, f, indent=1, allow_nan=False)
        f.write('\n')
    log(f'done in {time.time() - t0:.0f}s -> {args.out}')


if __name__ == '__main__':
    main()
