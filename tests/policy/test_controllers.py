"""PID (TransFuser window semantics) and RoutePlanner: hand-computed numbers."""

import math

import numpy as np
import pytest

from policy.expert.controllers import (
    SPEED_GAINS,
    TURN_GAINS,
    PIDController,
    PIDGains,
)
from policy.expert.planner import GPS_SCALE, RoutePlanner, gps_to_xy


def test_gains_are_the_reference_numbers():
    assert (TURN_GAINS.kp, TURN_GAINS.ki, TURN_GAINS.kd, TURN_GAINS.n) == (
        1.25,
        0.75,
        0.3,
        40,
    )
    assert (SPEED_GAINS.kp, SPEED_GAINS.ki, SPEED_GAINS.kd, SPEED_GAINS.n) == (
        5.0,
        0.5,
        1.0,
        40,
    )


@pytest.mark.parametrize("gains", [TURN_GAINS, SPEED_GAINS])
def test_constant_error_step_response(gains):
    """e = 1 for k steps: u_k = KP + KI min(k, n)/n + KD [k == 1]."""
    pid = PIDController(gains)
    for k in range(1, 61):
        u = pid.step(1.0)
        want = gains.kp + gains.ki * min(k, gains.n) / gains.n + gains.kd * (k == 1)
        assert u == pytest.approx(want, abs=1e-12), k
    # the turn loop after 40 steps: 1.25 + 0.75 = 2.0; speed: 5.5
    assert u == pytest.approx(gains.kp + gains.ki, abs=1e-12)


def test_turn_pid_first_steps_by_hand():
    pid = PIDController(TURN_GAINS)
    assert pid.step(0.1) == pytest.approx(1.25 * 0.1 + 0.75 * 0.1 / 40 + 0.3 * 0.1)
    # e = 0.3: integral (0.1 + 0.3) / 40, derivative 0.2
    assert pid.step(0.3) == pytest.approx(0.375 + 0.75 * 0.01 + 0.06)
    # back to 0: only the window and the derivative -0.3
    assert pid.step(0.0) == pytest.approx(0.75 * 0.01 - 0.09)


def test_window_forgets_after_n_steps():
    pid = PIDController(PIDGains(0.0, 1.0, 0.0, 4))
    outs = [pid.step(e) for e in (4.0, 0.0, 0.0, 0.0, 0.0)]
    assert outs == pytest.approx([1.0, 1.0, 1.0, 1.0, 0.0])
    assert pid.window == (0.0, 0.0, 0.0, 0.0)


def test_speed_loop_with_clip_delta_gives_the_expert_throttle():
    """clip(target - v, 0, 0.25) from rest: 5 * 0.25 + ... is capped at 0.75."""
    pid = PIDController(SPEED_GAINS)
    u = pid.step(0.25)
    assert u == pytest.approx(5 * 0.25 + 0.5 * 0.25 / 40 + 1.0 * 0.25)
    assert min(max(u, 0.0), 0.75) == 0.75


def test_pid_window_must_be_positive():
    with pytest.raises(ValueError, match="PIDGains.n"):
        PIDGains(1.0, 0.0, 0.0, 0)


def _line(n=20, step=1.0):
    return np.stack([np.arange(n) * step, np.zeros(n)], axis=1)


def test_planner_pops_the_farthest_point_within_min_distance():
    rp = RoutePlanner(4.0, 50.0, catch_up=False)
    rp.set_route(_line())
    point, cmd = rp.run_step((0.0, 0.0))
    assert rp.head == 4  # points 1..4 are within 4 m; route[0] becomes point 4
    assert point.tolist() == [5.0, 0.0] and cmd == 4
    point, _ = rp.run_step((10.2, 0.5))
    assert rp.head == 14 and point.tolist() == [15.0, 0.0]


def test_planner_max_distance_limits_the_window():
    """TF examines point i while the route length up to i - 1 is <= max_distance."""
    rp = RoutePlanner(4.0, 3.0, catch_up=False)
    rp.set_route(_line())
    rp.run_step((10.0, 0.0))  # points 1..4 examined (length to 3 is 3 m): none near
    assert rp.head == 0
    rp = RoutePlanner(7.5, 25.0, catch_up=False)
    rp.set_route(_line(5, 10.0))  # 0, 10, 20, 30, 40
    assert rp.run_step((12.0, 0.0))[0].tolist() == [20.0, 0.0]


def test_planner_keeps_two_points_and_returns_the_last():
    rp = RoutePlanner(4.0, 50.0)
    rp.set_route(_line(3))
    assert rp.run_step((5.0, 0.0))[0].tolist() == [2.0, 0.0]
    assert len(rp) == 2
    one = RoutePlanner(4.0, 50.0)
    one.set_route([[1.0, 2.0]])
    assert one.run_step((0.0, 0.0))[0].tolist() == [1.0, 2.0]


def test_catch_up_recovers_a_pushed_car():
    """5 m to the side, TF never pops; catch_up moves the head to the nearest point."""
    tf = RoutePlanner(4.0, 50.0, catch_up=False)
    ours = RoutePlanner(4.0, 50.0)
    for rp in (tf, ours):
        rp.set_route(_line(40))
    assert tf.run_step((12.0, 5.0))[0].tolist() == [1.0, 0.0]
    assert ours.run_step((12.0, 5.0))[0].tolist() == [13.0, 0.0]


def test_gps_scale():
    xy = gps_to_xy(np.array([[1e-4, 2e-4, 0.0]]))
    assert xy[0] == pytest.approx([1e-4 * GPS_SCALE[0], 2e-4 * GPS_SCALE[1]])
    assert GPS_SCALE[0] == pytest.approx(111324.60662786)
    assert math.isclose(GPS_SCALE[1], 111319.490945)


def test_planner_rejects_bad_routes():
    with pytest.raises(ValueError, match="K >= 1"):
        RoutePlanner(4.0, 50.0).set_route(np.zeros((0, 2)))
    with pytest.raises(ValueError, match="min_distance"):
        RoutePlanner(0.0, 4.0)
