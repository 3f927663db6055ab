"""The README's Quickstart and .ci/run must not drift apart."""

import re
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def quickstart_commands():
    text = (REPO / "README.md").read_text()
    block = re.search(r"## Quickstart\s+```bash\n(.*?)```", text, re.S)
    assert block, "README has no Quickstart bash block"
    return [line for line in block.group(1).splitlines() if line.strip()]


def test_quickstart_has_exactly_three_commands_and_ci_runs_setup_and_tests():
    cmds = quickstart_commands()
    assert len(cmds) == 3
    ci = (REPO / ".ci" / "run").read_text().splitlines()
    assert cmds[0] in ci, "CI must run the README's set-up command verbatim"
    assert cmds[2] in ci, "CI must run the README's test command verbatim"
    assert "torch==2.13.0" in cmds[0].split("-e")[0], "CPU torch must be installed before the project"
