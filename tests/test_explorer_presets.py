"""The explorer's presets (urr2rru.figures.explorer) and the reach columns of `urr2rru ik`.

The presets are checked against what each claims to be, computed another way: Table 1's
poses give the printed inputs (inverse kinematics), a singular pose has its branch at full
stretch (the chord lengths) and the others in reach, the self-motion height is
sqrt(l^2 - e1^2), the tilt line's G loses its β column. The ik columns are checked against
the joint points the same command prints (|A_i - B_i|) and against the chords at the
height they announce.
"""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from urr2rru.figures.explorer import page_data
from urr2rru.figures.explorer import presets
from urr2rru.geometry import PAPER_DESIGN
from urr2rru.paper.position import TABLE1_PRINTED
from urr2rru.paper.position import TABLE2_PRINTED
from urr2rru.position import inverse_kinematics
from urr2rru.singularity import reach_ratio
from urr2rru.velocity import velocity_matrices

D = PAPER_DESIGN
BY_ID = {p["id"]: p for p in presets(D)}


def pose(p):
    s = p["state"]
    return np.radians(s["beta"]), np.radians(s["gamma"]), s["z0"]


def test_page_data_is_strict_json_and_opens_at_table1_row1():
    data = page_data()
    text = json.dumps(data, allow_nan=False)
    assert json.loads(text)["opening"] == "table1-row1"
    assert {p["id"] for p in data["presets"]} == set(BY_ID)
    for p in data["presets"]:
        s = p["state"]
        assert (s["l"], s["e1"], s["e2"], s["H"]) == (D.l, D.e1, D.e2, D.H)
        for key in ("beta", "gamma", "z0"):  # on the controls' step, 0.001
            assert abs(s[key] * 1000 - round(s[key] * 1000)) < 1e-6, (p["id"], key)


@pytest.mark.parametrize("row", [1, 2, 3, 4])
def test_table1_presets_give_the_printed_inputs(row):
    p = BY_ID[f"table1-row{row}"]
    theta = np.degrees(inverse_kinematics(*pose(p), D, modes=tuple(p["state"]["modes"])).theta)
    assert np.all(np.abs(theta - TABLE1_PRINTED[row - 1]) <= 0.005 + 0.0015), theta


def test_table2_presets_are_as_printed():
    for row, printed in enumerate(TABLE2_PRINTED, start=1):
        s = BY_ID[f"table2-row{row}"]["state"]
        assert (s["beta"], s["gamma"], s["z0"]) == printed


@pytest.mark.parametrize("branch", [1, 2, 3, 4])
def test_inverse_singular_presets_stretch_one_branch(branch):
    reach = reach_ratio(*pose(BY_ID[f"inverse-singular-{branch}"]), D)
    assert 1 - 2e-6 <= reach[branch - 1] <= 1 + 1e-12, reach  # 0.001 mm of 800 mm
    assert np.all(np.delete(reach, branch - 1) < 1), reach


def test_forward_singular_presets():
    b, g, z = pose(BY_ID["self-motion"])
    assert (b, g) == (0, 0)
    assert abs(z - np.sqrt(D.l ** 2 - D.e1 ** 2)) <= 0.0005
    b, g, z = pose(BY_ID["tilt-line"])
    G = velocity_matrices(b, g, z, D).G
    assert np.abs(G[:, 0]).max() <= 1e-4 * np.abs(G).max(), G  # the β column vanishes
    b, g, z = pose(BY_ID["combined-singular"])
    assert abs(z - pose(BY_ID["tilt-line"])[2]) <= 0.002
    reach = reach_ratio(b, g, z, D)
    assert 1 - 2e-6 <= reach[1] <= 1 + 1e-12, reach


def cli(*argv):
    run = subprocess.run([sys.executable, "-m", "urr2rru", *argv], capture_output=True,
                         text=True, timeout=60, check=False)
    assert run.returncode == 0, run.stderr
    return run.stdout


def test_ik_reach_columns():
    out = json.loads(cli("ik", "5", "-10", "550", "--modes", "out,in,out,in", "--l", "420",
                         "--json"))
    l, e2 = 420.0, 400.0
    base = np.array([[0, -e2, 0], [0, e2, 0], [-e2, 0, 0], [e2, 0, 0]])  # eq 15
    chord = np.linalg.norm(np.array(out["platform_points_mm"]) - base, axis=1)
    assert np.allclose(out["reach_margin_mm"], 2 * l - chord, atol=1e-9)
    design = D.__class__(l=l, e1=250.0, e2=e2, H=50.0)
    for k, dz in enumerate(out["stretch_distance_mm"]):
        reach = reach_ratio(np.radians(5), np.radians(-10), 550 + dz, design)
        assert abs(reach[k] - 1) <= 1e-9, (k, reach)
    text = cli("ik", "5", "-10", "550")
    assert "2l - r = (" in text
    assert "descent to stretch = (" in text
