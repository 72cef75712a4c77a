"""Package data: the run-time files come from inside the package; `init` and `--trees` use the user's copies."""

from __future__ import annotations

import ast
from importlib.resources import files
from pathlib import Path
from types import SimpleNamespace

import pytest

import manigpt_bt
from manigpt_bt import resources
from manigpt_bt.cli import main
from manigpt_bt.errors import UsageError

PACKAGE = Path(manigpt_bt.__file__).resolve().parent


def test_every_shipped_resource_is_inside_the_package():
    root = Path(str(files("manigpt_bt"))).resolve()
    for path in (resources.default_tree(), resources.tree_file("grasp.yaml"), resources.robot_yaml(),
                 resources.robot_dir() / "kinova_gen3.urdf", resources.scenes_yaml(), resources.catalogue_yaml(),
                 resources.seed_file(), resources.model_dir() / "config.json",
                 resources.model_dir(resources.EMBEDDED_MODEL) / "config.json"):
        assert path.is_file(), path
        assert path.resolve().is_relative_to(root / "assets"), path


def test_the_defaults_of_the_package_are_the_shipped_resources():
    from manigpt_bt.data.build import DEFAULT_SEED_FILE
    from manigpt_bt.model import DEFAULT_MODEL_DIR
    from manigpt_bt.motion.fetch import GRASP_TREE
    from manigpt_bt.robot.config import DEFAULT_ROBOT_YAML
    from manigpt_bt.robot.scenes import DEFAULT_SCENES
    from manigpt_bt.runtime.app import DEFAULT_TREE

    assert DEFAULT_TREE == resources.default_tree() and GRASP_TREE == resources.tree_file("grasp.yaml")
    assert DEFAULT_ROBOT_YAML == resources.robot_yaml() and DEFAULT_SCENES == resources.scenes_yaml()
    assert DEFAULT_MODEL_DIR == resources.model_dir() and DEFAULT_SEED_FILE == resources.seed_file()


def test_no_module_finds_files_through_the_checkout():
    """A wheel has no checkout: nothing climbs out of the package folder to find its files."""
    offenders = []
    for path in PACKAGE.rglob("*.py"):
        text = path.read_text(encoding="utf-8")
        for node in ast.walk(ast.parse(text)):
            if isinstance(node, ast.Name) and node.id == "PROJECT_ROOT":
                offenders.append(f"{path.name}:{node.lineno}: PROJECT_ROOT")
            if (isinstance(node, ast.Subscript) and isinstance(node.value, ast.Attribute)
                    and node.value.attr == "parents" and isinstance(node.slice, ast.Constant)
                    and node.slice.value >= 2):
                offenders.append(f"{path.name}:{node.lineno}: .parents[{node.slice.value}]")
    assert offenders == []


# -- manigpt-bt init -----------------------------------------------------------------------
def test_init_writes_editable_copies_of_the_trees_robot_and_scenes(tmp_path, capsys):
    site = tmp_path / "site"
    assert main(["init", str(site)]) == 0
    for shipped in resources.trees_dir().glob("*.yaml"):
        assert (site / "trees" / shipped.name).read_bytes() == shipped.read_bytes()
    assert (site / "robot" / "robot.yaml").read_bytes() == resources.robot_yaml().read_bytes()
    assert (site / "robot" / "kinova_gen3.urdf").is_file()  # robot.yaml names it relative to itself
    assert (site / "scenes" / "scenes.yaml").read_bytes() == resources.scenes_yaml().read_bytes()
    assert "--trees" in capsys.readouterr().err  # says how to use them


def test_the_copies_load_as_they_are(tmp_path):
    from manigpt_bt.robot.config import load_robot_config
    from manigpt_bt.robot.scenes import load_scenes
    from manigpt_bt.tree.loader import parse_tree

    resources.write_editable_copies(tmp_path)
    robot = load_robot_config(tmp_path / "robot" / "robot.yaml")
    assert robot.urdf == tmp_path / "robot" / "kinova_gen3.urdf"
    assert "kitchen" in load_scenes(tmp_path / "scenes" / "scenes.yaml")
    assert parse_tree(tmp_path / "trees" / "manigpt.yaml") is not None  # includes resolve inside the copy


def test_init_refuses_to_overwrite_and_writes_nothing(tmp_path, capsys):
    (tmp_path / "trees").mkdir()
    mine = tmp_path / "trees" / "grasp.yaml"
    mine.write_text("my edits\n")
    assert main(["init", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "refusing to overwrite" in err and str(mine) in err and "--force" in err and "Traceback" not in err
    assert mine.read_text() == "my edits\n"
    assert not (tmp_path / "robot").exists() and not (tmp_path / "trees" / "manigpt.yaml").exists()


def test_init_force_replaces_with_the_shipped_copies(tmp_path):
    (tmp_path / "trees").mkdir()
    (tmp_path / "trees" / "grasp.yaml").write_text("my edits\n")
    assert main(["init", str(tmp_path), "--force"]) == 0
    assert (tmp_path / "trees" / "grasp.yaml").read_bytes() == resources.tree_file("grasp.yaml").read_bytes()


def test_init_into_a_file_is_a_clear_error(tmp_path, capsys):
    (tmp_path / "f").write_text("")
    assert main(["init", str(tmp_path / "f")]) == 2
    assert "not a folder" in capsys.readouterr().err


# -- --trees on run and daemon ---------------------------------------------------------------
class _Recorded(UsageError):
    """Raised by the doubles below once the command has chosen its files."""


@pytest.fixture
def recording_runtime(monkeypatch):
    """``run`` and ``daemon`` with the simulator, the model and the tree runtime replaced by a recorder."""
    import manigpt_bt.daemon.commands as daemon_commands
    import manigpt_bt.daemon.logs as daemon_logs
    import manigpt_bt.model as model
    import manigpt_bt.runtime.app as app
    import manigpt_bt.runtime.factory as factory

    seen: dict = {}

    def build_services(config, **kwargs):
        seen["services"] = {"robot_path": config.robot_path, "scenes_file": config.scenes_file}
        return SimpleNamespace(outbox=SimpleNamespace(subscribe=lambda callback: None))

    def application(services, tree, *a, **k):
        seen["tree"] = Path(tree)
        raise _Recorded("recorded")

    def build_runtime(args, tree):
        seen["tree"] = Path(tree)
        seen["services"] = {"robot_path": args.robot, "scenes_file": args.scenes_file}
        raise _Recorded("recorded")

    monkeypatch.setattr(factory, "build_services", build_services)
    monkeypatch.setattr(model, "load_policy", lambda model_dir=None, **kw: None)  # run loads it before the rest
    monkeypatch.setattr(app, "Application", application)
    monkeypatch.setattr(factory, "close_services", lambda services: None)
    monkeypatch.setattr(daemon_commands, "_build_runtime", build_runtime)
    monkeypatch.setattr(daemon_logs, "configure_json_logging", lambda level: None)
    return seen


def _edited_site(tmp_path: Path) -> Path:
    site = tmp_path / "site"
    resources.write_editable_copies(site)
    return site


def test_run_uses_the_trees_robot_and_scenes_it_is_given(tmp_path, recording_runtime):
    site = _edited_site(tmp_path)
    robot, scenes = site / "robot" / "robot.yaml", site / "scenes" / "scenes.yaml"
    status = main(["run", "--trees", str(site / "trees"), "--robot", str(robot), "--scenes-file", str(scenes),
                   "--say", "hello"])
    assert status == 2  # the recorder's stop
    assert recording_runtime["tree"] == site / "trees" / "manigpt.yaml"
    assert recording_runtime["services"]["robot_path"] == robot
    assert recording_runtime["services"]["scenes_file"] == scenes


def test_run_without_flags_uses_the_shipped_files(recording_runtime):
    assert main(["run", "--say", "hello"]) == 2
    assert recording_runtime["tree"] == resources.default_tree()
    assert recording_runtime["services"]["robot_path"] is None  # load_robot_config's default: the shipped one


def test_daemon_uses_the_trees_it_is_given(tmp_path, recording_runtime):
    site = _edited_site(tmp_path)
    status = main(["daemon", "--state-dir", str(tmp_path / "state"), "--trees", str(site / "trees"),
                   "--scenes-file", str(site / "scenes" / "scenes.yaml")])
    assert status == 2
    assert recording_runtime["tree"] == site / "trees" / "manigpt.yaml"
    assert recording_runtime["services"]["scenes_file"] == site / "scenes" / "scenes.yaml"


@pytest.mark.parametrize("command", [["run", "--say", "hi"], ["daemon", "--state-dir", "STATE"]])
def test_trees_without_a_main_tree_is_a_clear_error(tmp_path, capsys, command, recording_runtime):
    (tmp_path / "trees").mkdir()
    argv = [a.replace("STATE", str(tmp_path / "state")) for a in command]
    assert main([*argv, "--trees", str(tmp_path / "trees")]) == 2
    err = capsys.readouterr().err
    assert "no manigpt.yaml" in err and "manigpt-bt init" in err and "tree" not in recording_runtime


@pytest.mark.parametrize("flag", ["--robot", "--scenes-file"])
def test_a_missing_robot_or_scenes_file_fails_before_loading(tmp_path, capsys, flag, recording_runtime):
    assert main(["run", flag, str(tmp_path / "nowhere.yaml"), "--say", "hi"]) == 2
    assert f"{flag} {tmp_path / 'nowhere.yaml'}: no such file" in capsys.readouterr().err
    assert "services" not in recording_runtime


def test_trees_and_tree_together_are_refused(tmp_path, capsys):
    with pytest.raises(SystemExit):
        main(["run", "--trees", str(tmp_path), "--tree", str(tmp_path / "x.yaml")])
    assert "not allowed with" in capsys.readouterr().err
