import sympy as sm
import sympy.physics.mechanics as me

from eom_course.frames import link_frame, planar_link

t = me.dynamicsymbols._t


def test_link_frame_rotates_about_parent_z():
    q = me.dynamicsymbols("q")
    N = me.ReferenceFrame("N")
    B = link_frame("B", N, q)
    expected = sm.Matrix([[sm.cos(q), -sm.sin(q), 0], [sm.sin(q), sm.cos(q), 0], [0, 0, 1]])
    assert sm.simplify(N.dcm(B) - expected) == sm.zeros(3, 3)
    assert B.ang_vel_in(N) == q.diff(t) * N.z


def test_link_frame_uses_the_given_rate():
    q, u = me.dynamicsymbols("q u")
    N = me.ReferenceFrame("N")
    assert link_frame("B", N, q, u).ang_vel_in(N) == u * N.z


def test_planar_link_kinematics_match_differentiated_positions():
    q, u = me.dynamicsymbols("q u")
    L = sm.Symbol("L", positive=True)
    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    link = planar_link("b", N, O, q, u, L)
    for point, distance in ((link.masscenter, L / 2), (link.tip, L)):
        by_derivative = me.msubs(point.pos_from(O).dt(N), {q.diff(t): u})
        assert (by_derivative - point.vel(N)).simplify() == 0
        # v = r * u, perpendicular to the link; at q = 0 it points along +N.x
        assert sm.simplify(point.vel(N).dot(point.vel(N)) - (distance * u) ** 2) == 0
        assert me.msubs(point.vel(N).dot(N.x), {q: 0}) == distance * u
    # centripetal acceleration of G points from G back to the pivot
    a = link.masscenter.acc(N)
    assert sm.simplify(a.dot(link.frame.y) - L / 2 * u**2) == 0
    assert sm.simplify(a.dot(link.frame.x) - L / 2 * u.diff(t)) == 0


def test_chained_links_add_velocities():
    q1, q2, u1, u2 = me.dynamicsymbols("q1 q2 u1 u2")
    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    first = planar_link("a", N, O, q1, u1, 1)
    second = planar_link("b", N, first.tip, q2, u2, 1)
    at_rest_down = {q1: 0, q2: 0}
    assert me.msubs(second.tip.vel(N).dot(N.x), at_rest_down) == u1 + u2
