"""The two networks. Both take RAW pose features and normalise inside the graph, so the exported ONNX files
need nothing but the 75 values encodePose gives (see MODEL_CARD.md)."""
import torch
from torch import nn

JOINTS = 25
FEATURES = 75


class ReliabilityAE(nn.Module):
    """The paper's LSTM autoencoder, 75 -> LSTM 64 -> LSTM 32 -> LSTM 64 -> linear 75, trained on appropriate
    motion only. code='frame' (the trained models): the 32-unit layer's state at every frame is the code;
    code='window': only its last state, repeated over the window (measured worse, see MODEL_CARD.md).

    Score of joint j for a window (what ONNX output `scores` holds):
        z = (x - mean) / std                                  per channel, train statistics
        d[c] = mean over the last `score_frames` frames t of (decoder(z)[t, c] - z[t, c])
        raw_j = mean over the joint's 3 channels c of d[c]^2   (squared mean residual, normalised units)
        score_j = raw_j / joint_scale_j                       joint_scale = mean raw_j on train windows
    With `extra` contact channels (inputs 75..: face proximity per hand, then hand at the hip or arms
    crossed per hand, then legs crossed per foot), the decoder reconstructs them too and each channel's
    joint (`scored_with`, the training manifest's contact.scoredWith: src/core/features/contact-channels.ts)
    has that channel's error alone, one-sided: raw_j = max(0, -d_p)^2, d_p the channel's mean residual over
    the last `proximity_frames` frames with the reconstruction clamped at the channel's floor (0, no
    contact), so only a contact the input has and the decoder does not expect counts. Why the channel alone, for the hand tips:
    the hand tip's own rotation is the noisiest channel a Kinect gives (its error set the thresholds the
    proximity had to clear when the two were averaged), while the wrist and hand joints still carry the
    hand's rotation. Averaging the residual before squaring cancels zero-mean sensor jitter but keeps a pose
    the decoder cannot reproduce. A joint is unsuitable when score_j >= threshold_j (calibrated on held-out
    data, after the peak hold of reliability.hold_scores).
    """

    def __init__(self, mean, std, window=30, score_frames=10, hidden=(64, 32, 64), code='frame', extra=0, proximity_frames=10,
                 scored_with=()):
        super().__init__()
        if len(scored_with) != extra:
            raise ValueError(f'{extra} contact channels but {len(scored_with)} joints scored with them')
        self.extra = extra
        self.scored_with = tuple(int(j) for j in scored_with)
        size = FEATURES + extra
        self.code = code  # 'window': one 32-value code per window (repeated); 'frame': the 32-value state per frame
        self.window = window
        self.score_frames = score_frames
        self.proximity_frames = proximity_frames
        self.register_buffer('mean', torch.as_tensor(mean, dtype=torch.float32).reshape(1, 1, size))
        self.register_buffer('std', torch.as_tensor(std, dtype=torch.float32).reshape(1, 1, size))
        self.register_buffer('joint_scale', torch.ones(1, JOINTS))
        h1, h2, h3 = hidden
        self.enc1 = nn.LSTM(size, h1, batch_first=True)
        self.enc2 = nn.LSTM(h1, h2, batch_first=True)
        self.dec1 = nn.LSTM(h2, h3, batch_first=True)
        self.out = nn.Linear(h3, size)

    def normalise(self, x):
        return (x - self.mean) / self.std

    def reconstruct(self, z):
        h, _ = self.enc1(z)
        h, _ = self.enc2(h)
        if self.code == 'window':
            h = h[:, -1:, :].repeat(1, self.window, 1)
        d, _ = self.dec1(h)
        return self.out(d)

    def raw_joint_error(self, z, r):
        res = r - z
        d = res[:, -self.score_frames:, :FEATURES].mean(dim=1)
        raw = (d * d).reshape(d.shape[0], JOINTS, 3).sum(dim=2) / 3.0
        if not self.extra:
            return raw
        # One-sided: only contact the input shows and the decoder does not expect counts. A contact the
        # decoder predicts but the input lacks is no posture to hide (the arm's rotations still score any
        # oddness), and in poses it has not seen it predicts contacts freely.
        # A contact channel is never below 0 (no contact), so a reconstruction under that floor is no
        # contact either: clamped there, an input at 0 can never score, however far the decoder undershoots
        # (which it does in poses it has not seen, and jointScale is tiny for channels that are 0 in most
        # frames: an undershoot on the feet flagged the legs during a nose scratch).
        pf = self.proximity_frames
        floor = -self.mean[:, :, FEATURES:] / self.std[:, :, FEATURES:]
        rc = torch.maximum(r[:, -pf:, FEATURES:], floor)
        dp = torch.relu(-(rc - z[:, -pf:, FEATURES:]).mean(dim=1))
        sqp = dp * dp
        tip = {j: c for c, j in enumerate(self.scored_with)}
        return torch.stack([sqp[:, tip[j]] if j in tip else raw[:, j] for j in range(JOINTS)], dim=1)

    def forward(self, windows):
        z = self.normalise(windows)
        r = self.reconstruct(z)
        scores = self.raw_joint_error(z, r) / self.joint_scale
        return scores, (r * self.std + self.mean)[..., :FEATURES]


class ReliabilityGraph(nn.Module):
    """What reliability.onnx holds: the pose windows and the face proximity windows as two inputs."""

    def __init__(self, ae):
        super().__init__()
        self.ae = ae

    def forward(self, windows, proximity):
        return self.ae(torch.cat([windows, proximity], dim=2))


class Selector(nn.Module):
    """Motion segment selection: the last `window` output poses -> LSTM -> linear -> softmax over the K
    library segments."""

    def __init__(self, mean, std, segments, window=10, hidden=64):
        super().__init__()
        self.window = window
        self.register_buffer('mean', torch.as_tensor(mean, dtype=torch.float32).reshape(1, 1, 75))
        self.register_buffer('std', torch.as_tensor(std, dtype=torch.float32).reshape(1, 1, 75))
        self.lstm = nn.LSTM(75, hidden, batch_first=True)
        self.head = nn.Linear(hidden, segments)

    def logits(self, poses):
        h, _ = self.lstm((poses - self.mean) / self.std)
        return self.head(h[:, -1, :])

    def forward(self, poses):
        return torch.softmax(self.logits(poses), dim=-1)
