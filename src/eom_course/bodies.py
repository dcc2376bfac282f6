"""Bodies: mass and inertia of a uniform rectangular beam (step 5).

The beam is a rectangular bar of length ``L`` (along the link), width ``w``
(in the plane of swing) and thickness ``t`` (normal to that plane). Values may
be numbers in SI units or sympy expressions.
"""

from __future__ import annotations

import sympy as sm
import sympy.physics.mechanics as me

from ._checks import check_instance, check_name, check_positive
from ._types import Scalar

#: Density of aluminium in kg/m^3 (a typical wrought alloy such as 6061 is 2700).
ALUMINIUM_DENSITY = 2700.0


def beam_mass(length: Scalar, width: Scalar, thickness: Scalar, density: Scalar = ALUMINIUM_DENSITY) -> Scalar:
    """Mass in kg of a uniform rectangular beam: ``density * length * width * thickness``.

    Parameters are in m and kg/m^3; each may be a number or a sympy expression.
    """
    for name, value in (("length", length), ("width", width), ("thickness", thickness), ("density", density)):
        check_positive(name, value)
    return density * length * width * thickness


def beam_inertia_about_centre(mass: Scalar, length: Scalar, width: Scalar) -> Scalar:
    """Moment of inertia in kg m^2 of a uniform beam about the axis through its centre
    normal to the ``length`` x ``width`` face: ``mass * (length**2 + width**2) / 12``.
    """
    for name, value in (("mass", mass), ("length", length), ("width", width)):
        check_positive(name, value)
    return mass * (length**2 + width**2) / 12


def beam_inertia_about_end(mass: Scalar, length: Scalar, width: Scalar) -> Scalar:
    """Moment of inertia in kg m^2 about a parallel axis through the middle of one end,
    by the parallel-axis theorem: ``I_centre + mass * (length / 2)**2``.
    """
    return beam_inertia_about_centre(mass, length, width) + mass * (length / 2) ** 2


def uniform_beam(
    name: str,
    frame: me.ReferenceFrame,
    masscenter: me.Point,
    mass: Scalar,
    length: Scalar,
    width: Scalar,
    thickness: Scalar = 0,
) -> me.RigidBody:
    """A :class:`~sympy.physics.mechanics.RigidBody` for a uniform rectangular beam.

    The beam's long axis is ``frame.y``, its width lies along ``frame.x`` and its
    thickness along ``frame.z`` (the axis of rotation in a planar model).
    ``thickness=0`` gives the thin-plate inertia, which is exact for
    rotation about ``frame.z``.
    """
    check_name("name", name)
    check_instance("frame", frame, me.ReferenceFrame, "Use the link's body-fixed frame (PlanarLink.frame).")
    check_instance("masscenter", masscenter, me.Point, "Use the link's centre of mass (PlanarLink.masscenter).")
    for label, value in (("mass", mass), ("length", length), ("width", width)):
        check_positive(label, value)
    if thickness != 0:
        check_positive("thickness", thickness)
    ixx = mass * (length**2 + thickness**2) / 12
    iyy = mass * (width**2 + thickness**2) / 12
    izz = beam_inertia_about_centre(mass, length, width)
    inertia = me.inertia(frame, ixx, iyy, izz)
    return me.RigidBody(name, masscenter, frame, sm.sympify(mass), (inertia, masscenter))
