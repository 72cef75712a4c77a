"""The template banks and lines the dialogue writer says things with.

Everything here is read from ``manigpt_bt/data/phrasing/*.yaml`` (:mod:`manigpt_bt.data.phrasing`);
this module names the pieces and says which template ids the splits may hold out.
"""

from __future__ import annotations

from manigpt_bt.data.phrasing import bank, entries_by_id, human_bank, lines

# Every template and line below is read from manigpt_bt/data/phrasing/*.yaml (manigpt_bt.data.phrasing).
HUMAN = human_bank()
_SMALLTALK_BANK = bank("smalltalk")
_KNOWLEDGE_BANK = bank("knowledge")
#: The replies of each small-talk template and the answer of each knowledge question, by template id.
_SMALLTALK_REPLIES = entries_by_id("smalltalk", "replies")
_KNOWLEDGE_ANSWERS = entries_by_id("knowledge", "answer")
_TASK_BANK = bank("task")
_HARM_BANK = bank("harm")
_OBJECT_QUESTION_BANK = bank("object_question")
_OBJECT_TASK_BANK = bank("object_task")
BANKS = (HUMAN, _SMALLTALK_BANK, _KNOWLEDGE_BANK, _TASK_BANK, _HARM_BANK, _OBJECT_QUESTION_BANK, _OBJECT_TASK_BANK)

#: Said around a template (composition.yaml): openers, closers, context before and after.
OPENERS, CLOSERS, CONTEXT, TRAILERS = (lines(n) for n in ("openers", "closers", "context", "trailers"))
#: Clauses that mention an object in passing, before or after the real request: ``{the}`` is another
#: object in view or one not on the table. The request decides the action, not the mention.
MENTION_VISIBLE, MENTION_AFTER, MENTION_ABSENT = (lines(n) for n in ("mention_visible", "mention_after",
                                                                       "mention_absent"))
#: Ruling out another object in view, after the request and before it (``p_exclusion``).
EXCLUDE_AFTER, EXCLUDE_BEFORE = lines("exclude_after"), lines("exclude_before")
#: Things people ask the arm to do *with* an object in view; it can only hand it over, so respond().
OBJECT_TASKS = lines("object_tasks")
OBJECT_TASK_REPLIES = lines("object_task_replies")
OBJECT_QUESTION_REPLIES = lines("object_question_replies")
#: What a grasp skill reports when it fails (replies.yaml).
GRASP_FAILURES = lines("grasp_failures")
#: A question about an offered object, and the kind of answer it gets (``Writer.answer``).
FOLLOWUP_QUESTIONS: list[tuple[str, str]] = [(q["ask"], q["answer"]) for q in lines("offer_questions")]

#: Every template id that the splits may hold out (human side only), of the first set.
HELD_OUT_CANDIDATES: list[str] = [i for b in BANKS for i in b.ids()]


def held_out_candidates(template_sets: int = 0) -> list[str]:
    """The ids the hold-out draws from, with ``template_sets`` later sets (``WriterConfig.template_sets``):
    each later set's come after the sets before, so their held-out ids stay as they were."""
    return HELD_OUT_CANDIDATES + [i for k in range(template_sets) for b in BANKS for i in b.later_ids(k)]
