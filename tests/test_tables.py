"""The book's tables (urr2rru.tables and the paper's Tables 1-3): deterministic HTML with a
caption, no index, no float noise, missing values explained, and cells that are what the
paper printed and what the package recomputes."""

import importlib.util
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from urr2rru.errata import registry
from urr2rru.figures import position as figures_position
from urr2rru.figures import transmission as figures_transmission
from urr2rru.paper import position as paper_position
from urr2rru.paper import transmission as paper_transmission
from urr2rru.position import inverse_kinematics
from urr2rru.position.examples import table1_analysis
from urr2rru.tables import Raw
from urr2rru.tables import erratum_link
from urr2rru.tables import frame_table
from urr2rru.tables import html_table
from urr2rru.tables import number

ROOT = Path(__file__).resolve().parents[1]


def _cells(html_text):
    """The text of every body cell, row by row (tags dropped)."""
    body = html_text.split("<tbody>")[1].split("</tbody>")[0]
    return [[re.sub(r"<[^>]+>", " ", c).strip() for c in
             re.findall(r"<t[dh][^>]*>(.*?)</t[dh]>", row)]
            for row in re.findall(r"<tr[^>]*>(.*?)</tr>", body)]


def _value(text):
    return float(text.split()[0].replace("\u2212", "-").replace("±", ""))


def test_number_has_no_float_noise():
    assert number(39844.0) == "39844.00"
    assert number(39844) == "39844"
    assert number(np.int64(7)) == "7"
    assert number(-0.0001, 2) == "0.00"  # no −0
    assert number(-1.5, 1) == "\u22121.5"
    assert number(0.25, 2, sign=True) == "+0.25"
    assert number(float("nan")) == "—"
    assert number(None) == "—"


def test_frame_table_drops_the_index_and_explains_missing_values():
    frame = pd.DataFrame({"n": [1.0, 2.0], "x": [1.0 / 3.0, np.nan]}, index=["a", "b"])
    with pytest.raises(ValueError, match="missing_note"):
        frame_table(frame)
    table = frame_table(frame, missing_note="not computed")
    assert _cells(table.html) == [["1", "0.3333"], ["2", "—"]]  # no index, ints as ints
    assert "—: not computed" in table.html
    assert "0x" not in repr(table)
    assert "nan" not in table.html.lower()


def test_html_is_deterministic_and_escaped():
    a = html_table(["x"], [["<b>"], [Raw("<b>y</b>")]], caption="Table 9. a & b")
    b = html_table(["x"], [["<b>"], [Raw("<b>y</b>")]], caption="Table 9. a & b")
    assert a.html == b.html
    assert "&lt;b&gt;" in a.html
    assert "<b>y</b>" in a.html
    assert re.search(r"<caption[^>]*>Table 9. a &amp; b</caption>", a.html)


def test_erratum_link_points_at_the_errata_page_anchor():
    entry = next(iter(registry()))
    link = erratum_link(entry.id)
    assert f'href="../notebooks/errata.html#erratum-{entry.id}"' in link
    with pytest.raises(KeyError):
        erratum_link("no-such-erratum")


def test_table1_cells_are_printed_recomputed_and_their_difference():
    table = figures_position.table1()
    assert re.search(r"<caption[^>]*>Table 1\.", table.html)
    rows = _cells(table.html)
    assert len(rows) == 12  # 4 rows of the paper x (printed, recomputed, difference)
    for k, (_, _, sols) in enumerate(table1_analysis()):
        printed = [_value(c) for c in rows[3 * k][2:6]]
        recomputed = [_value(c) for c in rows[3 * k + 1][1:5]]
        delta = [_value(c) for c in rows[3 * k + 2][1:5]]
        assert printed == list(paper_position.TABLE1_PRINTED[k])
        s = sols[0]  # an independent evaluation: the inverse kinematics at the pose
        expected = np.degrees(inverse_kinematics(s.beta, s.gamma, s.z0).theta)
        np.testing.assert_allclose(recomputed, expected, atol=5e-5)
        np.testing.assert_allclose(delta, np.array(recomputed) - printed, atol=2e-4)


def test_table2_links_each_row_to_its_erratum():
    table = figures_position.table2()
    rows = _cells(table.html)
    for k in range(4):
        assert [_value(c) for c in rows[3 * k][2:5]] == list(paper_position.TABLE2_PRINTED[k])
        assert f"errata.html#erratum-table2-row{k + 1}" in table.html


def test_table3_ranks_printed_against_corrected():
    table = figures_transmission.table3(np.radians(10.0), np.radians(-15.0), 560.0)
    rows = _cells(table.html)
    assert len(rows) == len(paper_transmission.TABLE3_PRINTED)
    assert {(r[5], r[6]) for r in rows} == {("4", "5")}
    assert "erratum-table3-rank" in table.html


def test_the_pdf_converter_reads_the_tables():
    """book/_ext/latex_html_tables.py finds the caption and every body row."""
    spec = importlib.util.spec_from_file_location(
        "latex_html_tables", ROOT / "book" / "_ext" / "latex_html_tables.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    parser = module._TableParser()
    parser.feed(figures_position.table1().html)
    (parsed,) = parser.tables
    assert "".join(text for _, text in parsed.caption).startswith("Table 1.")
    assert len(parsed.body) == 12


def test_columns_across_the_line_keep_their_longest_word_whole():
    """A table with rows across it (Table 2's verdicts) fills the line in shares of its
    columns' natural widths, but no column is made narrower than its longest word (Table
    2's "value" column printed "recom-puted" when its share was under that)."""
    spec = importlib.util.spec_from_file_location(
        "latex_html_tables", ROOT / "book" / "_ext" / "latex_html_tables.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    share, least = [4.0, 14.5, 44.5, 7.3, 30.0], [4.0, 14.5, 10.0, 7.3, 10.0]
    widths = module._fill_line(share, least, 76)
    assert sum(widths) == pytest.approx(76)
    assert all(w >= m - 1e-9 for w, m in zip(widths, least, strict=True)), widths
    plain = [76 * s / sum(share) for s in share]
    assert plain[1] < least[1]  # what the shares alone gave: the word would break
    assert widths[2] / widths[4] == pytest.approx(share[2] / share[4])  # the rest in shares
    # leasts wider than the line: the leasts
    assert module._fill_line([1.0, 1.0], [50.0, 40.0], 76) == [50.0, 40.0]
