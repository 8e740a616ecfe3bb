"""Rebuild determinism: two independent executions of the chapters agree.

The stored notebooks (notebooks/*.ipynb, executed by `make notebooks` in their
own kernels) and the book build's fresh execution of the same sources
(book/_build/jupyter_execute/notebooks) must give the same text outputs -- every
number -- after the substitutions of tools/nbval_sanitize.cfg (object addresses,
the provenance page's commit and time: the only allowed differences), and the
same figures, pixel for pixel. Unlike nbval this compares images too.
`make determinism` runs the same comparison between two clean book builds.

Runs after `make book` (in `make book-offline`); skipped when the book is not built.
"""

import importlib.util
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EXECUTED = ROOT / "book" / "_build" / "jupyter_execute" / "notebooks"

spec = importlib.util.spec_from_file_location("compare_outputs",
                                              ROOT / "tools" / "compare_outputs.py")
compare_outputs = importlib.util.module_from_spec(spec)
spec.loader.exec_module(compare_outputs)

pytestmark = pytest.mark.skipif(not EXECUTED.is_dir(), reason="book not built")


def test_book_execution_equals_stored_notebooks():
    diffs, counts, names = compare_outputs.compare_dirs(ROOT / "notebooks", EXECUTED)
    stored = sorted(p.name for p in (ROOT / "notebooks").glob("*.ipynb"))
    assert names == stored, "the book did not execute every stored notebook"
    assert counts["images"] > 0
    assert counts["texts"] > 0
    assert not diffs, "\n".join(diffs[:20])


def test_comparison_detects_a_changed_number(tmp_path):
    """The comparison can fail: one digit changed in a copy's output is reported."""
    import json
    import re
    src = ROOT / "notebooks" / "position.ipynb"
    nb = json.loads(src.read_text())
    for cell in nb["cells"]:
        for out in cell.get("outputs", []):
            lines = out.get("data", {}).get("text/plain") or out.get("text") or []
            for k, line in enumerate(lines):
                if re.search(r"\d", line):
                    lines[k] = re.sub(r"\d", lambda m: str((int(m[0]) + 1) % 10), line, count=1)
                    break
            else:
                continue
            break
        else:
            continue
        break
    (tmp_path / "position.ipynb").write_text(json.dumps(nb))
    diffs, _ = compare_outputs.compare_notebook(src, tmp_path / "position.ipynb")
    assert len(diffs) == 1
    assert "differs" in diffs[0]
