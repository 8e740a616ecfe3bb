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


def test_cjk_joined_drops_only_the_spaces_between_chinese_characters():
    from urr2rru.formatting import cjk_joined
    from urr2rru.paper.design import CLOSING_CLAIMS_PRINTED
    assert cjk_joined("通 过对 2URR-2RRU 机构的 LTI 性能") == "通过对 2URR-2RRU 机构的 LTI 性能"
    assert cjk_joined("该 机构力/运动\n传递,该机构") == "该机构力/运动传递,该机构"
    assert cjk_joined("a b") == "a b"
    joined = cjk_joined(CLOSING_CLAIMS_PRINTED["conclusion"])
    assert "该 机构" in CLOSING_CLAIMS_PRINTED["conclusion"]
    assert "该 机构" not in joined
    assert joined.replace(" ", "") == CLOSING_CLAIMS_PRINTED["conclusion"].replace(" ", "")
