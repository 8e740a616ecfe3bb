from urr2rru.errata import WHERE_PATTERN
from urr2rru.errata import claim_records
from urr2rru.errata import claims
from urr2rru.errata import registry
from urr2rru.errata import verdicts
from urr2rru.errata.render import claims_frame


def test_claims_are_well_formed():
    ids = {e.id for e in registry()}
    seen = set()
    for c in claims():
        assert c.id not in seen
        seen.add(c.id)
        assert verdicts()[c.id] in ("holds", "holds with corrections", "wrong"), c
        assert WHERE_PATTERN.match(c.where), c.where
        assert set(c.errata) <= ids, (c.id, set(c.errata) - ids)
        # a claim that needs corrections or is wrong names the errata that say why
        assert verdicts()[c.id] == "holds" or c.errata, c.id
    assert len(claims_frame()) == len(claims())
    assert [r["verdict"] for r in claim_records()] == [verdicts()[c.id] for c in claims()]


def test_severities_are_consistent_with_the_claims():
    """A `conclusion` is a claim of the paper that is wrong: some claim names the entry and
    its verdict is not 'holds'. A `typo` changes no result (nothing it affects is wrong); a
    `formula` error leaves every table, figure and claim right; a `result` or `conclusion`
    error makes something the paper states wrong."""
    judged = verdicts()
    naming = {e.id: [c.id for c in claims() if e.id in c.errata] for e in registry()}
    ids = {c.id for c in claims()}
    for e in registry():
        wrong = [a.item for a in e.affects if a.wrong]
        if e.severity == "conclusion":
            assert any(judged[c] != "holds" for c in naming[e.id]), e.id
        if e.severity == "typo":
            assert not wrong, (e.id, wrong)
        if e.severity == "formula":
            stated = [i for i in wrong if i in ids or i.startswith(("Table", "Fig."))]
            assert not stated, (e.id, stated)
        if e.severity in ("result", "conclusion"):
            assert wrong, e.id


def test_affects_agree_with_the_claims():
    """Each claim that names an erratum appears in that erratum's affects, marked wrong
    exactly when the claim's verdict is 'wrong'; an erratum that a claim does not name
    marks it not wrong (the claim is not wrong because of it). Every other item is an
    equation, table, figure or section in the form of WHERE_PATTERN."""
    judged = verdicts()
    by_id = {c.id: c for c in claims()}
    entries = {e.id: e for e in registry()}
    for c in claims():
        for eid in c.errata:
            marks = [a.wrong for a in entries[eid].affects if a.item == c.id]
            assert marks == [judged[c.id] == "wrong"], (c.id, eid, marks)
    for e in registry():
        assert isinstance(e.affects, tuple), e.id
        if e.severity != "typo":
            assert e.affects, e.id
        for a in e.affects:
            assert a.how.strip(), (e.id, a.item)
            if a.item in by_id:
                assert a.wrong == (e.id in by_id[a.item].errata
                                   and judged[a.item] == "wrong"), (e.id, a.item)
            else:
                assert WHERE_PATTERN.match(a.item), (e.id, a.item)


def test_ambiguities_state_their_readings():
    """An ambiguity states at least two readings and which chapter implements each; its own
    chapter implements one of them. No other entry has readings."""
    import pathlib

    from urr2rru.errata.render import chapter_of
    root = pathlib.Path(__file__).resolve().parents[1]
    toc = (root / "book" / "_toc.yml").read_text()
    ambiguous = [e for e in registry() if e.severity == "ambiguity"]
    assert len(ambiguous) >= 8
    for e in registry():
        if e.severity != "ambiguity":
            assert not e.readings, e.id
            continue
        assert len(e.readings) >= 2, e.id
        assert len({r.label for r in e.readings}) == len(e.readings), e.id
        implemented = {ch for r in e.readings for ch in r.chapters}
        assert chapter_of(e)[1] in implemented, e.id
        for r in e.readings:
            assert r.statement.strip(), (e.id, r.label)
            for ch in r.chapters:
                assert f"notebooks/{ch}" in toc, (e.id, ch)
