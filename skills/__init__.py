"""Skills: the behaviours the YAML trees call by registered id (installed as manigpt_bt.skills)."""
