"""Robot commands: ``sim`` (open a scene), ``perceive`` (what the wrist camera sees), and
``bench perception`` (detection recall and 3-D error over seeded scenes)."""

from __future__ import annotations

import argparse
import dataclasses
import json
import statistics
import time
from pathlib import Path
from typing import Any

from manigpt_bt.errors import UsageError


def add_commands(sub: Any, bench: Any) -> None:
    """Register ``sim``, ``perceive`` and ``bench perception``."""
    sim = sub.add_parser("sim", help="open a simulated scene (GUI to look around; DIRECT prints what is where)")
    _scene_args(sim)
    sim.add_argument("--gui", action="store_true", help="open the pybullet window (needs a display); Ctrl-C quits")
    sim.add_argument("--list", action="store_true", help="list the scenes and exit")
    sim.add_argument("--json", action="store_true", help="print the summary as JSON")
    sim.set_defaults(func=run_sim)

    perceive = sub.add_parser("perceive", help="move to the observation pose, capture and print the detections")
    _scene_args(perceive)
    perceive.add_argument("--json", action="store_true", help='print {"detections": [...]} (no masks)')
    perceive.add_argument("--image", type=Path, metavar="OUT.png", help="write the wrist image with boxes and labels")
    _detector_args(perceive)
    perceive.set_defaults(func=run_perceive)

    perception = bench.add_parser("perception", help="detection recall and 3-D error over seeded scenes")
    perception.add_argument("--scenes", type=int, default=20, help="how many seeded scenes (cycling through the "
                            "scenarios; scene i uses seed i) (default 20)")
    perception.add_argument("--robot", type=Path, default=None, help="robot settings YAML (default: the Gen3's)")
    perception.add_argument("--depth-noise-m", type=float, default=None,
                            help="standard deviation of simulated depth noise, m (default: robot.yaml's)")
    perception.add_argument("--json", action="store_true", help="print the figures as JSON")
    perception.set_defaults(func=run_bench_perception)


def _scene_args(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--scene", default="kitchen", help="scene name from the scenes file (default kitchen)")
    parser.add_argument("--seed", type=int, default=0, help="placement seed (default 0)")
    parser.add_argument("--scenes-file", type=Path, default=None, help="scenes YAML (default: the shipped one)")
    parser.add_argument("--robot", type=Path, default=None, help="robot settings YAML (default: the Gen3's)")


def _detector_args(parser: argparse.ArgumentParser) -> None:
    from manigpt_bt.runtime.commands import add_detector_options

    # --model-path: this command's older name of --detector-model.
    add_detector_options(parser, default="sim", model_aliases=("--model-path",))


def _open(args: argparse.Namespace, **kwargs: Any):
    from manigpt_bt.robot.config import load_robot_config
    from manigpt_bt.robot.pybullet_backend import PyBulletBackend

    robot = load_robot_config(args.robot)
    return PyBulletBackend(robot, args.scene, args.seed, scenes_file=args.scenes_file, **kwargs)


def run_sim(args: argparse.Namespace) -> int:
    if args.list:
        from manigpt_bt.robot.scenes import load_scenes

        for name, scene in load_scenes(args.scenes_file).items():
            labels = ", ".join(e.label for e in scene.objects)
            pick = f" (choose {scene.choose})" if scene.choose else ""
            print(f"{name}: {scene.description}{pick}: {labels}")
        return 0
    with _open(args, gui=args.gui, real_time_factor=1.0 if args.gui else 0.0) as sim:
        summary = {
            "scene": sim.scene.name, "description": sim.scene_description, "seed": args.seed,
            "objects": [{"label": o.label, "shape": o.shape, "position_m": [round(float(v), 3) for v in o.base_T_object[:3, 3]],
                         "extent_m": [round(v, 3) for v in o.extent_m], "mass_kg": o.mass_kg, "graspable": o.graspable}
                        for o in sim.scene_objects()],
        }
        if args.json:
            print(json.dumps(summary, indent=2))
        else:
            print(f"{summary['scene']}: {summary['description']} (seed {args.seed}); base frame, m")
            for o in summary["objects"]:
                x, y, z = o["position_m"]
                dx, dy, dz = o["extent_m"]
                note = "" if o["graspable"] else "  (too wide to grasp)"
                print(f"  {o['label']:<16} at ({x:+.3f}, {y:+.3f}, {z:+.3f})  size {dx:.3f} x {dy:.3f} x {dz:.3f}{note}")
        if args.gui:
            print("pybullet window open; Ctrl-C to quit")
            try:
                while sim.health().ok:
                    time.sleep(0.2)
            except KeyboardInterrupt:
                pass
    return 0


def _look(sim: Any) -> Any:
    """Move from the start pose to the observation pose and capture one frame."""
    from manigpt_bt.errors import RobotError
    from manigpt_bt.robot.backend import joint_interpolation

    handle = sim.execute(joint_interpolation(sim.joint_positions(), sim.robot.pose("observe"), sim.robot))
    if not handle.wait(120.0) or handle.error:
        raise RobotError(f"could not reach the observation pose: {handle.error or 'timeout'}")
    return sim.capture()


def run_perceive(args: argparse.Namespace) -> int:
    from manigpt_bt.runtime import factory
    from manigpt_bt.runtime.commands import runtime_config

    if args.image is not None and not args.image.parent.exists():
        raise UsageError(f"--image: the folder {args.image.parent} does not exist")
    # The simulated camera, any registered detector; names, scene and weights checked first.
    config = factory.check(runtime_config(args, backend="sim", real_time_factor=0.0))
    with _open(args, real_time_factor=0.0) as sim:
        detector = factory.build_detector(config, sim)
        frame = _look(sim)
        detections = detector.detect(frame)
    if args.json:
        print(json.dumps({"scene": args.scene, "seed": args.seed, "description": sim.scene_description,
                          "detections": [d.to_dict() for d in detections]}, indent=2))
    else:
        print(f"{sim.scene_description} (seed {args.seed}): {len(detections)} objects seen; base frame, m")
        for d in detections:
            x, y, z = d.position
            print(f"  {d.label:<16} score {d.score:.2f}  at ({x:+.3f}, {y:+.3f}, {z:+.3f})  box {list(d.bbox)}")
    if args.image is not None:
        _write_annotated(frame.rgb, detections, args.image)
        if not args.json:
            print(f"wrote {args.image}")
    return 0


def _write_annotated(rgb: Any, detections: list, path: Path) -> None:
    import cv2

    image = cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR)
    for d in detections:
        x0, y0, x1, y1 = d.bbox
        cv2.rectangle(image, (x0, y0), (x1 - 1, y1 - 1), (40, 220, 40), 2)
        text = f"{d.label} {d.score:.2f}"
        (w, h), _ = cv2.getTextSize(text, cv2.FONT_HERSHEY_SIMPLEX, 0.45, 1)
        top = max(y0 - h - 6, 0)
        cv2.rectangle(image, (x0, top), (x0 + w + 4, top + h + 6), (40, 220, 40), -1)
        cv2.putText(image, text, (x0 + 2, top + h + 2), cv2.FONT_HERSHEY_SIMPLEX, 0.45, (0, 0, 0), 1, cv2.LINE_AA)
    if not cv2.imwrite(str(path), image):
        raise UsageError(f"--image: could not write {path} (use a .png or .jpg name)")


def measure_perception(n_scenes: int, robot_path: Path | None = None,
                       depth_noise_m: float | None = None) -> dict[str, Any]:
    """Recall and 3-D error of the SimDetector over ``n_scenes`` seeded scenes.

    Scene ``i`` is scenario ``i mod len(scenarios)`` with seed ``i``; the arm starts at Home and
    moves to the observation pose, as the perceive skill does. Recall counts every object placed
    on the table (so it also measures whether the observation pose sees the whole workspace).
    """
    import numpy as np

    from manigpt_bt.perception.sim_detector import SimDetector
    from manigpt_bt.robot.config import load_robot_config
    from manigpt_bt.robot.pybullet_backend import PyBulletBackend
    from manigpt_bt.robot.scenes import load_scenes

    robot = load_robot_config(robot_path)
    if depth_noise_m is not None:
        # This run's own copy of the settings: swap in a camera with the requested noise.
        object.__setattr__(robot, "camera", dataclasses.replace(robot.camera, depth_noise_m=depth_noise_m))
    names = list(load_scenes())
    errors: list[float] = []
    placed = found = wrong = 0
    per_scene = []
    detect_s: list[float] = []
    for i in range(n_scenes):
        name = names[i % len(names)]
        with PyBulletBackend(robot, name, seed=i, real_time_factor=0.0) as sim:
            frame = _look(sim)
            start = time.perf_counter()
            detections = SimDetector(sim).detect(frame)
            detect_s.append(time.perf_counter() - start)
            truth = {o.label: o.base_T_object[:3, 3] for o in sim.scene_objects()}
        scene_errors = []
        for d in detections:
            if d.label not in truth:
                wrong += 1
                continue
            scene_errors.append(float(np.linalg.norm(d.position - truth[d.label])))
        placed += len(truth)
        found += len({d.label for d in detections} & set(truth))
        errors.extend(scene_errors)
        per_scene.append({"scene": name, "seed": i, "objects": len(truth), "detected": len(scene_errors),
                          "max_error_mm": round(1000 * max(scene_errors), 1) if scene_errors else None})
    err = np.array(errors)
    return {
        "scenes": n_scenes, "depth_noise_m": robot.camera.depth_noise_m, "objects": placed, "detected": found, "false_labels": wrong,
        "recall": round(found / placed, 4) if placed else None,
        "error_mm": {"mean": round(1000 * float(err.mean()), 2), "median": round(1000 * float(np.median(err)), 2),
                     "p95": round(1000 * float(np.quantile(err, 0.95)), 2), "max": round(1000 * float(err.max()), 2)}
        if len(err) else None,
        "within_2cm": round(float(np.mean(err < 0.02)), 4) if len(err) else None,
        "detect_ms_median": round(1000 * statistics.median(detect_s), 1) if detect_s else None,
        "per_scene": per_scene,
    }


def run_bench_perception(args: argparse.Namespace) -> int:
    if args.scenes < 1:
        raise UsageError("--scenes must be at least 1")
    if args.depth_noise_m is not None and args.depth_noise_m < 0:
        raise UsageError("--depth-noise-m must be >= 0")
    result = measure_perception(args.scenes, args.robot, args.depth_noise_m)
    if args.json:
        print(json.dumps(result, indent=2))
        return 0
    e = result["error_mm"] or {}
    print(f"perception over {result['scenes']} seeded scenes ({result['objects']} objects, "
          f"depth noise {result['depth_noise_m']} m): "
          f"recall {result['recall']:.3f}, false labels {result['false_labels']}")
    print(f"  3-D centre error (mm): mean {e.get('mean')}, median {e.get('median')}, p95 {e.get('p95')}, "
          f"max {e.get('max')}; within 2 cm: {result['within_2cm']:.3f}")
    print(f"  detection time: median {result['detect_ms_median']} ms per frame")
    for s in result["per_scene"]:
        print(f"  {s['scene']:<13} seed {s['seed']:>2}: {s['detected']}/{s['objects']} found, "
              f"max error {s['max_error_mm']} mm")
    return 0
