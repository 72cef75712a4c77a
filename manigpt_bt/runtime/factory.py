"""One way in for every backend: the registry of robot backends and detectors, and the factory
that builds a run's :class:`~manigpt_bt.runtime.services.Services` from a :class:`RuntimeConfig`.

    config = RuntimeConfig(backend="kortex", detector="owlv2",
                           detector_settings=DetectorSettings(model_dir=Path("/opt/owlv2")))
    services = build_services(config)      # checks, loads the model, builds the detector, connects
    try:
        ...
    finally:
        close_services(services)

``manigpt-bt run``, ``manigpt-bt daemon`` and the tests all come through here.

**Adding a backend or a detector** is one module plus one line below. The module defines

- a backend: ``backend_from_config(config, robot) -> RobotBackend`` (not yet entered; the
  factory enters it), and optionally ``check_backend_config(config)``;
- a detector: ``detector_from_config(config, backend) -> Detector``, and optionally
  ``check_detector_config(config)``.

The ``check_*`` functions run before anything slow (the decision model, a simulator, a
connection to the arm) and raise :class:`~manigpt_bt.errors.ConfigError` (exit status 2) naming
what is missing. Registry entries name their module as a string, so a module is imported only
when its name is asked for: ``kortex_api``, ``transformers`` and pybullet stay unloaded otherwise.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass, replace
from types import ModuleType
from typing import Any

from manigpt_bt.errors import UsageError
from manigpt_bt.runtime.config import RuntimeConfig
from manigpt_bt.runtime.services import Services


@dataclass(frozen=True)
class Component:
    """A registered backend or detector: the module that builds it and one line about it.

    Backends: ``default_detector`` is the detector used when none is named (None: the user must
    name one). Detectors: ``backends`` lists the backends it works with (empty: any with a
    camera); ``needs_backend`` builds it after the backend (it reads from it) — else before, so
    a detector that fails to load never leaves an arm connected.
    """

    module: str
    summary: str
    default_detector: str | None = None
    backends: tuple[str, ...] = ()
    needs_backend: bool = False

    def load(self) -> ModuleType:
        return importlib.import_module(self.module)


#: Robot backends by ``--backend`` name.
BACKENDS: dict[str, Component] = {
    "sim": Component("manigpt_bt.robot.sim_backend", "pybullet simulation of the Gen3 in a scene",
                     default_detector="sim"),
    "kortex": Component("manigpt_bt.robot.kortex_backend",
                        "a real Gen3 through Kinova's kortex_api (installed by hand; needs --detector)"),
}

#: Detectors by ``--detector`` name.
DETECTORS: dict[str, Component] = {
    "sim": Component("manigpt_bt.perception.sim_detector", "the simulator's segmentation buffer (sim backend only)",
                     backends=("sim",), needs_backend=True),
    "owlv2": Component("manigpt_bt.perception.owlv2",
                       "OWLv2 open-vocabulary detection, the catalogue's labels as queries; "
                       "weights from --detector-model DIR"),
}


def backend_names() -> list[str]:
    return list(BACKENDS)


def detector_names() -> list[str]:
    return list(DETECTORS)


def describe() -> str:
    """Every backend and detector with its line (for help texts)."""
    lines = ["backends:"] + [f"  {n:<8} {c.summary}" for n, c in BACKENDS.items()]
    lines += ["detectors:"] + [f"  {n:<8} {c.summary}" for n, c in DETECTORS.items()]
    return "\n".join(lines)


def resolve(config: RuntimeConfig) -> RuntimeConfig:
    """``config`` with its detector filled in; :class:`UsageError` (exit 2) for an unknown name
    or a detector that does not work with the backend. Imports nothing."""
    if config.backend not in BACKENDS:
        raise UsageError(f"unknown backend {config.backend!r}; backends: {', '.join(BACKENDS)}")
    backend = BACKENDS[config.backend]
    detector = config.detector
    if detector is None:
        detector = backend.default_detector
        if detector is None:
            usable = [n for n, c in DETECTORS.items() if not c.backends or config.backend in c.backends]
            raise UsageError(f"the {config.backend} backend has no default detector: name one with --detector "
                             f"({', '.join(usable)}; e.g. --detector owlv2 --detector-model DIR)")
    if detector not in DETECTORS:
        raise UsageError(f"unknown detector {detector!r}; detectors: {', '.join(DETECTORS)}")
    allowed = DETECTORS[detector].backends
    if allowed and config.backend not in allowed:
        raise UsageError(f"the {detector} detector works only with the {' or '.join(allowed)} backend, "
                         f"not {config.backend}")
    return replace(config, detector=detector)


def check(config: RuntimeConfig) -> RuntimeConfig:
    """Resolve the names, then run the chosen modules' checks (files, dependencies) — all before
    anything slow loads. Returns the resolved config."""
    config = resolve(config)
    backend_module = BACKENDS[config.backend].load()
    _call_optional(backend_module, "check_backend_config", config)
    detector_module = DETECTORS[config.detector].load()
    _call_optional(detector_module, "check_detector_config", config)
    return config


def _call_optional(module: ModuleType, name: str, config: RuntimeConfig) -> None:
    fn = getattr(module, name, None)
    if callable(fn):
        fn(config)


def build_backend(config: RuntimeConfig, robot: Any) -> Any:
    """The backend ``config.backend`` names, not yet entered."""
    config = resolve(config)
    return BACKENDS[config.backend].load().backend_from_config(config, robot)


def build_detector(config: RuntimeConfig, backend: Any = None) -> Any:
    """The detector ``config.detector`` names (or the backend's default)."""
    config = resolve(config)
    return DETECTORS[config.detector].load().detector_from_config(config, backend)


def build_services(config: RuntimeConfig, *, policy: Any = None) -> Services:
    """Services for a run: the decision model, the detector, the backend (entered) and motion.

    Order: checks (exit 2, nothing loaded) → the model (a missing model fails before the arm is
    touched) → a detector that needs no backend → the backend → one that does → motion. Pass
    ``policy`` to reuse a loaded model (or a double). Call :func:`close_services` when done.
    """
    from manigpt_bt.motion.facade import Motion
    from manigpt_bt.robot.config import load_robot_config

    config = check(config)
    detector_entry = DETECTORS[config.detector]
    robot = load_robot_config(config.robot_path)
    if policy is None:
        from manigpt_bt.model import load_policy

        policy = load_policy(config.model_dir)
    detector = None if detector_entry.needs_backend else build_detector(config)
    backend = build_backend(config, robot)
    backend.__enter__()
    try:
        if detector is None:
            detector = build_detector(config, backend)
        described = getattr(backend, "scene_description", None)
        services = Services(backend=backend, policy=policy, detector=detector, robot=robot,
                            motion=Motion(robot, backend),
                            scene=described if isinstance(described, str) else config.scene)
    except BaseException:
        backend.__exit__(None, None, None)
        raise
    services.settings.update({"backend": config.backend, "detector": config.detector, "scene": config.scene,
                              "seed": config.seed})
    return services


def close_services(services: Any) -> None:
    """Stop the worker pool and leave the backend's context (disconnects the simulator or the arm)."""
    services.executor.shutdown(wait=False, cancel_futures=True)
    exit_ = getattr(services.backend, "__exit__", None)
    if callable(exit_):
        exit_(None, None, None)
