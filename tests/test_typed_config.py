"""Typed config dataclasses from YAML."""

from __future__ import annotations

from dataclasses import dataclass

import pytest

from manigpt_bt.config import from_mapping, load_yaml_text
from manigpt_bt.errors import ConfigError


@dataclass
class Rates:
    lr: float = 1e-3
    steps: int = 10


def test_a_rate_written_without_a_dot_is_a_number():
    # YAML 1.1 reads 3e-5 as a string; people write rates that way.
    assert from_mapping(Rates, load_yaml_text("lr: 3e-5\nsteps: 4\n")).lr == pytest.approx(3e-5)
    assert from_mapping(Rates, load_yaml_text("lr: 2.5E+1\n")).lr == 25.0


def test_a_word_for_a_number_says_where_it_is():
    with pytest.raises(ConfigError, match="expected a number") as err:
        from_mapping(Rates, load_yaml_text("steps: 2\nlr: fast\n", file="rates.yaml"))
    assert "rates.yaml:2" in str(err.value)
