"""`make lab`: JupyterLab (in the lock) opens the chapters with their jupytext pairing.

A JupyterLab server is started on a copy of one chapter (its .ipynb, its .py and
notebooks/jupytext.toml), the way `make lab` starts it; a notebook edited and saved
through the server's contents API must reach the paired .py, and the .py must open as the
same notebook. Skipped only where jupyterlab is not installed (it is in the lock).
"""

from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.request
from pathlib import Path

import pytest

pytest.importorskip("jupyterlab")
pytest.importorskip("jupytext")

NOTEBOOKS = Path(__file__).resolve().parent.parent / "notebooks"
TOKEN = "urr2rru-test"
MARKER = "EDITED-IN-JUPYTERLAB"


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _request(port: int, method: str, path: str, body: dict | None = None) -> dict:
    request = urllib.request.Request(
        f"http://127.0.0.1:{port}/api/contents/{path}", method=method,
        headers={"Authorization": f"token {TOKEN}", "Content-Type": "application/json"},
        data=None if body is None else json.dumps(body).encode())
    with urllib.request.urlopen(request, timeout=30) as response:
        return json.load(response)


def test_lab_pairs_each_chapter_with_its_script(tmp_path):
    for name in ("provenance.ipynb", "provenance.py", "jupytext.toml"):
        shutil.copy(NOTEBOOKS / name, tmp_path / name)
    port = _free_port()
    args = [sys.executable, "-m", "jupyterlab", "--no-browser", f"--port={port}",
            "--ServerApp.ip=127.0.0.1", f"--ServerApp.root_dir={tmp_path}",
            f"--IdentityProvider.token={TOKEN}", "--ServerApp.open_browser=False"]
    if hasattr(os, "getuid") and os.getuid() == 0:
        args.append("--allow-root")   # as `make lab` does in a container
    env = dict(os.environ, JUPYTER_PLATFORM_DIRS="1", JUPYTER_PREFER_ENV_PATH="1")
    with subprocess.Popen(args, cwd=tmp_path, env=env, stdout=subprocess.DEVNULL,
                          stderr=subprocess.PIPE) as server:
        try:
            deadline = time.monotonic() + 60
            while True:
                try:
                    notebook = _request(port, "GET", "provenance.ipynb")
                    break
                except (urllib.error.URLError, ConnectionError):
                    if server.poll() is not None or time.monotonic() > deadline:
                        pytest.fail("JupyterLab did not start: "
                                    + server.stderr.read().decode()[-2000:])
                    time.sleep(0.5)
            assert notebook["type"] == "notebook"
            cells = notebook["content"]["cells"]
            first_markdown = next(c for c in cells if c["cell_type"] == "markdown")
            first_markdown["source"] += f"\n\n{MARKER}"
            _request(port, "PUT", "provenance.ipynb",
                     {"type": "notebook", "format": "json", "content": notebook["content"]})
            assert MARKER in (tmp_path / "provenance.py").read_text()
            script = _request(port, "GET", "provenance.py")
            assert script["type"] == "notebook"   # the .py opens as the same notebook
            assert MARKER in json.dumps(script["content"])
        finally:
            server.terminate()
            try:
                server.wait(timeout=20)
            except subprocess.TimeoutExpired:
                server.kill()
                server.wait()
            server.stderr.close()
