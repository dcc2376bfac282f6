"""Reference frames, points and kinematics of planar links (steps 3 and 4).

A planar link is a body that turns about the ``z`` axis of its parent frame.
Its body-fixed frame ``B`` is rotated by the link angle ``q`` about
``parent.z``; the link runs from its pivot along ``-B.y``, so that ``q = 0``
hangs straight down when ``parent.y`` points up.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sm
import sympy.physics.mechanics as me

from ._checks import check_instance, check_name, check_positive
from ._types import Scalar

HALF = sm.Rational(1, 2)


@dataclass(frozen=True)
class PlanarLink:
    """The frame and points of one planar link.

    Attributes
    ----------
    frame : body-fixed frame, rotated by ``angle`` about the parent's ``z``.
    pivot : the point the link turns about (its velocity is already set).
    masscenter : the link's centre of mass, ``com_fraction * length`` from the pivot.
    tip : the far end of the link, ``length`` from the pivot.
    angle, rate : the generalized coordinate (rad) and speed (rad/s), dynamic symbols.
    """

    frame: me.ReferenceFrame
    pivot: me.Point
    masscenter: me.Point
    tip: me.Point
    angle: sm.Expr
    rate: sm.Expr


def link_frame(name: str, parent: me.ReferenceFrame, angle: sm.Expr, rate: sm.Expr | None = None) -> me.ReferenceFrame:
    """A frame ``name`` rotated by ``angle`` (rad) about ``parent.z``.

    If ``rate`` is given, the angular velocity is set to ``rate * parent.z``
    (so that ``rate`` is the generalized speed); otherwise sympy keeps
    ``angle.diff(t) * parent.z``.
    """
    check_name("name", name)
    check_instance("parent", parent, me.ReferenceFrame, "Create it with sympy.physics.mechanics.ReferenceFrame('N').")
    frame = me.ReferenceFrame(name)
    frame.orient_axis(parent, parent.z, angle)
    if rate is not None:
        frame.set_ang_vel(parent, rate * parent.z)
    return frame


def planar_link(
    name: str,
    parent: me.ReferenceFrame,
    pivot: me.Point,
    angle: sm.Expr,
    rate: sm.Expr | None,
    length: Scalar,
    com_fraction: Scalar = HALF,
    frame_name: str | None = None,
) -> PlanarLink:
    """Build the frame and the points of a planar link hanging from ``pivot``.

    Parameters
    ----------
    name : prefix for the frame and point names.
    parent : the inertial frame ``N`` (velocities are taken in it).
    pivot : a point whose velocity in ``parent`` is already known.
    angle, rate : the link's angle from the downward vertical (rad) and its
        angular rate (rad/s) about ``parent.z``.
    length : pivot-to-tip length in m (number or symbol).
    com_fraction : where the centre of mass sits along the link, 0 (pivot) to 1 (tip).
    frame_name : name of the body-fixed frame, default ``f"{name}_frame"``; a
        short capital such as ``"B"`` prints its unit vectors as ``b_x, b_y, b_z``.

    Velocities of the centre of mass and the tip are found with the two-point
    theorem, ``v_P = v_O + omega x r_OP``, both points being fixed in the link.
    """
    check_name("name", name)
    check_instance("parent", parent, me.ReferenceFrame, "Create it with sympy.physics.mechanics.ReferenceFrame('N').")
    check_instance("pivot", pivot, me.Point, "Create it with sympy.physics.mechanics.Point('O').")
    try:
        pivot.vel(parent)
    except ValueError:
        raise ValueError(
            f"The velocity of the pivot {pivot.name} in {parent.name} is not known; "
            f"set it first, e.g. {pivot.name}.set_vel({parent.name}, 0) for a fixed pivot."
        ) from None
    check_positive("length", length)
    if sm.sympify(com_fraction).is_number and not 0 <= float(com_fraction) <= 1:
        raise ValueError(f"com_fraction must lie between 0 (pivot) and 1 (tip), got {com_fraction}.")
    frame = link_frame(frame_name or f"{name}_frame", parent, angle, rate)
    masscenter = pivot.locatenew(f"{name}_G", -com_fraction * length * frame.y)
    tip = pivot.locatenew(f"{name}_tip", -length * frame.y)
    masscenter.v2pt_theory(pivot, parent, frame)
    tip.v2pt_theory(pivot, parent, frame)
    return PlanarLink(frame, pivot, masscenter, tip, angle, rate)
