"""Models are frozen, validated dataclasses; bad input names the parameter."""
import dataclasses
import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import projlib as pl
from projlib.core.limits import MAX_DOWNFORCE
from projlib.errors import ParameterError


def test_models_are_frozen():
    m = pl.QuadraticAero(eps_d=0.5, eps_l=0.1)
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.eps_d = 1.0


def test_coefficients_are_stored_as_plain_floats():
    m = pl.LinearAero(alpha=np.float64(0.25), beta=1)
    assert type(m.alpha) is float and type(m.beta) is float
    assert m.r == 4.0          # 1 / 0.25: one exact IEEE division


def test_lift_to_drag_ratio_without_drag_is_infinite():
    assert pl.LinearAero(0.0, 0.3).r == math.inf      # both returned by the alpha == 0 branch
    assert pl.LinearAero(0.0, 0.0).r == 0.0


@pytest.mark.parametrize("bad", [-0.1, math.nan, math.inf, -math.inf, 1e4])
@pytest.mark.parametrize("cls,name", [(pl.QuadraticAero, "eps_d"), (pl.QuadraticAero, "eps_l"),
                                      (pl.LinearAero, "alpha"), (pl.LinearAero, "beta")])
def test_bad_coefficient_raises_parameter_error_naming_it(cls, name, bad):
    # the quadratic law's eps_l may be a downforce (topspin) down to -MAX_DOWNFORCE
    low = -MAX_DOWNFORCE if (cls, name) == (pl.QuadraticAero, "eps_l") else 0.0
    bad = low - 0.1 if bad == -0.1 else bad
    with pytest.raises(ParameterError) as info:
        cls(**{name: bad})
    msg = str(info.value)
    assert name in msg and f"[{low:g}, 1000]" in msg


@pytest.mark.parametrize("bad", ["0.1", None, True, [0.1], np.array([0.1, 0.2])])
def test_wrong_type_raises_parameter_error(bad):
    with pytest.raises(ParameterError, match="eps_d must be a real number"):
        pl.QuadraticAero(eps_d=bad)


def test_parameter_error_is_a_value_error():
    assert issubclass(ParameterError, ValueError)


@given(st.floats(max_value=-1e-300, allow_infinity=True))
def test_any_negative_drag_is_rejected(x):
    with pytest.raises(ParameterError, match="alpha"):
        pl.LinearAero(alpha=x)


def test_every_model_is_one_protocol_and_a_foreign_object_is_rejected():
    for model in (pl.Vacuum(), pl.LinearAero(0.1), pl.QuadraticAero(0.5), pl.Wind(0.5, wind=0.1)):
        assert isinstance(model, pl.Model)
    with pytest.raises(ParameterError, match="model must be"):
        pl.flight_range(object(), 0.5)


def test_a_new_model_is_one_class_with_an_acceleration():
    # linear drag written only as an acceleration: the generic integration
    # must reproduce the closed form of LinearAero
    class Linear(pl.Model):
        def acceleration(self, u, v):
            return -0.3 * u, -0.3 * v
    assert pl.flight_range(Linear(), 0.7, -0.2) == pytest.approx(
        pl.flight_range(pl.LinearAero(0.3), 0.7, -0.2), rel=1e-11)
    assert pl.optimum_angle(Linear()).theta == pytest.approx(
        pl.optimum_angle(pl.LinearAero(0.3)).theta, abs=1e-9)


def test_method_is_a_closed_set_of_data_that_prints_as_its_text():
    opt = pl.optimum_angle(pl.QuadraticAero(0.5))
    assert opt.method is pl.Method.STATIONARY and opt.method == "stationary point"
    assert f"{opt.method}" == str(opt.method) == "stationary point"
    assert "method='stationary point'" in repr(opt)
    assert not opt.method.boundary and not opt.method.edge
