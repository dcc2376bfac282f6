"""Properties that must hold for any uniform beam pendulum, checked on random beams with hypothesis."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from eom_course import exact
from eom_course.bodies import beam_inertia_about_end, beam_mass
from eom_course.eom import derive_eom
from eom_course.models import rigid_pendulum
from eom_course.numeric import make_function, make_rhs
from eom_course.simulate import simulate

#: simulate()'s docstring: with its default tolerances the total energy stays
#: within this fraction of the initial kinetic energy over a run of up to 10 s.
ENERGY_TOLERANCE = 1e-8
MARGIN = 0.02  # initial rates 2 % below and above the critical rate

beams = st.fixed_dictionaries(
    {
        "length": st.floats(0.2, 2.0),  # m
        "width": st.floats(0.01, 0.2),  # m, in the plane of swing
        "thickness": st.floats(0.001, 0.02),  # m
        "density": st.floats(1000.0, 20000.0),  # kg/m^3, from plastics to tungsten
        "g": st.floats(1.0, 25.0),  # m/s^2, from the Moon (1.62) to Jupiter (24.8)
    }
)


@pytest.fixture(scope="module")
def pendulum():
    model = rigid_pendulum()
    return model, derive_eom(model)


def _over_the_top(t, y):
    return y[0] - np.pi


_over_the_top.terminal = True
_over_the_top.direction = 1


def _turns_back(t, y):
    return y[1]


_turns_back.terminal = True
_turns_back.direction = -1


def _setup(pendulum, beam):
    model, eom = pendulum
    mass = beam_mass(beam["length"], beam["width"], beam["thickness"], beam["density"])
    inertia = beam_inertia_about_end(mass, beam["length"], beam["width"])
    values = {"m": mass, "L": beam["length"], "w": beam["width"], "g": beam["g"]}
    omega_n = exact.natural_frequency(mass, beam["g"], beam["length"], inertia)
    return model, make_rhs(eom, values), values, omega_n


def _goes_over_the_top(rhs, omega0: float, omega_n: float) -> bool:
    # Stop at whichever comes first: the top (theta = pi) or the turning point (rate = 0).
    span = (0.0, 20 * exact.period(0.0, omega_n))
    sim = simulate(rhs, span, [0.0, omega0], events=[_over_the_top, _turns_back], n_points=2)
    assert sim.status == 1, f"neither event happened: {sim.message}"
    return sim.t_events[0].size > 0


@settings(max_examples=25, deadline=None)
@given(beam=beams)
def test_energy_critical_rate_separates_swinging_from_rotating(pendulum, beam):
    _, rhs, _, omega_n = _setup(pendulum, beam)
    omega_c = 2 * omega_n
    assert not _goes_over_the_top(rhs, (1 - MARGIN) * omega_c, omega_n), "2 % below the critical rate went over"
    assert _goes_over_the_top(rhs, (1 + MARGIN) * omega_c, omega_n), "2 % above the critical rate swung back"


@settings(max_examples=25, deadline=None)
@given(beam=beams, side=st.sampled_from([1 - MARGIN, 1 + MARGIN]))
def test_energy_is_conserved_to_the_documented_tolerance(pendulum, beam, side):
    model, rhs, values, omega_n = _setup(pendulum, beam)
    omega0 = side * 2 * omega_n
    # up to 10 s, and no more than five swings or revolutions: the error grows with the angle turned
    t_end = min(10.0, 5 * exact.period(omega0, omega_n))
    sim = simulate(rhs, (0.0, t_end), [0.0, omega0], n_points=401)
    energy = make_function(model.total_energy, model.states, values)(sim.y)
    kinetic0 = make_function(model.kinetic_energy, model.states, values)(sim.y[:, 0])
    assert np.ptp(energy) / kinetic0 < ENERGY_TOLERANCE
