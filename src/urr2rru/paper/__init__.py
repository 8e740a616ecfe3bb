"""The paper's printed values and formulas, as printed, one module per section.

:mod:`.mechanism` (§1, the front matter and the paper's dimensions), :mod:`.mobility`
(§2), :mod:`.position` (§3), :mod:`.velocity` (§4), :mod:`.singularity` (§5),
:mod:`.workspace` (§6), :mod:`.transmission` (§7). Nothing in this layer is computed
by the package, and it imports nothing of the model: it is the data the package checks.
"""
