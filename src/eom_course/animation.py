"""Seeing the motion: an animated pendulum and an explorer for the initial rate (step 8).

:func:`animate_pendulum` turns a simulated angle history into a matplotlib
:class:`~matplotlib.animation.FuncAnimation`: the link drawn from its pivot,
the path of its tip traced behind it. :func:`animation_html` renders it with
``to_jshtml``, which needs no video encoder (ffmpeg), so it plays inline in
Jupyter and in Google Colab. Every frame is embedded as a PNG image, so the
helpers keep frames few (at most ``max_seconds`` of motion at ``fps`` frames
per second) and small (a modest figure size and dpi).

:func:`explore_initial_rate` lets the reader choose an initial rate with an
``ipywidgets`` slider and see the motion and the phase plot update. Where
ipywidgets is not installed it shows the same figure, static, for one rate.

The link hangs from the pivot at the origin and makes the angle ``theta``
(rad) with the downward vertical: its tip is at ``x = L sin(theta)``,
``y = -L cos(theta)``, the convention of :mod:`eom_course.frames`.
"""

from __future__ import annotations

import io
import logging
from collections.abc import Callable
from typing import TYPE_CHECKING, Any

import matplotlib
import numpy as np
from matplotlib.animation import FuncAnimation
from matplotlib.axes import Axes
from matplotlib.figure import Figure

if TYPE_CHECKING:
    import IPython.display

from ._checks import check_finite_array, check_positive
from ._types import ArrayLike
from .analysis import crossing_times
from .plotting import plot_phase
from .simulate import Simulation, Sweep, simulate

#: Frames per second of an animation.
FPS = 20
#: Longest stretch of motion animated, in s: 10 s at 20 fps is 200 frames.
MAX_SECONDS = 10.0
#: Figure size in inches and resolution in dots per inch of an animation: about
#: 290 x 290 pixels, a few kB per embedded PNG frame.
FIGSIZE = (3.6, 3.6)
DPI = 80
#: Largest HTML that :func:`animation_html` writes, in MB (matplotlib's
#: ``animation.embed_limit``). A stored notebook should stay well below 2 MB.
EMBED_LIMIT_MB = 1.0
#: Frames are drawn without anti-aliasing: with few distinct colours a PNG
#: frame compresses to about a third of the size (some 5 kB instead of 15 kB).
FRAME_RC = {"lines.antialiased": False, "patch.antialiased": False, "text.antialiased": False}

_BEAM_COLOUR = "tab:blue"
_TRACE_COLOUR = "tab:orange"


def tip_positions(theta: ArrayLike, length: float) -> tuple[np.ndarray, np.ndarray]:
    """Tip coordinates ``(x, y)`` in m of a link of ``length`` m at angles ``theta`` (rad).

    ``theta`` may have any shape; ``x`` and ``y`` have the same shape.
    """
    check_positive("length", length)
    theta = check_finite_array("theta", theta)
    return length * np.sin(theta), -length * np.cos(theta)


def frame_times(t: ArrayLike, *, fps: float = FPS, max_seconds: float = MAX_SECONDS) -> np.ndarray:
    """Times in s of the frames of an animation of a record sampled at ``t``.

    Frames are ``1 / fps`` apart from ``t[0]`` up to the end of the record, or
    ``max_seconds`` after its start if that comes first: at most
    ``fps * max_seconds + 1`` frames, however finely the record is sampled.
    """
    t = check_finite_array("t", t, ndim=1)
    check_positive("fps", fps)
    check_positive("max_seconds", max_seconds)
    if t.size < 2 or np.any(np.diff(t) <= 0):
        raise ValueError("t must hold at least 2 increasing sample times (s).")
    span = min(t[-1] - t[0], max_seconds)
    # The small allowance keeps the last frame when span is a whole number of frame periods.
    n_frames = int(np.floor(span * fps + 1e-9)) + 1
    return t[0] + np.arange(n_frames) / fps


class PendulumAnimation(FuncAnimation):
    """A :class:`~matplotlib.animation.FuncAnimation` of one planar link, with the data it draws.

    Attributes
    ----------
    fig, ax : the figure and axes it draws on.
    times : frame times in s, shape ``(n_frames,)``.
    tip_x, tip_y : the tip's position in m at each frame, shape ``(n_frames,)``.
    link_line, trace_line : the artists of the link and of the tip's trace.
    """

    def __init__(
        self,
        fig: Figure,
        ax: Axes,
        times: np.ndarray,
        tip: tuple[np.ndarray, np.ndarray],
        path: tuple[np.ndarray, np.ndarray, np.ndarray] | None,
        fps: float,
    ) -> None:
        self.fig, self.ax = fig, ax
        self.times = times
        self.tip_x, self.tip_y = tip
        self._path = path
        (self.link_line,) = ax.plot([], [], "-", color=_BEAM_COLOUR, linewidth=5, solid_capstyle="round", zorder=3)
        (self.trace_line,) = ax.plot([], [], "-", color=_TRACE_COLOUR, linewidth=1.2, zorder=2, label="tip path")
        self._clock = ax.text(0.03, 0.97, "", transform=ax.transAxes, ha="left", va="top")
        super().__init__(fig, self.draw, frames=len(times), interval=1000.0 / fps, blit=False)

    @property
    def n_frames(self) -> int:
        return len(self.times)

    def draw(self, i: int) -> tuple:
        """Draw frame ``i``: the link from the pivot to the tip, and the tip's path so far."""
        x, y = self.tip_x[i], self.tip_y[i]
        self.link_line.set_data([0.0, x], [0.0, y])
        if self._path is not None:
            t_path, x_path, y_path = self._path
            n = np.searchsorted(t_path, self.times[i], side="right")
            self.trace_line.set_data(np.append(x_path[:n], x), np.append(y_path[:n], y))
        self._clock.set_text(f"t = {self.times[i] - self.times[0]:.2f} s")
        return self.link_line, self.trace_line, self._clock


def animate_pendulum(
    t: ArrayLike,
    theta: ArrayLike,
    length: float,
    *,
    trace: bool = True,
    fps: float = FPS,
    max_seconds: float = MAX_SECONDS,
    figsize: tuple[float, float] = FIGSIZE,
    dpi: float = DPI,
    title: str | None = None,
) -> PendulumAnimation:
    """Animate a link swinging or turning about its pivot.

    Parameters
    ----------
    t : sample times in s, shape ``(n,)``, increasing (e.g. ``Simulation.t``).
    theta : the link angle from the downward vertical in rad, shape ``(n,)``.
    length : pivot-to-tip length in m.
    trace : draw the path of the tip behind it, from the samples of ``theta``
        (finer than the frames, so the path is smooth).
    fps, max_seconds : frames per second, and the longest stretch of motion
        animated (from ``t[0]``); see :func:`frame_times`.
    figsize, dpi : size in inches and resolution; each frame is embedded as a
        PNG of ``figsize * dpi`` pixels by :func:`animation_html`.
    title : axes title.

    The figure is not registered with pyplot, so a notebook shows only the
    animation (through :func:`animation_html`), not an extra still of it.
    Returns a :class:`PendulumAnimation`.
    """
    t = check_finite_array("t", t, ndim=1)
    theta = check_finite_array("theta", theta, ndim=1)
    if theta.shape != t.shape:
        raise ValueError(f"theta must have one angle per sample time: got {theta.size} angles for {t.size} times.")
    check_positive("length", length)
    times = frame_times(t, fps=fps, max_seconds=max_seconds)
    tip = tip_positions(np.interp(times, t, theta), length)
    path = None
    if trace:
        shown = t <= times[-1]
        path = (t[shown], *tip_positions(theta[shown], length))

    with matplotlib.rc_context(FRAME_RC):
        return _pendulum_animation(times, tip, path, length, fps, figsize, dpi, title)


def _pendulum_animation(times, tip, path, length, fps, figsize, dpi, title) -> PendulumAnimation:
    fig = Figure(figsize=figsize, dpi=dpi, layout="constrained")
    ax = fig.add_subplot()
    reach = 1.15 * length
    ax.set_xlim(-reach, reach)
    ax.set_ylim(-reach, reach)
    ax.set_aspect("equal")
    # Plain-text labels and few ticks: the axes are redrawn for every frame.
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_xticks([-length, 0.0, length])
    ax.set_yticks([-length, 0.0, length])
    ax.axhline(0.0, color="0.85", linewidth=0.8, zorder=0)
    ax.axvline(0.0, color="0.85", linewidth=0.8, zorder=0)
    ax.plot([0.0], [0.0], "o", color="black", markersize=5, zorder=4)
    if title:
        ax.set_title(title)
    anim = PendulumAnimation(fig, ax, times, tip, path, fps)
    # Lay the figure out once, then freeze it: the axes never change, and a
    # layout pass per frame would double the time to render the frames.
    fig.draw_without_rendering()
    fig.set_layout_engine(None)
    return anim


class _EmbedLimitWatch(logging.Handler):
    """Catches matplotlib's warning that frames were dropped at the embed limit."""

    def __init__(self) -> None:
        super().__init__(logging.WARNING)
        self.tripped = False

    def emit(self, record: logging.LogRecord) -> None:
        if "embed_limit" in record.getMessage() or "Animation size" in record.getMessage():
            self.tripped = True


def animation_html(anim: FuncAnimation, *, embed_limit_mb: float = EMBED_LIMIT_MB, default_mode: str = "loop") -> str:
    """The animation as self-contained HTML and JavaScript (``to_jshtml``), no ffmpeg needed.

    Raises ``ValueError`` instead of silently dropping frames when the HTML
    would exceed ``embed_limit_mb`` MB: animate fewer seconds, fewer frames
    per second, or a smaller figure.
    """
    check_positive("embed_limit_mb", embed_limit_mb)
    watch = _EmbedLimitWatch()
    logger = logging.getLogger("matplotlib.animation")
    logger.addHandler(watch)
    try:
        with matplotlib.rc_context({**FRAME_RC, "animation.embed_limit": embed_limit_mb}):
            html = anim.to_jshtml(default_mode=default_mode)
    finally:
        logger.removeHandler(watch)
    if watch.tripped:
        raise ValueError(
            f"The animation is larger than {embed_limit_mb} MB of HTML and would lose frames; "
            "animate fewer seconds (max_seconds), fewer frames per second (fps) or a smaller figure (figsize, dpi)."
        )
    return html


def show_animation(anim: FuncAnimation, **kwargs: Any) -> IPython.display.HTML:
    """An :class:`IPython.display.HTML` object that plays ``anim`` in a notebook.

    Leave it as the last expression of a cell. Keyword arguments go to
    :func:`animation_html`.
    """
    from IPython.display import HTML

    return HTML(animation_html(anim, **kwargs))


def cycle_time(sim: Simulation) -> float:
    """Time in s for the pendulum to come back to its starting state, or NaN if the record is shorter.

    Starting at the bottom with rate ``omega0``: a swinging link returns when
    its angle next crosses zero in the starting direction, a rotating one when
    it has turned through a full revolution, ``2 pi``.
    """
    if not isinstance(sim, Simulation) or isinstance(sim, Sweep) or sim.y.ndim != 2:
        raise TypeError(
            f"sim must be one Simulation (from simulate()), got {type(sim).__name__}; "
            "for a sweep, pass one case with sweep.case(i)."
        )
    theta, omega = sim["theta"], sim["omega"]
    forward = theta * (1.0 if omega[0] >= 0 else -1.0)  # the motion starts towards positive angles
    later = sim.t > sim.t[0] + 1e-9 * (sim.t[-1] - sim.t[0])
    returns = crossing_times(sim.t[later], forward[later], 0.0, direction=1)
    turns = crossing_times(sim.t, forward, 2 * np.pi, direction=1)
    ends = [times[0] for times in (returns, turns) if len(times)]
    return float(min(ends) - sim.t[0]) if ends else float("nan")


def wrap_angle(theta: ArrayLike) -> np.ndarray:
    """Angles in rad wrapped into ``[-pi, pi)``, the same shape as ``theta``."""
    theta = check_finite_array("theta", theta)
    return (theta + np.pi) % (2 * np.pi) - np.pi


def draw_initial_rate_case(
    sim: Simulation,
    length: float,
    *,
    critical_rate: float | None = None,
    n_snapshots: int = 10,
    fig: Figure | None = None,
) -> Figure:
    """Two panels for one simulated case: the motion over one cycle, and the phase plot.

    Parameters
    ----------
    sim : a simulation of the pendulum with states ``theta`` (rad) and ``omega`` (rad/s).
    length : link length in m.
    critical_rate : if given (rad/s), the phase plot also shows the separatrix
        ``omega = ±critical_rate cos(theta / 2)`` that divides swinging from
        rotating motion (it follows from conservation of energy).
    n_snapshots : number of link positions drawn, equally spaced over one
        cycle (:func:`cycle_time`), or over the record if it holds no full cycle.
    fig : a figure to draw on (cleared first); a new one is made if omitted.

    The phase plot wraps the angle into ``[-pi, pi)``, so that a rotating link
    shows as a wave above (or below) the separatrix rather than a line running
    off to ever larger angles. Its trajectory lines carry the gid ``"trajectory"``.
    """
    check_positive("length", length)
    theta, omega = sim["theta"], sim["omega"]
    if fig is None:
        fig = Figure(figsize=(8.0, 3.6), dpi=100, layout="constrained")
    fig.clear()
    ax_motion, ax_phase = fig.subplots(1, 2, width_ratios=(1, 1.35))

    cycle = cycle_time(sim)
    span = cycle if np.isfinite(cycle) else sim.t[-1] - sim.t[0]
    x, y = tip_positions(theta, length)
    ax_motion.plot(x, y, color=_TRACE_COLOUR, linewidth=1.2, label="tip path")
    instants = sim.t[0] + span * np.arange(n_snapshots) / n_snapshots
    for k, (xk, yk) in enumerate(zip(*tip_positions(np.interp(instants, sim.t, theta), length))):
        alpha = 0.15 + 0.85 * (k + 1) / n_snapshots
        ax_motion.plot([0.0, xk], [0.0, yk], color=_BEAM_COLOUR, linewidth=3, alpha=alpha, solid_capstyle="round")
    ax_motion.plot([0.0], [0.0], "o", color="black", markersize=4)
    reach = 1.15 * length
    ax_motion.set(xlim=(-reach, reach), ylim=(-reach, reach), aspect="equal", xlabel="$x$ (m)", ylabel="$y$ (m)")
    what = f"One cycle, {cycle:.2f} s" if np.isfinite(cycle) else f"{span:.1f} s, less than a cycle"
    ax_motion.set_title(f"{what} (darker is later)", fontsize="medium")
    ax_motion.legend(loc="upper right", fontsize="small")

    wrapped = wrap_angle(theta)
    # One line per stretch between wraps, so no line jumps across the plot.
    breaks = np.flatnonzero(np.abs(np.diff(wrapped)) > np.pi) + 1
    for j, (th, om) in enumerate(zip(np.split(wrapped, breaks), np.split(omega, breaks))):
        if th.size >= 2:
            label = "trajectory" if j == 0 else None
            plot_phase(th, om, ax=ax_phase, mark_start=j == 0, color=_BEAM_COLOUR, label=label, gid="trajectory")
    if critical_rate is not None:
        check_positive("critical_rate", critical_rate)
        grid = np.linspace(-np.pi, np.pi, 201)
        separatrix = critical_rate * np.cos(grid / 2)
        ax_phase.plot(grid, separatrix, "k--", linewidth=0.8, label="separatrix")
        ax_phase.plot(grid, -separatrix, "k--", linewidth=0.8)
    ax_phase.set_xlim(-np.pi, np.pi)
    ax_phase.set_xlabel("Angle $\\theta$, wrapped to $\\pm\\pi$ (rad)")
    ax_phase.set_title(f"Phase plot, $\\omega_0$ = {omega[0]:.2f} rad/s", fontsize="medium")
    ax_phase.legend(loc="lower right", fontsize="small")
    return fig


class InitialRateExplorer:
    """Simulates the pendulum from the bottom at a chosen initial rate and draws :func:`draw_initial_rate_case`.

    With ipywidgets a slider sets the rate and the figure is redrawn below it;
    without, the figure for the starting rate is shown, static. Display it by
    leaving it as the last expression of a notebook cell.

    Attributes
    ----------
    rate : the current initial rate in rad/s.
    simulation : the :class:`~eom_course.simulate.Simulation` for that rate.
    figure : the figure last drawn.
    widget : the ipywidgets box (slider and output), or ``None`` without ipywidgets.
    """

    def __init__(
        self,
        rhs: Callable,
        length: float,
        *,
        value: float,
        rate_range: tuple[float, float],
        step: float,
        t_end: float,
        critical_rate: float | None,
        use_widgets: bool,
    ) -> None:
        self._rhs, self._length = rhs, length
        self._t_end, self._critical_rate = t_end, critical_rate
        self.widget = None
        self.update(value)
        if use_widgets:
            try:
                import ipywidgets
            except ImportError:
                return
            self._slider = ipywidgets.FloatSlider(
                value=value,
                min=rate_range[0],
                max=rate_range[1],
                step=step,
                description="ω0 (rad/s)",
                continuous_update=False,
                readout_format=".2f",
            )
            self._output = ipywidgets.Output()
            self._slider.observe(lambda change: self._show(change["new"]), names="value")
            self.widget = ipywidgets.VBox([self._slider, self._output])

    def update(self, rate: float) -> Figure:
        """Simulate from ``theta = 0`` with ``omega = rate`` (rad/s) and redraw the figure."""
        rate = float(check_finite_array("rate", rate, ndim=0))
        self.rate = rate
        self.simulation = simulate(self._rhs, (0.0, self._t_end), [0.0, rate], n_points=601)
        self.figure = draw_initial_rate_case(self.simulation, self._length, critical_rate=self._critical_rate)
        return self.figure

    def image(self) -> IPython.display.Image:
        """The current figure as an :class:`IPython.display.Image` (PNG).

        The figure is not registered with pyplot, so it is rendered here rather
        than left to a notebook backend that may not be set up.
        """
        from IPython.display import Image

        buffer = io.BytesIO()
        self.figure.savefig(buffer, format="png")
        return Image(data=buffer.getvalue(), format="png")

    def _show(self, rate: float) -> None:
        from IPython.display import display

        if rate != getattr(self, "rate", None):
            self.update(rate)
        with self._output:
            self._output.clear_output(wait=True)
            display(self.image())

    def _ipython_display_(self) -> None:
        from IPython.display import display

        if self.widget is None:
            display(self.image())
            return
        display(self.widget)
        # The figure goes into the output area once the widget is on the page.
        self._show(self.rate)


def explore_initial_rate(
    rhs: Callable,
    length: float,
    *,
    value: float = 3.0,
    rate_range: tuple[float, float] = (0.5, 10.0),
    step: float = 0.05,
    t_end: float = 6.0,
    critical_rate: float | None = None,
    use_widgets: bool = True,
) -> InitialRateExplorer:
    """Try initial rates of your own: a slider (ipywidgets) that redraws the motion and the phase plot.

    Parameters
    ----------
    rhs : the pendulum's right-hand side ``f(t, y)`` with states ``(theta, omega)``,
        from :func:`eom_course.numeric.make_rhs`.
    length : link length in m, for drawing.
    value : the initial rate to start with, rad/s.
    rate_range, step : slider limits and step, rad/s.
    t_end : simulated time in s for each rate.
    critical_rate : rad/s; if given, the phase plot shows the separatrix.
    use_widgets : ``False`` gives the static figure even where ipywidgets is installed.

    Where ipywidgets cannot be imported, the explorer degrades to the static
    figure for ``value``. Returns an :class:`InitialRateExplorer`; leave it as
    the last expression of a cell to show it.
    """
    check_positive("length", length)
    check_positive("t_end", t_end)
    check_positive("step", step)
    lo, hi = (float(v) for v in rate_range)
    if not lo < hi:
        raise ValueError(f"rate_range must be (lowest, highest) in rad/s with lowest < highest, got {rate_range}.")
    if not lo <= value <= hi:
        raise ValueError(f"value {value} rad/s lies outside rate_range {rate_range}.")
    return InitialRateExplorer(
        rhs,
        length,
        value=value,
        rate_range=(lo, hi),
        step=step,
        t_end=t_end,
        critical_rate=critical_rate,
        use_widgets=use_widgets,
    )
