"""Numbers as text, for the book, the errata evidence and the command line: one home for
how a computed value is shown (so that round-off never changes a printed digit)."""

from __future__ import annotations

import re

import numpy as np

__all__ = ["chapter_design", "cjk_joined", "degrees_list", "design_banner", "design_text",
           "format_small", "millimetres_list", "pose_text", "rounded", "signed"]


_CJK = "\u3000-\u303f\u4e00-\u9fff\uff00-\uffef"  # CJK punctuation, ideographs, full-width


def cjk_joined(text):
    """A quotation of the paper's Chinese text as it reads in print: the whitespace between
    two Chinese characters removed (the paper's text keeps a space where a printed line
    broke inside a word: "通 过对" for 通过对; Chinese puts no space between words)."""
    return re.sub(rf"(?<=[{_CJK}])\s+(?=[{_CJK}])", "", text)


def rounded(values, digits=3):
    """Round for display so that round-off cannot flip a printed digit or a sign:
    entries below 10^-digits / 2 become +0.0 (no -0.0)."""
    a = np.round(np.asarray(values, float), digits)
    return np.where(np.abs(a) < 0.5 * 10.0 ** -digits, 0.0, a)


def format_small(value, tol=1e-9):
    """'< tol' for round-off-sized values (so that printed text does not depend on the
    last bits of floating point), else 3 significant digits."""
    value = float(value)
    return f"< {tol:.0e}" if abs(value) < tol else f"{value:.3g}"


def signed(value, digits=0):
    """A number with a typographic minus (U+2212) when negative: '−15', '10'."""
    text = f"{float(value):.{digits}f}"
    return "\u2212" + text[1:] if text.startswith("-") and float(text) != 0 else text.lstrip("-")


def pose_text(beta, gamma, z0, digits=0):
    """A pose (β, γ [rad], z0 [mm]) as 'β = 10°, γ = −15°, z0 = 560 mm'."""
    return (f"β = {signed(np.degrees(beta), digits)}°, γ = {signed(np.degrees(gamma), digits)}°, "
            f"z0 = {signed(z0, digits)} mm")


def degrees_list(radians_or_degrees, digits=2):
    """Angles already in degrees as '12.40°, 30.99°' (one or many)."""
    return ", ".join(f"{v:.{digits}f}°" for v in np.atleast_1d(radians_or_degrees))


def millimetres_list(values, digits=2, unit=" mm"):
    """Lengths as '603.02 mm, 684.28 mm' (one or many)."""
    return ", ".join(f"{v:.{digits}f}{unit}" for v in np.atleast_1d(values))


def design_text(design):
    """A design's dimensions as a sentence: 'l = 400 mm, e1 = 250 mm, e2 = 400 mm,
    H = 50 mm, θ_Timax = 50°' (lengths to 0.01 mm, the limit to 0.01°, no float noise)."""
    def length(v):
        return f"{v:.2f}".rstrip("0").rstrip(".")
    limit = f"{np.degrees(design.joint_limit):.2f}".rstrip("0").rstrip(".")
    return (f"l = {length(design.l)} mm, e1 = {length(design.e1)} mm, "
            f"e2 = {length(design.e2)} mm, H = {length(design.H)} mm, θ_Timax = {limit}°")


def chapter_design(l, e1, e2, H, limit_deg):
    """The design a chapter studies, from its parameters cell (lengths [mm], the joint
    limit θ_Timax [deg]): a :class:`urr2rru.geometry.Design` (validated)."""
    from .geometry import Design
    return Design(l=l, e1=e1, e2=e2, H=H, joint_limit=float(np.radians(limit_deg)))


def _is_paper(design):
    from .geometry import PAPER_DESIGN
    return all(np.isclose(getattr(design, k), getattr(PAPER_DESIGN, k), rtol=0, atol=1e-12)
               for k in ("l", "e1", "e2", "H", "joint_limit"))


def design_banner(design):
    """The sentence at the top of a chapter: the design under study, and, when it is not
    the paper's, what differs and that the paper's printed numbers and errata are compared
    at the paper's design (its formulas at the design under study)."""
    from .geometry import PAPER_DESIGN
    if _is_paper(design):
        return f"The design under study is the paper's: {design_text(design)}."
    changed = []
    for key, name, unit in (("l", "l", " mm"), ("e1", "e1", " mm"), ("e2", "e2", " mm"),
                            ("H", "H", " mm"), ("joint_limit", "θ_Timax", "°")):
        a, b = getattr(PAPER_DESIGN, key), getattr(design, key)
        if not np.isclose(a, b, rtol=0, atol=1e-12):
            if key == "joint_limit":
                a, b = np.degrees(a), np.degrees(b)
            changed.append(f"{name} {a:g}{unit} → {b:g}{unit}")
    return (f"**The design under study is not the paper's**: {design_text(design)} "
            f"({', '.join(changed)}). The paper's printed numbers (its tables, figures and "
            f"claims) and its errata are about the paper's design ({design_text(PAPER_DESIGN)}): "
            "below they are compared at the paper's design, and say so; the paper's printed "
            "formulas are evaluated for the design under study.")
