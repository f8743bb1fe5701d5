"""Control policies that fuse the MLP agent and the PID agent (x13, s13).

As the paper's Algorithm 2 and its code's ``mlp_pid_control`` (``x13/model.py`` of
oskarnatan/end-to-end-driving). An agent is *active* when its throttle >=
``min_act_thrt`` (0.2). With the blends
``s = clip(cw_pid[0] ps + cw_mlp[0] ms, -1, 1)`` and
``t = clip(cw_pid[1] pt + cw_mlp[1] mt, 0, max_throttle)``:

- ``one_of`` (default, Algorithm 2): both active -> (s, t, 0); only PID active ->
  (ps, pt, 0); only MLP active -> (ms, mt, 0); neither -> (s, 0, b) with the stop
  brake ``b = clip(cw_pid[2] * 1 + cw_mlp[2] mb, 0, 1)`` (PID brake = 1).
- ``both_must``: (s, t, 0) if both active, else (s, 0, b).
- ``pid_only``: (ps, pt, 0) if PID active, else (ps, 0, 1).
- ``mlp_only``: (ms, mt, 0) if MLP active, else (ms, 0, mb).

On a stop the paper's code keeps the steer (blended / agent's) while Algorithm 2's
text says steering = 0; ``zero_steer_on_stop=True`` gives the text's version.
No torch.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

POLICIES = ("one_of", "both_must", "pid_only", "mlp_only")
MIN_ACTIVE_THROTTLE = 0.2
MAX_THROTTLE = 0.75
CONTROL_TASKS = ("wp", "str", "thr", "brk")

Triple = tuple[float, float, float]


def controller_weights(
    loss_weights: Sequence[float] | Mapping[str, float],
) -> tuple[Triple, Triple]:
    """Controller blend weights from the MGN loss weights (the paper code's x13 config).

    ``cw_pid = [w_wp/(w_wp+w_str), w_wp/(w_wp+w_thr), w_wp/(w_wp+w_brk)]``,
    ``cw_mlp = 1 - cw_pid`` (steer, throttle, brake).

    Args:
        loss_weights: [wp, str, thr, brk]; or the 7 x13 weights in task order
            [seg, wp, str, thr, brk, redl, stops]; or a task -> weight mapping.

    Returns:
        (cw_pid, cw_mlp), each (steer, throttle, brake).
    """
    if isinstance(loss_weights, Mapping):
        missing = [k for k in CONTROL_TASKS if k not in loss_weights]
        if missing:
            raise ValueError(
                f"controller_weights: expected weights for {CONTROL_TASKS}: missing "
                f"{missing}; to fix, pass the x13/s13 loss weights"
            )
        w = [float(loss_weights[k]) for k in CONTROL_TASKS]
    else:
        vals = [float(v) for v in loss_weights]
        if len(vals) == 7:
            vals = vals[1:5]
        if len(vals) != 4:
            raise ValueError(
                f"controller_weights: expected 4 weights [wp, str, thr, brk] or the 7 "
                f"x13 weights: got {len(vals)}; to fix, pass checkpoint loss_weights"
            )
        w = vals
    wp = w[0]
    cw_pid = tuple(wp / (wp + w[i]) for i in (1, 2, 3))
    cw_mlp = tuple(1.0 - c for c in cw_pid)
    return cw_pid, cw_mlp  # type: ignore[return-value]


def fuse(
    policy: str,
    pid: Sequence[float],
    mlp: Sequence[float],
    cw_pid: Sequence[float] = (0.5, 0.5, 0.5),
    cw_mlp: Sequence[float] = (0.5, 0.5, 0.5),
    *,
    min_act_thrt: float = MIN_ACTIVE_THROTTLE,
    max_throttle: float = MAX_THROTTLE,
    zero_steer_on_stop: bool = False,
) -> Triple:
    """Final (steer, throttle, brake) from the PID and MLP agents.

    Args:
        policy: one of ``POLICIES``.
        pid: PID agent (steer, throttle, brake); its brake is not used (the policy
            sets PID brake = 1 on a stop, as the paper's code).
        mlp: MLP agent (steer [-1, 1], throttle [0, 0.75], brake [0, 1]).
        cw_pid: PID blend weights (steer, throttle, brake).
        cw_mlp: MLP blend weights (steer, throttle, brake).
        min_act_thrt: an agent is active when its throttle >= this.
        max_throttle: ceiling of the blended throttle.
        zero_steer_on_stop: steer 0 when stopping (Algorithm 2's text); the code
            (default) keeps the steer.

    Returns:
        (steer, throttle, brake) as floats.
    """
    ps, pt, _ = (float(v) for v in pid)
    ms, mt, mb = (float(v) for v in mlp)
    cp = [float(v) for v in cw_pid]
    cm = [float(v) for v in cw_mlp]
    pid_on, mlp_on = pt >= min_act_thrt, mt >= min_act_thrt
    blend_s = float(np.clip(cp[0] * ps + cm[0] * ms, -1.0, 1.0))
    blend_t = float(np.clip(cp[1] * pt + cm[1] * mt, 0.0, max_throttle))
    stop_b = float(np.clip(cp[2] * 1.0 + cm[2] * mb, 0.0, 1.0))

    if policy == "one_of":
        if pid_on and not mlp_on:
            out, stop = (ps, pt, 0.0), False
        elif mlp_on and not pid_on:
            out, stop = (ms, mt, 0.0), False
        elif not (pid_on or mlp_on):
            out, stop = (blend_s, 0.0, stop_b), True
        else:
            out, stop = (blend_s, blend_t, 0.0), False
    elif policy == "both_must":
        stop = not (pid_on and mlp_on)
        out = (blend_s, 0.0, stop_b) if stop else (blend_s, blend_t, 0.0)
    elif policy == "pid_only":
        stop = not pid_on
        out = (ps, 0.0, 1.0) if stop else (ps, pt, 0.0)
    elif policy == "mlp_only":
        stop = not mlp_on
        out = (ms, 0.0, mb) if stop else (ms, mt, 0.0)
    else:
        raise ValueError(
            f"fuse: expected a control policy in {POLICIES}: got {policy!r}; to fix, "
            "pass one of those (default 'one_of')"
        )
    if zero_steer_on_stop and stop:
        out = (0.0, out[1], out[2])
    return out
