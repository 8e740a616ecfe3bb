"""``urr2rru errata`` and ``urr2rru claims``: the registry of the paper's errors and its
claims with computed verdicts."""

from __future__ import annotations

from ..errata import claim_records
from ..errata import records
from .arguments import add_json

__all__ = ["claims", "errata", "register"]


def register(subparsers):
    """Add ``errata`` and ``claims``."""
    p = subparsers.add_parser("errata", help="the errata registry")
    add_json(p)
    p.set_defaults(handler=errata)
    p = subparsers.add_parser("claims", help="the paper's claims with computed verdicts")
    add_json(p)
    p.set_defaults(handler=claims)


def errata(args):
    """Every erratum (id, where, title; with --json every field)."""
    recs = records()
    if args.json:
        return recs
    return "\n".join(f"{r['id']:24s} {r['where']:9s} {r['title']}" for r in recs)


def claims(args):
    """Every claim: id, where, verdict, statement (with --json: errata and evidence too)."""
    recs = claim_records()
    if args.json:
        return recs
    return "\n".join(f"{r['id']:22s} {r['where']:10s} {r['verdict']:22s} {r['statement']}"
                     for r in recs)
