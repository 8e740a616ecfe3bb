"""The two record types of the registry: an :class:`Erratum` (an error of the paper) and a
:class:`Claim` (a claim of the paper with a verdict computed from the errata and named
computations)."""

from __future__ import annotations

import re
from dataclasses import dataclass
from dataclasses import field

__all__ = ["RANKED", "SEVERITIES", "SEVERITY_MEANINGS", "VERDICTS", "WHERE_PATTERN", "Affect",
           "Claim", "Erratum", "Reading", "claim_maker", "verdict"]

WHERE_PATTERN = re.compile(
    r"^(eq\. \d+|eqs\. \d+–\d+|Table \d+|Fig\. \d+|§\d+(\.\d+)?|abstract|citation)$")
"""The forms of an entry's ``where``: an equation, a range of equations, a table, a
figure, a section, the abstract or the citation line (the front matter's "cite as")."""

VERDICTS = ("holds", "holds with corrections", "wrong")
"""A claim's verdict: it holds as printed; it holds once the errata it names are applied;
it does not hold."""

SEVERITIES = ("typo", "formula", "result", "conclusion", "ambiguity")
"""How much an erratum matters, from least to most grave (:data:`RANKED`), and the
ambiguities apart: what each means is :data:`SEVERITY_MEANINGS`."""

RANKED = SEVERITIES[:4]
"""The severities that rank, from least to most grave; ``ambiguity`` stands apart (a
reading, not an error of a given weight)."""

SEVERITY_MEANINGS = {
    "typo": "a slip that changes no result",
    "formula": "a printed formula is wrong, but the paper's results do not use it or "
               "survive it",
    "result": "a printed number, table or figure is wrong",
    "conclusion": "a claim the paper draws is wrong",
    "ambiguity": "the paper can be read in several ways (the entry states the readings and "
                 "which one each chapter implements)"}
"""What each severity means (the errata page's legend)."""

FATAL = ("result", "conclusion")
"""Severities that a correction cannot repair: a claim resting on one is wrong."""


def _one_line(record, *names):
    """Collapse the white space of the prose fields ``names`` of a frozen record (the
    modules may write long sentences as triple-quoted strings)."""
    for name in names:
        object.__setattr__(record, name, " ".join(getattr(record, name).split()))


@dataclass(frozen=True)
class Affect:
    """A later item of the paper that uses an erratum's wrong item.

    ``item`` is an equation, table, figure or section in the form of
    :data:`WHERE_PATTERN` ("eq. 24", "Table 1", "Fig. 10", "§8") or the id of a claim of
    the registry; ``wrong`` says whether that item is wrong because of the error (for a
    claim: whether its verdict is "wrong"); ``how`` says why in a sentence, with the
    numbers computed when the registry is built.
    """

    item: str
    wrong: bool
    how: str

    def __post_init__(self):
        _one_line(self, "how")


@dataclass(frozen=True)
class Reading:
    """One reading of an ambiguous passage (an erratum of severity ``ambiguity``).

    ``label`` names it ("(a)"), ``statement`` says what the passage means under it, and
    ``chapters`` lists the chapters of the book that implement it (notebook names, e.g.
    "workspace"; empty if none does).
    """

    label: str
    statement: str
    chapters: tuple = ()

    def __post_init__(self):
        _one_line(self, "statement")


@dataclass(frozen=True)
class Erratum:
    """One error of the paper.

    ``printed`` and ``corrected`` are LaTeX (math mode) or plain text; ``evidence`` is
    computed when the registry is built; ``test`` is a pytest node id relative to the
    repository root (the test fails on the printed version); ``severity`` is one of
    :data:`SEVERITIES`; ``affects`` (a tuple of :class:`Affect`) lists the later
    equations, tables, figures and claims that use the wrong item and whether they are
    wrong because of it; ``readings`` (a tuple of :class:`Reading`, ambiguities only)
    states the readings of the passage and which chapter implements each.
    """

    id: str
    where: str
    section: str
    title: str
    printed: str
    corrected: str
    evidence: str
    test: str
    severity: str
    affects: tuple = ()
    readings: tuple = ()

    def __post_init__(self):
        _one_line(self, "title", "evidence")


@dataclass(frozen=True)
class Claim:
    """A claim of the paper and what the computation says of it.

    ``holds_as_printed`` is computed by the caller from the package: the claim, as the
    paper states it, is confirmed. ``errata`` names the registry entries that explain a
    failure; ``evidence`` maps names to the computed numbers the verdict rests on;
    ``summary`` says it in a sentence. The verdict follows (:func:`verdict`).
    """

    id: str
    where: str
    statement: str
    chapter: str
    holds_as_printed: bool
    summary: str
    errata: tuple = ()
    evidence: dict = field(default_factory=dict)

    def __post_init__(self):
        _one_line(self, "summary")


def verdict(claim, severities):
    """The verdict of a claim, from its computed check and the severities of its errata
    (``severities``: id -> severity of the registry).

    'holds' when the computation confirms the claim as printed; otherwise 'wrong' when
    one of its errata is a ``result`` or ``conclusion`` error (or it names none), and
    'holds with corrections' when all of its errata can be corrected (typo, formula,
    ambiguity).
    """
    if claim.holds_as_printed:
        return VERDICTS[0]
    if claim.errata and not any(severities[i] in FATAL for i in claim.errata):
        return VERDICTS[1]
    return VERDICTS[2]


def claim_maker(printed, chapter):
    """A function ``make(id, holds_as_printed, summary, errata=(), evidence=None)`` that
    builds the :class:`Claim` ``id`` of a section: where and what the paper claims come
    from the paper layer's ``printed`` table (id -> (where, statement)), the chapter is
    the section's."""
    def make(id, holds_as_printed, summary, errata=(), evidence=None):
        where, statement = printed[id]
        return Claim(id, where, statement, chapter, bool(holds_as_printed), summary,
                     tuple(errata), dict(evidence or {}))
    return make
