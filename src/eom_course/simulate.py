"""Simulation with :func:`scipy.integrate.solve_ivp` (step 8).

:func:`simulate` runs one initial state and returns a :class:`Simulation`;
:func:`sweep` runs many initial states (and parameter sets) in one solver call
and returns a :class:`Sweep` shaped cases x states x times. Both use the state
names of the right-hand side, so ``result["theta"]`` works on either.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.integrate import solve_ivp

from ._checks import check_choice, check_finite_array, check_number, check_time_span
from ._types import Events

#: Solvers of solve_ivp that the helpers accept.
METHODS = ("rk45", "rk23", "dop853", "radau", "bdf", "lsoda")
#: Default tolerances: tight, because the default of solve_ivp (rtol=1e-3)
#: lets the pendulum's energy drift visibly over a few swings.
RTOL = 1e-10
ATOL = 1e-10
N_POINTS = 1001


@dataclass(frozen=True)
class Simulation:
    """One simulated time history.

    Attributes
    ----------
    t : sample times in s, shape ``(n_times,)``.
    y : states at those times, shape ``(n_states, n_times)``.
    names : state names, in the order of ``y``'s rows.
    status, message : what the solver reported (``status`` 0: reached the end;
        1: stopped by a terminal event).
    nfev : number of right-hand-side evaluations.
    t_events, y_events : event times (s) and states, one array per event function.
    """

    t: np.ndarray
    y: np.ndarray
    names: tuple[str, ...]
    status: int
    message: str
    nfev: int
    t_events: list = field(default_factory=list)
    y_events: list = field(default_factory=list)

    def __getitem__(self, name: str) -> np.ndarray:
        """The history of the state called ``name``, shape ``y.shape[:-2] + (n_times,)``."""
        try:
            index = self.names.index(name)
        except ValueError:
            raise KeyError(f"No state named {name!r}; the states are {self.names}.") from None
        return self.y[..., index, :]


@dataclass(frozen=True)
class Sweep(Simulation):
    """Many simulated cases on one time grid.

    ``y`` has shape ``(n_cases, n_states, n_times)``; ``sweep["theta"]`` has
    shape ``(n_cases, n_times)``. Events are not supported in a sweep.
    """

    @property
    def n_cases(self) -> int:
        return self.y.shape[0]

    def case(self, i: int) -> Simulation:
        """Case ``i`` as a :class:`Simulation`."""
        if isinstance(i, bool) or not isinstance(i, (int, np.integer)) or not -self.n_cases <= i < self.n_cases:
            raise IndexError(f"case must be a whole number from 0 to {self.n_cases - 1}, got {i!r}.")
        return Simulation(self.t, self.y[i], self.names, self.status, self.message, self.nfev)


def _names_of(rhs, n_states: int, names) -> tuple[str, ...]:
    if names is None:
        names = getattr(rhs, "names", None) or tuple(f"y{i}" for i in range(n_states))
    names = tuple(names)
    if len(names) != n_states:
        raise ValueError(f"names has {len(names)} entries but the state has {n_states}.")
    return names


def _check_common(rhs, t_span, method, n_points, t_eval):
    if not callable(rhs):
        raise TypeError(f"rhs must be a callable f(t, y), such as make_rhs(...) returns; got {type(rhs).__name__}.")
    t0, t1 = check_time_span(t_span)
    method = check_choice("solver method", method, METHODS)
    solver = {"rk45": "RK45", "rk23": "RK23", "dop853": "DOP853", "radau": "Radau", "bdf": "BDF", "lsoda": "LSODA"}[
        method
    ]
    if t_eval is None:
        if not isinstance(n_points, (int, np.integer)) or n_points < 2:
            raise ValueError(f"n_points must be a whole number of at least 2 samples, got {n_points!r}.")
        t_eval = np.linspace(t0, t1, n_points)
    else:
        t_eval = check_finite_array("t_eval", t_eval, ndim=1)
        if t_eval.size and (t_eval.min() < t0 or t_eval.max() > t1 or np.any(np.diff(t_eval) <= 0)):
            raise ValueError("t_eval must be increasing and lie within t_span.")
    return (t0, t1), solver, t_eval


def _check_tolerances(rtol, atol):
    for name, value in (("rtol", rtol), ("atol", atol)):
        check_number(name, value, positive=True)


def _checked_rhs(rhs, t0: float, y0: np.ndarray):
    """Call ``rhs`` once at the start, then wrap it so that an error inside names the time."""
    try:
        f0 = np.asarray(rhs(t0, y0), dtype=float)
    except Exception as exc:
        raise RuntimeError(
            f"The right-hand side failed at the initial state (t = {t0:.6g} s): {type(exc).__name__}: {exc}"
        ) from exc
    if f0.shape != y0.shape:
        raise ValueError(
            f"rhs(t, y) must return dy/dt of the state's shape {y0.shape}, got shape {f0.shape}; "
            "check the initial state's length and the EOM."
        )
    if not np.all(np.isfinite(f0)):
        raise ValueError(
            "rhs(t, y) returns non-finite values (NaN or inf) at the initial state; "
            "check the parameter values and the initial state."
        )

    def wrapped(t, y):
        try:
            return rhs(t, y)
        except Exception as exc:
            raise RuntimeError(f"The right-hand side failed at t = {t:.6g} s: {type(exc).__name__}: {exc}") from exc

    return wrapped


def _failed(sol, t0: float) -> RuntimeError:
    where = sol.t[-1] if sol.t.size else t0
    return RuntimeError(
        f"solve_ivp failed at t = {where:.6g} s: {sol.message} "
        "(the right-hand side may return NaN or inf there, or the motion may blow up; "
        "check the parameters, or try a stiff method such as 'Radau')."
    )


def _rms_per_case(K, h, scale, solver, n_states, n_cases):
    """RK45/RK23's error norm (RMS of ``error / scale``), one value per case."""
    err = (np.dot(K.T, solver.E) * h / scale).reshape(n_states, n_cases)
    return np.sqrt(np.mean(err * err, axis=0))


def _dop853_per_case(K, h, scale, solver, n_states, n_cases):
    """DOP853's error norm (its blend of 5th- and 3rd-order estimates), one value per case."""
    err5 = (np.dot(K.T, solver.E5) / scale).reshape(n_states, n_cases)
    err3 = (np.dot(K.T, solver.E3) / scale).reshape(n_states, n_cases)
    err5_2 = np.sum(err5 * err5, axis=0)
    denom = err5_2 + 0.01 * np.sum(err3 * err3, axis=0)
    out = np.zeros(n_cases)
    nonzero = denom > 0
    out[nonzero] = abs(h) * err5_2[nonzero] / np.sqrt(denom[nonzero] * n_states)
    return out


#: The explicit solvers whose error norm the sweep evaluates case by case.
_PER_CASE_NORMS = {"RK45": _rms_per_case, "RK23": _rms_per_case, "DOP853": _dop853_per_case}


def _per_case_solver(name: str, n_states: int, n_cases: int) -> type:
    """A subclass of scipy's ``name`` solver whose step error is that of the worst case.

    ``solve_ivp`` accepts a step when ``_estimate_error_norm`` is below 1 and
    sizes the next step from it. Returning the largest of the per-case norms
    (each computed as the solver computes it for a lone case) makes every case
    pass the test it would pass alone. The stacked state is ordered state-major:
    component ``s * n_cases + c`` is state ``s`` of case ``c``.
    """
    import scipy.integrate as integrate

    base = getattr(integrate, name)
    per_case = _PER_CASE_NORMS[name]

    class PerCase(base):
        norm_calls = 0

        def _estimate_error_norm(self, K, h, scale):
            type(self).norm_calls += 1
            return float(np.max(per_case(K, h, scale, self, n_states, n_cases)))

    PerCase.__name__ = PerCase.__qualname__ = f"{name}PerCase"
    return PerCase


def simulate(
    rhs: Callable[[float, np.ndarray], np.ndarray],
    t_span: tuple[float, float],
    y0: Sequence[float],
    *,
    method: str = "DOP853",
    rtol: float = RTOL,
    atol: float = ATOL,
    n_points: int = N_POINTS,
    t_eval: Sequence[float] | None = None,
    events: Events = None,
    names: Sequence[str] | None = None,
    max_step: float = np.inf,
) -> Simulation:
    """Integrate ``y' = rhs(t, y)`` from ``y0`` over ``t_span`` (s) with ``solve_ivp``.

    Parameters
    ----------
    rhs : ``f(t, y)``, e.g. from :func:`eom_course.numeric.make_rhs`.
    t_span : ``(t0, t1)`` in s, with ``t1 > t0``.
    y0 : initial state, shape ``(n_states,)``, in the order of ``rhs.names``.
    method, rtol, atol : passed to ``solve_ivp``. The defaults (DOP853,
        ``rtol = atol = 1e-10``) hold the course pendulum's total energy over a
        10 s run to within 1e-8 of its initial kinetic energy. The drift grows
        with the angle turned (``rtol`` is relative to ``|theta|``), so long runs
        of fast rotation need a tighter ``rtol``.
    n_points : number of equally spaced output samples, if ``t_eval`` is not given.
    events : event functions ``g(t, y)``, passed to ``solve_ivp``.
    names : state names, default ``rhs.names``.

    Raises ``RuntimeError`` with the solver's message if the integration fails.
    """
    t_span, solver, t_eval = _check_common(rhs, t_span, method, n_points, t_eval)
    _check_tolerances(rtol, atol)
    y0 = check_finite_array("y0", y0, ndim=1)
    n_expected = getattr(rhs, "n_states", y0.size)
    if y0.size != n_expected:
        raise ValueError(
            f"y0 has {y0.size} entries but the model has {n_expected} states {getattr(rhs, 'names', '')}; "
            "give one initial value per state, coordinates first."
        )
    if getattr(rhs, "n_cases", None):
        raise ValueError("rhs was built with arrays of parameter cases; integrate it with sweep(), not simulate().")
    if max_step != np.inf:
        check_number("max_step", max_step, positive=True)
    if events is not None:
        for event in events if isinstance(events, (list, tuple)) else [events]:
            if not callable(event):
                raise TypeError(f"Each event must be a callable g(t, y) in the sense of solve_ivp, got {event!r}.")
    names = _names_of(rhs, y0.size, names)
    f = _checked_rhs(rhs, t_span[0], y0)
    sol = solve_ivp(f, t_span, y0, method=solver, t_eval=t_eval, rtol=rtol, atol=atol, events=events, max_step=max_step)
    if sol.status < 0 or not np.all(np.isfinite(sol.y)):
        raise _failed(sol, t_span[0])
    return Simulation(
        t=sol.t,
        y=sol.y,
        names=names,
        status=sol.status,
        message=sol.message,
        nfev=sol.nfev,
        t_events=list(sol.t_events) if sol.t_events is not None else [],
        y_events=list(sol.y_events) if sol.y_events is not None else [],
    )


def sweep(
    rhs: Callable[[float, np.ndarray], np.ndarray],
    t_span: tuple[float, float],
    y0s: np.ndarray,
    *,
    method: str = "DOP853",
    rtol: float = RTOL,
    atol: float = ATOL,
    n_points: int = N_POINTS,
    t_eval: Sequence[float] | None = None,
    names: Sequence[str] | None = None,
) -> Sweep:
    """Integrate many cases at once by stacking them into one state vector.

    ``rhs`` must be vectorised, accepting ``y`` of shape ``(n_states, k)``
    (every :func:`~eom_course.numeric.make_rhs` function is). The ``k`` cases
    advance together on one adaptive step sequence, so the Python and solver
    overhead is paid once instead of ``k`` times.

    Accuracy per case: ``solve_ivp`` judges a step by one norm of the error
    estimate over all ``n_states * k`` components, so a hard case among many
    easy ones could take steps too long for it. (DOP853 is worse than a plain
    average: its error estimate divides by a norm over all components, so easy
    cases *lower* the hard case's estimate.) For the explicit Runge-Kutta
    methods (DOP853, RK45, RK23) the sweep therefore computes the solver's
    own error norm case by case and accepts a step only when every case passes,
    sizing the next step for the hardest case: each case meets ``rtol`` and
    ``atol`` on every step exactly as if it had been integrated alone. For the
    implicit methods, whose error norm is a plain RMS over components, the
    tolerances are divided by ``sqrt(n_states * k)`` instead, which holds every
    component to the tolerance.

    Sweeps of more than 8192 stacked components (states x cases) are integrated in
    blocks of about equal size, which keeps the arrays small enough to be fast;
    ``nfev`` is then the total over the blocks.

    Parameters
    ----------
    y0s : initial states, shape ``(n_cases, n_states)``.
    Other parameters as for :func:`simulate`; events are not supported.

    Returns a :class:`Sweep` with ``y`` of shape ``(n_cases, n_states, n_times)``.
    """
    t_span, solver, t_eval = _check_common(rhs, t_span, method, n_points, t_eval)
    _check_tolerances(rtol, atol)
    y0s = check_finite_array("y0s", y0s, ndim=2)
    n_cases, n_states = y0s.shape
    n_expected = getattr(rhs, "n_states", n_states)
    if n_states != n_expected:
        raise ValueError(
            f"y0s must have shape (n_cases, {n_expected}), one row per case and one column per state "
            f"{getattr(rhs, 'names', '')}; got {y0s.shape}."
        )
    if n_cases == 0:
        raise ValueError("y0s holds no cases; give at least one row.")
    k = getattr(rhs, "n_cases", None)
    if k is not None and k != n_cases:
        raise ValueError(f"rhs has parameter arrays of {k} cases but y0s has {n_cases} rows; they must match.")
    names = _names_of(rhs, n_states, names)
    f = _checked_rhs(rhs, t_span[0], np.ascontiguousarray(y0s.T))

    # Very large sweeps go in blocks of cases: one block's arrays stay in the CPU cache and below
    # the size at which numpy's BLAS starts threads, and each block steps only as finely as its
    # own hardest case needs. (Parameter arrays tie the rhs to all cases at once: no blocks then.)
    n_blocks = 1 if k is not None else -(-n_cases * n_states // _MAX_COMPONENTS)
    blocks = [_sweep_block(f, t_span, block, solver, t_eval, rtol, atol) for block in np.array_split(y0s, n_blocks)]
    sol = blocks[0]
    y = blocks[0].y if n_blocks == 1 else np.concatenate([b.y for b in blocks])
    nfev = sum(b.nfev for b in blocks)
    return Sweep(t=sol.t, y=y, names=names, status=sol.status, message=sol.message, nfev=nfev)


#: Largest number of stacked components (states x cases) integrated in one solve_ivp call.
_MAX_COMPONENTS = 8192


def _sweep_block(f, t_span, y0s, solver, t_eval, rtol, atol):
    """Integrate the cases ``y0s`` (``n_cases x n_states``) stacked; ``.y`` is cases x states x times."""
    n_cases, n_states = y0s.shape

    def stacked(t, flat):
        return f(t, flat.reshape(n_states, n_cases)).reshape(-1)

    y0 = y0s.T.reshape(-1)
    if solver in _PER_CASE_NORMS:
        per_case = _per_case_solver(solver, n_states, n_cases)
        sol = solve_ivp(stacked, t_span, y0, method=per_case, t_eval=t_eval, rtol=rtol, atol=atol)
        if per_case.norm_calls == 0:
            raise RuntimeError(
                f"The installed scipy's {solver} no longer calls _estimate_error_norm, so the sweep "
                "cannot hold each case to the tolerance; use method='radau' or simulate() per case."
            )
    else:
        scale = np.sqrt(n_cases * n_states)
        sol = solve_ivp(stacked, t_span, y0, method=solver, t_eval=t_eval, rtol=rtol / scale, atol=atol / scale)
    if sol.status < 0 or not np.all(np.isfinite(sol.y)):
        raise _failed(sol, t_span[0])
    sol.y = sol.y.reshape(n_states, n_cases, -1).transpose(1, 0, 2)
    return sol
