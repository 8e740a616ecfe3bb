"""The exported model in MuJoCo: loading it, its constraint rows, Newton assembly on
MuJoCo's residuals, the platform's pose read back, the actuated-joint Jacobian from
MuJoCo's constraint Jacobians, and soft-constraint simulation.

``mujoco`` is imported when a function needs it (``pip install urr2rru[sim]``); without
it these raise :class:`urr2rru.errors.MissingDependencyError`. Lengths in MuJoCo are
metres (:data:`urr2rru.export.mjcf.LENGTH_SCALE`); what these functions return is in the
package's units (rad, mm) unless they say otherwise.
"""

from __future__ import annotations

import numpy as np

from ..errors import MissingDependencyError
from ..geometry import platform_origin
from ..geometry import rotation_matrix
from ..mobility import pose_parameters
from .mjcf import ELBOW_JOINTS
from .mjcf import ELBOW_LOCKS
from .mjcf import HINGES
from .mjcf import LENGTH_SCALE
from .mjcf import WELDS
from .mjcf import quaternion

__all__ = ["actuated_joint_jacobian_mujoco", "closure_residual", "dimensionless_rows",
           "equality_rows", "hinge_qpos", "import_mujoco", "link_length", "load_model",
           "lock_elbows", "newton_assemble", "perturb", "platform_pose", "render",
           "set_platform_pose", "settle", "site_mm"]


def import_mujoco():
    """The ``mujoco`` module, or :class:`MissingDependencyError` saying how to install it."""
    try:
        import mujoco
    except ImportError:
        raise MissingDependencyError("the simulation helpers need mujoco: pip install "
                                     "'urr2rru[sim]' (or pip install mujoco)") from None
    return mujoco


def load_model(xml):
    """(MjModel, MjData) of MJCF text, the data reset to the keyframe ``pose`` and
    forwarded."""
    mujoco = import_mujoco()
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, 0)
    mujoco.mj_forward(model, data)
    return model, data


def _id(model, kind, name):
    mujoco = import_mujoco()
    return mujoco.mj_name2id(model, getattr(mujoco.mjtObj, kind), name)


def equality_rows(model, data, names=WELDS):
    """(J, r): the rows of MuJoCo's constraint Jacobian efc_J (k, nv) and residuals
    efc_pos (k,) of the named, active equality constraints at ``data``'s state (after
    ``mj_forward``); MuJoCo's units (m, and the weld's rotation error, the vector part of
    the error quaternion)."""
    mujoco = import_mujoco()
    ids = [_id(model, "mjOBJ_EQUALITY", n) for n in names]
    J = np.array(data.efc_J).reshape(data.nefc, model.nv) if data.nefc else np.zeros((0, model.nv))
    if mujoco.mj_isSparse(model):  # pragma: no cover - the export writes jacobian="dense"
        dense = np.zeros((data.nefc, model.nv))
        mujoco.mju_sparse2dense(dense, data.efc_J, data.efc_J_rownnz, data.efc_J_rowadr,
                                data.efc_J_colind)
        J = dense
    rows = np.flatnonzero((np.asarray(data.efc_type) == mujoco.mjtConstraint.mjCNSTR_EQUALITY)
                          & np.isin(np.asarray(data.efc_id), ids))
    return J[rows], np.array(data.efc_pos)[rows]


def dimensionless_rows(model, data, names=WELDS):
    """The rows of :func:`equality_rows` made dimensionless with L = l [m]: the welds'
    position rows divided by L and the platform's linear velocity measured in L (a
    velocity q' is then the column scaling (nv,) returned times the dimensionless one).
    Ranks and null spaces of these are decided to round-off at every scale of the design
    (1 micrometre to 1 km of link). Returns (J, column scaling, residuals scaled alike)."""
    mujoco = import_mujoco()
    J, r = equality_rows(model, data, names)
    L = link_length(model) * LENGTH_SCALE
    rows = []
    for n in names:
        e = _id(model, "mjOBJ_EQUALITY", n)
        if not data.eq_active[e]:
            continue
        weld = model.eq_type[e] == mujoco.mjtEq.mjEQ_WELD
        rows.append(np.r_[np.full(3, 1.0 / L), np.ones(3)] if weld else np.ones(1))
    cols = np.r_[np.full(3, L), np.ones(model.nv - 3)]
    rows = np.concatenate(rows)
    return J * rows[:, None] * cols, cols, r * rows


def closure_residual(model, data):
    """The largest |efc_pos| of the four welds [MuJoCo's units: m and quaternion]."""
    import_mujoco().mj_forward(model, data)
    return float(np.max(np.abs(equality_rows(model, data)[1])))


def hinge_qpos(model, data):
    """The 16 hinge angles [rad]: a dict hinge name -> qpos (the conventions of
    :data:`urr2rru.export.mjcf.CONVENTIONS`)."""
    return {n: float(data.qpos[model.jnt_qposadr[_id(model, "mjOBJ_JOINT", n)]])
            for names in HINGES for n in names}


def site_mm(model, data, name):
    """A site's position [mm] in the fixed frame O-XYZ."""
    return np.array(data.site_xpos[_id(model, "mjOBJ_SITE", name)]) / LENGTH_SCALE


def platform_pose(model, data):
    """(beta [rad], gamma [rad], z0 [mm]) of MuJoCo's platform body, read with
    :func:`urr2rru.mobility.pose_parameters` (and its distance from the model of eq 8 in
    the returned dict's other keys): returns (beta, gamma, z0, parameters)."""
    k = _id(model, "mjOBJ_BODY", "platform")
    R = np.array(data.xmat[k]).reshape(3, 3)
    p = pose_parameters(R, np.array(data.xpos[k]) / LENGTH_SCALE)
    return float(p["beta"]), float(p["gamma"]), float(p["z0"]), p


def set_platform_pose(model, data, beta, gamma, z0):
    """Put MuJoCo's platform (its free joint) at a pose (beta, gamma [rad], z0 [mm]); the
    chains are not moved (close them with :func:`newton_assemble`, ``fixed_dofs=range(6)``)."""
    data.qpos[:3] = platform_origin(beta, z0) * LENGTH_SCALE
    data.qpos[3:7] = quaternion(rotation_matrix(beta, gamma))


def lock_elbows(model, data, phi, active=True):
    """Lock (or with ``active=False`` release) the four elbows at angles ``phi`` (4,)
    [rad] (the package's ``joint`` convention): eq_data[k, 0] = phi_k - qpos0."""
    for k, (lock, joint) in enumerate(zip(ELBOW_LOCKS, ELBOW_JOINTS)):
        e = _id(model, "mjOBJ_EQUALITY", lock)
        model.eq_data[e, 0] = float(phi[k]) - model.qpos0[model.jnt_qposadr[
            _id(model, "mjOBJ_JOINT", joint)]]
        data.eq_active[e] = bool(active)


def newton_assemble(model, data, names=WELDS + ELBOW_LOCKS, iterations=60, tol=1e-15,
                    fixed_dofs=()):
    """Gauss–Newton on MuJoCo's residuals: qpos <- qpos (+) dq, dq the least-squares
    (minimum-norm) solution of J dq = -r over the rows of ``names``
    (:func:`dimensionless_rows`), integrated on the configuration manifold
    (``mj_integratePos``); ``fixed_dofs`` are held (their columns dropped). Stops when
    max |r| <= tol. Returns (largest |r| at the end, iterations used)."""
    mujoco = import_mujoco()
    free = np.setdiff1d(np.arange(model.nv), np.asarray(fixed_dofs, int))
    for it in range(iterations + 1):
        mujoco.mj_forward(model, data)
        J, cols, r_scaled = dimensionless_rows(model, data, names)
        worst = float(np.max(np.abs(equality_rows(model, data, names)[1])))
        if worst <= tol or it == iterations:
            return worst, it
        dq = np.zeros(model.nv)
        dq[free] = -cols[free] * np.linalg.lstsq(J[:, free], r_scaled, rcond=1e-12)[0]
        mujoco.mj_integratePos(model, data.qpos, dq, 1.0)
    return worst, iterations  # pragma: no cover


def perturb(model, data, rng, mm=3.0, deg=3.0):
    """Move the state off the assembly: every hinge by up to ``deg`` degrees, the platform
    by up to ``mm`` millimetres and ``deg`` degrees (uniform, from ``rng``)."""
    mujoco = import_mujoco()
    dq = np.zeros(model.nv)
    dq[:3] = rng.uniform(-1, 1, 3) * mm * LENGTH_SCALE
    dq[3:] = np.radians(rng.uniform(-1, 1, model.nv - 3) * deg)
    mujoco.mj_integratePos(model, data.qpos, dq, 1.0)
    mujoco.mj_forward(model, data)


def actuated_joint_jacobian_mujoco(model, data):
    """d phi / d(beta, gamma, z0) (4, 3) [rad/rad, rad/mm] of the elbows, from MuJoCo's
    weld Jacobian: the null space N (nv x 3) of the 24 closure rows holds the mechanism's
    velocities; its platform rows give (beta', gamma', z0') (omega = beta' Y + gamma' u,
    z0' the platform origin's Z velocity), its elbow rows phi'; J = Phi X^-1."""
    J, scale_cols, _ = dimensionless_rows(model, data)
    _, sv, vt = np.linalg.svd(J)
    N = vt[-3:].T * scale_cols[:, None]
    k = _id(model, "mjOBJ_BODY", "platform")
    R = np.array(data.xmat[k]).reshape(3, 3)
    omega = R @ N[3:6]            # a free joint's angular velocity is in the body frame
    X = np.stack([omega[1], R[:, 0] @ omega, N[2] / LENGTH_SCALE])
    Phi = np.stack([N[model.jnt_dofadr[_id(model, "mjOBJ_JOINT", n)]] for n in ELBOW_JOINTS])
    return Phi @ np.linalg.inv(X)


def link_length(model):
    """The design's link length l [mm], from the model's custom numeric
    ``design_l_e1_e2_H_mm``."""
    return float(model.numeric("design_l_e1_e2_H_mm").data[0])


def render(model, data, width=640, height=480, camera="overview"):
    """An RGB image (height, width, 3) of the model from its camera ``overview`` (-Z up), by
    MuJoCo's offscreen renderer: it needs an OpenGL context (set MUJOCO_GL=egl or osmesa
    before mujoco is imported, on a machine without a display)."""
    mujoco = import_mujoco()
    with mujoco.Renderer(model, height, width) as renderer:
        renderer.update_scene(data, camera=camera)
        return renderer.render()


def settle(model, data, seconds):
    """Step MuJoCo's soft-constraint dynamics for ``seconds`` of simulated time (from the
    current state); returns the number of steps."""
    mujoco = import_mujoco()
    steps = int(round(seconds / model.opt.timestep))
    for _ in range(steps):
        mujoco.mj_step(model, data)
    return steps
