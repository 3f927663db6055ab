"""hybridloc bench hybrid: the latency rows and the per-stage step counts it prints."""

from hybridloc.apps.demo import demo_sequence, shipped_model
from hybridloc.bench import hybrid
from hybridloc.cli.main import main as cli_main


def test_bench_hybrid_rows_and_printed_counts(tmp_path, capsys):
    seq = demo_sequence(tmp_path / "demo", seed=0, frames=40, progress=False)
    rows = hybrid.bench(shipped_model(), seq, [300], steps=20, mc_samples=4, runtime="torch")
    (n, med, p95, stages), = rows
    assert n == 300 and 0 < med <= p95
    assert stages["total_ms"][1] == 20  # 25 steps, the first 5 are the warm-up
    for key in ("network_ms", "filter_ms", "lost_check_ms"):  # every step
        assert stages[key][1] == 20 and stages[key][0] > 0
    for key in ("filter.motion", "filter.scan", "filter.estimate"):  # every filter update (the robot moved)
        assert 15 <= stages[key][1] <= 20
    assert stages["move_ms"][1] >= 3  # resample-move on the 8 steps after the start, 5 of them in the warm-up
    assert all(0 < c <= 20 for _, c in stages.values())
    assert cli_main(["bench", "hybrid", "--particles", "300", "--steps", "12", "--mc-samples", "4",
                     "--sequence", str(seq)]) == 0
    out = capsys.readouterr().out
    assert "N=   300 beams=180 T=4 torch: step median" in out
    assert "breakdown (median ms over the steps that ran the stage, of 12): network_ms=" in out
