import math

import pytest
import torch

from hybridloc.errors import InputError
from hybridloc.net.losses import heteroscedastic_loss


def _literal():
    p_hat = torch.tensor([[0.0, 0.0], [1.0, 1.0]])
    p = torch.tensor([[1.0, 0.0], [1.0, 3.0]])  # squared errors 1, 4
    s_p = torch.tensor([0.0, math.log(2.0)])
    q_hat = torch.tensor([[1.0, 0.0], [0.0, 1.0]])
    q = torch.tensor([[0.0, 1.0], [0.0, 1.0]])  # squared errors 2, 0
    s_q = torch.tensor([1.0, -1.0])
    return p_hat, s_p, q_hat, s_q, p, q


def test_loss_equals_hand_computed_value():
    # 1/(2N) Σ [e^{-s_p}|Δp|² + s_p] + 1/(2N) Σ [e^{-s_q}|Δq|² + s_q], N = 2:
    # position: (1·1 + 0) + (0.5·4 + ln 2) = 3 + ln 2 = 3.693147;  orientation: (e^-1·2 + 1) + (0 − 1) = 2/e
    expected = (3.0 + math.log(2.0) + 2.0 / math.e) / 4.0
    assert expected == pytest.approx(1.1072265, abs=1e-6)
    got = heteroscedastic_loss(*_literal())
    assert float(got) == pytest.approx(expected, rel=1e-6)


def test_warmup_loss_drops_variance_terms():
    got = heteroscedastic_loss(*_literal(), use_variance=False)
    assert float(got) == pytest.approx((1 + 4 + 2 + 0) / 4.0, rel=1e-7)


def test_gradient_of_s_vanishes_at_squared_error():
    # d/ds [e^{-s} e² + s] = 0 at s = log e²: the head learns σ² = ‖p − p̂‖²
    p_hat = torch.zeros(1, 2)
    p = torch.tensor([[3.0, 4.0]])
    s = torch.tensor([math.log(25.0)], requires_grad=True)
    loss = heteroscedastic_loss(p_hat, s, torch.zeros(1, 2), torch.zeros(1), p, torch.zeros(1, 2))
    loss.backward()
    assert abs(float(s.grad)) < 1e-6


def test_shape_mismatch_is_input_error():
    args = list(_literal())
    args[1] = torch.zeros(3)
    with pytest.raises(InputError, match="s_p"):
        heteroscedastic_loss(*args)
