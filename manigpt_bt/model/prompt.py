"""The prompt ``p`` of the paper and the history ``h`` as text, with windowing.

"You are in a kitchen. You can see an apple, a cup and a bread knife." followed by the
earlier turns and the query. Text prompts are what the Hugging Face causal-LM family reads;
the embedded model reads the same parts as separate encoder inputs.
"""

from __future__ import annotations

from collections.abc import Callable

from manigpt_bt.data.records import make_instruction
from manigpt_bt.dialogue import DialogueContext, Turn


def scene_prompt(scene: str, objects: list[str]) -> str:
    """The paper's prompt ``p``: the place and the labels in view, worded as the training data's."""
    place = scene.strip() or "a room"
    if not objects:
        return f"You are in {place}. You can see nothing on the table."
    return make_instruction(place, objects)


def clean_utterance(text: str, max_chars: int = 2000) -> str:
    """Make any input safe to put in a prompt: no control characters, bounded length.

    Long inputs keep their start and their end, where requests usually are.
    """
    text = "".join(ch if ch.isprintable() or ch in " \t" else " " for ch in (text or ""))
    text = " ".join(text.split())
    if len(text) > max_chars:
        half = max_chars // 2
        text = text[:half] + " … " + text[-half:]
    return text


def turn_lines(turn: Turn) -> list[str]:
    lines = [f"Human: {clean_utterance(turn.human)}", f"Action: {turn.action}"]
    if turn.outcome and turn.outcome != "done":
        lines.append(f"Outcome: {turn.outcome}")
    lines.append(f"AI: {turn.ai}")
    return lines


def window_history(history: list[Turn], fits: Callable[[list[Turn]], bool], max_turns: int = 8) -> list[Turn]:
    """The longest suffix of ``history`` (at most ``max_turns``) for which ``fits`` holds.

    Oldest turns go first, so the prompt ``p`` and the query always stay.
    """
    kept = list(history[-max_turns:]) if max_turns > 0 else []
    while kept and not fits(kept):
        kept.pop(0)
    return kept


def dialogue_prompt(ctx: DialogueContext, history: list[Turn] | None = None) -> str:
    """Full text prompt up to the action of the current turn (``Action:`` is the next token)."""
    turns = ctx.history if history is None else history
    lines = [scene_prompt(ctx.scene, ctx.objects)]
    for turn in turns:
        lines.extend(turn_lines(turn))
    lines.append(f"Human: {clean_utterance(ctx.query)}")
    lines.append("Action:")
    return "\n".join(lines)
