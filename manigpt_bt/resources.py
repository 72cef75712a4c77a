"""The files the package ships and reads at run time, found through :mod:`importlib.resources`.

Everything lives under ``manigpt_bt/assets/`` and is installed with the package (wheel or
editable), so nothing is read from a checkout by path::

    assets/trees/                  the main tree manigpt.yaml and its subtrees
    assets/robots/kinova_gen3/     robot.yaml, the URDF, provenance README, LICENSE, CHANGELOG
    assets/scenes/                 scenes.yaml (the simulator's scenes), catalogue.yaml (objects)
    assets/models/manigpt-joint/   the shipped decision model
    assets/models/manigpt-embedded/  the earlier model, kept as a baseline
    assets/seed/seed.jsonl         the hand-written seed dialogues

Callers get real file-system paths (pinocchio, pybullet and transformers need them): for an
installed or editable package that is the file itself; for a package imported from a zip the
file is extracted by :func:`importlib.resources.as_file` and kept for the life of the process.

``manigpt-bt init DIR`` (:func:`write_editable_copies`) copies the trees, the robot and the
scenes into DIR; ``--trees``, ``--robot`` and ``--scenes-file`` then point the app at the copies.
"""

from __future__ import annotations

import atexit
import contextlib
import shutil
from importlib.resources import as_file, files
from importlib.resources.abc import Traversable
from pathlib import Path

from manigpt_bt.errors import UsageError

#: The package folder that holds the shipped files.
ASSETS = "assets"
#: The main tree's file name inside a trees folder.
MAIN_TREE = "manigpt.yaml"
#: The shipped models, by name.
JOINT_MODEL = "manigpt-joint"
EMBEDDED_MODEL = "manigpt-embedded"

_extracted = contextlib.ExitStack()
atexit.register(_extracted.close)


def asset(*parts: str) -> Traversable:
    """The shipped resource ``assets/<parts…>`` as a :class:`~importlib.resources.abc.Traversable`."""
    node = files("manigpt_bt").joinpath(ASSETS)
    for part in parts:
        node = node.joinpath(part)
    return node


def asset_path(*parts: str) -> Path:
    """A real path to the shipped file or folder ``assets/<parts…>``."""
    node = asset(*parts)
    if isinstance(node, Path):  # installed on disk (wheel, editable): no copy needed
        return node
    return _extracted.enter_context(as_file(node))


def trees_dir() -> Path:
    """The shipped trees folder."""
    return asset_path("trees")


def default_tree() -> Path:
    """The shipped main tree."""
    return trees_dir() / MAIN_TREE


def tree_file(name: str) -> Path:
    """One shipped tree file, e.g. ``grasp.yaml``."""
    return trees_dir() / name


def main_tree_in(folder: str | Path) -> Path:
    """The main tree of a trees folder the user names (``--trees DIR``), checked to exist."""
    folder = Path(folder)
    if not folder.is_dir():
        raise UsageError(f"--trees {folder}: no such folder")
    main = folder / MAIN_TREE
    if not main.is_file():
        raise UsageError(f"--trees {folder}: no {MAIN_TREE} in it (make a copy with `manigpt-bt init DIR`)")
    return main


def robot_dir(name: str = "kinova_gen3") -> Path:
    """The shipped robot description folder."""
    return asset_path("robots", name)


def robot_yaml() -> Path:
    """The shipped robot settings (``robot.yaml``; its URDF sits beside it)."""
    return robot_dir() / "robot.yaml"


def scenes_yaml() -> Path:
    """The shipped simulator scenes."""
    return asset_path("scenes", "scenes.yaml")


def catalogue_yaml() -> Path:
    """The shipped object catalogue (shape, size, mass, colour of every label)."""
    return asset_path("scenes", "catalogue.yaml")


def model_dir(name: str = JOINT_MODEL) -> Path:
    """A shipped model folder (default: the decision model the robot runs)."""
    return asset_path("models", name)


def seed_file() -> Path:
    """The hand-written seed dialogues."""
    return asset_path("seed", "seed.jsonl")


#: What ``manigpt-bt init DIR`` writes: (shipped folder, folder inside DIR, file names or None for all).
EDITABLE = (
    (("trees",), "trees", None),
    (("robots", "kinova_gen3"), "robot", None),
    (("scenes",), "scenes", ("scenes.yaml",)),
)


def write_editable_copies(dest: str | Path, force: bool = False) -> list[Path]:
    """Copy the shipped trees, robot description and scenes into ``dest``; return the files written.

    Refuses (:class:`UsageError`, nothing written) when any file would be overwritten, unless
    ``force``.
    """
    dest = Path(dest)
    if dest.exists() and not dest.is_dir():
        raise UsageError(f"{dest} exists and is not a folder")
    plan: list[tuple[Traversable, Path]] = []
    for parts, sub, names in EDITABLE:
        folder = asset(*parts)
        for item in sorted(folder.iterdir(), key=lambda t: t.name):
            if item.is_file() and (names is None or item.name in names):
                plan.append((item, dest / sub / item.name))
    existing = [target for _, target in plan if target.exists()]
    if existing and not force:
        shown = ", ".join(str(p) for p in existing[:3]) + (f" and {len(existing) - 3} more" if len(existing) > 3 else "")
        raise UsageError(f"refusing to overwrite {shown}; pass --force to replace them with the shipped copies")
    written = []
    for source, target in plan:
        target.parent.mkdir(parents=True, exist_ok=True)
        with as_file(source) as real:
            shutil.copyfile(real, target)
        written.append(target)
    return written
