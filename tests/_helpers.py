import os
from pathlib import Path

import numpy as np

from urr2rru.geometry import PAPER_DESIGN
from urr2rru.geometry import base_points
from urr2rru.geometry import platform_points


def random_poses(rng, n, design=PAPER_DESIGN, margin=0.97):
    """n random poses (beta, gamma [rad], z0 [mm]) that every branch reaches with a margin:
    |B_i A_i| <= margin * 2l, checked on the points (not through the inverse kinematics)."""
    out = [np.empty(0)] * 3
    while out[0].size < n:
        beta = rng.uniform(-0.5, 0.5, 4 * n)
        gamma = rng.uniform(-0.5, 0.5, 4 * n)
        z0 = rng.uniform(350.0, 700.0, 4 * n)
        d = np.linalg.norm(platform_points(design, beta, gamma, z0) - base_points(design), axis=-1)
        ok = np.all(d <= margin * 2 * design.l, axis=-1)
        out = [np.concatenate([o, v[ok]]) for o, v in zip(out, (beta, gamma, z0))]
    return tuple(o[:n] for o in out)


def run_handler(argv):
    """Parse a command line with the package's parser and return its handler's result
    (a dict for --json, else text), raising the package's errors as they come."""
    from urr2rru.cli import parser

    args = parser().parse_args(list(argv))
    return args.handler(args)


def paper_text_path():
    """The paper's text file, or None: $URR2RRU_PAPER_TEXT, else <repo>/../shared/paper/*.txt,
    else shared/paper/*.txt in any ancestor directory of the repository, else
    /work/shared/paper/*.txt. The text is not part of the repository."""
    env = os.environ.get("URR2RRU_PAPER_TEXT")
    if env:
        return Path(env)
    repo = Path(__file__).resolve().parents[1]
    folders = [repo.parent / "shared" / "paper"]
    folders += [p / "shared" / "paper" for p in repo.parents]
    folders.append(Path("/work/shared/paper"))
    for folder in folders:
        files = sorted(folder.glob("*.txt")) if folder.is_dir() else []
        if files:
            return files[0]
    return None


def paper_text():
    """The paper's text (for the tests of the text errata). Skips the calling test when the
    text is not found, unless URR2RRU_REQUIRE_PAPER=1 (CI on a machine that has it): then
    a missing text fails."""
    import pytest

    path = paper_text_path()
    if path is None or not path.is_file():
        reason = ("the paper's text was not found (set URR2RRU_PAPER_TEXT to its file, or put "
                  "it in shared/paper/ beside the repository)" if path is None else
                  f"URR2RRU_PAPER_TEXT={path} is not a file")
        if os.environ.get("URR2RRU_REQUIRE_PAPER") == "1":
            pytest.fail(reason + "; URR2RRU_REQUIRE_PAPER=1 requires it")
        pytest.skip(reason)
    return path.read_text(encoding="utf-8")


def design_figure_builders(atlas):
    """Each figure function of ``urr2rru.figures.design`` by name, as a call on ``atlas`` (a
    small atlas), for the tests that draw every design figure."""
    from urr2rru.design import design_from_ratios
    from urr2rru.figures import design as figures_design
    return {
        "figure_atlas": lambda: figures_design.figure_atlas(atlas, "ends"),
        "figure_workspace_atlas": lambda: figures_design.figure_workspace_atlas(atlas, "ends"),
        "figure_fronts": lambda: figures_design.figure_fronts(atlas, "ends", "paper"),
        "figure_mechanisms": lambda: figures_design.figure_mechanisms(
            [PAPER_DESIGN, design_from_ratios(0.7, 0.75)], [(0.0, 0.0, 700.0)] * 2,
            ["paper's", "other"]),
    }
