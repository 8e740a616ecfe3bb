"""The errata registry: every error of the paper found by computation.

Each entry names where the error is (``where``: ``eq. N``, ``eqs. N–M``,
``Table N``, ``Fig. N``, ``§N.M`` or ``abstract``), what was printed, the
correction, the evidence, and the test that fails on the printed version and
passes on the corrected one. The evidence is computed when the registry is
built (:func:`registry`), never typed in.
"""

from __future__ import annotations

import ast
import re
from dataclasses import asdict, dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np

__all__ = ["Erratum", "registry", "records", "WHERE_PATTERN", "anchor", "chapter_of", "markdown",
           "index_markdown", "section_order", "backing_test_source"]

WHERE_PATTERN = re.compile(r"^(eq\. \d+|eqs\. \d+–\d+|Table \d+|Fig\. \d+|§\d+(\.\d+)?|abstract)$")


@dataclass(frozen=True)
class Erratum:
    """One error of the paper.

    ``printed`` and ``corrected`` are LaTeX (math mode) or plain text;
    ``test`` is a pytest node id relative to the repository root.
    """

    id: str
    where: str
    section: str
    title: str
    printed: str
    corrected: str
    evidence: str
    test: str


def _e(*args):
    return Erratum(*args)


def _deg(x):
    return ", ".join(f"{v:.2f}°" for v in np.atleast_1d(x))


def _position_errata():
    from . import printed as pr
    from .geometry import PAPER_DESIGN as D
    from .position import inverse_kinematics, pair_resultant_polynomial
    from .tables import table1_analysis, table2_analysis

    t1 = table1_analysis()
    poses = [(s[0].beta, s[0].gamma, s[0].z0) for _, _, s in t1]
    inputs = np.array([row for _, row, _ in t1])
    b, g, z = (np.array(v) for v in zip(*poses))
    eq20 = np.degrees(pr.inverse_kinematics_printed(b, g, z))
    a4_corr = D.e2 - D.e1 * np.cos(b) - z * np.tan(b)
    eq20_a4 = np.degrees(pr.inverse_kinematics_printed(b, g, z, a4=a4_corr))
    ik = inverse_kinematics(b, g, z)
    out = []

    # eq 12: R2
    sol = inverse_kinematics(b[0], g[0], z[0])
    th21, th22 = sol.base_u[1], sol.proximal[1]
    loc = np.array([0.0, D.l * np.cos(th22) + D.l * np.cos(sol.theta[1]),
                    D.l * np.sin(th22) + D.l * np.sin(sol.theta[1])])
    p2 = np.array([0.0, D.e2, 0.0])
    err_p = np.linalg.norm(pr.R2_printed(th21, th22) @ loc + p2 - sol.platform[1])
    err_c = np.linalg.norm(pr.R2_printed(th21, th21) @ loc + p2 - sol.platform[1])
    out.append(_e(
        "R2-entries", "eq. 12", "§3.1", "Third row of R2 uses θ22 instead of θ21",
        r"R_2=\begin{bmatrix}c\theta_{21}&0&-s\theta_{21}\\0&1&0\\s\theta_{22}&0&c\theta_{22}"
        r"\end{bmatrix}",
        r"R_2=\begin{bmatrix}c\theta_{21}&0&-s\theta_{21}\\0&1&0\\s\theta_{21}&0&c\theta_{21}"
        r"\end{bmatrix}",
        f"R2 is a rotation about Y by −θ21, like R1 (eq 11); the printed matrix is not a rotation "
        f"(its columns are not orthonormal unless θ22 = θ21). At the Table 1 row 1 pose, eq 17 "
        f"with the printed R2 misses A2 by {err_p:.1f} mm; with the corrected R2 by {err_c:.1e} mm.",
        "tests/test_errata.py::test_R2_entries"))

    # eq 19: a4
    out.append(_e(
        "a4-definition", "eq. 19", "§3.1", "a4 has the wrong sign for eqs 20 and 24",
        r"a_4 = e_1 c\beta - e_2 + x_0",
        r"a_4 = e_2 - e_1 c\beta - z_0 t\beta \quad(\text{so } l c\theta_{42} - l c\theta_{41} = "
        r"a_4\text{, } \theta_{42}\text{ measured from } -X)",
        "The printed a4 is the X offset from B4 to A4, consistent with eq 16's "
        "l cθ41 − l cθ42, but eliminating θ41 from it gives a4² + c4² + 2 a4 l cθ42 − 2 c4 l sθ42 "
        "= 0, not eq 24; eqs 20 and 24 hold for a4 of the opposite sign. At the four "
        f"poses that reproduce Table 1, eq 20 with the printed a4 gives θ42 = {_deg(eq20[:, 3])} "
        f"against the printed {_deg(inputs[:, 3])}; with the corrected a4 it gives "
        f"{_deg(eq20_a4[:, 3])}.",
        "tests/test_errata.py::test_a4_definition"))

    # eq 20: theta23 root
    out.append(_e(
        "eq20-theta23-root", "eq. 20", "§3.1",
        "θ23 takes the other root: the printed sign gives branch 2's elbow-in mode",
        r"\theta_{23} = 2\,\mathrm{atan}\frac{2la_2 - \sqrt{(a_2^2+c_2^2)(4l^2-a_2^2-c_2^2)}}"
        r"{a_2^2+c_2^2+2lc_2}",
        r"\theta_{23} = 2\,\mathrm{atan}\frac{2la_2 + \sqrt{(a_2^2+c_2^2)(4l^2-a_2^2-c_2^2)}}"
        r"{a_2^2+c_2^2+2lc_2}",
        "Eq 20 takes the '−' root for all four branches, but Table 1 is the mode with every "
        "elbow outwards, which for branch 2 (mirror image of branch 1 across the XZ plane) is the "
        f"'+' root. At the poses that reproduce Table 1 the printed formula gives θ23 = "
        f"{_deg(eq20[:, 1])} against the printed {_deg(inputs[:, 1])}; the '+' root gives "
        f"{_deg(np.degrees(ik.theta[:, 1]))}.",
        "tests/test_errata.py::test_eq20_theta23_root"))

    # eq 25
    k = pr.coefficients_printed(b, g, z)
    w_true = z / np.cos(b)
    f_pr = pr.z0_sec_beta_printed(g, np.radians(inputs[:, 0]), np.radians(inputs[:, 1]))
    u4 = 2 * D.l * D.e1 * np.sin(g) * (np.sin(np.radians(inputs[:, 0]))
                                         + np.sin(np.radians(inputs[:, 1])))
    del k, u4
    out.append(_e(
        "eq25-extra-term", "eq. 25", "§3.2", "Spurious −4e1e2cγ in the numerator of f(γ)",
        r"f(\gamma) = \frac{u_4 + u_5 - 4e_1e_2c\gamma}{4e_1s\gamma + 2l(s\theta_{13}-s\theta_{23})}",
        r"f(\gamma) = \frac{u_4 + u_5}{4e_1s\gamma + 2l(s\theta_{13}-s\theta_{23})}",
        "Subtracting eq 22 from eq 21 cancels (e2 − e1cγ)² against (e1cγ − e2)², so no e1e2cγ "
        "term survives (symbolic derivation). At the poses that reproduce Table 1 rows 1, 2, 4, "
        f"z0 secβ = {', '.join(f'{v:.2f}' for v in w_true[[0, 1, 3]])} mm, the printed f(γ) gives "
        f"{', '.join(f'{v:.2f}' for v in f_pr[[0, 1, 3]])} mm (row 3 is symmetric, θ23 = 180° − θ13, "
        "and γ = 0: f is 0/0 there).",
        "tests/test_errata.py::test_eq25_extra_term"))

    out.append(_e(
        "eq25-source-equations", "§3.2", "§3.2", "f(γ) comes from eqs 21 and 22, not 21 and 23",
        r"\text{对式(21,23)平方差后化简得 (25)}",
        r"\text{eq 21} - \text{eq 22} \text{ gives (25)}",
        "Eq 25 contains θ13 and θ23 only, which appear in eqs 21 and 22; eq 23 (branch 3) "
        "involves β and θ32, and eq 21 − eq 23 solved for z0 secβ depends on both.",
        "tests/test_errata.py::test_eq25_source_equations"))

    # degree
    rng = np.random.default_rng(0)
    degs = []
    for _ in range(20):
        th = rng.uniform(0.2, 2.9, size=2)
        c = pair_resultant_polynomial(th[0], np.pi - th[1], (0, 1))
        degs.append(int(np.max(np.nonzero(np.abs(c) > 1e-9 * np.abs(c).max())[0])))
    out.append(_e(
        "fk-degree", "§3.2", "§3.2", "The forward polynomial is of degree 6, not 8",
        r"\text{一元八次方程 (a univariate equation of degree 8 in } \gamma)",
        r"\text{degree 6 in } t=\tan(\gamma/2) \text{ (a trigonometric polynomial of degree 3);"
        r" the paper's octic is } (1+t^2)\times\text{(sextic)}",
        "Each loop equation is a monic quadratic in w = z0 secβ with coefficients linear in "
        "(1, sγ, cγ); the resultant of eqs 21 and 22 in w is of degree 3 in (sγ, cγ), degree 6 in "
        f"t. Degrees found for 20 random input pairs: {sorted(set(degs))}. Following the paper's "
        "route (eq 25 into eq 21) without using s² + c² = 1 gives degree 8, with the factor 1 + t² "
        "that has no real root (sympy, tests). With the third branch, the three-input problem "
        "has up to 12 solutions, not 8.",
        "tests/test_errata.py::test_fk_degree"))

    # Table 2 rows
    for r in table2_analysis():
        s = r.solutions[0]
        good = (np.degrees(s.beta), np.degrees(s.gamma), s.z0)
        out.append(_e(
            f"table2-row{r.row}", "Table 2", "§3.3",
            f"Table 2 row {r.row} is not the pose of Table 1 row {r.row}",
            f"β = {r.printed_pose[0]:.2f}°, γ = {r.printed_pose[1]:.2f}°, "
            f"z0 = {r.printed_pose[2]:.2f} mm",
            f"β = {good[0]:.2f}°, γ = {good[1]:.2f}°, z0 = {good[2]:.2f} mm",
            f"Table 1 row {r.row} ({_deg(r.inputs_deg)}) is reproduced within "
            f"{np.degrees(s.residual):.4f}° by one pose only. " + _cap(r.verdict.split(". Consistent")[0])
            + ".",
            f"tests/test_errata.py::test_table2_row[{r.row}]"))

    # eq 27
    tip27 = pr.tool_tip_eq27_printed(b[0], g[0], z[0])
    from .geometry import tool_tip
    tip = tool_tip(D, b[0], g[0], z[0])
    out.append(_e(
        "eq27-third-row", "eq. 27", "§3.4", "Z of the tool tip uses sγ instead of cγ",
        r"D_z = Hc\beta s\gamma + z_0", r"D_z = Hc\beta c\gamma + z_0",
        f"R [0 0 H]ᵀ is H times the third column of R (eq 8), whose Z entry is cβcγ; eq 28 prints "
        f"it right. At the Table 1 row 1 pose eq 27 gives D_z = {tip27[2]:.2f} mm, P + R d gives "
        f"{tip[2]:.2f} mm.",
        "tests/test_errata.py::test_eq27_third_row"))
    return out


def _transmission_errata():
    from . import printed as pr
    from . import screws as sc
    from . import transmission as tr
    from .geometry import PAPER_DESIGN as D
    from .mobility import branch_joint_twists
    from .position import inverse_kinematics

    beta, gamma, z0 = np.radians(10.0), np.radians(-15.0), 560.0
    sol = inverse_kinematics(beta, gamma, z0, D)
    th11, prox, th = sol.base_u[0], sol.proximal, sol.theta
    J = branch_joint_twists(beta, gamma, z0, D)
    C = pr.constraint_wrenches_eq39_41_printed(th11, th11, beta, prox[2], th[2], prox[3], th[3])
    c5 = float(np.max(np.abs(sc.reciprocal_product(J[2], C[4]))))
    c5_fixed = float(np.max(np.abs(sc.reciprocal_product(
        J[2], np.array([0, 0, 0, np.tan(beta), 0, 1.0])))))
    T = tr.transmission_wrenches(beta, gamma, z0, D)
    named = {"C1": C[0], "C2": C[1], "C3": C[2], "T1": T[0], "T2": T[1], "T3": T[2], "T4": T[3]}
    ranks = sorted({int(sc.system_rank(np.stack([named[n] for n in names]), D.l))
                    for _, _, names in pr.TABLE3_PRINTED})
    fixed = sorted({int(sc.system_rank(tr.five_system(lk, beta, gamma, z0, D), D.l))
                    for lk in tr.COMBINATIONS})
    _, _, G300 = tr.lti_atlas(pr.LTI_Z0_PRINTED, n=101)
    share300 = float(np.mean(G300[np.isfinite(G300)] > pr.LTI_GOOD_PRINTED))
    z_low = 2 * D.l * np.cos(np.radians(50.0))
    best_inside = max(float(np.nanmax(tr.lti_atlas(z, n=101)[2]))
                      for z in (z_low + 1.0, 600.0, 700.0))
    pose = "β = 10°, γ = −15°, z0 = 560 mm"
    return [
        _e("eq41-C5-sign", "eq. 41", "§7.1", "The couple of branch 3 has the wrong sign",
           r"\$_{C5} = (0,0,0;\,-t\beta,0,1)",
           r"\$_{C5} = (0,0,0;\,t\beta,0,1) \;(= \$_{C1} = \$_{C3} = \$_{C7})",
           "Branch 3's couple must be normal to its joint axes Y and u = (cβ, 0, −sβ), so along "
           f"(sβ, 0, cβ). At {pose} the printed $C5 has a reciprocal product up to {c5:.3f} with "
           f"branch 3's joint twists; the corrected one {c5_fixed:.1e}. The four branches share "
           "this couple (the common constraint of §2).",
           "tests/test_transmission.py::test_eq41_C5_sign"),
        _e("eq42-theta33", "eq. 42", "§7.1", "v of $T3 uses a θ33 the mechanism does not have",
           r"v = l(s\theta_{31} + s\theta_{33})", r"v = l(s\theta_{31} + s\theta_{32})",
           "Branch 3 has the link angles θ31, θ32 only (eq 16); with θ32 the printed $T3 is the "
           "force along the chord B3A3, reciprocal to the branch's passive joints (test).",
           "tests/test_transmission.py::test_eq42_theta33_and_T4"),
        _e("eq42-T4-undefined", "eq. 42", "§7.1", "w and m of $T4 are never defined",
           r"\$_{T4} = (w,0,m;\,0,-e_2m,0)\text{ with } w, m \text{ undefined}",
           r"w = l(c\theta_{41} - c\theta_{42}),\; m = l(s\theta_{41} + s\theta_{42})",
           "The list under eq 42 defines a, b, f, g, ss, sss, z, v but not w, m. With w, m the "
           "chord components of branch 4 (eq 16 as printed), $T4 is the force along B4A4, "
           "reciprocal to the branch's passive joints (test).",
           "tests/test_transmission.py::test_eq42_theta33_and_T4"),
        _e("table3-rank", "Table 3", "§7.1", "The printed 5-systems have rank 4",
           r"{}^kH = [\$_{Ti}, \$_{Tj}, \$_{C1}, \$_{C2}, \$_{C3}]",
           r"{}^kH = [\$_{Ti}, \$_{Tj}, \$_{C1}, \$_{C2}, \$_{C6}]",
           "$C3 (branch 2's couple, −tθ21 with θ21 = θ11) is $C1 again, so every printed 5-system "
           f"has rank {ranks} (at {pose}): its reciprocal output twist is not unique. The "
           "mechanism's constraints span three wrenches: the common couple, the force along x1 "
           f"through O ($C2) and the force along Y through A3 ($C6); with them the rank is {fixed}.",
           "tests/test_transmission.py::test_table3_rank"),
        _e("fig10-good-region", "§7.2", "§7.2",
           "The Γ > 0.7 region is not large, and empty in the workspace of eq 37",
           "the region with index above 0.7 is large (Fig. 10, z0 = 300 mm)",
           f"at z0 = 300 mm, {100 * share300:.1f} % of the β–γ atlas has Γ > 0.7; at heights "
           f"inside eq 37 the largest Γ is {best_inside:.2f}",
           "With the paper's reading (Γ = min of the four λ and of every η of the six lock "
           "combinations), computed on a 101 × 101 atlas over −50° ≤ β, γ ≤ 50°. z0 = 300 mm "
           "itself lies below eq 37's lower bound 2l·cos 50°. The chapter shows the other "
           "reading (the best lock combination), under which the share is larger.",
           "tests/test_transmission.py::test_fig10_good_region"),
    ]


@lru_cache(maxsize=None)
def registry():
    """All errata, in the order of the paper. Computed once per process."""
    from ._errata_mobility import entries as mobility      # §2
    from ._errata_velocity import entries as velocity      # §4–5 and the abstract
    from ._errata_workspace import entries as workspace    # §6 (and its checks of §5, §7)
    entries = [*mobility(), *_position_errata(), *velocity(), *workspace(),
               *_transmission_errata()]
    ids = [e.id for e in entries]
    assert len(ids) == len(set(ids)), "duplicate erratum id"
    return tuple(entries)


def records():
    """The registry as a list of plain dicts (JSON-ready)."""
    return [asdict(e) for e in registry()]


def _cap(text):
    return text[:1].upper() + text[1:]


CHAPTERS = {"§2": ("Mobility", "mobility"), "§3": ("Position analysis", "position"),
            "§4": ("Velocity", "velocity"), "§5": ("Singularity", "singularity"),
            "§6": ("Workspace", "workspace"), "§7": ("Transmission", "transmission"),
            "abstract": ("Singularity", "singularity")}
"""The chapter of the book that shows the entries of each section."""


def chapter_of(entry):
    """(title, notebook name) of the chapter where an entry arises."""
    for prefix, chapter in CHAPTERS.items():
        if entry.section.startswith(prefix):
            return chapter
    return ("Errata", "errata")


def anchor(entry):
    """HTML id of an entry where a page shows it (``#erratum-<id>``)."""
    return f"erratum-{entry.id}"


def markdown(sections=None, ids=None, links=False):
    """The entries (optionally only those whose ``section`` starts with one of
    ``sections``, or with the given ``ids``) as a Markdown block with math (MyST:
    with ``links``, each entry also holds its test's source in a dropdown).

    Each entry starts with an HTML anchor (:func:`anchor`), so that a page showing
    it can be linked to the entry itself; with ``links``, each entry links to the
    place in the chapter of the built book that shows it (the chapter's own
    display of the entry, next to the computation). Anchors and links are raw
    HTML, not MyST targets and references: an entry may be shown on several
    pages, and a MyST label must be unique in the book."""
    lines = []
    for e in registry():
        if sections and not any(e.section.startswith(s) for s in sections):
            continue
        if ids and e.id not in ids:
            continue
        lines += [f'<span id="{anchor(e)}"></span>**`{e.id}`** ({e.where}) — {_text(e.title)}',
                  "", *_field("printed", e.printed), *_field("corrected", e.corrected),
                  f"- evidence: {_text(e.evidence)}", f"- test: `{e.test}`"]
        if links:  # the built book's pages sit side by side in notebooks/
            title, name = chapter_of(e)
            lines.append(f'- shown in: <a href="{name}.html#{anchor(e)}">{title}</a>')
            source = backing_test_source(e)
            if source is not None:
                test_name = e.test.split("::")[1]
                lines += ["", f":::{{dropdown}} source of {test_name}", "```python", source,
                          "```", ":::"]
        lines.append("")
    return "\n".join(lines)


def section_order(entries=None):
    """The sections of the entries, in the paper's order (§2 … §7, then the abstract)."""
    entries = registry() if entries is None else entries
    def key(section):
        m = re.match(r"§(\d+)(?:\.(\d+))?", section)
        return (0, int(m[1]), int(m[2] or 0)) if m else (1, 0, 0)
    return sorted({e.section for e in entries}, key=lambda s: (key(s), s))


def index_markdown():
    """A Markdown table of every entry (id linked to its anchor on the same page,
    where, section, full title), in the order of :func:`section_order`. The links
    are raw HTML, like those of :func:`markdown`."""
    entries = registry()
    rank = {s: i for i, s in enumerate(section_order(entries))}
    lines = ["| | erratum | where | section | what |", "|---|---|---|---|---|"]
    for n, e in enumerate(sorted(entries, key=lambda e: rank[e.section]), 1):
        title = _text(e.title).replace("|", "\\|")
        lines.append(f'| {n} | <a href="#{anchor(e)}"><code>{e.id}</code></a> | {e.where} '
                     f'| {e.section} | {title} |')
    return "\n".join(lines)


_REPO = Path(__file__).resolve().parents[2]


def backing_test_source(entry, root=_REPO):
    """The source of the test that backs an entry (its function, decorators
    included), read from the repository's ``tests/``; None where the package is
    installed without its repository."""
    path, _, name = entry.test.partition("::")
    name = name.split("[")[0]
    file = root / path
    if not file.is_file():
        return None
    text = file.read_text()
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.FunctionDef) and node.name == name:
            start = min([d.lineno for d in node.decorator_list] + [node.lineno])
            return "\n".join(text.splitlines()[start - 1:node.end_lineno])
    return None


DISPLAY_MATH_FROM = 60
"""Formulas longer than this (characters of TeX), matrices and fractions are set
as display math on their own line (it scrolls instead of running past the column)."""


def _is_math(text):
    return "\\" in text or "_" in text or "^" in text


def _field(label, text):
    """Markdown list item of a printed or corrected form: inline or display math, or text."""
    if not _is_math(text):
        return [f"- {label}: {_text(text)}"]
    if len(text) <= DISPLAY_MATH_FROM and "bmatrix" not in text and "\\frac" not in text:
        return [f"- {label}: ${text}$"]
    return [f"- {label}:", "", "  $$", f"  {text}", "  $$", ""]


def _text(text):
    """Plain text for Markdown: a screw's '$' must not open math."""
    return text.replace("$", r"\$")
