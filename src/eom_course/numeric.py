"""Numeric functions from symbolic expressions, built with ``lambdify(cse=True)``.

:func:`make_rhs` turns a :class:`~eom_course.eom.FirstOrderEOM` and a mapping of
parameter values into the right-hand side ``f(t, y)`` that
:func:`scipy.integrate.solve_ivp` wants. The function is vectorised: ``y`` may
be one state of shape ``(n,)`` or many cases side by side, shape ``(n, k)``,
and parameter values may be numbers or arrays of ``k`` cases.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

import numpy as np
import sympy as sm
import sympy.physics.mechanics as me

from ._checks import check_dynamic_symbols, check_parameter_values
from ._types import Expressions
from .eom import FirstOrderEOM


def _plain_symbols(states: Sequence[sm.Expr]) -> list[sm.Symbol]:
    # lambdify cannot take functions of time as arguments: stand a plain symbol in for each.
    return [sm.Symbol(f"_x{i}_{name}") for i, name in enumerate(state_names(states))]


def state_names(states: Sequence[sm.Expr]) -> tuple[str, ...]:
    """Names of dynamic symbols as strings, ``theta(t) -> "theta"``."""
    return tuple(str(s.func) if isinstance(s, sm.core.function.AppliedUndef) else str(s) for s in states)


def _to_plain(expr, states, plain):
    expr = me.msubs(sm.sympify(expr), dict(zip(states, plain)))
    left = me.find_dynamicsymbols(expr) if isinstance(expr, (sm.Basic, sm.MatrixBase)) else set()
    if left:
        raise ValueError(
            "The expression still depends on time through "
            + ", ".join(sorted(map(str, left)))
            + ", which is not among the states. Derivatives of states must be replaced by the "
            "speeds (the EOM must be in first-order form), and every dynamic symbol must be a state."
        )
    return expr


def _parameter_symbols(exprs, plain) -> list[sm.Symbol]:
    free: set = set()
    for e in exprs:
        free |= sm.sympify(e).free_symbols
    return sorted(free - set(plain) - {me.dynamicsymbols._t}, key=str)


class NumericRHS:
    """``f(t, y)`` for ``solve_ivp``, built from a first-order EOM.

    Call it with ``t`` in s and ``y`` of shape ``(n_states,)`` or
    ``(n_states, k)``; it returns ``dy/dt`` of the same shape.

    Attributes
    ----------
    names : state names, e.g. ``("theta", "omega")``.
    parameters : ``{symbol: value}`` used, each value a float or a ``(k,)`` array.
    n_cases : ``k`` when some parameter is an array of cases, else ``None``.
    """

    def __init__(self, eom: FirstOrderEOM, params: Mapping, *, cse: bool = True) -> None:
        if not isinstance(eom, FirstOrderEOM):
            raise TypeError(f"eom must be a FirstOrderEOM from derive_eom, got {type(eom).__name__}.")
        n = eom.n_states
        if eom.mass_matrix.shape != (n, n) or eom.forcing.shape != (n, 1):
            raise ValueError(
                f"The EOM has {n} states but a {eom.mass_matrix.shape} mass matrix and "
                f"{eom.forcing.shape} forcing; expected ({n}, {n}) and ({n}, 1)."
            )
        self.names = state_names(eom.states)
        self.n_states = n
        plain = _plain_symbols(eom.states)
        mass = _to_plain(eom.mass_matrix, eom.states, plain)
        forcing = _to_plain(eom.forcing, eom.states, plain)
        symbols = _parameter_symbols([mass, forcing], plain)
        self.parameters = check_parameter_values(symbols, params)
        lengths = {np.size(v) for v in self.parameters.values() if np.ndim(v) == 1}
        if len(lengths) > 1:
            raise ValueError(f"Parameter arrays must all have the same number of cases, got lengths {sorted(lengths)}.")
        self.n_cases = lengths.pop() if lengths else None
        self._values = [self.parameters[s] for s in symbols]
        args = (plain, symbols)
        # A diagonal mass matrix (the pendulum's) needs no linear solve: divide row by row.
        self._diagonal = mass.is_diagonal()
        if self._diagonal:
            exprs = [forcing[i] / mass[i, i] for i in range(n)]
            self._f = sm.lambdify(args, exprs, modules="numpy", cse=cse)
        else:
            self._f = sm.lambdify(args, list(forcing), modules="numpy", cse=cse)
            self._m = sm.lambdify(args, list(mass), modules="numpy", cse=cse)

    def __call__(self, t: float, y: np.ndarray) -> np.ndarray:
        y = np.asarray(y, dtype=float)
        if y.shape[:1] != (self.n_states,):
            raise ValueError(
                f"y must have shape ({self.n_states},) or ({self.n_states}, k) for states {self.names}, got {y.shape}."
            )
        # The shape of the cases: y's trailing axes, widened by any parameter arrays.
        cases = y.shape[1:] if self.n_cases is None else np.broadcast_shapes(y.shape[1:], (self.n_cases,))
        n = self.n_states
        rows = self._f(list(y), self._values)
        # Fill preallocated arrays row by row: constant rows (such as 0) broadcast
        # on assignment, which is cheaper than broadcast_arrays + stack per call.
        if self._diagonal:
            out = np.empty((n, *cases))
            for i, row in enumerate(rows):
                out[i] = row
            return out
        # Batched solve with the case axes first: (..., n, n) @ x = (..., n).
        mass = np.empty((*cases, n, n))
        for i, entry in enumerate(self._m(list(y), self._values)):
            mass[..., i // n, i % n] = entry
        forcing = np.empty((*cases, n, 1))
        for i, row in enumerate(rows):
            forcing[..., i, 0] = row
        return np.moveaxis(np.linalg.solve(mass, forcing)[..., 0], -1, 0)


def make_rhs(eom: FirstOrderEOM, params: Mapping, *, cse: bool = True) -> NumericRHS:
    """Build the numeric right-hand side ``f(t, y)`` of ``eom`` for ``solve_ivp``.

    Parameters
    ----------
    eom : the first-order EOM from :func:`eom_course.eom.derive_eom`.
    params : ``{symbol: value}`` for every constant in the EOM, SI units. A
        value may be an array of ``k`` cases, to integrate many parameter sets
        at once with :func:`eom_course.simulate.sweep`.
    cse : share common subexpressions (faster to build and to evaluate).

    Raises ``ValueError`` naming any symbol that has no value.
    """
    return NumericRHS(eom, params, cse=cse)


def make_function(
    exprs: Expressions, states: Sequence[sm.Expr], params: Mapping, *, cse: bool = True
) -> Callable[[np.ndarray], np.ndarray]:
    """A numeric function of the states for one expression or a list of them.

    Use it for derived quantities along a simulation: energy, positions, loads.
    The returned function takes ``y`` of shape ``(n_states, ...)`` (for instance
    ``Simulation.y``, states by times) and returns an array of shape ``(...)``
    for a single expression, or ``(len(exprs), ...)`` for a list.
    """
    single = not isinstance(exprs, (list, tuple, sm.MatrixBase))
    items = [exprs] if single else list(exprs)
    if not items:
        raise ValueError("exprs is empty; give one expression or a list of them.")
    for i, item in enumerate(items):
        try:
            items[i] = sm.sympify(item, strict=True)
        except sm.SympifyError:
            raise TypeError(
                f"exprs must be sympy expressions or numbers, got {type(item).__name__} "
                "(for a vector, take a component, e.g. v.dot(N.x))."
            ) from None
        if isinstance(items[i], sm.MatrixBase) or not isinstance(items[i], sm.Expr):
            raise TypeError(f"Each expression must be a scalar sympy expression, got {type(items[i]).__name__}.")
    states = check_dynamic_symbols("states", states)
    plain = _plain_symbols(states)
    items = [_to_plain(e, states, plain) for e in items]
    symbols = _parameter_symbols(items, plain)
    values = check_parameter_values(symbols, params)
    ordered = [values[s] for s in symbols]
    f = sm.lambdify((plain, symbols), items, modules="numpy", cse=cse)
    n = len(states)

    def evaluate(y: np.ndarray) -> np.ndarray:
        y = np.asarray(y, dtype=float)
        if y.shape[:1] != (n,):
            raise ValueError(f"y must have {n} rows, one per state {state_names(states)}; got shape {y.shape}.")
        out = np.stack(np.broadcast_arrays(*f(list(y), ordered), np.empty(y.shape[1:]))[:-1])
        return out[0] if single else out

    return evaluate
