"""Interaction torques of the PS axis under MO, GC and FC1-FC4 (paper 001, Table I).

Two tasks, each simulated in closed loop (:func:`~armposture.wrist.force_control.simulate_ps_axis`)
with the user as an impedance tracking a planned PS trajectory:

* **PS task** (1 DOF, section IV-B1): from the centre to the left target and
  back, then to the right target and back, 3 times; AA and FE locked. The
  amplitude and timing are not given by the paper; we take ``0.6 rad`` and
  ``0.5 s`` per centre-target movement (pauses 0.15 s at a target, 0.5 s at the
  centre), chosen so that the MO row lands near the paper's (it fixes the task);
  the GC and FC rows are then predictions of the model.
* **3-DOF task** (clock game, section IV-B2): the joint trajectories are those a
  simulated subject produces under the loading model of
  :mod:`armposture.wrist.clock_game` for that condition (the subject's torsion
  depends on how heavy the PS axis feels). AA and FE are free (motors off in every
  condition, eq 4); their configuration and motion load the PS axis through
  :func:`~armposture.wrist.inmotion3.ps_coupling_torque`, which the user supplies
  and the load cell senses (eq 6). Paper 001 leaves AA/FE out of the control law
  (eqs 4-5), not out of the sensed torque.

The robot carries the residual torque ``tau_0 = 0.219 N m`` of eq 7 (section
III-C) in every condition (:data:`~armposture.wrist.inmotion3.PAPER_PS_AXIS`).
Pass ``robot=replace(PAPER_PS_AXIS, offset=0.0)`` and ``distal=None`` for the
model without either (the model of earlier releases).

Peak and mean are ``max |tau|`` and ``mean |tau|`` of the load-cell torque over
a trial; Table I gives the mean and SD over subjects.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Any

import numpy as np

from .._validation import (
    as_array,
    as_float,
    as_generator,
    as_instances,
    as_int,
    as_int_list,
    as_names,
    as_number_list,
    check_instance,
)
from ..exceptions import InputError
from .clock_game import (
    PAPER_LIKE_SUBJECTS,
    ClockGame,
    SimulatedSubject,
    min_jerk,
    robot_torsional_stiffness,
    simulate_trials,
)
from .force_control import (
    TABLE_I_CONDITIONS,
    Condition,
    HumanImpedance,
    perceived_dynamics,
    simulate_ps_axis,
)
from .inmotion3 import (
    CONTROL_RATE,
    PAPER_DISTAL_LOAD,
    PAPER_PS_AXIS,
    DistalLoad,
    PSAxisParameters,
    ps_coupling_torque,
)

__all__ = [
    "PAPER_TABLE_I",
    "TorqueRow",
    "ps_task_plan",
    "clock_task_plan",
    "clock_task_joints",
    "CellComparison",
    "compare_with_paper",
    "mo_to_gc_change",
    "without_residual_and_coupling",
    "torque_statistics",
    "torque_table",
    "torque_table_loads",
    "REFERENCE_LEVER",
    "CouplingSensitivity",
    "coupling_sensitivity",
    "SeedSpread",
    "spread_over_seeds",
]

#: Table I of paper 001: (peak PS, peak 3-DOF, mean PS, mean 3-DOF), (mean, SD) [N m].
PAPER_TABLE_I: dict[str, tuple[tuple[float, float], ...]] = {
    "MO": ((1.306, 0.055), (0.553, 0.441), (0.427, 0.071), (0.167, 0.131)),
    "GC": ((0.598, 0.099), (0.522, 0.198), (0.230, 0.038), (0.158, 0.062)),
    "FC1": ((0.206, 0.059), (0.155, 0.009), (0.072, 0.012), (0.056, 0.004)),
    "FC2": ((0.181, 0.048), (0.151, 0.185), (0.061, 0.017), (0.049, 0.004)),
    "FC3": ((0.162, 0.028), (0.139, 0.021), (0.057, 0.007), (0.043, 0.004)),
    "FC4": ((0.135, 0.024), (0.108, 0.014), (0.081, 0.066), (0.037, 0.002)),
}


def ps_task_plan(
    amplitude: float = 0.6,
    movement_time: float = 0.5,
    target_dwell: float = 0.15,
    centre_dwell: float = 0.5,
    n_pairs: int = 3,
    rate: float = CONTROL_RATE,
) -> np.ndarray:
    """Planned PS angle of the 1-DOF task [rad], shape ``(n,)``.

    From the centre to the left target (+amplitude) and back, then to the right
    target (-amplitude) and back, ``n_pairs`` times; minimum-jerk movements.

    Args:
        amplitude: target angle [rad].
        movement_time: duration of each centre-target movement [s].
        target_dwell: pause at a target [s].
        centre_dwell: pause at the centre [s].
        n_pairs: left-right pairs.
        rate: sampling rate [Hz].

    Returns:
        The plan, starting and ending at rest at 0.
    """
    amplitude = as_float(amplitude, "amplitude", unit="rad")
    movement_time = as_float(movement_time, "movement_time", low=0.0, low_open=True, unit="s")
    target_dwell = as_float(target_dwell, "target_dwell", low=0.0, unit="s")
    centre_dwell = as_float(centre_dwell, "centre_dwell", low=0.0, unit="s")
    n_pairs = as_int(n_pairs, "n_pairs", low=1)
    rate = as_float(rate, "rate", low=0.0, low_open=True, unit="Hz")
    tau = np.arange(0.0, movement_time, 1.0 / rate) / movement_time
    s = min_jerk(tau)
    centre = np.zeros(int(centre_dwell * rate))
    parts = [centre]
    for _ in range(n_pairs):
        for sign in (1.0, -1.0):
            a = sign * amplitude
            parts += [a * s, np.full(int(target_dwell * rate), a), a * (1.0 - s), centre]
    return np.concatenate(parts)


def clock_task_joints(
    subject: SimulatedSubject,
    condition: Condition,
    rng: np.random.Generator,
    *,
    robot: PSAxisParameters = PAPER_PS_AXIS,
    estimates: PSAxisParameters = PAPER_PS_AXIS,
    rate: float = CONTROL_RATE,
    n_targets: int = 8,
) -> np.ndarray:
    """Joint trajectories ``(q_PS, q_AA, q_FE)`` of one clock-game trial [rad].

    Args:
        subject: simulated subject.
        condition: MO, GC or FC.
        rng: random generator.
        robot: true PS dynamics.
        estimates: controller's estimates.
        rate: sampling rate [Hz].
        n_targets: peripheral targets (8; fewer for quick runs).

    Returns:
        Shape ``(n, 3)``, starting from rest at 0 (a 0.5 s minimum-jerk ramp).
    """
    check_instance(subject, "subject", SimulatedSubject)
    check_instance(condition, "condition", Condition)
    as_generator(rng, "rng")
    check_instance(robot, "robot", PSAxisParameters)
    check_instance(estimates, "estimates", PSAxisParameters)
    game = ClockGame(rate=rate, n_targets=n_targets)
    k_r = robot_torsional_stiffness(perceived_dynamics(condition, robot, estimates), game)
    out = simulate_trials(subject, rng, robot_stiffness=k_r, n_trials=1, game=game)
    q = out["q_robot"][0]
    ramp = min_jerk(np.arange(len(q)) / (0.5 * rate))  # start from rest at q = 0
    return q * ramp[:, None]


def clock_task_plan(
    subject: SimulatedSubject, condition: Condition, rng: np.random.Generator, **options: Any
) -> np.ndarray:
    """PS trajectory of one clock-game trial (the first column of :func:`clock_task_joints`).

    Args:
        subject: simulated subject.
        condition: MO, GC or FC.
        rng: random generator.
        **options: the keywords of :func:`clock_task_joints` (``robot``,
            ``estimates``, ``rate``, ``n_targets``).

    Returns:
        ``q_PS(t)`` [rad], shape ``(n,)``.
    """
    return clock_task_joints(subject, condition, rng, **options)[:, 0]


def torque_statistics(tau) -> tuple[np.ndarray, np.ndarray]:
    """Peak ``max |tau|`` and mean ``mean |tau|`` over the last axis [N m]."""
    a = np.abs(as_array(tau, "tau"))
    return a.max(axis=-1), a.mean(axis=-1)


@dataclass(frozen=True)
class TorqueRow:
    """One row of Table I: mean and SD over subjects [N m].

    Attributes:
        condition: ``"MO"``, ``"GC"``, ``"FC1"``...
        peak_ps: ``(mean, sd)`` of the peak torque, PS task.
        peak_3dof: same, clock game.
        mean_ps: ``(mean, sd)`` of the mean torque, PS task.
        mean_3dof: same, clock game.
    """

    condition: str
    peak_ps: tuple[float, float]
    peak_3dof: tuple[float, float]
    mean_ps: tuple[float, float]
    mean_3dof: tuple[float, float]


@dataclass(frozen=True)
class _TableSettings:
    """The settings of :func:`torque_table_loads` (and so of :func:`torque_table`), checked.

    Attributes: the keywords of :func:`torque_table_loads` (their defaults here).
    """

    subjects: tuple[SimulatedSubject, ...] = PAPER_LIKE_SUBJECTS
    conditions: tuple[Condition, ...] = TABLE_I_CONDITIONS
    robot: PSAxisParameters = PAPER_PS_AXIS
    estimates: PSAxisParameters = PAPER_PS_AXIS
    rate: float = CONTROL_RATE
    sensor_noise: float = 0.005
    n_pairs: int = 3
    n_targets: int = 8
    human: HumanImpedance | None = None

    def __post_init__(self) -> None:
        put = object.__setattr__
        put(self, "subjects",
            tuple(as_instances(self.subjects, "subjects", SimulatedSubject, empty=False)))
        put(self, "conditions",
            tuple(as_instances(self.conditions, "conditions", Condition, empty=False)))
        check_instance(self.robot, "robot", PSAxisParameters)
        check_instance(self.estimates, "estimates", PSAxisParameters)
        if self.human is not None:
            check_instance(self.human, "human", HumanImpedance)
        put(self, "rate", as_float(self.rate, "rate", low=0.0, low_open=True, unit="Hz"))
        put(self, "sensor_noise", as_float(self.sensor_noise, "sensor_noise", low=0.0,
                                           unit="N m"))
        put(self, "n_pairs", as_int(self.n_pairs, "n_pairs", low=1))
        put(self, "n_targets", as_int(self.n_targets, "n_targets", low=1))


def torque_table(
    rng: np.random.Generator,
    *,
    distal: DistalLoad | None = PAPER_DISTAL_LOAD,
    **options: Any,
) -> list[TorqueRow]:
    """Simulate both tasks for every subject and condition; Table I rows.

    Subjects differ in the PS task by +-10 % of amplitude and movement time
    (drawn from ``rng``) and in the clock game by their Donders styles.

    Args:
        rng: random generator.
        distal: the AA/FE parts whose coupling loads the PS axis in the 3-DOF task
            (None: no coupling).
        **options: the keywords of :func:`torque_table_loads`: ``subjects`` (3
            simulated subjects in the paper), ``conditions`` (rows MO, GC, FC1-FC4),
            ``robot`` (true PS dynamics), ``estimates`` (controller's estimates),
            ``rate`` (control rate [Hz], 200), ``sensor_noise`` (load-cell noise SD
            [N m], 0.005), ``n_pairs`` (left-right pairs of the PS task, 3),
            ``n_targets`` (targets of the clock game, 8; fewer for quick runs),
            ``human`` (the user's impedance, None).

    Returns:
        One :class:`TorqueRow` per condition.

    Raises:
        InputError: a setting of the wrong type or range (the message names it).
    """
    return torque_table_loads(rng, (distal,), **options)[0]


def torque_table_loads(
    rng: np.random.Generator, loads: Sequence[DistalLoad | None], **options: Any
) -> list[list[TorqueRow]]:
    """:func:`torque_table` for several AA/FE couplings at once, on the same draws.

    The subjects, their trajectories and the load-cell noise are drawn once (in the
    order :func:`torque_table` draws them, so ``torque_table(rng, distal=d)`` is
    ``torque_table_loads(rng, [d])[0]``); only the coupling torque of the 3-DOF task
    changes between loads (the subject's torsion depends on the felt PS dynamics,
    not on the coupling). The PS task does not depend on the coupling.

    Args:
        rng: random generator.
        loads: the couplings (None: no coupling).
        **options: keyword-only settings, each with its default:
            ``subjects`` (simulated subjects, :data:`PAPER_LIKE_SUBJECTS`),
            ``conditions`` (rows, :data:`TABLE_I_CONDITIONS`), ``robot`` (true PS
            dynamics, :data:`PAPER_PS_AXIS`), ``estimates`` (controller's estimates,
            :data:`PAPER_PS_AXIS`), ``rate`` (control rate [Hz], 200),
            ``sensor_noise`` (load-cell noise SD [N m], 0.005, one draw per subject
            shared by the loads), ``n_pairs`` (left-right pairs of the PS task, 3),
            ``n_targets`` (targets of the clock game, 8), ``human`` (the user's
            impedance, None).

    Returns:
        ``rows[i]``: the Table I rows (one :class:`TorqueRow` per condition) with
        ``loads[i]``.

    Raises:
        InputError: ``loads`` empty, or a setting of the wrong type or range.
        TypeError: an unknown keyword.
    """
    as_generator(rng, "rng")
    loads = as_instances(loads, "loads", (DistalLoad, type(None)), empty=False)
    o = _TableSettings(**options)
    subjects, conditions, rate, sensor_noise = o.subjects, o.conditions, o.rate, o.sensor_noise
    robot, estimates, human = o.robot, o.estimates, o.human
    n_pairs, n_targets = o.n_pairs, o.n_targets
    ns, nl = len(subjects), len(loads)
    scale = rng.uniform(0.9, 1.1, (ns, 2))
    plan_list = [
        ps_task_plan(0.6 * a, 0.5 * t, n_pairs=n_pairs, rate=rate) for a, t in scale
    ]
    m = max(len(p) for p in plan_list)
    ps_plans = np.stack([np.pad(p, (0, m - len(p))) for p in plan_list])

    def ms(x):
        return (float(np.mean(x)), float(np.std(x, ddof=1)) if len(x) > 1 else 0.0)

    rows: list[list[TorqueRow]] = [[] for _ in loads]
    for cond in conditions:
        sim = simulate_ps_axis(
            ps_plans, cond, control_rate=rate, robot=robot, estimates=estimates, human=human,
            sensor_noise=sensor_noise, rng=rng,
        )
        pk_ps, mn_ps = torque_statistics(sim.tau_sensed)
        joint_list = [clock_task_joints(s, cond, rng, robot=robot, estimates=estimates,
                                        rate=rate, n_targets=n_targets) for s in subjects]
        mc = max(len(c) for c in joint_list)
        joints = np.stack([np.pad(c, ((0, mc - len(c)), (0, 0))) for c in joint_list])
        qd = np.gradient(joints, 1.0 / rate, axis=1)
        qdd = np.gradient(qd, 1.0 / rate, axis=1)
        load = np.zeros((nl, ns, mc))
        for i, d in enumerate(loads):
            if d is not None:
                load[i] = ps_coupling_torque(joints, qd, qdd, d)
        noise = rng.normal(0.0, sensor_noise, (ns, mc)) if sensor_noise else None
        sim3 = simulate_ps_axis(
            np.broadcast_to(joints[..., 0], (nl, ns, mc)), cond, control_rate=rate,
            robot=robot, estimates=estimates, human=human, sensor_noise_draws=noise,
            load_torque=load,
        )
        pk_3, mn_3 = torque_statistics(sim3.tau_sensed)
        for i in range(nl):
            rows[i].append(TorqueRow(cond.name, ms(pk_ps), ms(pk_3[i]), ms(mn_ps), ms(mn_3[i])))
    return rows


_COLUMNS = ("peak_ps", "peak_3dof", "mean_ps", "mean_3dof")


@dataclass(frozen=True)
class CellComparison:
    """One cell of Table I next to the paper's.

    Attributes:
        condition: row (``"MO"``...).
        column: ``"peak_ps"``, ``"peak_3dof"``, ``"mean_ps"`` or ``"mean_3dof"``.
        model: simulated mean over subjects [N m].
        model_sd: its SD over subjects [N m].
        paper: the paper's mean [N m].
        paper_sd: the paper's SD [N m].
        difference: ``model - paper`` [N m].
        relative_pct: ``100 (model - paper) / paper``.
    """

    condition: str
    column: str
    model: float
    model_sd: float
    paper: float
    paper_sd: float
    difference: float
    relative_pct: float


def compare_with_paper(rows: list[TorqueRow]) -> list[CellComparison]:
    """Every cell of the simulated Table I next to :data:`PAPER_TABLE_I`.

    Args:
        rows: output of :func:`torque_table`.

    Returns:
        One :class:`CellComparison` per (row, column), rows in the given order.
    """
    out = []
    for r in rows:
        paper = PAPER_TABLE_I[r.condition]
        for j, col in enumerate(_COLUMNS):
            m, sd = getattr(r, col)
            p, psd = paper[j]
            out.append(CellComparison(r.condition, col, m, sd, p, psd, m - p,
                                      100.0 * (m - p) / p))
    return out


def mo_to_gc_change(rows: list[TorqueRow] | None = None) -> dict[str, float]:
    """Relative change [%] of each column from MO to GC (model, or the paper's if None).

    Args:
        rows: output of :func:`torque_table` with an MO and a GC row; None gives the
            paper's changes (3-DOF peak -5.6 %, mean -5.4 %, section IV-B2).

    Returns:
        ``column -> 100 (GC - MO) / MO``.
    """
    if rows is None:
        mo, gc = PAPER_TABLE_I["MO"], PAPER_TABLE_I["GC"]
        return {c: 100.0 * (gc[j][0] / mo[j][0] - 1.0) for j, c in enumerate(_COLUMNS)}
    by = {r.condition: r for r in rows}
    return {c: 100.0 * (getattr(by["GC"], c)[0] / getattr(by["MO"], c)[0] - 1.0)
            for c in _COLUMNS}


def without_residual_and_coupling() -> dict:
    """Keyword arguments of :func:`torque_table` for the model without ``tau_0`` and coupling."""
    return {"robot": replace(PAPER_PS_AXIS, offset=0.0),
            "estimates": replace(PAPER_PS_AXIS, offset=0.0), "distal": None}


@dataclass(frozen=True)
class SeedSpread:
    """A statistic over seeds: mean, spread and the values.

    Attributes:
        values: one value per seed, shape ``(n_seeds,)``.
        mean: their mean.
        sd: their SD (``ddof=1``; 0 for one seed).
        low: the smallest value.
        high: the largest value.
    """

    values: tuple[float, ...]
    mean: float
    sd: float
    low: float
    high: float

    @property
    def n(self) -> int:
        """Number of seeds."""
        return len(self.values)


def spread_over_seeds(values) -> SeedSpread:
    """Mean, SD (``ddof=1``) and range of per-seed values.

    Args:
        values: one number per seed, shape ``(n,)``, ``n >= 1``, finite.

    Returns:
        A :class:`SeedSpread`.

    Raises:
        InputError: if empty or not finite.
    """
    v = as_array(values, "values").ravel()
    if v.size == 0:
        raise InputError(f"values must be a non-empty set of finite numbers, got {v.tolist()}.")
    sd = float(np.std(v, ddof=1)) if v.size > 1 else 0.0
    return SeedSpread(tuple(map(float, v)), float(v.mean()), sd, float(v.min()), float(v.max()))


#: Lever of the coupling read from paper 001 (``l`` of Fig 4) [m], the reference of a
#: fixed-mass lever study.
REFERENCE_LEVER = 0.100


@dataclass(frozen=True)
class CouplingSensitivity:
    """Table I cells against the size and lever of the AA/FE coupling, over seeds.

    Attributes:
        scales: coupling size as a fraction of the PS terms, shape ``(n_scales,)``:
            at the reference lever ``l = 0.1 m``, ``gravity_moment = scale g_PS`` and
            ``inertia = scale B_PS``.
        levers: distance of the distal centre of mass from the FE axis [m],
            shape ``(n_levers,)``.
        holds: what stays fixed when the lever changes, ``"moment"`` (the gravity
            moment ``scale g_PS`` about the FE axis) and/or ``"mass"`` (the distal
            mass of the reference lever: the moment grows as ``l / 0.1 m``); the
            inertia stays ``scale B_PS`` in both.
        seeds: the seeds (generator ``default_rng([seed, 300])`` each).
        conditions: the rows (``"MO"``, ``"GC"``...).
        cells: mean over subjects, shape ``(n_seeds, n_holds, n_scales, n_levers,
            n_conditions, 4)``, columns ``peak_ps, peak_3dof, mean_ps, mean_3dof`` [N m].
    """

    scales: tuple[float, ...]
    levers: tuple[float, ...]
    holds: tuple[str, ...]
    seeds: tuple[int, ...]
    conditions: tuple[str, ...]
    cells: np.ndarray

    def cell(self, condition: str, column: str, hold: str = "moment") -> np.ndarray:
        """One cell, shape ``(n_seeds, n_scales, n_levers)`` [N m]."""
        return self.cells[:, self.holds.index(hold), ..., self.conditions.index(condition),
                          _COLUMNS.index(column)]

    def mo_to_gc_change(self, column: str, hold: str = "moment") -> np.ndarray:
        """``100 (GC - MO) / MO`` [%] of a column, shape ``(n_seeds, n_scales, n_levers)``."""
        return 100.0 * (self.cell("GC", column, hold) / self.cell("MO", column, hold) - 1.0)


def coupling_sensitivity(
    seeds: Sequence[int],
    scales: Sequence[float] = (0.0, 0.05, 0.1, 0.2),
    levers: Sequence[float] = (0.05, 0.1, 0.2),
    *,
    holds: Sequence[str] = ("moment", "mass"),
    conditions: tuple[Condition, ...] = TABLE_I_CONDITIONS,
    robot: PSAxisParameters = PAPER_PS_AXIS,
    **table_kw,
) -> CouplingSensitivity:
    """Table I over seeds for a grid of AA/FE couplings (size x lever).

    Each seed runs :func:`torque_table_loads` on ``default_rng([seed, 300])`` (the
    study's generator): the draws are shared by every coupling of the grid, and the
    grid point ``(0.1, 0.1 m)`` is :data:`~armposture.wrist.inmotion3.PAPER_DISTAL_LOAD`.
    At a fixed gravity moment the lever enters only through ``c / l`` (the offset
    ``c`` of the FE axis from the AA axis, :func:`ps_coupling_torque`); at a fixed
    mass the gravity moment is proportional to it.

    Args:
        seeds: seeds, at least one.
        scales: coupling sizes, fractions of ``g_PS`` and ``B_PS`` (>= 0).
        levers: ``com_distance`` values [m] (> 0).
        holds: ``"moment"`` and/or ``"mass"`` (:class:`CouplingSensitivity`).
        conditions: rows; MO and GC are needed for :meth:`CouplingSensitivity.mo_to_gc_change`.
        robot: true PS dynamics (its ``gravity`` and ``inertia`` set the scale).
        **table_kw: further keywords of :func:`torque_table_loads` (``n_pairs``,
            ``n_targets``, ``subjects``...).

    Returns:
        A :class:`CouplingSensitivity`.

    Raises:
        InputError: no seeds, a negative scale, a non-positive lever or an unknown hold.
    """
    seeds = as_int_list(seeds, "seeds", low=0)
    scales = as_number_list(scales, "scales", low=0.0)
    levers = as_number_list(levers, "levers", low=0.0, low_open=True, unit="m")
    holds = as_names(holds, "holds", ("moment", "mass"), empty=False)
    conditions = tuple(as_instances(conditions, "conditions", Condition, empty=False))
    check_instance(robot, "robot", PSAxisParameters)
    loads = [DistalLoad(s * robot.gravity * (1.0 if h == "moment" else lv / REFERENCE_LEVER),
                        s * robot.inertia, lv)
             for h in holds for s in scales for lv in levers]
    shape = (len(holds), len(scales), len(levers))
    cells = np.zeros((len(seeds), *shape, len(conditions), 4))
    for k, seed in enumerate(seeds):
        per_load = torque_table_loads(np.random.default_rng([seed, 300]), loads,
                                      conditions=conditions, robot=robot, **table_kw)
        for i, rows in enumerate(per_load):
            for j, r in enumerate(rows):
                i_hold, i_scale, i_lever = (int(x) for x in np.unravel_index(i, shape))
                cells[k, i_hold, i_scale, i_lever, j] = [getattr(r, c)[0] for c in _COLUMNS]
    return CouplingSensitivity(scales, levers, holds, seeds, tuple(c.name for c in conditions),
                               cells)
