"""The book's notation for symbols written as plain text (urr2rru.notation): hand cases,
the expected TeX written out here, not produced by the code."""

from __future__ import annotations

import pytest

from urr2rru.notation import notation
from urr2rru.notation import pieces


def test_a_sentence_with_three_symbols():
    assert pieces("κ_j compares C_j on R_j") == [
        ("math", r"\kappa_j"), ("text", " compares "), ("math", "C_j"), ("text", " on "),
        ("math", "R_j")]


@pytest.mark.parametrize(("text", "tex"), [
    ("T_ii", "T_{ii}"),
    ("θ_Timax", r"\theta_{Ti\max}"),
    ("σ_min(G_n)", r"\sigma_{\min}(G_n)"),
    ("|B_iA_i|", "|B_iA_i|"),
    ("r_i²", "r_i^2"),
    ("J_qᵀ", "J_q^T"),
    ("K_θ⁻¹", r"K_\theta^{-1}"),
    ("J_Dᵀ", "J_D^T"),
    ("τ_max", r"\tau_{\max}"),
    ("V_GTW", r"V_{\mathrm{GTW}}"),
    ("R_{j,S}", "R_{j,S}"),
    ("−½∂F_i/∂θ_i", r"-\tfrac12 \partial F_i/\partial \theta_i"),
    ("θ̇_i", r"\dot{\theta}_i"),
])
def test_one_symbol(text, tex):
    assert pieces(text) == [("math", tex)]


def test_sentence_punctuation_stays_text():
    assert pieces("the twist R_j) and |x_i| = 0.") == [
        ("text", "the twist "), ("math", "R_j"), ("text", ") and "), ("math", "|x_i|"),
        ("text", " = 0.")]
    assert pieces("(a ratio F_i/) and (G_n)") == [
        ("text", "(a ratio "), ("math", "F_i"), ("text", "/) and "), ("math", "(G_n)")]


@pytest.mark.parametrize("name", ["design_atlas", "mobility.finite_motion_check",
                                  "URR2RRU_SLOW", "inverse_kinematics"])
def test_names_of_code_are_code(name):
    assert pieces(f"run {name} now") == [("text", "run "), ("code", name), ("text", " now")]


def test_papermill_parameters_are_code_when_named():
    assert pieces("a_deg and l_deg") == [("math", r"a_{\mathrm{deg}}"), ("text", " and "),
                                         ("math", r"l_{\mathrm{deg}}")]
    assert pieces("a_deg and l_deg", names={"a_deg", "l_deg"}) == [
        ("code", "a_deg"), ("text", " and "), ("code", "l_deg")]


def test_text_without_symbols_is_one_piece():
    assert pieces("plain words, 3.5 mm, θ11") == [("text", "plain words, 3.5 mm, θ11")]


def test_notation_writes_markdown_math_and_escapes_a_screw():
    assert notation("T_ii and $T_1") == r"$T_{ii}$ and $\$_{T1}$"   # a screw: $T_1
    assert notation("costs $5 for x_i") == r"costs \$5 for $x_i$"
    assert notation("rank G_n < 3") == "rank $G_n$ < 3"


def test_words_in_a_formula_are_operators_and_open_brackets_the_sentences():
    assert pieces("λ_i ≤ sin(θ_Timax + τ/2)") == [
        ("math", r"\lambda_i"), ("text", " ≤ sin("), ("math", r"\theta_{Ti\max}"),
        ("text", " + τ/2)")]
    assert pieces("acos(q_i·n_Ti/|q_i|)") == [
        ("math", r"\operatorname{acos}(q_i\cdot n_{Ti}/|q_i|)")]
    assert pieces("OCI_S = min_j κ_{j,S}") == [
        ("math", r"\mathrm{OCI}_S"), ("text", " = "), ("math", r"\min_j"), ("text", " "),
        ("math", r"\kappa_{j,S}")]
    assert pieces("OB_i") == [("math", "OB_i")]   # two points, not a name


def test_paths_are_code_and_addresses_text():
    assert pieces("see benchmarks/bench_design.py and C_j") == [
        ("text", "see "), ("code", "benchmarks/bench_design.py"), ("text", " and "),
        ("math", "C_j")]
    assert pieces("at https://example.org/a_b/x_y.html, T_ii") == [
        ("text", "at https://example.org/a_b/x_y.html, "), ("math", "T_{ii}")]


def test_test_names_with_capitals_are_code():
    assert pieces("test_eq29_G_layout fails") == [("code", "test_eq29_G_layout"),
                                                 ("text", " fails")]
    assert pieces("test_R2_entries") == [("code", "test_R2_entries")]
