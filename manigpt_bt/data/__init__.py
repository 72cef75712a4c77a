"""Dialogue data for Mani-GPT: the knowledge base, the generator, splits, export and stats.

Entry points other areas use:

- :func:`manigpt_bt.data.records.read_dialogues` — read and check a dialogue JSONL file;
- :func:`manigpt_bt.data.export.export_eval` — a split as eval-format cases (``preset="paper"``);
- :func:`manigpt_bt.data.build.generate_dataset` — write train/validation/test and a manifest;
- :func:`manigpt_bt.data.stats.dataset_stats` — counts and phrasing diversity of a data folder.

Modules import lazily from here on purpose: ``manigpt-bt --help`` must not load the generator.
"""
