"""ONNX export with the MC-dropout heads intact (``hybridloc export --run RUN --out model.onnx``).

The exported graph is the predictor's cached-encoder sampler: the encoders run once on a batch of
N frames, then the masked dropout and both regression heads run for T keep-masks at once.

Graph inputs (all float32; one frame per call, N = 1; the number of samples ``T`` is dynamic):

* ``image`` (N, 3, h, w): RGB normalized as :func:`hybridloc.net.data.image_tensor` does
  (absent for a scan-only model);
* ``scan`` (N, 2, B): [range / range_max (0 if no return), valid] as
  :func:`hybridloc.net.data.scan_tensor` (absent for an image-only model);
* ``masks`` (T, N, Z): dropout keep-masks (1 = keep), e.g. Bernoulli(1 − p) draws.

Outputs (normalized units, leading dims (T, N)): ``p`` (T, N, 2), ``s_p`` (T, N), ``q`` (T, N, 2),
``s_q`` (T, N). :func:`hybridloc.net.mc_dropout.mc_moments` turns them into pose*, u_p, u_q; the
position scale and centre are stored as metadata properties ``position_scale`` and
``position_center_x/_y`` of the ONNX model (pose = p · scale + centre, u_p · scale²). The properties
``lidar`` and ``camera`` (the sensors' JSON) and ``image_width_px`` / ``image_height_px`` (the model input)
make the file complete for :class:`hybridloc.net.onnx_predictor.OnnxPredictor`, which runs it with
onnxruntime and NumPy only (no torch on the robot).

A mixture network (K = ``model.modes`` > 1) keeps all its modes: ``p`` (T, N, K, 2), ``s_p`` (T, N, K),
``q`` (T, N, K, 2), ``s_q`` (T, N, K) and a fifth output ``logits`` (T, N, K) (mode k = output slot k
in every sample); :func:`hybridloc.net.mc_dropout.mc_mixture_moments` turns them into per-mode
moments and weights. The metadata property ``modes`` holds K (absent from files exported before it:
K = 1). A K = 1 network exports the same graph as before.
"""

from __future__ import annotations

import json
from pathlib import Path

import torch
from torch import nn

from hybridloc.errors import CheckpointError, ConfigError
from hybridloc.net.model import FusionLocNet

__all__ = ["MCDropoutGraph", "export_onnx", "example_inputs"]


class MCDropoutGraph(nn.Module):
    """Encoders once, then T masked-dropout passes of the heads (exactly Predictor's sampler)."""

    def __init__(self, model: FusionLocNet):
        super().__init__()
        self.model = model.eval()
        self.eval()

    def output_names(self) -> list[str]:
        """Names of the graph outputs: p, s_p, q, s_q (and logits for K > 1)."""
        return ["p", "s_p", "q", "s_q"] + (["logits"] if self.model.modes > 1 else [])

    def forward(self, *inputs):
        *x, masks = inputs
        image = x.pop(0) if self.model.image_encoder is not None else None
        scan = x.pop(0) if self.model.scan_encoder is not None else None
        z = self.model.encode(image, scan)
        zz = z.unsqueeze(0).expand(masks.shape[0], -1, -1)
        return tuple(self.model.heads(self.model.dropout(zz, masks)))


def example_inputs(predictor, n: int = 2, t: int = 4, generator: torch.Generator | None = None) -> tuple:
    """Random inputs of the right shapes for ``predictor`` (for export and tests)."""
    mp = predictor.params.model
    g = generator or torch.Generator().manual_seed(0)
    ins = []
    if predictor.model.image_encoder is not None:
        ins.append(torch.randn(n, 3, mp.image_height_px, mp.image_width_px, generator=g))
    if predictor.model.scan_encoder is not None:
        b = predictor.lidar.num_beams
        ins.append(torch.stack([torch.rand(n, b, generator=g), torch.ones(n, b)], dim=1))
    ins.append(predictor.model.dropout.sample_mask((t, n, predictor.model.z_dim), g))
    return tuple(ins)


def export_onnx(run_dir, out, opset: int = 18) -> Path:
    """Export RUN's best checkpoint to ``out`` (ONNX, written atomically); returns the path."""
    try:
        import onnx
    except ImportError:
        raise ConfigError("ONNX export needs onnx: pip install 'hybridloc[onnx]'") from None
    from hybridloc.io_utils import atomic_path
    from hybridloc.net.predictor import Predictor

    pred = Predictor.load(run_dir, mc_samples=1)
    graph = MCDropoutGraph(pred.model)
    ins = example_inputs(pred, n=1)
    names = (["image"] if pred.model.image_encoder is not None else []) + (
        ["scan"] if pred.model.scan_encoder is not None else []) + ["masks"]
    # one frame per call (N = 1, as on the robot), T dynamic (torch.export; the encoders' adaptive
    # pooling needs static spatial shapes)
    out = Path(out)
    with atomic_path(out, ".onnx") as tmp:
        try:
            from torch.export import Dim

            shapes = {"inputs": tuple([None] * (len(ins) - 1) + [{0: Dim("T", min=1, max=4096)}])}
            torch.onnx.export(graph, ins, str(tmp), input_names=names, output_names=graph.output_names(),
                              dynamic_shapes=shapes, opset_version=opset, dynamo=True, verbose=False)
        except Exception as e:  # torch's exporter raises many types; name the run
            raise CheckpointError(f"{run_dir}: ONNX export failed ({type(e).__name__}: {e})") from None
        m = onnx.load(str(tmp))
        meta = {"hybridloc_mode": pred.mode, "position_scale": repr(pred.normalizer.scale),
                "position_center_x": repr(float(pred.normalizer.mean[0])),
                "position_center_y": repr(float(pred.normalizer.mean[1])),
                "dropout_p": repr(pred.model.dropout.p), "z_dim": str(pred.model.z_dim), "modes": str(pred.modes),
                "range_min_m": repr(pred.lidar.range_min_m), "range_max_m": repr(pred.lidar.range_max_m),
                # what a torch-free runtime needs besides the graph (hybridloc.net.onnx_predictor)
                "lidar": json.dumps(pred.lidar.to_dict()),
                "camera": json.dumps(pred.camera.to_dict() if pred.camera is not None else None),
                "image_width_px": str(pred.params.model.image_width_px),
                "image_height_px": str(pred.params.model.image_height_px)}
        for k, v in meta.items():
            p = m.metadata_props.add()
            p.key, p.value = k, v
        onnx.checker.check_model(m)
        onnx.save(m, str(tmp))
    return out
