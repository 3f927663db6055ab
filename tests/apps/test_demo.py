"""The demo's printed text and the shipped model's location (the demo itself runs in tests/apps/test_replay.py's
fixtures through the same replay)."""

from pathlib import Path

from hybridloc.apps.demo import DemoReport, shipped_model


class _Replay:
    out = Path("reports/demo")

    def summary_text(self):
        return "method hybrid: 480 steps"


def test_demo_text_is_the_three_parts_in_order():
    lines = DemoReport(_Replay(), 11.4, 3).text.splitlines()
    assert lines[0] == "hybridloc demo: restaurant, shipped small network, hybrid method, 3 kidnaps (11 s)"
    assert lines[1] == "method hybrid: 480 steps"
    assert lines[2].startswith(f"report: {Path('reports/demo').resolve()}  (trajectory.png")


def test_shipped_model_is_a_run_folder():
    m = shipped_model()
    assert (m / "best.pt").is_file() and (m / "gate.json").is_file() and m.name == "restaurant_small"
