"""One test per erratum: each fails on the printed version and passes on the corrected one.

The checks go through the geometry (points, loop closure, scipy rotations) or
the symbolic derivation, not through the formulas under test.
"""

import ast
import json
import pathlib
import re

import numpy as np
import pytest
import sympy as sp
from scipy.spatial.transform import Rotation

from _helpers import random_poses
from urr2rru import symbolic
from urr2rru.errata import SEVERITIES
from urr2rru.errata import WHERE_PATTERN
from urr2rru.errata import records
from urr2rru.errata import registry
from urr2rru.geometry import PAPER_DESIGN as PAPER
from urr2rru.geometry import paper_symbols
from urr2rru.geometry import platform_points
from urr2rru.paper import position as paper_position
from urr2rru.position import forward_kinematics
from urr2rru.position import inverse_kinematics
from urr2rru.position import loop_closure_residual
from urr2rru.symbolic import evaluate_printed

TABLE1 = np.array(paper_position.TABLE1_PRINTED)


def consistent_poses():
    """For each Table 1 row, the roots of its first three inputs (branches 1-3, which do
    not involve a4 or theta42) - the candidates any reading of branch 4 must pick from."""
    return [forward_kinematics(np.radians(row), PAPER, drop=4) for row in TABLE1]


def test_R2_entries(rng):
    beta, gamma, z0 = random_poses(rng, 20)
    sol = inverse_kinematics(beta, gamma, z0, PAPER)
    A2 = platform_points(PAPER, beta, gamma, z0)[:, 1]
    for k in range(20):
        th21, th22, th23 = sol.base_u[k, 1], sol.proximal[k, 1], sol.theta[k, 1]
        local = PAPER.l * np.array([0, np.cos(th22) + np.cos(th23), np.sin(th22) + np.sin(th23)])
        p2 = np.array([0, PAPER.e2, 0])
        printed = evaluate_printed(paper_position.R2_PRINTED, theta21=th21, theta22=th22)
        corrected = evaluate_printed(paper_position.R2_PRINTED, theta21=th21, theta22=th21)
        assert np.linalg.norm(printed @ local + p2 - A2[k]) > 1.0
        assert not np.allclose(printed.T @ printed, np.eye(3), atol=1e-3)
        np.testing.assert_allclose(corrected @ local + p2, A2[k], atol=1e-9)
        np.testing.assert_allclose(  # the same form as eq 11
            corrected, evaluate_printed(paper_position.R1_PRINTED, theta11=th21), atol=1e-15)


def test_a4_definition():
    s = symbolic.symbols()
    # symbolic: eliminating theta41 from eq 16 as printed gives eq 24 only with a4 -> -a4
    derived = symbolic.branch_loop_equations()[3]
    a4, c4 = symbolic.chords_symbolic()["a4"], symbolic.chords_symbolic()["c4"]
    l, t42 = s["l"], s["theta42"]
    eq24 = lambda a: a**2 + c4**2 - 2 * a * l * sp.cos(t42) - 2 * c4 * l * sp.sin(t42)  # noqa
    assert sp.simplify(sp.expand(derived - eq24(a4))) != 0
    assert sp.simplify(sp.expand(derived - eq24(-a4))) == 0
    # numeric: Table 1's theta42 follows from eq 20 only with the corrected a4
    for row, sols in zip(TABLE1, consistent_poses()):
        b = np.array([x.beta for x in sols])
        g = np.array([x.gamma for x in sols])
        z = np.array([x.z0 for x in sols])
        printed = np.degrees(paper_position.inverse_kinematics_printed(b, g, z)[:, 3])
        corrected = np.degrees(paper_position.inverse_kinematics_printed(
            b, g, z, a4=paper_symbols(PAPER, b, g, z)["a4"])[:, 3])
        assert not np.any(np.abs(printed - row[3]) <= 1.0)  # NaN: branch 4 unreachable
        assert np.nanmin(np.abs(corrected - row[3])) < 0.01


def test_eq20_theta23_root():
    for row, sols in zip(TABLE1, consistent_poses()):
        x = min(sols, key=lambda s: s.residual)
        b, g, z = x.beta, x.gamma, x.z0
        printed = np.degrees(paper_position.inverse_kinematics_printed(b, g, z)[1])
        k = paper_position.coefficients_printed(b, g, z)
        a, c = k["a2"], k["c2"]
        plus = np.degrees(2 * np.arctan((2 * PAPER.l * a + np.sqrt((a * a + c * c) * (
            4 * PAPER.l**2 - a * a - c * c))) / (a * a + c * c + 2 * PAPER.l * c)))
        assert abs(printed - row[1]) > 10
        assert abs(plus - row[1]) < 0.01
        # the '+' root is the elbow-out branch 2, which the loop closure confirms
        theta = np.radians([row[0], plus, row[2], row[3]])
        assert abs(loop_closure_residual(theta, b, g, z, PAPER)[1]) < 1e-6


def test_eq25_extra_term(rng):
    s = symbolic.symbols()
    N, D_ = symbolic.eq25_derived()
    f = sp.lambdify([s["gamma"], s["theta13"], s["theta23"], s["e1"], s["e2"], s["l"]], N / D_)
    beta, gamma, z0 = random_poses(rng, 50)
    th = inverse_kinematics(beta, gamma, z0, PAPER).theta
    w = z0 / np.cos(beta)
    derived = f(gamma, th[:, 0], th[:, 1], PAPER.e1, PAPER.e2, PAPER.l)
    printed = paper_position.z0_sec_beta_printed(gamma, th[:, 0], th[:, 1])
    np.testing.assert_allclose(derived, w, rtol=1e-9)
    assert np.all(np.abs(printed - w) > 1.0)
    # the printed numerator is the derived one plus exactly -4 e1 e2 cos(gamma)
    denom = 4 * PAPER.e1 * np.sin(gamma) + 2 * PAPER.l * (np.sin(th[:, 0]) - np.sin(th[:, 1]))
    np.testing.assert_allclose((printed - derived) * denom, -4 * PAPER.e1 * PAPER.e2
                               * np.cos(gamma),
                               rtol=1e-6)


def test_eq25_source_equations():
    s = symbolic.symbols()
    N, D_ = symbolic.eq25_derived()
    assert not ({s["beta"], s["theta32"]} & (N / D_).free_symbols)
    # eq 21 - eq 23 is also linear in w, but its solution involves beta and theta32
    q = symbolic.branch_quadratics_in_w()
    diff = [sp.expand(q[0][k] - q[2][k]) for k in range(3)]
    assert diff[0] == 0
    w_from_21_23 = -diff[2] / diff[1]
    assert {s["beta"], s["theta32"]} <= w_from_21_23.free_symbols


def test_fk_degree():
    s = symbolic.symbols()
    R = sp.Rational
    vals = {s["e1"]: 250, s["e2"]: 400, s["l"]: 400,
            sp.sin(s["theta13"]): R(3, 5), sp.cos(s["theta13"]): R(4, 5),
            sp.sin(s["theta23"]): R(12, 13), sp.cos(s["theta23"]): R(-5, 13)}
    exact, circles = symbolic.pair_resultant((0, 1), vals)
    assert exact.degree() != paper_position.FK_DEGREE_PRINTED
    assert exact.degree() == 6
    assert circles == 0
    route = symbolic.paper_route_polynomial(vals)
    assert route["raw"].degree() == paper_position.FK_DEGREE_PRINTED  # the paper's octic ...
    assert route["circle"] == 1
    assert route["reduced"].degree() == 6
    ratio = sp.cancel(route["reduced"].as_expr() / exact.as_expr())
    assert ratio.is_number  # the same sextic up to a constant


@pytest.mark.parametrize("row", [1, 2, 3, 4])
def test_table2_row(row):
    inputs = np.radians(TABLE1[row - 1])
    b, g, z = paper_position.TABLE2_PRINTED[row - 1]
    closure = np.abs(loop_closure_residual(inputs, np.radians(b), np.radians(g), z, PAPER))
    assert np.max(closure) > 5.0  # mm: the printed pose does not close the four loops
    entry = {e.id: e for e in registry()}[f"table2-row{row}"]
    bc, gc, zc = (float(v.split("=")[1].replace("°", "").replace("mm", ""))
                  for v in entry.corrected.split(","))
    closure = np.abs(loop_closure_residual(inputs, np.radians(bc), np.radians(gc), zc, PAPER))
    # the corrected pose, rounded to 0.01 as printed, closes all four loops to rounding
    assert np.max(closure) < 0.2


def test_eq27_third_row(rng):
    beta, gamma, z0 = random_poses(rng, 30)
    R = Rotation.from_euler("YX", np.stack([beta, gamma], -1)).as_matrix()
    P = np.stack([z0 * np.tan(beta), 0 * z0, z0], -1)
    tip = P + PAPER.H * R[:, :, 2]
    values = {"beta": beta, "gamma": gamma, "z0": z0, "H": PAPER.H}
    tip27 = evaluate_printed(paper_position.TOOL_TIP_EQ27_PRINTED, **values)
    assert np.all(np.abs(tip27[:, 2] - tip[:, 2]) > 1e-3)
    tip28 = evaluate_printed(paper_position.TOOL_TIP_EQ28_PRINTED, **values)
    np.testing.assert_allclose(tip28, tip, atol=1e-9)


def _test_ids():
    ids = set()
    for path in pathlib.Path(__file__).parent.glob("test_*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.FunctionDef) and node.name.startswith("test_"):
                ids.add(f"tests/{path.name}::{node.name}")
    return ids


def test_registry_is_well_formed():
    entries = registry()
    assert len({e.id for e in entries}) == len(entries)
    known = _test_ids()
    for e in entries:
        assert WHERE_PATTERN.match(e.where), e.where
        assert e.test.split("[")[0] in known, e.test
        assert e.printed
        assert e.corrected
        assert e.evidence
    json.dumps(records(), allow_nan=False)  # strict JSON: no NaN or Infinity
    for r in records():
        assert r["severity"] in SEVERITIES
        assert all(set(a) == {"item", "wrong", "how"} for a in r["affects"])
        assert all(set(x) == {"label", "statement", "chapters"} for x in r["readings"])
    ids = {e.id for e in entries}
    assert {"a4-definition", "R2-entries"} <= ids  # the two the users already knew


def test_every_entry_names_an_existing_chapter():
    from urr2rru.errata.render import chapter_of
    root = pathlib.Path(__file__).resolve().parents[1]
    toc = (root / "book" / "_toc.yml").read_text()
    for e in registry():
        _, name = chapter_of(e)
        assert (root / "notebooks" / f"{name}.py").is_file(), (e.id, name)
        assert f"notebooks/{name}" in toc, (e.id, name)


def test_every_entry_is_shown_in_its_chapter():
    """The errata page links each entry to #erratum-<id> in its chapter: the chapter's
    stored notebook must display the entry (its outputs hold the anchor), so that the
    link lands on it. (The stored outputs are what nbval checks against a fresh run.)"""
    from urr2rru.errata.render import anchor
    from urr2rru.errata.render import chapter_of
    root = pathlib.Path(__file__).resolve().parents[1]
    outputs = {}
    missing = []
    for e in registry():
        _, name = chapter_of(e)
        if name not in outputs:
            nb = json.loads((root / "notebooks" / f"{name}.ipynb").read_text())
            outputs[name] = json.dumps([c.get("outputs", []) for c in nb["cells"]])
        if f'id=\\"{anchor(e)}\\"' not in outputs[name]:
            missing.append((e.id, name))
    assert not missing, f"entries not displayed in their chapter: {missing}"


def test_index_lists_every_entry_once_in_section_order():
    from urr2rru.errata.render import anchor
    from urr2rru.errata.render import index_markdown
    from urr2rru.errata.render import section_order
    rows = [r for r in index_markdown().splitlines()[2:]]
    entries = registry()
    assert len(rows) == len(entries)
    for e in entries:
        assert sum(f'href="#{anchor(e)}"' in r for r in rows) == 1, e.id
    # sections appear in the paper's order: the front matter, then numerically (§3.4
    # before §4, §7 last)
    order = section_order()
    assert order[0] == "front matter"
    numbers = [tuple(int(x) for x in s.lstrip("§").split(".")) for s in order[1:]]
    assert numbers == sorted(numbers)
    seen = [re.sub(r"<[^>]+>", "", r.split("|")[5]).strip() for r in rows]
    assert seen == sorted(seen, key=order.index)


def test_every_entry_shows_its_test_source():
    """The errata page shows each entry's test in a dropdown: the source is found, it
    is the named function, and it asserts something."""
    from bookdata import erratum_test_source as backing_test_source
    from urr2rru.errata.render import markdown
    for e in registry():
        source = backing_test_source(e)
        name = e.test.split("::")[1].split("[")[0]
        assert source is not None, e.id
        assert f"def {name}(" in source, e.id
        assert "assert" in source, e.id
    page = markdown(links=True, test_source=backing_test_source)
    assert page.count(":::{dropdown} source of test_") == len(registry())


def test_markdown_shows_severity_affects_and_readings():
    """Each entry's Markdown states its severity, what it affects (each item wrong or not)
    and, for an ambiguity, its readings with the chapters implementing them."""
    from urr2rru.errata.render import SEVERITY_COLOURS
    from urr2rru.errata.render import markdown
    for e in registry():
        page = markdown(ids=[e.id])
        assert f"{{bdg-{SEVERITY_COLOURS[e.severity]}}}`{e.severity}`" in page, e.id
        for a in e.affects:
            assert f"  - {a.item} ({'wrong' if a.wrong else 'not wrong'}): " in page, e.id
        if not e.affects:
            assert "- affects: no later" in page, e.id
        for r in e.readings:
            assert f"  - {r.label} " in page, e.id
            assert "(implemented in: " in page, e.id


def test_verdict_strip_and_conclusion_block_count_the_registry():
    """The landing page's verdict and the errata page's first block: their numbers are
    the registry's, counted here again from the entries and claims."""
    import re

    from urr2rru import errata
    from urr2rru.errata import render as errata_render
    judged = errata.verdicts()
    entries = errata.registry()
    strip = re.sub(r"<[^>]+>", "", errata_render.verdict_strip_html())
    assert f"{len(judged)} claims of the paper checked:" in strip
    for v in ("holds", "holds with corrections", "wrong"):
        assert f"{sum(x == v for x in judged.values())} {v}" in strip
    assert f"{len(entries)} errata" in strip
    conclusions = [e for e in entries if e.severity == "conclusion"]
    block = errata_render.conclusions_markdown()
    assert all(f'href="#erratum-{e.id}"' in block for e in conclusions)
    assert block.count('href="#erratum-') == len(conclusions)
    shown = errata_render.conclusion_claims()
    assert shown
    assert all(judged[c.id] == "wrong" for c in shown)


_CODE_AND_MATH = re.compile(r"```.*?```|^:::.*$|`[^`]*`|\$\$.*?\$\$"
                            r"|(?<!\\)\$(?:[^$\\]|\\.)+?(?<!\\)\$|<[^>]+>", re.S | re.M)
_ASCII_SUBSCRIPT = re.compile(r"[^\W\d_]_[^\W_]")


def test_rendered_entries_keep_no_ascii_subscript():
    """The book shows the registry's prose (evidence, titles, affects, readings) in its
    notation: outside code and math no symbol is written with an ASCII subscript (``T_ii``,
    ``θ_Timax``), while the registry itself (and the JSON export) keeps its strings."""
    from bookdata import erratum_test_source
    from urr2rru.errata.render import markdown
    page = markdown(links=True, test_source=erratum_test_source)
    left = _ASCII_SUBSCRIPT.findall(_CODE_AND_MATH.sub(" ", page))
    assert not left, left[:20]
    # the check sees something: the registry's strings do hold ASCII subscripts
    raw = [e.id for e in registry() if _ASCII_SUBSCRIPT.search(e.evidence)]
    assert len(raw) > 10, raw
    by_id = {r["id"]: r for r in records()}
    assert "T_ii = 0" in by_id["eq31-missing-term"]["evidence"]
    shown = markdown(ids=["eq31-missing-term"])
    assert "$T_{ii}$ = 0" in shown
    assert "T_ii" not in shown


@pytest.mark.parametrize(("plain", "shown"), [
    ("T_ii = 0", "$T_{ii}$ = 0"),
    ("2l cos θ_Timax = 514.2 mm", r"2l cos $\theta_{Ti\max}$ = 514.2 mm"),
    ("(σ_min(G_n) 0.1)", r"($\sigma_{\min}(G_n)$ 0.1)"),
    ("T_ii = −½∂F_i/∂θ_i:", r"$T_{ii}$ = $-\tfrac12 \partial F_i/\partial \theta_i$:"),
    ("(|B_iA_i| = 2l)", "($|B_iA_i|$ = 2l)"),
    ("R_Y(−θ11) of eq 8", r"$R_Y(-\theta_{11})$ of eq 8"),
    ("$O_k with $T1", r"$\$_{Ok}$ with \$T1"),
    ("min{λ_i, η_i}", r"min{$\lambda_i$, $\eta_i$}"),
    ("(mobility.finite_motion_check), f_1", r"(`mobility.finite_motion_check`), $f_1$"),
    ("z0 = 480 mm, `B_i` kept", "z0 = 480 mm, `B_i` kept"),
])
def test_notation_of_plain_text(plain, shown):
    """Hand cases of the conversion (written out here, not produced by the code)."""
    from urr2rru.errata.render import _text
    assert _text(plain) == shown
