import sys
from pathlib import Path

import numpy as np
import pytest

# the book's own code (tools/bookdata.py) is importable by the tests
sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))

from urr2rru.geometry import PAPER_DESIGN


@pytest.fixture
def design():
    return PAPER_DESIGN


@pytest.fixture
def rng():
    return np.random.default_rng(20181)
