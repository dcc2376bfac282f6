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
        out[symbol] = float(array) if array.ndim == 0 else array
    return out
