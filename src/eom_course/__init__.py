"""Helpers for the course on deriving and simulating equations of motion with
``sympy.physics.mechanics`` and ``scipy.integrate.solve_ivp``.

One small module per concern, in the order of the eight-step workflow:

- :mod:`eom_course.frames` - reference frames, points and planar-link kinematics (steps 3-4)
- :mod:`eom_course.bodies` - mass and inertia of uniform beams (step 5)
- :mod:`eom_course.models` - the rigid beam pendulum and an n-link chain (steps 2-6)
- :mod:`eom_course.eom` - Kane's and Lagrange's methods, first-order form (step 7)
- :mod:`eom_course.numeric` - ``lambdify(cse=True)`` right-hand sides and functions
- :mod:`eom_course.simulate` - ``solve_ivp`` for one case or a stacked sweep (step 8)
- :mod:`eom_course.analysis` - amplitude, spectra, frequency and period
- :mod:`eom_course.exact` - exact period and motion of the pendulum (elliptic functions), for checks
- :mod:`eom_course.plotting` - time histories, phase portraits and colour-coded sweeps
- :mod:`eom_course.animation` - the pendulum animated inline (``to_jshtml``) and an interactive explorer
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("eom-course")
except PackageNotFoundError:  # running from a source tree that is not installed
    __version__ = "0+unknown"
