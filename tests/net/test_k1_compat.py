"""K = 1 is the network before issue 16: the shipped run loads with the same hash and state-dict keys and
predicts what the code before the mixture heads predicted (tests/net/data/k1_reference.npz, made by
tests/net/data/make_k1_reference.py with that code)."""

import importlib.util
from pathlib import Path

import numpy as np

from hybridloc.net.checkpoint import load_checkpoint, read_run_config
from hybridloc.net.model import FusionLocNet
from hybridloc.net.params import params_hash, replace_model
from hybridloc.net.predictor import Predictor

DATA = Path(__file__).resolve().parent / "data"
RUN = Path(__file__).resolve().parents[2] / "models" / "restaurant_small"


def _maker():
    spec = importlib.util.spec_from_file_location("make_k1_reference", DATA / "make_k1_reference.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_shipped_run_has_the_same_hash_and_keys():
    params = read_run_config(RUN)
    assert params.model.modes == 1
    ck = load_checkpoint(RUN / "best.pt")
    assert ck["model_hash"] == params_hash(params.model) == "9122999cee1d"
    assert list(FusionLocNet(params.model).state_dict()) == list(ck["state_dict"])
    # modes is a later field: absent at its default, in the hash otherwise
    assert params_hash(replace_model(params, modes=2).model) != ck["model_hash"]


def test_shipped_run_predicts_as_before():
    mk = _maker()
    ref = np.load(DATA / "k1_reference.npz")
    pred = Predictor.load(RUN, mc_samples=mk.MC_SAMPLES, seed=mk.SEED)
    imgs, ranges = mk.reference_inputs(pred.camera, pred.lidar)
    a = pred.predict_arrays(imgs, ranges, batch_size=4)
    # Bit for bit on the machine that made the file. Elsewhere the float32 kernels sum in another order
    # (an AVX-512 EPYC: 1.15e-6 relative on one u_p_aleatoric), so the bound is float32's ~10 ulp: 1e-5.
    for k in mk.KEYS:
        np.testing.assert_allclose(a[k], ref[k], rtol=1e-5, atol=1e-9, err_msg=k)
    assert a["mode_pose"].shape == (6, 1, 3) and np.all(a["mode_weight"] == 1.0) and np.all(a["top_mode"] == 0)
    np.testing.assert_array_equal(a["mode_pose"][:, 0], a["pose"])
    p = pred.predict_batch(imgs[:2], ranges[:2])[0]
    assert len(p.modes) == 1 and p.modes[0].weight == 1.0 and p.top_mode == 0
