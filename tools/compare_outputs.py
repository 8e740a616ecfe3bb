"""Compare the outputs of two executions of the chapters: same numbers, same figures.

    python tools/compare_outputs.py DIR_A DIR_B

DIR_A and DIR_B hold executed notebooks with the same names (e.g. ``notebooks``
and ``book/_build/jupyter_execute/notebooks``, or two copies of the latter from
two clean builds, see ``make determinism``). For every notebook present in
both, cell by cell and output by output:

- text (streams, ``text/plain``, ``text/markdown``, ``text/html``, ``text/latex``,
  error tracebacks) must be equal after the substitutions of
  ``tools/nbval_sanitize.cfg`` -- the one list of what may differ from run to
  run (object addresses, the git commit and the execution time of the
  provenance page);
- every ``image/png`` must decode to the same pixels (RGBA arrays equal
  exactly); identical bytes are reported too.

Execution counts and metadata (timings) are ignored. Exit status 1 and a list
of the differences if there is any, else 0.
"""

from __future__ import annotations

import base64
import configparser
import io
import json
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
SANITIZE = ROOT / "tools" / "nbval_sanitize.cfg"
TEXT_TYPES = ("text/plain", "text/markdown", "text/html", "text/latex")


def sanitizers(path=SANITIZE):
    """(compiled regex, replacement) pairs of the nbval sanitize file."""
    cfg = configparser.ConfigParser(interpolation=None)
    cfg.read(path)
    return [(re.compile(cfg[s]["regex"]), cfg[s]["replace"]) for s in cfg.sections()]


def _clean(text, rules):
    if isinstance(text, list):
        text = "".join(text)
    for regex, replace in rules:
        text = regex.sub(replace, text)
    return text


def _pixels(data):
    import matplotlib.image as mpimg
    return mpimg.imread(io.BytesIO(base64.b64decode(data)), format="png")


def _outputs(cell, rules):
    """The comparable content of a cell's outputs: [(kind, value)]."""
    out = []
    for o in cell.get("outputs", []):
        kind = o["output_type"]
        if kind == "stream":
            out.append((f"stream:{o['name']}", _clean(o["text"], rules)))
        elif kind == "error":
            out.append(("error", _clean("\n".join(o["traceback"]), rules)))
        else:
            for mime, value in sorted(o.get("data", {}).items()):
                if mime in TEXT_TYPES:
                    out.append((mime, _clean(value, rules)))
                elif mime == "image/png":
                    out.append((mime, value if isinstance(value, str) else "".join(value)))
                # other types (widgets, javascript) are not produced by the chapters
    return out


def compare_notebook(a, b, rules=None):
    """Differences between two executed notebooks (paths): list of strings.

    Also returns, as a second value, counts of what was compared:
    {"cells", "texts", "images", "images_same_bytes"}.
    """
    rules = sanitizers() if rules is None else rules
    na, nb = (json.loads(Path(p).read_text()) for p in (a, b))
    ca = [c for c in na["cells"] if c["cell_type"] == "code"]
    cb = [c for c in nb["cells"] if c["cell_type"] == "code"]
    diffs, counts = [], {"cells": 0, "texts": 0, "images": 0, "images_same_bytes": 0}
    if len(ca) != len(cb):
        return [f"{Path(a).name}: {len(ca)} code cells vs {len(cb)}"], counts
    for i, (x, y) in enumerate(zip(ca, cb)):
        counts["cells"] += 1
        ox, oy = _outputs(x, rules), _outputs(y, rules)
        where = f"{Path(a).name} code cell {i + 1}"
        if [k for k, _ in ox] != [k for k, _ in oy]:
            diffs.append(f"{where}: outputs {[k for k, _ in ox]} vs {[k for k, _ in oy]}")
            continue
        for (kind, u), (_, v) in zip(ox, oy):
            if kind != "image/png":
                counts["texts"] += 1
                if u != v:
                    diffs.append(f"{where}: {kind} differs: {_first_difference(u, v)}")
                continue
            counts["images"] += 1
            if u == v:
                counts["images_same_bytes"] += 1
                continue
            pu, pv = _pixels(u), _pixels(v)
            if pu.shape != pv.shape or (pu != pv).any():
                size = "same size" if pu.shape == pv.shape else f"{pu.shape} vs {pv.shape}"
                diffs.append(f"{where}: image pixels differ ({size})")
    return diffs, counts


def _first_difference(u, v):
    i = next((k for k, (p, q) in enumerate(zip(u, v)) if p != q), min(len(u), len(v)))
    return f"at char {i}: {u[max(0, i - 40):i + 40]!r} vs {v[max(0, i - 40):i + 40]!r}"


def compare_dirs(dir_a, dir_b):
    """Compare every notebook of dir_a that dir_b also has. (diffs, counts, names)."""
    rules = sanitizers()
    names = sorted(p.name for p in Path(dir_a).glob("*.ipynb") if (Path(dir_b) / p.name).is_file())
    diffs, total = [], {}
    for name in names:
        d, c = compare_notebook(Path(dir_a) / name, Path(dir_b) / name, rules)
        diffs += d
        for k, v in c.items():
            total[k] = total.get(k, 0) + v
    return diffs, total, names


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 2:
        print("usage: compare_outputs.py DIR_A DIR_B", file=sys.stderr)
        return 2
    diffs, counts, names = compare_dirs(*argv)
    if not names:
        print(f"compare_outputs: no notebook in both {argv[0]} and {argv[1]}", file=sys.stderr)
        return 2
    print(f"compared {len(names)} notebooks: {counts.get('cells', 0)} code cells, "
          f"{counts.get('texts', 0)} text outputs, {counts.get('images', 0)} images "
          f"({counts.get('images_same_bytes', 0)} byte-identical)")
    for d in diffs:
        print("DIFF", d)
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
