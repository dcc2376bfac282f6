"""Exact motion of the (compound) pendulum, for checking simulations.

A rigid body swinging about a fixed horizontal axis obeys

    theta'' = -omega_n**2 * sin(theta),    omega_n**2 = m g d / J,

with ``d`` the pivot-to-centre-of-mass distance and ``J`` the moment of
inertia about the pivot. Started at the bottom, ``theta(0) = 0``, with rate
``theta'(0) = omega0``, energy conservation gives

    theta'**2 = omega0**2 - omega_c**2 * sin(theta / 2)**2,    omega_c = 2 omega_n,

so everything depends on the ratio ``k = omega0 / omega_c``:

- ``|k| < 1``, oscillation: ``sin(theta/2) = k sn(omega_n t | k**2)``, period
  ``4 K(k**2) / omega_n``, amplitude ``2 asin(|k|)``.
- ``|k| > 1``, rotation: ``theta = 2 am(k omega_n t | 1/k**2)``, time per
  revolution ``2 K(1/k**2) / (|k| omega_n)``.
- ``|k| = 1``, the separatrix: ``theta = 2 asin(tanh(omega_n t))`` creeps up
  to the upright position forever; the period is infinite.

``K(m)`` is the complete elliptic integral of the first kind and ``sn``,
``cn``, ``dn``, ``am`` are Jacobi's elliptic functions, all in *scipy's
convention*: their second argument is the parameter ``m = k**2``, not the
modulus ``k`` (:func:`scipy.special.ellipk`, :func:`scipy.special.ellipj`).

Shapes: the functions of time return an array of shape
``np.shape(omega0) + np.shape(t)``, cases by times like a
:class:`~eom_course.simulate.Sweep`'s ``sweep["theta"]``. ``omega_n`` may be
a number or an array broadcastable to ``np.shape(omega0)`` (one per case).
"""

from __future__ import annotations

import numpy as np
import sympy as sm
from scipy.special import ellipj, ellipk

from ._checks import check_finite_array, check_positive
from ._types import ArrayLike, Quantity
from .frames import HALF

__all__ = [
    "amplitude",
    "angle",
    "critical_rate",
    "motion",
    "natural_frequency",
    "period",
    "period_from_amplitude",
    "rate",
]


def _is_symbolic(*values) -> bool:
    return any(isinstance(v, sm.Basic) and not v.is_number for v in values)


def natural_frequency(m: Quantity, g: Quantity, L: Quantity, J: Quantity, *, com_fraction: Quantity = HALF) -> Quantity:
    """Small-amplitude angular frequency ``omega_n = sqrt(m g d / J)`` in rad/s.

    Parameters
    ----------
    m : mass in kg.
    g : gravitational acceleration in m/s^2.
    L : length of the link in m; the centre of mass sits ``d = com_fraction * L``
        from the pivot (half-way along a uniform beam).
    J : moment of inertia about the pivot in kg m^2.
    com_fraction : position of the centre of mass along the link, 0 to 1.

    Numbers (or numpy arrays of cases) give a float (or an array); if any
    argument is a sympy symbol or expression the result is a sympy expression.
    """
    if _is_symbolic(m, g, L, J, com_fraction):
        for name, value in (("m", m), ("g", g), ("L", L), ("J", J), ("com_fraction", com_fraction)):
            check_positive(name, sm.sympify(value))
        return sm.sqrt(sm.sympify(m) * g * com_fraction * L / J)
    values = {}
    for name, value in (("m", m), ("g", g), ("L", L), ("J", J), ("com_fraction", com_fraction)):
        array = check_finite_array(name, value)
        if np.any(array <= 0):
            raise ValueError(f"{name} must be positive, got {value}. Give it in SI units (kg, m/s^2, m, kg m^2).")
        values[name] = array
    if np.any(values["com_fraction"] > 1):
        raise ValueError(f"com_fraction must lie between 0 (pivot) and 1 (tip), got {com_fraction}.")
    result = np.sqrt(values["m"] * values["g"] * values["com_fraction"] * values["L"] / values["J"])
    return float(result) if result.ndim == 0 else result


def critical_rate(m: Quantity, g: Quantity, L: Quantity, J: Quantity, *, com_fraction: Quantity = HALF) -> Quantity:
    """Initial rate at the bottom (rad/s) that just reaches the upright position.

    Energy: the kinetic energy ``J omega_c**2 / 2`` must lift the centre of mass
    by ``2 d``, so ``omega_c = sqrt(4 m g d / J) = 2 omega_n``; for a uniform beam
    (``d = L / 2``) that is ``sqrt(2 m g L / J)``. Below it the link swings
    back, above it it goes over the top. Arguments as for
    :func:`natural_frequency`.
    """
    return 2 * natural_frequency(m, g, L, J, com_fraction=com_fraction)


def _cases(omega0, omega_n) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(omega0, omega_n, k)`` as float arrays of the cases' shape."""
    omega0 = check_finite_array("omega0", omega0)
    omega_n = check_finite_array("omega_n", omega_n)
    if np.any(omega_n <= 0):
        raise ValueError(f"omega_n must be positive (rad/s), got {omega_n}; see natural_frequency().")
    try:
        omega_n = np.broadcast_to(omega_n, omega0.shape)
    except ValueError:
        raise ValueError(
            f"omega_n must be a number or have the shape of omega0 {omega0.shape}, got shape {omega_n.shape}."
        ) from None
    return omega0, omega_n, omega0 / (2 * omega_n)


def period(omega0: ArrayLike, omega_n: ArrayLike) -> float | np.ndarray:
    """Exact period in s of the motion started at the bottom with rate ``omega0`` (rad/s).

    Oscillation (``|omega0| < 2 omega_n``): the time of one full swing,
    ``4 K(k**2) / omega_n`` with ``k = omega0 / (2 omega_n)``; it tends to
    ``2 pi / omega_n`` for small ``omega0``. Rotation (``|omega0| > 2 omega_n``):
    the time per revolution, ``2 K(1/k**2) / (|k| omega_n)``. On the separatrix
    ``|omega0| == 2 omega_n`` the period is infinite and ``inf`` is returned.

    Shape ``np.shape(omega0)``; a float for a scalar ``omega0``.
    """
    omega0, omega_n, k = _cases(omega0, omega_n)
    k = np.abs(k)
    with np.errstate(divide="ignore", invalid="ignore"):
        swing = 4 * ellipk(np.minimum(k, 1) ** 2) / omega_n
        turn = 2 * ellipk(np.minimum(1 / np.maximum(k, 1) ** 2, 1)) / (np.maximum(k, 1) * omega_n)
    result = np.where(k < 1, swing, np.where(k > 1, turn, np.inf))
    return float(result) if result.ndim == 0 else result


def amplitude(omega0: ArrayLike, omega_n: ArrayLike) -> float | np.ndarray:
    """Largest angle reached in rad, ``2 asin(|k|)``; ``pi`` on the separatrix, ``inf`` for rotation.

    Shape ``np.shape(omega0)``; a float for a scalar ``omega0``.
    """
    omega0, omega_n, k = _cases(omega0, omega_n)
    k = np.abs(k)
    result = np.where(k <= 1, 2 * np.arcsin(np.minimum(k, 1)), np.inf)
    return float(result) if result.ndim == 0 else result


def period_from_amplitude(theta_max: ArrayLike, omega_n: ArrayLike) -> float | np.ndarray:
    """Exact period in s of an oscillation of amplitude ``theta_max`` (rad, ``0 <= theta_max < pi``).

    ``4 K(sin(theta_max / 2)**2) / omega_n``: the amplitude fixes
    ``k = sin(theta_max / 2)``. Shape ``np.shape(theta_max)``.
    """
    theta_max = check_finite_array("theta_max", theta_max)
    if np.any((theta_max < 0) | (theta_max >= np.pi)):
        raise ValueError(
            f"theta_max must lie in [0, pi) rad for an oscillation, got {theta_max}; "
            "at pi the link balances upright and the period is infinite."
        )
    omega_n = check_finite_array("omega_n", omega_n)
    if np.any(omega_n <= 0):
        raise ValueError(f"omega_n must be positive (rad/s), got {omega_n}; see natural_frequency().")
    result = 4 * ellipk(np.sin(theta_max / 2) ** 2) / omega_n
    return float(result) if np.ndim(result) == 0 else result


def motion(t: ArrayLike, omega0: ArrayLike, omega_n: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Exact ``(theta, rate)`` in rad and rad/s at times ``t`` (s) from ``theta(0) = 0``, ``theta'(0) = omega0``.

    Oscillation: ``theta = 2 asin(k sn(omega_n t | k**2))``,
    ``theta' = 2 k omega_n cn(omega_n t | k**2)``, which on the separatrix
    ``|k| = 1`` become ``2 asin(tanh(omega_n t))`` and ``2 omega_n sech(omega_n t)``.
    Rotation: ``theta = 2 am(|k| omega_n t | 1/k**2)``,
    ``theta' = 2 |k| omega_n dn(|k| omega_n t | 1/k**2)``, with the sign of ``k``.
    The angle is not wrapped: a rotating link's ``theta`` keeps growing, as
    in a simulation.

    Parameters
    ----------
    t : times in s, any shape.
    omega0 : initial rate(s) in rad/s, a number or an array of cases.
    omega_n : natural frequency in rad/s, a number or one per case.

    Returns two arrays of shape ``np.shape(omega0) + np.shape(t)``.
    """
    t = check_finite_array("t", t)
    omega0, omega_n, k = _cases(omega0, omega_n)
    extra = (np.newaxis,) * t.ndim
    sign = np.sign(k)[(..., *extra)]
    k = np.abs(k)[(..., *extra)]
    wn = omega_n[(..., *extra)]
    swinging = k <= 1
    # Evaluate both branches everywhere with a valid parameter, then pick.
    m_swing = np.where(swinging, k**2, 0.0)
    sn, cn, _, _ = ellipj(wn * t, m_swing)
    theta_swing = 2 * np.arcsin(np.clip(k * sn, -1, 1))
    rate_swing = 2 * k * wn * cn
    k_turn = np.where(swinging, 1.0, k)
    _, _, dn, am = ellipj(k_turn * wn * t, 1 / k_turn**2)
    theta_turn = 2 * am
    rate_turn = 2 * k_turn * wn * dn
    theta = sign * np.where(swinging, theta_swing, theta_turn)
    rate = sign * np.where(swinging, rate_swing, rate_turn)
    # omega0 = 0 rests at the bottom (sign 0 already makes it so); keep -0.0 out.
    return theta + 0.0, rate + 0.0


def angle(t: ArrayLike, omega0: ArrayLike, omega_n: ArrayLike) -> np.ndarray:
    """Exact angle ``theta(t)`` in rad; see :func:`motion`. Shape ``np.shape(omega0) + np.shape(t)``."""
    return motion(t, omega0, omega_n)[0]


def rate(t: ArrayLike, omega0: ArrayLike, omega_n: ArrayLike) -> np.ndarray:
    """Exact rate ``theta'(t)`` in rad/s; see :func:`motion`. Shape ``np.shape(omega0) + np.shape(t)``."""
    return motion(t, omega0, omega_n)[1]
