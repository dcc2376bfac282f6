import numpy as np
import pytest
import sympy as sm

from eom_course.eom import derive_eom
from eom_course.models import n_link_pendulum, rigid_pendulum
from eom_course.numeric import make_function, make_rhs, state_names

VALUES = {"m": 2.7, "L": 1.0, "w": 0.1, "g": 9.81}
J = 2.7 * (1.01 / 12 + 0.25)


@pytest.fixture(scope="module")
def pendulum():
    model = rigid_pendulum()
    return model, derive_eom(model)


def test_rhs_of_pendulum_matches_hand_formula(pendulum):
    _, eom = pendulum
    rhs = make_rhs(eom, VALUES)
    y = np.array([0.4, -1.5])
    expected = [-1.5, -2.7 * 9.81 * 0.5 * np.sin(0.4) / J]
    np.testing.assert_allclose(rhs(0.0, y), expected, rtol=1e-14)
    assert rhs.names == ("theta", "omega")


def test_rhs_is_vectorised_over_cases_and_parameter_arrays(pendulum):
    _, eom = pendulum
    g = np.array([9.81, 1.62, 24.79])
    rhs = make_rhs(eom, {**VALUES, "g": g})
    y = np.array([[0.1, 0.2, 0.3], [1.0, 2.0, 3.0]])
    out = rhs(0.0, y)
    assert out.shape == (2, 3)
    np.testing.assert_allclose(out[1], -2.7 * g * 0.5 * np.sin(y[0]) / J, rtol=1e-14)
    assert rhs.n_cases == 3


def test_non_diagonal_mass_matrix_is_solved_per_case():
    model = n_link_pendulum(2)
    eom = derive_eom(model)
    rhs = make_rhs(eom, VALUES)
    y = np.array([[0.3, -0.2], [-0.7, 0.5], [1.1, 0.0], [0.4, -2.0]])
    batch = rhs(0.0, y)
    for k in range(2):
        np.testing.assert_allclose(batch[:, k], rhs(0.0, y[:, k]), rtol=1e-13)
    # compare with the symbolic solution at case 0
    point = dict(zip(model.states, y[:, 0]))
    point.update({s: VALUES[str(s)] for s in model.parameters})
    exact = sm.Matrix(eom.mass_matrix.subs(point)).LUsolve(sm.Matrix(eom.forcing.subs(point)))
    np.testing.assert_allclose(batch[:, 0], np.array(exact, dtype=float).ravel(), rtol=1e-12)


def test_make_function_energy_along_states(pendulum):
    model, _ = pendulum
    energy = make_function(model.total_energy, model.states, VALUES)
    y = np.array([[0.0, np.pi], [1.0, 0.0]])
    np.testing.assert_allclose(energy(y), [J / 2 - 2.7 * 9.81 / 2, 2.7 * 9.81 / 2], rtol=1e-14)
    pair = make_function([model.kinetic_energy, model.potential_energy], model.states, VALUES)
    assert pair(y).shape == (2, 2)


def test_missing_parameter_is_named(pendulum):
    _, eom = pendulum
    with pytest.raises(ValueError, match=r"symbol\(s\) g, w"):
        make_rhs(eom, {"m": 1.0, "L": 1.0})


def test_state_names():
    model = n_link_pendulum(2)
    assert state_names(model.states) == ("q0", "q1", "u0", "u1")
