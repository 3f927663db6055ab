"""``hybridloc export``: the trained network to ONNX, MC-dropout heads intact."""

from __future__ import annotations


def register(sub) -> None:
    p = sub.add_parser("export", help="export a trained run to ONNX (MC-dropout heads intact)",
                       description="Export RUN/best.pt to ONNX. Inputs: image, scan (preprocessed) and dropout "
                                   "keep-masks (T, N, Z); outputs the T samples of p, s_p, q, s_q (per mode, plus "
                                   "the mixture logits, for a K > 1 network). See hybridloc.net.export for the exact "
                                   "layout.")
    p.add_argument("--run", required=True, help="trained run folder")
    p.add_argument("--out", default=None, help="output .onnx file (default: RUN/model.onnx, where 'replay --runtime "
                                                "onnx' and HybridLocalizer.from_config(runtime='onnx') look for it)")
    p.add_argument("--opset", type=int, default=18,
                   help="ONNX opset (18: the lowest that torch's exporter writes without a conversion)")
    p.set_defaults(func=cmd_export)


def cmd_export(args) -> int:
    from pathlib import Path

    from hybridloc.net.export import export_onnx
    from hybridloc.net.onnx_predictor import ONNX_FILE

    print(export_onnx(args.run, args.out or Path(args.run) / ONNX_FILE, args.opset))
    return 0
