"""Reads the training data written by src/training/node/export-dataset.ts (flat little-endian float32 files and
manifest.json). No skeleton maths here: the 75 pose features come ready from TypeScript."""
import hashlib
import json
import os

import numpy as np


def load_manifest(data_dir):
    with open(os.path.join(data_dir, 'manifest.json'), encoding='utf-8') as f:
        return json.load(f)


def _read(data_dir, entry):
    path = os.path.join(data_dir, entry['file'])
    with open(path, 'rb') as f:
        raw = f.read()
    digest = hashlib.sha256(raw).hexdigest()
    if digest != entry['sha256']:
        raise ValueError(f'{path}: sha256 {digest} does not match the manifest ({entry["sha256"]})')
    return np.frombuffer(raw, dtype='<f4').reshape(entry['shape']).astype(np.float32)


def contact_facts(manifest, channels):
    """The manifest's contact facts, the scored joints as indices: {'scoredWith', 'kinds', 'description'}."""
    c = manifest['contact']
    names = manifest['jointNames']
    if not (c['channels'] == channels == len(c['scoredWith']) == len(c['kinds'])):
        raise ValueError(f'manifest contact: {c["channels"]} channels, {len(c["scoredWith"])} joints, '
                         f'{len(c["kinds"])} kinds, {channels} columns in the proximity file')
    return {'scoredWith': [names.index(j) for j in c['scoredWith']], 'kinds': list(c['kinds']),
            'description': c['description']}


class Split:
    """One split: features (N, 75), parts (N, 6) label mask, tracked (N,), recordings (manifest rows)."""

    def __init__(self, data_dir, manifest, name):
        m = manifest['splits'][name]
        self.name = name
        self.features = _read(data_dir, m['features'])
        self.parts = _read(data_dir, m['parts'])
        self.tracked = _read(data_dir, m['tracked'])
        self.clean = _read(data_dir, m['clean'])
        self.activity = _read(data_dir, m['activity'])
        # The reliability model's input: the 75 pose features and the contact channels beside them, with
        # what each channel is (src/core/features/contact-channels.ts, through the manifest).
        self.proximity = _read(data_dir, m['proximity'])
        self.contact = contact_facts(manifest, self.proximity.shape[1])
        self.ae_features = np.ascontiguousarray(np.concatenate([self.features, self.proximity], axis=1))
        self.recordings = m['recordings']
        self.bad = self.parts.max(axis=1) > 0.5  # a frame is inappropriate when any part is

    def recording_slices(self, source=None, appropriate=None):
        for r in self.recordings:
            if source is not None and r['source'] != source:
                continue
            if appropriate is not None and r['appropriate'] != appropriate:
                continue
            yield r, slice(r['start'], r['start'] + r['frames'])


def window_ends(split, window, appropriate_only, source=None, stride=1):
    """Indices t (global rows) such that rows t-window+1..t lie in one recording; with appropriate_only,
    every frame of the window is labelled appropriate. Windows end at t (the frame being scored)."""
    ends = []
    for r, s in split.recording_slices(source=source):
        if r['frames'] < window:
            continue
        t = np.arange(s.start + window - 1, s.stop, stride)
        if appropriate_only:
            bad = split.bad[s].astype(np.int64)
            c = np.concatenate([[0], np.cumsum(bad)])
            local = t - s.start
            n_bad = c[local + 1] - c[local + 1 - window]
            t = t[n_bad == 0]
        ends.append(t)
    return np.concatenate(ends) if ends else np.zeros(0, dtype=np.int64)


def padded_windows(features, start, stop, window):
    """All windows of one recording, one per frame, the first frames padded by repeating frame 0
    (the same rule the evaluation and the runtime use before a full window has been seen)."""
    x = features[start:stop]
    pad = np.repeat(x[:1], window - 1, axis=0)
    xp = np.concatenate([pad, x], axis=0)
    idx = np.arange(x.shape[0])[:, None] + np.arange(window)[None, :]
    return xp[idx]


def gather_windows(features, ends, window):
    idx = ends[:, None] + np.arange(-window + 1, 1)[None, :]
    return features[idx]
