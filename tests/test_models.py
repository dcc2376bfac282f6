import sympy as sm
import sympy.physics.mechanics as me

from eom_course.models import n_link_pendulum, rigid_pendulum


def test_rigid_pendulum_energy_expressions():
    model = rigid_pendulum()
    m, L, w, g = model.parameters
    theta, omega = model.states
    J = m * (L**2 + w**2) / 12 + m * (L / 2) ** 2
    assert sm.simplify(model.kinetic_energy - J * omega**2 / 2) == 0
    assert sm.simplify(model.potential_energy + m * g * L / 2 * sm.cos(theta)) == 0


def test_rigid_pendulum_accepts_numbers():
    model = rigid_pendulum(m=2, L=1, w=1, g=10)
    assert model.parameters == ()
    assert sm.simplify(model.kinetic_energy - sm.Rational(5, 12) * model.u[0] ** 2) == 0


def test_n_link_of_one_is_the_rigid_pendulum():
    one = n_link_pendulum(1)
    ref = rigid_pendulum()
    swap = dict(zip(one.states, ref.states))
    assert sm.simplify(me.msubs(one.total_energy, swap) - ref.total_energy) == 0


def test_n_link_potential_energy_of_hanging_chain():
    model = n_link_pendulum(3)
    m, L, _, g = model.parameters
    hanging = {q: 0 for q in model.q}
    # centres at depths L/2, 3L/2, 5L/2
    assert sm.simplify(me.msubs(model.potential_energy, hanging) + m * g * L * sm.Rational(9, 2)) == 0
    assert len(model.bodies) == len(model.loads) == 3
