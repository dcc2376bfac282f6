"""Tests of eom_course.animation: frames, the tip's trace, the HTML size, and the explorer's fallback."""

from __future__ import annotations

import sys

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from eom_course.animation import (
    InitialRateExplorer,
    animate_pendulum,
    animation_html,
    cycle_time,
    draw_initial_rate_case,
    explore_initial_rate,
    frame_times,
    tip_positions,
)
from eom_course.bodies import beam_inertia_about_end, beam_mass
from eom_course.eom import derive_eom
from eom_course.models import rigid_pendulum
from eom_course.numeric import make_rhs
from eom_course.simulate import simulate

LENGTH, WIDTH, THICKNESS, G = 1.0, 0.10, 0.01, 9.81


@pytest.fixture(scope="module")
def pendulum():
    model = rigid_pendulum()
    m, L, w, g = model.parameters
    mass = beam_mass(LENGTH, WIDTH, THICKNESS)
    rhs = make_rhs(derive_eom(model), {m: mass, L: LENGTH, w: WIDTH, g: G})
    critical = np.sqrt(2 * mass * G * LENGTH / beam_inertia_about_end(mass, LENGTH, WIDTH))
    return rhs, float(critical)


def test_tip_positions_hang_down_at_zero_and_stay_on_the_circle():
    theta = np.array([0.0, np.pi / 2, np.pi, -0.3])
    x, y = tip_positions(theta, 2.0)
    np.testing.assert_allclose([x[0], y[0]], [0.0, -2.0], atol=1e-12)
    np.testing.assert_allclose([x[1], y[1]], [2.0, 0.0], atol=1e-12)
    np.testing.assert_allclose([x[2], y[2]], [0.0, 2.0], atol=1e-12)
    np.testing.assert_allclose(np.hypot(x, y), 2.0)


def test_frame_times_are_capped_by_max_seconds_whatever_the_sampling():
    t = np.linspace(0.0, 60.0, 60001)
    frames = frame_times(t, fps=20, max_seconds=10.0)
    assert frames.size == 201
    assert frames[0] == 0.0 and frames[-1] == pytest.approx(10.0)
    np.testing.assert_allclose(np.diff(frames), 0.05)


def test_frame_times_end_with_a_short_record():
    frames = frame_times(np.linspace(1.0, 3.0, 11), fps=10, max_seconds=10.0)
    assert frames.size == 21 and frames[-1] == pytest.approx(3.0)


@pytest.mark.parametrize("bad", [{"fps": 0}, {"max_seconds": -1.0}])
def test_frame_times_refuse_bad_settings(bad):
    with pytest.raises(ValueError):
        frame_times(np.linspace(0, 1, 11), **bad)


def test_frame_times_refuse_unordered_times():
    with pytest.raises(ValueError, match="increasing"):
        frame_times([0.0, 2.0, 1.0])


def test_animation_has_few_frames_and_draws_link_and_trace(pendulum):
    rhs, _ = pendulum
    sim = simulate(rhs, (0.0, 20.0), [0.0, 3.0], n_points=4001)
    anim = animate_pendulum(sim.t, sim["theta"], LENGTH, fps=10, max_seconds=3.0)
    assert anim.n_frames == 31
    # Frame k shows the link from the pivot to the tip at time k / fps.
    k = 17
    x_link, y_link = anim.draw(k)[0].get_data()
    theta_k = np.interp(anim.times[k], sim.t, sim["theta"])
    np.testing.assert_allclose(x_link, [0.0, LENGTH * np.sin(theta_k)], atol=1e-12)
    np.testing.assert_allclose(y_link, [0.0, -LENGTH * np.cos(theta_k)], atol=1e-12)
    # The trace holds the tip's path up to that frame, from the finer samples, and ends at the tip.
    x_trace, y_trace = anim.trace_line.get_data()
    n_samples = np.count_nonzero(sim.t <= anim.times[k])
    assert len(x_trace) == n_samples + 1
    assert (x_trace[-1], y_trace[-1]) == (x_link[1], y_link[1])
    np.testing.assert_allclose(np.hypot(x_trace, y_trace), LENGTH)
    anim.to_jshtml()  # rendered, so matplotlib does not warn about an unused animation


def test_animation_without_trace_draws_no_path(pendulum):
    rhs, _ = pendulum
    sim = simulate(rhs, (0.0, 1.0), [0.0, 3.0], n_points=101)
    anim = animate_pendulum(sim.t, sim["theta"], LENGTH, trace=False, fps=5)
    anim.draw(3)
    assert len(anim.trace_line.get_xdata()) == 0
    anim.to_jshtml()


def test_animation_html_is_light_and_complete(pendulum):
    rhs, _ = pendulum
    sim = simulate(rhs, (0.0, 4.0), [0.0, 8.5], n_points=801)
    anim = animate_pendulum(sim.t, sim["theta"], LENGTH, fps=20, max_seconds=4.0)
    html = animation_html(anim)
    assert html.count("data:image/png;base64") == anim.n_frames == 81
    assert len(html) < 600_000


def test_animation_html_refuses_to_drop_frames(pendulum):
    rhs, _ = pendulum
    sim = simulate(rhs, (0.0, 2.0), [0.0, 3.0], n_points=201)
    anim = animate_pendulum(sim.t, sim["theta"], LENGTH, fps=20, max_seconds=2.0)
    with pytest.raises(ValueError, match="fewer"):
        animation_html(anim, embed_limit_mb=0.02)


def test_animate_refuses_mismatched_arrays():
    with pytest.raises(ValueError, match="one angle per sample"):
        animate_pendulum(np.linspace(0, 1, 11), np.zeros(10), 1.0)


def test_case_figure_has_motion_and_phase_panels(pendulum):
    rhs, critical = pendulum
    sim = simulate(rhs, (0.0, 3.0), [0.0, 8.5], n_points=301)
    fig = draw_initial_rate_case(sim, LENGTH, critical_rate=critical)
    motion, phase = fig.axes
    assert motion.get_xlabel() == "$x$ (m)" and "rad/s" in phase.get_ylabel()
    # The phase panel shows the whole trajectory, its angle wrapped into [-pi, pi), in pieces between wraps.
    pieces = [line.get_data() for line in phase.lines if line.get_gid() == "trajectory"]
    assert len(pieces) >= 2, "a link turning over the top wraps at least once in 3 s"
    theta = np.concatenate([p[0] for p in pieces])
    omega = np.concatenate([p[1] for p in pieces])
    np.testing.assert_allclose(omega, sim["omega"])
    assert theta.min() >= -np.pi and theta.max() < np.pi
    np.testing.assert_allclose(np.cos(theta), np.cos(sim["theta"]), atol=1e-12)


def test_cycle_time_of_a_swing_and_of_a_turn(pendulum):
    rhs, critical = pendulum
    # Small swings: the linearised period 2 pi / w_n, with w_n^2 = m g (L/2) / J = w_c^2 / 4.
    small = simulate(rhs, (0.0, 5.0), [0.0, 0.01], n_points=5001)
    linear_period = 2 * np.pi / (critical / 2)
    assert cycle_time(small) == pytest.approx(linear_period, rel=1e-5)
    # A turn: the time for theta to grow by 2 pi.
    turn = simulate(rhs, (0.0, 3.0), [0.0, 8.5], n_points=3001)
    assert np.interp(cycle_time(turn), turn.t, turn["theta"]) == pytest.approx(2 * np.pi, rel=1e-6)
    # A record shorter than a cycle has no cycle time.
    assert np.isnan(cycle_time(simulate(rhs, (0.0, 0.5), [0.0, 3.0])))


def test_explorer_with_widgets_updates_on_the_slider(pendulum):
    pytest.importorskip("ipywidgets")
    rhs, critical = pendulum
    explorer = explore_initial_rate(rhs, LENGTH, value=3.0, t_end=2.0, critical_rate=critical)
    assert explorer.widget is not None
    assert explorer.simulation["omega"][0] == 3.0
    explorer._slider.value = 9.0
    assert explorer.rate == 9.0 and explorer.simulation["omega"][0] == 9.0


def test_explorer_degrades_to_a_static_figure_without_ipywidgets(pendulum, monkeypatch):
    rhs, critical = pendulum
    # A None entry in sys.modules makes `import ipywidgets` raise ImportError, as if it were missing.
    monkeypatch.setitem(sys.modules, "ipywidgets", None)
    explorer = explore_initial_rate(rhs, LENGTH, value=2.5, t_end=2.0, critical_rate=critical)
    assert isinstance(explorer, InitialRateExplorer)
    assert explorer.widget is None
    assert len(explorer.figure.axes) == 2
    assert explorer.simulation["omega"][0] == 2.5
    # What a notebook shows in its place: the figure as a PNG image.
    assert explorer.image().data.startswith(b"\x89PNG")


@pytest.mark.parametrize(
    "kwargs, match",
    [({"value": 20.0}, "outside"), ({"rate_range": (5.0, 1.0)}, "lowest < highest"), ({"t_end": 0.0}, "positive")],
)
def test_explorer_refuses_bad_settings(pendulum, kwargs, match):
    rhs, _ = pendulum
    with pytest.raises(ValueError, match=match):
        explore_initial_rate(rhs, LENGTH, use_widgets=False, **kwargs)
