from importlib.metadata import version

from urr2rru.provenance import MAIN_DEPENDENCIES, git_commit, locked_versions, provenance


def test_locked_versions_are_the_installed_ones():
    """The lock the page reports is what the venv runs (installed from it)."""
    locked = locked_versions()
    for name in MAIN_DEPENDENCIES:
        assert locked[name] is not None, name
        assert version(name) == locked[name], name


def test_provenance_fields():
    info = provenance()
    sha, _ = git_commit()
    assert info["git_commit"] == sha and (sha is None or len(sha) == 40)
    assert info["executed_utc"].endswith("UTC")
