"""The Python examples of the README and of the guide's first Python block run as written
(from the repository's root, where their paths are)."""

import os
import re

import pytest

from test_decomp import ROOT


def blocks(path):
    return re.findall(r"```python\n(.*?)```", (ROOT / path).read_text(), re.S)


@pytest.mark.parametrize("path, index", [("README.md", 0), ("docs/guide/src/python.md", 0)])
def test_a_documented_example_runs(path, index, monkeypatch):
    pytest.importorskip("pandas")
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    monkeypatch.chdir(ROOT)
    exec(compile(blocks(path)[index], f"{path} python block {index}", "exec"), {})
    assert os.getcwd() == str(ROOT)
