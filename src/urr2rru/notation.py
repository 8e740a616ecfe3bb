"""The book's notation for symbols written as plain text: one home for every page.

The registry's strings and the chapters' prose write symbols with ASCII subscripts
(``T_ii``, ``θ_Timax``, ``σ_min(G_n)``, ``|B_iA_i|``, ``J_qᵀ``); a reader should see
them typeset (:math:`T_{ii}`, :math:`\\theta_{Ti\\max}`). Names of the package's code
(``design_atlas``, ``mobility.finite_motion_check``, ``URR2RRU_SLOW``) are code, never
math.

- :func:`pieces` cuts a plain text into ``(kind, text)`` runs: ``"text"``, ``"math"`` (TeX,
  :func:`tex`) and ``"code"`` (an identifier). The book's Sphinx extension
  ``book/_ext/prose_notation.py`` builds its ``math`` and ``literal`` nodes from it.
- :func:`notation` is the Markdown form of the math runs (``$T_{ii}$``) that the errata
  page's renderer (:mod:`urr2rru.errata.render`) writes.
"""

from __future__ import annotations

import re

__all__ = ["IDENTIFIER", "notation", "pieces", "tex"]

_GREEK = {"α": r"\alpha", "β": r"\beta", "γ": r"\gamma", "δ": r"\delta", "ε": r"\varepsilon",
          "η": r"\eta", "θ": r"\theta", "κ": r"\kappa", "λ": r"\lambda", "μ": r"\mu",
          "ν": r"\nu", "ξ": r"\xi", "π": r"\pi", "ρ": r"\rho", "σ": r"\sigma", "τ": r"\tau",
          "φ": r"\varphi", "χ": r"\chi", "ψ": r"\psi", "ω": r"\omega", "Γ": r"\Gamma",
          "Δ": r"\Delta", "Θ": r"\Theta", "Λ": r"\Lambda", "Σ": r"\Sigma", "Φ": r"\Phi",
          "Ψ": r"\Psi", "Ω": r"\Omega"}
_SIGNS = {"−": "-", "±": r"\pm ", "½": r"\tfrac12 ", "∂": r"\partial ", "·": r"\cdot ",
          "²": "^2", "ᵀ": "^T", "$": r"\$"}
_INVERSE = "⁻¹"
_DOT = "\u0307"   # a combining dot above: θ̇
_LETTER = "A-Za-z" + "".join(_GREEK)
_GREEK_LETTERS = "".join(_GREEK)
_CANDIDATE = re.compile(rf"[{_LETTER}0-9_−±½∂·²ᵀ⁻¹{_DOT}$|()/=+]+")
_SUBSCRIPTED = re.compile(rf"[{_LETTER}]{_DOT}?_[A-Za-z0-9{_GREEK_LETTERS}]")
IDENTIFIER = re.compile(r"(?<![\w.])[a-z][a-z0-9]+(?:\.[a-z_][a-z0-9_]*)*_[a-z0-9_]*"
                        r"[a-z0-9](?![\w.])")
"""A name of the package's code with an underscore (``mobility.finite_motion_check``,
``input_t``): shown as a code span, not as math."""
_CONSTANT = re.compile(r"(?<![\w.])[A-Z][A-Z0-9]+(?:_[A-Z0-9]+)*_[A-Z0-9]{2,}(?![\w.])")
"""An upper-case name with an underscore and a stem of two or more characters
and a last part of two or more (``URR2RRU_SLOW``; not ``OCI_S``, the index of a subset,
nor ``V_GTW``, a letter with a subscript): an environment variable or a constant, code."""
_NAME = re.compile(r"(?<![\w.])[a-z][a-z0-9]+_[A-Za-z0-9_]*[A-Za-z0-9](?![\w.])")
"""Other names of code: a lower-case stem with any case after it (``test_eq29_G_layout``)."""
_PATH = re.compile(r"(?<![\w./-])(?:[\w.-]+/)*[\w.-]*_[\w.-]*\.(?:py|md|ipynb|json|csv|png|svg|"
                   r"html|tex|pdf|ya?ml|toml|txt|npz|c|h)(?![\w.])")
"""A file's name or path with an underscore (``benchmarks/bench_design.py``): code."""
_URL = re.compile(r"\b(?:https?|file|ftp)://\S+")
"""An address: code's neighbour, never math."""
_SYMBOL = re.compile(rf"(\$?)((?<![A-Za-z])(?:[A-Z]{{3,}}|[a-z]{{2,}})(?![a-z])|[{_LETTER}])"
                     rf"({_DOT}?)(?:_([A-Z]?[a-z0-9]+|[A-Z]{{2,}}|[A-Z{_GREEK_LETTERS}])|(\d+))?")
"""A symbol: a letter (or a word: ``sin``, ``min``, ``OCI``; two capitals are two points,
``OB_i``), a combining dot, and a subscript written after ``_`` or as digits (``θ11``)."""
_OPERATOR_SUBSCRIPT = re.compile(r"(?:min|max)_[a-z0-9]")
"""``min_j``: an operator with a subscript, not a name of code."""
_OPERATORS = {"sin", "cos", "tan", "min", "max", "exp", "log", "det", "dim", "arg", "ker"}
_BRACED = re.compile(rf"(?<![\w\\^$])([{_LETTER}])_\{{([A-Za-z0-9{_GREEK_LETTERS},]+)\}}")
"""A subscript already written in braces (``R_{j,S}``)."""


def _subscript(sub):
    """TeX of a subscript written in ASCII: ``ii``, ``n``, ``1``, ``Ti``, ``θ``; ``min``,
    ``max`` (a trailing one too: ``Timax``) as operators; a word (``tol``) or an upper-case
    abbreviation (``GTW``) as upright text."""
    if sub in ("min", "max"):
        tex = "\\" + sub
    elif len(sub) > 3 and sub[-3:] in ("min", "max"):
        tex = sub[:-3] + "\\" + sub[-3:]
    elif len(sub) >= 3 and sub.isalpha() and (sub.islower() or sub.isupper()):
        tex = rf"\mathrm{{{sub}}}"
    else:
        tex = "".join(_GREEK.get(c, c) for c in sub)
        return tex if len(sub) == 1 else "{" + tex + "}"
    return tex if len(tex) == 1 else "{" + tex + "}"


def _signs(text):
    return "".join(_SIGNS.get(c, c) for c in text.replace(_INVERSE, "^{-1}"))


def tex(chunk):
    """TeX of a formula written as plain text with ASCII subscripts (``−½∂F_i/∂θ_i``,
    ``|B_iA_i|``, ``R_Y(−θ11)``, ``J_qᵀ``, ``K_θ⁻¹``, ``$O_k`` a screw): a letter's
    subscript (``_ii``, or its digits, ``θ11``) as a TeX subscript, Greek letters and signs
    as TeX commands, a combining dot as ``\\dot``."""
    braced = _BRACED.fullmatch(chunk)
    if braced:
        letter, sub = braced.groups()
        return _GREEK.get(letter, letter) + "_{" + "".join(_GREEK.get(c, c) for c in sub) + "}"
    out, k = "", 0
    for m in _SYMBOL.finditer(chunk):
        out += _signs(chunk[k:m.start()])
        screw, letter, dot, sub, digits = m.groups()
        base = _GREEK.get(letter, letter)
        if len(letter) > 1:   # a word: an operator (sin, min), a name (acos) or OCI
            base = ("\\" + letter if letter in _OPERATORS else
                    rf"\operatorname{{{letter}}}" if letter.islower() else
                    rf"\mathrm{{{letter}}}")
        if dot:
            base = rf"\dot{{{base}}}"
        if screw:  # a screw: the letter joins the subscript ($O_k: \$_{Ok})
            out += r"\$_{" + letter + (sub or digits or "") + "}"
        else:
            sub = sub or digits
            out += base + ("" if sub is None else "_" + _subscript(sub))
            if base.startswith("\\") and not dot and sub is None and m.end() < len(chunk) \
                    and chunk[m.end()].isalpha():
                out += " "
        k = m.end()
    return out + _signs(chunk[k:])



def _math_pieces(text):
    """[("text" | "math", str)] of a plain text without code: each run of symbols that holds
    an ASCII subscript as math (its TeX, :func:`tex`), the brackets, bars, ``=`` and ``/``
    that belong to the sentence left out of it."""
    out, k = [], 0
    spans = sorted([(m.start(), m.end(), True) for m in _BRACED.finditer(text)]
                   + [(m.start(), m.end(), False) for m in _CANDIDATE.finditer(text)])
    for start, end, braced in spans:
        if start < k:
            continue
        chunk = text[start:end]
        if not braced:
            if not _SUBSCRIPTED.search(chunk):
                continue
            # punctuation that belongs to the sentence: an unbalanced bracket or bar at an end
            while chunk[:1] == "(" and chunk.count("(") > chunk.count(")") or \
                    chunk[:1] == "|" and chunk.count("|") % 2:
                chunk, start = chunk[1:], start + 1
            while chunk[-1:] in ("=", "/") and chunk or \
                    chunk[-1:] == ")" and chunk.count(")") > chunk.count("(") or \
                    chunk[-1:] == "|" and chunk.count("|") % 2:
                chunk, end = chunk[:-1], end - 1
            if not _SUBSCRIPTED.search(chunk):
                continue
            if end < len(text) and text[end] == "{":   # R_{j,S}: the braced match's
                continue
        if start > k:
            out.append(("text", text[k:start]))
        for part, is_math in _balanced(chunk) if not braced else [(chunk, 1)]:
            if is_math and _SUBSCRIPTED.search(part) or braced:
                out.append(("math", tex(part)))
            elif part:
                out.append(("text", part))
        k = end
    if k < len(text):
        out.append(("text", text[k:]))
    return out


def _balanced(chunk):
    """[(part, 1)] the runs of a chunk between its unmatched brackets, [(bracket, 0)] those
    (``sin(θ_Timax``: ``sin(`` is the sentence's, ``θ_Timax`` a symbol)."""
    opened, cut = [], set()
    for i, c in enumerate(chunk):
        if c == "(":
            opened.append(i)
        elif c == ")":
            if opened:
                opened.pop()
            else:
                cut.add(i)
    cut |= set(opened)
    out, last = [], 0
    for i in sorted(cut):
        out += [(chunk[last:i], 1), (chunk[i], 0)]
        last = i + 1
    out.append((chunk[last:], 1))
    merged = []   # a run without a symbol joins the text around it
    for part, is_math in out:
        if not part:
            continue
        kind = 1 if is_math and _SUBSCRIPTED.search(part) else 0
        if merged and merged[-1][1] == kind == 0:
            merged[-1] = (merged[-1][0] + part, 0)
        else:
            merged.append((part, kind))
    return merged


def pieces(text, names=()):
    """A plain text cut into ``[(kind, text)]`` runs, kind ``"text"``, ``"math"`` (the TeX
    of a symbol written with an ASCII subscript: ``κ_j`` -> ``\\kappa_j``) or ``"code"`` (a
    name of code: :data:`IDENTIFIER`, an upper-case name like ``URR2RRU_SLOW``, or one of
    ``names``, e.g. a chapter's papermill parameters ``a_deg``). Brackets a run does not
    close, and ``=`` or ``/`` at its end, are the sentence's: text."""
    code = [IDENTIFIER, _NAME, _CONSTANT, _PATH]
    if names:
        code.append(re.compile(r"(?<![\w.])(?:" + "|".join(
            re.escape(n) for n in sorted(names, key=len, reverse=True)) + r")(?![\w.])"))
    spans = sorted((m.start(), m.end()) for rx in code for m in rx.finditer(text)
                   if not _OPERATOR_SUBSCRIPT.fullmatch(m.group(0)))
    urls = [(m.start(), m.end()) for m in _URL.finditer(text)]
    out, k = [], 0
    for start, end in sorted(spans + [(a, -b) for a, b in urls]):
        if start < k:
            continue
        if end < 0:   # an address stays text
            out += _math_pieces(text[k:start]) + [("text", text[start:-end])]
            k = -end
            continue
        out += _math_pieces(text[k:start])
        out.append(("code", text[start:end]))
        k = end
    out += _math_pieces(text[k:])
    merged = []
    for kind, run in out:
        if merged and kind == merged[-1][0] == "text":
            merged[-1] = ("text", merged[-1][1] + run)
        elif run:
            merged.append((kind, run))
    return merged


def notation(text):
    """Plain text (no code spans) for Markdown, its symbols with ASCII subscripts (``T_ii``,
    ``θ_Timax``, ``σ_min(G_n)``, ``−½∂F_i/∂θ_i``) set as inline math in the book's notation
    (:func:`tex`: ``$T_{ii}$``, ``$\\theta_{Ti\\max}$``); every other ``$`` (a screw's)
    escaped. The registry's strings stay as they are (the JSON export keeps them): this is
    how the book shows them."""
    return "".join(f"${run}$" if kind == "math" else run.replace("$", r"\$")
                   for kind, run in _math_pieces(text))
