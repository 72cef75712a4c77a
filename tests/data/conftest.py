"""Fixtures of the data tests: a small knowledge base in a temporary folder."""

from __future__ import annotations

from pathlib import Path

import pytest
from data_kb import write_kb

from manigpt_bt.data.knowledge import KnowledgeBase, load_knowledge


@pytest.fixture(scope="session")
def kb_dir(tmp_path_factory) -> Path:
    return write_kb(tmp_path_factory.mktemp("kb"))


@pytest.fixture(scope="session")
def kb(kb_dir) -> KnowledgeBase:
    return load_knowledge(kb_dir)
