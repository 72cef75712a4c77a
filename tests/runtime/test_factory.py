"""The registry and factory of backends and detectors (manigpt_bt.runtime.factory): every name
builds or fails clearly, unknown names fail before anything loads, the kortex backend is imported
only when asked for, and a new detector is one module plus one registry line."""

from __future__ import annotations

import importlib
import importlib.machinery
import importlib.util
import json
import subprocess
import sys
import types
from pathlib import Path

import pytest

from manigpt_bt.errors import UsageError
from manigpt_bt.runtime import factory
from manigpt_bt.runtime.config import DetectorSettings, KortexSettings, RuntimeConfig
from tests.runtime import detector_double

ROOT = Path(__file__).resolve().parents[2]


def test_the_registry_names():
    assert factory.backend_names() == ["sim", "kortex"]
    assert factory.detector_names() == ["sim", "owlv2"]
    assert "kortex" in factory.describe() and "owlv2" in factory.describe()


@pytest.mark.parametrize("name", list(factory.BACKENDS))
def test_every_backend_module_has_the_entry_points(name):
    module = factory.BACKENDS[name].load()
    assert callable(module.backend_from_config) and callable(module.check_backend_config)


@pytest.mark.parametrize("name", list(factory.DETECTORS))
def test_every_detector_module_has_the_entry_point(name):
    assert callable(factory.DETECTORS[name].load().detector_from_config)


def test_unknown_names_list_the_valid_ones():
    with pytest.raises(UsageError, match=r"unknown backend 'mujoco'; backends: sim, kortex"):
        factory.resolve(RuntimeConfig(backend="mujoco"))
    with pytest.raises(UsageError, match=r"unknown detector 'yolo'; detectors: sim, owlv2"):
        factory.resolve(RuntimeConfig(detector="yolo"))


def test_defaults_and_incompatible_pairs():
    assert factory.resolve(RuntimeConfig()).detector == "sim"
    assert factory.resolve(RuntimeConfig(detector="owlv2")).detector == "owlv2"
    with pytest.raises(UsageError, match="the kortex backend has no default detector.*--detector owlv2"):
        factory.resolve(RuntimeConfig(backend="kortex"))
    with pytest.raises(UsageError, match="the sim detector works only with the sim backend, not kortex"):
        factory.resolve(RuntimeConfig(backend="kortex", detector="sim"))


def test_sim_check_names_an_unknown_scene():
    with pytest.raises(UsageError, match="unknown scene 'kitchn'.*did you mean 'kitchen'"):
        factory.check(RuntimeConfig(scene="kitchn"))


def test_owlv2_check_says_what_is_missing_and_where(tmp_path):
    with pytest.raises(UsageError, match="--detector owlv2: the OWLv2 detector has no model folder"):
        factory.check(RuntimeConfig(detector="owlv2"))
    with pytest.raises(UsageError, match=f"no OWLv2 weights at {tmp_path / 'none'}: the folder does not exist"):
        factory.check(RuntimeConfig(detector="owlv2", detector_settings=DetectorSettings(model_dir=tmp_path / "none")))
    (tmp_path / "config.json").write_text("{}")
    with pytest.raises(UsageError, match=f"no OWLv2 weights at {tmp_path}: missing model.safetensors or "):
        factory.check(RuntimeConfig(detector="owlv2", detector_settings=DetectorSettings(model_dir=tmp_path)))


@pytest.mark.skipif(importlib.util.find_spec("kortex_api") is not None, reason="kortex_api is installed here")
def test_kortex_without_kortex_api_says_how_to_install_it():
    config = RuntimeConfig(backend="kortex", detector="owlv2")
    with pytest.raises(UsageError, match="kortex_api is not installed.*github.com/Kinovarobotics/kortex"):
        factory.check(config)


def test_kortex_backend_is_built_unconnected_from_the_config(tmp_path):
    from manigpt_bt.robot.config import load_robot_config
    from manigpt_bt.robot.kortex_backend import KortexBackend

    credentials = tmp_path / "credentials"
    credentials.write_text("operator:secret\n")
    config = RuntimeConfig(backend="kortex", detector="owlv2",
                           kortex=KortexSettings(address="10.0.0.7", credentials_file=credentials, camera="none"))
    backend = factory.build_backend(config, load_robot_config())
    assert isinstance(backend, KortexBackend) and not backend._connected
    assert (backend.config.address, backend.config.username, backend.config.password) == ("10.0.0.7", "operator",
                                                                                          "secret")


@pytest.fixture
def double_detector_registered(monkeypatch):
    """One registry line adds a detector: the test module's DetectorDouble, for any backend."""
    monkeypatch.setitem(factory.DETECTORS, "double",
                        factory.Component("tests.runtime.detector_double", "a test double"))
    detector_double.CHECKED.clear()


def test_a_new_detector_is_one_module_and_one_registry_line(double_detector_registered):
    assert "double" in factory.detector_names()
    factory.check(RuntimeConfig(detector="double"))
    assert detector_double.CHECKED and detector_double.CHECKED[0].detector == "double"
    assert isinstance(factory.build_detector(RuntimeConfig(detector="double")), detector_double.DetectorDouble)


def test_kortex_services_come_through_the_factory_with_a_detector(double_detector_registered, monkeypatch):
    """The real-robot path end to end on the kortex_api test double: checks, backend, detector, motion."""
    import manigpt_bt.robot.kortex_backend as kortex_backend
    from manigpt_bt.robot.config import load_robot_config
    from tests.robot.kortex_double import FakeGen3Double, FakeKortexApiDouble

    fake = types.ModuleType("kortex_api")  # find_spec sees it as installed; nothing real is imported
    fake.__spec__ = importlib.machinery.ModuleSpec("kortex_api", None)
    monkeypatch.setitem(sys.modules, "kortex_api", fake)
    arm = FakeGen3Double(load_robot_config().pose("home"))
    monkeypatch.setattr(kortex_backend, "import_kortex_api", lambda: FakeKortexApiDouble(arm))
    config = RuntimeConfig(backend="kortex", detector="double", scene="a kitchen")
    services = factory.build_services(config, policy=object())
    try:
        assert isinstance(services.backend, kortex_backend.KortexBackend) and services.backend._connected
        assert isinstance(services.detector, detector_double.DetectorDouble)
        assert services.motion is not None and services.scene == "a kitchen"
        assert services.settings["backend"] == "kortex" and services.settings["detector"] == "double"
    finally:
        factory.close_services(services)
    assert services.backend._closed


def _run_python(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=120)


def test_nothing_heavy_loads_by_default_and_unknown_names_fail_first():
    """In a fresh interpreter: parse the daemon's defaults and check the sim config; then an
    unknown backend — neither imports kortex_backend, kortex_api, transformers or torch."""
    code = """
import json, sys
from manigpt_bt.cli import build_parser
from manigpt_bt.errors import UsageError
from manigpt_bt.runtime import factory
from manigpt_bt.runtime.commands import runtime_config
from manigpt_bt.runtime.config import RuntimeConfig
heavy = ("manigpt_bt.robot.kortex_backend", "kortex_api", "transformers", "torch", "manigpt_bt.perception.owlv2")
try:
    factory.check(RuntimeConfig(backend="mujoco"))
except UsageError as exc:
    unknown = str(exc)
before = sorted(m for m in heavy + ("pybullet",) if m in sys.modules)
config = factory.check(runtime_config(build_parser().parse_args(["daemon"])))
print(json.dumps({"unknown": unknown, "before": before, "detector": config.detector,
                  "loaded": sorted(m for m in heavy if m in sys.modules)}))
"""
    result = _run_python(code)
    assert result.returncode == 0, result.stderr
    out = json.loads(result.stdout.strip().splitlines()[-1])
    assert out == {"unknown": "unknown backend 'mujoco'; backends: sim, kortex", "before": [], "detector": "sim",
                   "loaded": []}


@pytest.mark.parametrize("argv, expected", [
    (["daemon", "--backend", "mujoco"], "invalid choice: 'mujoco' (choose from 'sim', 'kortex')"),
    (["run", "--detector", "yolo"], "invalid choice: 'yolo' (choose from 'sim', 'owlv2')"),
    (["daemon", "--backend", "kortex"], "the kortex backend has no default detector"),
    (["run", "--detector", "owlv2"], "the OWLv2 detector has no model folder"),
])
def test_the_command_line_fails_with_exit_2_naming_the_choices(argv, expected, tmp_path):
    code = f"import sys; from manigpt_bt.cli import main; sys.exit(main({argv + ['--say', 'hi'] if argv[0] == 'run' else argv + ['--state-dir', str(tmp_path)]!r}))"
    result = _run_python(code)
    assert result.returncode == 2, result.stderr
    assert expected in result.stderr
    assert "Traceback" not in result.stderr


def test_run_and_daemon_flags_make_the_same_config(tmp_path):
    from manigpt_bt.cli import build_parser
    from manigpt_bt.runtime.commands import runtime_config

    flags = ["--backend", "kortex", "--detector", "owlv2", "--detector-model", str(tmp_path),
             "--detector-labels", "knowledge", "--detector-threshold", "0.3", "--kortex-address", "10.0.0.9",
             "--camera", "realsense", "--scene", "a kitchen", "--model", str(tmp_path)]
    daemon = runtime_config(build_parser().parse_args(["daemon", *flags]))
    run = runtime_config(build_parser().parse_args(["run", *flags]))
    assert daemon == run
    assert daemon == RuntimeConfig(
        backend="kortex", detector="owlv2", scene="a kitchen", model_dir=tmp_path,
        detector_settings=DetectorSettings(model_dir=tmp_path, labels="knowledge", score_threshold=0.3),
        kortex=KortexSettings(address="10.0.0.9", camera="realsense"))
