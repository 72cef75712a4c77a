"""Skills: the behaviours the YAML trees call by registered id (installed as ``manigpt_bt.skills``).

Each module here registers its skills with :func:`manigpt_bt.tree.registry.register` when
imported; :func:`load_all` imports them all. A new skill module is picked up by being here.
"""

from __future__ import annotations

import importlib
import pkgutil


def load_all() -> None:
    """Import every skill module so its behaviours are registered."""
    for info in pkgutil.iter_modules(__path__):
        if not info.name.startswith("_"):
            importlib.import_module(f"{__name__}.{info.name}")
