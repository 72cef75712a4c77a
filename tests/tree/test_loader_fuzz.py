"""Whatever a tree file holds, the loader answers with a TreeError or a tree — never a traceback."""

from __future__ import annotations

import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from tree_doubles import make_registry

from manigpt_bt.errors import TreeError
from manigpt_bt.tree.loader import parse_tree_text

REGISTRY = make_registry()
# Words the format and the registry know, so random trees get past the first check often.
WORDS = st.sampled_from(["root", "blackboard", "provided", "behaviour", "sequence", "selector", "parallel",
                         "memory", "policy", "synchronise", "timeout", "seconds", "retry", "attempts", "guard",
                         "when", "condition", "key", "field", "equals", "in", "is_set", "include", "remap",
                         "params", "ports", "name", "say", "decide", "action_is", "action", "prefix", "ticks",
                         "/reply/text", "/decision/action", "success_on_all", "one_shot", "inverter", "x.yaml"])
SCALARS = st.one_of(st.none(), st.booleans(), st.integers(-3, 3), st.floats(-2, 2, allow_nan=False), WORDS,
                    st.text(max_size=5))
NODES = st.recursive(SCALARS, lambda inner: st.one_of(st.lists(inner, max_size=3),
                                                      st.dictionaries(WORDS, inner, max_size=4)), max_leaves=12)


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.one_of(NODES, st.dictionaries(st.just("root"), NODES, min_size=1)))
def test_random_documents_give_a_tree_or_a_tree_error(tmp_path_factory, document):
    text = yaml.safe_dump(document)
    try:
        parse_tree_text(text, REGISTRY, file="fuzz.yaml", base=tmp_path_factory.getbasetemp())
    except TreeError as exc:
        assert str(exc)
        assert exc.where is None or exc.where.startswith("fuzz.yaml:")


@settings(max_examples=200, deadline=None)
@given(st.text(max_size=60))
def test_random_text_gives_a_tree_or_a_tree_error(text):
    try:
        parse_tree_text(text, REGISTRY, file="fuzz.yaml")
    except TreeError as exc:
        assert str(exc)
