"""The object catalogue and the table scenes, from YAML, and seeded placement without overlap.

The catalogue (``catalogue.yaml``) says what each labelled object is physically: primitive
shape, size (m), mass (kg), friction and colour. A scene (``scenes.yaml``) says where the robot
is ("a kitchen") and which labels lie on the table. :func:`place_scene` turns a scene and a seed
into object poses on the table top (base frame, z = 0 is the table surface), inside the
robot's workspace, with no two footprints closer than the workspace gap.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from manigpt_bt import resources
from manigpt_bt.config import PosDict, PosList, did_you_mean, from_mapping, load_yaml
from manigpt_bt.errors import ConfigError
from manigpt_bt.robot.config import RobotConfig

#: The object catalogue shipped with the package.
DEFAULT_CATALOGUE = resources.catalogue_yaml()
#: The scenes shipped with the package.
DEFAULT_SCENES = resources.scenes_yaml()

#: Opening the 85 mm gripper leaves this much room on either side at most (m); an object must be
#: narrower than stroke − margin in one horizontal direction to be marked graspable.
GRASP_CLEARANCE_M = 0.005

SHAPE_SIZES = {"box": 3, "cylinder": 2, "sphere": 1}


@dataclass(frozen=True)
class ObjectSpec:
    """One catalogue entry. ``size_m``: box [x, y, z], cylinder [diameter, height], sphere [diameter]."""

    shape: str
    size_m: list[float]
    mass_kg: float
    friction: float = 0.7
    rgba: tuple[float, float, float, float] = (0.5, 0.5, 0.5, 1.0)
    graspable: bool = True
    label: str = ""

    @property
    def extent_m(self) -> np.ndarray:
        """Axis-aligned size in the object's own frame (dx, dy, dz), m."""
        if self.shape == "box":
            return np.array(self.size_m, dtype=float)
        if self.shape == "cylinder":
            d, h = self.size_m
            return np.array([d, d, h])
        d = self.size_m[0]
        return np.array([d, d, d])

    @property
    def height_m(self) -> float:
        return float(self.extent_m[2])

    @property
    def min_width_m(self) -> float:
        """The narrowest horizontal dimension (m): what the gripper closes across."""
        return float(min(self.extent_m[:2]))


@dataclass(frozen=True)
class SceneEntry:
    """An object of a scene: its label, and optionally a fixed pose on the table (base frame)."""

    label: str
    xy_m: tuple[float, float] | None = None
    yaw_rad: float | None = None
    where: str = ""


@dataclass(frozen=True)
class SceneSpec:
    """A scenario: ``description`` for the prompt, ``objects`` on the table, ``choose`` of them per seed."""

    name: str
    description: str
    objects: list[SceneEntry]
    choose: int | None = None
    where: str = ""


@dataclass(frozen=True)
class PlacedObject:
    """An object put on the table: catalogue spec and pose (base frame, m and rad)."""

    label: str
    spec: ObjectSpec
    xy_m: tuple[float, float]
    yaw_rad: float

    @property
    def base_T_object(self) -> np.ndarray:
        """Pose of the object's centre resting on the table top (z = half its height)."""
        c, s = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        out = np.eye(4)
        out[:3, :3] = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]
        out[:3, 3] = (self.xy_m[0], self.xy_m[1], self.spec.height_m / 2.0)
        return out

    def footprint_corners(self, margin_m: float = 0.0) -> np.ndarray:
        """The (4, 2) corners of the footprint rectangle grown by ``margin_m`` (m), base frame.

        Cylinders and spheres use their bounding square: conservative, and a round object's
        square never reaches much further than its circle.
        """
        half = self.spec.extent_m[:2] / 2.0 + margin_m
        c, s = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        rot = np.array([[c, -s], [s, c]])
        local = np.array([[-half[0], -half[1]], [half[0], -half[1]], [half[0], half[1]], [-half[0], half[1]]])
        return local @ rot.T + np.asarray(self.xy_m)


class Catalogue:
    """Catalogue entries by label, loaded from YAML; unknown labels say which are close."""

    def __init__(self, objects: dict[str, ObjectSpec], source: Path | None = None):
        self.objects = objects
        self.source = source

    def __contains__(self, label: str) -> bool:
        return label in self.objects

    def __len__(self) -> int:
        return len(self.objects)

    def labels(self) -> list[str]:
        return sorted(self.objects)

    def get(self, label: str, where: str | None = None) -> ObjectSpec:
        try:
            return self.objects[label]
        except KeyError:
            raise ConfigError(f"unknown object {label!r}{did_you_mean(label, self.objects)} "
                              f"(not in the catalogue {self.source})", where=where) from None


def load_catalogue(path: str | Path | None = None) -> Catalogue:
    """Read and check an object catalogue (default: the shipped ``catalogue.yaml``)."""
    path = Path(path) if path is not None else DEFAULT_CATALOGUE
    data = load_yaml(path)
    if not isinstance(data, PosDict) or not isinstance(data.get("objects"), PosDict):
        raise ConfigError("an object catalogue needs a mapping 'objects: {label: {...}}'",
                          where=data.where() if isinstance(data, PosDict) else f"{path}:1:1")
    table = data["objects"]
    objects: dict[str, ObjectSpec] = {}
    for label, entry in table.items():
        where = table.where(label)
        if not isinstance(label, str) or label != label.strip().lower() or not label:
            raise ConfigError(f"object label {label!r} must be a plain lowercase name", where=where)
        spec = from_mapping(ObjectSpec, entry, name=f"object {label!r}")
        if spec.shape not in SHAPE_SIZES:
            raise ConfigError(f"object {label!r}: shape {spec.shape!r} is not one of {', '.join(SHAPE_SIZES)}",
                              where=entry.where("shape"))
        if len(spec.size_m) != SHAPE_SIZES[spec.shape] or any(v <= 0 for v in spec.size_m):
            raise ConfigError(f"object {label!r}: a {spec.shape} needs {SHAPE_SIZES[spec.shape]} positive sizes (m), "
                              f"got {spec.size_m}", where=entry.where("size_m"))
        if spec.mass_kg <= 0 or spec.friction <= 0:
            raise ConfigError(f"object {label!r}: mass_kg and friction must be positive", where=where)
        if spec.graspable and spec.min_width_m > 0.085 - GRASP_CLEARANCE_M:
            raise ConfigError(f"object {label!r} is {spec.min_width_m * 1000:.0f} mm wide at its narrowest, too wide for "
                              f"the 85 mm gripper; mark it 'graspable: false'", where=where)
        objects[label] = ObjectSpec(**{**spec.__dict__, "label": label})
    return Catalogue(objects, path)


def load_scenes(path: str | Path | None = None, catalogue: Catalogue | None = None) -> dict[str, SceneSpec]:
    """Read and check a scenes file (default: the shipped ``scenes.yaml``) against the catalogue."""
    path = Path(path) if path is not None else DEFAULT_SCENES
    catalogue = catalogue or load_catalogue()
    data = load_yaml(path)
    if not isinstance(data, PosDict) or not isinstance(data.get("scenes"), PosDict):
        raise ConfigError("a scenes file needs a mapping 'scenes: {name: {...}}'",
                          where=data.where() if isinstance(data, PosDict) else f"{path}:1:1")
    scenes = {}
    for name, body in data["scenes"].items():
        scenes[name] = _parse_scene(str(name), body, data["scenes"].where(name), catalogue)
    return scenes


def _parse_scene(name: str, body: object, where: str, catalogue: Catalogue) -> SceneSpec:
    if not isinstance(body, PosDict):
        raise ConfigError(f"scene {name!r} must be a mapping with description and objects", where=where)
    allowed = {"description", "objects", "choose"}
    for key in body:
        if key not in allowed:
            raise ConfigError(f"scene {name!r}: unknown key {key!r}{did_you_mean(str(key), allowed)}; "
                              f"valid keys: {', '.join(sorted(allowed))}", where=body.where(key))
    description = body.get("description")
    if not isinstance(description, str) or not description.strip():
        raise ConfigError(f"scene {name!r} needs a description such as 'a kitchen'", where=body.where("description"))
    items = body.get("objects")
    if not isinstance(items, PosList) or not items:
        raise ConfigError(f"scene {name!r} needs a non-empty list of objects", where=body.where("objects"))
    entries: list[SceneEntry] = []
    for i, item in enumerate(items):
        item_where = items.where(i)
        if isinstance(item, str):
            entry = SceneEntry(item, where=item_where)
        elif isinstance(item, PosDict):
            entry = _parse_fixed_entry(item, item_where)
        else:
            raise ConfigError(f"scene {name!r}: an object is a label or {{label, xy_m, yaw_rad}}, got {item!r}",
                              where=item_where)
        catalogue.get(entry.label, where=item_where)
        if any(e.label == entry.label for e in entries):
            raise ConfigError(f"scene {name!r} lists {entry.label!r} twice; labels on one table must differ",
                              where=item_where)
        entries.append(entry)
    choose = body.get("choose")
    if choose is not None:
        if isinstance(choose, bool) or not isinstance(choose, int) or not 1 <= choose <= len(entries):
            raise ConfigError(f"scene {name!r}: choose must be an integer from 1 to {len(entries)}, got {choose!r}",
                              where=body.where("choose"))
    return SceneSpec(name, description.strip(), entries, choose, where)


def _parse_fixed_entry(item: PosDict, where: str) -> SceneEntry:
    allowed = {"label", "xy_m", "yaw_rad"}
    for key in item:
        if key not in allowed:
            raise ConfigError(f"unknown key {key!r} in a scene object{did_you_mean(str(key), allowed)}; "
                              f"valid keys: {', '.join(sorted(allowed))}", where=item.where(key))
    label = item.get("label")
    if not isinstance(label, str):
        raise ConfigError("a scene object needs a label", where=where)
    xy = item.get("xy_m")
    if xy is not None and (not isinstance(xy, list) or len(xy) != 2
                           or not all(isinstance(v, int | float) and not isinstance(v, bool) for v in xy)):
        raise ConfigError(f"{label!r}: xy_m must be [x, y] in metres, got {xy!r}", where=item.where("xy_m"))
    yaw = item.get("yaw_rad")
    if yaw is not None and (isinstance(yaw, bool) or not isinstance(yaw, int | float)):
        raise ConfigError(f"{label!r}: yaw_rad must be a number (rad), got {yaw!r}", where=item.where("yaw_rad"))
    return SceneEntry(label, tuple(float(v) for v in xy) if xy is not None else None,
                      float(yaw) if yaw is not None else None, where)


def _separated(a: np.ndarray, b: np.ndarray) -> bool:
    """Whether two convex polygons (corners in order) are disjoint (separating-axis test)."""
    for poly in (a, b):
        for k in range(len(poly)):
            edge = poly[(k + 1) % len(poly)] - poly[k]
            axis = np.array([-edge[1], edge[0]])
            pa, pb = a @ axis, b @ axis
            if pa.max() < pb.min() or pb.max() < pa.min():
                return True
    return False


def place_scene(scene: SceneSpec, catalogue: Catalogue, robot: RobotConfig, seed: int = 0,
                *, attempts: int = 200, restarts: int = 20) -> list[PlacedObject]:
    """Poses for the scene's objects from ``seed``: fixed ones as given, the rest drawn uniformly
    over the workspace with random yaw, none overlapping (footprints kept ``min_gap_m`` apart)
    and every footprint on the table. Overlapping fixed poses are a :class:`ConfigError`."""
    rng = np.random.default_rng(seed)
    entries = list(scene.objects)
    fixed = [e for e in entries if e.xy_m is not None]
    free = [e for e in entries if e.xy_m is None]
    if scene.choose is not None and scene.choose < len(entries):
        n_free = max(scene.choose - len(fixed), 0)
        picks = rng.choice(len(free), size=min(n_free, len(free)), replace=False)
        free = [free[i] for i in sorted(picks)]
    ws, table = robot.workspace, robot.table
    half_gap = ws.min_gap_m / 2.0
    tx, ty = table.center_xy_m
    sx, sy = table.size_xy_m[0] / 2.0, table.size_xy_m[1] / 2.0

    def on_table(obj: PlacedObject) -> bool:
        corners = obj.footprint_corners()
        return bool(np.all(np.abs(corners[:, 0] - tx) <= sx) and np.all(np.abs(corners[:, 1] - ty) <= sy))

    placed: list[PlacedObject] = []
    for entry in fixed:
        obj = PlacedObject(entry.label, catalogue.get(entry.label), entry.xy_m, entry.yaw_rad or 0.0)
        if not on_table(obj):
            raise ConfigError(f"scene {scene.name!r}: the fixed pose of {entry.label!r} at {entry.xy_m} m "
                              f"is not on the table", where=entry.where)
        for other in placed:
            if not _separated(obj.footprint_corners(half_gap), other.footprint_corners(half_gap)):
                raise ConfigError(f"scene {scene.name!r}: the fixed poses of {entry.label!r} and {other.label!r} "
                                  f"overlap (footprints closer than {ws.min_gap_m} m)", where=entry.where)
        placed.append(obj)
    # Larger objects first: they are the hard ones to fit once the table fills up.
    free.sort(key=lambda e: -float(np.prod(catalogue.get(e.label).extent_m[:2])))
    # An unlucky early draw can leave no room for a later object: start the random part over
    # (still deterministic for the seed) before giving up.
    for _ in range(restarts):
        layout = _place_free(free, placed, catalogue, robot, rng, attempts, on_table)
        if layout is not None:
            return layout
    raise ConfigError(f"scene {scene.name!r}: no layout fits all of {', '.join(e.label for e in free)} in the "
                      f"workspace (seed {seed}, {restarts} tries); list fewer objects or set choose",
                      where=scene.where)


def _place_free(free: list[SceneEntry], fixed: list[PlacedObject], catalogue: Catalogue, robot: RobotConfig,
                rng: np.random.Generator, attempts: int,
                on_table: Callable[[PlacedObject], bool]) -> list[PlacedObject] | None:
    """One random layout of ``free`` around the ``fixed`` objects, or None when one does not fit."""
    ws = robot.workspace
    half_gap = ws.min_gap_m / 2.0
    placed = list(fixed)
    for entry in free:
        spec = catalogue.get(entry.label)
        for _ in range(attempts):
            xy = (float(rng.uniform(*ws.x_range_m)), float(rng.uniform(*ws.y_range_m)))
            obj = PlacedObject(entry.label, spec, xy, float(rng.uniform(-math.pi, math.pi)))
            if on_table(obj) and all(_separated(obj.footprint_corners(half_gap), o.footprint_corners(half_gap))
                                     for o in placed):
                placed.append(obj)
                break
        else:
            return None
    return placed


@dataclass(frozen=True)
class SceneObject:
    """An object on the table as it is now: for collision worlds and ground truth.

    ``base_T_object`` is the 4×4 pose of its centre in the base frame; ``extent_m`` (dx, dy, dz)
    its size along its own axes (m); ``size_m`` and ``shape`` as in the catalogue.
    """

    label: str
    shape: str
    size_m: tuple[float, ...]
    extent_m: tuple[float, float, float]
    base_T_object: np.ndarray
    mass_kg: float
    graspable: bool
