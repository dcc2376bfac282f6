"""Plots of simulated motion: time histories, phase portraits and sweeps (step 8).

Every function draws on matplotlib axes that it creates or that the caller
passes in, and returns them, so a figure can be finished off (limits, extra
curves, a title) after the helper has drawn its part. Axis labels carry units:
time in s, angles in rad, rates in rad/s, frequencies in Hz.

Many traces at once (a sweep of hundreds of cases) are drawn as one
:class:`~matplotlib.collections.LineCollection` per panel, coloured by a value
per case from blue (lowest) to red (highest). One collection is much faster to
draw than hundreds of separate lines, and it is rasterised so that a figure
saved as PDF or SVG stays small.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.axes import Axes
from matplotlib.collections import LineCollection
from matplotlib.colors import Colormap, ListedColormap, Normalize
from matplotlib.figure import Figure
from matplotlib.ticker import FuncFormatter, MultipleLocator

from ._checks import check_finite_array
from ._types import ArrayLike
from .simulate import Simulation, Sweep

#: Blue (lowest) to red (highest) through green and yellow: the middle 80 % of
#: matplotlib's "turbo" map, whose very ends are too dark to tell apart.
BLUE_TO_RED: Colormap = ListedColormap(matplotlib.colormaps["turbo"](np.linspace(0.1, 0.9, 256)), name="blue_to_red")

#: Axis label for time.
TIME_LABEL = "Time $t$ (s)"
#: Axis label for frequency.
FREQUENCY_LABEL = "Frequency $f$ (Hz)"
#: Panel size in inches (width, height); four panels make a 2 x 2 figure.
PANEL_SIZE = (4.2, 3.0)


def _colormap(cmap: str | Colormap) -> Colormap:
    if isinstance(cmap, Colormap):
        return cmap
    if isinstance(cmap, str) and cmap in matplotlib.colormaps:
        return matplotlib.colormaps[cmap]
    raise ValueError(
        f"Unknown colour map {cmap!r}; give a Colormap or one of matplotlib's names "
        "(e.g. 'turbo', 'coolwarm'); see matplotlib.colormaps."
    )


def panel_label(ax: Axes, text: str) -> None:
    """Write a panel letter such as ``"(a)"`` in the top left corner of ``ax``."""
    if not isinstance(text, str):
        raise TypeError(f"text must be a string such as '(a)', got {type(text).__name__}.")
    ax.text(
        0.02,
        0.97,
        text,
        transform=ax.transAxes,
        ha="left",
        va="top",
        fontweight="bold",
        bbox={"boxstyle": "round,pad=0.15", "facecolor": "white", "edgecolor": "none", "alpha": 0.8},
    )


def pi_ticks(ax: Axes, axis: str = "x", step: float = 1.0) -> None:
    """Put ticks on ``axis`` (``"x"`` or ``"y"``) of ``ax`` at multiples of ``step * π``, labelled -π, 0, π, 2π, ..."""
    if axis not in ("x", "y"):
        raise ValueError(f"axis must be 'x' or 'y', got {axis!r}.")
    if not (np.isfinite(step) and step > 0):
        raise ValueError(f"step must be a positive number of π, got {step}.")

    def label(value: float, _position) -> str:
        k = round(value / np.pi, 6)
        if k == 0:
            return "0"
        if k == int(k):
            k = int(k)
            return {1: "$\\pi$", -1: "$-\\pi$"}.get(k, f"${k}\\pi$")
        return f"${k:g}\\pi$"

    target = ax.xaxis if axis == "x" else ax.yaxis
    target.set_major_locator(MultipleLocator(step * np.pi))
    target.set_major_formatter(FuncFormatter(label))


def _labels_for(names: Sequence[str], labels) -> list[str]:
    if labels is None:
        return list(names)
    if isinstance(labels, Mapping):
        return [str(labels.get(n, n)) for n in names]
    labels = list(labels)
    if len(labels) != len(names):
        raise ValueError(f"labels has {len(labels)} entries but {len(names)} states are plotted ({list(names)}).")
    return [str(label) for label in labels]


def plot_time_history(
    sim: Simulation,
    names: Sequence[str] | None = None,
    *,
    labels: Mapping[str, str] | Sequence[str] | None = None,
    axes: Sequence[Axes] | None = None,
    **line_kwargs,
) -> tuple[Figure, list[Axes]]:
    """One panel per state against time, panels stacked with a shared time axis.

    Parameters
    ----------
    sim : one simulated case (``sim.t`` in s, ``sim.y`` of shape ``(n_states, n_times)``).
    names : the states to plot, default all of ``sim.names``.
    labels : y-axis labels with units, e.g. ``{"theta": "Angle θ (rad)"}``, or
        one label per plotted state; a state without a label is labelled by its name.
    axes : existing axes, one per plotted state; new ones are made if omitted.
    line_kwargs : passed to :meth:`~matplotlib.axes.Axes.plot`.

    Returns ``(figure, axes)``.
    """
    if not isinstance(sim, Simulation) or isinstance(sim, Sweep):
        raise TypeError(
            f"sim must be one Simulation from simulate(), got {type(sim).__name__}; plot a Sweep with plot_sweep()."
        )
    names = list(sim.names if names is None else ([names] if isinstance(names, str) else names))
    if not names:
        raise ValueError("names is empty; give at least one state to plot.")
    for name in names:
        if name not in sim.names:
            raise KeyError(f"No state named {name!r}; the states are {sim.names}.")
    ylabels = _labels_for(names, labels)
    if axes is None:
        fig, axes = plt.subplots(
            len(names), 1, sharex=True, figsize=(6.4, 1.2 + 1.6 * len(names)), squeeze=False, layout="constrained"
        )
        axes = list(axes[:, 0])
    else:
        axes = list(np.ravel(axes))
        if len(axes) != len(names):
            raise ValueError(f"axes has {len(axes)} entries but {len(names)} states are plotted ({names}).")
        fig = axes[0].figure
    for ax, name, ylabel in zip(axes, names, ylabels):
        ax.plot(sim.t, sim[name], **line_kwargs)
        ax.set_ylabel(ylabel)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel(TIME_LABEL)
    axes[0].set_xlim(sim.t[0], sim.t[-1])
    return fig, axes


def plot_phase(
    x: ArrayLike,
    y: ArrayLike,
    *,
    ax: Axes | None = None,
    xlabel: str = "Angle $\\theta$ (rad)",
    ylabel: str = "Rate $\\omega$ (rad/s)",
    mark_start: bool = True,
    **line_kwargs,
) -> Axes:
    """Phase portrait: ``y`` against ``x`` for one trajectory.

    ``x`` and ``y`` are 1-D arrays of the same length (a coordinate and its
    rate, e.g. in rad and rad/s). With ``mark_start`` a dot marks the first
    sample, so the direction of travel can be read with the time history.
    Returns the axes.
    """
    x = check_finite_array("x", x, ndim=1)
    y = check_finite_array("y", y, ndim=1)
    if x.shape != y.shape:
        raise ValueError(f"x and y must have the same length, got {x.size} and {y.size} samples.")
    if ax is None:
        _, ax = plt.subplots(figsize=(4.8, 4.0), layout="constrained")
    (line,) = ax.plot(x, y, **line_kwargs)
    if mark_start:
        ax.plot(x[:1], y[:1], "o", color=line.get_color(), label="start")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    return ax


def colored_lines(
    ax: Axes,
    x: ArrayLike,
    y: ArrayLike,
    values: ArrayLike,
    *,
    cmap: str | Colormap = BLUE_TO_RED,
    norm: Normalize | None = None,
    linewidth: float = 0.5,
    alpha: float = 1.0,
    rasterized: bool = True,
) -> LineCollection:
    """Draw many traces as one line collection, each coloured by its own value.

    Parameters
    ----------
    ax : the axes to draw on.
    x : shape ``(n_samples,)`` (one abscissa shared by every trace, e.g. time in s)
        or ``(n_cases, n_samples)``.
    y : shape ``(n_cases, n_samples)``.
    values : shape ``(n_cases,)``, the value that sets each trace's colour
        (e.g. the initial rate in rad/s). The lowest maps to the blue end of
        ``cmap``, the highest to the red end.
    cmap, norm : colour map and normalisation; by default the range of ``values``.
    rasterized : rasterise the collection in vector output (PDF, SVG) so that
        files with hundreds of traces stay small.

    Traces are drawn in the order given, so the last case lies on top. The axis
    limits are set to the data. Returns the collection; pass it to
    ``fig.colorbar`` to get a colour bar.
    """
    y = check_finite_array("y", y, ndim=2)
    n_cases, n_samples = y.shape
    x = check_finite_array("x", x)
    if x.ndim == 1:
        if x.size != n_samples:
            raise ValueError(f"x has {x.size} samples but each trace in y has {n_samples}; they must match.")
        x = np.broadcast_to(x, y.shape)
    elif x.shape != y.shape:
        raise ValueError(f"x must have shape ({n_samples},) or {y.shape} to match y, got {x.shape}.")
    values = check_finite_array("values", values, ndim=1)
    if values.size != n_cases:
        raise ValueError(f"values has {values.size} entries but y has {n_cases} traces (rows); give one per trace.")
    if n_samples < 2:
        raise ValueError("Each trace needs at least 2 samples to draw a line.")
    if norm is None:
        norm = Normalize(vmin=values.min(), vmax=values.max())
    collection = LineCollection(
        np.stack([x, y], axis=-1),
        array=values,
        cmap=_colormap(cmap),
        norm=norm,
        linewidths=linewidth,
        alpha=alpha,
        rasterized=rasterized,
    )
    ax.add_collection(collection)
    ax.autoscale_view()
    return collection


def plot_sweep(
    sweep: Sweep,
    values: ArrayLike,
    *,
    value_label: str,
    spectra: tuple | None = None,
    names: tuple[str, str] | None = None,
    labels: tuple[str, str] = ("Angle $\\theta$ (rad)", "Rate $\\omega$ (rad/s)"),
    spectrum_label: str | None = None,
    f_max: float = 3.0,
    phase_xlim: tuple[float, float] | None = None,
    cmap: str | Colormap = BLUE_TO_RED,
    low_on_top: bool = True,
) -> tuple[Figure, np.ndarray]:
    """Four panels of a sweep, every case coloured blue (lowest value) to red (highest).

    (a) coordinate vs time, (b) rate vs time, (c) phase plot, rate vs coordinate,
    (d) amplitude spectra of the rate, with one colour bar shared by all panels.

    Parameters
    ----------
    sweep : the cases, ``sweep.y`` of shape ``(n_cases, n_states, n_times)``, ``t`` in s.
    values : shape ``(n_cases,)``, the swept value of each case (e.g. the initial rate).
    value_label : colour-bar label with units, e.g. ``"Initial rate ω0 (rad/s)"``.
    spectra : ``(f, a)`` from :func:`eom_course.analysis.spectrum` of the rate:
        ``f`` in Hz, shape ``(n_f,)``; ``a`` shape ``(n_cases, n_f)``. If omitted,
        panel (d) is computed here with that function's defaults.
    names : the coordinate and rate states, default the first two of ``sweep.names``.
    labels : axis labels with units for the coordinate and the rate.
    spectrum_label : y label of panel (d), default "Amplitude of" the rate label.
    f_max : upper frequency limit of panel (d) in Hz; the spectra are cut there
        before drawing.
    phase_xlim : x limits of panel (c), e.g. to keep the closed loops readable
        when some cases turn many times.
    low_on_top : draw the highest value first, so that the small motions of
        the lowest cases are not buried under the large ones.

    Returns ``(figure, axes)``, ``axes`` a 2 x 2 array.
    """
    if not isinstance(sweep, Sweep):
        raise TypeError(f"sweep must be a Sweep from eom_course.simulate.sweep(), got {type(sweep).__name__}.")
    coordinate, rate = names if names is not None else sweep.names[:2]
    values = check_finite_array("values", values, ndim=1)
    if values.size != sweep.n_cases:
        raise ValueError(f"values has {values.size} entries but the sweep has {sweep.n_cases} cases.")
    if not (np.isfinite(f_max) and f_max > 0):
        raise ValueError(f"f_max must be a positive frequency in Hz, got {f_max}.")
    if spectra is None:
        from .analysis import spectrum

        spectra = spectrum(sweep.t, sweep[rate])
    f, a = (check_finite_array("spectra[0] (f)", spectra[0], ndim=1), check_finite_array("spectra[1] (a)", spectra[1]))
    if a.shape != (sweep.n_cases, f.size):
        raise ValueError(
            f"spectra must be (f, a) with a of shape (n_cases, n_f) = ({sweep.n_cases}, {f.size}), got {a.shape}."
        )
    keep = f <= f_max
    if keep.sum() < 2:
        raise ValueError(f"Fewer than 2 spectral lines lie below f_max = {f_max} Hz.")

    norm = Normalize(vmin=values.min(), vmax=values.max())
    fig, axes = plt.subplots(2, 2, figsize=(2 * PANEL_SIZE[0] + 1.0, 2 * PANEL_SIZE[1]), layout="constrained")
    (ax_a, ax_b), (ax_c, ax_d) = axes
    order = np.argsort(values, kind="stable")
    if low_on_top:
        order = order[::-1]
    theta, omega, values = sweep[coordinate][order], sweep[rate][order], values[order]
    collection = colored_lines(ax_a, sweep.t, theta, values, cmap=cmap, norm=norm)
    colored_lines(ax_b, sweep.t, omega, values, cmap=cmap, norm=norm)
    colored_lines(ax_c, theta, omega, values, cmap=cmap, norm=norm)
    colored_lines(ax_d, f[keep], a[order][:, keep], values, cmap=cmap, norm=norm)
    for ax in (ax_a, ax_b):
        ax.set_xlabel(TIME_LABEL)
        ax.set_xlim(sweep.t[0], sweep.t[-1])
    ax_a.set_ylabel(labels[0])
    ax_b.set_ylabel(labels[1])
    ax_c.set_xlabel(labels[0])
    ax_c.set_ylabel(labels[1])
    if phase_xlim is not None:
        ax_c.set_xlim(*phase_xlim)
    ax_d.set_xlabel(FREQUENCY_LABEL)
    ax_d.set_ylabel(spectrum_label or f"Amplitude of {labels[1][0].lower()}{labels[1][1:]}")
    ax_d.set_xlim(0, f_max)
    ax_d.set_ylim(bottom=0)
    for ax, letter in zip(axes.flat, "abcd"):
        ax.grid(True, alpha=0.3)
        panel_label(ax, f"({letter})")
    fig.colorbar(collection, ax=axes, label=value_label, shrink=0.9, aspect=30)
    return fig, axes


def plot_dominant_frequency(
    values: ArrayLike,
    freq: ArrayLike,
    *,
    critical: float | None = None,
    critical_label: str = "$\\omega_c$",
    label: str = "FFT peak",
    others: Mapping[str, object] | None = None,
    value_label: str = "Initial rate $\\omega_0$ (rad/s)",
    value_unit: str = "rad/s",
    ax: Axes | None = None,
) -> Axes:
    """A frequency (Hz) against the swept value, with the critical value marked.

    Parameters
    ----------
    values : shape ``(n_cases,)``, the swept value (e.g. initial rate in rad/s).
    freq : shape ``(n_cases,)``, frequency of each case in Hz (NaN allowed:
        not drawn, e.g. a case that completed no period).
    critical : the critical value, drawn as a dashed vertical line with its
        number, e.g. ``ω_c = 7.662 rad/s``.
    label : legend entry for ``freq``.
    others : further series ``{legend entry: frequencies (n_cases,)}``, e.g. a
        direct period measurement to compare with the FFT.
    value_label, value_unit : x label (with units) and the unit printed by the line.

    Returns the axes.
    """
    values = check_finite_array("values", values, ndim=1)
    series = {label: freq, **(dict(others) if others else {})}
    if ax is None:
        _, ax = plt.subplots(figsize=(6.4, 3.8), layout="constrained")
    styles = [{"marker": ".", "linestyle": "none", "markersize": 3}, {"linewidth": 1.6}]
    for i, (name, f) in enumerate(series.items()):
        f = np.asarray(f, dtype=float)
        if f.shape != values.shape:
            raise ValueError(f"The series {name!r} has shape {f.shape} but values has {values.shape}.")
        if np.any(np.isinf(f)):
            raise ValueError(f"The series {name!r} contains infinite frequencies.")
        ax.plot(values, f, label=name, **styles[min(i, 1)])
    if critical is not None:
        critical = float(critical)
        if not np.isfinite(critical):
            raise ValueError(f"critical must be a finite number, got {critical}.")
        ax.axvline(critical, color="black", linestyle="--", linewidth=1.0)
        ax.annotate(
            f"{critical_label} = {critical:.3f} {value_unit}",
            xy=(critical, 1.0),
            xycoords=("data", "axes fraction"),
            xytext=(4, -4),
            textcoords="offset points",
            ha="left",
            va="top",
        )
    ax.set_xlabel(value_label)
    ax.set_ylabel(FREQUENCY_LABEL)
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower right")
    return ax
