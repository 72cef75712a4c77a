"""manigpt-bt: Mani-GPT as the decision leaf of a py-trees behaviour tree for a Kinova Gen3."""

from pathlib import Path

__version__ = "0.1.0"

#: The repository (or installed source) root: trees/, robots/ and data/ live under it.
PROJECT_ROOT = Path(__file__).resolve().parent.parent
