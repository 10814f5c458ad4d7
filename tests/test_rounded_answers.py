"""A right answer rounded too far gets "right, but to N decimals", for every number check of
the student's table: the lessons' Try-its and Your-turns (tryit.py) and the exercises' checks
at the example's numbers (example.py).  The decimals asked are the task's "(N decimals)", else
those its tolerance stands for (core.decimals_asked)."""
import math

import numpy as np
import pytest

from projlib.course import checks  # noqa: F401 (fills core.CHECKS)
from projlib.course.checks import core


def _number_checks():
    out = []
    for exercise, c in sorted(core.CHECKS.items()):
        if c.kind != "number":
            continue
        c = core.for_variant(c, exercise, None) if c.varies else c
        ref = c.expected()
        if np.ndim(ref) == 0 and core.decimals_asked(c, ref) is not None:
            out.append((exercise, c, float(ref)))
    return out


NUMBER_CHECKS = _number_checks()


def test_the_table_has_number_checks_with_decimals():
    ids = {e for e, _, _ in NUMBER_CHECKS}
    assert {"01.T1", "06.T1", "03.4", "07.2"} <= ids and len(ids) >= 25, sorted(ids)


@pytest.mark.parametrize("exercise, c, ref", NUMBER_CHECKS, ids=[e for e, _, _ in NUMBER_CHECKS])
@pytest.mark.parametrize("short", [1, 2])
def test_the_reference_rounded_short_is_right_but_too_rounded(exercise, c, ref, short):
    """The reference rounded to ``short`` decimals fewer than asked: either still within the
    tolerance (its next digits are zeros) or "right, but to k decimals", k below the asked."""
    asked = core.decimals_asked(c, ref)
    if asked - short < 0:
        pytest.skip(f"{exercise} asks for {asked} decimals")
    rounded = round(ref, asked - short)
    ok, message = core.verdict(exercise, rounded)
    if core.close(rounded, ref, c.atol, c.rtol):
        assert ok, (exercise, message)
        return
    known = [hint for wrong, hint in (c.mistakes() if c.mistakes else [])
             if wrong is not None and core.close(rounded, wrong, c.atol, c.rtol)]
    if known:                 # it is also a known mistake (07.T3: -5 is the slope at 37 deg)
        assert message == known[0], (exercise, message)
        return
    assert not ok and message.startswith("right, but to "), (exercise, rounded, message)
    given = int(message.split()[3])
    assert given < asked and f"asks for {asked}" in message, message
    assert f"{ref:.{asked}f}" not in message and repr(ref) not in message      # no answer


@pytest.mark.parametrize("exercise, c, ref", NUMBER_CHECKS, ids=[e for e, _, _ in NUMBER_CHECKS])
def test_a_wrong_answer_with_few_decimals_is_not_called_right(exercise, c, ref):
    """Off by more than half a unit of the last digit given: not "right, but ..."."""
    k = max(core.decimals_asked(c, ref) - 1, 0)
    wrong = next(w for w in (round(round(ref, k) + d * 10.0 ** -k, k) for d in (3, 4, 6, 7))
                 if core.decimals_given(w) == k)
    ok, message = core.verdict(exercise, wrong)
    assert not ok and not message.startswith("right"), (exercise, wrong, message)


def test_the_issue_s_answers_are_told_they_are_rounded_too_far():
    """issue 34: "-0.21 in 01 Try it 1 is told to check radians; 2.04 in 06 Try it 1 is told
    to raise gamma"."""
    ok, message = core.verdict("01.T1", -0.21)
    assert not ok and message.startswith("right, but to 2 decimals: the task asks for 4")
    ref = core.CHECKS["06.T1"].expected()
    ok, message = core.verdict("06.T1", round(ref, 2))
    assert math.isclose(round(ref, 2), ref, abs_tol=1e-3) or message.startswith("right, but to")


def test_decimals_given_and_asked():
    assert [core.decimals_given(x) for x in (2.0, -0.21, 0.1, 2.044, 1e-7)] == [0, 2, 1, 3, 7]
    c = core.CHECKS["01.T1"]
    assert core.decimals_asked(c, -0.21) == 4                     # its title: (4 decimals)
    from dataclasses import replace
    untitled = replace(c, title="a number", atol=5e-4)
    assert core.decimals_asked(untitled, 1.0) == 3                # 5e-4 = 10^-3 / 2
    assert core.decimals_asked(replace(untitled, atol=10.0), 1.0) is None


@pytest.mark.parametrize("short", [1, 2])
def test_a_pair_judged_by_its_own_rule_gets_the_rounded_hint_too(short):
    """04.T2 (two ratios r, 3 decimals each, judged by tryit's own rule): the pair rounded
    ``short`` decimals too far, or only one of them, is "right, but to k decimals"; one
    rounded and the other wrong is not."""
    from projlib.course.checks import tryit
    lin, quad = tryit._pair()
    rl, rq = round(lin, 3 - short), round(quad, 3 - short)
    for answer in [(rl, rq), (rl, quad), (lin, rq)]:
        if all(core.close(a, w, 1e-3, 0.0) for a, w in zip(answer, (lin, quad))):
            continue                              # its dropped digits were zeros: still right
        ok, message = core.verdict("04.T2", answer)
        assert not ok and message.startswith("right, but to "), (answer, message)
        assert "asks for 3" in message and f"{lin:.3f}" not in message, message
    ok, message = core.verdict("04.T2", (rl, quad + 0.05))
    assert not (message or "").startswith("right, but"), message
