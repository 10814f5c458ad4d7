"""The readable optimum (projlib.optimum.readable) alone, against the full search.

The bracket/secant path on the exact dL/dp is the one the docs point a student
to; optimum_angle puts closed forms and Newton steps before it and a global
scan after it.  Alone, on the reference cases (tests/reference/reference_values.json)
and the benchmark cases (benchmarks/cases.py), it must agree with the full
search to 1e-9 rad and meet the reference values to their stated tolerance.
It also stands alone as code: it imports neither the accelerator nor the scan,
and no module of projlib.optimum imports another's underscore names.
"""
import ast
import json
import math
import os
import pathlib
import sys

import pytest

import projlib as pl
from projlib.errors import ConvergenceError, NoLandingError
from projlib.optimum import readable
from projlib.optimum.result import NoFiniteOptimum, NotCertified

ROOT = pathlib.Path(__file__).resolve().parent.parent
OPTIMUM_DIR = ROOT / "projlib" / "optimum"
DOC = json.loads((ROOT / "tests" / "reference" / "reference_values.json").read_text())
OPTIMA = [e for e in DOC["entries"] if e["kind"] == "optimum"]
AGREE = 1e-9                      # rad, readable path vs the full search
ANGLE_ATOL, RANGE_RTOL, TIME_RTOL = 1e-9, 1e-11, 1e-11   # tests/test_reference_values.py


def _benchmark_cases():
    bench = str(ROOT / "benchmarks")
    sys.path.insert(0, bench)
    try:
        import cases
    finally:
        sys.path.remove(bench)
    return [(c["name"], c["model"], c["zeta"], c["gamma"]) for c in cases.CASES]


def _reference_cases():
    seen, out = set(), []
    for e in OPTIMA:
        key = (e["model"], tuple(sorted(e["params"].items())), e["zeta"], e["gamma"])
        if key not in seen:
            seen.add(key)
            out.append((e["case"], getattr(pl, e["model"])(**e["params"]), e["zeta"],
                        e["gamma"]))
    return out


CASES = _reference_cases() + _benchmark_cases()


@pytest.mark.parametrize("name, model, zeta, gamma", CASES, ids=[c[0] for c in CASES])
def test_readable_path_alone_agrees_with_the_full_search(name, model, zeta, gamma):
    full = pl.optimum_angle(model, zeta, gamma)
    got = readable.optimum_angle(model, zeta, gamma)
    assert got.method == "stationary point"
    assert full.method in (pl.Method.STATIONARY, pl.Method.CLOSED_FORM)
    assert abs(got.theta - full.theta) <= AGREE
    assert abs(got.psi - full.psi) <= AGREE
    assert got.range == pytest.approx(full.range, rel=1e-11)
    assert got.flight_time == pytest.approx(full.flight_time, rel=1e-8)


@pytest.mark.parametrize("entry", OPTIMA, ids=[e["id"] for e in OPTIMA])
def test_readable_path_alone_meets_the_high_precision_reference(entry):
    model = getattr(pl, entry["model"])(**entry["params"])
    opt = readable.optimum_angle(model, entry["zeta"], entry["gamma"])
    ref, quantity = float(entry["value"]), entry["quantity"]
    if quantity in ("optimum_theta", "optimum_psi"):
        assert abs(getattr(opt, quantity[len("optimum_"):]) - ref) <= ANGLE_ATOL
    elif quantity == "optimum_range":
        assert opt.range == pytest.approx(ref, rel=RANGE_RTOL, abs=0.0)
    else:
        assert quantity == "optimum_flight_time"
        tol = TIME_RTOL * abs(ref) + abs(float(entry["dT_dtheta"])) * ANGLE_ATOL
        assert abs(opt.flight_time - ref) <= tol


@pytest.mark.parametrize("model, zeta, method", [
    (pl.QuadraticAero(0.3, 2.0), -0.2, pl.Method.EDGE_JUMP),
    (pl.QuadraticAero(0.0, 0.63), -0.7, pl.Method.EDGE_TOUCH),
    (pl.QuadraticAero(0.0, 1.5), 0.0, pl.Method.BOUNDARY_GROUND)], ids=str)
def test_readable_path_declines_where_only_the_global_scan_can_answer(model, zeta, method):
    assert pl.optimum_angle(model, zeta).method is method
    with pytest.raises(NotCertified):
        readable.optimum_angle(model, zeta)


def test_its_errors_are_the_library_errors():
    assert issubclass(NotCertified, ConvergenceError)
    assert issubclass(NoFiniteOptimum, NoLandingError)
    with pytest.raises(pl.errors.ZetaAboveApexError):
        readable.optimum_angle(pl.QuadraticAero(1.0), 0.45)
    with pytest.raises(pl.errors.ParameterError):
        readable.optimum_angle(pl.Vacuum(), 0.5)


def test_secant_root_raises_instead_of_returning_an_error():
    assert readable.secant_root(math.cos, 0.0, 3.0) == pytest.approx(math.pi / 2, abs=1e-14)
    with pytest.raises(NotCertified):
        readable.secant_root(lambda x: math.nan, 0.0, 1.0)


def _imports(path):
    """(module, names, level) of each ``from ... import`` in the file."""
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            yield node.module or "", [a.name for a in node.names], node.level


def test_readable_module_stands_alone_and_is_short():
    path = OPTIMUM_DIR / "readable.py"
    assert len(path.read_text().splitlines()) <= 310
    modules = {m for m, _, level in _imports(path) if level == 1}
    assert modules <= {"problem", "result"}


def test_no_module_of_the_optimum_imports_another_ones_underscore_names():
    # within projlib.optimum (from .x import _y, or x._y on a sibling module);
    # the underscore names of projlib.flight are the model protocol's to rename
    siblings = {p.stem for p in OPTIMUM_DIR.glob("*.py")}
    for path in sorted(OPTIMUM_DIR.glob("*.py")):
        for module, names, level in _imports(path):
            if level == 1:
                private = [n for n in names if n.startswith("_") and not n.startswith("__")]
                assert not private, f"{path.name} imports {private} from .{module}"
        for node in ast.walk(ast.parse(path.read_text())):
            if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name)
                    and node.value.id in siblings and node.attr.startswith("_")):
                raise AssertionError(f"{path.name} uses {node.value.id}.{node.attr}")


def test_the_docs_of_the_package_point_to_the_readable_path():
    assert "readable" in (pl.optimum.__doc__ or "")
    assert os.path.basename(readable.__file__) == "readable.py"
