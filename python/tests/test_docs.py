"""Every python block of docs/PYTHON.md runs as printed (from the repository's root)."""
import re

import pytest

from support import ROOT

BLOCKS = re.findall(r"```python\n(.*?)```", (ROOT / "docs" / "PYTHON.md").read_text(), re.S)


def test_the_page_has_examples():
    assert len(BLOCKS) >= 4


@pytest.mark.parametrize("i", range(len(BLOCKS)))
def test_python_block_of_the_docs_runs(i, monkeypatch):
    monkeypatch.chdir(ROOT)
    exec(compile(BLOCKS[i], f"docs/PYTHON.md block {i + 1}", "exec"), {})
