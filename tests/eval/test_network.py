"""The network evaluation's Markdown on a literal Table 2 (the evaluation itself: tests/net/test_cli.py)."""

import numpy as np

from hybridloc.eval import metrics as M
from hybridloc.eval.network import table2_markdown


def test_table2_markdown_rows():
    pe = np.array([0.1, 0.2, 0.3, 0.4, 5.0])
    u = np.array([1.0, 2.0, 3.0, 4.0, 10.0])
    t = M.table2(pe, pe * 10, u, u, {100: np.inf, 80: 4.0}, {100: np.inf, 80: 4.0})
    lines = table2_markdown(t).splitlines()
    assert lines[0] == "| | | 100% th. | 80% th. |"
    assert "| Position (m) | Min | 0.100 | 0.100 |" in lines
    assert "|  | **Mean** | 1.200 | 0.250 |" in lines and "|  | **Mean** | 12.000 | 2.500 |" in lines
    assert lines.count("| | kept | 5 (100%) | 4 (80%) |") == 2
    assert lines[-1] == "| Joint gate | pos. mean (m) | 1.200 (5) | 0.250 (4) |"
