"""A quiet start (``manigpt_bt.startup``): no library bars or load reports, our own progress on stderr."""

from __future__ import annotations

import io
import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from manigpt_bt import startup

ROOT = Path(__file__).resolve().parents[1]
#: What the libraries print at a start when nobody silences them.
LIBRARY_NOISE = ("Loading weights", "LOAD REPORT", "pybullet build time", "it/s]")


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_quick_work_says_nothing():
    out = io.StringIO()
    with startup.slow_step("loading the model", stream=out, after_s=0.5):
        pass
    assert out.getvalue() == ""


def test_slow_work_says_what_it_does_and_how_long_it_took():
    out = io.StringIO()
    with startup.slow_step("building the scene", stream=out, after_s=0.05):
        time.sleep(0.3)
    lines = out.getvalue().splitlines()
    assert lines[0] == "building the scene …"
    assert lines[-1].startswith("building the scene … done in ") and lines[-1].endswith(" s")
    assert len(lines) == 2 and "\r" not in out.getvalue()


def test_on_a_terminal_the_line_is_rewritten_in_place():
    out = Terminal()
    with startup.slow_step("loading the model", stream=out, after_s=0.05):
        time.sleep(0.2)
    text = out.getvalue()
    assert text.startswith("\r") and text.endswith(" s\n") and text.count("\n") == 1
    assert "loading the model … done in" in text


def test_a_failure_is_said_and_raised():
    lines: list[str] = []
    with pytest.raises(RuntimeError), startup.slow_step("loading the model", log=lines.append, after_s=0.05):
        time.sleep(0.2)
        raise RuntimeError("no model")
    assert lines[0] == "loading the model …" and lines[-1].startswith("loading the model … stopped in")


def test_quiet_libraries_switches_off_bars_and_reports(monkeypatch):
    hf_logging = pytest.importorskip("transformers.utils.logging")
    for key in startup.QUIET_ENV:
        monkeypatch.delenv(key, raising=False)
    was_enabled, level = hf_logging.is_progress_bar_enabled(), hf_logging.get_verbosity()
    try:
        startup.quiet_libraries()
        assert os.environ["HF_HUB_DISABLE_PROGRESS_BARS"] == "1"
        assert not hf_logging.is_progress_bar_enabled()
        assert hf_logging.get_verbosity() == hf_logging.ERROR
    finally:
        if was_enabled:
            hf_logging.enable_progress_bar()
        hf_logging.set_verbosity(level)


def test_the_user_can_ask_for_the_reports_back(monkeypatch):
    monkeypatch.setenv("TRANSFORMERS_VERBOSITY", "info")
    startup.quiet_libraries()
    assert os.environ["TRANSFORMERS_VERBOSITY"] == "info"


def test_pybullet_imports_without_its_build_time_line():
    pytest.importorskip("pybullet")
    code = "from manigpt_bt.startup import import_pybullet; pb = import_pybullet(); print(pb.__name__)"
    done = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "pybullet"
    assert "build time" not in done.stderr + done.stdout


def test_a_run_prints_the_dialogue_on_stdout_and_no_library_noise():
    """The embedded baseline loads three transformers models: once three "Loading weights" bars."""
    pytest.importorskip("pybullet")
    model = ROOT / "manigpt_bt" / "assets" / "models" / "manigpt-embedded"
    if not (model / "config.json").is_file():
        pytest.skip("no embedded model")
    env = {k: v for k, v in os.environ.items() if k not in startup.QUIET_ENV}
    done = subprocess.run([sys.executable, "-m", "manigpt_bt.cli", "run", "--model", str(model), "--say", "hello"],
                          cwd=ROOT, capture_output=True, text=True, timeout=300, env=env)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()  # the dialogue, and nothing else
    assert len(lines) == 3 and lines[0].startswith("You are in a kitchen.")
    assert lines[1] == "you> hello" and lines[2].startswith("robot> ")
    for noise in LIBRARY_NOISE:
        assert noise not in done.stdout and noise not in done.stderr, noise
    # our own progress, if the start was slow, is on stderr only
    assert "loading the model" not in done.stdout and "building the scene" not in done.stdout
    assert done.stderr.startswith("Starting the kitchen scene in simulation")


def test_run_and_daemon_show_the_model_load_and_the_scene_build(monkeypatch):
    """``build_services_showing_progress``: the model first, then the rest, each named when slow."""
    import manigpt_bt.model as model
    from manigpt_bt.runtime import commands, factory
    from manigpt_bt.runtime.config import RuntimeConfig

    calls = []
    monkeypatch.setattr(startup, "SHOW_AFTER_S", 0.05)
    monkeypatch.setattr(model, "load_policy", lambda model_dir=None, **kw: (time.sleep(0.2), calls.append("model"))
                        and "policy")
    monkeypatch.setattr(factory, "build_services",
                        lambda config, policy=None: (time.sleep(0.2), calls.append(("services", policy))) and "services")
    lines: list[str] = []
    assert commands.build_services_showing_progress(RuntimeConfig(), log=lines.append) == "services"
    assert calls == ["model", ("services", "policy")]
    assert [line.split(" …")[0] for line in lines] == ["loading the model"] * 2 + ["building the scene"] * 2
