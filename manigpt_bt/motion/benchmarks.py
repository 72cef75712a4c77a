"""The motion benchmarks behind ``manigpt-bt bench ik|plan|grasp``: protocols and figures.

IK: targets are the tool poses of random configurations (uniform in the joint limits, endless
joints in [-pi, pi], self-collision-free), so every target is reachable. The solver starts
from Kinova's Home configuration, a fixed nominal pose, not from the configuration that made
the target, then restarts from random configurations, as it would on the robot. pybullet's
``calculateInverseKinematics`` gets the same targets, the same rest pose (Home) and the same
tolerances, checked with the same forward kinematics.

Planning: start and goal are random collision-free configurations with the tool above the
table, among the objects of a scene placed by the scene generator.

Grasp: random scenes in the simulator; every graspable object is requested in turn, with the
real skills and the shipped grasp.yaml, and handed over.
"""

from __future__ import annotations

import time
from collections import Counter
from typing import Any

import numpy as np

from manigpt_bt.motion.collision import CollisionWorld, Obstacle
from manigpt_bt.motion.ik import IKOptions, IKSolver
from manigpt_bt.motion.kinematics import ArmModel
from manigpt_bt.motion.pose import pose_error


def _stats_ms(seconds: list[float], prefix: str = "") -> dict[str, float]:
    ms = np.asarray(seconds, dtype=float) * 1e3
    if len(ms) == 0:
        return {f"{prefix}median_ms": float("nan"), f"{prefix}p95_ms": float("nan"), f"{prefix}p99_ms": float("nan")}
    return {f"{prefix}median_ms": round(float(np.median(ms)), 4),
            f"{prefix}p95_ms": round(float(np.percentile(ms, 95)), 4),
            f"{prefix}p99_ms": round(float(np.percentile(ms, 99)), 4)}


class _Clock:
    """Wall-clock and this thread's CPU time of one timed call (s).

    Both are reported: on a machine shared with other jobs the wall clock measures the queue for
    a core as much as the solver; the thread's CPU time measures the solver.
    """

    def __enter__(self) -> _Clock:
        self.wall0, self.cpu0 = time.perf_counter(), time.thread_time()
        return self

    def __exit__(self, *exc: Any) -> None:
        self.wall_s = time.perf_counter() - self.wall0
        self.cpu_s = time.thread_time() - self.cpu0


def _load_average() -> float | None:
    import os

    try:
        return round(os.getloadavg()[0], 2)
    except OSError:
        return None


def random_reachable_targets(arm: ArmModel, world: CollisionWorld, n: int, rng: np.random.Generator) -> list:
    """``n`` (q, base_T_tool) pairs from random self-collision-free configurations."""
    out = []
    while len(out) < n:
        q = arm.random_configuration(rng)
        if world.is_valid(q):
            out.append((q, arm.forward_kinematics(q)))
    return out


def bench_ik(robot: Any, n: int, seed: int = 0, with_pybullet: bool = True) -> dict[str, Any]:
    """Success rate and solve times of :class:`IKSolver` (and pybullet's IK) on ``n`` reachable poses."""
    arm = ArmModel.from_robot_config(robot)
    world = CollisionWorld(arm, seed=seed)  # self-collision only: the targets come without a scene
    options = IKOptions()
    solver = IKSolver(arm, options, is_collision_free=world.is_valid, describe_collision=world.describe)
    rng = np.random.default_rng(seed)
    targets = random_reachable_targets(arm, world, n, rng)
    home = robot.pose("home")
    ok, times, cpu, iterations = 0, [], [], []
    from manigpt_bt.errors import IKError

    for _, base_T_tool in targets:
        with _Clock() as clock:
            try:
                result = solver.solve(base_T_tool, home, rng)
                ok += 1
                iterations.append(result.iterations)
            except IKError:
                pass
        times.append(clock.wall_s)
        cpu.append(clock.cpu_s)
    out: dict[str, Any] = {
        "n": n, "seed": seed, "start": "home (fixed nominal), then random restarts",
        "position_tolerance_m": options.position_tolerance_m,
        "orientation_tolerance_rad": options.orientation_tolerance_rad,
        "load_average_1min": _load_average(),
        "pinocchio_dls": {"success_rate": round(ok / n, 4), **_stats_ms(times), **_stats_ms(cpu, "cpu_"),
                          "median_iterations": float(np.median(iterations)) if iterations else None},
    }
    if with_pybullet:
        out["pybullet"] = _bench_pybullet_ik(robot, arm, targets, home, options)
    return out


def _bench_pybullet_ik(robot: Any, arm: ArmModel, targets: list, home: np.ndarray, options: IKOptions) -> dict:
    import pybullet as pb

    client = pb.connect(pb.DIRECT)
    try:
        body = pb.loadURDF(str(robot.urdf), useFixedBase=True, physicsClientId=client)
        names = {pb.getJointInfo(body, j, physicsClientId=client)[1].decode(): j
                 for j in range(pb.getNumJoints(body, physicsClientId=client))}
        links = {pb.getJointInfo(body, j, physicsClientId=client)[12].decode(): j
                 for j in range(pb.getNumJoints(body, physicsClientId=client))}
        tool = links[robot.tool_frame]
        movable = [j for j in range(pb.getNumJoints(body, physicsClientId=client))
                   if pb.getJointInfo(body, j, physicsClientId=client)[2] != pb.JOINT_FIXED]
        arm_index = [movable.index(names[n]) for n in robot.arm_joints]
        rest = [0.0] * len(movable)
        for k, i in enumerate(arm_index):
            rest[i] = float(home[k])
        ok, times, cpu = 0, [], []
        for _, base_T_tool in targets:
            for j, value in zip(movable, rest, strict=False):  # the same start as ours: Home
                pb.resetJointState(body, j, value, physicsClientId=client)
            quat = _quaternion_xyzw(base_T_tool.rotation)
            with _Clock() as clock:
                # Without null-space limits: with lowerLimits/upperLimits/restPoses it solved fewer poses here.
                sol = pb.calculateInverseKinematics(body, tool, base_T_tool.translation.tolist(), quat,
                                                    maxNumIterations=100, residualThreshold=1e-5,
                                                    physicsClientId=client)
            times.append(clock.wall_s)
            cpu.append(clock.cpu_s)
            q = np.array([sol[i] for i in arm_index])
            pos, rot = pose_error(arm.forward_kinematics(q), base_T_tool)
            if (pos <= options.position_tolerance_m and rot <= options.orientation_tolerance_rad
                    and arm.within_limits(q, 1e-6)):
                ok += 1
        return {"success_rate": round(ok / len(targets), 4), **_stats_ms(times), **_stats_ms(cpu, "cpu_"),
                "settings": "from home, maxNumIterations=100, residualThreshold=1e-5, one call per pose"}
    finally:
        pb.disconnect(physicsClientId=client)


def _quaternion_xyzw(R: np.ndarray) -> list[float]:
    import pinocchio as pin

    q = pin.Quaternion(R)
    return [q.x, q.y, q.z, q.w]


def clutter_obstacles(robot: Any, seed: int) -> tuple[str, list[Obstacle]]:
    """The objects of a randomly chosen scene, placed by the scene generator, as obstacles."""
    import pinocchio as pin

    from manigpt_bt.robot.scenes import load_catalogue, load_scenes, place_scene

    catalogue = load_catalogue()
    scenes = load_scenes(None, catalogue)
    names = sorted(scenes)
    name = names[seed % len(names)]
    out = []
    for placed in place_scene(scenes[name], catalogue, robot, seed):
        T = placed.base_T_object
        out.append(Obstacle(placed.label, "box", pin.SE3(T[:3, :3], T[:3, 3]),
                            tuple(float(v) for v in placed.spec.extent_m)))
    return name, out


def bench_plan(robot: Any, n: int, seed: int = 0, options: Any = None) -> dict[str, Any]:
    """RRTConnect + simplification + timing (TOPP-RA, blended, checked) between ``n`` random pairs among a scene's objects.

    ``options`` is a :class:`~manigpt_bt.motion.facade.MotionOptions` (default: the defaults).
    """
    from manigpt_bt.errors import PlanningError
    from manigpt_bt.motion.facade import Motion
    from manigpt_bt.motion.planning import path_length_rad
    motion = Motion(robot, None, options, seed=seed)
    motion.time_path([np.zeros(robot.dof), np.full(robot.dof, 0.1)])  # imports TOPP-RA outside the clock
    rng = np.random.default_rng(seed)
    ok, times, cpu, timing_s, lengths, durations, waypoints, blends = 0, [], [], [], [], [], [], []
    scenes: Counter[str] = Counter()
    for i in range(n):
        if i % 10 == 0:  # a new table every ten queries
            name, obstacles = clutter_obstacles(robot, seed + i)
            scenes[name] += 1
            motion.world.set_obstacles([motion._table_obstacle(), *obstacles])
        start, goal = (_random_above_table(motion, rng) for _ in range(2))
        path = None
        with _Clock() as clock:
            try:
                path = motion.plan_path(goal, start)
                t1 = time.perf_counter()
                # TOPP-RA along the path blended through its corners, the blends checked as timed.
                trajectory = motion.time_path(path)
                timing_s.append(time.perf_counter() - t1)
                if len(path) > 2:
                    blends.append(motion.last_timing["blend_radius_rad"])
            except PlanningError:
                path = None
        times.append(clock.wall_s)
        cpu.append(clock.cpu_s)
        if path is not None:
            ok += 1
            lengths.append(path_length_rad(path))
            durations.append(trajectory.duration_s)
            waypoints.append(len(path))
    return {"n": n, "seed": seed, "load_average_1min": _load_average(), "scenes": dict(scenes),
            "success_rate": round(ok / n, 4), **_stats_ms(times), **_stats_ms(cpu, "cpu_"),
            "timing_median_ms": round(float(np.median(timing_s)) * 1e3, 4) if timing_s else None,
            "median_path_length_rad": round(float(np.median(lengths)), 4) if lengths else None,
            "median_waypoints": float(np.median(waypoints)) if waypoints else None,
            "median_duration_s": round(float(np.median(durations)), 3) if durations else None,
            "paths_with_corners": len(blends),
            "corners_blended": round(float(np.mean(np.asarray(blends) > 0)), 4) if blends else None}


def _random_above_table(motion: Any, rng: np.random.Generator) -> np.ndarray:
    # Below the table top is no place to plan from: the arm is mounted on it.
    while True:
        q = motion.arm.random_configuration(rng)
        if motion.world.is_valid(q) and motion.arm.forward_kinematics(q).translation[2] > 0.05:
            return q


def bench_grasp(robot: Any, scenes: int, seed: int = 0, progress: Any = None, repeats: int = 1) -> dict[str, Any]:
    """Fetch every graspable object of ``scenes`` random simulated scenes; success rate, failures, phases.

    The simulator runs lock-step (``real_time_factor=0``) and every random choice is seeded from
    ``seed`` and the scene, so one run is reproducible; ``repeats`` > 1 runs the whole benchmark
    again that many times (same seed) and reports the spread of the figures besides the first run.
    """
    runs = [_grasp_run(robot, scenes, seed, progress) for _ in range(max(1, repeats))]
    out = runs[0]
    if len(runs) > 1:
        keys = ("success_rate", "median_sim_s", "median_wall_s", "grasps")
        out["repeats"] = {k: [r[k] for r in runs] for k in keys}
        out["repeats"]["identical_outcomes"] = all(r["outcomes"] == runs[0]["outcomes"] for r in runs)
        out["repeats"]["identical_sim_s"] = all(r["sim_s"] == runs[0]["sim_s"] for r in runs)
    del out["outcomes"], out["sim_s"]
    return out


def _grasp_run(robot: Any, scenes: int, seed: int, progress: Any) -> dict[str, Any]:
    from manigpt_bt.motion.facade import Motion
    from manigpt_bt.motion.fetch import fetch
    from manigpt_bt.perception.sim_detector import SimDetector
    from manigpt_bt.robot.pybullet_backend import PyBulletBackend
    from manigpt_bt.robot.scenes import load_scenes
    from manigpt_bt.runtime.services import Services

    names = sorted(load_scenes())
    outcomes = []
    failures: Counter[str] = Counter()
    for i in range(scenes):
        name = names[(seed + i) % len(names)]
        with PyBulletBackend(robot, name, seed=seed + i, real_time_factor=0.0) as backend:
            services = Services(backend=backend, robot=robot, motion=Motion(robot, backend, seed=seed + i),
                                detector=SimDetector(backend), settings={"handover_wait_s": 1.0})
            try:
                labels = [o.label for o in backend.scene_objects() if o.graspable]
                for label in labels:
                    outcome = fetch(services, label)
                    outcomes.append((name, seed + i, outcome))
                    if not outcome.ok:
                        failures[f"{outcome.failed_node}: {outcome.reason}"] += 1
                    if progress is not None:
                        progress(name, seed + i, outcome)
            finally:
                services.executor.shutdown(wait=True)
    ok = [o for _, _, o in outcomes if o.ok]
    phases = sorted({k for o in ok for k in o.phase_sim_s} | {k for o in ok for k in o.phase_wall_s})

    def median(values: list[float]) -> float | None:
        return round(float(np.median(values)), 3) if values else None

    def mean(values: list[float]) -> float | None:
        return round(float(np.mean(values)), 3) if values else None

    return {"scenes": scenes, "seed": seed, "grasps": len(outcomes),
            "success_rate": round(len(ok) / max(1, len(outcomes)), 4),
            "failures_by_reason": dict(failures.most_common()),
            "median_wall_s": median([o.wall_s for o in ok]),
            "median_sim_s": median([o.sim_s for o in ok]),
            "p90_sim_s": round(float(np.percentile([o.sim_s for o in ok], 90)), 3) if ok else None,
            "median_compute_s": median([o.compute_s for o in ok]),
            # Where a successful fetch's seconds go, by phase (mean over the successful fetches, so
            # the phases add up to the mean fetch): simulated seconds (the arm, the gripper, the
            # person), and wall seconds, which add the computing (IK, planning: see median_compute_s).
            "mean_sim_s": mean([o.sim_s for o in ok]),
            "phase_mean_sim_s": {k: mean([o.phase_sim_s.get(k, 0.0) for o in ok]) for k in phases},
            "phase_mean_wall_s": {k: mean([o.phase_wall_s.get(k, 0.0) for o in ok]) for k in phases},
            "load_average_1min": _load_average(),
            "failed": [{"scene": s, "seed": sd, "label": o.label, "node": o.failed_node, "reason": o.reason}
                       for s, sd, o in outcomes if not o.ok],
            "outcomes": [(s, sd, o.label, o.ok, o.failed_node, o.reason) for s, sd, o in outcomes],
            "sim_s": [round(o.sim_s, 6) for _, _, o in outcomes]}
