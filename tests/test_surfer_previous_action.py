"""previous_action_input: AP sees a_{t-1}, read from the dataset in training and from the policy's
own last action at inference (docs/EXPERIMENTS.md, series J)."""

import pytest
import torch
from surfer_fixtures import tiny_batch, tiny_config

from lerobot_surfer.modeling_surfer import SurferPolicy, split_previous_action

IMG, STATE = "observation.images.front", "observation.state"
TOKENS, MASK = "observation.language.tokens", "observation.language.attention_mask"


def _policy(**overrides):
    torch.manual_seed(0)
    cfg, meta = tiny_config(n_obs_steps=1, use_scene_prediction=False, chunk_size=3, n_action_steps=2,
                            previous_action_input=True, **overrides)
    return SurferPolicy(cfg), cfg, meta


def test_the_batch_starts_one_step_early_and_the_step_before_an_episode_is_the_mean_action():
    policy, cfg, meta = _policy()
    assert cfg.action_delta_indices == [-1, 0, 1, 2]
    batch, _, _ = tiny_batch(cfg, meta, batch_size=3, indices=[0, 1, 2])  # frames 0-2 of episode 0
    assert batch["action"].shape[1] == cfg.chunk_size + 1
    previous, actions, pad = split_previous_action(cfg, batch)
    assert torch.equal(previous[0], torch.zeros_like(previous[0]))  # frame 0 has no a_{-1}
    torch.testing.assert_close(previous[1], actions[0, 0])  # frame 1's a_{t-1} is frame 0's a_t
    torch.testing.assert_close(previous[2], actions[1, 0])
    assert actions.shape[1] == pad.shape[1] == cfg.chunk_size


def test_the_previous_action_reaches_the_prediction_and_is_trained():
    policy, cfg, meta = _policy()
    batch, _, _ = tiny_batch(cfg, meta, batch_size=2, indices=[3, 4])
    other = dict(batch, action=batch["action"].clone())
    other["action"][:, 0] += 2.0  # only a_{t-1} differs
    with torch.no_grad():
        assert not torch.allclose(policy.predict_action_chunk(batch), policy.predict_action_chunk(other))
    policy.train()
    loss, _ = policy.forward(batch)
    loss.backward()
    assert policy.model.previous_action_proj.weight.grad.abs().sum() > 0


def test_select_action_feeds_back_its_own_last_action_and_reset_forgets_it():
    policy, cfg, meta = _policy()
    batch, _, _ = tiny_batch(cfg, meta, batch_size=1)
    obs = {IMG: batch[IMG], STATE: batch[STATE], TOKENS: batch[TOKENS], MASK: batch[MASK]}
    seen = []
    predict = policy.model.predict_action
    policy.model.predict_action = lambda *a, previous_action=None, **kw: (
        seen.append(previous_action), predict(*a, previous_action=previous_action, **kw))[1]
    policy.reset()
    returned = [policy.select_action(obs) for _ in range(3)]  # predicts at calls 1 and 3
    assert len(seen) == 2 and seen[0] is None
    torch.testing.assert_close(seen[1], returned[1])  # the action executed just before
    policy.reset()
    policy.select_action(obs)
    assert seen[2] is None


def test_previous_action_dims_show_only_the_chosen_dimensions():
    policy, cfg, meta = _policy(previous_action_dims=(2,))
    batch, _, _ = tiny_batch(cfg, meta, batch_size=2, indices=[3, 4])
    with torch.no_grad():
        base = policy.predict_action_chunk(batch)
        for dim, changes in ((0, False), (5, False), (2, True)):
            other = dict(batch, action=batch["action"].clone())
            other["action"][:, 0, dim] += 2.0  # a_{t-1} differs in this dimension only
            assert torch.allclose(base, policy.predict_action_chunk(other)) is not changes, dim


def test_previous_action_dims_are_checked_before_any_work():
    with pytest.raises(ValueError, match="previous_action_input=true"):
        tiny_config(previous_action_dims=(2,))
    with pytest.raises(ValueError, match=r"distinct action indices"):
        _policy(previous_action_dims=(2, 2))
    with pytest.raises(ValueError, match=r"must index the 7 action dimensions \(0..6\)"):
        _policy(previous_action_dims=(7,))


def test_previous_action_dropout_hides_it_from_some_training_samples_only():
    policy, cfg, meta = _policy(previous_action_dropout=0.5)
    batch, _, _ = tiny_batch(cfg, meta, batch_size=8, indices=list(range(1, 9)))  # every frame has an a_{t-1}
    seen = []
    policy.model.previous_action_proj.register_forward_hook(lambda m, args, out: seen.append(args[0].detach()))
    torch.manual_seed(3)
    policy.train()
    policy.forward(batch)
    hidden = (seen[-1] == 0).all(dim=1)
    assert 0 < int(hidden.sum()) < 8  # some samples see the mean, the others a_{t-1}
    torch.testing.assert_close(seen[-1][~hidden], split_previous_action(cfg, batch)[0][~hidden])
    policy.eval()
    with torch.no_grad():
        policy.predict_action_chunk(batch)
    assert not (seen[-1] == 0).all(dim=1).any()  # inference always sees it
    with pytest.raises(ValueError, match="previous_action_input=true"):
        tiny_config(previous_action_dropout=0.5)
    with pytest.raises(ValueError, match=r"probability in \[0, 1\)"):
        tiny_config(previous_action_input=True, previous_action_dropout=1.0)


def test_previous_action_lag_reads_the_action_lag_steps_back_in_training_and_at_inference():
    policy, cfg, meta = _policy(previous_action_lag=3, previous_action_dims=(6,))
    assert cfg.action_delta_indices == [-3, 0, 1, 2]
    batch, _, _ = tiny_batch(cfg, meta, batch_size=3, indices=[2, 3, 4])  # frames 2-4 of episode 0
    previous, _, _ = split_previous_action(cfg, batch)
    assert torch.equal(previous[0], torch.zeros_like(previous[0]))  # frame 2 has no a_{-1}
    first, _, _ = tiny_batch(cfg, meta, batch_size=1, indices=[0])  # frame 0's window: pad, a_0, a_1, a_2
    torch.testing.assert_close(previous[1], first["action"][0, 1])  # frame 3 sees a_0
    torch.testing.assert_close(previous[2], first["action"][0, 2])  # frame 4 sees a_1
    obs = {IMG: batch[IMG][:1], STATE: batch[STATE][:1], TOKENS: batch[TOKENS][:1], MASK: batch[MASK][:1]}
    seen = []
    predict = policy.model.predict_action
    policy.model.predict_action = lambda *a, previous_action=None, **kw: (
        seen.append(previous_action), predict(*a, previous_action=previous_action, **kw))[1]
    policy.reset()
    returned = [policy.select_action(obs) for _ in range(5)]  # predicts at calls 1, 3 and 5
    assert seen[0] is None and seen[1] is None  # fewer than 3 actions executed yet: the mean
    torch.testing.assert_close(seen[2], returned[1])  # call 5 sees the action of call 2, 3 steps back
    with pytest.raises(ValueError, match="previous_action_lag"):
        tiny_config(previous_action_lag=10)
    with pytest.raises(ValueError, match="previous_action_lag"):
        tiny_config(previous_action_input=True, previous_action_lag=0)
