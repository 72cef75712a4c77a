"""manigpt-bt: Mani-GPT as the decision leaf of a py-trees behaviour tree for a Kinova Gen3."""

__version__ = "0.1.0"

# The files the package reads at run time (trees, robot, scenes, models, seed dialogues) are
# package data under manigpt_bt/assets/, found through manigpt_bt.resources.
