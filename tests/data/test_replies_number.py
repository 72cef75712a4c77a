"""Number agreement of robot replies: one table, used both ways."""

from manigpt_bt.data.replies import agree_plural, agree_singular


def test_plural_and_singular_agreement_undo_each_other():
    singular = "Here's the spoon, I'll pass it to you. Would it help?"
    plural = agree_plural(singular)
    assert plural == "Here are the spoon, I'll pass them to you. Would they help?"
    assert agree_singular(plural) == singular
