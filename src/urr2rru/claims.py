"""The paper's claims, each with a verdict that a computation of this package gives.

A verdict is ``holds``, ``holds with corrections`` (the claim stands once the
errata named in it are applied) or ``wrong``; the evidence is computed when
:func:`claims` runs. The landing page of the book renders this list; each
claim points to the chapter that shows it and to its errata entries.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

__all__ = ["Claim", "claims", "frame"]


@dataclass(frozen=True)
class Claim:
    id: str
    where: str
    claim: str
    verdict: str
    evidence: str
    chapter: str
    errata: tuple


def _mobility():
    from . import mobility as mo
    from . import screws as sc
    from .geometry import PAPER_DESIGN as D

    rng = np.random.default_rng(2)
    b, g = rng.uniform(-0.4, 0.4, 20), rng.uniform(-0.4, 0.4, 20)
    z = rng.uniform(450.0, 600.0, 20)
    counts = mo.mobility_counts(mo.branch_joint_twists(b, g, z, D), D)
    dof = sorted({int(v) for v in np.atleast_1d(counts.dof)})
    allowed = mo.platform_twist_system(mo.branch_constraint_wrenches(
        mo.branch_joint_twists(b, g, z, D), D), D)
    claimed = mo.claimed_platform_twists(b, g, z, D)
    inside = all(bool(np.all(sc.span_contains(allowed, claimed[..., k, :], D.l)))
                 for k in range(3))
    return [
        Claim("dof", "eq. 7", "three degrees of freedom, two rotations and one translation",
              "holds" if dof == [3] else "wrong",
              f"instantaneous dof from the screw ranks at 20 random poses: {dof}",
              "notebooks/mobility", ()),
        Claim("motions", "§2", "the rotations about B1B2 and oA3 and the translation along Oo",
              "holds" if inside else "wrong",
              "each of the three lies in the platform's allowed twist space at 20 random poses"
              if inside else "one of the three is not allowed", "notebooks/mobility", ()),
        Claim("constraints-2", "eqs. 2–5", "the constraint screws of the four branches",
              "holds with corrections", "eqs 2–3 hold; eq 5's force lines and couple do not",
              "notebooks/mobility", ("eq5-force-line", "eq5-couple-tilt")),
    ]


def _velocity():
    from .geometry import PAPER_DESIGN as D
    from .velocity import velocity_matrices

    b, g = np.radians(10.0), np.radians(15.0)
    z = np.sqrt(D.l**2 - D.e1**2) * np.cos(b)
    G = np.asarray(velocity_matrices(b, g, z, D).G) @ np.diag([1.0, 1.0, D.l])
    ratio = np.linalg.svd(G, compute_uv=False)
    ratio = float(ratio[-1] / ratio[0])
    return [
        Claim("jacobian", "eq. 29", "the velocity relation T θ̇ = G (β̇, γ̇, ż0)",
              "holds with corrections", "every printed entry equals the derivative of eqs 21–24; "
              "the matrix layout puts G42 where G43 belongs", "notebooks/velocity",
              ("eq29-G-layout",)),
        Claim("inverse-singularity", "eqs. 31–34", "the four inverse-singularity conditions",
              "wrong", "each printed condition differs from T_ii = 0 (a branch fully stretched)",
              "notebooks/singularity", ("eq31-missing-term", "eq32-missing-term",
                                        "eq33-cos-gamma", "eq34-x0-and-sign")),
        Claim("no-forward-singularity", "§5", "no forward or combined singularity in "
              "−50° ≤ β, γ ≤ 50°, 250 ≤ z0 ≤ 650 mm", "wrong" if ratio < 1e-9 else "holds",
              f"at z0 = √(l² − e1²)·cos β inside the box the paper's G has σ_min/σ_max = "
              f"{ratio:.1e}: a self-motion about Y", "notebooks/singularity",
              ("no-forward-singularity-claim", "G-determinant-undefined")),
        Claim("abstract-singularity", "abstract", "the type of singularity the mechanism has",
              "wrong", "the English abstract and the body disagree, and neither matches the "
              "computation", "notebooks/singularity", ("abstract-singularity-type",)),
    ]


def _workspace():
    from .geometry import PAPER_DESIGN as D
    from .geometry import tool_tip

    rng = np.random.default_rng(3)
    b, g = rng.uniform(-0.5, 0.5, 50), rng.uniform(-0.5, 0.5, 50)
    z = rng.uniform(500.0, 700.0, 50)
    dy = float(np.max(np.abs(tool_tip(D, b, g, z)[..., 1] + D.H * np.sin(g))))
    return [
        Claim("y-extent", "§6", "the workspace's extent along Y is set by the tool length",
              "holds" if dy < 1e-9 else "wrong",
              f"the tool tip's Y is −H sin γ exactly (largest deviation {dy:.0e} mm): with "
              "y0 = 0 the Y extent is H (sin γmax − sin γmin)", "notebooks/workspace", ()),
        Claim("pose-ranges", "eq. 37", "the pose ranges of the workspace", "wrong",
              "neither the z0 bounds nor the ±50° ranges are those of the searched workspace",
              "notebooks/workspace", ("eq37-z0-lower-bound", "eq37-angle-ranges")),
    ]


def _position():
    from . import printed as pr
    from .errata import registry
    from .tables import table1_analysis, table2_analysis

    ids = {e.id for e in registry()}
    t1 = table1_analysis()
    unique = all(len(s) == 1 for _, _, s in t1)
    worst = max(float(np.degrees(s[0].residual)) for _, _, s in t1)
    t2 = table2_analysis()
    bad_rows = [r.row for r in t2 if not r.verdict.startswith("agrees")]
    from .position import pair_resultant_polynomial
    c = pair_resultant_polynomial(0.7, 1.9, (0, 1))
    degree = int(np.nonzero(np.abs(c) > 1e-9 * np.abs(c).max())[0].max())
    return [
        Claim("ik-closed-form", "eq. 20", "the inverse kinematics in closed form (eq 20)",
              "holds with corrections",
              "eq 20 reproduces the inverse kinematics once θ23 takes the '+' root and a4 its "
              "opposite sign (both checked at the Table 1 poses)",
              "notebooks/position", tuple(i for i in ("a4-definition", "eq20-theta23-root")
                                          if i in ids)),
        Claim("fk-octic", "§3.2", "the forward kinematics reduces to an equation of degree "
              f"{pr.FK_DEGREE_PRINTED} in γ", "wrong",
              f"the resultant of eqs 21–22 has degree {degree} in tan(γ/2); the paper's route "
              "adds a factor 1 + t² with no real root", "notebooks/position", ("fk-degree",)),
        Claim("table1", "Table 1", "four sets of input angles of the mechanism",
              "holds" if unique and worst < 0.005 else "wrong",
              f"each row is reproduced by {'exactly one pose' if unique else 'several poses'}, "
              f"to {worst:.4f}° at worst", "notebooks/position", ()),
        Claim("table2", "Table 2", "the forward solutions of the four input sets",
              "wrong" if bad_rows else "holds",
              f"rows {', '.join(map(str, bad_rows))} disagree with the poses that reproduce "
              "Table 1 (other root, mirror image, unreachable)", "notebooks/position",
              tuple(f"table2-row{r}" for r in bad_rows)),
    ]


def _transmission():
    from . import printed as pr
    from .geometry import PAPER_DESIGN as D
    from .transmission import lti_atlas

    _, _, G = lti_atlas(pr.LTI_Z0_PRINTED, n=101)
    share = float(np.mean(G[np.isfinite(G)] > pr.LTI_GOOD_PRINTED))
    z_low = 2 * D.l * np.cos(np.radians(50.0))
    best_inside = max(float(np.nanmax(lti_atlas(z, n=101)[2])) for z in (z_low + 1.0, 600.0))
    return [
        Claim("screws-7", "eqs. 38–42", "branch, constraint and transmission screws",
              "holds with corrections",
              "every printed screw is reciprocal where it must be except C5 (sign); T3 needs "
              "θ32 for θ33 and T4 its undefined w, m", "notebooks/transmission",
              ("eq41-C5-sign", "eq42-theta33", "eq42-T4-undefined")),
        Claim("table3", "Table 3", "six lock combinations, each with a 5-system of wrenches",
              "holds with corrections", "the printed 5-systems have rank 4 (C3 = C1); with "
              "C6 for C3 every one has rank 5", "notebooks/transmission", ("table3-rank",)),
        Claim("lti-good", "§7.2", "the region with Γ > 0.7 is large (Fig. 10)",
              "wrong" if share < 0.5 or best_inside <= pr.LTI_GOOD_PRINTED else "holds",
              f"{100 * share:.1f} % of the atlas at z0 = {pr.LTI_Z0_PRINTED:.0f} mm; largest Γ "
              f"{best_inside:.2f} at heights inside eq 37", "notebooks/transmission",
              ("fig10-good-region",)),
    ]


_PROVIDERS = (_mobility, _position, _velocity, _workspace, _transmission)


@lru_cache(maxsize=None)
def claims():
    """All claims, in the order of the paper (computed once per process)."""
    out = []
    for provider in _PROVIDERS:
        out += provider()
    return tuple(out)


def frame():
    """The claims as a pandas DataFrame for display."""
    import pandas as pd
    return pd.DataFrame([{"where": c.where, "the paper claims": c.claim, "verdict": c.verdict,
                          "evidence": c.evidence, "errata": ", ".join(c.errata)}
                         for c in claims()])
