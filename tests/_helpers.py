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
