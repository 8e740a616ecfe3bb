"""How numbers read in the book: hand cases."""

import numpy as np

from urr2rru.formatting import format_small
from urr2rru.formatting import pose_text
from urr2rru.formatting import rounded
from urr2rru.formatting import signed


def test_signed_uses_a_typographic_minus():
    assert signed(-15.2) == "\u221215"
    assert signed(10.4) == "10"
    assert signed(-0.4) == "0"  # rounds to zero: no sign
    assert signed(-1.25, 1) == "\u22121.2"


def test_pose_text():
    assert pose_text(np.radians(10), np.radians(-15), 560.0) == "β = 10°, γ = −15°, z0 = 560 mm"


def test_round_off_is_not_shown():
    assert format_small(3e-13) == "< 1e-09"
    assert format_small(0.01234) == "0.0123"
    assert str(rounded(-1e-7)) == "0.0"
