import numpy as np
import pytest

from urr2rru.geometry import PAPER_DESIGN


@pytest.fixture
def design():
    return PAPER_DESIGN


@pytest.fixture
def rng():
    return np.random.default_rng(20181)
