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

from ._checks import check_choice, check_finite_array, check_time_span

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
        if not np.isfinite(value) or value <= 0:
            raise ValueError(f"{name} must be a positive number, got {value}.")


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
    events=None,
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
        ``rtol = atol = 1e-10``) hold the pendulum's total energy over a 10 s
        run to within 1e-8 of its initial kinetic energy.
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
    sol = solve_ivp(
        rhs, t_span, y0, method=solver, t_eval=t_eval, rtol=rtol, atol=atol, events=events, max_step=max_step
    )
    if sol.status < 0:
        raise RuntimeError(f"solve_ivp failed at t = {sol.t[-1] if sol.t.size else t_span[0]:.6g} s: {sol.message}")
    return Simulation(
        t=sol.t,
        y=sol.y,
        names=_names_of(rhs, y0.size, names),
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

    Accuracy per case: ``solve_ivp`` accepts a step when the RMS over all
    ``N = n_states * k`` components of ``error / (atol + rtol |y|)`` is below
    1, which would let a single component's error be up to ``sqrt(N)`` times
    the tolerance. The tolerances are therefore divided by ``sqrt(N)``: then
    *every* component of every case meets ``rtol`` and ``atol`` on every step,
    as if it had been integrated alone.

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
    scale = np.sqrt(n_cases * n_states)

    def stacked(t, flat):
        return rhs(t, flat.reshape(n_states, n_cases)).reshape(-1)

    sol = solve_ivp(
        stacked, t_span, y0s.T.reshape(-1), method=solver, t_eval=t_eval, rtol=rtol / scale, atol=atol / scale
    )
    if sol.status < 0:
        raise RuntimeError(f"solve_ivp failed at t = {sol.t[-1] if sol.t.size else t_span[0]:.6g} s: {sol.message}")
    y = sol.y.reshape(n_states, n_cases, -1).transpose(1, 0, 2)
    return Sweep(
        t=sol.t,
        y=y,
        names=_names_of(rhs, n_states, names),
        status=sol.status,
        message=sol.message,
        nfev=sol.nfev,
    )
