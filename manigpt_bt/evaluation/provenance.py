"""Which dataset a model was trained on, so that it is evaluated on that dataset's held-out world.

A generated dataset's test split is held out from *its own* training split (scenarios, objects
and templates chosen from the seed, see ``manigpt_bt/data/splits.py``). Another dataset's test
split is not held out from this model, so evaluations default to the folder named in the
model's ``train_config.json`` (``"data"``), when it is still on disk.
"""

from __future__ import annotations

import json
from pathlib import Path


def default_model_dir() -> Path:
    """The shipped model's folder."""
    from manigpt_bt.model import DEFAULT_MODEL_DIR

    return Path(DEFAULT_MODEL_DIR)


def training_data_dir(model_dir: str | Path | None) -> Path | None:
    """The data folder ``model_dir`` was trained on, if its config names one that has a manifest.

    A relative path is taken from the current folder (training writes it relative to the folder
    it ran in, the checkout's root).
    """
    folder = Path(model_dir) if model_dir is not None else default_model_dir()
    try:
        config = json.loads((folder / "train_config.json").read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError):
        return None
    data = config.get("data") if isinstance(config, dict) else None
    if not isinstance(data, str) or not data:
        return None
    candidate = Path(data) if Path(data).is_absolute() else Path.cwd() / data
    return candidate if (candidate / "manifest.json").is_file() else None
