"""The CPU preset's two additions for learning where objects are: TokenLearner keypoint
coordinates and random-shift augmentation (docs/EXPERIMENTS.md, series D)."""

import pytest
import torch
from surfer_fixtures import tiny_batch, tiny_config

from lerobot_surfer.augment import random_shift
from lerobot_surfer.modeling_surfer import SurferPolicy
from lerobot_surfer.token_learner import TokenLearner, grid_side

IMG = "observation.images.front"


def test_keypoint_is_the_attention_maps_expected_position():
    tl = TokenLearner(dim=4, n_tokens=2, hidden_dim=8, grid_side=3)
    logits = torch.full((1, 9, 2), -30.0)
    logits[0, 8, 0] = 30.0  # token 0 looks at the bottom-right patch
    logits[0, [0, 2], 1] = 30.0  # token 1 splits between top-left and top-right
    tl.attention = torch.nn.Identity()
    tl.norm = torch.nn.Identity()
    with torch.no_grad():
        tl.coordinates.weight.copy_(torch.tensor([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0], [0.0, 0.0]]))
        tl.coordinates.bias.zero_()
    x = torch.cat([logits, torch.zeros(1, 9, 2)], dim=-1)  # features = the logits (Identity attention)
    added = tl(x) - torch.einsum("bns,bnc->bsc", x.softmax(dim=1), x)
    assert torch.allclose(added[0, 0, :2], torch.tensor([1.0, 1.0]), atol=1e-4)  # (x, y) of the corner
    assert torch.allclose(added[0, 1, :2], torch.tensor([0.0, -1.0]), atol=1e-4)  # midway along the top row


def test_grid_side_refuses_a_non_square_grid():
    assert grid_side(36) == 6
    with pytest.raises(ValueError, match="square patch grid"):
        grid_side(35)


def test_random_shift_moves_every_frame_of_a_sample_alike():
    torch.manual_seed(0)
    frames = torch.rand(6, 4, 3, 16, 16).expand(6, 4, 3, 16, 16).clone()
    frames[:, 1:] = frames[:, :1]  # the same picture in all four frames of a sample
    out = random_shift(frames, pad=3, generator=torch.Generator().manual_seed(1))
    assert out.shape == frames.shape
    assert torch.equal(out[:, 0], out[:, 3])  # one offset per sample, shared by its frames
    assert not torch.equal(out, frames)  # some sample was shifted
    # A shift is a translation: some 10x10 window of the input reappears unchanged.
    for b in range(6):
        found = any(torch.equal(out[b, 0, :, 3:13, 3:13], frames[b, 0, :, 3 + dy:13 + dy, 3 + dx:13 + dx])
                    for dy in range(-3, 4) for dx in range(-3, 4))
        assert found
    assert torch.equal(random_shift(frames, pad=0), frames)


def test_shift_is_training_only_and_coordinates_train():
    torch.manual_seed(0)
    cfg, meta = tiny_config(token_learner_coordinates=True, random_shift_pad=4)
    policy = SurferPolicy(cfg)
    batch, _, _ = tiny_batch(cfg, meta)
    policy.eval()
    with torch.no_grad():
        a, _ = policy.forward(batch)
        b, _ = policy.forward(batch)
    assert torch.equal(a, b)  # no augmentation outside training
    policy.train()
    loss, _ = policy.forward(batch)
    loss.backward()
    assert policy.model.token_learner.coordinates.weight.grad.abs().sum() > 0


def test_negative_shift_is_refused():
    with pytest.raises(ValueError, match="random_shift_pad"):
        tiny_config(random_shift_pad=-1)


def test_state_noise_is_training_only():
    torch.manual_seed(0)
    cfg, meta = tiny_config(state_noise_std=0.5, dropout=0.0)
    policy = SurferPolicy(cfg)
    batch, _, _ = tiny_batch(cfg, meta)
    policy.train()
    s1 = policy.model._encode_batch(batch, [batch[IMG]])[1]
    s2 = policy.model._encode_batch(batch, [batch[IMG]])[1]
    clean = batch["observation.state"][:, : cfg.n_obs_steps]
    assert not torch.equal(s1, s2) and 0.3 < (s1 - clean).std() < 0.7
    policy.eval()
    assert torch.equal(policy.model._encode_batch(batch, [batch[IMG]])[1], clean)
    with pytest.raises(ValueError, match="state_noise_std"):
        tiny_config(state_noise_std=-0.1)


def test_masked_state_dimensions_do_not_change_the_action():
    torch.manual_seed(0)
    cfg, meta = tiny_config(state_mask_dims=(0, 1))
    policy = SurferPolicy(cfg).eval()
    batch, _, _ = tiny_batch(cfg, meta)
    moved = dict(batch)
    moved["observation.state"] = batch["observation.state"].clone()
    moved["observation.state"][..., :2] += 5.0  # the hidden x-y
    with torch.no_grad():
        assert torch.allclose(policy.predict_action_chunk(batch), policy.predict_action_chunk(moved))
        moved["observation.state"][..., 2] += 5.0  # z is still seen
        assert not torch.allclose(policy.predict_action_chunk(batch), policy.predict_action_chunk(moved))
    with pytest.raises(ValueError, match="state_mask_dims"):
        SurferPolicy(tiny_config(state_mask_dims=(7,))[0])


def test_state_dropout_hides_the_whole_state_from_some_training_samples_only():
    torch.manual_seed(0)
    cfg, meta = tiny_config(state_dropout=0.5, n_obs_steps=1, use_scene_prediction=False)
    policy = SurferPolicy(cfg)
    batch, _, _ = tiny_batch(cfg, meta, batch_size=8, indices=list(range(8)))
    seen = []
    policy.model.state_encoder.register_forward_hook(lambda m, inputs, out: seen.append(inputs[0]))
    policy.train()
    policy.forward(batch)
    hidden = (seen[-1] == 0).flatten(1).all(1)
    assert 0 < hidden.sum() < 8  # some samples see no state...
    trained = seen[-1]
    policy.eval()
    policy.predict_action_chunk(batch)
    assert not (seen[-1] == 0).flatten(1).all(1).any()  # inference always sees it
    torch.testing.assert_close(trained[~hidden], seen[-1][~hidden])  # ...the others all of it
    for bad in (1.0, -0.1):
        with pytest.raises(ValueError, match="state_dropout"):
            tiny_config(state_dropout=bad)
