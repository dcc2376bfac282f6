"""Tests of eom_course.plotting: what is drawn, in which colours, with which labels."""

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from matplotlib.collections import LineCollection

from eom_course.plotting import (
    BLUE_TO_RED,
    colored_lines,
    pi_ticks,
    plot_dominant_frequency,
    plot_phase,
    plot_sweep,
    plot_time_history,
)
from eom_course.simulate import Simulation, Sweep


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def _simulation(n_times: int = 201) -> Simulation:
    t = np.linspace(0.0, 10.0, n_times)
    y = np.vstack([0.3 * np.sin(2 * np.pi * 0.6 * t), 0.3 * 2 * np.pi * 0.6 * np.cos(2 * np.pi * 0.6 * t)])
    return Simulation(t=t, y=y, names=("theta", "omega"), status=0, message="", nfev=0)


def _sweep(n_cases: int = 7, n_times: int = 401) -> tuple[Sweep, np.ndarray]:
    t = np.linspace(0.0, 10.0, n_times)
    rates = np.linspace(1.0, 4.0, n_cases)
    # Each case a sinusoid whose amplitude and frequency grow with its rate.
    freq = 0.5 + 0.1 * rates
    theta = rates[:, None] / (2 * np.pi * freq[:, None]) * np.sin(2 * np.pi * freq[:, None] * t)
    omega = rates[:, None] * np.cos(2 * np.pi * freq[:, None] * t)
    y = np.stack([theta, omega], axis=1)
    return Sweep(t=t, y=y, names=("theta", "omega"), status=0, message="", nfev=0), rates


def _is_blue(rgb) -> bool:
    r, g, b = rgb[:3]
    return b > r and b > g


def _is_red(rgb) -> bool:
    r, g, b = rgb[:3]
    return r > g and r > b


# --- colour map -------------------------------------------------------------------


def test_colour_map_runs_blue_to_red():
    assert _is_blue(BLUE_TO_RED(0.0))
    assert _is_red(BLUE_TO_RED(1.0))


# --- plot_time_history ------------------------------------------------------------


def test_time_history_one_panel_per_state_with_units():
    sim = _simulation()
    _fig, axes = plot_time_history(sim, labels={"theta": "Angle θ (rad)", "omega": "Rate ω (rad/s)"})
    assert len(axes) == 2
    assert [ax.get_ylabel() for ax in axes] == ["Angle θ (rad)", "Rate ω (rad/s)"]
    assert "(s)" in axes[-1].get_xlabel()
    line = axes[1].get_lines()[0]
    np.testing.assert_allclose(line.get_xdata(), sim.t)
    np.testing.assert_allclose(line.get_ydata(), sim["omega"])
    assert axes[0].get_xlim() == pytest.approx((sim.t[0], sim.t[-1]))


def test_time_history_selects_states_and_uses_given_axes():
    sim = _simulation()
    fig, ax = plt.subplots()
    out_fig, axes = plot_time_history(sim, "omega", labels=["Rate (rad/s)"], axes=[ax])
    assert out_fig is fig and axes == [ax]
    np.testing.assert_allclose(ax.get_lines()[0].get_ydata(), sim["omega"])


def test_time_history_unknown_state_is_named():
    with pytest.raises(KeyError, match="phi"):
        plot_time_history(_simulation(), ["phi"])


def test_time_history_label_count_must_match():
    with pytest.raises(ValueError, match="labels has 1 entries"):
        plot_time_history(_simulation(), labels=["only one"])


def test_time_history_refuses_a_sweep():
    sweep, _ = _sweep()
    with pytest.raises(TypeError, match="plot_sweep"):
        plot_time_history(sweep)


# --- plot_phase and pi_ticks ------------------------------------------------------


def test_phase_plots_y_against_x_and_marks_start():
    sim = _simulation()
    ax = plot_phase(sim["theta"], sim["omega"])
    trace, start = ax.get_lines()
    np.testing.assert_allclose(trace.get_xdata(), sim["theta"])
    np.testing.assert_allclose(trace.get_ydata(), sim["omega"])
    assert start.get_xdata()[0] == pytest.approx(sim["theta"][0])
    assert "(rad)" in ax.get_xlabel() and "(rad/s)" in ax.get_ylabel()


def test_phase_rejects_mismatched_lengths():
    with pytest.raises(ValueError, match="same length"):
        plot_phase(np.zeros(5), np.zeros(6))


def test_pi_ticks_label_multiples_of_pi():
    fig, ax = plt.subplots()
    ax.plot([-np.pi, 2 * np.pi], [0, 1])
    ax.set_xlim(-np.pi, 2 * np.pi)
    pi_ticks(ax)
    fig.canvas.draw()
    positions = ax.get_xticks()
    labels = [t.get_text() for t in ax.get_xticklabels()]
    np.testing.assert_allclose(np.diff(positions), np.pi)
    assert "0" in labels and "$\\pi$" in labels and "$2\\pi$" in labels and "$-\\pi$" in labels


# --- colored_lines ----------------------------------------------------------------


def test_colored_lines_first_blue_last_red_and_norm_spans_values():
    _fig, ax = plt.subplots()
    t = np.linspace(0, 1, 50)
    values = np.array([3.0, 4.0, 5.0, 6.0])
    y = np.outer(values, t)
    lc = colored_lines(ax, t, y, values)
    assert isinstance(lc, LineCollection)
    assert len(lc.get_segments()) == 4
    colours = lc.to_rgba(lc.get_array())
    assert _is_blue(colours[0]) and _is_red(colours[-1])
    assert (lc.norm.vmin, lc.norm.vmax) == (3.0, 6.0)
    # The axes were rescaled to hold the data.
    assert ax.get_ylim()[1] >= 6.0
    np.testing.assert_allclose(lc.get_segments()[2][:, 1], y[2])


def test_colored_lines_accepts_one_x_per_trace():
    _fig, ax = plt.subplots()
    x = np.tile(np.linspace(0, 1, 10), (3, 1)) + np.arange(3)[:, None]
    lc = colored_lines(ax, x, np.zeros((3, 10)), [1, 2, 3])
    np.testing.assert_allclose(lc.get_segments()[1][:, 0], x[1])


def test_colored_lines_many_traces_is_one_artist():
    _fig, ax = plt.subplots()
    values = np.linspace(1, 10, 901)
    colored_lines(ax, np.arange(100.0), np.random.default_rng(0).normal(size=(901, 100)), values)
    assert len(ax.collections) == 1 and not ax.get_lines()


@pytest.mark.parametrize(
    ("x", "y", "values", "match"),
    [
        (np.arange(5.0), np.zeros((3, 6)), np.arange(3.0), "x has 5 samples"),
        (np.arange(6.0), np.zeros((3, 6)), np.arange(4.0), "values has 4 entries"),
        (np.arange(6.0), np.zeros(6), np.arange(1.0), "y must have 2 dimension"),
        (np.zeros((2, 6)), np.zeros((3, 6)), np.arange(3.0), "x must have shape"),
        (np.arange(6.0), np.full((3, 6), np.nan), np.arange(3.0), "non-finite"),
    ],
)
def test_colored_lines_bad_shapes_raise(x, y, values, match):
    _fig, ax = plt.subplots()
    with pytest.raises(ValueError, match=match):
        colored_lines(ax, x, y, values)


# --- plot_sweep -------------------------------------------------------------------


def test_sweep_four_lettered_panels_shared_colour_bar():
    sweep, rates = _sweep()
    fig, axes = plot_sweep(sweep, rates, value_label="Initial rate ω0 (rad/s)")
    assert axes.shape == (2, 2)
    for ax, letter in zip(axes.flat, "abcd"):
        assert f"({letter})" in [t.get_text() for t in ax.texts]
        assert len(ax.collections) == 1
        assert ax.get_xlabel() and ax.get_ylabel()
    colorbars = [ax for ax in fig.axes if ax not in axes.flat]
    assert len(colorbars) == 1
    assert colorbars[0].get_ylabel() == "Initial rate ω0 (rad/s)"
    assert colorbars[0].get_ylim() == pytest.approx((rates.min(), rates.max()))
    assert "(s)" in axes[0, 0].get_xlabel() and "(s)" in axes[0, 1].get_xlabel()
    assert "(Hz)" in axes[1, 1].get_xlabel()
    assert "(rad)" in axes[0, 0].get_ylabel() and "(rad/s)" in axes[0, 1].get_ylabel()


def test_sweep_colours_lowest_case_blue_highest_red():
    sweep, rates = _sweep()
    _fig, axes = plot_sweep(sweep, rates, value_label="ω0 (rad/s)")
    lc = axes[0, 1].collections[0]
    segments = lc.get_segments()
    colours = lc.to_rgba(lc.get_array())
    # Find each case's trace by its data, whatever the drawing order.
    lowest = next(i for i, s in enumerate(segments) if np.allclose(s[:, 1], sweep["omega"][0]))
    highest = next(i for i, s in enumerate(segments) if np.allclose(s[:, 1], sweep["omega"][-1]))
    assert _is_blue(colours[lowest]) and _is_red(colours[highest])
    # Lowest on top: drawn last.
    assert lowest == len(segments) - 1


def test_sweep_spectra_cut_at_f_max_and_peak_where_expected():
    sweep, rates = _sweep(n_times=2001)
    _fig, axes = plot_sweep(sweep, rates, value_label="ω0 (rad/s)", f_max=2.0)
    ax = axes[1, 1]
    assert ax.get_xlim() == pytest.approx((0.0, 2.0))
    lc = ax.collections[0]
    segments = lc.get_segments()
    assert all(s[:, 0].max() <= 2.0 for s in segments)
    # The lowest case oscillates at 0.6 Hz: its spectrum peaks within a bin of that.
    lowest = segments[int(np.argmin(lc.get_array()))]
    assert lowest[np.argmax(lowest[:, 1]), 0] == pytest.approx(0.6, abs=0.05)


def test_sweep_phase_xlim_is_applied():
    sweep, rates = _sweep()
    _fig, axes = plot_sweep(sweep, rates, value_label="ω0 (rad/s)", phase_xlim=(-1.0, 2.0))
    assert axes[1, 0].get_xlim() == pytest.approx((-1.0, 2.0))


def test_sweep_bad_input_raises():
    sweep, rates = _sweep()
    with pytest.raises(ValueError, match="values has 3 entries"):
        plot_sweep(sweep, rates[:3], value_label="ω0 (rad/s)")
    f = np.linspace(0, 5, 20)
    with pytest.raises(ValueError, match="spectra must be"):
        plot_sweep(sweep, rates, value_label="ω0 (rad/s)", spectra=(f, np.zeros((2, 20))))
    with pytest.raises(TypeError, match="Sweep"):
        plot_sweep(_simulation(), rates, value_label="ω0 (rad/s)")
    with pytest.raises(ValueError, match="f_max"):
        plot_sweep(sweep, rates, value_label="ω0 (rad/s)", f_max=-1.0)


# --- plot_dominant_frequency ------------------------------------------------------


def test_dominant_frequency_marks_critical_value_and_plots_series():
    values = np.linspace(1, 10, 91)
    freq = 0.6 - 0.02 * values
    direct = freq + 0.01
    ax = plot_dominant_frequency(values, freq, critical=7.66, others={"direct": direct})
    lines = ax.get_lines()
    np.testing.assert_allclose(lines[0].get_ydata(), freq)
    np.testing.assert_allclose(lines[1].get_ydata(), direct)
    vertical = [line for line in lines if np.allclose(line.get_xdata(), 7.66)]
    assert len(vertical) == 1
    texts = [t.get_text() for t in ax.texts]
    assert any("7.660 rad/s" in t for t in texts)
    assert "(Hz)" in ax.get_ylabel() and "(rad/s)" in ax.get_xlabel()
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["FFT peak", "direct"]


def test_dominant_frequency_allows_nan_but_checks_shapes():
    values = np.linspace(1, 2, 5)
    ax = plot_dominant_frequency(values, [0.5, np.nan, 0.5, 0.5, 0.5])
    assert np.isnan(ax.get_lines()[0].get_ydata()[1])
    with pytest.raises(ValueError, match="shape"):
        plot_dominant_frequency(values, np.ones(4))
    with pytest.raises(ValueError, match="finite"):
        plot_dominant_frequency(values, np.ones(5), critical=np.inf)
