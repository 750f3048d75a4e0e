"""ONNX export (opset 17, the TorchScript exporter), the compact library file and the parity references."""
import hashlib
import json
import os

import numpy as np
import onnx
import torch

from nets import ReliabilityGraph

OPSET = 17


def sha256_file(path):
    with open(path, 'rb') as f:
        return hashlib.sha256(f.read()).hexdigest()


def export_reliability(model, path):
    """reliability.onnx: inputs `windows` (pose features) and, when the model has them, `proximity` (face
    proximity channels, src/core/features/face-proximity.ts); outputs per-joint scores and the
    reconstructed pose features."""
    model.eval()
    x = torch.zeros(1, model.window, 75)  # batch 1 at export: the batch axis is dynamic
    outputs = [{'name': 'scores', 'dtype': 'float32', 'shape': ['batch', 25]},
               {'name': 'reconstruction', 'dtype': 'float32', 'shape': ['batch', model.window, 75]}]
    axes = {'windows': {0: 'batch'}, 'scores': {0: 'batch'}, 'reconstruction': {0: 'batch'}}
    if model.extra:
        graph, args, names = ReliabilityGraph(model), (x, torch.zeros(1, model.window, model.extra)), ['windows', 'proximity']
        axes['proximity'] = {0: 'batch'}
    else:
        graph, args, names = model, (x,), ['windows']
    torch.onnx.export(graph, args, path, input_names=names, output_names=['scores', 'reconstruction'],
                      dynamic_axes=axes, opset_version=OPSET, dynamo=False)
    onnx.checker.check_model(onnx.load(path))
    inputs = [{'name': 'windows', 'dtype': 'float32', 'shape': ['batch', model.window, 75]}]
    if model.extra:
        inputs.append({'name': 'proximity', 'dtype': 'float32', 'shape': ['batch', model.window, model.extra]})
    return {
        'file': os.path.basename(path), 'sha256': sha256_file(path), 'bytes': os.path.getsize(path), 'opset': OPSET,
        'inputs': inputs, 'outputs': outputs,
    }


def export_selector(model, path):
    model.eval()
    x = torch.zeros(1, model.window, 75)  # batch 1 at export: the batch axis is dynamic
    torch.onnx.export(model, (x,), path, input_names=['poses'], output_names=['probabilities'],
                      dynamic_axes={'poses': {0: 'batch'}, 'probabilities': {0: 'batch'}},
                      opset_version=OPSET, dynamo=False)
    onnx.checker.check_model(onnx.load(path))
    k = model.head.out_features
    return {
        'file': os.path.basename(path), 'sha256': sha256_file(path), 'bytes': os.path.getsize(path), 'opset': OPSET,
        'inputs': [{'name': 'poses', 'dtype': 'float32', 'shape': ['batch', model.window, 75]}],
        'outputs': [{'name': 'probabilities', 'dtype': 'float32', 'shape': ['batch', k]}],
    }


def write_library(segments, path):
    frames = np.concatenate([s['frames'] for s in segments]).astype('<f4')
    frames.tofile(path)
    rows, offset = [], 0
    for s in segments:
        rows.append({'name': s['name'], 'offset': offset, 'length': s['length'], 'idle': bool(s['idle']),
                     'scenario': s['scenario'], 'recording': s['recording'], 'start': s['start'],
                     'cluster': s['cluster'], 'motion': round(s['motion'], 5)})
        offset += s['length']
    return {'file': os.path.basename(path), 'sha256': sha256_file(path), 'dtype': 'float32', 'byteOrder': 'little',
            'frames': int(offset), 'shape': [int(offset), 75], 'segments': rows}


def _flat(a):
    return [float(v) for v in np.asarray(a, dtype=np.float32).reshape(-1)]


@torch.no_grad()
def write_parity(ae, selector, windows, poses, out_dir):
    """Small reference inputs and the PyTorch outputs for the onnxruntime-web parity test. `windows` are
    reliability inputs (pose features, then the proximity channels)."""
    os.makedirs(out_dir, exist_ok=True)
    s, r = ae(torch.from_numpy(windows))
    ref = {'input': 'windows', 'shape': [windows.shape[0], windows.shape[1], 75], 'windows': _flat(windows[..., :75]),
           'scores': _flat(s), 'reconstructionLastFrame': _flat(r[:, -1, :])}
    if ae.extra:
        ref['proximity'] = _flat(windows[..., 75:])
        ref['proximityShape'] = [windows.shape[0], windows.shape[1], ae.extra]
    with open(os.path.join(out_dir, 'reliability.json'), 'w', encoding='utf-8') as f:
        json.dump(ref, f)
    p = selector(torch.from_numpy(poses))
    with open(os.path.join(out_dir, 'selector.json'), 'w', encoding='utf-8') as f:
        json.dump({'input': 'poses', 'shape': list(poses.shape), 'poses': _flat(poses), 'probabilities': _flat(p)}, f)
