"""Every public helper refuses bad input with a message that names the problem and the fix."""

import dataclasses

import numpy as np
import pytest
import sympy as sm
import sympy.physics.mechanics as me

from eom_course import exact
from eom_course.analysis import amplitude, crossing_times, dominant_frequency, period_from_crossings, spectrum
from eom_course.bodies import beam_inertia_about_centre, beam_inertia_about_end, beam_mass, uniform_beam
from eom_course.eom import FirstOrderEOM, derive_eom
from eom_course.frames import link_frame, planar_link
from eom_course.models import n_link_pendulum, rigid_pendulum
from eom_course.numeric import make_function, make_rhs
from eom_course.simulate import simulate, sweep

VALUES = {"m": 2.7, "L": 1.0, "w": 0.1, "g": 9.81}
T = np.linspace(0.0, 10.0, 101)


@pytest.fixture(scope="module")
def model():
    return rigid_pendulum()


@pytest.fixture(scope="module")
def eom(model):
    return derive_eom(model)


@pytest.fixture(scope="module")
def rhs(eom):
    return make_rhs(eom, VALUES)


# --- bodies ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"length": 0.0}, ValueError, "length must be positive"),
        ({"width": -0.1}, ValueError, "width must be positive"),
        ({"thickness": np.nan}, ValueError, "thickness must be a finite number"),
        ({"density": -2700.0}, ValueError, "density must be positive.*SI units"),
        ({"density": np.inf}, ValueError, "density must be a finite number"),
        ({"length": "1 m"}, TypeError, "length must be a number"),
        ({"length": sm.Symbol("L", negative=True)}, ValueError, "declared non-positive"),
    ],
)
def test_beam_mass_refuses_bad_dimensions(kwargs, error, match):
    args = {"length": 1.0, "width": 0.1, "thickness": 0.01, "density": 2700.0, **kwargs}
    with pytest.raises(error, match=match):
        beam_mass(**args)


def test_beam_inertias_refuse_non_positive_values():
    with pytest.raises(ValueError, match=r"mass must be positive"):
        beam_inertia_about_centre(-1.0, 1.0, 0.1)
    with pytest.raises(ValueError, match=r"length must be positive"):
        beam_inertia_about_end(2.7, 0.0, 0.1)
    with pytest.raises(ValueError, match=r"width must be a finite number"):
        beam_inertia_about_end(2.7, 1.0, np.nan)


def test_uniform_beam_checks_its_arguments():
    N = me.ReferenceFrame("N")
    G = me.Point("G")
    with pytest.raises(TypeError, match=r"frame must be a ReferenceFrame"):
        uniform_beam("beam", "N", G, 2.7, 1.0, 0.1)
    with pytest.raises(TypeError, match=r"masscenter must be a Point"):
        uniform_beam("beam", N, (0, 0), 2.7, 1.0, 0.1)
    with pytest.raises(TypeError, match=r"name must be a non-empty string"):
        uniform_beam("", N, G, 2.7, 1.0, 0.1)
    with pytest.raises(ValueError, match=r"mass must be positive"):
        uniform_beam("beam", N, G, 0, 1.0, 0.1)
    with pytest.raises(ValueError, match=r"thickness must be positive"):
        uniform_beam("beam", N, G, 2.7, 1.0, 0.1, thickness=-0.01)


# --- frames ---------------------------------------------------------------------------------------


def test_link_frame_and_planar_link_check_their_arguments():
    N = me.ReferenceFrame("N")
    q, u = me.dynamicsymbols("q u")
    with pytest.raises(TypeError, match=r"parent must be a ReferenceFrame.*ReferenceFrame\(.N.\)"):
        link_frame("B", "N", q)
    with pytest.raises(TypeError, match=r"name must be a non-empty string"):
        link_frame(3, N, q)
    O = me.Point("O")
    with pytest.raises(ValueError, match=r"velocity of the pivot O in N is not known.*O.set_vel\(N, 0\)"):
        planar_link("link", N, O, q, u, 1.0)
    O.set_vel(N, 0)
    with pytest.raises(TypeError, match=r"pivot must be a Point"):
        planar_link("link", N, "O", q, u, 1.0)
    with pytest.raises(ValueError, match=r"length must be positive"):
        planar_link("link", N, O, q, u, -1.0)
    with pytest.raises(ValueError, match=r"com_fraction must lie between 0 .pivot. and 1 .tip."):
        planar_link("link", N, O, q, u, 1.0, com_fraction=1.5)


# --- models ---------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"L": -1.0}, ValueError, "length must be positive"),
        ({"m": 0.0}, ValueError, "mass must be positive"),
        ({"w": np.nan}, ValueError, "width must be a finite number"),
        ({"g": -9.81}, ValueError, "g must be positive"),
        ({"g": sm.Symbol("g", negative=True)}, ValueError, "g must be positive.*declared non-positive"),
        ({"angle_name": "theta phi"}, ValueError, "single symbol name"),
        ({"rate_name": ""}, ValueError, "single symbol name"),
        ({"angle_name": "a", "rate_name": "a"}, ValueError, "must differ"),
    ],
)
def test_rigid_pendulum_refuses_bad_values(kwargs, error, match):
    with pytest.raises(error, match=match):
        rigid_pendulum(**kwargs)


@pytest.mark.parametrize("n", [0, -2, 1.5, True, "2"])
def test_n_link_pendulum_needs_a_whole_number_of_links(n):
    with pytest.raises(ValueError, match=r"whole number of links"):
        n_link_pendulum(n)


# --- eom ------------------------------------------------------------------------------------------


def test_derive_eom_refuses_unknown_methods_and_non_models(model):
    with pytest.raises(ValueError, match=r"Unknown method 'newton'; choose one of 'kane', 'lagrange'"):
        derive_eom(model, "newton")
    with pytest.raises(TypeError, match=r"model must be a MechanicalModel.*rigid_pendulum"):
        derive_eom("pendulum")


def test_derive_eom_refuses_inconsistent_models(model):
    q1 = me.dynamicsymbols("q1")
    extra_q = dataclasses.replace(model, q=(*model.q, q1))
    with pytest.raises(ValueError, match=r"must be equal"):
        derive_eom(extra_q)
    with pytest.raises(ValueError, match=r"model.u is empty"):
        derive_eom(dataclasses.replace(model, u=()))
    with pytest.raises(TypeError, match=r"model.q must hold functions of time"):
        derive_eom(dataclasses.replace(model, q=(sm.Symbol("theta"),)))
    with pytest.raises(ValueError, match=r"no bodies"):
        derive_eom(dataclasses.replace(model, bodies=()))


def test_first_order_eom_must_be_first_order(eom):
    theta, omega = eom.states
    t = me.dynamicsymbols._t
    # forcing that still holds the angular acceleration theta''
    forcing = sm.Matrix([omega, -sm.sin(theta) - theta.diff(t, 2)])
    with pytest.raises(ValueError, match=r"not in first-order form.*Derivative\(theta\(t\), \(t, 2\)\)"):
        FirstOrderEOM(eom.states, eom.mass_matrix, forcing, "hand")
    # forcing written with theta' instead of the speed omega
    with pytest.raises(ValueError, match=r"Replace each derivative of a coordinate by its speed"):
        FirstOrderEOM(eom.states, eom.mass_matrix, sm.Matrix([theta.diff(t), -sm.sin(theta)]), "hand")


def test_first_order_eom_shapes_and_states(eom):
    with pytest.raises(ValueError, match=r"2 states but a \(1, 1\) mass matrix.*expected \(2, 2\) and \(2, 1\)"):
        FirstOrderEOM(eom.states, sm.Matrix([[1]]), eom.forcing, "hand")
    with pytest.raises(ValueError, match=r"\(1, 2\) forcing vector"):
        FirstOrderEOM(eom.states, eom.mass_matrix, eom.forcing.T, "hand")
    with pytest.raises(TypeError, match=r"states must hold functions of time"):
        FirstOrderEOM(sm.symbols("theta omega"), eom.mass_matrix, eom.forcing, "hand")
    with pytest.raises(ValueError, match=r"lists a symbol more than once"):
        FirstOrderEOM((eom.states[0], eom.states[0]), eom.mass_matrix, eom.forcing, "hand")
    with pytest.raises(TypeError, match=r"mass_matrix must be a sympy Matrix"):
        FirstOrderEOM(eom.states, object(), eom.forcing, "hand")


def test_first_order_eom_must_not_hide_other_functions_of_time(eom):
    torque = me.dynamicsymbols("T")
    forcing = eom.forcing + sm.Matrix([0, torque])
    with pytest.raises(ValueError, match=r"depends on T\(t\), which is not among the states"):
        FirstOrderEOM(eom.states, eom.mass_matrix, forcing, "hand")


def test_explicit_reports_a_singular_mass_matrix(eom):
    singular = FirstOrderEOM(eom.states, sm.zeros(2, 2), eom.forcing, "hand")
    with pytest.raises(ValueError, match=r"mass matrix is singular"):
        singular.explicit()


# --- numeric --------------------------------------------------------------------------------------


def test_make_rhs_names_the_missing_symbols(eom):
    with pytest.raises(ValueError, match=r"symbol\(s\) L, w\. Add them.*\{L: \.\.\., w: \.\.\.\}"):
        make_rhs(eom, {"m": 2.7, "g": 9.81})


@pytest.mark.parametrize(
    ("change", "error", "match"),
    [
        ({"g": np.nan}, ValueError, "the value of g contains non-finite values"),
        ({"m": np.inf}, ValueError, "the value of m contains non-finite values"),
        ({"L": -1.0}, ValueError, "L is declared positive, but its value -1.0 is not"),
        ({"m": 0.0}, ValueError, "m is declared positive"),
        ({"g": np.array([9.81, -1.62])}, ValueError, "g is declared positive"),
        ({"w": "ten cm"}, TypeError, "the value of w must be an array of numbers"),
        ({"w": sm.Symbol("x")}, ValueError, "The value of w must be a number, got the expression x"),
        ({"g": np.ones((2, 2))}, ValueError, "1-D array of cases"),
        ({"g": np.ones(2), "m": np.ones(3)}, ValueError, "same number of cases"),
    ],
)
def test_make_rhs_refuses_bad_parameter_values(eom, change, error, match):
    with pytest.raises(error, match=match):
        make_rhs(eom, {**VALUES, **change})


def test_make_rhs_refuses_what_is_not_an_eom(eom):
    with pytest.raises(TypeError, match=r"eom must be a FirstOrderEOM from derive_eom"):
        make_rhs(eom.forcing, VALUES)
    with pytest.raises(TypeError, match=r"Parameter values must be a mapping"):
        make_rhs(eom, [2.7, 1.0, 0.1, 9.81])


def test_rhs_refuses_a_state_of_the_wrong_shape(rhs):
    with pytest.raises(ValueError, match=r"y must have shape \(2,\) or \(2, k\).*got \(3,\)"):
        rhs(0.0, np.zeros(3))


def test_make_function_checks_expressions_states_and_values(model):
    with pytest.raises(ValueError, match=r"symbol\(s\) g\."):
        make_function(model.total_energy, model.states, {"m": 2.7, "L": 1.0, "w": 0.1})
    with pytest.raises(TypeError, match=r"states must hold functions of time"):
        make_function(model.total_energy, sm.symbols("theta omega"), VALUES)
    with pytest.raises(ValueError, match=r"states is empty"):
        make_function(model.total_energy, (), VALUES)
    velocity = model.links[0].masscenter.vel(model.frame)
    with pytest.raises(TypeError, match=r"got Vector.*v\.dot\(N\.x\)"):
        make_function(velocity, model.states, VALUES)
    with pytest.raises(ValueError, match=r"exprs is empty"):
        make_function([], model.states, VALUES)
    energy = make_function(model.total_energy, model.states, VALUES)
    with pytest.raises(ValueError, match=r"y must have 2 rows"):
        energy(np.zeros((3, 5)))


def test_make_function_refuses_derivatives_of_states(model):
    theta = model.q[0]
    with pytest.raises(ValueError, match=r"first-order form"):
        make_function(theta.diff(me.dynamicsymbols._t), model.states, VALUES)


# --- simulate -------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("t_span", "match"),
    [
        ((1.0, 0.0), r"t_span must run forwards with t1 > t0, got \(1.0, 0.0\)\. Swap the ends"),
        ((2.0, 2.0), "span of non-zero length"),
        ((0.0, np.inf), "t_span must be finite"),
        ((0.0,), r"t_span must be a pair \(t0, t1\)"),
        (10.0, r"t_span must be a pair \(t0, t1\)"),
    ],
)
def test_simulate_refuses_bad_time_spans(rhs, t_span, match):
    with pytest.raises(ValueError, match=match):
        simulate(rhs, t_span, [0.0, 1.0])


@pytest.mark.parametrize(
    ("y0", "error", "match"),
    [
        ([0.0, 1.0, 2.0], ValueError, r"y0 has 3 entries but the model has 2 states \('theta', 'omega'\)"),
        ([1.0], ValueError, "y0 has 1 entries.*one initial value per state"),
        ([0.0, np.nan], ValueError, r"y0 contains non-finite values \(NaN or inf\) at index \[1\]"),
        ([[0.0, 1.0]], ValueError, r"y0 must have 1 dimension\(s\)"),
        (["zero", 1.0], TypeError, "y0 must be an array of numbers"),
    ],
)
def test_simulate_refuses_bad_initial_states(rhs, y0, error, match):
    with pytest.raises(error, match=match):
        simulate(rhs, (0.0, 1.0), y0)


@pytest.mark.parametrize(
    ("kwargs", "error", "match"),
    [
        ({"method": "ode45"}, ValueError, "Unknown solver method 'ode45'; choose one of 'rk45'"),
        ({"rtol": 0.0}, ValueError, "rtol must be positive"),
        ({"atol": np.nan}, ValueError, "atol must be a finite number"),
        ({"rtol": "tight"}, TypeError, "rtol must be a number"),
        ({"n_points": 1}, ValueError, "n_points must be a whole number of at least 2"),
        ({"t_eval": [0.0, 5.0]}, ValueError, "t_eval must be increasing and lie within t_span"),
        ({"t_eval": [0.5, 0.2]}, ValueError, "t_eval must be increasing"),
        ({"max_step": -0.1}, ValueError, "max_step must be positive"),
        ({"events": [3.0]}, TypeError, "Each event must be a callable"),
        ({"names": ("theta",)}, ValueError, "names has 1 entries but the state has 2"),
    ],
)
def test_simulate_refuses_bad_options(rhs, kwargs, error, match):
    with pytest.raises(error, match=match):
        simulate(rhs, (0.0, 1.0), [0.0, 1.0], **kwargs)


def test_simulate_refuses_what_is_not_a_rhs(eom):
    with pytest.raises(TypeError, match=r"rhs must be a callable f.t, y., such as make_rhs"):
        simulate(eom, (0.0, 1.0), [0.0, 1.0])
    cases = make_rhs(eom, {**VALUES, "g": np.array([9.81, 1.62])})
    with pytest.raises(ValueError, match=r"integrate it with sweep"):
        simulate(cases, (0.0, 1.0), [0.0, 1.0])


def test_rhs_of_the_wrong_shape_or_with_nan_is_caught_before_solving():
    with pytest.raises(ValueError, match=r"must return dy/dt of the state's shape \(2,\), got shape \(3,\)"):
        simulate(lambda t, y: np.zeros(3), (0.0, 1.0), [0.0, 1.0])
    with pytest.raises(ValueError, match=r"non-finite values .NaN or inf. at the initial state"):
        simulate(lambda t, y: np.array([y[1], np.nan]), (0.0, 1.0), [0.0, 1.0])


def test_a_rhs_that_raises_is_reported_with_the_time():
    def breaks_later(t, y):
        if t > 0.5:
            raise ZeroDivisionError("division by zero in the model")
        return -y

    with pytest.raises(RuntimeError, match=r"right-hand side failed at t = 0\.5.*ZeroDivisionError: division by zero"):
        simulate(breaks_later, (0.0, 1.0), [1.0, 0.0])
    with pytest.raises(RuntimeError, match=r"failed at the initial state"):
        simulate(lambda t, y: 1 / 0, (0.0, 1.0), [1.0, 0.0])


def test_a_failing_solver_run_raises_with_the_solver_message():
    # y' = y^2 from y = 1 blows up at t = 1: the step size collapses before t = 2
    with pytest.raises(
        RuntimeError, match=r"solve_ivp failed at t = (0\.9\d*|1) s: Required step size is less than spacing"
    ):
        simulate(lambda t, y: y**2, (0.0, 2.0), [1.0])

    # a right-hand side that turns to NaN part-way
    def nan_after_half(t, y):
        return -y if t < 0.5 else np.full_like(y, np.nan)

    with pytest.raises(RuntimeError, match=r"solve_ivp failed.*NaN or inf"):
        simulate(nan_after_half, (0.0, 1.0), [1.0, 0.0])


def test_sweep_refuses_bad_cases(rhs, eom):
    with pytest.raises(ValueError, match=r"y0s must have shape \(n_cases, 2\)"):
        sweep(rhs, (0.0, 1.0), np.zeros((3, 3)))
    with pytest.raises(ValueError, match=r"y0s must have 2 dimension\(s\)"):
        sweep(rhs, (0.0, 1.0), [0.0, 1.0])
    with pytest.raises(ValueError, match=r"y0s holds no cases"):
        sweep(rhs, (0.0, 1.0), np.zeros((0, 2)))
    with pytest.raises(ValueError, match=r"y0s contains non-finite values"):
        sweep(rhs, (0.0, 1.0), [[0.0, np.inf]])
    with pytest.raises(ValueError, match=r"t_span must run forwards"):
        sweep(rhs, (1.0, 0.0), [[0.0, 1.0]])
    with pytest.raises(ValueError, match=r"Unknown solver method"):
        sweep(rhs, (0.0, 1.0), [[0.0, 1.0]], method="euler")
    cases = make_rhs(eom, {**VALUES, "g": np.array([9.81, 1.62])})
    with pytest.raises(ValueError, match=r"parameter arrays of 2 cases but y0s has 3 rows"):
        sweep(cases, (0.0, 1.0), np.zeros((3, 2)))
    with pytest.raises(RuntimeError, match=r"solve_ivp failed"):
        sweep(lambda t, y: y**2, (0.0, 2.0), [[1.0], [0.5]])


def test_results_refuse_unknown_states_and_cases(rhs):
    result = sweep(rhs, (0.0, 0.5), [[0.0, 1.0], [0.0, 2.0]], n_points=11)
    with pytest.raises(KeyError, match=r"No state named 'phi'; the states are \('theta', 'omega'\)"):
        result["phi"]
    with pytest.raises(IndexError, match=r"case must be a whole number from 0 to 1, got 2"):
        result.case(2)


# --- analysis -------------------------------------------------------------------------------------


def test_analysis_refuses_bad_records():
    x = np.sin(T)
    with pytest.raises(ValueError, match=r"x contains non-finite values"):
        amplitude([0.0, np.nan])
    with pytest.raises(ValueError, match=r"equally spaced"):
        spectrum(T**2, x)
    with pytest.raises(ValueError, match=r"at least 4 samples"):
        spectrum(T[:3], x[:3])
    with pytest.raises(ValueError, match=r"time axis last with 101 samples"):
        dominant_frequency(T, x[:50])
    with pytest.raises(ValueError, match=r"pad_factor must be a whole number"):
        spectrum(T, x, pad_factor=0)
    with pytest.raises(ValueError, match=r"Unknown window 'hanning-ish'.*'hann'"):
        spectrum(T, x, window="hanning-ish")


def test_crossings_and_periods_refuse_bad_arguments():
    x = np.sin(T)
    with pytest.raises(ValueError, match=r"direction must be \+1 \(upward\), -1 \(downward\) or 0"):
        crossing_times(T, x, direction=2)
    with pytest.raises(ValueError, match=r"level must be a finite number"):
        crossing_times(T, x, level=np.nan)
    with pytest.raises(ValueError, match=r"time axis last"):
        crossing_times(T, x[:-1])
    with pytest.raises(ValueError, match=r"times must be increasing"):
        period_from_crossings([3.0, 2.0, 1.0])
    with pytest.raises(ValueError, match=r"times must have 1 dimension\(s\)"):
        period_from_crossings([[1.0, 2.0]])


# --- exact ----------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("args", "kwargs", "error", "match"),
    [
        ((-2.7, 9.81, 1.0, 0.9), {}, ValueError, "m must be positive"),
        ((2.7, 9.81, 0.0, 0.9), {}, ValueError, "L must be positive"),
        ((2.7, 9.81, 1.0, np.nan), {}, ValueError, "J contains non-finite values"),
        ((2.7, "g", 1.0, 0.9), {}, TypeError, "g must be an array of numbers"),
        ((2.7, 9.81, 1.0, 0.9), {"com_fraction": 2.0}, ValueError, "com_fraction must lie between 0"),
        ((2.7, sm.Symbol("g", negative=True), 1.0, 0.9), {}, ValueError, "g must be positive"),
    ],
)
def test_natural_frequency_and_critical_rate_refuse_bad_values(args, kwargs, error, match):
    for helper in (exact.natural_frequency, exact.critical_rate):
        with pytest.raises(error, match=match):
            helper(*args, **kwargs)


def test_exact_solutions_refuse_bad_values():
    with pytest.raises(ValueError, match=r"omega_n must be positive \(rad/s\).*natural_frequency"):
        exact.period(1.0, 0.0)
    with pytest.raises(ValueError, match=r"omega0 contains non-finite values"):
        exact.period([1.0, np.nan], 3.8)
    with pytest.raises(ValueError, match=r"omega_n must be a number or have the shape of omega0 \(3,\)"):
        exact.period(np.ones(3), np.ones(2))
    with pytest.raises(ValueError, match=r"t contains non-finite values"):
        exact.motion([0.0, np.inf], 1.0, 3.8)
    with pytest.raises(ValueError, match=r"omega_n must be positive"):
        exact.angle(T, 1.0, -3.8)
    with pytest.raises(ValueError, match=r"omega0 contains non-finite"):
        exact.rate(T, np.inf, 3.8)
    with pytest.raises(ValueError, match=r"omega0 contains non-finite"):
        exact.amplitude(np.nan, 3.8)
    with pytest.raises(ValueError, match=r"theta_max must lie in \[0, pi\) rad.*balances upright"):
        exact.period_from_amplitude(np.pi, 3.8)
    with pytest.raises(ValueError, match=r"theta_max must lie in \[0, pi\)"):
        exact.period_from_amplitude(-0.1, 3.8)
    with pytest.raises(ValueError, match=r"omega_n must be positive"):
        exact.period_from_amplitude(0.5, 0.0)


# --- plotting and animation -------------------------------------------------


def test_unknown_colour_map_is_named():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from eom_course.plotting import colored_lines

    fig, ax = plt.subplots()
    x = np.tile(np.linspace(0, 1, 5), (2, 1))
    with pytest.raises(ValueError, match="Unknown colour map 'not_a_map'"):
        colored_lines(ax, x, x, [1.0, 2.0], cmap="not_a_map")
    plt.close(fig)


def test_panel_label_needs_text():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from eom_course.plotting import panel_label

    fig, ax = plt.subplots()
    with pytest.raises(TypeError, match="text must be a string"):
        panel_label(ax, 1)
    plt.close(fig)


def test_cycle_time_refuses_a_sweep():
    from eom_course.animation import cycle_time
    from eom_course.simulate import Sweep

    t = np.linspace(0, 1, 11)
    many = Sweep(t=t, y=np.zeros((3, 2, 11)), names=("theta", "omega"), status=0, message="", nfev=0)
    with pytest.raises(TypeError, match=r"sweep.case\(i\)"):
        cycle_time(many)
