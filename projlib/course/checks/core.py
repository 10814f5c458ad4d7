"""The machinery of the exercise checks: :class:`Check`, the verdicts and hints,
:func:`feedback` and :func:`check`.  The checks themselves are data: the student's table
:data:`CHECKS` (the lessons' tasks from tryit.py, the graded exercises' public side from
example.py), filled by projlib.course.checks; the answer key's tables are the instructor's
package's (projlib_instructor.keys), which passes them as ``table=``."""
import math
import re
import types
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np

import projlib as pl
from projlib.core.validate import check_bool, show

from . import remote

__all__ = [
    "CHECKS",
    "Check",
    "Sampled",
    "Verdict",
    "check",
    "feedback",
    "projlib_names",
    "reaches_projlib",
    "tryit",
    "verdict",
]

#: g in m/s^2: a dimensional formula is off by this factor (or by its inverse).
G_SI = 9.81
_G_REL = 0.01            # 9.80665 and 9.8 count as "g" too

NOT_DONE = "not done yet: replace raise NotImplementedError() with your code"

#: exercise id "NN.k" (graded: its public side, example.py) or "NN.Tk" (a lesson's Try it,
#: tryit.py) -> its Check (filled by projlib.course.checks).
CHECKS = {}


def tryit(exercise):
    """Whether ``exercise`` is a lesson's own task, ungraded: a Try it ("NN.Tk") or a Your turn
    ("NN.Yk"), not an exercise "NN.k"."""
    return isinstance(exercise, str) and exercise[3:4] in ("T", "Y")


# --------------------------------------------------------------------------- helpers
def close(a, e, atol, rtol):
    a, e = np.asarray(a, dtype=float), np.asarray(e, dtype=float)
    if a.shape != e.shape:
        return False
    both_nan = np.isnan(a) & np.isnan(e)
    with np.errstate(invalid="ignore"):
        ok = np.abs(a - e) <= atol + rtol * np.abs(e)
    return bool(np.all(ok | both_nan))


def _ratio_close(a, e, factor, rel):
    """Whether a = factor * e elementwise, within a relative tolerance (e nonzero)."""
    a, e = np.asarray(a, dtype=float), np.asarray(e, dtype=float)
    if a.shape != e.shape or not np.all(np.isfinite(a)) or np.any(np.abs(e) < 1e-12):
        return False
    return bool(np.all(np.abs(a / e / factor - 1.0) <= rel))


def _type_hint(answer):
    """The hint for an answer of a type that is no number (None when it may be one)."""
    if isinstance(answer, (bool, np.bool_)):
        return f"expected a number, got a bool ({answer!r})"
    if answer is None:
        return "expected a number, got None: did the cell assign the variable (not just print it)?"
    if isinstance(answer, str) and _numeric_string(answer) is None:
        return "expected a number, got a string that is no number: assign the number itself"
    if callable(answer):
        return "expected a number, got a function: call it and pass the result"
    free = free_symbols(answer)
    if free:
        return (f"expected a number, got an expression that still holds {', '.join(free)}: "
                "substitute your numbers (.subs) so that a number is left")
    if isinstance(answer, complex) or _complex_array(answer):
        return "expected a real number, got a complex one: a square root of a negative number?"
    return None


def free_symbols(answer):
    """The names of a sympy expression's free symbols (none for anything else)."""
    try:
        free = getattr(answer, "free_symbols", None)
        return sorted(str(x) for x in free) if free else []
    except Exception:                   # a hostile object: not a sympy expression
        return []


def _complex_array(answer):
    try:
        return bool(np.iscomplexobj(answer))
    except Exception:                   # a ragged or recursive list is no array at all
        return False


def _finite_hint(value):
    """The hint for a float that is NaN or infinite (None for a finite one)."""
    if math.isnan(value):
        return "your answer is NaN: look for 0/0, sqrt or arccos of an out-of-range value"
    if math.isinf(value):
        return "your answer is infinite: look for a division by zero"
    return None


def _numeric_string(text):
    """The number a string spells ("38.33", " 38.33 deg", "-0.21"), else None."""
    text = text.strip().lower().removesuffix("°").removesuffix("deg").removesuffix("degrees")
    try:
        value = float(text.strip().replace("\u2212", "-"))
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def _as_number(answer):
    """(float, None) or (None, hint) for an answer that should be one real number."""
    hint = _type_hint(answer)
    if hint:
        return None, hint
    if isinstance(answer, str):
        return _numeric_string(answer), None
    if isinstance(answer, (list, tuple, np.ndarray)):
        arr = np.asarray(answer)
        if arr.size != 1:
            return None, (f"expected one number, got {type(answer).__name__} of shape {arr.shape}:"
                          " pick the single value asked for")
        answer = arr.reshape(()).item()
    try:
        value = float(answer)
    except OverflowError:
        return None, ("your answer is an integer too large for a float (beyond 1.8e308): "
                      "look for a power or factorial that grew too fast")
    except Exception:                   # TypeError, ValueError, or a __float__ that raises
        return None, f"expected a number, got {type(answer).__name__}"
    hint = _finite_hint(value)
    return (None, hint) if hint else (value, None)


def as_number(answer):
    """(float, None) for an answer that reads as one real number, else (None, hint)."""
    return _as_number(answer)


def _unit_hint(answer, expected, unit, atol, rtol):
    """Degrees for radians (or back), or the complement of the angle."""
    deg = 180.0 / math.pi
    expected = np.asarray(expected)
    if unit == "rad" and close(answer, expected * deg, atol * deg, rtol):
        return "these look like degrees; radians are expected (use math.radians or .theta)"
    if unit == "deg" and close(answer, expected / deg, atol / deg, rtol):
        return "these look like radians; degrees are expected (use math.degrees or .theta_deg)"
    right_angle = {"rad": math.pi / 2, "deg": 90.0}.get(unit)
    if right_angle is not None and close(answer, right_angle - expected, atol, rtol):
        return ("this is the complement (90 deg minus the angle): measure the angle from the "
                "horizontal")
    return None


def _factor_hint(answer, expected, atol, rtol):
    """The sign, a factor 2 or a factor g (for an expected value that is not zero)."""
    if not np.any(np.abs(np.asarray(expected)) > 1e-12):
        return None
    if close(answer, -np.asarray(expected), atol, rtol):
        return "the sign is wrong: check the direction (up/down, forward/back) of each term"
    for f, text in ((2.0, "twice"), (0.5, "half")):
        if _ratio_close(answer, expected, f, max(rtol, 1e-6)):
            return f"off by a factor of 2 (yours is {text} what it should be)"
    if any(_ratio_close(answer, expected, f, _G_REL) for f in (G_SI, 1.0 / G_SI)):
        return ("off by a factor of g (9.81): in the paper's dimensionless units g = 1; "
                "in SI units, divide by g exactly once")
    return None


def generic_hint(answer, expected, unit, atol, rtol):
    """Hints that fit every numerical answer: units, sign, factor 2 or g."""
    return (_unit_hint(answer, expected, unit, atol, rtol)
            or _factor_hint(answer, expected, atol, rtol))


@dataclass(frozen=True)
class Check:
    """One exercise's check.

    kind : "number" (answer is a float), "function" (answer is called at the
    ``probes``), "figure" (a matplotlib Figure, judged by ``judge``) or
    "choice" (answer compared for equality).
    expected : callable returning the expected value (number), or for a
    function check the reference function; evaluated at check time.
    mistakes : callable returning [(wrong value or function, hint), ...].
    near : (tolerance, hint): an answer within this tolerance but not within
    atol/rtol gets the hint (e.g. "grid too coarse").
    """

    title: str
    kind: str
    expected: Callable
    unit: str = None
    atol: float = 1e-9
    rtol: float = 1e-9
    probes: tuple = ()
    mistakes: Callable = None
    near: tuple = None
    fallback: str = "not yet: check your derivation against the lesson"
    judge: Callable = None
    labels: tuple = field(default=())
    where_wrong: Callable = None
    #: For the grader: the answer is a sympy expression in these symbols, judged at
    #: ``samples`` (tuples of their values); the sandbox hands back only those values.
    symbols: tuple = ()
    samples: tuple = ()
    #: A function answer must not call projlib (the student implements it).
    own: bool = True
    #: The check's numbers come from the student's variant: ``expected`` and ``mistakes``
    #: take it (a :class:`~projlib.course.checks.variants.Variant`) as their argument.
    varies: bool = False
    #: The hint for an answer that is still ``None`` (a lesson's Try-it cell not filled
    #: in); None: judged like any other answer.
    unanswered: str = None
    #: A choice that counts only with the number that decides it: (what the number is,
    #: callable giving it, absolute tolerance). The answer is then (choice, number).
    support: tuple = None
    #: A graded exercise in the student's package (checks.example): its public entry, for
    #: the form of an answer at a student's own numbers; None for the key and the lessons.
    form: dict = None

    @property
    def collect(self):
        """What the grader's sandbox hands back: "value", "call", "figure" or "sympy"."""
        if self.samples:
            return "sympy"
        return {"function": "call", "figure": "figure"}.get(self.kind, "value")


class Sampled:
    """A sympy expression evaluated elsewhere (in the grader's sandbox): the names of its
    free symbols and its values at a check's ``samples`` (None where it is no number)."""

    def __init__(self, symbols, values):
        self.symbols, self.values = tuple(symbols), tuple(values)


# ---------------------------------------------------------------------- the verdicts
def _mistake_hint(candidates, value, atol, rtol):
    for wrong, hint in candidates:
        if wrong is not None and close(value, wrong, atol, rtol):
            return hint
    return None


def _call_all(func, probes):
    """Student's function at every probe: (values, first error) or (None, hint).

    A probe at which the function raises gives NaN (and its error is reported
    unless a known mistake explains the whole pattern).
    """
    values, error = [], None
    for args in probes:
        try:
            r = func(*args)
        except NotImplementedError:
            return None, NOT_DONE
        except Exception as exc:  # the student's bug, reported, not raised
            error = error or f"your function raised {type(exc).__name__} at {_args(args)}: {exc}"
            values.append(None)
            continue
        if isinstance(r, (bool, np.bool_)) or r is None or isinstance(r, str):
            return None, f"your function returned {type(r).__name__}; it should return numbers"
        if np.iscomplexobj(r):
            return None, "your function returned complex numbers: return real numbers (x, y)"
        try:
            values.append(np.asarray(r, dtype=float))
        except (TypeError, ValueError):
            return None, f"your function returned {type(r).__name__}; it should return numbers"
    return values, error


def at_probes(func, probes):
    out = []
    for args in probes:
        try:
            out.append(np.asarray(func(*args), dtype=float))
        except Exception:  # a mistake that cannot be evaluated there: a raise
            out.append(None)
    return out


def _same(values, cand, atol, rtol):
    for v, w in zip(values, cand):
        if v is None or w is None:
            if v is not w:
                return False
        elif not close(v, w, atol, rtol):
            return False
    return True


def _args(args):
    return ", ".join(np.array2string(np.asarray(a), precision=4, threshold=4)
                     if isinstance(a, np.ndarray) else repr(a) for a in args)



def sympy_values(expr, names, samples, left, symbols_hint, where):
    """The values of a sympy expression (or a :class:`Sampled`) at ``samples``, points of the
    symbols ``names`` (matched by name).  A symbol outside ``names`` raises ValueError with its
    hint in ``left`` (else ``symbols_hint``); a value that is no finite real number raises
    TypeError naming ``where`` ("at some r")."""
    not_real = f"your expression is not a real number {where}"
    if isinstance(expr, Sampled):
        if set(expr.symbols) - set(names):
            raise ValueError(symbols_hint)
        if len(expr.values) != len(samples) or any(x is None for x in expr.values):
            raise TypeError(not_real)
        return [float(x) for x in expr.values]
    free = {str(x): x for x in expr.free_symbols}
    unknown = set(free) - set(names)
    if unknown:
        raise ValueError(next((left[k] for k in sorted(unknown) if k in left), symbols_hint))
    out = []
    for point in samples:
        try:
            value = complex(expr.subs({free[k]: x for k, x in zip(names, point) if k in free}))
        except (TypeError, ValueError, ZeroDivisionError):
            value = complex("nan")
        if abs(value.imag) > 1e-12 or not math.isfinite(value.real):
            raise TypeError(not_real)
        out.append(value.real)
    return out

def decimals_asked(c, expected):
    """The decimals a number check asks for: its title's "(N decimals)", else those its
    tolerance at ``expected`` stands for (atol + rtol |expected| = 10^-N / 2); None when
    they are no whole decimals (a tolerance of 10 or more)."""
    said = re.search(r"\((\d+) decimals?\)", c.title or "")
    if said:
        return int(said.group(1))
    tol = c.atol + c.rtol * abs(float(expected))
    if not tol > 0.0:
        return None
    asked = round(-math.log10(2.0 * tol))
    return asked if asked > 0 else None


def decimals_given(value):
    """How many decimals ``value`` was given to (the fewest that spell it), 0 to 15."""
    for k in range(16):
        if value == round(value, k):
            return k
    return None


def rounded_hint(c, value, expected):
    """"right, but to N decimals" for an answer rounded too far (it is the reference rounded
    to fewer decimals than the task asks for), else None."""
    return rounded_hint_to(decimals_asked(c, expected), value, expected, c.atol)


def rounded_hint_to(asked, value, expected, atol=0.0):
    """:func:`rounded_hint` for a task that asks for ``asked`` decimals within ``atol`` (a
    check with its own judge)."""
    given = decimals_given(value)
    if asked is None or given is None or given >= asked or value == 0.0:
        return None                     # 0 keeps no digit of the answer: not a rounding of it
    if abs(value - float(expected)) > 0.5 * 10.0 ** -given * (1.0 + 1e-9) + atol:
        return None
    return (f"right, but to {given} decimal{'' if given == 1 else 's'}: the task asks for "
            f"{asked}; keep every digit until the end and round only the answer")


def _verdict_number(c, answer):
    value, hint = _as_number(answer)
    if hint:
        return False, hint
    expected = c.expected()
    if close(value, expected, c.atol, c.rtol):
        return True, None
    candidates = c.mistakes() if c.mistakes else []
    hint = (_mistake_hint(candidates, value, c.atol, c.rtol)
            or (np.ndim(expected) == 0 and rounded_hint(c, value, expected))
            or generic_hint(value, expected, c.unit, c.atol, c.rtol))
    if hint:
        return False, hint
    if c.near and close(value, expected, c.near[0], 0.0):
        return False, c.near[1]
    return False, c.fallback


def _shape_hint(c, values, expected):
    """The first probe where the student's result has the wrong shape (None if none)."""
    for args, v, e in zip(c.probes, values, expected):
        if v is not None and v.shape != e.shape:
            return (f"wrong shape at {_args(args)}: yours is {v.shape}, expected {e.shape}"
                    + (" (return x and y as two arrays)" if e.ndim == 2 else ""))
    return None


def _function_mistake_hint(c, values):
    """The hint of the known wrong function that gives the student's values at every probe."""
    for wrong, hint in (c.mistakes() if c.mistakes else []):
        if _same(values, at_probes(wrong, c.probes), c.atol, c.rtol):
            return hint
    return None


def _where_wrong_hint(c, values, expected, bad):
    """Hints from where the values are wrong: the check's own, a generic one, NaN, near."""
    hint = c.where_wrong(bad) if c.where_wrong else None
    if hint:
        return hint
    flat_v = np.concatenate([v.ravel() for v in values])
    flat_e = np.concatenate([e.ravel() for e in expected])
    hint = generic_hint(flat_v, flat_e, c.unit, c.atol, c.rtol)
    if hint:
        return hint
    nan = [args for args, v, e in zip(c.probes, values, expected)
           if np.any(np.isnan(v) & ~np.isnan(e))]
    if nan:
        return f"your function returns NaN at {_args(nan[0])}, where the answer is a number"
    if c.near and all(close(v, e, c.near[0], c.near[0]) for v, e in zip(values, expected)):
        return c.near[1]
    return None


def projlib_names(func, depth=3, _seen=None):
    """The names through which ``func`` (and the notebook's functions it calls, ``depth``
    deep) reaches projlib: its globals that are projlib modules, functions or classes."""
    seen = set() if _seen is None else _seen
    code = getattr(func, "__code__", None)
    if not isinstance(code, types.CodeType) or id(code) in seen or depth < 0:
        return set()
    seen.add(id(code))
    names, codes = set(), [code]
    while codes:
        co = codes.pop()
        names.update(co.co_names)
        codes += [k for k in co.co_consts if isinstance(k, types.CodeType)]
    namespace = getattr(func, "__globals__", None) or {}
    found = set()
    for name in names:
        obj = namespace.get(name)
        module = (
            obj.__name__ if isinstance(obj, types.ModuleType) else getattr(obj, "__module__", None)
        )
        if isinstance(module, str) and (module == "projlib" or module.startswith("projlib.")):
            found.add(name)
        elif isinstance(obj, types.FunctionType) and obj.__module__ in ("__main__", None):
            found |= projlib_names(obj, depth - 1, seen)
    return found


def reaches_projlib(func):
    """How a student's function reaches projlib: projlib's own function handed in, or one
    written in the notebook (``__main__``) that calls it; nothing for other modules'."""
    module = getattr(func, "__module__", None) or ""
    if module == "projlib" or module.startswith("projlib."):
        return {getattr(func, "__name__", "a projlib function")}
    return projlib_names(func) if module == "__main__" else set()


def _verdict_function(c, func):
    if not callable(func):
        return False, f"expected a function (def ...), got {type(func).__name__}"
    uses = getattr(func, "projlib_uses", None)
    uses = reaches_projlib(func) if uses is None else set(uses)
    if c.own and uses:
        return False, (f"your function calls projlib ({', '.join(sorted(uses))}): implement it "
                       "yourself (math, numpy, scipy); projlib is what the check compares with")
    values, error = _call_all(func, c.probes)
    if values is None:
        return False, error
    expected = [np.asarray(c.expected(*args), dtype=float) for args in c.probes]
    hint = _shape_hint(c, values, expected)
    if hint:
        return False, hint
    if _same(values, expected, c.atol, c.rtol):
        return True, None
    hint = _function_mistake_hint(c, values) or error
    if hint:
        return False, hint
    bad = [
        args for args, v, e in zip(c.probes, values, expected) if not close(v, e, c.atol, c.rtol)
    ]
    hint = _where_wrong_hint(c, values, expected, bad)
    if hint:
        return False, hint
    if len(bad) < len(c.probes):
        where = "; ".join(_args(a) for a in bad[:3])
        return False, f"right at some inputs but wrong at {where}. {c.fallback}"
    return False, c.fallback


def _choice_type_hint(expected, answer, labels):
    """The hint for a choice answered with the wrong type (None when the type fits)."""
    if isinstance(expected, str) and not isinstance(answer, str):
        return ("expected one of the words " + ", ".join(repr(x) for x in labels)
                + f" (a string), got {type(answer).__name__}")
    if isinstance(expected, int) and not isinstance(expected, bool):
        if isinstance(answer, (bool, np.bool_)) or not isinstance(answer, (int, float, np.number)):
            return f"expected a whole number (an int), got {type(answer).__name__}"
    return None


def _verdict_supported_choice(c, answer):
    """A choice with the number that decides it: right only when both are."""
    what, number, atol = c.support
    if (isinstance(answer, (str, bytes)) or not hasattr(answer, "__len__") or len(answer) != 2):
        return False, (f"expected a pair (your choice, {what}), got {type(answer).__name__}: "
                       "the choice counts only with the number that decides it")
    choice, value = answer
    value, problem = as_number(value)
    if problem:
        return False, f"the second item must be {what}: {problem}"
    if abs(value - number()) > atol:
        return False, (f"{what} is not right yet (to {atol:g}); compute it again, then let it "
                       "decide the choice")
    ok, hint = _verdict_choice(replace(c, support=None), choice)
    if not ok and hint == c.fallback:
        return False, ("your number is right, but it does not say what your choice says: read it "
                       "again")
    return ok, hint


def _verdict_choice(c, answer):
    if c.support:
        return _verdict_supported_choice(c, answer)
    expected = c.expected()
    if (
        isinstance(expected, int)
        and isinstance(answer, str)
        and _numeric_string(answer) is not None
    ):
        answer = _numeric_string(answer)          # "30" for 30
    hint = _choice_type_hint(expected, answer, c.labels)
    if hint:
        return False, hint
    if isinstance(answer, str) and isinstance(expected, str):
        if answer.strip().lower() == expected:
            return True, None
        if answer.strip().lower() not in c.labels:
            return False, "answer with one of: " + ", ".join(repr(x) for x in c.labels)
        return False, c.fallback
    if isinstance(answer, (bool, np.bool_)) != isinstance(expected, bool):
        return False, f"expected {type(expected).__name__}, got {type(answer).__name__}"
    if answer == expected:
        return True, None
    return False, c.fallback


def feedback(exercise, answer, variant=None, table=None):
    """(passed, message) for an exercise; the message never contains the expected value."""
    return verdict(exercise, answer, variant=variant, table=table)


def for_variant(c, exercise, variant):
    """The check with its numbers bound to ``variant`` (the examples' when None)."""
    from .variants import Variant
    from .variants import variant as example
    if not isinstance(variant, Variant) or variant.lesson != exercise[:2]:
        variant = example(exercise[:2], "")
    expected, mistakes = c.expected, c.mistakes
    support = None if c.support is None else (
        c.support[0], lambda: c.support[1](variant), c.support[2])
    return replace(c, varies=False, expected=lambda: expected(variant), support=support,
                   mistakes=None if mistakes is None else (lambda: mistakes(variant)))


def verdict(exercise, answer, probes=None, variant=None, table=None):
    """:func:`feedback`, with a function answer called at ``probes`` instead of the check's
    own, and the numbers of ``variant`` (a student's
    :func:`~projlib.course.checks.variants.variant`; the examples' when None).  ``table``:
    {exercise: Check} (default :data:`CHECKS`, the student's; the grader passes its key)."""
    table = CHECKS if table is None else _check_table(table)
    if not isinstance(exercise, str) or exercise not in table:
        raise pl.ParameterError(
            f"exercise must be one of {', '.join(sorted(table))}, got {show(exercise)}")
    c = table[exercise]
    if c.kind == "form" or (c.form is not None and _own_numbers(variant, exercise)
                            and c.kind in ("number", "choice")):
        from .example import form_verdict
        return _guarded(form_verdict, c, answer)
    if c.varies:
        c = for_variant(c, exercise, variant)
    if probes is not None:
        c = replace(c, probes=tuple(probes))
    verdict = {"number": _verdict_number, "function": _verdict_function,
               "choice": _verdict_choice, "figure": lambda c, a: c.judge(a),
               "custom": lambda c, a: c.judge(a)}[c.kind]
    if answer is None and c.unanswered:
        return False, c.unanswered
    return _guarded(verdict, c, answer)


def _check_table(table):
    """``table`` if it is a non-empty {exercise: Check}, else a ParameterError naming it."""
    if not isinstance(table, dict) or not table or not all(
            isinstance(k, str) and isinstance(c, Check) for k, c in table.items()):
        raise pl.ParameterError("table must be a non-empty dict {exercise id: Check} (a key's "
                                f"CHECKS), got {show(table)}")
    return table


def _own_numbers(variant, exercise):
    """Whether ``variant`` is a student's own (not the examples') for ``exercise``."""
    from .variants import Variant
    return isinstance(variant, Variant) and bool(variant.student) and \
        variant.lesson == exercise[:2]


def _guarded(verdict, c, answer):
    """(ok, message) of ``verdict(c, answer)``; ok None: only the form was judged."""
    try:
        ok, hint = verdict(c, answer)
    except NotImplementedError:
        ok, hint = False, NOT_DONE
    except Exception:               # an answer nobody planned for: a hint, never a traceback
        ok, hint = False, _unreadable_hint(answer)
    return ok, ("correct" if ok else hint)


def _unreadable_hint(answer):
    """The hint for an answer the check could not read (a recursive list, a hostile object)."""
    return (_type_hint(answer) or f"could not read your answer (a {type(answer).__name__}) as "
            "the number or numbers asked for: assign plain floats (or a list or array of them)")


class Verdict:
    """What :func:`check` answers: true when correct; shown in a notebook as one line,
    ✓ or ✗ and the hint, wrapped at words (never a traceback)."""

    def __init__(self, exercise, ok, message):
        #: pending: only the answer's form was checked (the grader judges the answer)
        self.pending = ok is None
        self.exercise, self.ok, self.message = exercise, bool(ok), message

    def __bool__(self):
        return self.ok

    def __eq__(self, other):
        return self.ok == other if isinstance(other, bool) else NotImplemented

    __hash__ = None

    def _mark(self):
        return "✓" if self.ok else "○" if self.pending else "✗"

    def __repr__(self):
        return f"{self._mark()} {self.exercise}: {plain(self.message)}"

    def _repr_html_(self):
        import html
        mark = self._mark()
        colour = {"✓": "#1b5e20", "○": "#1a3f6f"}.get(mark, "#8a1c1c")
        return (f'<div role="status" style="white-space: normal; overflow-wrap: normal; '
                f'word-break: normal; max-width: 80ch; color: {colour}">'
                f'<strong>{mark} {html.escape(self.exercise)}</strong>: '
                f'{code_html(self.message)}</div>')


def plain(message):
    """A hint as plain text: a `code` span's backticks dropped (the hints are written in
    Markdown's backticks; a notebook's plain output would print them literally)."""
    return message.replace("`", "")


def code_html(message):
    """A hint as HTML: escaped, each `code` span a <code> element (an unpaired backtick
    dropped)."""
    import html
    parts = html.escape(message).split("`")
    if len(parts) % 2 == 0:
        parts[-2:] = [parts[-2] + parts[-1]]
    return "".join(f"<code>{p}</code>" if k % 2 else p for k, p in enumerate(parts))


_NO_ANSWER = object()


def _named_answer(exercise, name, call, namespace):
    """(answer, None) for the notebook's ``name`` (called when ``call``), else (None, hint)."""
    if not isinstance(name, str) or name not in namespace:
        todo = (
            ""
            if tryit(exercise)
            else " (after replacing raise NotImplementedError() with your code)"
        )
        return None, f"not answered yet: run the cell above that defines {name}{todo}"
    answer = namespace[name]
    if not call:
        return answer, None
    if not callable(answer):
        return None, f"{name} should be a function (def {name}(): ...), got {type(answer).__name__}"
    try:
        return answer(), None
    except NotImplementedError:
        return None, NOT_DONE
    except Exception as exc:  # the student's error, as a hint
        return None, f"your {name}() raised {type(exc).__name__}: {exc}"


def _show(figure):
    """Show a figure the check called for (in a notebook), then close it."""
    try:
        import matplotlib.pyplot as plt
        from IPython.display import display
    except ImportError:
        return
    if hasattr(figure, "savefig"):
        display(figure)
        plt.close(figure)


#: choice exercise -> the first answer checked in this kernel (a choice is not for guessing)
_CHOSEN = {}


def judged_choice(message):
    """Whether a choice exercise's verdict ``message`` judged the choice itself (not its
    form, nor the number that decides it): only such an answer counts as a guess."""
    return not (message.startswith(("not answered", "not done", "answer with one of",
                                    "expected ", "the second item", "the number",
                                    "the supporting")) or " is not right yet " in message)


def _one_guess(exercise, answer, ok, message):
    """A choice exercise answers ✓/✗ for the first answer checked in a kernel; a different
    answer afterwards gets no verdict (the grader judges only the notebook's answer)."""
    try:
        key = repr(answer[0] if CHECKS[exercise].support else answer)[:100]
    except Exception:  # an answer whose repr fails: not a guess worth keeping
        return ok, message
    if not judged_choice(message):
        return ok, message                          # no choice judged yet: not a guess
    if _CHOSEN.setdefault(exercise, key) == key:
        return ok, message
    return False, (f"you already checked another answer to {exercise} in this session: a choice "
                   "is not for guessing, so this one is not checked. Compute the comparison the "
                   "task asks for and trust it (restarting the kernel resets this)")


#: The module of the instructor's key (in its own distribution, never in a student's).
GRADER_KEYS = "projlib_instructor.keys"


def grader_table():
    """The key's checks when nbgrader autogrades (``NBGRADER_EXECUTION=autograde``) where
    the instructor's package is installed, so that its autograde judges each student's own
    numbers; else None (the student's table).  Looked up by name at run time: the student's
    package holds no reference to the key, and without it nothing changes."""
    import importlib
    import os
    if os.environ.get("NBGRADER_EXECUTION") != "autograde":
        return None
    try:
        return importlib.import_module(GRADER_KEYS).CHECKS
    except ImportError:
        return None


def check(exercise, answer=_NO_ANSWER, *, name=None, call=False, example=False):
    """✓ or a hint for an answer to ``exercise`` ("NN.k"), as a :class:`Verdict` (true when
    correct); never the expected value.

    ``check("01.1", theta)`` checks a value, with the numbers of the notebook's variant
    ``my`` (see :mod:`.variants`) where the exercise has them.  In the check cells,
    ``check("01.1", name="theta_opt_deg")`` takes the notebook's variable of that name, so an
    exercise not answered yet says so in one line; ``call=True`` calls it (a plotting
    function) and shows the figure.  ``example=True``: the answer was computed with the
    example's numbers (``variant(lesson, "")``), and is judged in full against them.  A graded
    exercise at a student's own numbers gets a check of its form only (○): its answer is
    judged when the work is graded; on the course's hub, with its check service, the service
    judges it at the student's own numbers (and an implement task at inputs it draws), a
    limited number of times per exercise (:mod:`.remote`).  Under nbgrader (``NBGRADER_EXECUTION``
    set) a wrong
    answer raises AssertionError, so that nbgrader's own autograde counts it; in nbgrader's
    autograde on the instructor's machine the key judges (:func:`grader_table`).
    """
    import inspect
    import os
    caller = inspect.currentframe().f_back.f_globals
    example = check_bool("example", example)
    mine = None if example else caller.get("my")   # the notebook's variant (this student's)
    table = grader_table()
    if name is not None:
        answer, hint = _named_answer(exercise, name, call, caller)
        if call and hint is None:
            _show(answer)
        ok, message = (False, hint) if hint else feedback(exercise, answer, mine, table)
    else:
        answer = None if answer is _NO_ANSWER else answer
        ok, message = feedback(exercise, answer, mine, table)
    ok, message = remote.consult(exercise, answer, ok, message, example=example, table=table)
    if exercise in CHECKS and CHECKS[exercise].kind == "choice" and ok is not None:
        ok, message = _one_guess(exercise, answer, ok, message)
    verdict = Verdict(exercise, ok, message)
    if ok is False and os.environ.get("NBGRADER_EXECUTION"):
        raise AssertionError(repr(verdict))
    return verdict


# ------------------------------------------------------------------ reference values
def optimum(model, zeta=0.0, gamma=0.0):
    return pl.optimum_angle(model, zeta=zeta, gamma=gamma)


# ---------------------------------------------------------------------- figures
def lines_of(fig):
    from matplotlib.figure import Figure
    if hasattr(fig, "figure") and not isinstance(fig, Figure):      # an Axes
        fig = fig.figure
    if not isinstance(fig, Figure):
        return None, f"expected a matplotlib Figure (return fig), got {type(fig).__name__}"
    axes = fig.get_axes()
    if not axes:
        return None, "your figure has no axes"
    ax = axes[0]
    if not ax.get_xlabel() or not ax.get_ylabel():
        return None, "label both axes (ax.set_xlabel, ax.set_ylabel), with units"
    lines = [ln for a in axes for ln in a.get_lines() if len(np.atleast_1d(ln.get_xdata())) > 5]
    if not lines:
        return None, "no curves found: draw them with ax.plot"
    return lines, None


def curve_judge(curves, x_unit_deg=True, what="curve"):
    """A figure judge: each (name, f(x)) must be one line of the figure.

    x in degrees when ``x_unit_deg`` (f takes radians).
    """
    def judge(fig):
        lines, hint = lines_of(fig)
        if hint:
            return False, hint
        data = [(np.asarray(ln.get_xdata(), dtype=float), np.asarray(ln.get_ydata(), dtype=float))
                for ln in lines]
        for name, f in curves():
            found = False
            for x, y in data:
                xr = np.radians(x) if x_unit_deg else x
                try:
                    ref = np.array([f(xi) for xi in xr])
                except Exception:  # a curve that cannot be drawn there
                    continue
                if close(y, ref, 1e-6, 1e-6):
                    found = True
                    break
            if not found:
                if x_unit_deg and any(np.nanmax(x) <= math.pi / 2 + 1e-9 for x, _ in data):
                    return False, "the x axis should be the angle in degrees, not radians"
                return False, f"the {what} for {name} is missing or wrong"
        return True, None
    return judge
