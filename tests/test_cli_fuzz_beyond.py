"""The CLI fuzz's families of the commands beyond the paper's sections
(``tools/fuzz/beyond.py``: statics' load options, the optimizer's options), seeded and run
in process, each judged by the fuzz's contract (``tools/fuzz/oracles.py``): one line on
stderr at an error, strict JSON, the expected exit status. ``URR2RRU_FUZZ_EXAMPLES`` sets
their number (default 40 statics and 8 optimize command lines)."""

from __future__ import annotations

import os
import random
import sys
from pathlib import Path

import pytest

import cli_harness as H

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))
from fuzz.beyond import optimize_cases  # noqa: E402
from fuzz.beyond import statics_load_cases  # noqa: E402
from fuzz.cases import generate  # noqa: E402
from fuzz.oracles import judge_case  # noqa: E402

EXAMPLES = int(os.environ.get("URR2RRU_FUZZ_EXAMPLES", "40"))


def _failures(cases):
    failures = []
    for c in cases:
        outcome = H.run_main(c["argv"], timeout=120, stdout=c["stdout"])
        found = judge_case(c, outcome, lambda argv: H.run_main(argv, timeout=120))
        if found:
            failures.append((c["argv"], found, outcome.stderr[:200]))
    return failures


def test_generate_covers_every_subcommand():
    """The deterministic fuzz has command lines for every subcommand of the CLI."""
    from urr2rru.cli import parser
    sub = next(a for a in parser()._actions if a.dest == "command")
    names = {c["argv"][0] for c in generate(12, 400) if c["argv"]}
    assert set(sub.choices) <= names, sorted(set(sub.choices) - names)


@pytest.mark.parametrize(("make", "n"), [
    (statics_load_cases, EXAMPLES), (optimize_cases, max(8, EXAMPLES // 5)),
], ids=["statics", "optimize"])
def test_beyond_families_keep_the_contract(make, n):
    cases = make(random.Random(31), n)
    assert len(cases) == n
    assert any(c["expect"] == "error" for c in cases)
    assert any(c["expect"] == "ok" for c in cases)
    failures = _failures(cases)
    assert not failures, failures[:5]
