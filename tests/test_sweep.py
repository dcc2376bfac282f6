"""The stacked sweep against one simulate() per case.

The sweep integrates every case in one solve_ivp call; these tests check that
each case comes out as accurate as it would alone, that parameter arrays work,
and that the result is shaped and named like a single run.
"""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from eom_course.bodies import beam_inertia_about_end
from eom_course.eom import derive_eom
from eom_course.models import n_link_pendulum, rigid_pendulum
from eom_course.numeric import make_rhs
from eom_course.simulate import Simulation, Sweep, simulate, sweep

VALUES = {"m": 2.7, "L": 1.0, "w": 0.1, "g": 9.81}
TIGHT = 1e-13  # tolerance of the accurate per-case reference


@pytest.fixture(scope="module")
def rhs():
    return make_rhs(derive_eom(rigid_pendulum()), VALUES)


@pytest.fixture(scope="module")
def omega_c():
    """Critical rate of the beam, from its inertia (rad/s)."""
    inertia = beam_inertia_about_end(VALUES["m"], VALUES["L"], VALUES["w"])
    return float(np.sqrt(2 * VALUES["m"] * VALUES["g"] * VALUES["L"] / inertia))


def stack(rates) -> np.ndarray:
    """Initial states (theta = 0, omega = rate), shape (n_cases, 2)."""
    rates = np.asarray(rates, dtype=float)
    return np.column_stack([np.zeros_like(rates), rates])


def test_small_sweep_is_as_accurate_as_single_runs_case_by_case(rhs, omega_c):
    # Slow and fast swings, both sides of the critical rate, a rotation and a negative rate.
    rates = [1.0, 4.0, 0.999 * omega_c, 1.001 * omega_c, 10.0, -3.0, 7.0]
    tol = 1e-9
    result = sweep(rhs, (0.0, 5.0), stack(rates), rtol=tol, atol=tol, n_points=201)
    for i, y0 in enumerate(stack(rates)):
        reference = simulate(rhs, (0.0, 5.0), y0, rtol=TIGHT, atol=TIGHT, n_points=201)
        alone = simulate(rhs, (0.0, 5.0), y0, rtol=tol, atol=tol, n_points=201)
        np.testing.assert_array_equal(result.t, alone.t)
        error_sweep = np.abs(result.y[i] - reference.y).max()
        error_alone = np.abs(alone.y - reference.y).max()
        assert error_sweep <= max(2 * error_alone, 10 * tol), (
            f"case {rates[i]:.4f} rad/s: sweep error {error_sweep:.2e}, alone {error_alone:.2e}"
        )
        # and the two agree with each other to the accuracy the tolerance buys
        np.testing.assert_allclose(result.y[i], alone.y, rtol=0, atol=1e-6)


def test_result_is_cases_by_states_by_times_with_the_single_run_names(rhs):
    y0s = stack([1.0, 2.0, 3.0])
    result = sweep(rhs, (0.0, 1.0), y0s, n_points=51)
    single = simulate(rhs, (0.0, 1.0), y0s[1], n_points=51)
    assert isinstance(result, Sweep)
    assert result.y.shape == (3, 2, 51) and result.n_cases == 3
    assert result.names == single.names == ("theta", "omega")
    assert result["theta"].shape == (3, 51) and result["omega"].shape == (3, 51)
    np.testing.assert_array_equal(result["omega"], result.y[:, 1, :])
    np.testing.assert_array_equal(result.t, single.t)
    case = result.case(1)
    assert isinstance(case, Simulation) and case.y.shape == (2, 51)
    np.testing.assert_allclose(case["theta"], single["theta"], atol=1e-9)
    # every case starts where it was told to
    np.testing.assert_array_equal(result.y[:, :, 0], y0s)


def test_parameter_array_sweep_over_g_matches_one_model_per_value():
    g = np.array([1.62, 3.71, 9.81, 24.79, 9.0, 11.0, 0.5])  # Moon, Mars, Earth, Jupiter, ...
    values = {**VALUES, "g": g}
    eom = derive_eom(rigid_pendulum())
    rhs_many = make_rhs(eom, values)
    assert rhs_many.n_cases == g.size
    y0s = stack(np.full(g.size, 2.0))
    result = sweep(rhs_many, (0.0, 4.0), y0s, rtol=1e-10, atol=1e-10, n_points=101)
    assert result.y.shape == (g.size, 2, 101)
    for i, gi in enumerate(g):
        rhs_one = make_rhs(eom, {**VALUES, "g": float(gi)})
        alone = simulate(rhs_one, (0.0, 4.0), y0s[i], rtol=1e-10, atol=1e-10, n_points=101)
        np.testing.assert_allclose(result.y[i], alone.y, rtol=0, atol=1e-8, err_msg=f"g = {gi}")
    # the cases really differ: a stronger g swings faster and less far
    amplitudes = np.abs(result["theta"]).max(axis=1)
    assert np.all(np.diff(amplitudes[np.argsort(g)]) < 0)


@pytest.mark.parametrize(("method", "tol"), [("dop853", 1e-9), ("rk45", 1e-8)])
def test_a_hard_case_among_many_easy_ones_keeps_its_own_accuracy(rhs, method, tol):
    """The per-case error control matters: a plain stacked solve_ivp fails this test."""
    hard = 20.0  # a fast rotation among 400 small swings: it needs the short steps
    y0s = stack(np.r_[np.full(400, 0.5), hard])
    t_eval = np.linspace(0.0, 10.0, 201)
    reference = simulate(rhs, (0.0, 10.0), y0s[-1], rtol=TIGHT, atol=TIGHT, t_eval=t_eval)["theta"]
    alone = simulate(rhs, (0.0, 10.0), y0s[-1], method=method, rtol=tol, atol=tol, t_eval=t_eval)["theta"]
    in_sweep = sweep(rhs, (0.0, 10.0), y0s, method=method, rtol=tol, atol=tol, t_eval=t_eval)["theta"][-1]
    error_alone = np.abs(alone - reference).max()
    error_sweep = np.abs(in_sweep - reference).max()
    assert error_sweep <= 2 * error_alone, f"in the sweep {error_sweep:.2e} rad, alone {error_alone:.2e} rad"

    # The same check on one norm over all 802 components: the easy cases hide the hard one.
    n = y0s.shape[0]
    plain = solve_ivp(
        lambda t, flat: rhs(t, flat.reshape(2, n)).reshape(-1),
        (0.0, 10.0),
        y0s.T.reshape(-1),
        method=method.upper(),
        rtol=tol,
        atol=tol,
        t_eval=t_eval,
    )
    error_plain = np.abs(plain.y[n - 1] - reference).max()
    assert error_plain > 5 * error_alone, "a plain stacked call was expected to lose the hard case's accuracy"


@pytest.mark.parametrize("name", ["DOP853", "RK45", "RK23"])
def test_per_case_error_norm_is_the_solvers_norm_of_each_case_alone(rhs, name):
    """The step test of the sweep: the largest of the norms each case would get alone."""
    import scipy.integrate as integrate

    from eom_course.simulate import _per_case_solver

    y0s = stack([0.5, 3.0, 7.5, 10.0])
    n_cases, n_states = y0s.shape
    flat0 = y0s.T.reshape(-1)  # state-major, as sweep stacks it

    def stacked(t, flat):
        return rhs(t, flat.reshape(n_states, n_cases)).reshape(-1)

    rtol, atol = 1e-4, 1e-6
    solver = _per_case_solver(name, n_states, n_cases)(stacked, 0.0, flat0, 10.0, rtol=rtol, atol=atol)
    while solver.t < 1.0:  # past the cautious first steps, to where the step size is error-limited
        y_old = solver.y.copy()
        solver.step()
    K, h = solver.K, solver.h_previous
    scale = atol + rtol * np.maximum(np.abs(y_old), np.abs(solver.y))
    base = getattr(integrate, name)
    alone = []
    for c in range(n_cases):
        columns = np.arange(n_states) * n_cases + c  # the components of case c
        alone.append(base._estimate_error_norm(solver, K[:, columns], h, scale[columns]))
    # The estimate is a small difference of stage derivatives, so the summation order of the
    # dot product (all cases at once or one case) changes its last few digits only.
    assert solver._estimate_error_norm(K, h, scale) == pytest.approx(max(alone), rel=1e-4)
    assert 0.01 < max(alone) < 1  # a step that the error test really limited


def test_implicit_method_sweep_holds_each_case(rhs, omega_c):
    tol = 1e-6
    y0s = stack(np.r_[np.full(30, 0.5), 0.9995 * omega_c])
    t_eval = np.linspace(0.0, 5.0, 101)
    reference = simulate(rhs, (0.0, 5.0), y0s[-1], rtol=TIGHT, atol=TIGHT, t_eval=t_eval)["theta"]
    alone = simulate(rhs, (0.0, 5.0), y0s[-1], method="radau", rtol=tol, atol=tol, t_eval=t_eval)["theta"]
    in_sweep = sweep(rhs, (0.0, 5.0), y0s, method="radau", rtol=tol, atol=tol, t_eval=t_eval)["theta"][-1]
    assert np.abs(in_sweep - reference).max() <= 2 * np.abs(alone - reference).max()


def test_sweep_of_a_double_pendulum_matches_single_runs():
    """A full (non-diagonal) mass matrix: the batched linear solve per case."""
    model = n_link_pendulum(2)
    rhs = make_rhs(derive_eom(model), VALUES)
    rng = np.random.default_rng(7)
    y0s = rng.uniform(-1.0, 1.0, size=(5, 4))
    result = sweep(rhs, (0.0, 2.0), y0s, rtol=1e-10, atol=1e-10, n_points=41)
    assert result.y.shape == (5, 4, 41) and result.names == ("q0", "q1", "u0", "u1")
    for i, y0 in enumerate(y0s):
        alone = simulate(rhs, (0.0, 2.0), y0, rtol=1e-10, atol=1e-10, n_points=41)
        np.testing.assert_allclose(result.y[i], alone.y, rtol=0, atol=1e-6, err_msg=f"case {i}")


def test_one_case_sweep_is_exactly_a_single_run(rhs, omega_c):
    # With one case the per-case error norm is the solver's own: same steps, same numbers.
    y0 = [0.0, 0.99 * omega_c]
    alone = simulate(rhs, (0.0, 3.0), y0, n_points=31)
    result = sweep(rhs, (0.0, 3.0), np.array([y0]), n_points=31)
    np.testing.assert_allclose(result.y[0], alone.y, rtol=0, atol=1e-12)
    assert result.nfev == alone.nfev


def test_a_large_sweep_in_blocks_matches_single_runs(rhs, omega_c, monkeypatch):
    import eom_course.simulate as simulate_module

    rates = [1.0, 4.0, 0.999 * omega_c, 1.001 * omega_c, 10.0, -3.0, 7.0]
    whole = sweep(rhs, (0.0, 3.0), stack(rates), n_points=61)
    monkeypatch.setattr(simulate_module, "_MAX_COMPONENTS", 6)  # 14 components: three blocks of 3, 2, 2 cases
    blocks = sweep(rhs, (0.0, 3.0), stack(rates), n_points=61)
    assert blocks.y.shape == whole.y.shape == (7, 2, 61)
    assert blocks.nfev > whole.nfev  # three integrations, each with its own steps
    for i, y0 in enumerate(stack(rates)):
        alone = simulate(rhs, (0.0, 3.0), y0, n_points=61)
        np.testing.assert_allclose(blocks.y[i], alone.y, rtol=0, atol=1e-7, err_msg=f"case {rates[i]:.3f}")
