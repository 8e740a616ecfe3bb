"""The system set-up of `make test` (tools/setup_system.sh) and the Makefile's use of it.

Run with a PATH of its own: a folder of links to every command of the real PATH except
the ones a test hides (Chromium, xelatex, apt-get, ...), so that a missing tool is seen
as on a fresh machine, whatever this machine has. Installing is either off
(URR2RRU_NO_INSTALL=1) or done by a fake apt-get that "installs" a command into that
folder: no test here installs anything on the machine.
"""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "tools" / "setup_system.sh"
BASH = shutil.which("bash") or "/bin/bash"
CHROMIUM = ("chromium", "chromium-browser")


def fake_path(folder, hide=(), add=None):
    """A folder of links to every command on PATH but those in ``hide``, plus ``add``
    (name -> script text) written there; returns the folder as a PATH value."""
    folder.mkdir()
    for directory in os.environ.get("PATH", "").split(os.pathsep):
        if not directory or not Path(directory).is_dir():
            continue
        for entry in Path(directory).iterdir():
            target = folder / entry.name
            if (entry.name in hide or target.exists() or target.is_symlink()
                    or not os.access(entry, os.X_OK) or entry.is_dir()):
                continue
            target.symlink_to(entry)
    for name, text in (add or {}).items():
        (folder / name).write_text(text)
        (folder / name).chmod(0o755)
    return str(folder)


def environment(path, **extra):
    """The test's environment: no URR2RRU_ switch of the caller (.ci/run sets the REQUIRE
    ones), no make of the caller (its jobserver), this PATH."""
    env = {k: v for k, v in os.environ.items()
           if not k.startswith("URR2RRU_") and k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL")}
    env.update(PATH=path, **extra)
    return env


def setup(path, *steps, **extra):
    return subprocess.run([BASH, str(SCRIPT), *steps], env=environment(path, **extra),
                          capture_output=True, text=True, timeout=120)


@pytest.fixture
def no_chromium(tmp_path):
    return fake_path(tmp_path / "bin", hide=CHROMIUM)


def test_missing_chromium_without_install_is_one_clear_line(no_chromium, tmp_path):
    run = setup(no_chromium, "browser", URR2RRU_NO_INSTALL="1",
                URR2RRU_SETUP_LOG=str(tmp_path / "log"))
    assert run.returncode == 1
    lines = run.stderr.splitlines()
    assert len(lines) == 1, run.stderr
    line = lines[0]
    assert line.startswith("setup: missing Chromium (chromium)")
    assert "URR2RRU_NO_INSTALL=1" in line  # why it did not install
    assert "apt-get install --no-install-recommends chromium" in line  # what and how
    assert "URR2RRU_SKIP_BROWSER=1" in line  # the opt-out
    assert "URR2RRU_SKIP_PDF" not in line  # the PDF step was not asked for
    assert "installing" not in run.stdout
    assert not (tmp_path / "log").exists()  # apt-get was not run


def test_opt_out_says_what_is_skipped_and_succeeds(no_chromium):
    run = setup(no_chromium, "browser", URR2RRU_NO_INSTALL="1", URR2RRU_SKIP_BROWSER="1")
    assert run.returncode == 0, run.stderr
    assert run.stderr == ""
    assert run.stdout.splitlines() == [
        "setup: URR2RRU_SKIP_BROWSER=1: skipping the headless-Chromium checks "
        "(make book-browser: every page, the explorer, the interactive figures)"]


def test_a_required_step_cannot_be_skipped(no_chromium):
    run = setup(no_chromium, "browser", URR2RRU_SKIP_BROWSER="1", URR2RRU_REQUIRE_BROWSER="1")
    assert run.returncode == 2
    assert "a required step cannot be skipped" in run.stderr


def test_missing_tex_names_the_pdf_opt_out(tmp_path):
    path = fake_path(tmp_path / "bin", hide=("xelatex", "pdftotext"))
    run = setup(path, URR2RRU_NO_INSTALL="1")
    assert run.returncode == 1
    (line,) = run.stderr.splitlines()
    assert "TeX Live (texlive-xetex" in line
    assert "poppler (poppler-utils)" in line
    assert "URR2RRU_SKIP_PDF=1" in line
    # With the PDF step skipped, only the browser step is checked (not hidden here:
    # whether this machine has Chromium decides the status, the skip line is printed).
    run = setup(path, URR2RRU_NO_INSTALL="1", URR2RRU_SKIP_PDF="1")
    assert "setup: URR2RRU_SKIP_PDF=1: skipping the PDF book (make pdf)" in run.stdout
    assert "TeX Live" not in run.stderr


FAKE_APT = """#!/bin/bash
# Fails an install until `update` ran (a fresh image has no package lists), then
# "installs" chromium as a command in its own folder.
here=$(dirname "$0")
echo "apt-get $*" >> "$here/apt.calls"
case " $* " in
    *" update "*) touch "$here/apt.updated" ;;
    *" install "*)
        [ -e "$here/apt.updated" ] || { echo "E: Unable to locate package chromium"; exit 100; }
        printf '#!/bin/sh\\necho fake chromium\\n' > "$here/chromium"
        chmod +x "$here/chromium" ;;
esac
"""
FAKE_SUDO = """#!/bin/bash
[ "$1" = -n ] && shift
exec "$@"
"""
FAKE_FC_LIST = """#!/bin/sh
echo "WenQuanYi Zen Hei"
"""


def test_missing_chromium_is_installed_with_one_line(tmp_path):
    path = fake_path(tmp_path / "bin", hide=(*CHROMIUM, "apt-get", "sudo", "fc-list"),
                     add={"apt-get": FAKE_APT, "sudo": FAKE_SUDO, "fc-list": FAKE_FC_LIST})
    run = setup(path, "browser", URR2RRU_SETUP_LOG=str(tmp_path / "log"))
    assert run.returncode == 0, run.stderr + run.stdout
    lines = run.stdout.splitlines()
    assert lines[0] in ("setup: installing Chromium (chromium) with apt-get",
                        "setup: installing Chromium (chromium) with sudo apt-get")
    assert lines[1].startswith("setup: installed chromium in ")
    assert len(lines) == 2
    calls = (tmp_path / "bin" / "apt.calls").read_text().splitlines()
    assert [c.split()[-1] for c in calls] == ["chromium", "update", "chromium"]
    assert "install --no-install-recommends chromium" in calls[0]
    # Now present: nothing to do, one line.
    again = setup(path, "browser", URR2RRU_NO_INSTALL="1")
    assert again.returncode == 0, again.stderr
    assert again.stdout == "setup: present: Chromium and the CJK font\n"


def make_book_browser(path, **extra):
    """`make book-browser` as a user runs it, the venv taken as it is (-o: not rebuilt)."""
    make = shutil.which("make")
    if make is None:
        pytest.skip("no make")
    return subprocess.run([make, "--no-print-directory", "-o", ".venv/.kernel", "-o",
                           ".venv/.stamp", "book-browser"], cwd=ROOT,
                          env=environment(path, **extra), capture_output=True, text=True,
                          timeout=300)


def test_make_book_browser_without_chromium_stops_with_the_line(no_chromium):
    run = make_book_browser(no_chromium, URR2RRU_NO_INSTALL="1")
    out = run.stdout + run.stderr
    assert run.returncode != 0
    assert "setup: missing Chromium (chromium)" in out
    assert "pytest" not in out  # stopped before pytest (its exit 5: all skipped)
    assert "collected" not in out


def test_make_book_browser_opted_out_is_the_skip_line_and_zero(no_chromium):
    run = make_book_browser(no_chromium, URR2RRU_NO_INSTALL="1", URR2RRU_SKIP_BROWSER="1")
    assert run.returncode == 0, run.stdout + run.stderr
    assert "setup: URR2RRU_SKIP_BROWSER=1: skipping the headless-Chromium checks" in run.stdout
    assert "pytest" not in run.stdout + run.stderr


def make_dry_run(*targets, **extra):
    """What `make -n` would run (sub-makes are followed, nothing is executed)."""
    make = shutil.which("make")
    if make is None:
        pytest.skip("no make")
    run = subprocess.run([make, "-n", "--no-print-directory", *targets], cwd=ROOT,
                         env=environment(os.environ.get("PATH", ""), **extra),
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    return run.stdout


def test_make_test_runs_every_check_required():
    plan = make_dry_run("test")
    assert plan.startswith("tools/setup_system.sh browser pdf\n")  # before anything else
    assert "--nbval" in plan
    assert "tests/test_book_determinism.py" in plan
    browser_lines = [line for line in plan.splitlines()
                     if line.startswith("URR2RRU_REQUIRE_BROWSER=1 .venv/bin/pytest ")]
    assert len(browser_lines) == 2  # the two halves of make book-browser
    run = {word for line in browser_lines for word in line.split()}
    every = {f"tests/{p.name}" for p in (ROOT / "tests").glob("test_*_browser.py")}
    assert every <= run, sorted(every - run)  # every browser test file, required
    assert "URR2RRU_REQUIRE_PDF=1 .venv/bin/pytest tests/test_book_pdf.py" in plan
    assert "--builder pdflatex" in plan
    assert "tests/test_rerun*.py" in plan  # the place of the chapters' reruns
    assert ".venv/bin/python tools/article.py" in plan  # the article and its check
    assert "-p no:cacheprovider tests/test_article_pdf.py" in plan


def test_make_test_opted_out_runs_neither_check_and_says_so():
    plan = make_dry_run("test", URR2RRU_SKIP_BROWSER="1", URR2RRU_SKIP_PDF="1")
    assert "URR2RRU_REQUIRE_BROWSER=1 .venv/bin/pytest" not in plan
    assert "pytest tests/test_book_pdf.py" not in plan
    assert "--builder pdflatex" not in plan
    assert "tools/article.py" not in plan
    assert "--nbval" in plan  # the rest still runs: never a run of skips only
    assert "tests/test_book_determinism.py" in plan
    last = plan.rstrip().splitlines()[-1]
    assert "SKIPPED on purpose: the headless-Chromium checks (URR2RRU_SKIP_BROWSER=1)" in last
    assert "the PDF book and the article with their checks (URR2RRU_SKIP_PDF=1)" in last


def test_ci_names_no_path_of_the_build_machine():
    """.ci/run finds the paper beside the project (../shared/paper), not at an absolute
    path; and it runs `make test`, the README's command."""
    lines = [x for x in (ROOT / ".ci" / "run").read_text().splitlines()
             if x.strip() and not x.lstrip().startswith("#")]
    assert not [x for x in lines if " /" in x or x.startswith("/")]
    assert "[ -d ../shared/paper ] && export URR2RRU_REQUIRE_PAPER=1" in lines
    assert lines[-1] == "exec make test </dev/null"
