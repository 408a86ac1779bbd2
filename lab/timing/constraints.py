"""toppra constraints for heading-frame limits, with vectorised parameters.

toppra checks a constraint only at its grid points (and, with its interpolation scheme, at the next grid point
with the stage's ``u``). Between grid points the path turns and ``q''`` changes, which is where the published
overshoot (1.2x-1.6x of an acceleration limit) comes from. Under the constant-acceleration parametrizer the
timing is exact in closed form inside a stage ``i``: ``u = sdd`` is constant and ``x = sd**2`` is linear in
``s``, ``x(tau) = x_i + 2 tau Delta_i u``. So a limit at any sub-sample ``s_i + tau Delta_i`` is still a linear
constraint on the stage's ``(u, x_i)`` and both classes here add rows at a few sub-samples per stage:

- velocity: ``(R q'_d(tau))^2 x(tau) <= v_d^2`` -> ``a = 2 tau Delta c``, ``b = c`` with ``c = (R q'_d / v_d)^2``,
  plus the exact bound on ``x`` at each grid point (``xbound``);
- acceleration: ``|R q'_d u + R q''_d x(tau)| <= a_d`` -> ``a = (R q' + 2 tau Delta R q'') / a_d``,
  ``b = R q'' / a_d``, ``c = 0``, box ``F = [I; -I]``, ``g = 1``.

Rows are normalised by their limit so ``F`` and ``g`` are identical at every grid point. This module imports
toppra at import time; :mod:`lab.timing.parameterization` imports it lazily.
"""

from __future__ import annotations

import numpy as np
from toppra.constraint import DiscretizationType, LinearConstraint

from lab.timing.path import X_CAP, GeometricPath, heading_derivatives


class HeadingSamples:
    """Heading-frame ``q'`` and ``q''`` at ``n_sub + 1`` sub-samples of every stage, computed once per grid.

    Arrays have shape ``(N + 1, J, D)``: grid point, sub-sample ``tau_j = j / n_sub``, used dim. The last grid
    point has no stage after it; its ``Delta`` is 0, so all its sub-samples are the point itself.
    """

    def __init__(self, path: GeometricPath, dims: np.ndarray, n_sub: int) -> None:
        self.path, self.dims, self.tau = path, dims, np.linspace(0.0, 1.0, n_sub + 1)
        self._grid: np.ndarray | None = None
        self._cache: tuple[np.ndarray, np.ndarray, np.ndarray] = ()  # type: ignore[assignment]

    def at(self, grid: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(hd1, hd2, two_tau_delta)`` on ``grid`` [m]; ``two_tau_delta`` has shape ``(N + 1, J, 1)``."""
        if self._grid is None or not np.array_equal(self._grid, grid):
            delta = np.append(np.diff(grid), 0.0)
            tau = np.hstack([np.broadcast_to(self.tau, (len(grid), len(self.tau))), self._knot_taus(grid, delta)])
            s = np.minimum(grid[:, None] + tau * delta[:, None], grid[-1])
            hd1, hd2 = heading_derivatives(self.path, s)
            self._cache = (hd1[..., self.dims], hd2[..., self.dims], (2.0 * tau * delta[:, None])[..., None])
            self._grid = grid
        return self._cache

    def _knot_taus(self, grid: np.ndarray, delta: np.ndarray) -> np.ndarray:
        """Extra sub-samples at the spline's inner knots, ``(N + 1, k)`` (k: most knots in one stage).

        ``q''`` of a cubic spline kinks at its knots, so the acceleration peaks there; without these rows the
        sampled acceleration overshoots by a few per cent. Stages without a knot repeat ``tau = 0``.
        """
        knots = self.path.knots[1:-1]
        if len(knots) == 0:
            return np.zeros((len(grid), 0))
        stage = np.clip(np.searchsorted(grid, knots, side="right") - 1, 0, len(grid) - 2)
        rank = np.arange(len(knots)) - np.searchsorted(stage, stage, side="left")  # knots are sorted
        out = np.zeros((len(grid), int(rank.max()) + 1))
        out[stage, rank] = (knots - grid[stage]) / delta[stage]
        return out


class _Heading(LinearConstraint):
    """Shared set-up: the dims the rows cover, their limits, and the sub-sample cache."""

    def __init__(self, samples: HeadingSamples, limits: np.ndarray) -> None:
        super().__init__()
        self.samples = samples
        self.lim = np.asarray(limits, dtype=float)[samples.dims]
        self.dof = 4
        self.identical = True  # rows are normalised: F and g are the same at every grid point
        # Recorded as Collocation: the rows are final (the sub-samples replace toppra's interpolation scheme,
        # which its own constraint classes apply inside their compute_constraint_params).
        self.set_discretization_type(DiscretizationType.Collocation)
        self._format_string = f"    dims {samples.dims.tolist()} limits {self.lim.tolist()}\n"


class HeadingVelocityConstraint(_Heading):
    """``|v_d| <= v_max_d`` in the heading frame: exact ``xbound`` at grid points, linear rows in between."""

    def compute_constraint_params(self, path: GeometricPath, gridpoints: np.ndarray, *args, **kwargs) -> tuple:
        hd1, _, ttd = self.samples.at(gridpoints)
        c = (hd1 / self.lim) ** 2  # (N+1, J, D): x * c <= 1
        with np.errstate(divide="ignore"):
            xmax = np.minimum(1.0 / c[:, 0, :].max(axis=1), X_CAP)
        xbound = np.stack([np.zeros_like(xmax), xmax], axis=1)
        # tau = 0 is xbound here, tau = 1 is xbound at the next grid point; the rest are rows
        j = len(self.samples.tau)
        inner = np.concatenate([c[:, 1 : j - 1, :], c[:, j:, :]], axis=1)
        if inner.shape[1] == 0:
            return None, None, None, None, None, None, xbound
        n, m = len(gridpoints), inner.shape[1] * inner.shape[2]
        ttd_inner = np.concatenate([ttd[:, 1 : j - 1], ttd[:, j:]], axis=1)
        a = (ttd_inner * inner).reshape(n, m)
        b = inner.reshape(n, m)
        return a, b, np.zeros((n, m)), np.eye(m), np.ones(m), None, xbound


class HeadingAccelerationConstraint(_Heading):
    """``|a_d| <= a_max_d`` in the heading frame (lateral includes the centripetal term) at every sub-sample."""

    def compute_constraint_params(self, path: GeometricPath, gridpoints: np.ndarray, *args, **kwargs) -> tuple:
        hd1, hd2, ttd = self.samples.at(gridpoints)
        n = len(gridpoints)
        a = ((hd1 + ttd * hd2) / self.lim).reshape(n, -1)
        b = (hd2 / self.lim).reshape(n, -1)
        m = a.shape[1]
        F = np.vstack([np.eye(m), -np.eye(m)])
        return a, b, np.zeros_like(a), F, np.ones(2 * m), None, None


def heading_constraints(
    path: GeometricPath, dims: np.ndarray, v_lim: np.ndarray, a_lim: np.ndarray, n_sub: int = 6
) -> list[LinearConstraint]:
    """The velocity and acceleration constraints of one path, sharing one evaluation of its derivatives.

    Args:
        path: the geometric path.
        dims: heading-frame dims ``(forward, lateral, up, yaw)`` that carry limits.
        v_lim: ``(4,)`` velocity limits [m/s, rad/s].
        a_lim: ``(4,)`` acceleration limits [m/s^2, rad/s^2].
        n_sub: sub-intervals per stage checked (1 reproduces toppra's interpolation scheme).
    """
    samples = HeadingSamples(path, dims, n_sub)
    return [HeadingVelocityConstraint(samples, v_lim), HeadingAccelerationConstraint(samples, a_lim)]
