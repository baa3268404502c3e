"""msa_stiffness: elastostatic (stiffness) models of the 3-RRR spherical parallel manipulator by
matrix structural analysis (MSA), from Python.

SI units inside; angles in degrees at this interface (orientations are intrinsic Z-Y-X Euler
angles, Q = Rz(z) Ry(y) Rx(x)). K_C is the 6x6 stiffness at the centre O in the base frame, rows
(dp_x, dp_y, dp_z, dphi_x, dphi_y, dphi_z), columns (F_x, F_y, F_z, M_x, M_y, M_z), in N/m, N/rad,
N m/rad. Bad input raises ValueError with the command line's message; unreachable and singular
poses raise UnreachableError and SingularError (RuntimeError).

    import msa_stiffness as msa
    d = msa.Design.from_yaml("examples/wrist-rehab.yaml")
    K = msa.stiffness(d, (0, 0, 0))
"""
import json as _json

import numpy as _np

from . import _core
from ._core import (Design, DesignError, InvalidInputError, SingularError, UnreachableError,
                    batch, fk, leg_geometry, leg_stiffness, stiffness)


def ik(design, orientation, mode=""):
    """Actuated angles (numpy array, deg, wrapped to (-180, 180]) placing the platform at the
    orientation Z, Y, X (deg) in the working mode ('+' per leg by default). Raises
    UnreachableError (or SingularError at a serial singularity)."""
    return _np.array(_core.ik(design, tuple(orientation), mode))


def deflection(design, orientation, wrench, mode=""):
    """Platform deflection at O (numpy array: dp in m, dphi in rad, base frame) under the wrench
    (F in N, M in N m) at O."""
    return _np.array(_core.deflection(design, tuple(orientation), tuple(wrench), mode))

__all__ = ["Design", "DesignError", "InvalidInputError", "SingularError", "UnreachableError",
           "batch", "deflection", "design", "fk", "ik", "leg_geometry", "leg_stiffness", "map", "parse_grid",
           "stiffness", "WRIST_PRESETS"]


def design(**keys):
    """A Design from keyword arguments with the design file's keys (interface.md), e.g.
    design(name="x", angles=dict(alpha1=50, alpha2=90, beta1=0, beta2=90), proximal=dict(...),
    distal=dict(...), actuator=dict(stiffness=50.0)). Validated like a file; errors name
    '<keywords>' and the key."""
    return Design.from_text(_json.dumps(keys, indent=1), "<keywords>")


WRIST_PRESETS = dict(_core.WRIST_PRESETS)  # name -> grid (docs/model.md, M26)


def parse_grid(spec):
    """[(axis, values in deg), ...] from 'AXIS:FROM:TO:COUNT[,AXIS:FROM:TO:COUNT]' or a preset."""
    return [(axis, _np.linspace(low, high, count)) for axis, low, high, count in
            _core.parse_grid(spec)]


def map(design, grid, at=(0.0, 0.0, 0.0), index=("min-rot-stiffness",), wrench=None, mode="",
        threads=0, solver="fast"):
    """Indices over a grid of orientations. Returns a dict: 'axes' [(name, values deg)], 'zyx'
    (cells, 3), 'status' (cells,), and each index as an array shaped like the grid (first axis
    along the first grid axis), NaN where unreachable or singular."""
    axes = parse_grid(grid)
    order = {"z": 0, "y": 1, "x": 2}
    mesh = _np.meshgrid(*[values for _, values in axes], indexing="ij")
    cells = _np.tile(_np.asarray(at, dtype=float), (mesh[0].size, 1))
    for (name, _), values in zip(axes, mesh):
        cells[:, order[name]] = values.ravel()
    result = batch(design, cells, mode=mode, solver=solver, threads=threads, indices=True,
                   wrench=wrench)
    shape = mesh[0].shape
    out = {"axes": axes, "zyx": cells, "status": _np.array(result["status"]).reshape(shape)}
    for name in index:
        if name not in result:
            raise ValueError("--index: unknown index '" + name + "'")
        if name == "deflection" and wrench is None:
            raise ValueError("--index: 'deflection' needs a wrench")
        out[name] = result[name].reshape(shape)
    return out
