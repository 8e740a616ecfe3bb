import sys
from importlib.metadata import version
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tools"))

from bookdata import MAIN_DEPENDENCIES  # noqa: E402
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
