"""Behaviour trees from YAML (format: ``docs/trees.md``).

- :mod:`~manigpt_bt.tree.registry` — behaviour ids and their declared parameters and ports.
- :mod:`~manigpt_bt.tree.skill` — the ``Skill`` / ``SlowSkill`` base classes.
- :mod:`~manigpt_bt.tree.loader` — YAML → checked :class:`~manigpt_bt.tree.treespec.TreeSpec` → py_trees.
- :mod:`~manigpt_bt.tree.nodes` — the format's built-in nodes (conditions, guard, timeout with a reason).
- :mod:`~manigpt_bt.tree.tick_bench` and :mod:`~manigpt_bt.tree.commands` — ``manigpt-bt tree …``, ``bench tick``.
"""
