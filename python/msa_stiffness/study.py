"""Design studies from Python (docs/design-studies.md): Study, sweep, optimize.

    import msa_stiffness as msa
    study = msa.Study.from_yaml("examples/wrist-study.yaml")
    designs = msa.sweep(study)                 # a pandas DataFrame: the rows of designs.csv
    best = msa.optimize(study)                 # a dict: report.json's keys, best_design, ...

With a Dask `distributed.Client`, sweep(study, client=client) runs chunks of designs as Dask
tasks; the study travels as its self-contained text (design and poses inline), so workers need
the msa_stiffness package but not the study's files. The rows are the same, bit for bit.
"""
import io as _io
import json as _json
import math as _math

from . import _checks, _core
from ._core import Study


def _study_from_keys(folder=".", **keys):
    """A Study from keyword arguments with the study file's keys, e.g.
    Study.from_keys(design="examples/wrist-rehab.yaml", workspace={"preset": "wrist"},
    variables={"angles.alpha1": [40, 80]}, objectives=[{"maximize": "effective-rot-stiffness",
    "over": "min"}]). `design` may be a path (relative to `folder`), a dict of design keys, a
    Design or a PlanarDesign. Validated like a file; errors name '<keywords>' and the key."""
    if "design" in keys and isinstance(keys["design"], (_core.Design, _core.PlanarDesign)):
        keys["design"] = keys["design"].to_dict()
    return Study.from_text(_checks.keys_text("keys", keys), "<keywords>", folder)


Study.from_keys = staticmethod(_study_from_keys)


def _frame(text):
    import pandas as pd
    # round_trip: the numbers are exactly those of designs.csv (shortest round-trip decimals).
    return pd.read_csv(_io.StringIO(text), float_precision="round_trip",
                       keep_default_na=False, na_values=[""])


def _sweep_chunk(text, first, last):
    """One Dask task: designs [first, last) of the study given as self-contained text, as CSV
    rows without the header."""
    from msa_stiffness import _core as core
    study = core.Study.from_text(text, "<dask task>", ".")
    return core.sweep_csv(study, first, last, 1, False)


def sweep(study, client=None, threads=0, chunk=None):
    """Evaluates the study's sweep (a grid or Latin hypercube of designs, times every choice)
    and returns a pandas DataFrame with the columns of designs.csv. Without `client`, on
    `threads` threads here (0: all cores). With a distributed.Client, in tasks of `chunk`
    designs (default: about four tasks per worker thread); the result is identical."""
    n = _checks.instance("study", study, Study, "a Study").sweep_size
    # No design yet, but the checks of `threads` (and the header the client's rows go under).
    header = _core.sweep_csv(study, 0, 0, threads, True)
    if client is None:
        return _frame(_core.sweep_csv(study, 0, n, threads, True))
    if not all(callable(getattr(client, name, None)) for name in ("nthreads", "map", "gather")):
        raise _checks.type_error("client", "None or a distributed.Client", client)
    if chunk is None:
        workers = max(1, sum(client.nthreads().values()))
        chunk = max(1, _math.ceil(n / (4 * workers)))
    chunk = _checks.whole("chunk", chunk, 1, 2**63 - 1)
    text = study.to_yaml()
    starts = list(range(0, n, chunk))
    futures = client.map(_sweep_chunk, [text] * len(starts), starts,
                         [min(n, s + chunk) for s in starts], pure=False)
    parts = client.gather(futures)
    return _frame(header + "".join(parts))


def optimize(study, threads=0, seed=None, evaluations=None):
    """The constrained optimum of the study's objective (NLopt DIRECT-L then COBYLA) or the
    Pareto front of several (pagmo2 NSGA-II). Returns a dict with report.json's keys
    (variables, choices, mode, objectives, constraints, feasible, evaluations, seed, ...) plus
    'best_design' (a Design, PlanarDesign or ParallelDesign, None when nothing is feasible),
    'evaluations_table' (every design evaluated, a DataFrame) and 'pareto' (the front, a DataFrame; empty for one objective).
    Deterministic for a seed, whatever the threads."""
    out = _core.optimize(study, threads, seed, evaluations)
    result = _json.loads(out["report"])
    result["best_design"] = out["best_design"]
    result["evaluations_table"] = _frame(out["evaluations"])
    result["pareto"] = _frame(out["pareto"])
    return result
