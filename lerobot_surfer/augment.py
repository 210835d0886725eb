"""Random-shift augmentation (DrQ, Kostrikov et al. 2020; Diffusion Policy's random crop).

Pad each image by `pad` pixels (edge replicated) and crop back at a random integer offset. One
offset per sample, shared by all of its frames (history and the t+1 target), so motion between
frames is unchanged. With a few hundred scenes a CNN trained from scratch otherwise memorises
each scene's exact pixels instead of learning where objects are (docs/EXPERIMENTS.md, series D).
"""

import torch
import torch.nn.functional as F  # noqa: N812
from torch import Tensor


def random_shift(images: Tensor, pad: int, generator: torch.Generator | None = None) -> Tensor:
    """(B, T, C, H, W) or (B, C, H, W) -> same shape, each sample shifted by up to +-pad pixels."""
    if pad <= 0:
        return images
    squeeze = images.ndim == 4
    x = images.unsqueeze(1) if squeeze else images
    b, t, c, h, w = x.shape
    padded = F.pad(x.flatten(0, 1), (pad, pad, pad, pad), mode="replicate").unflatten(0, (b, t))
    dy = torch.randint(0, 2 * pad + 1, (b,), generator=generator).tolist()
    dx = torch.randint(0, 2 * pad + 1, (b,), generator=generator).tolist()
    out = torch.stack([padded[i, :, :, dy[i]:dy[i] + h, dx[i]:dx[i] + w] for i in range(b)])
    return out.squeeze(1) if squeeze else out
