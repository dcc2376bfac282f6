"""Input checks shared by the helpers.

Every public helper validates what it is given with these functions, so that a
mistake is reported in terms of the caller's own argument names (which symbol
has no value, which array has the wrong shape) instead of surfacing as a
traceback from deep inside numpy, scipy or sympy.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from numbers import Real

import numpy as np
import sympy as sm


def is_numeric(value: object) -> bool:
    """Return True when ``value`` is a plain number (Python, numpy or sympy)."""
    if isinstance(value, sm.Basic):
        return bool(value.is_number)
    return isinstance(value, (Real, np.number))


def check_positive(name: str, value: object) -> None:
    """Raise ``ValueError`` unless a numeric ``value`` is finite and > 0.

    Symbolic values pass: their sign is the caller's business (declare the
    symbol ``positive=True``). A symbol known to be non-positive is refused.
    """
    if isinstance(value, sm.Basic) and not value.is_number:
        if value.is_positive is False:
            raise ValueError(f"{name} must be positive, but {value} is declared non-positive.")
        return
    if not is_numeric(value):
        raise TypeError(f"{name} must be a number or a sympy expression, got {type(value).__name__}.")
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(f"{name} must be a finite number, got {value}.")
    if number <= 0:
        raise ValueError(f"{name} must be positive, got {value}. Give it in SI units (m, kg, kg/m^3).")


def check_finite_array(name: str, value: object, *, ndim: int | None = None) -> np.ndarray:
    """Convert ``value`` to a float array, refusing NaN/inf and wrong ``ndim``."""
    try:
        array = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise TypeError(f"{name} must be an array of numbers: {exc}") from None
    if ndim is not None and array.ndim != ndim:
        raise ValueError(f"{name} must have {ndim} dimension(s), got shape {array.shape}.")
    if not np.all(np.isfinite(array)):
        bad = np.argwhere(~np.isfinite(array))
        raise ValueError(f"{name} contains non-finite values (NaN or inf) at index {bad[0].tolist()}.")
    return array


def check_time_span(t_span: object) -> tuple[float, float]:
    """Return ``(t0, t1)`` as floats, refusing empty, reversed or non-finite spans."""
    try:
        t0, t1 = (float(v) for v in t_span)  # type: ignore[union-attr]
    except (TypeError, ValueError):
        raise ValueError(f"t_span must be a pair (t0, t1) of numbers in seconds, got {t_span!r}.") from None
    if not (math.isfinite(t0) and math.isfinite(t1)):
        raise ValueError(f"t_span must be finite, got {t_span!r}.")
    if t1 <= t0:
        raise ValueError(
            f"t_span must run forwards with t1 > t0, got ({t0}, {t1}). "
            "Swap the ends, or give a span of non-zero length."
        )
    return t0, t1


def check_choice(name: str, value: str, choices: Iterable[str]) -> str:
    """Return ``value`` lower-cased when it is one of ``choices``, else raise."""
    options = tuple(choices)
    if not isinstance(value, str) or value.lower() not in options:
        raise ValueError(f"Unknown {name} {value!r}; choose one of {', '.join(map(repr, options))}.")
    return value.lower()


def check_parameter_values(
    required: Iterable[sm.Symbol], values: Mapping[sm.Symbol, object]
) -> dict[sm.Symbol, object]:
    """Check that ``values`` gives a finite number (or 1-D array) for every symbol in ``required``.

    Returns the mapping restricted to ``required``. Keys may be the symbols
    themselves or their names.
    """
    if not isinstance(values, Mapping):
        raise TypeError(f"Parameter values must be a mapping {{symbol: value}}, got {type(values).__name__}.")
    by_name = {str(k): v for k, v in values.items()}
    required = sorted(required, key=str)
    missing = [str(s) for s in required if s not in values and str(s) not in by_name]
    if missing:
        raise ValueError(
            "No numeric value given for symbol(s) " + ", ".join(missing) + ". "
            "Add them to the parameter mapping, e.g. {" + ", ".join(f"{m}: ..." for m in missing) + "}."
        )
    out: dict[sm.Symbol, object] = {}
    for symbol in required:
        value = values[symbol] if symbol in values else by_name[str(symbol)]
        if isinstance(value, sm.Basic):
            if value.free_symbols:
                raise ValueError(f"The value of {symbol} must be a number, got the expression {value}.")
            value = float(value)
        array = check_finite_array(f"the value of {symbol}", value)
        if array.ndim > 1:
            raise ValueError(
                f"The value of {symbol} must be a number or a 1-D array of cases, got shape {array.shape}."
            )
        # A symbol declared positive (lengths, masses, densities, g) must get a positive value.
        if getattr(symbol, "is_positive", None) and np.any(array <= 0):
            raise ValueError(
                f"{symbol} is declared positive, but its value {value} is not; "
                "give lengths, masses, densities and g as positive numbers in SI units."
            )
        if getattr(symbol, "is_nonnegative", None) and np.any(array < 0):
            raise ValueError(f"{symbol} is declared non-negative, but its value {value} is negative.")
        out[symbol] = float(array) if array.ndim == 0 else array
    return out


def check_instance(name: str, value: object, kind: type | tuple[type, ...], hint: str = "") -> None:
    """Raise ``TypeError`` unless ``value`` is an instance of ``kind``; ``hint`` says where to get one."""
    if not isinstance(value, kind):
        kinds = kind if isinstance(kind, tuple) else (kind,)
        expected = " or ".join(k.__name__ for k in kinds)
        raise TypeError(f"{name} must be a {expected}, got {type(value).__name__}." + (f" {hint}" if hint else ""))


def check_name(name: str, value: object) -> str:
    """Return ``value`` when it is a non-empty string usable as a name, else raise."""
    if not isinstance(value, str) or not value.strip():
        raise TypeError(f"{name} must be a non-empty string, got {value!r}.")
    return value


def check_identifier(name: str, value: object) -> str:
    """Return ``value`` when it is a valid Python identifier (a symbol name such as ``"theta"``)."""
    if not isinstance(value, str) or not value.isidentifier():
        raise ValueError(
            f"{name} must be a single symbol name such as 'theta' (letters, digits, underscores), got {value!r}."
        )
    return value


def check_number(name: str, value: object, *, positive: bool = False) -> float:
    """Return ``value`` as a finite float (and > 0 when ``positive``), else raise."""
    if isinstance(value, bool) or not is_numeric(value) or (isinstance(value, sm.Basic) and not value.is_number):
        raise TypeError(f"{name} must be a number, got {value!r}.")
    number = float(value)
    if not math.isfinite(number):
        raise ValueError(f"{name} must be a finite number, got {value}.")
    if positive and number <= 0:
        raise ValueError(f"{name} must be positive, got {value}.")
    return number


def check_dynamic_symbols(name: str, values: object) -> tuple:
    """Return ``values`` as a tuple of functions of time (``dynamicsymbols``), refusing anything else."""
    from sympy.core.function import AppliedUndef
    from sympy.physics.mechanics import dynamicsymbols

    t = dynamicsymbols._t
    try:
        items = tuple(values)  # type: ignore[arg-type]
    except TypeError:
        raise TypeError(f"{name} must be a sequence of dynamic symbols, got {type(values).__name__}.") from None
    if not items:
        raise ValueError(f"{name} is empty; give at least one dynamic symbol.")
    bad = [v for v in items if not (isinstance(v, AppliedUndef) and v.args == (t,))]
    if bad:
        raise TypeError(
            f"{name} must hold functions of time made with dynamicsymbols (such as theta(t)); "
            f"{', '.join(map(str, bad))} is not one. Derivatives belong to the speeds, not to the states."
        )
    if len(set(items)) != len(items):
        raise ValueError(f"{name} lists a symbol more than once: {items}.")
    return items
