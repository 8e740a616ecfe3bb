"""What the paper says about its design and its optimization (the abstracts and §8), as
printed. The paper never optimizes its dimensions: it closes by saying its analysis lays
the foundation for that. Quotations are the exact text of the paper (including the
spaces its line breaks left inside words). Nothing here is a result of the package."""

from __future__ import annotations

from .mechanism import DIMENSIONS_PRINTED

__all__ = ["CLAIMS_PRINTED", "CLOSING_CLAIMS_PRINTED", "DESIGN_PRINTED"]

DESIGN_PRINTED = {k: DIMENSIONS_PRINTED[k] for k in ("l", "e1", "e2", "H", "joint_limit_deg")}
"""The one design the paper analyses ("designed link dimensions"): l, e1, e2, H [mm] and
the joint-angle limit [deg] (§3.1, §3.4, §6)."""

CLOSING_CLAIMS_PRINTED = {
    "abstract_en": "Finally, the LTI atlas shows that the PM with designed link dimensions is of "
                   "good force/motion transmissibility, which lays the foundation for the "
                   "optimization of the 2URR-2RRU PM.",
    "abstract_zh": "性能分析结果显示,该机构具有良好的力/运动传递性能,"
                   "可为2URR-2RRU 并 联机构优化提供理论基础。",
    "conclusion": "通 过对 2URR-2RRU 机构的 LTI 性能指标计算发现,"
                  "该 机构的力/运动传递性能优越区域大,"
                  "很好地说明了该 机构力/运动传递性能佳。",
}
"""The closing claims about the design and its transmission, quoted: the English abstract,
the Chinese abstract ("the analysis shows that the mechanism has good force/motion
transmission and can provide a theoretical basis for optimizing the 2URR-2RRU") and §8
("computing the LTI of the 2URR-2RRU shows that the region of superior force/motion
transmission is large, which shows well that its transmission is good")."""

CLAIMS_PRINTED = {
    "design-good-transmission": ("abstract",
                                 "the mechanism with the designed link dimensions has good "
                                 "force/motion transmissibility"),
    "large-good-region": ("§8", "the region of superior force/motion transmission is large"),
    "foundation-for-optimization": ("abstract",
                                    "the analysis lays the foundation for optimizing the "
                                    "2URR-2RRU"),
}
"""The claims of the design section the book checks: id -> (where, what the paper claims,
in a sentence close to its words). The verdicts are computed in
:mod:`urr2rru.errata.design`."""
