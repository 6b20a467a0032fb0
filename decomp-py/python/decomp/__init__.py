"""decomp: demonstrated trajectories read as sequences of movement primitives.

>>> import numpy as np, decomp
>>> t = np.linspace(0.0, 1.0, 50)
>>> r = decomp.decompose(np.column_stack([t, np.zeros_like(t)]))
>>> r.decomposition_points
[0, 49]

``decompose`` reads one ``(n, 2)`` or ``(n, 3)`` array of samples, ``decompose_many`` a list
of them in parallel, ``load_set`` a primitive set by name or RON file. Every solver option of
``decomp decompose`` on the command line is a keyword argument (``align``, ``stop_rule``,
``tolerance``, ``precision``, ``drawing_area``, ``brush``, ``area_floor``, ``noise``,
``anchors``, ``min_rest``, ``timeout``, ``max_iterations``). Errors raise ``DecompError``, a
``ValueError``.
"""

from ._decomp import (
    DecompError,
    Result,
    Segment,
    Set,
    __version__,
    decompose,
    decompose_many,
    load_set,
)

__all__ = [
    "DecompError",
    "Result",
    "Segment",
    "Set",
    "__version__",
    "decompose",
    "decompose_many",
    "load_set",
]
