"""The instruction-weighted mixture of action heads (`--policy.action_experts`)."""

import pytest
import torch
from lerobot.utils.constants import OBS_LANGUAGE_ATTENTION_MASK, OBS_LANGUAGE_TOKENS
from surfer_fixtures import tiny_batch, tiny_config

from lerobot_surfer.modeling_surfer import SurferPolicy

IMG = "observation.images.front"


def _policy(**overrides):
    torch.manual_seed(0)
    cfg, meta = tiny_config(use_scene_prediction=False, chunk_size=2, n_action_steps=2, **overrides)
    return SurferPolicy(cfg), cfg, meta


def test_the_head_is_the_instructions_weighted_mix_of_its_experts():
    policy, cfg, meta = _policy(action_experts=3)
    head = policy.model.action_head
    pooled = torch.randn(2, cfg.dim_model)
    texts = torch.randn(2, cfg.dim_model)  # two different projected instructions
    out = head(pooled, texts)
    gate = head.gate(texts).softmax(-1)
    assert not torch.allclose(gate[0], gate[1], atol=1e-3)  # the words choose the weights
    each = torch.stack([e(pooled) for e in head.experts], 1).view(2, 3, 2, 7)
    torch.testing.assert_close(out, torch.einsum("bk,bkca->bca", gate, each))
    with torch.no_grad():  # a gate that picks expert 1 for everyone gives expert 1's actions
        head.gate.weight.zero_()
        head.gate.bias.copy_(torch.tensor([-50.0, 50.0, -50.0]))
    torch.testing.assert_close(head(pooled, texts), each[:, 1])
    with pytest.raises(ValueError, match="needs the instruction"):
        head(pooled)


def test_the_action_loss_trains_the_gate_and_every_expert_and_logs_how_sharp_the_gate_is():
    policy, cfg, meta = _policy(action_experts=2)
    batch, _, _ = tiny_batch(cfg, meta)
    loss, info = policy.forward(batch)
    loss.backward()
    head = policy.model.action_head
    assert head.gate.weight.grad.abs().sum() > 0
    assert all(e[-1].weight.grad.abs().sum() > 0 for e in head.experts)
    with torch.no_grad():  # the logged sharpness is the gate the batch's own instructions computed
        text = policy.model.encode_instruction(batch[OBS_LANGUAGE_TOKENS], batch[OBS_LANGUAGE_ATTENTION_MASK])
        expected = head.gate(text).softmax(-1).max(-1).values.mean().item()
    assert info["gate_max"] == pytest.approx(expected, abs=1e-6)
    assert policy.model.text_proj.weight.grad.abs().sum() > 0  # the gate reads the projected words


def test_one_expert_keeps_the_papers_head_and_its_checkpoint_keys():
    policy, _, _ = _policy()
    keys = [k for k in policy.state_dict() if k.startswith("model.action_predictor.head.")]
    assert keys and all(k.startswith("model.action_predictor.head.net.") for k in keys)


@pytest.mark.parametrize("bad, match", [({"action_experts": 0}, "action_experts"),
                                        ({"action_experts": 2, "text_tokens": "sequence"}, "action_experts > 1")])
def test_bad_expert_settings_are_refused_with_the_reason(bad, match):
    with pytest.raises(ValueError, match=match):
        tiny_config(**bad)
