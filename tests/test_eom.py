import pytest
import sympy as sm
import sympy.physics.mechanics as me

from eom_course.eom import derive_eom
from eom_course.models import n_link_pendulum, rigid_pendulum


@pytest.mark.parametrize("method", ["kane", "lagrange", "Kane"])
def test_pendulum_eom_is_J_omega_dot_equals_gravity_moment(method):
    model = rigid_pendulum()
    m, L, w, g = model.parameters
    theta, omega = model.states
    eom = derive_eom(model, method)
    J = m * (L**2 + w**2) / 12 + m * (L / 2) ** 2
    rhs = eom.explicit()
    assert rhs[0] == omega
    assert sm.simplify(rhs[1] + m * g * L / 2 * sm.sin(theta) / J) == 0
    assert eom.parameters == (L, g, m, w)


def test_methods_agree_on_a_double_pendulum():
    model = n_link_pendulum(2)
    kane, lagrange = derive_eom(model, "kane"), derive_eom(model, "lagrange")
    # compare M^-1 f numerically at a generic state
    point = dict(zip(model.states, [0.3, -0.7, 1.1, 0.4]))
    point.update(dict(zip(model.parameters, [1.3, 0.8, 0.05, 9.81])))
    a = me.msubs(kane.mass_matrix, point).LUsolve(me.msubs(kane.forcing, point))
    b = me.msubs(lagrange.mass_matrix, point).LUsolve(me.msubs(lagrange.forcing, point))
    assert max(abs(float(x - y)) for x, y in zip(a, b)) < 1e-12


def test_lagrange_requires_speeds_equal_to_coordinate_rates():
    model = rigid_pendulum()
    theta, omega = model.states
    t = me.dynamicsymbols._t
    odd = type(model)(**{**model.__dict__, "kd_eqs": (omega - 2 * theta.diff(t),)})
    with pytest.raises(ValueError, match="u_i = q_i'"):
        derive_eom(odd, "lagrange")
    derive_eom(odd, "kane")  # Kane's method takes any kinematic equations
