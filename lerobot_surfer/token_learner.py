"""TokenLearner (Ryoo et al., 2021): compress N patch tokens to S learned tokens per frame.

Each output token is a convex combination of the input tokens, weighted by a spatial attention
map that a small MLP predicts from the tokens themselves (softmax over positions).

With `grid_side` set, each token also gets an embedding of *where* its attention map looks: the
map's expected (x, y) over the patch grid, as a spatial-softmax keypoint (Levine et al., 2016;
robomimic; Diffusion Policy). Pooled features alone say what is in the image; a policy that has to
reach an object needs where, and the expectation gives it at sub-patch precision.

With `query_dim` set, the instruction joins in choosing where each token looks: every map's logits
get a dot product between a per-token query from the instruction and a key from each patch
(scaled, zero-initialised, so training starts from the unconditioned TokenLearner). Pooled by
content alone, the tokens say what is on the table; asked by the words, one of them can be the
object the instruction names, with its keypoint saying where it is.
"""

import torch
from torch import Tensor, nn


class TokenLearner(nn.Module):
    def __init__(self, dim: int, n_tokens: int = 8, hidden_dim: int = 64, grid_side: int | None = None,
                 query_dim: int | None = None):
        super().__init__()
        self.norm = nn.LayerNorm(dim)
        self.attention = nn.Sequential(nn.Linear(dim, hidden_dim), nn.GELU(), nn.Linear(hidden_dim, n_tokens))
        self.query = self.key = None
        if query_dim is not None:
            self.n_tokens, self.key_dim = n_tokens, hidden_dim
            self.query = nn.Linear(query_dim, n_tokens * hidden_dim)
            nn.init.zeros_(self.query.weight)
            nn.init.zeros_(self.query.bias)
            self.key = nn.Linear(dim, hidden_dim)
        self.coordinates = None
        if grid_side is not None:
            axis = torch.linspace(-1.0, 1.0, grid_side)
            yy, xx = torch.meshgrid(axis, axis, indexing="ij")  # row-major, as the flattened patches
            self.register_buffer("grid", torch.stack([xx.flatten(), yy.flatten()], -1), persistent=False)
            self.coordinates = nn.Linear(2, dim)

    def forward(self, x: Tensor, query: Tensor | None = None) -> Tensor:
        """(B, N, C) -> (B, S, C); `query` (B, Q) is the instruction, for a TokenLearner built with query_dim."""
        if (query is None) != (self.query is None):
            raise ValueError("a TokenLearner built with query_dim needs a query per image, and only such a one takes one")
        h = self.norm(x)
        logits = self.attention(h)  # (B, N, S)
        if query is not None:
            q = self.query(query).view(-1, self.n_tokens, self.key_dim)  # (B, S, K)
            logits = logits + torch.einsum("bnk,bsk->bns", self.key(h), q) / self.key_dim ** 0.5
        weights = logits.softmax(dim=1)  # sums to 1 over positions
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
