"""TokenLearner (Ryoo et al., 2021): compress N patch tokens to S learned tokens per frame.

Each output token is a convex combination of the input tokens, weighted by a spatial attention
map that a small MLP predicts from the tokens themselves (softmax over positions).

With `grid_side` set, each token also gets an embedding of *where* its attention map looks: the
map's expected (x, y) over the patch grid, as a spatial-softmax keypoint (Levine et al., 2016;
robomimic; Diffusion Policy). Pooled features alone say what is in the image; a policy that has to
reach an object needs where, and the expectation gives it at sub-patch precision.
"""

import torch
from torch import Tensor, nn


class TokenLearner(nn.Module):
    def __init__(self, dim: int, n_tokens: int = 8, hidden_dim: int = 64, grid_side: int | None = None):
        super().__init__()
        self.norm = nn.LayerNorm(dim)
        self.attention = nn.Sequential(nn.Linear(dim, hidden_dim), nn.GELU(), nn.Linear(hidden_dim, n_tokens))
        self.coordinates = None
        if grid_side is not None:
            axis = torch.linspace(-1.0, 1.0, grid_side)
            yy, xx = torch.meshgrid(axis, axis, indexing="ij")  # row-major, as the flattened patches
            self.register_buffer("grid", torch.stack([xx.flatten(), yy.flatten()], -1), persistent=False)
            self.coordinates = nn.Linear(2, dim)

    def forward(self, x: Tensor) -> Tensor:
        """(B, N, C) -> (B, S, C)."""
        weights = self.attention(self.norm(x)).softmax(dim=1)  # (B, N, S), sums to 1 over positions
        tokens = torch.einsum("bns,bnc->bsc", weights, x)
        if self.coordinates is None:
            return tokens
        keypoints = torch.einsum("bns,nd->bsd", weights, self.grid)  # expected (x, y) in [-1, 1]
        return tokens + self.coordinates(keypoints)


def grid_side(n_patches: int) -> int:
    side = round(n_patches ** 0.5)
    if side * side != n_patches:
        raise ValueError(f"token_learner_coordinates needs a square patch grid, got {n_patches} patches.")
    return side
