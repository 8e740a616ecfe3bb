"""Errata and claims of §4 (velocity, eqs 29–30). Evidence is computed here, from the
package, when called."""

from __future__ import annotations

import numpy as np

from ..paper import velocity as pv
from ..velocity import velocity_matrices
from .entry import Erratum
from .entry import claim_maker

__all__ = ["claims", "errata"]

_claim = claim_maker(pv.CLAIMS_PRINTED, "notebooks/velocity")


def errata():
    """The §4 errata, a list of :class:`~urr2rru.errata.entry.Erratum`."""
    out = []
    # -- eq 29: the layout of G ------------------------------------------------------
    b, g, z = 0.15, -0.2, 480.0
    vm = velocity_matrices(b, g, z)
    Gp = pv.G_matrix_printed(vm.theta, b, g, z)
    out.append(Erratum(
        "eq29-G-layout", "eq. 29", "§4", "The matrix G lists G42 twice: entry (4,3) must be G43",
        r"G = \begin{bmatrix}G_{11}&G_{12}&G_{13}\\G_{21}&G_{22}&G_{23}\\G_{31}&G_{32}&G_{33}\\"
        r"G_{41}&G_{42}&G_{42}\end{bmatrix}",
        r"G = \begin{bmatrix}G_{11}&G_{12}&G_{13}\\G_{21}&G_{22}&G_{23}\\G_{31}&0&G_{33}\\"
        r"G_{41}&0&G_{43}\end{bmatrix}",
        "Every printed entry G11 … G43 equals ½∂F_i/∂x of the derived loop equations (eqs 21–24, "
        "with the printed a1 … c4 of eq 19 — a4 included) and every T_ii equals −½∂F_i/∂θ_i: a "
        "common factor −½ against the plain total differential, which cancels in J = T⁻¹G. But "
        "the matrix puts G42 (printed = 0) where G43 belongs, so ż0 would not move θ42. At β = "
        f"{np.degrees(b):.1f}°, γ = {np.degrees(g):.1f}°, z0 = {z:.0f} mm, G43 = "
        f"{vm.G[3, 2]:.2f} mm, the printed matrix has {Gp[3, 2]:.2f} there. (G32 = 0 and G42 = 0 "
        "are also printed run into the G31 and G41 lines.)",
        "tests/test_velocity.py::test_eq29_G_layout", severity="typo"))

    b2, g2, z2 = 0.15, -0.2, 480.0
    vm2 = velocity_matrices(b2, g2, z2)
    out.append(Erratum(
        "inputs-not-actuated-joints", "§4", "§4",
        "θ13, θ23, θ32, θ42 are absolute link angles, not the rotations of the actuated joints",
        r"T\dot\theta = G\dot x \text{ with } \theta = (\theta_{13}, \theta_{23}, \theta_{32}, "
        r"\theta_{42}) \text{ as the drive parameters}",
        r"\dot\varphi_i = -\frac{c_i\cdot \partial c_i/\partial x}{l^2\sin\varphi_i}\,\dot x,\ "
        r"\varphi_i = \theta_{\mathrm{distal}} - \theta_{\mathrm{proximal}}",
        "§1 says the actuated joints are the middle revolutes of the branches, which turn by the "
        "relative angle φ_i between the links; eq 16 makes θ13 … the absolute angles of the "
        "distal links (θ13, θ23 measured in the turning branch planes). Their Jacobians differ "
        f"by ∂ψ_proximal/∂x: at β = {np.degrees(b2):.1f}°, γ = {np.degrees(g2):.1f}°, z0 = "
        f"{z2:.0f} mm the largest entry of "
        f"|J − J_act| is {np.abs(vm2.J - vm2.J_actuated).max():.2e} (rad/rad or rad/mm) against "
        f"max |J| = {np.abs(vm2.J).max():.2e}. The forward singularity of entry "
        "no-forward-singularity-claim exists only for the absolute angles.",
        "tests/test_velocity.py::test_inputs_not_actuated_joints", severity="formula"))

    return out


def claims():
    """The claims of §4 with computed verdicts, a list of :class:`~urr2rru.errata.entry.Claim`."""
    b, g, z = 0.15, -0.2, 480.0
    vm = velocity_matrices(b, g, z)
    entries = pv.G_entries_printed(vm.theta, b, g, z)
    G_entries = np.array([[entries[f"G{i + 1}{j + 1}"] for j in range(3)] for i in range(4)])
    scale = np.abs(vm.G).max()
    entries_ok = float(np.abs(G_entries - vm.G).max()) <= 1e-9 * scale
    layout_ok = float(np.abs(pv.G_matrix_printed(vm.theta, b, g, z) - vm.G).max()) <= 1e-9 * scale
    return [
        _claim("jacobian", layout_ok,
               "every printed entry equals the derivative of eqs "
               "21–24; the matrix layout puts "
               "G42 where G43 belongs",
               ("eq29-G-layout",),
               {"entries_agree": entries_ok, "printed_matrix_agrees": layout_ok}),
    ]
