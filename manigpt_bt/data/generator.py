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
episodes; ``wording.py`` names the banks and lines read from ``phrasing/*.yaml``; ``world.py`` holds
the configuration. This module holds the loop that chooses the episodes.

Everything random comes from one ``random.Random`` per dialogue, seeded from the run seed,
the split and the index, so a run is reproducible and any dialogue can be regenerated alone.
"""

from __future__ import annotations

import random
from collections import Counter

from manigpt_bt.data.episodes import Episodes
from manigpt_bt.data.records import Dialogue, DialogueTurn, make_instruction
from manigpt_bt.data.replies import Replier
from manigpt_bt.data.scene import Objects, Tables
from manigpt_bt.data.speaker import Speaker
from manigpt_bt.data.world import World, WriterConfig

__all__ = ["World", "Writer", "WriterConfig"]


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
