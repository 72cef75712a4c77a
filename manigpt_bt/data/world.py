"""What a split may use (:class:`World`) and how its dialogues are sized and mixed
(:class:`WriterConfig`): the dialogue generator's two configurations, apart from its pieces so
that each piece (scene, speaker, episodes) can name them without importing the generator.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from manigpt_bt.data.knowledge import KnowledgeBase, Scenario
from manigpt_bt.data.noise import NoiseConfig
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
