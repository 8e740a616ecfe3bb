from urr2rru.claims import claims, frame
from urr2rru.errata import WHERE_PATTERN, registry


def test_claims_are_well_formed():
    ids = {e.id for e in registry()}
    seen = set()
    for c in claims():
        assert c.id not in seen
        seen.add(c.id)
        assert c.verdict in ("holds", "holds with corrections", "wrong"), c
        assert WHERE_PATTERN.match(c.where), c.where
        assert set(c.errata) <= ids, (c.id, set(c.errata) - ids)
        # a claim that needs corrections or is wrong names the errata that say why
        assert c.verdict == "holds" or c.errata, c.id
    assert len(frame()) == len(claims())
