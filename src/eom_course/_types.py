"""Type aliases shared by the helpers' signatures."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TypeAlias

import numpy as np
import numpy.typing as npt
import sympy as sm

#: A number in SI units, or a sympy expression standing for one.
Scalar: TypeAlias = float | sm.Expr
#: Numbers, or arrays of numbers (one per case), in SI units.
ArrayLike: TypeAlias = npt.ArrayLike
#: A number, an array of cases, or a sympy expression.
Quantity: TypeAlias = float | np.ndarray | sm.Expr
#: solve_ivp event functions ``g(t, y)``.
Events: TypeAlias = Callable[[float, np.ndarray], float] | Sequence[Callable[[float, np.ndarray], float]] | None
#: One sympy expression, a list of them, or a Matrix.
Expressions: TypeAlias = sm.Expr | Sequence[sm.Expr] | sm.MatrixBase
