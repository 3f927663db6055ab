"""The one numeric-row reader behind TUM and ``.relations`` files."""

import numpy as np
import pytest

from hybridloc.errors import LogFormatError
from hybridloc.formats.textrows import numeric_rows, read_text_file


def test_rows_comments_commas_and_empty():
    a = numeric_rows("f.txt", "# c\n1 2 3\n\n4,5,6\n", "a b c", commas=True)
    assert np.array_equal(a, [[1, 2, 3], [4, 5, 6]]) and a.dtype == np.float64
    assert numeric_rows("f.txt", "# only a comment\n", "a b c").shape == (0, 3)


@pytest.mark.parametrize("text, msg", [
    ("1 2 3\n1 2\n", r"f.txt:2: expected 3 fields 'a b c', got 2$"),
    ("1 2 3\n1 2", r"f.txt:2: expected 3 fields 'a b c', got 2 \(truncated last line\)"),
    ("1,2,3\n", r"f.txt:1: expected 3 fields .* got 1"),  # commas only split when asked
    ("1 x 3\n", r"f.txt:1: a field is not a number: '1 x 3'"),
    ("1 inf 3\n", r"f.txt:1: non-finite value"),
    ("1 2 0\n", r"f.txt:1: third is zero"),
])
def test_faults_name_the_line(text, msg):
    with pytest.raises(LogFormatError, match=msg):
        numeric_rows("f.txt", text, "a b c", check=lambda v: "third is zero" if v[2] == 0 else None)


def test_read_text_file_missing_and_binary(tmp_path):
    with pytest.raises(LogFormatError, match="nope.tum: TUM trajectory not found"):
        read_text_file(tmp_path / "nope.tum", "TUM trajectory")
    (tmp_path / "b.tum").write_bytes(b"\xff\xfe\x00\x80")
    with pytest.raises(LogFormatError, match="not a text TUM trajectory file"):
        read_text_file(tmp_path / "b.tum", "TUM trajectory")
