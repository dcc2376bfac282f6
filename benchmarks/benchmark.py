"""Performance of the course's helpers, measured in one run.

    python benchmarks/benchmark.py            # the full run (about two minutes on two cores)
    python benchmarks/benchmark.py --quick    # fewer repetitions, for a quick look
    python benchmarks/benchmark.py --no-notebooks

It prints, as plain-text tables:

1. The sweep of the course's beam pendulum, 901 initial rates from 1 to
   10 rad/s over 0-10 s, three ways: a loop of one ``simulate()`` per case, the
   ``sweep()`` helper, and the exact solution in Jacobi elliptic functions,
   which is also the reference for the errors in angle and rate (over every
   case and every sample). The loop's tolerance is the loosest that meets the
   accuracy target; the sweep runs at the same setting.
2. Accuracy per case: one hard case (close to the critical rate) among many
   easy ones, integrated alone, by the sweep helper and by a plain stacked
   ``solve_ivp`` call that controls one norm over all cases.
3. How the sweep's cost grows with the number of cases.
4. How the symbolic pipeline (model, EOM by Kane's and Lagrange's method,
   numeric right-hand side) grows for an n-link pendulum, n = 1 ... 6.
5. The execution time of every notebook in ``notebooks/`` in a fresh kernel.

Timings are medians over several repetitions. The exit status is 1 when a
target is missed: sweep at least 150 times faster than the loop with an angle
error of at most 1e-6 rad; no notebook over 15 s; the series under 90 s.
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import mpmath
import numpy as np
import scipy
import sympy as sm
from scipy.integrate import solve_ivp
from sympy.core.cache import clear_cache

from eom_course import exact
from eom_course.bodies import beam_inertia_about_end, beam_mass
from eom_course.eom import derive_eom
from eom_course.models import n_link_pendulum, rigid_pendulum
from eom_course.numeric import make_rhs
from eom_course.simulate import simulate, sweep

ROOT = Path(__file__).resolve().parents[1]

# The course's worked example: a uniform aluminium beam, 1 m x 10 cm x 1 cm.
LENGTH, WIDTH, THICKNESS, GRAVITY = 1.0, 0.1, 0.01, 9.81
RATES = np.linspace(1.0, 10.0, 901)  # initial rates in rad/s, 0.01 rad/s apart
T_SPAN = (0.0, 10.0)
N_POINTS = 1001

SPEEDUP_TARGET = 150.0
ANGLE_TARGET = 1e-6  # rad
NOTEBOOK_LIMIT = 15.0  # s, each
SERIES_LIMIT = 90.0  # s, all notebooks
# rtol = atol candidates, loosest first (a 1-2-5 grid)
TOLERANCES = tuple(f * 10.0**e for e in range(-7, -13, -1) for f in (5, 2, 1))


def timed(function, repeat: int):
    """Run ``function()`` ``repeat`` times; return (median seconds, all times, last result)."""
    times, result = [], None
    for _ in range(repeat):
        start = time.perf_counter()
        result = function()
        times.append(time.perf_counter() - start)
    return statistics.median(times), times, result


def table(headers, rows, title=None):
    """Print a fixed-width table (columns right-aligned except the first)."""
    cells = [[str(c) for c in row] for row in rows]
    widths = [max(len(h), *(len(r[i]) for r in cells)) if cells else len(h) for i, h in enumerate(headers)]
    if title:
        print(f"\n{title}")
    line = "  ".join(h.ljust(w) if i == 0 else h.rjust(w) for i, (h, w) in enumerate(zip(headers, widths)))
    print(line)
    print("-" * len(line))
    for row in cells:
        print("  ".join(c.ljust(w) if i == 0 else c.rjust(w) for i, (c, w) in enumerate(zip(row, widths))))
    sys.stdout.flush()


def machine() -> list[str]:
    model = "unknown CPU"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                model = line.split(":", 1)[1].strip()
                break
    except OSError:
        model = platform.processor() or model
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    return [
        f"CPU: {model}, {os.cpu_count()} logical cores ({platform.system()} {platform.machine()})",
        f"Python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}, "
        f"sympy {sm.__version__}, mpmath {mpmath.__version__}",
        f"Load average at the start (1 min): {load:.2f} (other work on the machine slows every timing)",
    ]


# --------------------------------------------------------------------------- the pendulum


def pendulum():
    """The beam pendulum's numeric rhs, its natural frequency and critical rate (rad/s)."""
    model = rigid_pendulum()
    m, L, w, g = model.parameters
    mass = beam_mass(LENGTH, WIDTH, THICKNESS)
    inertia = beam_inertia_about_end(mass, LENGTH, WIDTH)
    rhs = make_rhs(derive_eom(model), {m: mass, L: LENGTH, w: WIDTH, g: GRAVITY})
    omega_n = exact.natural_frequency(mass, GRAVITY, LENGTH, inertia)
    return rhs, omega_n, 2 * omega_n


def initial_states(rates) -> np.ndarray:
    return np.column_stack([np.zeros_like(rates), rates])


def mp_motion(t, omega0: float, omega_n: float, digits: int = 30):
    """The exact motion evaluated with mpmath at ``digits`` digits: an independent check of the reference."""
    with mpmath.workdps(digits):
        k = mpmath.mpf(omega0) / (2 * mpmath.mpf(omega_n))
        theta, rate = [], []
        for ti in t:
            if k < 1:
                u = mpmath.mpf(omega_n) * mpmath.mpf(ti)
                sn = mpmath.ellipfun("sn", u, m=k**2)
                cn = mpmath.ellipfun("cn", u, m=k**2)
                theta.append(2 * mpmath.asin(k * sn))
                rate.append(2 * k * omega_n * cn)
            else:
                u = k * mpmath.mpf(omega_n) * mpmath.mpf(ti)
                sn = mpmath.ellipfun("sn", u, m=1 / k**2)
                cn = mpmath.ellipfun("cn", u, m=1 / k**2)
                dn = mpmath.ellipfun("dn", u, m=1 / k**2)
                theta.append(2 * mpmath.atan2(sn, cn))  # 2 am(u), wrapped; unwrapped below
                rate.append(2 * k * omega_n * dn)
    theta = np.array([float(x) for x in theta])
    if k >= 1:
        theta = 2 * np.unwrap(theta / 2)
    return theta, np.array([float(x) for x in rate])


def errors(theta, rate, ref_theta, ref_rate):
    """Per-case maximum absolute errors in angle (rad) and rate (rad/s)."""
    return np.abs(theta - ref_theta).max(axis=-1), np.abs(rate - ref_rate).max(axis=-1)


def loop(rhs, y0s, tol, t_eval):
    """The obvious way: one simulate() (one solve_ivp) per case."""
    return np.stack([simulate(rhs, T_SPAN, y0, rtol=tol, atol=tol, t_eval=t_eval).y for y0 in y0s])


def sweep_section(args) -> dict:
    rhs, omega_n, omega_c = pendulum()
    y0s = initial_states(RATES)
    t = np.linspace(*T_SPAN, N_POINTS)
    nearest = np.argsort(np.abs(RATES - omega_c))[:2]
    print(
        f"\nPendulum: J derived from the beam, omega_n = {omega_n:.6f} rad/s, critical rate "
        f"omega_c = {omega_c:.6f} rad/s; {RATES.size} cases from {RATES[0]:g} to {RATES[-1]:g} rad/s, "
        f"{N_POINTS} samples over {T_SPAN[0]:g}-{T_SPAN[1]:g} s; cases nearest omega_c: "
        + ", ".join(f"{RATES[i]:.2f}" for i in sorted(nearest))
        + " rad/s."
    )

    # The reference, and an independent check of it where it is hardest: next to the separatrix.
    ref_time, _, (ref_theta, ref_rate) = timed(lambda: exact.motion(t, RATES, omega_n), args.repeat)
    check_t = t[::10]
    worst = 0.0
    for i in nearest:
        mp_theta, mp_rate = mp_motion(check_t, RATES[i], omega_n)
        worst = max(worst, np.abs(mp_theta - ref_theta[i, ::10]).max(), np.abs(mp_rate - ref_rate[i, ::10]).max())
    print(
        f"Reference check: eom_course.exact against mpmath (30 digits) for the two cases nearest omega_c, "
        f"{check_t.size} samples each: largest difference {worst:.1e} (rad, rad/s)."
    )

    # Each method at the loosest tolerance that meets the accuracy target, on the same 1-2-5 grid:
    # the loop judged on probe cases (the cases next to omega_c are the hardest; both ends of the
    # range are added), the sweep on all cases (it is cheap to run).
    probe = np.unique(np.r_[np.argsort(np.abs(RATES - omega_c))[:6], 0, RATES.size // 2, RATES.size - 1])

    def loosest(run, label):
        rows = []
        for tol in TOLERANCES:
            start = time.perf_counter()
            theta, _ = run(tol)
            elapsed = time.perf_counter() - start
            e_theta = np.abs(theta - ref_theta[label]).max(axis=-1)
            rows.append([f"{tol:.0e}", f"{e_theta.max():.2e}", f"{RATES[label][e_theta.argmax()]:.2f}", elapsed])
            if e_theta.max() <= ANGLE_TARGET:
                return tol, rows
        return TOLERANCES[-1], rows

    def probe_loop(tol):
        y = loop(rhs, y0s[probe], tol, t)
        return y[:, 0], y[:, 1]

    def full_sweep(tol):
        result = sweep(rhs, T_SPAN, y0s, rtol=tol, atol=tol, t_eval=t)
        return result["theta"], result["omega"]

    loop_tol, loop_rows = loosest(probe_loop, probe)
    sweep_tol, sweep_rows = loosest(full_sweep, slice(None))
    rows = [["loop, probe cases", *r[:3], f"{r[3] / probe.size * 1e3:.1f} ms per case"] for r in loop_rows]
    rows += [["sweep(), all cases", *r[:3], f"{r[3]:.3f} s"] for r in sweep_rows]
    table(
        ["method", "rtol = atol", "max angle error (rad)", "at rate (rad/s)", "time"],
        rows,
        f"Choosing tolerances: loosest first, until the angle error is <= {ANGLE_TARGET:.0e} rad "
        f"(loop on {probe.size} probe cases: the six nearest omega_c and both ends and the middle)",
    )
    print(
        f"-> equal accuracy: the loop at rtol = atol = {loop_tol:.0e}, the sweep at {sweep_tol:.0e}, each the "
        f"loosest setting whose angle error is <= {ANGLE_TARGET:.0e} rad. The sweep is also timed at the "
        f"loop's setting."
    )

    # The ways, timed.
    loop_time, loop_times, loop_y = timed(lambda: loop(rhs, y0s, loop_tol, t), args.loop_repeat)
    # The sweep takes a tenth of a second: many repetitions keep its median clear of bursts of other work.
    sweep_time, sweep_times, result = timed(
        lambda: sweep(rhs, T_SPAN, y0s, rtol=sweep_tol, atol=sweep_tol, t_eval=t), args.sweep_repeat
    )
    same_time, same_times, same = timed(
        lambda: sweep(rhs, T_SPAN, y0s, rtol=loop_tol, atol=loop_tol, t_eval=t), args.sweep_repeat
    )
    loop_e = errors(loop_y[:, 0], loop_y[:, 1], ref_theta, ref_rate)
    sweep_e = errors(result["theta"], result["omega"], ref_theta, ref_rate)
    same_e = errors(same["theta"], same["omega"], ref_theta, ref_rate)

    def row(label, seconds, errs):
        ratio = "1" if errs is loop_e else f"{loop_time / seconds:.0f}x faster"
        accuracy = [f"{errs[0].max():.2e}", f"{errs[1].max():.2e}"] if errs is not None else ["reference"] * 2
        return [label, f"{seconds:.3f}", ratio, *accuracy]

    table(
        ["method", "wall time (s)", "vs loop", "max angle error (rad)", "max rate error (rad/s)"],
        [
            row(f"1. loop, one simulate() per case, rtol=atol={loop_tol:.0e}", loop_time, loop_e),
            row(f"2. sweep() helper, rtol=atol={sweep_tol:.0e} (equal accuracy)", sweep_time, sweep_e),
            row(f"   sweep() helper, rtol=atol={loop_tol:.0e} (the loop's setting)", same_time, same_e),
            row("3. exact solution (Jacobi elliptic functions)", ref_time, None),
        ],
        f"Sweep of {RATES.size} initial rates, 0-10 s (median of {args.loop_repeat} loop, {args.sweep_repeat} "
        f"sweep and {args.repeat} exact runs; errors over all cases and samples)",
    )
    not_worse = np.count_nonzero(same_e[0] <= loop_e[0])
    print(
        f"At the same setting the sweep's angle error is at most the loop's in {not_worse} of {RATES.size} "
        f"cases. Largest errors at: loop {RATES[loop_e[0].argmax()]:.2f}, sweep {RATES[sweep_e[0].argmax()]:.2f} "
        f"rad/s. Right-hand-side calls of one sweep: {result.nfev} ({sweep_tol:.0e}), {same.nfev} ({loop_tol:.0e})."
    )
    print(
        "Run times (s): loop "
        + ", ".join(f"{x:.2f}" for x in loop_times)
        + f"; sweep from {min(sweep_times):.3f} to {max(sweep_times):.3f}, at the loop's setting from "
        + f"{min(same_times):.3f} to {max(same_times):.3f}."
    )
    return {
        "rhs": rhs,
        "omega_c": omega_c,
        "omega_n": omega_n,
        "tol": loop_tol,
        "sweep_tol": sweep_tol,
        "speedup": loop_time / sweep_time,
        "speedup_same": loop_time / same_time,
        "angle_error": float(sweep_e[0].max()),
        "loop_angle_error": float(loop_e[0].max()),
    }


def per_case_section(setup: dict, args) -> None:
    """One hard case among many easy ones: does its error stay what it would be alone?"""
    rhs, omega_c, omega_n = setup["rhs"], setup["omega_c"], setup["omega_n"]
    t = np.linspace(*T_SPAN, 201)
    n_easy = 900
    rows = []
    for hard, label in ((0.9995 * omega_c, "0.9995 omega_c"), (RATES[-1], "fastest")):
        ref_theta = exact.angle(t, hard, omega_n)
        y0s = initial_states(np.r_[np.full(n_easy, 0.5), hard])
        n = y0s.shape[0]
        for tol in sorted({setup["sweep_tol"], setup["tol"]}, reverse=True):
            alone = simulate(rhs, T_SPAN, [0.0, hard], rtol=tol, atol=tol, t_eval=t)["theta"]
            helper = sweep(rhs, T_SPAN, y0s, rtol=tol, atol=tol, t_eval=t)["theta"][-1]
            plain = solve_ivp(
                lambda _t, flat, n=n: rhs(_t, flat.reshape(2, n)).reshape(-1),
                T_SPAN,
                y0s.T.reshape(-1),
                method="DOP853",
                rtol=tol,
                atol=tol,
                t_eval=t,
            ).y[n - 1]
            e_alone, e_helper, e_plain = (np.abs(x - ref_theta).max() for x in (alone, helper, plain))
            rows.append(
                [
                    f"{hard:.4f} rad/s ({label})",
                    f"{tol:.0e}",
                    f"{e_alone:.2e}",
                    f"{e_helper:.2e}",
                    f"{e_plain:.2e}",
                    f"{e_plain / e_alone:.0f}x",
                ]
            )
    table(
        ["hard case", "rtol=atol", "alone", "in sweep()", "plain stacked", "plain / alone"],
        rows,
        f"Accuracy per case: max angle error (rad) of one hard case integrated alone (simulate), among "
        f"{n_easy} easy cases at 0.5 rad/s by sweep(), and by a plain stacked solve_ivp (one error norm "
        "over all cases); DOP853, 0-10 s",
    )


def scaling_section(setup: dict, args) -> None:
    rhs = setup["rhs"]
    rows = []
    for n in (10, 100, 1_000, 10_000):
        y0s = initial_states(np.linspace(RATES[0], RATES[-1], n))
        repeat = max(1, args.repeat // 2) if n >= 10_000 else args.repeat
        median, _, result = timed(lambda y0s=y0s: sweep(rhs, T_SPAN, y0s), repeat)
        rows.append([f"{n:,}", f"{median:.3f}", f"{median / n * 1e6:.0f}", f"{result.nfev}"])
    table(
        ["cases", "sweep time (s)", "us per case", "rhs calls"],
        rows,
        "How the sweep's cost grows (default tolerances, 1001 samples over 0-10 s, rates 1-10 rad/s)",
    )


def pipeline_section(args) -> None:
    values = {"m": beam_mass(LENGTH, WIDTH, THICKNESS), "L": LENGTH, "w": WIDTH, "g": GRAVITY}

    def pipeline(build, method):
        clear_cache()  # every repetition starts cold, as a fresh kernel does
        start = time.perf_counter()
        model = build()
        built = time.perf_counter()
        eom = derive_eom(model, method)
        derived = time.perf_counter()
        rhs = make_rhs(eom, values)
        made = time.perf_counter()
        return built - start, derived - built, made - derived, eom, rhs

    rows = []
    cases = [("pendulum (rigid_pendulum)", rigid_pendulum)] + [
        (f"{n}-link (n_link_pendulum)", lambda n=n: n_link_pendulum(n)) for n in range(1, 7)
    ]
    for label, build in cases:
        for method in ("kane", "lagrange"):
            runs = [pipeline(build, method) for _ in range(args.repeat_pipeline)]
            model_t, derive_t, make_t = (statistics.median(r[i] for r in runs) for i in range(3))
            eom, rhs = runs[-1][3], runs[-1][4]
            ops = sum(sm.count_ops(e) for e in (*eom.mass_matrix, *eom.forcing))
            y = np.full(rhs.n_states, 0.1)
            ys = np.tile(y[:, None], (1, 1000))
            one, _, _ = timed(lambda rhs=rhs, y=y: rhs(0.0, y), 200)
            many, _, _ = timed(lambda rhs=rhs, ys=ys: rhs(0.0, ys), 20)
            rows.append(
                [
                    f"{label}, {method}",
                    f"{model_t:.3f}",
                    f"{derive_t:.3f}",
                    f"{make_t:.3f}",
                    f"{model_t + derive_t + make_t:.3f}",
                    f"{ops}",
                    f"{one * 1e6:.0f}",
                    f"{many * 1e6:.0f}",
                ]
            )
    table(
        [
            "model, method",
            "model (s)",
            "derive_eom (s)",
            "make_rhs (s)",
            "total (s)",
            "ops in M, f",
            "rhs 1 case (us)",
            "rhs 1000 cases (us)",
        ],
        rows,
        f"Symbolic pipeline: model -> derive_eom -> make_rhs (median of {args.repeat_pipeline}, "
        "sympy cache cleared each time)",
    )


def notebook_section(args) -> tuple[list, float]:
    import nbformat
    from nbclient import NotebookClient

    paths = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.ipynb"))
    rows, times = [], []
    for path in paths:
        nb = nbformat.read(path, as_version=4)
        status = "ok"
        start = time.perf_counter()
        with tempfile.TemporaryDirectory() as workdir:
            client = NotebookClient(
                nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": workdir}}, record_timing=True
            )
            try:
                client.execute(stderr=subprocess.DEVNULL)  # the kernel's own log lines
            except Exception as exc:  # report and go on: the table is the point
                status = f"error: {type(exc).__name__}"
        elapsed = time.perf_counter() - start
        slow = _slowest_cell(nb)
        flag = "  OVER 15 s" if elapsed > NOTEBOOK_LIMIT else ""
        rows.append([path.name, f"{elapsed:.1f}", slow, status + flag])
        times.append(elapsed)
    total = sum(times)
    rows.append(["total", f"{total:.1f}", "", "OVER 90 s" if total > SERIES_LIMIT else ""])
    table(
        ["notebook", "time (s)", "slowest cell", "status"],
        rows,
        "Notebooks, each executed top to bottom in a fresh kernel (kernel start-up included)",
    )
    return times, total


def _slowest_cell(nb) -> str:
    from datetime import datetime

    best, where = 0.0, ""
    for index, cell in enumerate(nb.cells):
        timing = cell.get("metadata", {}).get("execution", {})
        try:
            start = datetime.fromisoformat(timing["iopub.execute_input"].replace("Z", "+00:00"))
            end = datetime.fromisoformat(timing["shell.execute_reply"].replace("Z", "+00:00"))
        except (KeyError, ValueError):
            continue
        seconds = (end - start).total_seconds()
        if seconds > best:
            best, where = seconds, f"cell {index}: {seconds:.1f} s"
    return where


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions (loop once, others 3 times)")
    parser.add_argument("--no-notebooks", action="store_true", help="skip executing the notebooks")
    args = parser.parse_args(argv)
    args.repeat = 3 if args.quick else 7
    args.loop_repeat = 1 if args.quick else 3
    args.repeat_pipeline = 1 if args.quick else 3
    args.sweep_repeat = 7 if args.quick else 21

    print("Benchmark of the eom_course helpers")
    for line in machine():
        print(line)
    start = time.perf_counter()
    setup = sweep_section(args)
    per_case_section(setup, args)
    scaling_section(setup, args)
    pipeline_section(args)
    notebook_times, total = ([], 0.0) if args.no_notebooks else notebook_section(args)

    checks = [
        (f"sweep >= {SPEEDUP_TARGET:.0f}x faster than the loop, equal accuracy", setup["speedup"] >= SPEEDUP_TARGET),
        (f"sweep max angle error <= {ANGLE_TARGET:.0e} rad", setup["angle_error"] <= ANGLE_TARGET),
        (f"loop max angle error <= {ANGLE_TARGET:.0e} rad", setup["loop_angle_error"] <= ANGLE_TARGET),
    ]
    if not args.no_notebooks:
        checks += [
            (f"every notebook <= {NOTEBOOK_LIMIT:.0f} s", all(x <= NOTEBOOK_LIMIT for x in notebook_times)),
            (f"the series <= {SERIES_LIMIT:.0f} s", total <= SERIES_LIMIT),
        ]
    table(["target", "met"], [[name, "yes" if ok else "NO"] for name, ok in checks], "Targets")
    print(f"\nBenchmark finished in {time.perf_counter() - start:.0f} s.")
    return 0 if all(ok for _, ok in checks) else 1


if __name__ == "__main__":
    sys.exit(main())
