import numpy as np
import pytest

from eom_course.eom import derive_eom
from eom_course.models import rigid_pendulum
from eom_course.numeric import make_function, make_rhs
from eom_course.simulate import simulate, sweep

VALUES = {"m": 2.7, "L": 1.0, "w": 0.1, "g": 9.81}


@pytest.fixture(scope="module")
def setup():
    model = rigid_pendulum()
    rhs = make_rhs(derive_eom(model), VALUES)
    return model, rhs


def test_simulate_returns_named_states_on_the_requested_grid(setup):
    _, rhs = setup
    sim = simulate(rhs, (0.0, 2.0), [0.0, 1.0], n_points=201)
    assert sim.t.shape == (201,) and sim.y.shape == (2, 201)
    assert sim.names == ("theta", "omega")
    np.testing.assert_array_equal(sim["omega"], sim.y[1])
    assert sim.status == 0 and sim.nfev > 0
    with pytest.raises(KeyError, match="theta"):
        sim["phi"]


def test_small_swing_is_harmonic(setup):
    _, rhs = setup
    wn = np.sqrt(2.7 * 9.81 * 0.5 / (2.7 * (1.01 / 12 + 0.25)))
    sim = simulate(rhs, (0.0, 3.0), [0.0, 1e-3])
    np.testing.assert_allclose(sim["theta"], 1e-3 / wn * np.sin(wn * sim.t), atol=1e-9)


def test_energy_is_conserved_at_default_tolerance(setup):
    model, rhs = setup
    sim = simulate(rhs, (0.0, 10.0), [0.0, 5.0])
    energy = make_function(model.total_energy, model.states, VALUES)(sim.y)
    kinetic0 = make_function(model.kinetic_energy, model.states, VALUES)(sim.y[:, 0])
    # the figure simulate()'s docstring promises for the default tolerances
    assert np.ptp(energy) / kinetic0 < 1e-8


def test_events_are_passed_through(setup):
    _, rhs = setup

    def top_of_swing(t, y):
        return y[1]

    top_of_swing.direction = -1
    sim = simulate(rhs, (0.0, 5.0), [0.0, 1.0], events=[top_of_swing])
    first = sim.t_events[0]
    assert first.size >= 2
    # quarter period of a ~1.65 s swing
    assert 0.40 < first[0] < 0.43


def test_sweep_shape_and_agreement_with_single_runs(setup):
    _, rhs = setup
    rates = np.array([1.0, 4.0, 9.0])
    y0s = np.column_stack([np.zeros(3), rates])
    result = sweep(rhs, (0.0, 3.0), y0s, n_points=301)
    assert result.y.shape == (3, 2, 301) and result.n_cases == 3
    assert result["theta"].shape == (3, 301)
    for i, rate in enumerate(rates):
        single = simulate(rhs, (0.0, 3.0), [0.0, rate], n_points=301)
        np.testing.assert_allclose(result.case(i).y, single.y, atol=1e-7)
