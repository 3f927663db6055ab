"""The mixture NLL (issue 16): K = 1 is the paper's loss, K = 2 on a hand value, the winner-takes-all
warm-up and the collapse guard's entropy."""

import math

import pytest
import torch

from hybridloc.errors import InputError
from hybridloc.net.losses import (
    heteroscedastic_loss,
    mixture_nll,
    mixture_nll_per_frame,
    mode_log_likelihoods,
    pose_loss,
    usage_entropy,
    winner_takes_all_loss,
)
from hybridloc.net.model import MixtureOutput, NetOutput


def _paper_literal(dtype=torch.float32):
    p_hat = torch.tensor([[0.0, 0.0], [1.0, 1.0]], dtype=dtype)
    p = torch.tensor([[1.0, 0.0], [1.0, 3.0]], dtype=dtype)
    s_p = torch.tensor([0.0, math.log(2.0)], dtype=dtype)
    q_hat = torch.tensor([[1.0, 0.0], [0.0, 1.0]], dtype=dtype)
    q = torch.tensor([[0.0, 1.0], [0.0, 1.0]], dtype=dtype)
    s_q = torch.tensor([1.0, -1.0], dtype=dtype)
    return p_hat, s_p, q_hat, s_q, p, q


def _as_k1(p_hat, s_p, q_hat, s_q, p, q, logit=0.7):
    return p_hat[:, None], s_p[:, None], q_hat[:, None], s_q[:, None], torch.full_like(s_p[:, None], logit), p, q


@pytest.mark.parametrize("use_variance", [True, False])
def test_k1_mixture_is_the_papers_loss_exactly(use_variance):
    lit = _paper_literal()
    paper = heteroscedastic_loss(*lit, use_variance=use_variance)
    assert torch.equal(mixture_nll(*_as_k1(*lit), use_variance=use_variance), paper)
    out = MixtureOutput(*_as_k1(*lit)[:5])
    assert torch.equal(pose_loss(out, lit[4], lit[5], use_variance, entropy_weight=0.5), paper)
    assert torch.equal(pose_loss(NetOutput(*lit[:4]), lit[4], lit[5], use_variance), paper)
    if use_variance:  # hand value of tests/net/test_losses.py
        assert float(paper) == pytest.approx((3.0 + math.log(2.0) + 2.0 / math.e) / 4.0, rel=1e-6)


def test_k1_general_formula_equals_the_papers_loss():
    """The log-sum-exp form itself (one mode, any logit) is the paper's loss up to rounding."""
    lit = _paper_literal(torch.float64)
    per_frame = mixture_nll_per_frame(*_as_k1(*lit, logit=-3.0))
    assert float(per_frame.mean()) == pytest.approx(float(heteroscedastic_loss(*lit)), rel=1e-14)
    # per frame: ½ e^{-s_p}|Δp|² + ½ s_p + ½ e^{-s_q}|Δq|² + ½ s_q
    assert float(per_frame[0]) == pytest.approx(0.5 * 1 + 0.5 * (math.exp(-1) * 2 + 1), rel=1e-14)


def _k2_literal():
    # one frame, truth p = (0, 0), q = (1, 0); weights softmax(0, ln 3) = (1/4, 3/4)
    p = torch.tensor([[0.0, 0.0]], dtype=torch.float64)
    q = torch.tensor([[1.0, 0.0]], dtype=torch.float64)
    p_hat = torch.tensor([[[1.0, 0.0], [0.0, 2.0]]], dtype=torch.float64)  # |Δp|² = 1, 4
    q_hat = torch.tensor([[[1.0, 0.0], [0.0, 1.0]]], dtype=torch.float64)  # |Δq|² = 0, 2
    s_p = torch.tensor([[0.0, math.log(4.0)]], dtype=torch.float64)
    s_q = torch.tensor([[0.0, math.log(2.0)]], dtype=torch.float64)
    logits = torch.tensor([[0.0, math.log(3.0)]], dtype=torch.float64)
    return p_hat, s_p, q_hat, s_q, logits, p, q


def test_k2_mixture_nll_hand_value():
    p_hat, s_p, q_hat, s_q, logits, p, q = _k2_literal()
    # ℓ_0 = −(½·1 + 0) − (0 + 0) = −0.5
    # ℓ_1 = −(½·¼·4 + ½ ln 4) − (½·½·2 + ½ ln 2) = −1 − 1.5 ln 2
    ll = mode_log_likelihoods(p_hat, s_p, q_hat, s_q, p, q)
    torch.testing.assert_close(ll, torch.tensor([[-0.5, -1.0 - 1.5 * math.log(2.0)]], dtype=torch.float64))
    expected = -math.log(0.25 * math.exp(-0.5) + 0.75 * math.exp(-1.0 - 1.5 * math.log(2.0)))
    assert expected == pytest.approx(1.389574, abs=1e-6)
    assert float(mixture_nll(p_hat, s_p, q_hat, s_q, logits, p, q)) == pytest.approx(expected, rel=1e-12)
    # a batch averages the frames: the same frame twice, and once with the weights swapped
    two = [torch.cat([t, t]) for t in (p_hat, s_p, q_hat, s_q)]
    lg = torch.cat([logits, logits.flip(-1)])
    swapped = -math.log(0.75 * math.exp(-0.5) + 0.25 * math.exp(-1.0 - 1.5 * math.log(2.0)))
    got = mixture_nll(*two, lg, torch.cat([p, p]), torch.cat([q, q]))
    assert float(got) == pytest.approx((expected + swapped) / 2, rel=1e-12)


def test_winner_takes_all_warmup_trains_the_closest_mode_only():
    p_hat, s_p, q_hat, s_q, logits, p, q = _k2_literal()
    p_hat.requires_grad_(True)
    loss = mixture_nll(p_hat, s_p, q_hat, s_q, logits, p, q, use_variance=False)
    # mode 0 is closest (½·1 + ½·0 = 0.5 against ½·4 + ½·2 = 3); CE of softmax(0, ln 3) to class 0 = ln 4
    assert float(loss.detach()) == pytest.approx(0.5 + math.log(4.0), rel=1e-12)
    assert float(winner_takes_all_loss(p_hat, q_hat, logits, p, q).detach()) == pytest.approx(float(loss.detach()))
    loss.backward()
    assert torch.all(p_hat.grad[0, 1] == 0) and torch.any(p_hat.grad[0, 0] != 0)


def test_usage_entropy_rewards_used_modes_not_uncertain_frames():
    assert float(usage_entropy(torch.zeros(5, 4))) == pytest.approx(math.log(4.0), rel=1e-6)
    all_on_one = torch.tensor([[20.0, 0.0]] * 4)
    assert float(usage_entropy(all_on_one)) < 1e-6
    split = torch.tensor([[20.0, 0.0], [0.0, 20.0]])  # each frame certain, the two modes both used
    assert float(usage_entropy(split)) == pytest.approx(math.log(2.0), rel=1e-6)
    p_hat, s_p, q_hat, s_q, logits, p, q = _k2_literal()
    out = MixtureOutput(p_hat, s_p, q_hat, s_q, logits)
    h = float(usage_entropy(logits))
    assert float(pose_loss(out, p, q, entropy_weight=0.1)) == pytest.approx(
        float(mixture_nll(*out, p, q)) - 0.1 * h, rel=1e-12)


@pytest.mark.parametrize("which, shape, match", [(1, (1, 3), "s_p"), (4, (1,), "logits"), (0, (1, 2), "p_hat"),
                                                 (5, (1, 3), "p ")])
def test_mixture_shapes_are_checked(which, shape, match):
    args = list(_k2_literal())
    args[which] = torch.zeros(shape, dtype=torch.float64)
    with pytest.raises(InputError, match=match):
        mixture_nll(*args)
    with pytest.raises(InputError, match="usage_entropy"):
        usage_entropy(torch.zeros(0, 2))


def test_wta_guard_adds_the_closest_modes_paper_loss():
    """pose_loss(wta_weight=β) = mixture NLL + β·(−ℓ_k*), k* the closest mode (here mode 0: −ℓ_0 = 0.5), after
    warm-up only; the closest mode trains with the paper's loss whatever its weight."""
    p_hat, s_p, q_hat, s_q, logits, p, q = _k2_literal()
    out = MixtureOutput(p_hat, s_p, q_hat, s_q, logits)
    nll = float(mixture_nll(*out, p, q))
    assert float(pose_loss(out, p, q, wta_weight=2.0)) == pytest.approx(nll + 2.0 * 0.5, rel=1e-12)
    warm = float(mixture_nll(*out, p, q, use_variance=False))
    assert float(pose_loss(out, p, q, use_variance=False, wta_weight=2.0)) == pytest.approx(warm, rel=1e-12)
    s = s_q.clone().requires_grad_(True)
    lg = torch.tensor([[0.0, 30.0]], dtype=torch.float64)  # mode 0 has weight ~1e-13: no NLL gradient
    winner_takes_all_loss(p_hat, q_hat, lg, p, q, cross_entropy=False, s_p=s_p, s_q=s).backward()
    # d/ds_q,0 [½ e^{-s}·0 + ½ s] = ½; the other mode gets nothing
    assert float(s.grad[0, 0]) == pytest.approx(0.5) and float(s.grad[0, 1]) == 0
