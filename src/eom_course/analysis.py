"""Post-processing of time histories: amplitude, spectra, frequency, period (step 8).

Functions work along the last axis, so they accept one record of shape
``(n_times,)`` or a sweep's ``(n_cases, n_times)`` alike.
"""

from __future__ import annotations

import numpy as np
from scipy.signal import get_window

from ._checks import check_finite_array, check_number
from ._types import ArrayLike


def _check_record(t, x) -> tuple[np.ndarray, np.ndarray, float]:
    t = check_finite_array("t", t, ndim=1)
    x = check_finite_array("x", x)
    if x.shape[-1:] != t.shape:
        raise ValueError(f"x must have the time axis last with {t.size} samples to match t; got shape {x.shape}.")
    if t.size < 4:
        raise ValueError(f"A record needs at least 4 samples, got {t.size}.")
    dt = np.diff(t)
    if np.any(dt <= 0) or not np.allclose(dt, dt[0], rtol=1e-6, atol=0):
        raise ValueError("t must be equally spaced and increasing (use the default output grid of simulate/sweep).")
    return t, x, float(dt[0])


def amplitude(x: ArrayLike) -> np.ndarray:
    """Half the peak-to-peak range of ``x`` along the last axis (same units as ``x``)."""
    x = check_finite_array("x", x)
    return (x.max(axis=-1) - x.min(axis=-1)) / 2


def spectrum(t: ArrayLike, x: ArrayLike, *, pad_factor: int = 8, window: str = "hann") -> tuple[np.ndarray, np.ndarray]:
    """One-sided amplitude spectrum of ``x(t)``.

    The mean is removed, a ``window`` is applied and the record is zero-padded
    to ``pad_factor`` times its length. Padding interpolates between the bins
    of width ``1 / record length`` but does not sharpen them: a 10 s record
    still cannot separate peaks closer than about 0.1 Hz.

    Returns ``(f, a)``: frequencies in Hz, shape ``(n_f,)``, and amplitudes in
    the units of ``x``, shape ``x.shape[:-1] + (n_f,)``, scaled so that a
    sinusoid of amplitude ``A`` on a bin peaks at ``A``.
    """
    t, x, dt = _check_record(t, x)
    if not isinstance(pad_factor, (int, np.integer)) or pad_factor < 1:
        raise ValueError(f"pad_factor must be a whole number >= 1, got {pad_factor!r}.")
    n = t.size
    try:
        w = get_window(window, n)
    except ValueError as exc:
        raise ValueError(
            f"Unknown window {window!r} ({exc}); use a name from scipy.signal.get_window, such as 'hann' or 'boxcar'."
        ) from None
    x = (x - x.mean(axis=-1, keepdims=True)) * w
    n_fft = int(pad_factor) * n
    a = np.abs(np.fft.rfft(x, n=n_fft, axis=-1)) * 2 / w.sum()
    return np.fft.rfftfreq(n_fft, dt), a


def dominant_frequency(t: ArrayLike, x: ArrayLike, *, pad_factor: int = 8, window: str = "hann") -> np.ndarray:
    """Frequency in Hz of the highest peak of :func:`spectrum`, excluding 0 Hz.

    Shape ``x.shape[:-1]``. Reliable only when the record holds several cycles;
    for a direct measurement use :func:`period_from_crossings`.
    """
    f, a = spectrum(t, x, pad_factor=pad_factor, window=window)
    return f[1:][np.argmax(a[..., 1:], axis=-1)]


def crossing_times(t: ArrayLike, x: ArrayLike, level: float = 0.0, direction: int = 1) -> list[np.ndarray] | np.ndarray:
    """Times in s at which ``x`` crosses ``level`` (linear interpolation between samples).

    ``direction`` +1 counts upward crossings, -1 downward, 0 both. For ``x`` of
    shape ``(n_times,)`` returns an array; for ``(n_cases, n_times)`` a list of
    arrays, one per case.
    """
    t = check_finite_array("t", t, ndim=1)
    x = check_finite_array("x", x)
    if x.shape[-1:] != t.shape:
        raise ValueError(f"x must have the time axis last with {t.size} samples to match t; got shape {x.shape}.")
    if isinstance(direction, bool) or direction not in (-1, 0, 1):
        raise ValueError(f"direction must be +1 (upward), -1 (downward) or 0 (both), got {direction!r}.")
    level = check_number("level", level)

    def one(row):
        d = row - level
        below, above = d[:-1] < 0, d[1:] >= 0
        up = below & above
        down = ~below & ~above
        hits = up if direction == 1 else down if direction == -1 else up | down
        i = np.flatnonzero(hits)
        return t[i] + (t[i + 1] - t[i]) * d[i] / (d[i] - d[i + 1])

    return one(x) if x.ndim == 1 else [one(row) for row in x.reshape(-1, t.size)]


def period_from_crossings(times: ArrayLike) -> float:
    """Mean period in s from successive same-direction crossing (or event) times.

    Returns NaN when fewer than two crossings are given: the record is shorter
    than one period.
    """
    times = check_finite_array("times", times, ndim=1)
    if np.any(np.diff(times) <= 0):
        raise ValueError("times must be increasing: give the crossing (or event) times of one case, in order.")
    return float(np.mean(np.diff(times))) if times.size >= 2 else float("nan")
