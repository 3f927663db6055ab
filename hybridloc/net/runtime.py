"""Which runtime runs the network: ``torch`` (:class:`~hybridloc.net.predictor.Predictor`, the run's checkpoint)
or ``onnx`` (:class:`~hybridloc.net.onnx_predictor.OnnxPredictor`, the run's exported ``model.onnx``, no torch).

Both read the same run folder, so the gate (RUN/gate.json) and everything downstream are the same; the
ONNX file is written once by ``hybridloc export --run RUN --out RUN/model.onnx``. Importing this module
imports neither torch nor onnxruntime.
"""

from __future__ import annotations

from pathlib import Path

from hybridloc.errors import ConfigError

__all__ = ["RUNTIMES", "load_predictor"]

RUNTIMES = ("torch", "onnx")


def load_predictor(run_dir, runtime: str = "torch", mc_samples: int = 32, seed: int = 0):
    """The predictor of a trained run folder for ``runtime`` (one of :data:`RUNTIMES`), T = ``mc_samples``
    MC-dropout samples per frame, masks seeded by ``seed``. ConfigError for an unknown runtime;
    CheckpointError (naming the file and the export command) when ``onnx`` finds no RUN/model.onnx."""
    if runtime == "torch":
        from hybridloc.net.predictor import Predictor

        return Predictor.load(run_dir, mc_samples=mc_samples, seed=seed)
    if runtime == "onnx":
        from hybridloc.net.onnx_predictor import ONNX_FILE, OnnxPredictor

        return OnnxPredictor(Path(run_dir) / ONNX_FILE, mc_samples=mc_samples, seed=seed)
    raise ConfigError(f"network runtime must be one of {', '.join(RUNTIMES)}, got {runtime!r}")
