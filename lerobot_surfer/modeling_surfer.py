"""Surfer policy: robot manipulation with world-model reasoning (paper section "Surfer").

    frames t-k+1..t --CLIP/CNN + TokenLearner--> image tokens ----------------+
    instruction --text encoder--> 1 token,  states --MLP--> k tokens --(K,V)--> AP --> A'(t+1)
    image tokens + embedded A'(t+1) --> SP --> tokens of frame t+1  <-- EMA encoder(frame t+1)

Loss: L_act (MSE, or cross-entropy over bins) + lambda * L_scene (squared L2 distance between
predicted and target tokens, averaged; masked where frame t+1 lies past the episode end).
"""

import copy
import contextvars
import logging
from collections import deque
from pathlib import Path

import torch
import torch.nn.functional as F  # noqa: N812
from torch import Tensor, nn

from lerobot.policies.act.modeling_act import ACTTemporalEnsembler
from lerobot.policies.pretrained import PreTrainedPolicy
from lerobot.utils.constants import ACTION, OBS_ENV_STATE, OBS_LANGUAGE_ATTENTION_MASK, OBS_LANGUAGE_TOKENS, OBS_STATE

from .configuration_surfer import SurferConfig
from .encoders import StateEncoder, TextEncoder, make_vision_backbone, tower_config_dict
from .augment import random_shift
from .token_learner import TokenLearner, grid_side
from .world_model import ActionPredictor, ScenePredictor, ema_update


# True while `SurferPolicy.from_pretrained` builds the model: pretrained towers are then built from
# the architecture saved in the config, and the checkpoint's weights fill them (no Hub fetch).
_LOADING_CHECKPOINT = contextvars.ContextVar("surfer_loading_checkpoint", default=False)


class SurferPolicy(PreTrainedPolicy):
    config_class = SurferConfig
    name = "surfer"

    @classmethod
    def from_pretrained(cls, pretrained_name_or_path, *args, **kwargs):
        token = _LOADING_CHECKPOINT.set(True)
        try:
            return super().from_pretrained(pretrained_name_or_path, *args, **kwargs)
        finally:
            _LOADING_CHECKPOINT.reset(token)

    def __init__(self, config: SurferConfig, **kwargs):
        super().__init__(config)
        config.validate_features()
        self.config = config
        self.image_keys = list(config.image_features)
        start = None if _LOADING_CHECKPOINT.get() else config.init_weights  # a checkpoint's own weights win
        if start is not None and not Path(start).is_file():  # before the model is built
            raise FileNotFoundError(f"`init_weights` {start!r} is not a file: give a .pt file of "
                                    "SurferModel weights (e.g. from `scripts/probe_binding.py train --save`)")
        self.model = SurferModel(config)
        if start is not None:
            load_matching_weights(self.model, start)
        self.reset()

    def get_optim_params(self) -> list[dict]:
        """Three groups so each pretrained part can get its own learning-rate multiplier."""
        lr = self.config.optimizer_lr
        groups = {"vision": [], "text": [], "rest": []}
        for name, p in self.named_parameters():
            if not p.requires_grad:
                continue  # frozen encoders and the EMA target
            if name.startswith("model.backbone."):
                groups["vision"].append(p)
            elif name.startswith("model.text_encoder."):
                groups["text"].append(p)
            else:
                groups["rest"].append(p)
        scales = {"vision": self.config.lr_scale_vision_encoder, "text": self.config.lr_scale_text_encoder,
                  "rest": 1.0}
        return [{"params": ps, "lr": lr * scales[part]} for part, ps in groups.items() if ps]

    def reset(self):
        """Clear the observation history; call at every environment reset."""
        # every frame since (k-1)*stride steps ago; the history is every stride-th of them
        span = (self.config.n_obs_steps - 1) * self.config.history_stride + 1
        self._frames: deque[Tensor] = deque(maxlen=span)
        self._states: deque[Tensor] = deque(maxlen=span)
        self._instruction: tuple[Tensor, Tensor] | None = None  # (tokens, embedding) of this episode
        self._action_queue: deque[Tensor] = deque(maxlen=self.config.n_action_steps)
        # the last previous_action_lag actions returned (normalised); AP sees the oldest once full
        self._past_actions: deque[Tensor] = deque(maxlen=self.config.previous_action_lag)
        self._predicted_scene: Tensor | None = None
        self.last_scene_error: Tensor | None = None
        self._ensembler = None
        if self.config.temporal_ensemble_coeff is not None:
            self._ensembler = ACTTemporalEnsembler(self.config.temporal_ensemble_coeff, self.config.chunk_size)

    def update(self):
        """Called by lerobot-train after each optimiser step: move the EMA target encoder."""
        self.model.update_target()

    def _training_images(self, batch: dict[str, Tensor]) -> list[Tensor]:
        """(B, T, C, H, W) per camera. LeRobot's video decoding drops the time axis when a single
        frame is asked for (k=1 without scene prediction): put it back."""
        return [batch[k].unsqueeze(1) if batch[k].ndim == 4 else batch[k] for k in self.image_keys]

    def forward(self, batch: dict[str, Tensor], reduction: str = "mean") -> tuple[Tensor, dict]:
        """L_act + lambda * L_scene; `reduction="none"` gives per-sample losses (sample weighting)."""
        images = self._training_images(batch)
        act, scene, info = self.model.losses(batch, images, self._pad_mask(batch))
        per_sample = act if scene is None else act + self.config.scene_loss_weight * scene
        return (per_sample.mean() if reduction == "mean" else per_sample), info

    def _pad_mask(self, batch: dict[str, Tensor]) -> Tensor | None:
        """True where frame t+1 is padding (past the episode end), for any camera."""
        masks = [batch[f"{k}_is_pad"][:, -1] for k in self.image_keys if f"{k}_is_pad" in batch]
        return torch.stack(masks).any(0) if masks else None

    @torch.no_grad()
    def select_action(self, batch: dict[str, Tensor]) -> Tensor:
        """One action per call (see `_next_action`); remembered for a later prediction's previous action."""
        action = self._next_action(batch)
        self._past_actions.append(action)
        return action

    def _next_action(self, batch: dict[str, Tensor]) -> Tensor:
        """One action per call. Every call adds the frame and state to the history (every
        history_stride-th of the last (k-1)*stride+1 feed the model; the first one repeated after
        reset; with k=1 only the calls that predict encode their frame); a new chunk is predicted
        when the last one's first `n_action_steps` actions have been executed (every call with the
        paper's single-step head)."""
        if self.training:  # eval() walks every submodule: not on every env step
            self.eval()
        if self.config.n_obs_steps == 1 and self._action_queue and self._predicted_scene is None:
            return self._action_queue.popleft()  # a one-frame history needs no frame until the next chunk
        text = self._episode_instruction(batch)
        frame = self.model.tokenize_frames([batch[k] for k in self.image_keys], text)
        if self._predicted_scene is not None:  # how well SP foresaw the frame that just arrived
            actual = self.model.target_tokens([batch[k] for k in self.image_keys], text)
            self.last_scene_error = (self._predicted_scene - actual).pow(2).mean(dim=(1, 2))
            self._predicted_scene = None
        if not self._frames:
            self._frames.extend([frame] * self._frames.maxlen)
            self._states.extend([batch[OBS_STATE]] * self._states.maxlen)
        else:
            self._frames.append(frame)
            self._states.append(batch[OBS_STATE])
        if not self._action_queue:
            every = self.config.history_stride
            frames = torch.stack(list(self._frames)[::every], 1)
            states = torch.stack(list(self._states)[::every], 1)
            past = self._past_actions  # a_{t-lag}; before the episode's lag-th step, the mean (as in training)
            previous = past[0] if len(past) == past.maxlen else None
            head_out = self.model.predict_action(frames, states, text, previous_action=previous)
            if self.config.use_scene_prediction and self.config.predict_scene_at_inference:
                self._predicted_scene = self.model.predict_scene(frames, head_out, text)
            chunk = self.model.action_head.decode(head_out)
            if self._ensembler is not None:  # every step predicts; execute the weighted mean
                return self._ensembler.update(chunk)
            self._action_queue.extend(chunk[:, : self.config.n_action_steps].transpose(0, 1))
        return self._action_queue.popleft()

    def _episode_instruction(self, batch: dict[str, Tensor]) -> Tensor:
        tokens = batch[OBS_LANGUAGE_TOKENS]
        if self._instruction is None or not torch.equal(self._instruction[0], tokens):
            embedding = self.model.encode_instruction(tokens, batch[OBS_LANGUAGE_ATTENTION_MASK])
            self._instruction = (tokens, embedding)
        return self._instruction[1]

    @torch.no_grad()
    def predict_action_chunk(self, batch: dict[str, Tensor]) -> Tensor:
        """Stateless prediction (B, chunk_size, A): images/state with a time axis (B, k, ...) are the history;
        without one the single frame is repeated k times. With previous_action_input the previous action
        is a training-format batch's a_{t-lag} (`split_previous_action`), or the mean action without one."""
        self.eval()
        k = self.config.n_obs_steps
        images = [batch[key] for key in self.image_keys]
        states = batch[OBS_STATE]
        # Each input on its own: LeRobot's dataset gives one-frame images without the time axis
        # that it keeps on the state.
        images = [im.unsqueeze(1).expand(-1, k, *im.shape[1:]) if im.ndim == 4 else im for im in images]
        if states.ndim == 2:
            states = states.unsqueeze(1).expand(-1, k, -1)
        text = self.model.encode_instruction(batch[OBS_LANGUAGE_TOKENS], batch[OBS_LANGUAGE_ATTENTION_MASK])
        frames = self.model.tokenize_window(images, text, k)
        previous = split_previous_action(self.config, batch)[0] if ACTION in batch else None
        head_out = self.model.predict_action(frames, states[:, :k], text, previous_action=previous)
        return self.model.action_head.decode(head_out)

    def quantize_for_cpu_inference(self) -> "SurferPolicy":
        """Dynamic int8 quantisation of every nn.Linear (weights int8, activations quantised on
        the fly): ~2x faster CPU inference for the CLIP preset. Inference only; not saved or trained."""
        import warnings

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # torch.ao.quantization's deprecation notice
            from torch.ao.quantization import quantize_dynamic

            self.eval()
            quantize_dynamic(self.model, {nn.Linear}, dtype=torch.qint8, inplace=True)
        return self

    @torch.no_grad()
    def predict_next_scene(self, batch: dict[str, Tensor]) -> tuple[Tensor, Tensor]:
        """For visualisation: (predicted, actual) tokens of frame t+1 for a training-format batch."""
        self.eval()
        return self.model.scene_prediction(batch, self._training_images(batch))


def split_previous_action(config, batch: dict[str, Tensor]) -> tuple[Tensor | None, Tensor, Tensor | None]:
    """A training batch's (a_{t-lag} or None, a_t.. (B, chunk, A), their padding mask or None). With
    previous_action_input the batch's actions start with a_{t-lag} (action_delta_indices); one before
    the episode's start is padding and becomes the mean action (zeros), as at inference."""
    actions, pad = batch[ACTION], batch.get("action_is_pad")
    if not config.previous_action_input:
        return None, actions, pad
    previous = actions[:, 0]
    if pad is not None:
        previous = previous.masked_fill(pad[:, :1], 0.0)
        pad = pad[:, 1:]
    return previous, actions[:, 1:], pad


def load_matching_weights(model: nn.Module, path: str) -> dict[str, int]:
    """Copy into `model` every tensor of the state dict at `path` whose name and shape match; the
    rest keep their initialisation. Returns (and logs) the counts; none matching is an error."""
    saved = torch.load(path, map_location="cpu", weights_only=True)
    saved = saved.get("state_dict", saved)
    own = model.state_dict()
    match = {k: v for k, v in saved.items() if k in own and own[k].shape == v.shape}
    if not match:
        raise ValueError(f"`init_weights` {path!r} shares no parameter (name and shape) with this policy: was it "
                         "saved from a model of this architecture? (`scripts/probe_binding.py train --save`)")
    model.load_state_dict(match, strict=False)
    counts = {"loaded": len(match), "kept_initial": len(own) - len(match),
              "ignored": len(saved) - len(match)}
    logging.info("init_weights %s: %d tensors loaded, %d of the policy's left as initialised, %d of the file's "
                 "ignored (%s)", path, counts["loaded"], counts["kept_initial"], counts["ignored"],
                 ", ".join(sorted(k for k in own if k not in match)[:8]) or "none")
    return counts


class SurferModel(nn.Module):
    def __init__(self, config: SurferConfig):
        super().__init__()
        self.config = config
        d, k, s = config.dim_model, config.n_obs_steps, config.n_scene_tokens
        n_cams = len(config.image_features)
        self.tokens_per_frame = n_cams * s

        # Encoders (the paper's E_img + TokenLearner, E_text, state MLP). Loading a checkpoint builds
        # the pretrained towers from the architecture it saved; otherwise they are loaded and their
        # architecture is recorded in the config, so that checkpoints carry it.
        from_ckpt = _LOADING_CHECKPOINT.get()
        self.backbone = make_vision_backbone(config, from_config=from_ckpt and config.vision_tower_config is not None)
        if config.vision_encoder == "clip" and config.vision_tower_config is None:
            config.vision_tower_config = tower_config_dict(self.backbone.model)
        self.backbone.requires_grad_(not config.freeze_vision_encoder)
        side = grid_side(self.backbone.n_patches) if config.token_learner_coordinates else None
        query_dim = d if config.token_learner_text else None  # the projected instruction
        self.token_learner = TokenLearner(self.backbone.out_dim, s, config.token_learner_hidden_dim, side, query_dim)
        self.token_proj = nn.Linear(self.backbone.out_dim, d)
        self.text_encoder = TextEncoder(config.text_model_name, frozen=config.freeze_text_encoder,
                                        tower_config=config.text_tower_config if from_ckpt else None,
                                        sequence=config.text_tokens == "sequence")
        if config.text_tower_config is None:
            config.text_tower_config = tower_config_dict(self.text_encoder.model)
        self.text_proj = nn.Linear(self.text_encoder.out_dim, d)
        self.state_encoder = StateEncoder(config.robot_state_feature.shape[0], config.state_hidden_dim, d)

        # Learned positions: frame index + token slot for image tokens; type/time for the context.
        self.frame_pos = nn.Parameter(torch.randn(k, 1, d) * 0.02)
        self.slot_pos = nn.Parameter(torch.randn(1, self.tokens_per_frame, d) * 0.02)
        self.state_pos = nn.Parameter(torch.randn(k, d) * 0.02)
        self.text_type = nn.Parameter(torch.randn(d) * 0.02)
        if config.text_tokens == "sequence":  # which word is where: roles in "move A near B"
            self.text_pos = nn.Parameter(torch.randn(config.tokenizer_max_length, d) * 0.02)
        self.null_text = nn.Parameter(torch.zeros(d))  # replaces a dropped instruction

        action_dim = config.action_feature.shape[0]
        if config.previous_action_input:  # one more context token: a_{t-1}
            self.previous_action_proj = nn.Linear(action_dim, d)
        self.action_predictor = ActionPredictor(config, action_dim)
        if config.target_loss_weight > 0:  # auxiliary: where the instruction's objects are (training only)
            head_in = d if config.target_head_input == "pooled" else self.tokens_per_frame * d
            self.target_head = nn.Sequential(nn.LayerNorm(head_in), nn.Linear(head_in, d), nn.GELU(), nn.Linear(d, 6))

        if config.use_scene_prediction:
            cond_dim = d if config.scene_condition == "instruction" else action_dim * self.action_head.n_bins
            self.scene_predictor = ScenePredictor(config, cond_dim, k, self.tokens_per_frame)
            if config.scene_target == "ema":
                # Stop-gradient EMA copy (I-JEPA). A frozen backbone is identical to its EMA, so it is shared.
                if not config.freeze_vision_encoder:
                    self.target_backbone = copy.deepcopy(self.backbone).requires_grad_(False)
                self.target_token_learner = copy.deepcopy(self.token_learner).requires_grad_(False)
                self.target_token_proj = copy.deepcopy(self.token_proj).requires_grad_(False)

    @property
    def action_head(self):
        return self.action_predictor.head

    def train(self, mode: bool = True):
        super().train(mode)
        if self.config.freeze_vision_encoder:
            self.backbone.eval()
        return self

    # ---- encoders -------------------------------------------------------------------------
    def _tokenize(self, images: list[Tensor], backbone, token_learner, proj, text: Tensor | None) -> Tensor:
        """One (N, 3, H, W) tensor per camera -> (N, n_cams * S, D); `text` (N, D) is the FiLM
        condition of each image (ignored without film_instruction)."""
        cond = text if self.config.film_instruction else None
        query = text if self.config.token_learner_text else None
        return torch.cat([proj(token_learner(backbone(img, cond), query)) for img in images], dim=1)

    def tokenize_frames(self, images: list[Tensor], text: Tensor | None = None) -> Tensor:
        if self.config.freeze_vision_encoder:
            with torch.no_grad():
                feats = [self.backbone(img) for img in images]
            query = text if self.config.token_learner_text else None
            return torch.cat([self.token_proj(self.token_learner(f, query)) for f in feats], dim=1)
        return self._tokenize(images, self.backbone, self.token_learner, self.token_proj, text)

    @torch.no_grad()
    def target_tokens(self, images: list[Tensor], text: Tensor | None = None) -> Tensor:
        """Scene-prediction target: EMA (or stop-gradient online) tokens, layer-normalised by default."""
        if self.config.scene_target == "ema":
            backbone = getattr(self, "target_backbone", self.backbone)
            tokens = self._tokenize(images, backbone, self.target_token_learner, self.target_token_proj, text)
        else:
            tokens = self._tokenize(images, self.backbone, self.token_learner, self.token_proj, text)
        return F.layer_norm(tokens, tokens.shape[-1:]) if self.config.normalize_scene_target else tokens

    def update_target(self) -> None:
        if not (self.config.use_scene_prediction and self.config.scene_target == "ema"):
            return
        m = self.config.ema_momentum
        if hasattr(self, "target_backbone"):
            ema_update(self.target_backbone, self.backbone, m)
        ema_update(self.target_token_learner, self.token_learner, m)
        ema_update(self.target_token_proj, self.token_proj, m)

    def encode_instruction(self, tokens: Tensor, mask: Tensor) -> Tensor:
        """(B, D), or (B, L, D) with text_tokens="sequence"."""
        return self.text_proj(self.text_encoder(tokens, mask))

    # ---- world model ----------------------------------------------------------------------
    def _queries(self, frames: Tensor) -> Tensor:
        """(B, k, T, D) frame tokens -> (B, k*T, D) decoder queries with positions."""
        return (frames + self.frame_pos + self.slot_pos).flatten(1, 2)

    def predict_action(self, frames: Tensor, states: Tensor, text: Tensor, return_pooled: bool = False,
                       previous_action: Tensor | None = None):
        """E_ap(I_{t-k:t}, (P, S_{t-k:t})) -> action-head output (values or bin logits). `previous_action`
        (B, A), normalised, is used with previous_action_input only; None there is the mean action."""
        if self.config.state_mask_dims:
            states = states.clone()
            states[..., list(self.config.state_mask_dims)] = 0.0  # the normalised mean: no information
        if text.ndim == 3:  # the instruction's token sequence
            text_token = text + self.text_type + self.text_pos[: text.shape[1]]
        else:
            text_token = (text + self.text_type).unsqueeze(1)
        context = [text_token, self.state_encoder(states) + self.state_pos]
        if self.config.previous_action_input:
            if previous_action is None:
                previous_action = states.new_zeros(states.shape[0], self.previous_action_proj.in_features)
            elif self.config.previous_action_dims:  # only these dimensions seen; the rest the mean
                seen = torch.zeros_like(previous_action)
                dims = list(self.config.previous_action_dims)
                seen[:, dims] = previous_action[:, dims]
                previous_action = seen
            if self.training and self.config.previous_action_dropout > 0:  # the mean for some samples
                keep = torch.rand(previous_action.shape[0], 1, device=previous_action.device)
                previous_action = previous_action * (keep >= self.config.previous_action_dropout)
            context.append(self.previous_action_proj(previous_action).unsqueeze(1))
        context = torch.cat(context, dim=1)
        return self.action_predictor(self._queries(frames), context, return_pooled=return_pooled,
                                     instruction=text if text.ndim == 2 else None)

    def predict_scene(self, frames: Tensor, head_out: Tensor, text: Tensor) -> Tensor:
        """E_sp(I_{t-k:t}, A'(t+1)) -> predicted tokens of frame t+1."""
        if self.config.scene_condition == "instruction":
            condition = text
        else:
            condition = self.action_head.conditioning(head_out)
            if self.config.detach_action_for_scene:
                condition = condition.detach()
        return self.scene_predictor(self._queries(frames), condition)

    # ---- training -------------------------------------------------------------------------
    def _encode_batch(self, batch: dict[str, Tensor], images: list[Tensor]):
        k = self.config.n_obs_steps
        b = batch[OBS_STATE].shape[0]
        text = self.encode_instruction(batch[OBS_LANGUAGE_TOKENS], batch[OBS_LANGUAGE_ATTENTION_MASK])
        if self.training and self.config.instruction_dropout > 0:
            drop = torch.rand(b, *[1] * (text.ndim - 1), device=text.device) < self.config.instruction_dropout
            text = torch.where(drop, self.null_text.expand_as(text), text)
        frames = self.tokenize_window(images, text, k)
        states = batch[OBS_STATE]
        if states.ndim == 2:  # one frame read as the dataset's row (no observation window): (B, 1, D)
            states = states.unsqueeze(1)
        states = states[:, :k]
        if self.training and self.config.state_noise_std > 0:
            states = states + torch.randn_like(states) * self.config.state_noise_std
        if self.training and self.config.state_dropout > 0:  # the whole state hidden from some samples
            states = states * (torch.rand(b, 1, 1, device=states.device) >= self.config.state_dropout)
        return frames, states, text

    def tokenize_window(self, images: list[Tensor], text: Tensor, k: int) -> Tensor:
        """(B, k, T, D) tokens of frames t-(k-1)s..t; without history_grad only frame t is trained
        through (the earlier ones cost a forward pass, not a backward one)."""
        b = text.shape[0]
        if self.config.history_grad or not torch.is_grad_enabled():  # the config refuses it with k = 1
            return self.tokenize_frames([im[:, :k].flatten(0, 1) for im in images],
                                        text.repeat_interleave(k, 0)).unflatten(0, (b, k))
        with torch.no_grad():
            past = self.tokenize_frames([im[:, : k - 1].flatten(0, 1) for im in images],
                                        text.repeat_interleave(k - 1, 0)).unflatten(0, (b, k - 1))
        current = self.tokenize_frames([im[:, k - 1] for im in images], text).unsqueeze(1)
        return torch.cat([past, current], dim=1)

    def losses(self, batch: dict[str, Tensor], images: list[Tensor], next_is_pad: Tensor | None):
        """Per-sample L_act (plus target_loss_weight * L_target when that is on), per-sample L_scene
        (None without SP) and the logged scalars."""
        if self.training and self.config.random_shift_pad:
            images = [random_shift(im, self.config.random_shift_pad) for im in images]
        frames, states, text = self._encode_batch(batch, images)
        previous, actions, action_pad = split_previous_action(self.config, batch)
        head_out, pooled = self.predict_action(frames, states, text, return_pooled=True, previous_action=previous)
        target_action = actions[:, : self.config.chunk_size]  # (B, chunk, A)
        if target_action.shape[1] != head_out.shape[1]:  # MSE would broadcast one action over the chunk
            raise ValueError(f"the batch holds {target_action.shape[1]} action steps, chunk_size is "
                             f"{self.config.chunk_size}: build it with the policy's action_delta_indices")
        if self.action_head.discrete:
            bins = self.action_head.to_bins(target_action)
            per_dim = F.cross_entropy(head_out.permute(0, 3, 1, 2), bins, reduction="none")
        else:
            loss = F.l1_loss if self.config.action_loss == "l1" else F.mse_loss
            per_dim = loss(head_out, target_action, reduction="none")
        if self.config.action_loss_weights is None:
            per_step = per_dim.mean(-1)
        else:
            weights = per_dim.new_tensor(self.config.action_loss_weights)
            per_step = (per_dim * weights).sum(-1) / weights.sum()
        if action_pad is not None:  # actions past the episode end do not count
            valid_steps = (~action_pad[:, : self.config.chunk_size]).float()
        else:
            valid_steps = torch.ones_like(per_step)
        act = (per_step * valid_steps).sum(1) / valid_steps.sum(1).clamp_min(1.0)
        info = {"loss_act": act.mean().item()}
        if self.action_head.n_experts > 1:  # how sharply the instruction picks an expert (1: one each)
            info["gate_max"] = self.action_head.last_gate.max(-1).values.mean().item()
        if self.config.target_loss_weight > 0:
            target_loss = self.target_loss(self.target_estimate(frames, pooled), batch)
            info["loss_target"] = target_loss.mean().item()
            act = act + self.config.target_loss_weight * target_loss
        if not self.config.use_scene_prediction:
            return act, None, info

        k = self.config.n_obs_steps
        target = self.target_tokens([im[:, k] for im in images], text)
        predicted = self.predict_scene(frames, head_out, text)
        valid = torch.ones_like(act) if next_is_pad is None else (~next_is_pad).float()
        scene = (predicted - target).pow(2).mean(dim=(1, 2)) * valid
        # Rescale so the batch mean of `scene` equals the mean over valid samples only.
        scene = scene * valid.numel() / valid.sum().clamp_min(1.0)
        info["loss_scene"] = scene.mean().item()
        keep = valid.bool()
        info["target_feature_std"] = target[keep].std(dim=0).mean().item() if keep.sum() > 1 else 0.0
        info["scene_valid_frac"] = valid.mean().item()
        return act, scene, info

    def target_estimate(self, frames: Tensor, pooled: Tensor) -> Tensor:
        """(B, 6) the target head's offsets (decimetres) from the pooled AP output or, with
        target_head_input="image", from the current frame's image tokens (B, k, T, D) alone."""
        if self.config.target_head_input == "image":
            return self.target_head(frames[:, -1].flatten(1))
        return self.target_head(pooled)

    def target_loss(self, estimate: Tensor, batch: dict[str, Tensor]) -> Tensor:
        """Per-sample squared error of the target and reference offsets from the hand, in decimetres
        (so a 10 cm miss costs 1), each counted only where the episode has that object."""
        if OBS_ENV_STATE not in batch:
            raise KeyError(f"target_loss_weight > 0 needs '{OBS_ENV_STATE}' in the batch; add it to the dataset with "
                           "`python -m seawave_sim.datagen.env_state --root=<dataset>`")
        labels = batch[OBS_ENV_STATE]
        if labels.ndim == 3:  # (B, T, 8) with the observation history: the current frame's
            labels = labels[:, self.config.n_obs_steps - 1]
        present = labels[:, 6:8]
        if self.config.target_loss_min_distance > 0:  # leave out the frames where the object is at the hand
            far = labels[:, :6].unflatten(1, (2, 3)).norm(dim=-1) >= self.config.target_loss_min_distance
            present = present * far
        offsets, present = labels[:, :6] * 10.0, present.repeat_interleave(3, dim=1)
        err = (estimate - offsets).pow(2) * present
        return err.sum(1) / present.sum(1).clamp_min(1.0)

    @torch.no_grad()
    def scene_prediction(self, batch: dict[str, Tensor], images: list[Tensor]) -> tuple[Tensor, Tensor]:
        frames, states, text = self._encode_batch(batch, images)
        previous = split_previous_action(self.config, batch)[0]
        predicted = self.predict_scene(frames, self.predict_action(frames, states, text, previous_action=previous), text)
        return predicted, self.target_tokens([im[:, self.config.n_obs_steps] for im in images], text)
