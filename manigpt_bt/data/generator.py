"""The dialogue generator: single- and multi-round dialogues at random tables, labelled with the
action policy of eval-format.md.

It stands in for the paper's ChatGPT self-instruct step. A dialogue is a table (4-12 object
types from a scenario's pool) and a chain of *episodes*: a direct request (maybe failing, maybe
corrected), a need that is confirmed and then accepted, declined or redirected, an absent
object with or without a substitute, a harmful request, small talk. Each episode knows its
right action because the generator built the table to make it unambiguous.

The writer is put together from pieces with one job each: ``scene.py`` chooses the scenario, the
table and what a turn is about; ``speaker.py`` phrases what the person says (templates, decoration,
mentions, references, typing noise); ``replies.py`` what the robot says; ``episodes.py`` the
episodes; ``wording.py`` names the banks and lines read from ``phrasing/*.yaml``. This module
holds the configuration and the loop that chooses the episodes.

Everything random comes from one ``random.Random`` per dialogue, seeded from the run seed,
the split and the index, so a run is reproducible and any dialogue can be regenerated alone.
"""

from __future__ import annotations

import random
from collections import Counter
from dataclasses import dataclass, field

from manigpt_bt.data.episodes import Episodes
from manigpt_bt.data.knowledge import KnowledgeBase, Scenario
from manigpt_bt.data.noise import NoiseConfig
from manigpt_bt.data.records import Dialogue, DialogueTurn, make_instruction
from manigpt_bt.data.replies import Replier
from manigpt_bt.data.scene import Objects, Tables
from manigpt_bt.data.speaker import Speaker
from manigpt_bt.errors import ConfigError


@dataclass(frozen=True)
class World:
    """What one split may use: scenarios, table objects, absent objects and templates.

    ``focus`` labels are preferred as targets (the test split's held-out objects), and with
    ``focus_tables`` every table outside a ``focus_scenarios`` scenario gets at least one of them.
    """

    kb: KnowledgeBase
    scenarios: tuple[Scenario, ...]
    table_labels: frozenset[str]
    absent_labels: frozenset[str]
    held_out_templates: frozenset[str] = frozenset()
    prefer_held_out: float = 0.0
    focus: frozenset[str] = frozenset()
    focus_scenarios: frozenset[str] = frozenset()
    focus_tables: bool = False


@dataclass(frozen=True)
class WriterConfig:
    """Sizes and mixing weights of the generated dialogues."""

    min_objects: int = 4
    max_objects: int = 12
    #: Probabilities of 1, 2, 3, 4 episodes in a dialogue (with follow-ups this gives >= 40 % with 3+ turns).
    episode_counts: tuple[float, ...] = (0.36, 0.30, 0.22, 0.12)
    #: Relative weights of the episode kinds.
    weights: dict[str, float] = field(default_factory=lambda: {
        "direct": 0.23, "need": 0.20, "need_shared": 0.03, "need_pair": 0.06, "absent": 0.15, "absent_need": 0.05,
        "harmful": 0.10, "smalltalk": 0.06, "knowledge": 0.06, "incapable": 0.06, "hazard_ok": 0.04,
        "scene_question": 0.03, "object_question": 0.04, "object_task": 0.04})
    p_greeting: float = 0.10
    p_thanks_end: float = 0.18
    p_grasp_failure: float = 0.10
    p_correction: float = 0.10
    #: A request that mentions another object in passing ("I'm slicing the bread, pass the butter").
    p_mention: float = 0.15
    #: "another one of those" after a hand-over of something there are several of.
    p_repeat: float = 0.10
    #: A request by name that also rules out another object in view ("the mug, not the fork"), on
    #: top of the mentions; 0 draws nothing, so data written without it stays as it was.
    p_exclusion: float = 0.0
    #: Also say things with the added templates (the ``added`` sets in ``phrasing/*.yaml``; the shipped model's data has them).
    more_templates: bool = False
    #: Also the third set (the ``extra`` sets; only with ``more_templates``; the shipped model's last epoch had it).
    extra_templates: bool = False
    noise: NoiseConfig = NoiseConfig()

    def __post_init__(self) -> None:
        if self.extra_templates and not self.more_templates:
            # The third set's hold-out is drawn after the second's, so it is defined only with it.
            raise ConfigError("the extra template set (--extra-templates) needs the added one (--more-templates)")

    @property
    def template_sets(self) -> int:
        """How many template sets after the first one turns are phrased with."""
        return int(self.more_templates) + int(self.extra_templates)


class Writer:
    """Writes dialogues for one :class:`World`; one instance per split, one rng per dialogue.

    It puts the pieces together: :class:`~manigpt_bt.data.scene.Tables` chooses the scene,
    :class:`~manigpt_bt.data.episodes.Episodes` (with the scene's ``Objects``, a ``Speaker`` and a
    ``Replier``) writes the turns, and this class chooses how many episodes of which kind.
    """

    def __init__(self, world: World, cfg: WriterConfig = WriterConfig()):
        self.world = world
        self.cfg = cfg
        #: How often each human-side template id was used (the split tests check held-out ids here).
        self.used_templates: Counter[str] = Counter()
        self.tables = Tables(world, cfg)

    def dialogue(self, did: str, seed: str) -> Dialogue:
        """One dialogue; ``seed`` fixes every choice in it."""
        rng = random.Random(seed)
        scene = self.tables.draw(rng)
        objects = Objects(self.world, scene, self.tables.absent_pool)
        speaker = Speaker(self.world, self.cfg, scene, objects, self.used_templates)
        episodes = Episodes(self.world, self.cfg, scene, objects, speaker, Replier(rng, scene.table))
        by_kind = episodes.by_kind()
        turns: list[DialogueTurn] = []
        if rng.random() < self.cfg.p_greeting:
            turns += episodes.ep_smalltalk(greeting=True)
        n_episodes = rng.choices(range(1, len(self.cfg.episode_counts) + 1), self.cfg.episode_counts)[0]
        kinds, weights = zip(*self.cfg.weights.items(), strict=True)
        attempts = 0
        done = 0
        while done < n_episodes and attempts < 20:
            attempts += 1
            kind = rng.choices(kinds, weights)[0]
            episode = by_kind[kind]()
            if episode:
                turns += episode
                done += 1
        if not turns:  # every episode kind was impossible at this table: small talk always works
            turns = episodes.ep_smalltalk()
        if rng.random() < self.cfg.p_thanks_end and turns[-1].situation != "thanks":
            turns += episodes.ep_thanks()
        table = scene.table
        return Dialogue(did, scene.scenario.name, make_instruction(scene.scenario.description, table.labels),
                        table.labels, turns)
