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
