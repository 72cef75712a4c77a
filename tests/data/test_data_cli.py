"""``manigpt-bt data ...``: bad arguments and broken files end with a message and exit 2, never a traceback."""

from __future__ import annotations

import json

import pytest
from data_kb import OBJECTS, SCENARIOS, write_kb

from manigpt_bt.cli import main


def run(argv, capsys):
    try:
        status = main(argv)
    except SystemExit as exc:  # argparse exits on bad arguments
        status = exc.code
    out = capsys.readouterr()
    assert "Traceback" not in out.err
    return status, out.out, out.err


def test_generate_stats_export_end_to_end(kb_dir, tmp_path, capsys):
    out = tmp_path / "d"
    status, stdout, _ = run(["data", "generate", "--n", "400", "--seed", "2", "--out", str(out), "--knowledge",
                             str(kb_dir), "--quiet", "--no-seeds"], capsys)
    assert status == 0 and "train 360, validation 20, test 20" in stdout
    status, stdout, _ = run(["data", "stats", str(out), "--json"], capsys)
    assert status == 0 and json.loads(stdout)["splits"]["train"]["dialogues"] == 360
    status, stdout, _ = run(["data", "stats", str(out)], capsys)
    assert status == 0 and "| situation |" in stdout
    status, stdout, _ = run(["data", "export-eval", "validation", "--data", str(out), "--out", str(tmp_path / "v.jsonl")],
                            capsys)
    assert status == 0 and (tmp_path / "v.jsonl").read_text().count("\n") == int(stdout.split()[1])


@pytest.mark.parametrize("args, message", [
    (["--n", "0"], "must be at least 1"),
    (["--n", "many"], "expected a whole number"),
    (["--test-share", "1.5"], "must be in [0, 1)"),
    (["--hold-out-scenarios", "9"], "hold-out-scenarios must be between 0 and 7"),
    (["--hold-out-objects", "0.9"], "no scenario has 4 graspable objects left"),
    (["--weight", "absent_need"], "expected KIND=WEIGHT"),
    (["--weight", "absnet_need=0.1"], "unknown episode kind 'absnet_need'"),
    (["--weight", "absent_need=lots"], "must be a number"),
    (["--weight", "absent_need=-1"], "must be finite and at least 0"),
    (["--extra-templates"], "needs the added one (--more-templates)"),
    (["--mention-share", "1.2"], "must be in [0, 1)"),
    (["--exclusion-share", "-0.1"], "must be in [0, 1)"),
])
def test_bad_generate_arguments(args, message, kb_dir, tmp_path, capsys):
    status, _, err = run(["data", "generate", "--out", str(tmp_path / "o"), "--knowledge", str(kb_dir), "--quiet",
                          "--no-seeds", *args], capsys)
    assert status == 2 and message in err


def generated(extra, kb_dir, tmp_path, capsys, n=300):
    """``data generate`` (seed 1) with the ``extra`` options: the training dialogues and the manifest."""
    out = tmp_path / "-".join(extra or ["default"])
    status, _, _ = run(["data", "generate", "--n", str(n), "--seed", "1", "--out", str(out), "--knowledge",
                        str(kb_dir), "--quiet", "--no-seeds", *extra], capsys)
    assert status == 0
    dialogues = [json.loads(line) for line in (out / "train.jsonl").read_text().splitlines()]
    return dialogues, json.loads((out / "manifest.json").read_text())


def test_an_episode_weight_changes_the_mix_and_is_recorded(kb_dir, tmp_path, capsys):
    def absent_need_turns(extra):
        dialogues, manifest = generated(extra, kb_dir, tmp_path, capsys)
        return sum(t["situation"] == "absent_need" for d in dialogues for t in d["dialogue"]), manifest

    default, _ = absent_need_turns([])
    more, manifest = absent_need_turns(["--weight", "absent_need=0.5"])
    assert more > 2 * default
    assert '"absent_need": 0.5' in json.dumps(manifest)


def test_the_mention_share_is_what_the_writer_uses_and_is_recorded(kb_dir, tmp_path, capsys):
    def writer(extra):
        return generated(extra, kb_dir, tmp_path, capsys, n=60)[1]["config"]["writer"]

    assert writer([])["p_mention"] == 0.15
    assert writer(["--mention-share", "0.4"])["p_mention"] == 0.4


def test_the_exclusion_share_rules_out_other_objects_in_view_and_never_what_is_handed_over(kb_dir, tmp_path, capsys):
    from manigpt_bt.actions import parse_action
    from manigpt_bt.model.features import excluded

    def direct_turns(extra):
        dialogues, _ = generated(extra, kb_dir, tmp_path, capsys)
        return [(d["objects"], t) for d in dialogues for t in d["dialogue"] if t["situation"].startswith("direct")]

    def ruled_out(turns):
        hits = [(lb, t) for objects, t in turns for lb in objects if excluded(lb, t["human"])]
        assert all(lb not in parse_action(t["action"]).objects for lb, t in hits)
        return len({id(t) for _, t in hits})

    default, more = direct_turns([]), direct_turns(["--exclusion-share", "0.8"])
    assert ruled_out(more) > 0.3 * len(more) > 3 * ruled_out(default)


def test_broken_knowledge_files_are_reported_with_their_position(tmp_path, capsys):
    broken = [dict(o) for o in OBJECTS]
    broken[3] = {**broken[3], "category": "condimentz"}
    kb = write_kb(tmp_path / "kb", broken, SCENARIOS)
    status, _, err = run(["data", "generate", "--out", str(tmp_path / "o"), "--knowledge", str(kb), "--quiet"], capsys)
    assert status == 2 and "unknown category 'condimentz'" in err and "things.yaml:" in err
    (kb / "scenarios.yaml").write_text("- name: [unclosed\n", encoding="utf-8")
    write_kb(kb, OBJECTS, [])
    (kb / "scenarios.yaml").write_text("- name: kitchen\n  description: [\n", encoding="utf-8")
    status, _, err = run(["data", "generate", "--out", str(tmp_path / "o"), "--knowledge", str(kb), "--quiet"], capsys)
    assert status == 2 and "scenarios.yaml:" in err
    status, _, err = run(["data", "generate", "--out", str(tmp_path / "o"), "--knowledge", str(tmp_path / "none")],
                         capsys)
    assert status == 2 and "has no objects/ folder" in err


def test_broken_seed_file_is_reported_with_its_line(kb_dir, tmp_path, capsys):
    seeds = tmp_path / "seed.jsonl"
    seeds.write_text('{"id": "s1"}\n', encoding="utf-8")
    status, _, err = run(["data", "generate", "--n", "50", "--out", str(tmp_path / "o"), "--knowledge", str(kb_dir),
                          "--seed-file", str(seeds), "--quiet"], capsys)
    assert status == 2 and "seed.jsonl:1" in err and "missing field 'scenario'" in err


def test_output_that_is_a_file(kb_dir, tmp_path, capsys):
    (tmp_path / "taken").write_text("x")
    status, _, err = run(["data", "generate", "--n", "30", "--out", str(tmp_path / "taken"), "--knowledge", str(kb_dir),
                          "--quiet", "--no-seeds"], capsys)
    assert status == 2 and "cannot create output folder" in err


def test_missing_data_folder(tmp_path, capsys):
    status, _, err = run(["data", "stats", str(tmp_path / "nope")], capsys)
    assert status == 2 and "data folder not found" in err
    status, _, err = run(["data", "export-eval", "test", "--data", str(tmp_path), "--out", str(tmp_path / "x")], capsys)
    assert status == 2 and "run 'manigpt-bt data generate" in err
