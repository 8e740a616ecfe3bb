"""book/_ext/prose_notation.py on small docutils doctrees and HTML strings (what would
fail without it: the Text nodes below stay one plain text with ASCII subscripts)."""

from __future__ import annotations

import sys
from pathlib import Path

from docutils import nodes
from docutils.utils import new_document

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "book" / "_ext"))
import prose_notation  # noqa: E402


def _doc(*children):
    doc = new_document("test")
    doc += list(children)
    return doc


def test_a_paragraph_becomes_text_math_text_and_a_literal_is_untouched():
    para = nodes.paragraph("", "", nodes.Text("release the wrench C_j now, "),
                           nodes.literal("C_j", "C_j"))
    doc = _doc(para)
    assert prose_notation.typeset_text(doc) == 1
    kinds = [(type(c).__name__, c.astext()) for c in para.children]
    assert kinds == [("Text", "release the wrench "), ("math", "C_j"), ("Text", " now, "),
                     ("literal", "C_j")]


def test_code_titles_cell_source_and_math_stay_as_they_are():
    cell_input = nodes.container(classes=["cell_input"])
    cell_input += nodes.literal_block("T_ii = 1", "T_ii = 1")
    doc = _doc(nodes.section("", nodes.title("", "", nodes.Text("The loci T_ii = 0"))),
               cell_input, nodes.math_block("T_ii", "T_ii"),
               nodes.paragraph("", "", nodes.math("x_i", "x_i")),
               nodes.comment("", "", nodes.Text("a_b")))
    before = doc.pformat()
    assert prose_notation.typeset_text(doc) == 0
    assert doc.pformat() == before


def test_identifiers_and_the_parameters_cell_names_are_code():
    params = nodes.container(classes=["cell", "tag_parameters"])
    params += nodes.literal_block("a_deg = 30.0\nt_tol, l_deg = 1e-9, 2.0\nn = 3",
                                  "a_deg = 30.0\nt_tol, l_deg = 1e-9, 2.0\nn = 3")
    para = nodes.paragraph("", "", nodes.Text("run with a_deg and URR2RRU_SLOW; design_atlas "
                                              "at θ_Timax"))
    doc = _doc(params, para)
    names = prose_notation.parameter_names(doc)
    assert names == {"a_deg", "t_tol", "l_deg"}
    prose_notation.typeset_text(doc, names)
    kinds = [(type(c).__name__, c.astext()) for c in para.children]
    assert kinds == [("Text", "run with "), ("literal", "a_deg"), ("Text", " and "),
                     ("literal", "URR2RRU_SLOW"), ("Text", "; "), ("literal", "design_atlas"),
                     ("Text", " at "), ("math", r"\theta_{Ti\max}")]


def test_raw_html_text_between_tags_gets_inline_math_and_code():
    source = ('<table><caption>the twist R_j</caption><tr><td class="a_b">σ_min &amp; '
              'J_qᵀ</td><td><code>x_i</code></td><td>\\(T_{ii}\\) and design_atlas</td>'
              '</tr></table><style>#T_ab_row0 {color: red}</style>')
    m = '<span class="math notranslate nohighlight">'
    assert prose_notation.typeset_html(source) == (
        f'<table><caption>the twist {m}\\(R_j\\)</span></caption><tr><td class="a_b">'
        f'{m}\\(\\sigma_{{\\min}}\\)</span> &amp; {m}\\(J_q^T\\)</span></td>'
        '<td><code>x_i</code></td>'
        '<td>\\(T_{ii}\\) and <code>design_atlas</code></td></tr></table>'
        '<style>#T_ab_row0 {color: red}</style>')
    raw = nodes.raw("", source, format="html")
    doc = _doc(raw)
    assert prose_notation.typeset_raw(doc) == 1
    assert "\\(R_j\\)" in doc.astext()
    assert raw["format"] == "html"


def test_latex_tables_read_the_inline_math_of_raw_html():
    import latex_html_tables
    converted = latex_html_tables.html_to_nodes(prose_notation.typeset_html(
        "<table><tr><th>what</th></tr><tr><td>the wrench C_j</td></tr></table>"))
    maths = [m.astext() for n in converted for m in n.findall(nodes.math)]
    assert maths == ["C_j"]


def test_the_pdf_tables_measure_a_formula_by_what_it_prints():
    """latex_html_tables sizes columns from their text: a formula counts as about the
    characters it prints (a command as one), not its TeX source."""
    import latex_html_tables
    assert len(latex_html_tables._printed(r"\theta_{Ti\max}")) == 4   # θ T i max -> "xTix"
    assert latex_html_tables._printed(r"\operatorname{acos}(q_i)") == "acos(qi)"


def test_a_numbers_hyphen_becomes_the_minus_sign():
    """Hand cases: the hyphen before a number (and in its exponent) is U+2212, as in the
    package's tables; a hyphen in a word, a date, a range or an option stays."""
    cases = {
        "γ = -15°, z0 = 560 mm": "γ = \u221215°, z0 = 560 mm",
        "β [-29, 29] °, F = (0, 0, -98.07) N": "β [\u221229, 29] °, F = (0, 0, \u221298.07) N",
        "largest excess -1.82e-01; -.5": "largest excess \u22121.82e\u221201; \u2212.5",
        "2018-01-001, eqs 29-30, x-1, two-link, -W -n, --modes": None,
    }
    for text, want in cases.items():
        assert prose_notation.minus(text) == (text if want is None else want), text


def test_the_minus_sign_in_text_nodes_and_raw_html_but_not_in_code_or_tex():
    para = nodes.paragraph("", "", nodes.Text("at γ = -15°: "), nodes.literal("-15", "-15"))
    doc = _doc(para, nodes.math_block("-1", "-1"))
    assert prose_notation.typeset_text(doc) == 0   # no math or code made, the text changed
    assert [c.astext() for c in para.children] == ["at γ = \u221215°: ", "-15"]
    assert doc.children[1].astext() == "-1"
    source = ("<td>(-0.03, +1.00)</td><td><code>-1</code></td><td>\\(-50^\\circ\\)</td>"
              "<script>x = -1</script><td>C_j at -2</td>")
    assert prose_notation.typeset_html(source) == (
        "<td>(\u22120.03, +1.00)</td><td><code>-1</code></td><td>\\(-50^\\circ\\)</td>"
        '<script>x = -1</script><td>C_j at \u22122</td>'.replace(
            "C_j", '<span class="math notranslate nohighlight">\\(C_j\\)</span>'))
