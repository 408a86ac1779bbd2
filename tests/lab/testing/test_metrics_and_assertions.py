"""Tracking metrics (wrapped yaw, planar or 3-D) and the assertion users write bounds with."""

from __future__ import annotations

import math

import numpy as np
import pytest

from lab.testing import TrackingMetrics, assert_tracks, tracking_metrics


def test_metrics_of_a_known_offset():
    ref = np.zeros((4, 4))
    ex = ref.copy()
    ex[:, 0] = [0.0, 0.3, 0.4, 0.0]  # position errors 0, 0.3, 0.4, 0
    ex[:, 3] = [0.0, 0.0, 0.2, -0.2]
    m = tracking_metrics(ex, ref)
    assert m.rmse_pos == pytest.approx(math.sqrt((0.09 + 0.16) / 4)) and m.max_pos == pytest.approx(0.4)
    assert m.rmse_yaw == pytest.approx(math.sqrt(0.08 / 4)) and m.max_yaw == pytest.approx(0.2)
    assert m.n_samples == 4


def test_yaw_error_is_wrapped():
    ref = np.zeros((2, 4))
    ex = np.zeros((2, 4))
    ex[:, 3] = [2 * math.pi + 0.1, -2 * math.pi]
    ref[:, 3] = [0.0, 0.05]
    m = tracking_metrics(ex, ref)
    assert m.max_yaw == pytest.approx(0.1) and m.rmse_yaw == pytest.approx(math.sqrt((0.01 + 0.0025) / 2))


def test_planar_ignores_height():
    ref = np.zeros((3, 4))
    ex = ref.copy()
    ex[:, 2] = 1.0
    assert tracking_metrics(ex, ref).max_pos == 0.0
    assert tracking_metrics(ex, ref, planar=False).max_pos == pytest.approx(1.0)


@pytest.mark.parametrize("shapes", [((3, 4), (4, 4)), ((3, 3), (3, 3)), ((0, 4), (0, 4))])
def test_metrics_reject_bad_shapes(shapes):
    with pytest.raises(ValueError):
        tracking_metrics(np.zeros(shapes[0]), np.zeros(shapes[1]))


def test_assert_tracks_names_every_violated_bound_with_its_number():
    m = TrackingMetrics(rmse_pos=0.03, max_pos=0.08, rmse_yaw=0.01, max_yaw=0.5, n_samples=10)
    assert_tracks(m, rmse_pos=0.05, max_pos=0.1, rmse_yaw=0.02)  # all hold
    with pytest.raises(AssertionError) as err:
        assert_tracks(m, rmse_pos=0.02, max_pos=0.1, max_yaw=0.1)
    text = str(err.value)
    assert "rmse_pos 0.0300 m > bound 0.0200 m" in text and "max_yaw 0.5000 rad > bound 0.1000 rad" in text
    assert "max_pos 0.0800" not in text.split("[")[0]  # a bound that held is not reported as failed


def test_assert_tracks_fails_on_nan():
    m = TrackingMetrics(float("nan"), float("nan"), 0.0, 0.0, 1)
    with pytest.raises(AssertionError, match="rmse_pos nan"):
        assert_tracks(m, rmse_pos=1.0)
