"""msa_stiffness: elastostatic (stiffness) models of the 3-RRR spherical parallel manipulator by
matrix structural analysis (MSA), from Python.

SI units inside; angles in degrees at this interface (orientations are intrinsic Z-Y-X Euler
angles, Q = Rz(z) Ry(y) Rx(x)). K_C is the 6x6 stiffness at the centre O in the base frame, rows
(dp_x, dp_y, dp_z, dphi_x, dphi_y, dphi_z), columns (F_x, F_y, F_z, M_x, M_y, M_z), in N/m, N/rad,
N m/rad. A wrong argument raises TypeError (its type) or ValueError (its value), one line naming
the argument, what was expected and what was given (docs/reliability.md, "Python"); unreachable
and singular poses raise UnreachableError and SingularError (RuntimeError).

    import msa_stiffness as msa
    d = msa.Design.from_yaml("examples/wrist-rehab.yaml")
    K = msa.stiffness(d, (0, 0, 0))

The planar 3-RRR robot (robot: planar-3rrr) is a PlanarDesign; ik, fk, stiffness, leg_stiffness
and deflection take it with a pose (x, y, phi) in m, m, deg, and K_C is at the platform centre P:

    p = msa.PlanarDesign.from_yaml("examples/planar-3rrr.yaml")
    K = msa.stiffness(p, (0.0, 0.0, 0.0))

A generic parallel robot (robot: parallel, docs/parallel-robot.md: a Delta, a hexapod, ...) is a
ParallelDesign; its poses are the file's coordinates (pose.coordinates, m and deg), None the
reference assembly; ik gives the assembly (a dict), K is at the platform point P:

    h = msa.load_design("examples/parallel/hexapod.yaml")   # any robot's file, by its robot:
    K = msa.stiffness(h, (0.01, 0.0, 0.5, 0.0, 5.0, 0.0))
    frame, arrays = msa.batch(h, poses)                      # (N, 6) poses: x, y, z, roll, ...
"""
import json as _json

import numpy as _np

from . import _checks, _core
from .study import Study, optimize, sweep
from ._core import (STATUS_NAMES, Design, DesignError, InvalidInputError, ParallelDesign,
                    PlanarDesign, SingularError, UnreachableError, fk, leg_geometry, leg_stiffness,
                    load_design, load_parallel_design, mechanism, pose_indices, stiffness)


def ik(design, orientation=None, mode=""):
    """Actuated angles (numpy array, deg, wrapped to (-180, 180]) placing the platform at the
    orientation Z, Y, X (deg) in the working mode ('+' per leg by default). Raises
    UnreachableError (or SingularError at a serial singularity). For a PlanarDesign,
    `orientation` is the pose (x m, y m, phi deg) and the mode defaults to the design's. For a
    ParallelDesign, it is the pose in the file's coordinates (m and deg; None: the reference
    assembly) and the result is the assembly, a dict: 'pose' (all six coordinates x_m ..
    yaw_deg, the free ones found), 'mode', 'actuators' (name, leg, value, unit each) and 'theta'
    (numpy array of their values: deg, or m for prismatic actuators)."""
    result = _core.ik(design, orientation, mode)
    return result if isinstance(result, dict) else _np.array(result)


def deflection(design, orientation=None, wrench=None, mode="", point="centre",
               wrench_frame="base"):
    """Deflection (numpy array: dp in m of the point, dphi in rad, base frame) under the wrench
    (F in N, M in N m) applied at O, or at the design's tool point with point='tool'. The wrench
    is in base axes (wrench_frame='base'), or in the platform's axes at the pose
    (wrench_frame='platform': a push along the forearm whatever the orientation; applied as
    (Q F; Q M) in base axes, as --wrench-frame). For a PlanarDesign, `orientation` is the pose
    (x m, y m, phi deg), the wrench acts at P and the platform's axes turn by phi about z. For a
    ParallelDesign, `orientation` is the pose in the file's coordinates (None: the reference
    assembly), the wrench acts at P (None: the file's `wrench`)."""
    return _np.array(_core.deflection(design, orientation, wrench, mode, point, wrench_frame))


def nonlinear_deflection(design, orientation, wrench, mode="", point="centre", steps=10,
                         link_segments=4, wrench_frame="base"):
    """Large displacements (docs/model.md, section 8; the command line's deflection
    --nonlinear): the wrench (F in N, M in N m, a dead load at O, or at the tool point with
    point='tool') followed from zero in load steps of at most 1/`steps` of it (halved where the
    path bends, docs/model.md M45), each curved link in `link_segments` arcs. The wrench is in
    base axes, or in the platform's at the (unloaded) pose with wrench_frame='platform' (as
    deflection(); a dead load, fixed in space while the platform turns under it). Returns a
    dict: 'status' ('converged'; 'limit_point' where the tangent stops being
    positive definite; 'diverged'), 'message', 'load_factor' (of the last equilibrium),
    'deflection' (numpy array: the point's displacement in m and the rotation vector in rad,
    base frame), 'linear_deflection' (as deflection()), 'tangent_stiffness' (6x6 in the loaded
    state at the point, None if infinite), 'tangent_compliance', 'critical_load_factor' (or
    None), 'steps' (load_factor, iterations, residual each) and 'wrench_base' (numpy array:
    the wrench applied, in base axes)."""
    result = _core.nonlinear_deflection(design, orientation, wrench, mode, point, steps,
                                        link_segments, wrench_frame)
    result["wrench_base"] = _np.array(result["wrench_base"])
    result["deflection"] = _np.array(result["deflection"])
    result["linear_deflection"] = _np.array(result["linear_deflection"])
    return result


def status_categorical(codes):
    """The status codes of `batch` and of map's .npz (int8: 0 ok, 1 unreachable, 2 singular,
    3 below-cut, 4 limit-point, 5 diverged: STATUS_NAMES, from the library) as a pandas
    Categorical: compares with strings (status == "ok") at the cost of one byte per pose."""
    import pandas as pd
    expected = "a 1-D array of status codes 0 to %d" % (len(STATUS_NAMES) - 1)
    try:
        array = _np.asarray(codes)
    except (TypeError, ValueError):  # ragged nested lists
        raise _checks.type_error("codes", expected, codes) from None
    if array.dtype.kind not in "iu" or array.ndim != 1:
        raise _checks.type_error("codes", expected, codes)
    if array.size and not (array.min() >= 0 and array.max() < len(STATUS_NAMES)):
        raise _checks.value_error("codes", expected, codes)
    return pd.Categorical.from_codes(array, categories=list(STATUS_NAMES))


def batch(design, poses, mode="", solver="fast", threads=0, indices=True, wrench=None,
          singularity_threshold=1e-6, point="centre", fields=None, linear_tolerance=0.05,
          wrench_frame="base"):
    """K_C and indices for many poses: `poses` an (N, 3) array of Z, Y, X (deg), or x, y (m)
    and phi (deg) for a PlanarDesign, or (N, C) of a ParallelDesign's C coordinates (m and deg;
    `design.coordinates`; K at P, theta in m for prismatic actuators). Runs in C++ on all threads (`threads`=0) without the GIL.

    Returns `(frame, arrays)`:

    - `frame`, a pandas DataFrame, one row per pose, in order: the pose (columns z, y, x; or x,
      y, phi), `status` (a Categorical of STATUS_NAMES: ok, unreachable, singular, ...;
      `frame.status.cat.codes` are the int8 codes of `batch --out FILE.npy`), theta1..thetaN
      (the actuated angles, deg) and the indices of `map` (pose_indices()), NaN where the pose
      is not ok; indices at the tool point with point='tool';
    - `arrays`, a dict of numpy arrays aligned with the frame's rows by position: 'K' (N, 6, 6),
      K_C at O, and 'theta' (N, legs, deg), the frame's theta columns as one array.

    Only what is asked is returned: by default K, theta and every index the request computes
    (`deflection` only with a `wrench`; none of the indices with indices=False); `fields`
    (e.g. ("effective-rot-stiffness",), or "K", "theta") names exactly the columns and arrays
    wanted (the status is always there): less memory for big batches. The large-displacement
    indices (loaded-deflection, linear-error, critical-load, linear-valid-load: a Newton path
    per pose under `wrench`) are computed only when `fields` names them; linear-valid-load
    within `linear_tolerance` (map's --linear-tolerance). `wrench` is in base axes, or in each
    pose's platform axes with wrench_frame='platform' (as deflection()). At limit-point and diverged poses (the
    wrench not carried) only the load limits critical-load, critical-load-bounded and
    linear-valid-load are given.

    K stays out of the frame (36 columns of a 6x6 matrix are no table) and out of
    `frame.attrs` (which pandas copies with the frame's every operation). Filter both with one
    mask: `ok = (frame.status == "ok").to_numpy(); arrays["K"][ok]`."""
    import pandas as pd
    # linear_tolerance: the spherical robot's (the planar one has no large-displacement model).
    extra = {} if isinstance(design, PlanarDesign) else {"linear_tolerance": linear_tolerance}
    result = _core.batch(design, poses, mode, solver, threads, indices, wrench,
                         singularity_threshold, point, fields, wrench_frame=wrench_frame, **extra)
    # The poses as _core read them (validated there: an (N, C) array of finite numbers, C the
    # design's pose coordinates: z, y, x; x, y, phi).
    names = tuple(name for name, _ in _core.pose_coordinates(design))
    pose_array = _np.asarray(poses, dtype=float).reshape(-1, len(names))
    columns = {name: pose_array[:, k] for k, name in enumerate(names)}
    columns["status"] = status_categorical(result.pop("status_code"))
    arrays = {}
    if "K" in result:
        arrays["K"] = result.pop("K")
    if "theta" in result:
        arrays["theta"] = result.pop("theta")
        for leg in range(arrays["theta"].shape[1]):
            columns["theta%d" % (leg + 1)] = arrays["theta"][:, leg]
    columns.update(result)  # the indices, in the order of the library's table
    return pd.DataFrame(columns), arrays


__all__ = ["Study", "sweep", "optimize", "Design", "PlanarDesign", "ParallelDesign", "DesignError", "InvalidInputError", "SingularError", "UnreachableError",
           "batch", "deflection", "nonlinear_deflection", "pose_indices", "status_categorical", "STATUS_NAMES", "design", "fk", "ik", "leg_geometry", "leg_stiffness", "load_design",
           "load_parallel_design", "map", "mechanism", "parse_grid", "stiffness", "WRIST_PRESETS"]


def design(**keys):
    """A Design from keyword arguments with the design file's keys (docs/design-file.md), e.g.
    design(name="x", angles=dict(alpha1=50, alpha2=90, beta1=0, beta2=90), proximal=dict(...),
    distal=dict(...), actuator=dict(stiffness=50.0)). Validated like a file; errors name
    '<keywords>' and the key."""
    return Design.from_text(_checks.keys_text("keys", keys), "<keywords>")


def _to_dict(self):
    """The design's keys as a nested dict (design-file names; SI numbers, angles in deg, or a
    string "X rad" where degrees would not read back exactly): Design.from_dict(d.to_dict())
    is the same design, value for value."""
    return _json.loads(self._to_json())


def _from_dict(keys, source="<dict>"):
    """A Design from a nested dict of design-file keys (values may carry units, "150 mm"),
    validated like a file; errors name `source` and the key."""
    return Design.from_text(_checks.keys_text("keys", keys), source)


def _replace(self, changes=None, **keys):
    """A new, validated Design with some keys changed, by dotted name:
    d.replace({"angles.alpha1": 60, "proximal.radius": "160 mm"}) (or keyword arguments for
    top-level keys, d.replace(name="variant")). No text replacement, and a key the design file
    does not have is an error (ValueError naming it)."""
    changes = dict(_checks.check_keys("changes", {} if changes is None else changes), **keys)
    tree = self.to_dict()
    expected = "dotted keys of the design file such as 'angles.alpha1'"
    for dotted, value in changes.items():
        parts = dotted.split(".")
        if not all(parts):
            raise _checks.value_error("changes", expected, dotted)
        node = tree
        for k, part in enumerate(parts[:-1]):
            node = node.setdefault(part, {})  # a group the design does not have yet: tool
            if not isinstance(node, dict):
                raise ValueError("changes: expected %s, got %s ('%s' is a value, not a group of "
                                 "keys)" % (expected, _checks.given(dotted, False),
                                            ".".join(parts[:k + 1])))
        node[parts[-1]] = value
    return _from_dict(tree, "<replace>")


Design.to_dict = _to_dict
PlanarDesign.to_dict = _to_dict  # the planar design file's keys (docs/planar-3rrr.md, section 8)
Design.from_dict = staticmethod(_from_dict)
Design.replace = _replace


WRIST_PRESETS = dict(_core.WRIST_PRESETS)  # name -> grid (docs/model.md, M26)


def _grid_robot(design):
    """_core.grid's robot argument and the default `at`: the spherical robot's (False), the
    planar robot's (True) or the ParallelDesign itself (its reference pose)."""
    if isinstance(design, ParallelDesign):
        return design, tuple(design.reference_pose)
    return isinstance(design, PlanarDesign), (0.0, 0.0, 0.0)


def parse_grid(spec, design=None):
    """[(axis, values), ...] from 'AXIS:FROM:TO:COUNT[,AXIS:FROM:TO:COUNT]' or a preset: the
    Euler angles z, y, x (deg), for a PlanarDesign x, y (m) and phi (deg), for a ParallelDesign
    its file's coordinates (m and deg)."""
    _checks.instance("design", design, (type(None), Design, PlanarDesign, ParallelDesign),
                     "None, a Design, a PlanarDesign or a ParallelDesign")
    robot, at = _grid_robot(design)
    axes, _ = _core.grid(spec, at, robot)
    return [(axis, _np.asarray(values)) for axis, values in axes]


def map(design, grid, at=None, index=("effective-rot-stiffness",), wrench=None,
        mode="", threads=0, solver="fast", point="centre", linear_tolerance=0.05,
        wrench_frame="base"):
    """Indices over a grid of poses: of orientations (Z, Y, X in deg), for a PlanarDesign of
    x, y (m) and phi (deg), for a ParallelDesign of its file's coordinates (m and deg). `at`
    gives the coordinates off the grid (default zero, a ParallelDesign's reference pose).
    Returns a dict: 'axes' [(name, values)], 'cells' (cells, C) (also
    'zyx' for the spherical robot), 'status' (cells,), and each index as an array shaped like the
    grid (first axis along the first grid axis), NaN where not given (every index at ok cells,
    the load limits also at limit-point and diverged ones); linear_tolerance and wrench_frame
    (the wrench's axes: 'base', or 'platform' at each cell): as batch's."""
    _checks.instance("design", design, (Design, PlanarDesign, ParallelDesign),
                     "a Design, a PlanarDesign or a ParallelDesign")
    robot, default_at = _grid_robot(design)
    axes, cells = _core.grid(grid, default_at if at is None else at, robot, "grid")
    axes = [(axis, _np.asarray(values)) for axis, values in axes]
    shape = tuple(len(values) for _, values in axes)
    known = [name for name, _, _ in pose_indices()]
    index = _checks.texts("index", index, "a sequence of index names (pose_indices())")
    for name in index:
        if name not in known:
            raise _checks.value_error("index", "index names among " + ", ".join(known), name)
    if "deflection" in index and wrench is None:
        raise _checks.value_error("wrench", "a wrench for the index 'deflection'", wrench)
    frame, _ = batch(design, cells, mode=mode, solver=solver, threads=threads, indices=True,
                     wrench=wrench, point=point, fields=index, linear_tolerance=linear_tolerance,
                     wrench_frame=wrench_frame)
    out = {"axes": axes, "cells": cells,
           "status": frame["status"].to_numpy(dtype=object).reshape(shape)}
    if isinstance(design, Design):
        out["zyx"] = cells
    for name in index:
        out[name] = frame[name].to_numpy().reshape(shape)
    return out
