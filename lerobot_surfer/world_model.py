"""Surfer's world model: the action-prediction (AP) and scene-prediction (SP) modules.

Both are stacks of standard transformer decoder layers (self-attention, cross-attention, FFN).
AP: queries = image tokens of frames t-k+1..t, keys/values = [instruction, states] -> A'(t+1).
SP: queries = the same image tokens, keys/values = [embedded A'(t+1)] (or the instruction, as an
ablation) -> the n_scene_tokens tokens of frame t+1, averaged over the k frames as the original
release does.
"""

import torch
from torch import Tensor, nn


def _decoder(config, n_layers: int) -> nn.TransformerDecoder:
    layer = nn.TransformerDecoderLayer(
        d_model=config.dim_model, nhead=config.n_heads, dim_feedforward=config.dim_feedforward,
        dropout=config.dropout, activation="gelu", batch_first=True, norm_first=config.pre_norm,
    )
    # With pre-norm the residual stream needs a final norm; post-norm layers already end in one.
    final_norm = nn.LayerNorm(config.dim_model) if config.pre_norm else None
    return nn.TransformerDecoder(layer, n_layers, norm=final_norm)


def _encoder(config, n_layers: int) -> nn.TransformerEncoder:
    layer = nn.TransformerEncoderLayer(
        d_model=config.dim_model, nhead=config.n_heads, dim_feedforward=config.dim_feedforward,
        dropout=config.dropout, activation="gelu", batch_first=True, norm_first=config.pre_norm,
    )
    final_norm = nn.LayerNorm(config.dim_model) if config.pre_norm else None
    return nn.TransformerEncoder(layer, n_layers, norm=final_norm, enable_nested_tensor=False)


class ActionHead(nn.Module):
    """Pooled AP output -> a chunk of `chunk_size` actions (B, chunk, A). Continuous: one value per
    dimension. Discrete: logits over n_bins uniform bins in [-limit, limit] (normalised units) per
    dimension (B, chunk, A, bins)."""

    def __init__(self, config, action_dim: int):
        super().__init__()
        self.discrete = config.action_head == "discrete"
        self.action_dim, self.chunk = action_dim, config.chunk_size
        self.n_bins = config.n_action_bins if self.discrete else 1
        self.limit = config.action_bin_limit
        d, out_dim = config.dim_model, self.chunk * action_dim * self.n_bins

        def mlp():
            return nn.Sequential(nn.LayerNorm(d), nn.Linear(d, d), nn.GELU(), nn.Linear(d, out_dim))

        self.n_experts = config.action_experts
        if self.n_experts == 1:
            self.net = mlp()
        else:  # a mixture of heads weighted by the instruction (docs/EXPERIMENTS.md, series F2)
            self.experts = nn.ModuleList(mlp() for _ in range(self.n_experts))
            self.gate = nn.Linear(d, self.n_experts)
            self.last_gate: Tensor | None = None  # (B, n_experts) of the last forward, for logging

    def forward(self, pooled: Tensor, instruction: Tensor | None = None) -> Tensor:
        """pooled (B, D); instruction (B, D), the projected instruction that weighs the experts."""
        if self.n_experts == 1:
            out = self.net(pooled)
        else:
            if instruction is None:
                raise ValueError("an action head with several experts needs the instruction to weigh them")
            gate = self.gate(instruction).softmax(-1)
            self.last_gate = gate.detach()
            out = torch.einsum("bk,bko->bo", gate, torch.stack([e(pooled) for e in self.experts], dim=1))
        if self.discrete:
            return out.view(-1, self.chunk, self.action_dim, self.n_bins)
        return out.view(-1, self.chunk, self.action_dim)

    def bin_centers(self) -> Tensor:
        return torch.linspace(-self.limit, self.limit, self.n_bins)

    def to_bins(self, action: Tensor) -> Tensor:
        scaled = (action.clamp(-self.limit, self.limit) + self.limit) / (2 * self.limit)
        return (scaled * (self.n_bins - 1)).round().long()

    def decode(self, out: Tensor) -> Tensor:
        """Head output -> actions (B, chunk, A) in normalised units (argmax bin centre when discrete)."""
        if not self.discrete:
            return out
        return self.bin_centers().to(out.device)[out.argmax(-1)]

    def conditioning(self, out: Tensor) -> Tensor:
        """What SP sees of the predicted action A'(t+1), the chunk's first: the action itself, or its
        bin distribution (as the original release embeds it), both differentiable."""
        first = out[:, 0]
        return first.softmax(-1).flatten(1) if self.discrete else first


class ActionPredictor(nn.Module):
    """AP module. `fusion="concat"` is the paper's ablation: every modality's tokens go through one
    transformer encoder instead of image queries cross-attending to instruction and state."""

    def __init__(self, config, action_dim: int):
        super().__init__()
        self.concat = config.fusion == "concat"
        self.net = _encoder(config, config.n_layers) if self.concat else _decoder(config, config.n_layers)
        self.head = ActionHead(config, action_dim)

    def forward(self, image_tokens: Tensor, context: Tensor, return_pooled: bool = False,
                instruction: Tensor | None = None):
        """image_tokens (B, Q, D) with positions added; context (B, M, D) -> head output (and the
        pooled (B, D) feature it was read from, for auxiliary heads). `instruction` (B, D) weighs
        the head's experts when it has several."""
        if self.concat:
            out = self.net(torch.cat([image_tokens, context], dim=1))[:, : image_tokens.shape[1]]
        else:
            out = self.net(image_tokens, context)
        pooled = out.mean(dim=1)
        out = self.head(pooled, instruction)
        return (out, pooled) if return_pooled else out


class ScenePredictor(nn.Module):
    """SP module: predicts frame t+1's tokens from frames t-k+1..t and one conditioning vector."""

    def __init__(self, config, condition_dim: int, n_frames: int, tokens_per_frame: int):
        super().__init__()
        d = config.dim_model
        self.n_frames, self.tokens_per_frame = n_frames, tokens_per_frame
        self.condition = nn.Sequential(nn.Linear(condition_dim, d), nn.GELU(), nn.Linear(d, d))
        self.net = _decoder(config, config.scene_layers)
        self.head = nn.Sequential(nn.LayerNorm(d), nn.Linear(d, d))

    def forward(self, image_tokens: Tensor, condition: Tensor) -> Tensor:
        """image_tokens (B, k*S, D); condition (B, C) -> predicted tokens of frame t+1 (B, S, D)."""
        memory = self.condition(condition).unsqueeze(1)
        out = self.net(image_tokens, memory)
        out = out.view(out.shape[0], self.n_frames, self.tokens_per_frame, -1).mean(dim=1)
        return self.head(out)


@torch.no_grad()
def ema_update(target: nn.Module, online: nn.Module, momentum: float) -> None:
    """target <- momentum * target + (1 - momentum) * online, parameter by parameter."""
    for t, o in zip(target.parameters(), online.parameters(), strict=True):
        t.lerp_(o.detach(), 1.0 - momentum)
    for t, o in zip(target.buffers(), online.buffers(), strict=True):
        t.copy_(o)
