"""``hybridloc train --restarts N``: several seeds, the one validation ranks best kept (hybridloc.net.restarts)."""

import csv
import json

from hybridloc.cli.main import main
from hybridloc.net.restarts import choose_restart


def test_the_lowest_criterion_wins_and_a_run_that_never_validated_never_does():
    runs = [{"criterion": 2.0}, {"criterion": None}, {"criterion": 1.5}, {"criterion": 1.5}]
    assert choose_restart(runs) == 2
    assert choose_restart([{"criterion": None}, {"criterion": 3.0}]) == 1
    assert choose_restart([{"criterion": None}]) == 0


def test_train_keeps_the_seed_with_the_best_validation_figure(room_dataset, tmp_path, tiny_config, capsys):
    data = room_dataset(16)
    cfg = tiny_config("scan", epochs=2)
    run = tmp_path / "run"
    assert main(["train", "--data", str(data), "--config", str(cfg), "--out", str(run), "--quiet",
                 "--restarts", "3", "--seed", "4"]) == 0
    rep = json.loads((run / "restarts.json").read_text())
    assert [r["seed"] for r in rep["runs"]] == [4, 5, 6] and rep["select_by"] == "val_loss"
    for r in rep["runs"]:  # each figure is the best counted epoch of that seed's own log
        rows = list(csv.DictReader(open(run / r["folder"] / "train_log.csv")))
        assert r["criterion"] == min(float(x["val_loss"]) for x in rows if x["use_variance"] == "1")
    crit = [r["criterion"] for r in rep["runs"]]
    assert len(set(crit)) == 3  # the seeds differ
    kept = rep["runs"][crit.index(min(crit))]
    assert rep["chosen_seed"] == kept["seed"]
    for f in ("best.pt", "last.pt", "gate.json", "train_log.csv", "config.yaml"):
        assert (run / f).read_bytes() == (run / kept["folder"] / f).read_bytes(), f
    out = capsys.readouterr().out
    assert f"seed {kept['seed']}: val val_loss" in out and "<- kept" in out
    assert main(["train", "--data", str(data), "--config", str(cfg), "--out", str(run), "--restarts", "2",
                 "--resume"]) == 1
    assert "--resume continues one run" in capsys.readouterr().err
    assert main(["train", "--data", str(data), "--config", str(cfg), "--out", str(run), "--restarts", "0"]) == 1
