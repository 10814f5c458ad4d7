"""The optimum projection angle: the launch angle of the longest flight.

The paper's Step 4 (Eq. 7): dL/dtheta = 0.  The derivative is exact: for the
closed-form models it follows from z(t) being linear in the launch velocity;
for the quadratic law from the variational equations integrated with the
flight.  With dL/dp = x_p + u(T) T_p and T_p = -y_p / v(T), the optimum is
the root of dL/dp, so it is as accurate as the derivative (not the square
root of the range's precision, as a maximisation of L alone would be).  For
the quadratic law d2L/dp2 comes with each flight too (second-order
variational equations, or the hodograph quadrature for drag alone) and the
root is found by Newton's method from the first guess, three flights; a warm
start (``guess``, e.g. along a curve) needs one or two.  Otherwise, or when a
Newton step is not safe, the secant method kept inside a bracket.

With ``gamma > 0`` it is the extended projection model of Sec. 4 (Eqs. 17-18):
the launch velocity is V + w e^{i psi} with gamma = V/w, everything in units
of w, and the optimum is taken over the projection angle psi; it combines
with drag and lift as well.
"""
import enum
import math
from dataclasses import dataclass

from ..core.landing import Landing, Status
from ..core.limits import (
    GAMMA_MAX,
    MAX_FLIGHT_STEPS,
    MAX_SEARCH_STEPS,
    RTOL,
    SEARCH_RTOL,
    ZETA_MAX,
    ZETA_MIN,
)
from ..core.validate import check_real
from ..errors import (
    ConvergenceError,
    NoLandingError,
    ProjlibError,
    SearchBudgetError,
    ZetaAboveApexError,
)
from ..flight import fast_paths as _fast_paths
from ..flight.flights import _check_model, _land
from ..paper import runup as _runup

__all__ = ["Optimum", "Method", "optimum_angle", "initial_slope", "SCAN_POINTS",
           "GLOBAL_LIFT", "MAX_EVALUATIONS"]

HALF_PI = 0.5 * math.pi
#: Number of angles probed for the global maximum when lift can make the range
#: multimodal or discontinuous.
SCAN_POINTS = 24
#: Lift parameter from which the global search scans twice as many angles.
#: (A local search is always tried first and checked: no dips before landing,
#: no unreachable angle met, a true stationary point.  Measured on 570 cases
#: with lift up to 2 and zeta from -3 to 0.3, it agreed with the global search
#: wherever it was accepted.)
GLOBAL_LIFT = 0.7
#: Brent's method stops when the bracket of the root of dL/dp is this small
#: (rad): a thousand times below the 1e-9 rad the library promises.
_XTOL = 1e-12
#: A bound on the flights one search may compute (a safety net: searches
#: measured here take 5-10, or a few hundred with looping flights).
MAX_EVALUATIONS = 3000


@dataclass(frozen=True)
class Optimum:
    """The longest flight of a model.

    Attributes
    ----------
    theta, theta_deg : float
        Optimum launch angle seen from the ground (rad, degrees).
    range, flight_time : float
        Range and flight time at the optimum.
    psi, psi_deg : float
        Optimum projection angle relative to the moving platform (run-up
        model); equal to theta when gamma = 0.
    speed : float
        Launch speed at the optimum (1 unless gamma > 0, Eq. 18).
    slope : float
        dL/dpsi at the returned angle (0 up to rounding at a stationary point).
    gamma, zeta : float
        The run-up speed ratio and landing height used.
    method : Method
        How the optimum was found (a str enum: compares equal to its text).
    evaluations : int
        Number of flights computed.
    model : object
    """

    theta: float
    theta_deg: float
    range: float
    flight_time: float
    psi: float
    psi_deg: float
    speed: float
    slope: float
    gamma: float
    zeta: float
    method: "Method"
    evaluations: int
    model: object


class Method(str, enum.Enum):
    """How an optimum was found: a closed set, compared as data (a str enum, so
    ``opt.method == "stationary point"`` holds and it prints as its text)."""

    CLOSED_FORM = "closed form (Eq. 10)"
    STATIONARY = "stationary point"                    # root of dL/dpsi
    BOUNDARY_GROUND = "boundary theta = 0"             # strong lift
    BOUNDARY_VERTICAL = "boundary theta = 90 deg"
    BOUNDARY_VERTICAL_PSI = "boundary psi = 90 deg"    # run-up
    BOUNDARY_LOWEST = "boundary: lowest angle reaching zeta"
    EDGE_TOUCH = "edge: the flight just touches zeta"
    EDGE_JUMP = "edge of a jump: the landing moves to another dip"

    def __str__(self):
        return self.value

    def __repr__(self):
        return repr(self.value)

    def __format__(self, spec):
        return format(self.value, spec)

    @property
    def boundary(self):
        """True for an end of the angle interval."""
        return self in _BOUNDARIES

    @property
    def edge(self):
        """True where the range is not smooth (it ends or jumps there)."""
        return self in (Method.EDGE_TOUCH, Method.EDGE_JUMP)


_BOUNDARIES = frozenset((Method.BOUNDARY_GROUND, Method.BOUNDARY_VERTICAL,
                         Method.BOUNDARY_VERTICAL_PSI, Method.BOUNDARY_LOWEST))


class _Kind(enum.Enum):
    """Candidates of the global search that are not yet a Method."""

    BOUNDARY = "boundary"       # an end of the interval, classified later
    JUMP = "jump"               # a root of dL/dp that is a discontinuity
    SCAN = "scan point"         # a probe whose piece could not be certified


class _Problem:
    """Range and slope as functions of the launch parameter p (theta or psi)."""

    def __init__(self, model, zeta, gamma):
        self.model, self.zeta, self.gamma = model, zeta, gamma
        self.evaluations = 0
        self.steps = 0                 # integration steps of every flight so far
        self.loops = {}                # launch parameter -> dips, of flights that dip
        self.loop_limited = False      # some flight was given up (MAX_FLIGHT_STEPS)
        self.infeasible_seen = False   # some flight never came down to zeta
        self.last_apex = None          # apex of the last flight below zeta, if known
        self.top_apex = (-math.inf, 0.0)   # highest apex of a flight that did not land, at p
        self.some_landed = False
        self._cache = {}

    def velocity(self, p):
        e = complex(math.cos(p), math.sin(p))
        if self.gamma == 0.0:
            return e, 1j * e
        return self.gamma + e, 1j * e

    def landing(self, p):
        """Landing at p, or None when the flight never comes down to zeta."""
        if p in self._cache:
            return self._cache[p]
        self.evaluations += 1
        if self.evaluations > MAX_EVALUATIONS:
            raise ConvergenceError(
                f"the optimum-angle search gave up after {MAX_EVALUATIONS} flights")
        w0, dw0 = self.velocity(p)
        budget = MAX_SEARCH_STEPS - self.steps
        if budget <= 0:
            raise _budget_spent(self, p)
        res = _land(self.model, w0, self.zeta, dw0, rtol=SEARCH_RTOL,
                    max_steps=min(MAX_FLIGHT_STEPS, budget))
        self.steps += res.steps
        if res.dips:
            self.loops[p] = res.dips
        if res.status is Status.LOOP_LIMIT and res.steps > budget:
            raise _budget_spent(self, p)
        if res.status is Status.LOOP_LIMIT:
            self.loop_limited = True
        elif not res.lands:
            self.last_apex = getattr(res.error(), "apex_y", None)
        self.some_landed = self.some_landed or res.lands
        if not res.lands and res.apex_y > self.top_apex[0]:
            self.top_apex = (res.apex_y, p)
        if not res.lands:
            self.infeasible_seen = True
            res = None
        self._cache[p] = res
        return res

    def slope(self, p):
        """dL/dp, None where the flight never lands; at a grazing launch (T = 0,
        where the formula is 0/0) its limit."""
        res = self.landing(p)
        if res is None:
            return None
        s = res.slope
        if math.isnan(s) and p == 0.0:
            s = self.slope(1e-9)
        return s


def _budget_spent(prob, p_last):
    """The SearchBudgetError of a search that has done MAX_SEARCH_STEPS steps,
    the last at launch parameter p_last: which flights loop, what would help."""
    m, zeta = prob.model, prob.zeta
    where = f"; the last flight, at {math.degrees(p_last):.4g} deg, was not finished"
    if prob.loops:
        deg = [math.degrees(p) for p in sorted(prob.loops)]
        where += (f"; the flights launched between {deg[0]:.4g} and {deg[-1]:.4g} deg dip "
                  f"and climb again (up to {max(prob.loops.values())} times) before they come "
                  f"down to zeta = {zeta!r}")
    apex, p = prob.top_apex
    if not prob.some_landed and -math.inf < apex < zeta:
        where += (f"; no flight tried came up to zeta = {zeta!r}: the highest apex met is "
                  f"{apex!r} (launched at {math.degrees(p)!r} deg)")
    lower = "a landing height nearer the launch (zeta closer to 0)" if zeta < 0.0 else \
        "a lower landing height"
    return SearchBudgetError(
        f"the optimum-angle search gave up after {prob.evaluations} flights and "
        f"{prob.steps} integration steps (its limit, MAX_SEARCH_STEPS){where}. "
        f"Flights of {m!r} loop many times (strong lift, weak drag); more drag, less "
        f"lift or {lower} would help")


def _search_failed(p):
    return ConvergenceError(f"the optimum-angle search failed near {math.degrees(p):.6g} deg")


def _initial_guess(model, zeta, gamma):
    """A cheap starting angle: the vacuum optimum with first-order corrections."""
    if gamma > 0.0:
        # the exact vacuum run-up optimum (Eqs. 19-20), lowered as without run-up
        try:
            p = _runup.optimum(gamma, zeta).psi - _fast_paths.guess_shift(model)
        except ProjlibError:          # no vacuum optimum (a landing above its reach)
            c = math.sqrt(max(1.0 - 2.0 * zeta, 0.0) / (2.0 - 2.0 * zeta))
            p = math.acos(min(1.0, c)) + 0.4 * math.atan(gamma)
        return min(max(p, 0.05), HALF_PI - 0.05)
    p = math.asin(1.0 / math.sqrt(2.0 - 2.0 * zeta))
    p -= _fast_paths.guess_shift(model)
    return min(max(p, 0.02), HALF_PI - 0.02)


def _feasible_low(prob):
    """A launch parameter just above the lowest one whose flight reaches zeta.

    Only zeta > 0 has such a limit.  Found by bisection to 1e-6 rad: the
    optimum lies well inside, since dL/dp -> +inf where the apex just reaches
    zeta, and the bracketing below treats unreachable angles as 'go up'.
    """
    if prob.zeta <= 0.0 or prob.landing(0.0) is not None:
        return 0.0
    lo, hi = 0.0, HALF_PI            # lo infeasible, hi feasible
    while hi - lo > 1e-6:
        mid = 0.5 * (lo + hi)
        if prob.landing(mid) is None:
            lo = mid
        else:
            hi = mid
    return hi


def _solve_stationary(prob, a, b):
    """Root of dL/dp in [a, b] where the slope goes from + to -, or the error."""
    costly = not _fast_paths.closed_form(prob.model)
    p = _secant_root(prob.slope, a, b, _XTOL if costly else 1e-15, early=costly)
    if isinstance(p, tuple):          # a launch met on the way never lands
        return NoLandingError(
            f"the range is largest next to launches that never come down to zeta "
            f"(near {math.degrees(p[0]):.4g} deg): no finite optimum")
    return p


def _secant_root(f, a, b, xtol=1e-15, early=False):
    """Root of f in [a, b] (f(a) > 0 > f(b)) by the secant method, kept in the bracket.

    Each step uses the last two iterates (bisection if it would leave the
    bracket).  It stops once a step is below ``xtol``.  With ``early`` (for
    costly slopes) it returns a new iterate without evaluating it once the
    steps shrink superlinearly below 1e-7 rad: its error is then about the
    product of the last two, ~1e-11 rad or less.  Where f is None (undefined)
    it returns the tuple (x,); a ConvergenceError (returned) if it fails.
    """
    fa = f(a)
    if fa is None:
        return (a,)
    fb = f(b)
    if fb is None:
        return (b,)
    if math.isnan(fa) or math.isnan(fb):
        return ConvergenceError("the optimum-angle search met an undefined slope")
    if fa == 0.0:
        return a
    if fb == 0.0:
        return b
    x0, f0, x1, f1 = a, fa, b, fb
    for _ in range(200):
        p = x1 - f1 * (x1 - x0) / (f1 - f0) if f1 != f0 else 0.5 * (a + b)
        if not a < p < b:
            p = 0.5 * (a + b)
        step = abs(p - x1)
        if early and step <= 1e-7 * (1.0 + abs(p)) and step <= 0.01 * abs(x1 - x0):
            return p
        fp = f(p)
        if fp is None:
            return (p,)
        if math.isnan(fp):
            return ConvergenceError(
                f"the optimum-angle search met an undefined slope at {math.degrees(p):.6g} deg")
        if fp == 0.0 or step <= xtol * (1.0 + abs(p)) or b - a <= xtol:
            return p
        if (fp > 0.0) == (fa > 0.0):
            a, fa = p, fp
        else:
            b, fb = p, fp
        x0, f0, x1, f1 = x1, f1, p, fp
    return ConvergenceError("the optimum-angle search did not converge in 200 steps")


def _bracket_from_guess(prob, p0, lo, hi):
    """Expand from p0 to a bracket (a, b) with slope(a) > 0 > slope(b), or a
    boundary (a, a); an error (returned) if a launch on the way never lands.

    Angles whose flight cannot reach zeta (only below the feasible ones, for
    zeta > 0) count as 'go up': the range rises steeply next to them.
    """
    for _ in range(60):              # a start too low to reach zeta: go up
        if prob.landing(p0) is not None:
            break
        p0 = 0.5 * (p0 + hi)
    s0 = prob.slope(p0)
    if s0 is None:
        return _search_failed(p0)
    if s0 == 0.0:
        return p0, p0
    direction = 1.0 if s0 > 0.0 else -1.0
    # first step: a Newton step with L'' ~ -4 L (exact in vacuum), a little
    # long so that it usually brackets the root
    L0 = prob.landing(p0).x
    step = 0.02
    if L0 > 0.0:
        step = min(max(1.3 * abs(s0) / (4.0 * L0), 1e-6), 0.2)
    a = p0
    while True:
        b = min(max(a + direction * step, lo), hi)
        sb = prob.slope(b)
        if sb is None:
            if prob.model.lift > 0.0:
                return _search_failed(b)     # an edge of looping flights: the global search
            # without lift only too-low angles miss zeta, and the range rises
            # steeply towards them: a feasible angle between has slope > 0
            missed = b
            for _ in range(60):
                b = 0.5 * (a + b)
                if prob.landing(b) is not None:
                    break
            else:
                return _search_failed(missed)
            sb = prob.slope(b)
        if sb == 0.0:
            return b, b
        if (sb > 0.0) != (direction > 0.0):
            return (a, b) if direction > 0 else (b, a)
        if b in (lo, hi):
            return (b, b)                   # optimum at the boundary
        a, step = b, 2.0 * step


def _bisect_change(prob, a, b, same, tol=1e-13):
    """Shrink [a, b] around the point where ``same(landing)`` changes.

    ``same`` is True for landings like the one at a.  Returns the last angle
    like a and the first unlike it, tol * (1 + |a|) apart.
    """
    while b - a > tol * (1.0 + abs(a)):
        mid = 0.5 * (a + b)
        if same(prob.landing(mid)):
            a = mid
        else:
            b = mid
    return a, b


#: Edges and jumps are first located to this many radians, and only the ones
#: that could hold the maximum are refined to 1e-13.
_COARSE = 1e-6


def _global_candidates(prob, lo, hi):
    """Candidate optima over [lo, hi] for a range that may be discontinuous.

    With lift a flight can loop; the range is then smooth only piecewise: it
    jumps where a dip of the flight path touches zeta (the landing moves to
    another dip; ``Landing.dips`` changes) and ends where flights stop coming
    down to zeta at all.  A scan of SCAN_POINTS angles finds the pieces; each
    piece contributes its stationary maxima (roots of dL/dp) and its ends.
    Returns (angle, kind, refine) triples, kind a Method or a _Kind; ``refine``
    re-locates an edge precisely, or is None.  Or the error (returned) when a
    piece's maximum lies next to launches that never land.
    """
    n = SCAN_POINTS if prob.model.lift < GLOBAL_LIFT else 2 * SCAN_POINTS
    ps = [lo + (hi - lo) * k / (n - 1) for k in range(n)]
    lands = [prob.landing(p) for p in ps]
    cands = [(p, _Kind.BOUNDARY, None) for p, r in ((lo, lands[0]), (hi, lands[-1]))
             if r is not None]
    if lo == 0.0 and lands[0] is None and _boundary_value(prob, 0.0) is not None:
        cands.append((0.0, _Kind.BOUNDARY, None))

    def edge(pa, pb, same, keep_left, method):
        x, y = _bisect_change(prob, pa, pb, same, _COARSE)

        def refine():
            xx, yy = _bisect_change(prob, x, y, same)
            return xx if keep_left else yy
        return (x if keep_left else y), method, refine

    for (pa, ra), (pb, rb) in zip(zip(ps, lands), zip(ps[1:], lands[1:])):
        if ra is None and rb is None:
            continue
        if (ra is None) != (rb is None):
            # flights stop landing in between: the edge flight touches zeta
            first = ra is not None
            cands.append(edge(pa, pb, lambda r, f=first: (r is not None) == f, first,
                              Method.EDGE_TOUCH))
        elif ra.dips != rb.dips:
            same = lambda r, d=ra.dips: r is not None and r.dips == d  # noqa: E731
            cands.append(edge(pa, pb, same, True, Method.EDGE_JUMP))
            cands.append(edge(pa, pb, same, False, Method.EDGE_JUMP))
        elif prob.slope(pa) > 0.0 >= prob.slope(pb):
            found = _stationary_or_jump(prob, a=pa, b=pb)
            if isinstance(found, ConvergenceError):
                # e.g. a flight that lands by touching zeta (v = 0) inside: if
                # this piece holds the maximum the answer cannot be certified
                cands += [(pa, _Kind.SCAN, None), (pb, _Kind.SCAN, None)]
            elif isinstance(found, Exception):
                return found
            else:
                cands.append(found + (None,))
    return cands


def _best_candidate(prob, cands):
    """The candidate of longest range, refining close contenders first."""
    def value(p):
        res = _boundary_value(prob, p)
        return -math.inf if res is None else res.x
    scored = [(value(p), p, m, r) for p, m, r in cands]
    scored = [c for c in scored if c[0] > -math.inf]
    if not scored:
        return None
    top = max(c[0] for c in scored)
    margin = 1e-3 * (1.0 + abs(top))
    final = []
    for v, p, m, refine in scored:
        if refine is not None and v >= top - margin:
            p = refine()
            v = value(p)
        final.append((v, p, m))
    v, p, m = max(final, key=lambda c: c[0])
    return p, m


def _boundary_value(prob, p):
    """Landing at p; at p = 0 the limit p -> 0+ if the flight at 0 never lands
    (lift exactly balancing gravity keeps it level for ever)."""
    res = prob.landing(p)
    if res is None and p == 0.0 and prob.zeta <= 0.0:
        h = 1e-7
        r1, r2 = prob.landing(h), prob.landing(2.0 * h)
        if r1 is None or r2 is None:
            return None
        # Richardson extrapolation of the smooth limit, error O(h^2)
        res = Landing(Status.LANDED, 2.0 * r1.T - r2.T, 2.0 * r1.x - r2.x, r1.u, r1.v,
                      r1.apex_t, r1.apex_x, r1.apex_y, 2.0 * r1.dx - r2.dx,
                      2.0 * r1.dy - r2.dy, zeta=prob.zeta)
        prob._cache[p] = res
    return res


def optimum_angle(model, zeta=0.0, gamma=0.0, *, guess=None):
    """Optimum launch angle of ``model`` for landing height ``zeta``.

    Parameters
    ----------
    model : Vacuum, LinearAero, QuadraticAero, Wind or any projlib.models.Model
    zeta : float
        Landing height minus launch height, in [-1000, 0.5); it must be below
        the highest apex the model can reach.
    gamma : float
        Run-up speed ratio V/w >= 0 (Sec. 4).  With gamma > 0 every quantity
        (speeds, eps_d, alpha, ..., zeta) is in units of the relative speed w.
    guess : float, optional
        A first guess of the optimum psi (rad, in [0, pi/2]), e.g. the optimum
        of the previous point along a curve (a warm start): fewer flights.
        The answer does not depend on it beyond the search's tolerance.

    Returns
    -------
    Optimum
        theta (rad), theta_deg, range, flight_time, psi, psi_deg, method, ...

    Raises
    ------
    ParameterError
        Bad input, or zeta at or above the highest reachable apex.
    NoLandingError
        If the longest flights are those next to launches that never land.
    SearchBudgetError
        A ConvergenceError: the search spent MAX_SEARCH_STEPS = 8000 integration
        steps over all its flights (about 2 s here) on flights that loop many
        times (strong lift, weak drag) and gave up; the message names the
        launch angles that loop and what would help.

    Examples
    --------
    >>> import projlib as pl
    >>> round(optimum_angle(pl.Vacuum()).theta_deg, 12)
    45.0
    >>> round(optimum_angle(pl.LinearAero(alpha=0.0, beta=1.2)).theta, 12)
    0.0
    """
    _check_model(model)
    zeta = check_real("zeta", zeta, ZETA_MIN, ZETA_MAX, high_open=True)
    gamma = check_real("gamma", gamma, 0.0, GAMMA_MAX)
    if guess is not None:
        guess = check_real("guess", guess, 0.0, HALF_PI)
    prob = _Problem(model, zeta, gamma)
    if _fast_paths.no_forces(model) and gamma == 0.0:
        p = math.asin(1.0 / math.sqrt(2.0 - 2.0 * zeta))
        return _raise_or_return(_result(prob, p, Method.CLOSED_FORM))
    if _fast_paths.negligible_air(model, zeta, gamma):       # the vacuum's optimum, to rounding
        p = (math.asin(1.0 / math.sqrt(2.0 - 2.0 * zeta)) if gamma == 0.0
             else _runup.optimum(gamma, zeta).psi)
        return _raise_or_return(_result(prob, p, Method.STATIONARY))
    fast = _fast_paths.exact_optimum(model, zeta, gamma, lambda: _initial_guess(model, zeta, gamma)
                                     if guess is None else guess)
    if fast is not None:            # a closed form's own verified maximum
        p, prob._cache[p], prob.evaluations = fast
        return _result(prob, p, Method.STATIONARY)
    p0 = _initial_guess(model, zeta, gamma) if guess is None else guess
    found = _newton_search(prob, HALF_PI, p0, warm=guess is not None)
    if found is None:
        found = _local_search(prob, HALF_PI, p0)
    if isinstance(found, Exception) and model.lift > 0.0:
        found = _global_search(prob, HALF_PI)   # a looping flight met on the way
    return _raise_or_return(found)


def _raise_or_return(found):
    if isinstance(found, Exception):
        raise found
    return found


def _unreachable(prob):
    """ZetaAboveApexError (returned) if even a vertical launch peaks below zeta > 0."""
    if prob.zeta > 0.0 and prob.landing(HALF_PI) is None and not prob.loop_limited:
        where = "a vertical launch"
        top, top_p = prob.last_apex, HALF_PI
        if prob.model.lift > 0.0:
            # with lift a flatter launch can climb higher than a vertical one
            for k in range(_APEX_PROBES):
                p = HALF_PI * k / _APEX_PROBES
                if prob.landing(p) is not None:
                    return None
                if prob.last_apex is not None and (top is None or prob.last_apex > top):
                    top, top_p = prob.last_apex, p
            top, top_p = _refine_apex(prob, top, top_p)
            if top == math.inf:
                return None
            where = (f"at {math.degrees(top_p)!r} deg, the highest of {_APEX_PROBES + 1} "
                     "launch angles and a refinement")
        quoted = "" if top is None else f" {top!r}"
        return ZetaAboveApexError(
            f"zeta must be below the highest reachable apex{quoted} of this model ({where}), "
            f"got {prob.zeta!r}")
    return None


#: Launch angles probed for the highest apex of a lifting model.
_APEX_PROBES = 16


def _refine_apex(prob, top, top_p):
    """Golden-section refinement of the highest apex near the best probed angle
    (inf when a probe reaches zeta after all)."""
    if top is None:
        return top, top_p
    step = HALF_PI / _APEX_PROBES

    def apex(p):
        if prob.landing(p) is not None:
            return math.inf
        return -math.inf if prob.last_apex is None else prob.last_apex

    a, b = max(0.0, top_p - step), min(HALF_PI, top_p + step)
    g = (math.sqrt(5.0) - 1.0) / 2.0
    c, d = b - g * (b - a), a + g * (b - a)
    fc, fd = apex(c), apex(d)
    for _ in range(20):
        if math.inf in (fc, fd):
            return math.inf, top_p
        if fc > fd:
            b, d, fd = d, c, fc
            c = b - g * (b - a)
            fc = apex(c)
        else:
            a, c, fc = c, d, fd
            d = a + g * (b - a)
            fd = apex(d)
    for value, p in ((fc, c), (fd, d)):
        if value > top:
            top, top_p = value, p
    return top, top_p


#: Newton steps are followed while shorter than this (rad); a longer one means
#: a poor first guess, and the bracketing search takes over.
_NEWTON_MAX_STEP = 0.3
#: The reported flight (at RTOL) is computed at the first iterate whose
#: predicted error K h^2 (h the last Newton step, K from the steps) is below
#: this.  Its own last step is taken to second order in h with d3L/dp3 from the
#: last two flights' d2L/dp2, accepted up to _NEWTON_STEP3 (error ~ h^3 and
#: ~ h^2 times the error of d3L: ~1e-14 rad); without d3L (a warm start's
#: first flight) a plain Newton step is accepted up to _NEWTON_STEP2 (error
#: ~K h^2 ~ 1e-13 rad).
_NEWTON_FINAL = 1e-5
_NEWTON_STEP3 = 3e-5
_NEWTON_STEP2 = 3e-7
#: Tolerance of the flights before the final one (whose rtol is RTOL): their
#: steps only need to bring the iterate within _NEWTON_FINAL, and an error
#: ~1e-7 in dL/dp moves it by ~1e-7 rad; 2.4 times fewer DOP853 steps than
#: at SEARCH_RTOL.  (They are not cached for the bracketing search.)
_NEWTON_LOOSE_RTOL = 1e-7


def _newton_search(prob, hi, p, warm=False):
    """Newton's method on dL/dp with d2L/dp2 computed with each flight.

    For models with a second-order landing (the quadratic law: integrated
    with lift, the hodograph quadrature for drag alone): from a first guess
    within a few degrees, three flights; from a warm start one or two.  The
    last flight is at RTOL; its step gives the optimum, and the range and
    flight time follow by Taylor's formula (errors ~ h^3 <= 3e-14).  Returns an
    Optimum, or None to leave the problem to the bracketing search: a flight
    that is not a plain landing (a dip, no landing), a step that is too long,
    a minimum, or leaving (0, hi).  Only for lift below GLOBAL_LIFT, where a
    single-peaked range is measured.  ``warm`` (a caller's guess, e.g. along a
    curve): the first flight is already at RTOL.
    """
    if prob.model.lift >= GLOBAL_LIFT:
        return None
    k_conv = 1.0                     # e_next ~ k_conv e^2, updated from the steps
    last = math.inf
    prev = None                      # (p, d2L) of the previous flight
    predicted = 0.0 if warm else math.inf
    for _ in range(8):
        final = predicted <= _NEWTON_FINAL
        w0, dw0 = prob.velocity(p)
        prob.evaluations += 1
        fl = _fast_paths.landing_second_order(prob.model, w0, dw0, prob.gamma - w0, prob.zeta,
                                              RTOL if final else _NEWTON_LOOSE_RTOL)
        if fl is None or not fl.d2L < 0.0:
            return None
        h = -fl.dL / fl.d2L
        if abs(h) > _NEWTON_MAX_STEP:
            return None
        d3L = (fl.d2L - prev[1]) / (p - prev[0]) if prev is not None else None
        if final and d3L is not None and abs(h) <= _NEWTON_STEP3:
            h -= 0.5 * d3L / fl.d2L * h * h     # the root of the Taylor quadratic of dL/dp
            return _newton_result(prob, p, h, fl, d3L)
        if final and abs(h) <= _NEWTON_STEP2:
            return _newton_result(prob, p, h, fl, 0.0)
        if math.isfinite(last) and last > 0.0:
            k_conv = max(1.0, abs(h) / last ** 2)
        predicted, last, prev = k_conv * h * h, abs(h), (p, fl.d2L)
        p += h
        if not 0.0 < p < hi:
            return None
    return None


def _newton_result(prob, p, h, fl, d3L):
    """The Optimum at p + h from the flight ``fl`` at p (Taylor's formula)."""
    p += h
    w0, _ = prob.velocity(p)
    theta = p if prob.gamma == 0.0 else math.atan2(w0.imag, w0.real)
    return Optimum(theta=theta, theta_deg=math.degrees(theta),
                   range=fl.L + h * (fl.dL + h * (0.5 * fl.d2L + h * d3L / 6.0)),
                   flight_time=fl.T + h * (fl.dT + 0.5 * h * fl.d2T),
                   psi=p, psi_deg=math.degrees(p), speed=abs(w0),
                   slope=fl.dL + h * (fl.d2L + 0.5 * h * d3L), gamma=prob.gamma,
                   zeta=prob.zeta, method=Method.STATIONARY,
                   evaluations=prob.evaluations, model=prob.model)


def _local_search(prob, hi, guess):
    """Bracket the root of dL/dp from a first guess and solve it: an Optimum,
    or the error (returned) when the range may not be smooth there.

    Valid while the range is smooth and single-peaked, which holds without lift
    and, as measured, for weak lift unless the flight dips before landing.
    """
    lo = 0.0
    p0 = min(max(guess, lo + 1e-3 * (hi - lo)), hi)
    if prob.landing(p0) is None:
        unreachable = _unreachable(prob)
        if unreachable is not None:
            raise unreachable                 # bad input: no search can help
    bracket = _bracket_from_guess(prob, p0, lo, hi)
    if isinstance(bracket, Exception):
        return bracket
    a, b = bracket
    if a == b:   # a boundary, or the slope vanished exactly at a probe
        p, method = a, _classify_point(prob, a, lo, hi, Method.STATIONARY)
    else:
        found = _stationary_or_jump(prob, a, b)
        if isinstance(found, Exception):
            return found
        p, method = found
    res = _boundary_value(prob, p)
    lifted = prob.model.lift > 0.0
    if res is None or res.dips or method is _Kind.JUMP or lifted and (
            method.boundary or prob.infeasible_seen):
        return _search_failed(p)
    return _result(prob, p, method)


def _global_search(prob, hi):
    """Every smooth piece of the range, its stationary points, edges and ends:
    the best as an Optimum, or the error (returned)."""
    unreachable = _unreachable(prob)
    if unreachable is not None:
        return unreachable
    lo = _feasible_low(prob)
    cands = _global_candidates(prob, lo, hi)
    if isinstance(cands, Exception):
        return cands
    best = _best_candidate(prob, cands)
    if best is None and prob.loop_limited:
        return _result(prob, lo, Method.BOUNDARY_LOWEST)   # the loop-limit error
    if best is None:
        return NoLandingError(f"no launch angle comes back down to zeta = {prob.zeta!r}")
    p, method = best
    if method is _Kind.BOUNDARY:
        method = _classify_point(prob, p, lo, hi, _Kind.BOUNDARY)
    return _result(prob, p, method)


def _stationary_or_jump(prob, a, b):
    """Root of the slope in [a, b] and its kind (STATIONARY, or JUMP if the
    range is discontinuous there); the error (returned) if there is none."""
    p = _solve_stationary(prob, a, b)
    if isinstance(p, Exception):
        return p
    res = prob.landing(p)
    if not math.isnan(res.dL):
        scale = abs(res.x)
    else:
        scale = abs(res.dx) + abs(res.u * res.dy / res.v) if res.v else math.inf
    if abs(res.slope) <= 1e-6 * (1.0 + scale):
        return p, Method.STATIONARY
    return p, _Kind.JUMP


def _classify_point(prob, p, lo, hi, interior=_Kind.SCAN):
    if p == 0.0:
        return Method.BOUNDARY_GROUND
    if p == hi:
        return Method.BOUNDARY_VERTICAL_PSI if prob.gamma > 0 else Method.BOUNDARY_VERTICAL
    if p == lo:
        return Method.BOUNDARY_LOWEST
    return interior


def _result(prob, p, method):
    """The Optimum at p, or the error (returned) that forbids reporting it."""
    if prob.loop_limited:
        return ConvergenceError(
            "some launch angles give flights that loop longer than the library follows "
            f"({MAX_FLIGHT_STEPS} integration steps); the optimum cannot be certified "
            "(weak drag with strong lift)")
    if method in (_Kind.JUMP, _Kind.SCAN, _Kind.BOUNDARY):
        return ConvergenceError(
            f"the range is not smooth near {math.degrees(p):.6g} deg and no stationary "
            "point, edge or boundary explains its maximum there")
    w0, dw0 = prob.velocity(p)
    res = None
    if _fast_paths.tight_report(prob.model) and not method.edge:
        # the search ran at SEARCH_RTOL: the reported flight is computed at RTOL
        res = _land(prob.model, w0, prob.zeta, dw0)
        if res.lands:
            prob.evaluations += 1
        else:
            res = None        # e.g. level flight at p = 0: its limit below
    if res is None:
        res = _boundary_value(prob, p)
    if res is None:
        return NoLandingError(f"the optimum flight does not land at zeta = {prob.zeta!r}")
    theta = p if prob.gamma == 0.0 else math.atan2(w0.imag, w0.real)
    return Optimum(theta=theta, theta_deg=math.degrees(theta), range=float(res.x),
                   flight_time=float(res.T), psi=p, psi_deg=math.degrees(p),
                   speed=abs(w0), slope=float(res.slope) if res.v else math.nan,
                   gamma=prob.gamma, zeta=prob.zeta, method=method,
                   evaluations=prob.evaluations, model=prob.model)


def initial_slope(angle_of, h=1e-3, angle0=None):
    """d(angle)/d(eps) at eps = 0, by Richardson extrapolation.

    From angle_of(h) and angle_of(2h): s = 2 s(h) - s(2h) with s(e) the
    difference quotient, which removes the O(h) error (the paper's "initial
    slopes", Sec. 3.2-3.4).

    Parameters
    ----------
    angle_of : callable
        eps -> angle in radians, e.g. ``lambda e: optimum_angle(QuadraticAero(e)).theta``.
    h : float
        Step in eps, in (0, 0.1].
    angle0 : float, optional
        The angle at eps = 0 (default: ``angle_of(0.0)``).

    Returns
    -------
    float
        Slope in radians per unit of eps.

    Examples
    --------
    >>> import projlib as pl
    >>> s = initial_slope(lambda a: optimum_angle(pl.LinearAero(a)).theta)
    >>> round(s, 5)          # -sqrt(2)/6, Eq. 13
    -0.2357
    """
    h = check_real("h", h, 0.0, 0.1, low_open=True)
    base = angle_of(0.0) if angle0 is None else check_real("angle0", angle0)
    s1 = (angle_of(h) - base) / h
    s2 = (angle_of(2.0 * h) - base) / (2.0 * h)
    return float(2.0 * s1 - s2)
