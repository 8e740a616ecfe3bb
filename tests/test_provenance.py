import sys
from importlib.metadata import version
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))

from bookdata import MAIN_DEPENDENCIES  # noqa: E402
from bookdata import citation  # noqa: E402
from bookdata import git_commit  # noqa: E402
from bookdata import locked_versions  # noqa: E402
from bookdata import provenance  # noqa: E402


def test_locked_versions_are_the_installed_ones():
    """The lock the page reports is what the venv runs (installed from it)."""
    locked = locked_versions()
    for name in MAIN_DEPENDENCIES:
        assert locked[name] is not None, name
        assert version(name) == locked[name], name


def test_provenance_fields():
    info = provenance()
    sha, _ = git_commit()
    assert info["git_commit"] == sha
    assert (sha is None or len(sha) == 40)
    assert info["executed_utc"].endswith("UTC")


def test_citation_is_the_cff_file(tmp_path):
    """The landing page's citation says what CITATION.cff says (a file written here, so
    that the test does not restate the repository's one)."""
    cff = tmp_path / "CITATION.cff"
    cff.write_text("cff-version: 1.2.0\nmessage: Cite us.\ntitle: T\nversion: 2.0\n"
                   "authors:\n  - name: Team\nrepository-code: https://example.org/r\n"
                   "preferred-citation:\n  type: article\n  title: P\n  authors:\n"
                   "    - family-names: Li\n      given-names: Wei\n  journal: J\n"
                   "  year: 2001\n  start: 3\n  end: 4\n  doi: 10.1/x\n")
    c = citation(cff)
    assert c["repository"] == "https://example.org/r"
    assert c["text"] == "Team. T. Version 2.0."
    assert "@software{urr2rru," in c["bibtex"]
    assert "url = {https://example.org/r}" in c["bibtex"]
    assert "@article{li2001," in c["bibtex"]
    assert "author = {Li, Wei}" in c["bibtex"]
    assert "pages = {3--4}" in c["bibtex"]
    assert "doi = {10.1/x}" in c["bibtex"]
    assert "volume" not in c["bibtex"]
