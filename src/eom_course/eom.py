"""Equations of motion by Kane's or Lagrange's method, in first-order form (step 7).

Both methods return the same object, :class:`FirstOrderEOM`: the full mass
matrix ``M(x)`` and forcing vector ``f(x)`` of ``M(x) x' = f(x)`` with the
state ``x = (q, u)``. That is the form a numerical solver needs.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sm
import sympy.physics.mechanics as me

from ._checks import check_choice, check_dynamic_symbols, check_instance
from .models import MechanicalModel

METHODS = ("kane", "lagrange")


@dataclass(frozen=True)
class FirstOrderEOM:
    """First-order equations of motion ``mass_matrix * d(states)/dt = forcing``.

    Attributes
    ----------
    states : the state vector ``(q..., u...)``, dynamic symbols; length ``n``.
    mass_matrix : ``n x n`` sympy Matrix, the full mass matrix (kinematic rows first).
    forcing : ``n x 1`` sympy Matrix, the full forcing vector.
    method : ``"kane"`` or ``"lagrange"``, the method that produced it.
    """

    states: tuple
    mass_matrix: sm.Matrix
    forcing: sm.Matrix
    method: str

    def __post_init__(self) -> None:
        # Refuse equations that are not first order in the states: a solver could not use them.
        states = check_dynamic_symbols("states", self.states)
        object.__setattr__(self, "states", states)
        for label in ("mass_matrix", "forcing"):
            value = getattr(self, label)
            if not isinstance(value, sm.MatrixBase):
                try:
                    value = sm.Matrix(value)
                except (TypeError, ValueError, sm.SympifyError):
                    raise TypeError(f"{label} must be a sympy Matrix, got {type(value).__name__}.") from None
                object.__setattr__(self, label, value)
        n = len(states)
        if self.mass_matrix.shape != (n, n) or self.forcing.shape != (n, 1):
            raise ValueError(
                f"The EOM has {n} states but a {self.mass_matrix.shape} mass matrix and a {self.forcing.shape} "
                f"forcing vector; expected ({n}, {n}) and ({n}, 1), so that mass_matrix * d(states)/dt = forcing."
            )
        derivatives = self.mass_matrix.atoms(sm.Derivative) | self.forcing.atoms(sm.Derivative)
        if derivatives:
            raise ValueError(
                "The EOM is not in first-order form: it still contains "
                + ", ".join(sorted(map(str, derivatives)))
                + ". Replace each derivative of a coordinate by its speed (e.g. theta' -> omega) "
                "and move the accelerations into mass_matrix * d(states)/dt."
            )
        others = me.find_dynamicsymbols(self.mass_matrix) | me.find_dynamicsymbols(self.forcing)
        others -= set(states)
        if others:
            raise ValueError(
                "The EOM depends on " + ", ".join(sorted(map(str, others))) + ", which "
                f"{'is' if len(others) == 1 else 'are'} not among the states {states}; "
                "add them to the states or give them a value."
            )
        if not isinstance(self.method, str):
            raise TypeError(f"method must be a string naming how the EOM was derived, got {self.method!r}.")

    @property
    def n_states(self) -> int:
        return len(self.states)

    @property
    def parameters(self) -> tuple[sm.Symbol, ...]:
        """Constant symbols the equations depend on, sorted by name."""
        t = me.dynamicsymbols._t
        free = (self.mass_matrix.free_symbols | self.forcing.free_symbols) - {t}
        return tuple(sorted(free, key=str))

    def explicit(self, simplify: bool = True) -> sm.Matrix:
        """``d(states)/dt`` solved symbolically, ``M^-1 f`` (``n x 1``).

        Cheap for a few degrees of freedom; for larger systems prefer the
        numerical solve that :func:`eom_course.numeric.make_rhs` does.
        """
        try:
            rhs = self.mass_matrix.LUsolve(self.forcing)
        except ValueError as exc:  # sympy reports a singular matrix as ValueError
            raise ValueError(
                f"The mass matrix is singular ({exc}); the EOM cannot be solved for d(states)/dt. "
                "Check that every body has mass and inertia and the speeds are independent."
            ) from None
        return sm.simplify(rhs) if simplify else rhs


def derive_eom(model: MechanicalModel, method: str = "kane") -> FirstOrderEOM:
    """Derive the equations of motion of ``model`` by Kane's or Lagrange's method.

    Parameters
    ----------
    model : the frames, coordinates, bodies and loads (steps 2 to 6).
    method : ``"kane"`` (:class:`~sympy.physics.mechanics.KanesMethod`) or
        ``"lagrange"`` (:class:`~sympy.physics.mechanics.LagrangesMethod`).

    Lagrange's method works with ``q'`` rather than ``u``; its result is written
    in the model's speeds ``u``, which needs kinematic equations of the form
    ``u_i = q_i'`` (those of every model in :mod:`eom_course.models`).
    """
    method = check_choice("method", method, METHODS)
    check_instance("model", model, MechanicalModel, "Build one with eom_course.models, e.g. rigid_pendulum().")
    check_dynamic_symbols("model.q", model.q)
    check_dynamic_symbols("model.u", model.u)
    if not model.bodies:
        raise ValueError("The model has no bodies; add at least one RigidBody or Particle with mass.")
    if len(model.q) != len(model.u) or len(model.kd_eqs) != len(model.q):
        raise ValueError(
            f"The model has {len(model.q)} coordinates, {len(model.u)} speeds and "
            f"{len(model.kd_eqs)} kinematic equations; these numbers must be equal."
        )
    if method == "kane":
        kane = me.KanesMethod(model.frame, q_ind=list(model.q), u_ind=list(model.u), kd_eqs=list(model.kd_eqs))
        kane.kanes_equations(list(model.bodies), list(model.loads))
        return FirstOrderEOM(model.states, kane.mass_matrix_full, kane.forcing_full, "kane")

    t = me.dynamicsymbols._t
    qdots = [qi.diff(t) for qi in model.q]
    solved = sm.solve(list(model.kd_eqs), qdots, dict=True)
    if len(solved) != 1 or any(sm.simplify(solved[0][qd] - ui) != 0 for qd, ui in zip(qdots, model.u)):
        raise ValueError(
            "Lagrange's method here needs kinematic equations u_i = q_i' "
            f"(got {list(model.kd_eqs)}); use method='kane' for other choices of speeds."
        )
    # The model's kinematics are written with the speeds u; Lagrange's method
    # differentiates with respect to q'. Since u = q' here, rewrite both the
    # Lagrangian and the loads in q' before handing them over.
    to_qdots = dict(zip(model.u, qdots))
    lagrangian = me.msubs(me.Lagrangian(model.frame, *model.bodies), to_qdots)
    loads = [_load_in_qdots(load, model.frame, to_qdots) for load in model.loads]
    lagrange = me.LagrangesMethod(lagrangian, list(model.q), forcelist=loads, frame=model.frame)
    lagrange.form_lagranges_equations()
    to_speeds = dict(zip(qdots, model.u))
    mass = me.msubs(lagrange.mass_matrix_full, to_speeds)
    forcing = me.msubs(lagrange.forcing_full, to_speeds)
    return FirstOrderEOM(model.states, mass, forcing, "lagrange")


def _load_in_qdots(load, frame: me.ReferenceFrame, to_qdots: dict):
    """A copy of ``load`` whose point (or frame) moves with velocities written in q'."""
    where, vector = load
    vector = me.msubs(vector, to_qdots)
    if isinstance(where, me.Point):
        proxy = me.Point(f"{where.name}_qdot")
        proxy.set_vel(frame, me.msubs(where.vel(frame), to_qdots))
        return me.Force(proxy, vector)
    proxy = me.ReferenceFrame(f"{where.name}_qdot")
    proxy.set_ang_vel(frame, me.msubs(where.ang_vel_in(frame), to_qdots))
    return me.Torque(proxy, vector)
