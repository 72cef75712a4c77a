"""The scene of a dialogue and the objects its turns are about: one job of the dialogue writer.

:class:`Tables` chooses a scenario and the objects on its table; :class:`Objects` chooses, at that
table, what a turn is about (an object not handed over yet, a need only one object serves, an object
that is not there). Every choice comes from the dialogue's one ``random.Random``, in the order the
writer asks, so a dialogue stays byte-identical for its seed.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from manigpt_bt.data.knowledge import ObjectType, Scenario
from manigpt_bt.data.tables import Table
from manigpt_bt.errors import DataError

if TYPE_CHECKING:
    from manigpt_bt.data.world import World, WriterConfig


@dataclass
class Scene:
    """One dialogue's table: the random generator every choice in the dialogue comes from, the
    scenario, the objects on the table, and the labels handed over so far."""

    rng: random.Random
    scenario: Scenario
    table: Table
    given: set[str] = field(default_factory=set)


class Tables:
    """Chooses the scenario and the objects on the table, from what one split's world allows."""

    def __init__(self, world: World, cfg: WriterConfig):
        self.world = world
        self.cfg = cfg
        self.pools: list[tuple[Scenario, list[ObjectType]]] = []
        for sc in world.scenarios:
            pool = [world.kb.objects[lb] for lb in sc.objects
                    if lb in world.table_labels and world.kb.objects[lb].graspable]
            if len(pool) >= cfg.min_objects:
                self.pools.append((sc, pool))
        if not self.pools:
            raise DataError(f"no scenario has {cfg.min_objects} graspable objects left for this split; "
                            "use a larger knowledge base or hold out fewer objects")
        #: Labels that may be asked for without being on the table.
        self.absent_pool = sorted(world.absent_labels)

    def draw(self, rng: random.Random) -> Scene:
        """A scenario and 4-12 of its objects; the test split's focus objects where it asks for them."""
        w = self.world
        sc, pool = rng.choice(self.pools)
        k = rng.randint(self.cfg.min_objects, min(self.cfg.max_objects, len(pool)))
        chosen = rng.sample(pool, k)
        if w.focus_tables and sc.name not in w.focus_scenarios:
            focus_pool = [o for o in pool if o.label in w.focus]
            if focus_pool and not any(o.label in w.focus for o in chosen):
                chosen[rng.randrange(k)] = rng.choice(focus_pool)
        return Scene(rng, sc, Table(w.kb, chosen))


class Objects:
    """What a turn is about, at one :class:`Scene`: targets, needs, absent objects."""

    def __init__(self, world: World, scene: Scene, absent_pool: list[str]):
        self.world = world
        self.scene = scene
        self.rng, self.table, self.scenario, self.given = scene.rng, scene.table, scene.scenario, scene.given
        self.absent_pool = absent_pool

    def targets(self) -> list[ObjectType]:
        """Objects not yet handed over, the test split's focus objects first when it has some."""
        free = [o for o in self.table.objects if o.label not in self.given]
        focus = [o for o in free if o.label in self.world.focus]
        if focus and self.rng.random() < 0.6:
            return focus
        return free

    def need_target(self, exclude: str | None = None) -> tuple[ObjectType, str] | None:
        options = [(o, n) for o in self.targets() if o.label != exclude for n in self.table.unique_needs(o)]
        return self.rng.choice(options) if options else None

    def absent_object(self) -> tuple[ObjectType, str] | None:
        """A real object type that is not on the table, and the name the human uses for it."""
        rng, kb = self.rng, self.world.kb
        scenario_pool = [lb for lb in self.scenario.objects if lb in self.world.absent_labels]
        for _ in range(12):
            pool = scenario_pool if scenario_pool and rng.random() < 0.6 else self.absent_pool
            label = rng.choice(pool)
            if label in self.table.label_set:
                continue
            obj = kb.objects[label]
            names = [label] * 3 + list(obj.synonyms)
            name = rng.choice(names)
            # The name must point at nothing on the table and, for a synonym, at this object type only.
            if self.table.mentions_nothing_here(name) and self.table.mentions_nothing_here(label) \
                    and (name == label or {o.label for o in kb.resolve(name)} <= self.world.absent_labels):
                return obj, name
        return None

    def absent_with_substitute(self) -> tuple[ObjectType, str] | None:
        """An absent object type that something on the table could stand in for (salt -> pepper)."""
        rng, kb = self.rng, self.world.kb
        candidates = {o.label for t in self.table.objects for n in t.needs for o in kb.objects_serving(n)}
        candidates = sorted(c for c in candidates if c in self.world.absent_labels and c not in self.table.label_set)
        rng.shuffle(candidates)
        for label in candidates[:8]:
            obj = kb.objects[label]
            if self.table.mentions_nothing_here(label) and self.table.substitutes_for(obj):
                return obj, label
        return None
