"""What the paper printed about the mechanism itself: §1 and the front matter (title,
abstracts, citation), and the dimensions it uses, as printed.

Nothing here is a result of this package.
"""

from __future__ import annotations

__all__ = ["DIMENSIONS_PRINTED"]

DIMENSIONS_PRINTED = {"l": 400.0, "e1": 250.0, "e2": 400.0, "H": 50.0, "joint_limit_deg": 50.0}
"""The dimensions of the paper's mechanism [mm, deg], printed under Table 1 (§3.3: l, e1,
e2), in §6 (1) (l = 400 mm), above eq 37 (e1, e2, H = 50 mm) and under eq 36
(theta_Timax = 50 deg). :data:`urr2rru.geometry.PAPER_DESIGN` is built from it."""
