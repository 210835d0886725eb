"""Action chunks, CNN token positions, mixed-instruction batches, and checkpoints that load offline."""

import torch
from surfer_fixtures import tiny_batch, tiny_config

from lerobot_surfer.encoders import ConvBackbone
from lerobot_surfer.modeling_surfer import SurferPolicy
from lerobot_surfer.token_learner import TokenLearner

IMG, STATE, ACTION = "observation.images.front", "observation.state", "action"
TOKENS, MASK = "observation.language.tokens", "observation.language.attention_mask"


def _policy(**overrides):
    torch.manual_seed(0)
    cfg, meta = tiny_config(**overrides)
    return SurferPolicy(cfg), cfg, meta


def test_chunk_head_predicts_and_is_trained_on_future_actions():
    policy, cfg, meta = _policy(chunk_size=4, n_action_steps=2)
    assert cfg.action_delta_indices == [0, 1, 2, 3]
    batch, _, _ = tiny_batch(cfg, meta, batch_size=4, indices=[0, 5, 9, 11])  # 11: last frame of episode 0
    assert batch[ACTION].shape == (4, 4, 7)
    assert policy.predict_action_chunk(batch).shape == (4, 4, 7)
    act, _, _ = policy.model.losses(batch, [batch[IMG]], policy._pad_mask(batch))
    # Actions past the episode end are padding: whatever they hold, the loss ignores them.
    assert batch["action_is_pad"][3].tolist() == [False, True, True, True]
    garbage = dict(batch, **{ACTION: batch[ACTION].clone()})
    garbage[ACTION][3, 1:] = 1e3
    act2, _, _ = policy.model.losses(garbage, [batch[IMG]], policy._pad_mask(batch))
    torch.testing.assert_close(act, act2)
    # ...but a real future action does count.
    garbage[ACTION][0, 2] += 5.0
    act3, _, _ = policy.model.losses(garbage, [batch[IMG]], policy._pad_mask(batch))
    assert act3[0] > act[0] + 0.1


def test_a_batch_with_fewer_action_steps_than_the_chunk_is_refused():
    """MSE would broadcast one target action over the whole predicted chunk without a word."""
    import pytest

    policy, cfg, meta = _policy(chunk_size=4, n_action_steps=2)
    batch, _, _ = tiny_batch(cfg, meta, batch_size=2)
    short = dict(batch, **{ACTION: batch[ACTION][:, :1], "action_is_pad": batch["action_is_pad"][:, :1]})
    with pytest.raises(ValueError, match="chunk_size is 4"):
        policy.forward(short)


def test_single_frame_without_scene_prediction_trains_on_the_whole_image():
    """k=1 without scene prediction asks the dataset for one frame, and LeRobot then returns video
    frames without a time axis (B, C, H, W): the loss must see each sample's image, not a slice."""
    policy, cfg, meta = _policy(n_obs_steps=1, use_scene_prediction=False, chunk_size=2, n_action_steps=1)
    batch, _, _ = tiny_batch(cfg, meta, batch_size=4, indices=[0, 3, 13, 20])
    assert batch[IMG].ndim == 4  # what LeRobot hands over
    policy.train()
    loss, info = policy.forward(batch)
    loss.backward()
    assert torch.isfinite(loss) and info["loss_act"] > 0
    assert policy.model.backbone.net[0].weight.grad.abs().sum() > 0  # the image reached the loss
    policy.eval()
    per_sample = policy.forward(batch, reduction="none")[0]
    flipped = dict(batch, **{IMG: batch[IMG].flip(0)})  # another sample's image changes its loss
    assert not torch.allclose(per_sample, policy.forward(flipped, reduction="none")[0])


def test_select_action_runs_the_model_once_per_n_action_steps():
    policy, cfg, meta = _policy(chunk_size=4, n_action_steps=3)
    batch, pre, _ = tiny_batch(cfg, meta, batch_size=1)
    obs = {IMG: batch[IMG][:, cfg.n_obs_steps - 1], STATE: batch[STATE][:, cfg.n_obs_steps - 1],
           TOKENS: batch[TOKENS], MASK: batch[MASK]}
    calls = []
    policy.model.action_predictor.register_forward_hook(lambda *a: calls.append(1))
    policy.reset()
    first = [policy.select_action(obs) for _ in range(3)]
    assert len(calls) == 1
    chunk = policy.predict_action_chunk(obs)  # the same (repeated) history, so the same chunk
    for t in range(3):
        torch.testing.assert_close(first[t], chunk[:, t])
    policy.select_action(obs)
    assert len(calls) == 3  # one more chunk predicted (+1 for predict_action_chunk above)
    assert len(policy._frames) == cfg.n_obs_steps  # the history still advances every step


def test_temporal_ensembling_averages_every_chunks_prediction_for_the_step():
    """ACT's temporal ensembling: a chunk at every step; the action for step t is the weighted mean
    of what each earlier chunk predicted for t (coefficient 0: the plain mean)."""
    import pytest

    with pytest.raises(ValueError, match="n_action_steps"):
        tiny_config(chunk_size=4, n_action_steps=2, temporal_ensemble_coeff=0.01)
    policy, cfg, meta = _policy(n_obs_steps=1, use_scene_prediction=False, chunk_size=3, n_action_steps=1,
                                temporal_ensemble_coeff=0.0)
    batch, _, _ = tiny_batch(cfg, meta, batch_size=3, indices=[0, 4, 8])
    images, state = batch[IMG], batch[STATE]
    images, state = (images[:, -1] if images.ndim == 5 else images), (state[:, -1] if state.ndim == 3 else state)
    steps = [{IMG: images[i : i + 1], STATE: state[i : i + 1], TOKENS: batch[TOKENS][:1], MASK: batch[MASK][:1]}
             for i in range(3)]  # a different frame each step, so each chunk differs
    chunks = [policy.predict_action_chunk(obs) for obs in steps]
    assert not torch.allclose(chunks[0], chunks[1])
    policy.reset()
    actions = [policy.select_action(obs) for obs in steps]
    torch.testing.assert_close(actions[0], chunks[0][:, 0])
    torch.testing.assert_close(actions[1], (chunks[0][:, 1] + chunks[1][:, 0]) / 2)
    torch.testing.assert_close(actions[2], (chunks[0][:, 2] + chunks[1][:, 1] + chunks[2][:, 0]) / 3)
    policy.reset()  # a new episode forgets the old chunks
    torch.testing.assert_close(policy.select_action(steps[2]), chunks[2][:, 0])


def test_one_frame_history_encodes_only_the_frames_it_predicts_from():
    policy, cfg, meta = _policy(n_obs_steps=1, use_scene_prediction=False, chunk_size=4, n_action_steps=3)
    batch, _, _ = tiny_batch(cfg, meta, batch_size=2, indices=[0, 1])
    images, state = batch[IMG], batch[STATE]
    images, state = (images[:, -1] if images.ndim == 5 else images), (state[:, -1] if state.ndim == 3 else state)
    frames = [images[i : i + 1] for i in range(2)]
    base = {STATE: state[:1], TOKENS: batch[TOKENS][:1], MASK: batch[MASK][:1]}
    encoded = []
    policy.model.backbone.register_forward_hook(lambda *a: encoded.append(1))
    policy.reset()
    steps = [dict(base, **{IMG: frames[t // 3 % 2]}) for t in range(6)]  # the frame changes at the chunk boundary
    actions = [policy.select_action(obs) for obs in steps]
    assert len(encoded) == 2  # one CNN pass per chunk, not per step
    # ...and each chunk comes from the frame seen when it was predicted
    torch.testing.assert_close(actions[3], policy.predict_action_chunk(steps[3])[:, 0])
    assert not torch.allclose(actions[0], actions[3])


def _blob(x: int, size: int = 64) -> torch.Tensor:
    img = torch.full((1, 3, size, size), 0.3)
    img[..., 24:32, x : x + 8] = 0.9
    return img


def test_cnn_position_embedding_lets_pooled_tokens_say_where_things_are():
    """Conv features are translation-equivariant and TokenLearner pools by content, so without
    positions a blob moved by a multiple of the stride gives the very same tokens."""
    torch.manual_seed(0)
    for with_pos in (False, True):
        cnn = ConvBackbone((8, 16), image_size=64, position_embedding=with_pos)
        tl = TokenLearner(cnn.out_dim, n_tokens=4, hidden_dim=8)
        with torch.no_grad():
            if with_pos:
                cnn.position.normal_()
            a, b = tl(cnn(_blob(24))), tl(cnn(_blob(32)))  # shift of 8 px = 2 cells of stride 4
        moved = (a - b).abs().max().item()
        if with_pos:
            assert moved > 1e-2
        else:
            assert moved < 1e-4


def test_a_last_stage_of_stride_one_doubles_the_feature_maps_side():
    for strides, side in ((None, 8), ((2, 2, 1), 16)):
        cnn = ConvBackbone((8, 16, 16), image_size=64, position_embedding=True, strides=strides)
        tokens = cnn(torch.rand(2, 3, 64, 64))
        assert cnn.n_patches == side * side
        assert tokens.shape == (2, side * side, 16)  # the position embedding matches the real map


def test_a_batch_mixing_instructions_matches_each_sample_alone():
    policy, cfg, meta = _policy(chunk_size=2)
    batch, _, _ = tiny_batch(cfg, meta, batch_size=3, indices=[2, 14, 26])  # episodes 0, 1, 2
    assert len({tuple(t.tolist()) for t in batch[TOKENS]}) == 3  # three different instructions
    policy.eval()
    together = policy.predict_action_chunk(batch)
    for i in range(3):
        alone = policy.predict_action_chunk({k: v[i : i + 1] for k, v in batch.items() if torch.is_tensor(v)})
        torch.testing.assert_close(together[i : i + 1], alone, atol=1e-5, rtol=1e-5)
    # The instruction matters: the same observation with another instruction gives another action.
    swapped = dict(batch, **{TOKENS: batch[TOKENS].roll(1, 0), MASK: batch[MASK].roll(1, 0)})
    assert not torch.allclose(policy.predict_action_chunk(swapped), together)
