import numpy as np
import pytest
import sympy as sm
from scipy.integrate import quad

from eom_course import exact
from eom_course.bodies import beam_inertia_about_end, beam_mass
from eom_course.eom import derive_eom
from eom_course.models import rigid_pendulum
from eom_course.numeric import make_rhs
from eom_course.simulate import simulate

MASS = beam_mass(1.0, 0.1, 0.01)
J = beam_inertia_about_end(MASS, 1.0, 0.1)
VALUES = {"m": MASS, "L": 1.0, "w": 0.1, "g": 9.81}


@pytest.fixture(scope="module")
def rhs():
    return make_rhs(derive_eom(rigid_pendulum()), VALUES)


@pytest.fixture(scope="module")
def omega_n():
    return exact.natural_frequency(MASS, 9.81, 1.0, J)


def test_natural_frequency_and_critical_rate_of_the_beam(omega_n):
    # J = m (L^2 + w^2)/12 + m (L/2)^2, so omega_n^2 = g (L/2) / ((L^2 + w^2)/12 + L^2/4)
    assert omega_n == pytest.approx(np.sqrt(9.81 * 0.5 / (1.01 / 12 + 0.25)), rel=1e-14)
    omega_c = exact.critical_rate(MASS, 9.81, 1.0, J)
    assert omega_c == pytest.approx(2 * omega_n, rel=1e-15)
    assert round(omega_c, 2) == 7.66
    # the seeds' 7.65: g = 9.8, truncated
    assert int(100 * exact.critical_rate(MASS, 9.8, 1.0, J)) / 100 == 7.65


def test_critical_rate_is_symbolic_for_symbols():
    m, g, L, J_ = sm.symbols("m g L J", positive=True)
    result = exact.critical_rate(m, g, L, J_)
    assert sm.simplify(result**2 - 2 * m * g * L / J_) == 0


def test_arrays_of_parameters_give_arrays():
    g = np.array([1.62, 9.81, 24.79])
    result = exact.natural_frequency(MASS, g, 1.0, J)
    assert result.shape == (3,)
    np.testing.assert_allclose(result**2 / g, MASS * 0.5 / J, rtol=1e-14)


def test_small_amplitude_limit_is_the_linear_period(omega_n):
    assert exact.period(0.0, omega_n) == pytest.approx(2 * np.pi / omega_n, rel=1e-15)
    # T = T0 (1 + A^2/16 + ...): the correction at 1e-3 rad of amplitude is ~6e-8
    amplitude = exact.amplitude(1e-3, omega_n)
    ratio = exact.period(1e-3, omega_n) * omega_n / (2 * np.pi)
    assert ratio - 1 == pytest.approx(amplitude**2 / 16, rel=1e-3)


def test_period_matches_quadrature_of_the_energy_equation(omega_n):
    # time = integral of d theta / theta'(theta), theta'^2 = omega0^2 - 4 omega_n^2 sin^2(theta/2)
    def quarter_swing(omega0):
        top = exact.amplitude(omega0, omega_n)
        # substitute sin(theta/2) = k sin(phi) to remove the end singularity
        k = omega0 / (2 * omega_n)
        return quad(lambda phi: 1 / (omega_n * np.sqrt(1 - k**2 * np.sin(phi) ** 2)), 0, np.pi / 2)[0], top

    for omega0 in (1.0, 5.0, 7.5):
        quarter, _ = quarter_swing(omega0)
        assert exact.period(omega0, omega_n) == pytest.approx(4 * quarter, rel=1e-12)
    for omega0 in (8.0, 10.0, 20.0):
        revolution = quad(
            lambda th, w0=omega0: 1 / np.sqrt(w0**2 - 4 * omega_n**2 * np.sin(th / 2) ** 2), 0, 2 * np.pi, epsabs=0
        )[0]
        assert exact.period(omega0, omega_n) == pytest.approx(revolution, rel=1e-12)


def test_separatrix_has_infinite_period_and_reaches_pi(omega_n):
    omega_c = 2 * omega_n
    assert exact.period(omega_c, omega_n) == np.inf
    assert exact.amplitude(omega_c, omega_n) == pytest.approx(np.pi)
    theta = exact.angle(np.array([0.0, 1.0, 20.0]), omega_c, omega_n)
    np.testing.assert_allclose(theta, 2 * np.arcsin(np.tanh(omega_n * np.array([0.0, 1.0, 20.0]))), atol=1e-9)
    # the period grows without bound on either side of the separatrix
    near = exact.period(omega_c * np.array([1 - 1e-6, 1 + 1e-6]), omega_n)
    assert np.all(near > 2 * exact.period(0.0, omega_n))


@pytest.mark.parametrize("omega0", [1.0, 5.0, 7.6, 7.7, 9.0, -3.0, -9.0])
def test_motion_matches_a_tight_simulation(rhs, omega_n, omega0):
    sim = simulate(rhs, (0.0, 6.0), [0.0, omega0], n_points=601)
    theta, rate = exact.motion(sim.t, omega0, omega_n)
    # near the separatrix the motion is sensitive to the rate, so allow a little more there
    tol = 1e-7 if abs(abs(omega0) - 2 * omega_n) < 0.1 else 5e-9
    np.testing.assert_allclose(theta, sim["theta"], atol=tol)
    np.testing.assert_allclose(rate, sim["omega"], atol=10 * tol)


def test_measured_period_matches_exact(rhs, omega_n):
    def return_to_bottom(t, y):
        # sin(theta - 1e-3) rises through zero once per swing and once per revolution
        return np.sin(y[0] - 1e-3)

    return_to_bottom.direction = 1
    for omega0 in (2.0, 7.0, 8.5):
        sim = simulate(rhs, (0.0, 8.0), [0.0, omega0], events=[return_to_bottom])
        measured = np.diff(sim.t_events[0])
        assert measured.size >= 1
        np.testing.assert_allclose(measured, exact.period(omega0, omega_n), rtol=1e-8)


def test_shapes_are_cases_by_times(omega_n):
    t = np.linspace(0.0, 1.0, 11)
    theta, rate = exact.motion(t, np.array([1.0, 9.0, 0.0]), omega_n)
    assert theta.shape == rate.shape == (3, 11)
    assert exact.angle(t, 2.0, omega_n).shape == (11,)
    assert exact.angle(0.5, 2.0, omega_n).shape == ()
    assert np.all(theta[2] == 0) and np.all(rate[2] == 0)
    # one natural frequency per case
    per_case = exact.angle(t, np.array([1.0, 1.0]), np.array([omega_n, 2 * omega_n]))
    assert not np.allclose(per_case[0], per_case[1])
    assert exact.period(np.array([1.0, 9.0]), omega_n).shape == (2,)


def test_motion_is_odd_in_the_initial_rate(omega_n):
    t = np.linspace(0.0, 3.0, 31)
    for omega0 in (3.0, 9.0):
        np.testing.assert_allclose(exact.angle(t, -omega0, omega_n), -exact.angle(t, omega0, omega_n), atol=1e-15)
        assert exact.period(-omega0, omega_n) == exact.period(omega0, omega_n)


def test_rotation_turns_once_per_period(omega_n):
    omega0 = 9.0
    T = exact.period(omega0, omega_n)
    theta = exact.angle(np.array([T, 3 * T]), omega0, omega_n)
    np.testing.assert_allclose(theta, [2 * np.pi, 6 * np.pi], rtol=1e-12)


def test_period_from_amplitude_agrees_with_period(omega_n):
    for omega0 in (0.5, 4.0, 7.0):
        amplitude = exact.amplitude(omega0, omega_n)
        assert exact.period_from_amplitude(amplitude, omega_n) == pytest.approx(exact.period(omega0, omega_n))
