"""scripts/probe_roles.py: can a linear read of a sentence embedding name A in "move A near B"."""

import sys
from pathlib import Path

import torch

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "scripts"))

import probe_roles  # noqa: E402


def test_role_sentences_hold_out_both_orders_of_a_pair():
    names = ["apple", "mug", "banana", "glue stick", "orange"]
    texts, labels, held = probe_roles.role_sentences(names)
    assert len(texts) == 20 and int(held.sum()) == 4  # 10 unordered pairs, a quarter of them (2) held out
    for text, a, h in zip(texts, labels, held, strict=True):
        first, second = text.removeprefix("move ").split(" near ")
        assert first == names[a]
        assert held[texts.index(f"move {second} near {first}")] == h


def test_attention_pooling_starts_as_the_mean_pooling_of_valid_tokens():
    seq = torch.randn(3, 6, 8)
    mask = torch.tensor([[1, 1, 1, 0, 0, 0], [1] * 6, [1, 0, 0, 0, 0, 0]]).bool()
    pooled = probe_roles.AttentionPooling(8, n_queries=2)(seq, mask)
    mean = probe_roles.mean_pool(seq, mask)
    assert torch.allclose(pooled, torch.cat([mean, mean], dim=1), atol=1e-6)
    assert torch.allclose(mean[2], seq[2, 0])


def test_order_only_in_positions_defeats_the_mean_and_not_the_attention():
    """Tokens: [name A + slot 0, 'near' + slot 1, name B + slot 2]. The mean pooling of both
    orders is the same vector, so at most half the held-out sentences can be right; attention
    keyed on the slot reads A."""
    names = [f"n{i}" for i in range(8)]
    texts, labels, held = probe_roles.role_sentences(names)
    seq = torch.zeros(len(texts), 3, len(names) + 4)
    for i, text in enumerate(texts):
        a, b = (names.index(w) for w in text.removeprefix("move ").split(" near "))
        seq[i, 0, a], seq[i, 2, b], seq[i, 1, len(names)] = 1, 1, 1
        seq[i, :, len(names) + 1:] = torch.eye(3)
    mask = torch.ones(len(texts), 3, dtype=torch.bool)
    _, mean_held = probe_roles.fit_probe(seq, mask, labels, held, len(names), None, steps=300)
    _, attn_held = probe_roles.fit_probe(seq, mask, labels, held, len(names),
                                         probe_roles.AttentionPooling(seq.shape[-1], key_dim=8), steps=300)
    assert mean_held <= 0.5
    assert attn_held >= 0.9
