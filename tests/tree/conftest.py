import py_trees
import pytest


@pytest.fixture(autouse=True)
def fresh_blackboard():
    """py_trees' blackboard is process-global: every test starts and ends with an empty one."""
    py_trees.blackboard.Blackboard.clear()
    yield
    py_trees.blackboard.Blackboard.clear()
