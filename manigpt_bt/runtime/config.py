"""The one typed configuration from which :mod:`manigpt_bt.runtime.factory` builds a run.

``manigpt-bt run``, ``manigpt-bt daemon`` and the tests all describe the robot they want with a
:class:`RuntimeConfig` — which backend, which detector, which scene, which model — and hand it
to :func:`manigpt_bt.runtime.factory.build_services`. This module imports nothing heavy (no
simulator, no torch, no ``kortex_api``), so the backend and detector modules may use it for
their type hints without pulling anything in.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path


@dataclass(frozen=True)
class KortexSettings:
    """How to reach the real Gen3 (``--backend kortex``). ``credentials_file`` holds ``user:password``."""

    address: str = "192.168.1.10"  # the Gen3's factory address
    credentials_file: Path | None = None  # None: Kinova's default admin/admin
    camera: str = "none"  # "none" or "realsense"


@dataclass(frozen=True)
class DetectorSettings:
    """Settings of an image detector (``--detector owlv2``); the sim detector ignores them.

    ``model_dir`` is a local folder of weights (nothing is downloaded). ``labels`` chooses the
    text queries: ``catalogue`` (the objects of the scene catalogue, the default), ``knowledge``
    (every object type of the knowledge base), or the path of a text file with one label a line.
    ``score_threshold`` in [0, 1]; ``device`` a torch device name.
    """

    model_dir: Path | None = None
    labels: str = "catalogue"
    score_threshold: float = 0.2
    device: str = "cpu"


@dataclass(frozen=True)
class RuntimeConfig:
    """What to build: a backend and a detector by registry name, and what they need.

    ``detector`` None means the backend's default (the sim backend's is ``sim``; the kortex
    backend has none and must be told). ``scene`` is a scene name of the scenes file for the
    simulator, and the description of the place ("a kitchen") on a real arm. ``model_dir`` None
    is the shipped decision model. ``real_time_factor`` 0 runs the simulator as fast as it can.
    """

    backend: str = "sim"
    detector: str | None = None
    scene: str = "kitchen"
    seed: int = 0
    model_dir: Path | None = None
    robot_path: Path | None = None
    scenes_file: Path | None = None
    gui: bool = False
    real_time_factor: float = 1.0
    detector_settings: DetectorSettings = field(default_factory=DetectorSettings)
    kortex: KortexSettings = field(default_factory=KortexSettings)
