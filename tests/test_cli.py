import json
import subprocess
import sys

import numpy as np
import pytest

from urr2rru.position import inverse_kinematics


def run(*args):
    return subprocess.run([sys.executable, "-m", "urr2rru", *args], capture_output=True,
                          text=True, timeout=120)


def test_ik_json_round_trip():
    r = run("ik", "5", "-10", "550", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    ref = np.degrees(inverse_kinematics(np.radians(5), np.radians(-10), 550.0).theta)
    np.testing.assert_allclose(out["theta_deg"], ref, atol=1e-9)
    assert out["modes"] == ["out"] * 4


def test_fk_json_finds_the_pose():
    theta = np.degrees(inverse_kinematics(np.radians(5), np.radians(-10), 550.0).theta)
    r = run("fk", *(f"{v:.10f}" for v in theta), "--json")
    assert r.returncode == 0, r.stderr
    sols = json.loads(r.stdout)["solutions"]
    assert len(sols) == 1
    s = sols[0]
    assert s["beta_deg"] == pytest.approx(5, abs=1e-6)
    assert s["gamma_deg"] == pytest.approx(-10, abs=1e-6)
    assert s["z0_mm"] == pytest.approx(550, abs=1e-5)
    assert s["residual_deg"] < 1e-6


def test_fk_drop_predicts():
    theta = np.degrees(inverse_kinematics(np.radians(5), np.radians(-10), 550.0).theta)
    r = run("fk", *(f"{v:.10f}" for v in theta[:3]), "-", "--drop", "4", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    preds = [s["predicted_deg"]["out"] for s in out["solutions"] if s["predicted_deg"]]
    assert min(abs(p - theta[3]) for p in preds) < 1e-6


def test_fk_no_solution_json():
    r = run("fk", "20", "120", "40", "80", "--json")
    assert r.returncode == 1
    assert "no solution" in r.stderr
    assert json.loads(r.stdout)["solutions"] == []


def test_lti_json():
    from urr2rru.transmission import local_transmission_index
    r = run("lti", "10", "-15", "560", "--json")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    ref = local_transmission_index(np.radians(10), np.radians(-15), 560.0)
    np.testing.assert_allclose(out["lambda"], ref["lambda"], atol=1e-12)
    assert out["Gamma"] == pytest.approx(float(ref["Gamma"]), abs=1e-12)
    assert len(out["eta"]) == 6
    assert out["assumptions"]


def test_errata_json():
    r = run("errata", "--json")
    assert r.returncode == 0
    entries = json.loads(r.stdout)
    assert {"id", "where", "printed", "corrected", "evidence", "test", "severity", "affects",
            "readings"} <= set(entries[0])
    assert all(isinstance(a["wrong"], bool) for e in entries for a in e["affects"])
    assert any(e["severity"] == "ambiguity" and e["readings"] for e in entries)


@pytest.mark.parametrize(("args", "code", "needle"), [
    (("ik", "0", "0", "900"), 2, "branch 1 cannot reach"),
    (("ik", "0", "0", "-5"), 2, "z0 = -5 mm must be > 0 mm"),
    (("ik", "nan", "0", "500"), 2, "not a finite number"),
    (("ik", "95", "0", "500"), 2, "beta = 95 deg is outside (-90, 90) deg"),
    (("ik", "5", "-1e3", "550"), 2, "gamma = -1000 deg is outside (-90, 90) deg"),
    (("ik", "0", "0", "500", "--l", "-1"), 2, "l must be positive"),
    (("ik", "0", "0", "500", "--modes", "up"), 2, "--modes"),
    (("fk", "1", "2", "3"), 2, "required"),
    (("fk", "20", "120", "40", "80"), 1, "no solution"),
    (("fk", "20", "-", "40", "80"), 2, "--drop"),
    (("frobnicate",), 2, "invalid choice"),
])
def test_errors_are_one_line(args, code, needle):
    r = run(*args)
    assert r.returncode == code
    assert needle in r.stderr
    assert "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
