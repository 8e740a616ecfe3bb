"""The initial population of the optimizer (:mod:`.optimize`): pymoo is imported here, and
this module only when an optimization runs (a class at module level, so that a checkpoint
of the algorithm pickles)."""

from __future__ import annotations

from itertools import islice
from itertools import product

import numpy as np
from pymoo.core.sampling import Sampling
from pymoo.operators.sampling.lhs import LHS

__all__ = ["CornersAndLHS"]


class CornersAndLHS(Sampling):
    """The corners of the variables' box first (at most half the population: the first of
    the 2**k corners of k variables; the bounds are where a grid's extreme designs lie), then
    a Latin hypercube sample (pymoo's LHS) for the rest."""

    def _do(self, problem, n_samples, *args, random_state=None, **kwargs):
        xl, xu = np.asarray(problem.xl, float), np.asarray(problem.xu, float)
        corners = np.array(list(islice(product(*zip(xl, xu)), n_samples // 2)), float)
        corners = corners.reshape(-1, xl.size)
        rest = LHS()._do(problem, n_samples - len(corners), random_state=random_state)
        return np.vstack([corners, rest])
