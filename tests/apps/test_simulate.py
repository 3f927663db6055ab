"""The simulate job: one sequence of the small restaurant preset, its summary line and preview figures."""

from hybridloc.apps.simulate import simulate


def test_simulate_one_sequence_with_previews(tmp_path):
    rep = simulate("restaurant", "small", seed=0, out=tmp_path / "ds", progress=False, only=1)
    assert len(rep.plans) == 1 and rep.out == tmp_path / "ds"
    n = rep.plans[0].n_frames
    assert rep.summary_line().startswith(f"{rep.out}: 1 sequences, {n} frames")
    assert [p.name for p in rep.previews] == ["trajectories.png", "samples.png"]
    assert all(p.stat().st_size > 1000 for p in rep.previews)
    again = simulate("restaurant", "small", seed=0, out=tmp_path / "ds2", progress=False, only=1, previews=False)
    assert again.previews == [] and not (again.out / "samples.png").exists()
