"""alpha_task fitted to the data: the 99th percentile of each used column, a floor, the model's value elsewhere."""

from __future__ import annotations

import numpy as np
import pytest

from lab.navfom.config import _default_alpha
from lab.training.alpha import fit_alpha_task


def _plans(rng, n: int, scale) -> list[np.ndarray]:
    return [rng.uniform(-1, 1, (8, 4)) * np.asarray(scale) for _ in range(n)]


def test_each_used_column_gets_the_99th_percentile_of_its_magnitude():
    rng = np.random.default_rng(0)
    uav = _plans(rng, 500, (2.0, 1.5, 0.0, 3.0))  # a UAV that never climbs
    alpha = fit_alpha_task([("uav", w) for w in uav], _default_alpha())
    # |U(-a, a)| is uniform on [0, a]: its 99th percentile is 0.99 a
    assert alpha["uav"][0] == pytest.approx(1.98, abs=0.02)
    assert alpha["uav"][1] == pytest.approx(1.485, abs=0.02)
    assert alpha["uav"][2] == 0.1  # the floor, not a zero scale
    assert alpha["uav"][3] == pytest.approx(2.97, abs=0.03)
    # families without samples keep the paper's table
    assert alpha["car"] == (50.8, 14.9, 1.0, 1.52) and alpha["indoor"] == (1.0, 0.433, 1.0, 2.09)


def test_a_column_the_family_does_not_use_keeps_the_model_value():
    rng = np.random.default_rng(1)
    car = _plans(rng, 200, (90.0, 6.0, 5.0, 0.3))  # z is noise: cars do not use it
    alpha = fit_alpha_task([("car", w) for w in car], _default_alpha())
    assert alpha["car"][0] == pytest.approx(89.1, rel=0.02) and alpha["car"][2] == 1.0


def test_an_outlier_percent_does_not_set_the_scale():
    plans = [np.full((8, 4), 0.5) for _ in range(990)] + [np.full((8, 4), 50.0) for _ in range(5)]
    assert fit_alpha_task([("indoor", w) for w in plans], _default_alpha())["indoor"][0] == 0.5
