"""Ready-built models: the rigid beam pendulum and an n-link chain of beams.

A :class:`MechanicalModel` gathers what steps 2 to 6 of the workflow produce:
the inertial frame, generalized coordinates and speeds, kinematic differential
equations, bodies and loads. :func:`eom_course.eom.derive_eom` turns it into
equations of motion (step 7).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sm
import sympy.physics.mechanics as me

from ._checks import check_identifier, check_positive
from ._types import Scalar
from .bodies import uniform_beam
from .frames import PlanarLink, planar_link


@dataclass(frozen=True)
class MechanicalModel:
    """A multibody model ready for Kane's or Lagrange's method.

    Attributes
    ----------
    frame : the inertial (Newtonian) reference frame ``N``.
    q, u : generalized coordinates and speeds, tuples of dynamic symbols.
    kd_eqs : kinematic differential equations, expressions equal to zero
        (``u_i - q_i'`` for the models here).
    bodies : rigid bodies and particles.
    loads : forces and torques (:class:`~sympy.physics.mechanics.Force`, ...).
    potential_energy : gravitational potential energy in J (zero at the pivot height).
    parameters : the constant symbols, in a fixed order.
    links : the planar links that make up the model, pivot first.
    """

    frame: me.ReferenceFrame
    q: tuple
    u: tuple
    kd_eqs: tuple
    bodies: tuple
    loads: tuple
    potential_energy: sm.Expr
    parameters: tuple
    links: tuple[PlanarLink, ...] = field(default=())

    @property
    def states(self) -> tuple:
        """The state vector ``(q..., u...)`` of the first-order EOM."""
        return tuple(self.q) + tuple(self.u)

    @property
    def kinetic_energy(self) -> sm.Expr:
        """Total kinetic energy in J, summed over the bodies in ``frame``."""
        return me.kinetic_energy(self.frame, *self.bodies)

    @property
    def total_energy(self) -> sm.Expr:
        """Kinetic plus potential energy in J; constant along any motion of a conservative model."""
        return self.kinetic_energy + self.potential_energy


def rigid_pendulum(
    m: Scalar | None = None,
    L: Scalar | None = None,
    w: Scalar | None = None,
    g: Scalar | None = None,
    *,
    angle_name: str = "theta",
    rate_name: str = "omega",
) -> MechanicalModel:
    """The course's worked example: a uniform beam swinging about one end.

    The beam has mass ``m`` (kg), length ``L`` (m) and width ``w`` (m, in the
    plane of swing), and turns about a pivot ``O`` at one end under gravity
    ``g`` (m/s^2) acting along ``-N.y``. The angle from the downward vertical
    is ``theta`` and its rate ``omega``. Any of ``m, L, w, g`` may be given as a
    number or an expression; by default each is a positive symbol.
    """
    check_identifier("angle_name", angle_name)
    check_identifier("rate_name", rate_name)
    if angle_name == rate_name:
        raise ValueError(f"angle_name and rate_name must differ, both are {angle_name!r}.")
    m = sm.Symbol("m", positive=True) if m is None else sm.sympify(m)
    L = sm.Symbol("L", positive=True) if L is None else sm.sympify(L)
    w = sm.Symbol("w", positive=True) if w is None else sm.sympify(w)
    g = sm.Symbol("g", positive=True) if g is None else sm.sympify(g)
    # Mass, length and width are checked where the beam is built; g only here.
    check_positive("g", g)
    theta, omega = me.dynamicsymbols(f"{angle_name} {rate_name}")
    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    link = planar_link("beam", N, O, theta, omega, L, frame_name="B")
    beam = uniform_beam("beam", link.frame, link.masscenter, m, L, w)
    gravity = me.Force(link.masscenter, -m * g * N.y)
    potential = m * g * link.masscenter.pos_from(O).dot(N.y)
    parameters = tuple(s for s in (m, L, w, g) if isinstance(s, sm.Symbol))
    return MechanicalModel(
        frame=N,
        q=(theta,),
        u=(omega,),
        kd_eqs=(omega - theta.diff(me.dynamicsymbols._t),),
        bodies=(beam,),
        loads=(gravity,),
        potential_energy=potential,
        parameters=parameters,
        links=(link,),
    )


def n_link_pendulum(n: int) -> MechanicalModel:
    """A chain of ``n`` identical uniform beams, each pinned to the tip of the one before.

    Every beam has mass ``m``, length ``L`` and width ``w``; the first hangs
    from a fixed pivot. Coordinates ``q0 ... q(n-1)`` are absolute angles from
    the downward vertical (rad), speeds ``u0 ... u(n-1)`` their rates (rad/s).
    ``n = 1`` is the rigid pendulum with other names.
    """
    if not isinstance(n, int) or isinstance(n, bool) or n < 1:
        raise ValueError(f"n must be a whole number of links, 1 or more; got {n!r}.")
    m, L, w, g = sm.symbols("m L w g", positive=True)
    q = me.dynamicsymbols(f"q0:{n}")
    u = me.dynamicsymbols(f"u0:{n}")
    t = me.dynamicsymbols._t
    N = me.ReferenceFrame("N")
    pivot = me.Point("O")
    pivot.set_vel(N, 0)
    origin = pivot
    links, bodies, loads = [], [], []
    potential = sm.S.Zero
    for i in range(n):
        link = planar_link(f"link{i}", N, pivot, q[i], u[i], L, frame_name=f"B{i}")
        links.append(link)
        bodies.append(uniform_beam(f"link{i}", link.frame, link.masscenter, m, L, w))
        loads.append(me.Force(link.masscenter, -m * g * N.y))
        potential += m * g * link.masscenter.pos_from(origin).dot(N.y)
        pivot = link.tip
    return MechanicalModel(
        frame=N,
        q=tuple(q),
        u=tuple(u),
        kd_eqs=tuple(ui - qi.diff(t) for qi, ui in zip(q, u)),
        bodies=tuple(bodies),
        loads=tuple(loads),
        potential_energy=potential,
        parameters=(m, L, w, g),
        links=tuple(links),
    )
