"""Where a build of the book comes from: package version, git commit, locked
dependency versions, interpreter and the time the notebooks ran."""

from __future__ import annotations

import datetime as _dt
import platform
import re
import subprocess
from pathlib import Path

from . import __version__

__all__ = ["MAIN_DEPENDENCIES", "locked_versions", "git_commit", "provenance"]

MAIN_DEPENDENCIES = ("numpy", "scipy", "sympy", "matplotlib", "pandas", "jupyter-book",
                     "sphinx", "myst-nb", "nbval", "pytest", "hypothesis")
"""The dependencies whose locked versions the provenance page shows."""

_ROOT = Path(__file__).resolve().parents[2]


def locked_versions(lock=_ROOT / "environment.lock", names=MAIN_DEPENDENCIES):
    """Pinned versions of ``names`` read from ``environment.lock`` (name -> version)."""
    text = Path(lock).read_text()
    out = {}
    for name in names:
        m = re.search(rf"^{re.escape(name)}==([^\s\\]+)", text, flags=re.MULTILINE | re.IGNORECASE)
        out[name] = m.group(1) if m else None
    return out


def git_commit(root=_ROOT):
    """(commit hash, dirty flag) of the working tree, or (None, None) outside git."""
    try:
        sha = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True,
                             text=True, check=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain",
                                "--untracked-files=no"], capture_output=True, text=True,
                               check=True, timeout=10).stdout.strip() != ""
        return sha, dirty
    except (OSError, subprocess.SubprocessError):
        return None, None


def _kernel():
    from .position import kernel_backend
    return kernel_backend()


def provenance():
    """A dict describing this build (JSON-ready)."""
    sha, dirty = git_commit()
    return {
        "urr2rru": __version__,
        "git_commit": sha,
        "git_dirty": dirty,
        "python": platform.python_version(),
        "platform": platform.platform(terse=True),
        "batch_ik_kernel": _kernel(),
        "locked": locked_versions(),
        "executed_utc": _dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M:%S UTC"),
    }
