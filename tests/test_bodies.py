import pytest
import sympy as sm
import sympy.physics.mechanics as me

from eom_course.bodies import (
    ALUMINIUM_DENSITY,
    beam_inertia_about_centre,
    beam_inertia_about_end,
    beam_mass,
    uniform_beam,
)


def test_course_beam_mass_and_inertia():
    m = beam_mass(1.0, 0.1, 0.01)
    assert m == pytest.approx(2.7)
    assert beam_inertia_about_centre(m, 1.0, 0.1) == pytest.approx(2.7 * 1.01 / 12)
    assert beam_inertia_about_end(m, 1.0, 0.1) == pytest.approx(2.7 * (1.01 / 12 + 0.25))


def test_density_default_is_aluminium():
    assert beam_mass(2, 3, 5) == pytest.approx(30 * ALUMINIUM_DENSITY)


def test_inertia_about_end_is_parallel_axis_shift_symbolically():
    m, L, w = sm.symbols("m L w", positive=True)
    assert sm.simplify(beam_inertia_about_end(m, L, w) - (m * L**2 / 3 + m * w**2 / 12)) == 0


def test_uniform_beam_inertia_dyadic_principal_axes():
    m, L, w, th = sm.symbols("m L w t", positive=True)
    B = me.ReferenceFrame("B")
    G = me.Point("G")
    body = uniform_beam("beam", B, G, m, L, w, th)
    I = body.central_inertia
    assert sm.simplify(I.dot(B.z).dot(B.z) - m * (L**2 + w**2) / 12) == 0
    assert sm.simplify(I.dot(B.y).dot(B.y) - m * (w**2 + th**2) / 12) == 0
    assert sm.simplify(I.dot(B.x).dot(B.x) - m * (L**2 + th**2) / 12) == 0
    assert I.dot(B.x).dot(B.y) == 0
