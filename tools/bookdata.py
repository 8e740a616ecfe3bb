"""What the book needs from the repository itself (the package never reads repository
files): the source of the test behind each erratum, and the provenance of a build (git
commit, locked dependency versions).

The chapters import it with ``sys.path.insert(0, "../tools")`` (they run in notebooks/).
"""

from __future__ import annotations

import ast
import datetime as _dt
import platform
import re
import subprocess
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
"""The repository root."""

MAIN_DEPENDENCIES = ("numpy", "scipy", "sympy", "matplotlib", "pandas", "jupyter-book",
                     "sphinx", "myst-nb", "nbval", "pytest", "hypothesis")
"""The dependencies whose locked versions the provenance page shows."""


def erratum_test_source(entry, root=ROOT):
    """The source of the test that backs an erratum (its function, decorators included),
    read from the repository's ``tests/``; None if the file or function is missing."""
    path, _, name = entry.test.partition("::")
    name = name.split("[")[0]
    file = Path(root) / path
    if not file.is_file():
        return None
    text = file.read_text()
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.FunctionDef) and node.name == name:
            start = min([d.lineno for d in node.decorator_list] + [node.lineno])
            # the lint pragmas (noqa comments) are the repository's, not the reader's
            return "\n".join(re.sub(r"\s*# noqa\b.*$", "", line)
                             for line in text.splitlines()[start - 1:node.end_lineno])
    return None


def locked_versions(lock=ROOT / "environment.lock", names=MAIN_DEPENDENCIES):
    """Pinned versions of ``names`` read from ``environment.lock`` (name -> version)."""
    text = Path(lock).read_text()
    out = {}
    for name in names:
        m = re.search(rf"^{re.escape(name)}==([^\s\\]+)", text, flags=re.MULTILINE | re.IGNORECASE)
        out[name] = m.group(1) if m else None
    return out


def git_commit(root=ROOT):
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


def provenance():
    """A dict describing this build (JSON-ready)."""
    import urr2rru
    from urr2rru.position import kernel_backend

    sha, dirty = git_commit()
    return {
        "urr2rru": urr2rru.__version__,
        "git_commit": sha,
        "git_dirty": dirty,
        "python": platform.python_version(),
        "platform": platform.platform(terse=True),
        "batch_ik_kernel": kernel_backend(),
        "locked": locked_versions(),
        "executed_utc": _dt.datetime.now(_dt.UTC).strftime("%Y-%m-%d %H:%M:%S UTC"),
    }


def citation(cff=ROOT / "CITATION.cff"):
    """How to cite, from ``CITATION.cff``: a dict with ``text`` (this companion, one
    line), ``bibtex`` (the companion as @software and its ``preferred-citation``, the
    paper, as @article) and ``repository`` (its ``repository-code``, or None: the file
    declares no public address)."""
    import yaml

    meta = yaml.safe_load(Path(cff).read_text(encoding="utf-8"))

    def names(people):
        return " and ".join("{" + p["name"] + "}" if "name" in p
                            else f"{p['family-names']}, {p['given-names']}" for p in people)

    def short(people):
        return ", ".join(p.get("name") or f"{p['family-names']} {p['given-names']}"
                         for p in people)

    def bib(kind, key, fields):
        body = ",\n".join(f"  {k} = {{{v}}}" for k, v in fields if v is not None)
        return f"@{kind}{{{key},\n{body}\n}}"

    repo = meta.get("repository-code")
    soft = bib("software", "urr2rru", [("author", names(meta["authors"])),
                                      ("title", meta["title"]), ("version", meta["version"]),
                                      ("url", repo)])
    out = [soft]
    text = f"{short(meta['authors'])}. {meta['title']}. Version {meta['version']}."
    paper = meta.get("preferred-citation")
    if paper:
        first = paper["authors"][0]["family-names"].lower()
        out.append(bib("article", f"{first}{paper['year']}", [
            ("author", names(paper["authors"])), ("title", paper["title"]),
            ("journal", paper["journal"]), ("year", paper["year"]),
            ("volume", paper.get("volume")), ("number", paper.get("issue")),
            ("pages", f"{paper['start']}--{paper['end']}" if "start" in paper else None),
            ("doi", paper.get("doi"))]))
    return {"text": text, "bibtex": "\n\n".join(out), "repository": repo,
            "message": meta.get("message")}
