"""The paper's Table 1: intent accuracy on direct, ambiguous and absent single-turn instructions.

Protocol (Mani-GPT, Section V): 50 directly specified, 50 ambiguously described and 50
not-existing single-turn instructions, scored by intent accuracy (grasp ≡ confirm, the object
set must match; an absent object must get ``respond``). Here the 150 cases come from the
held-out test split of the dataset the model was trained on (named in its ``train_config.json``;
else one generated with a fixed seed), exported by the data package with its ``paper`` preset; ReCLIP, INGRESS and the model are run on the same file and set beside the paper's own
figures. The results go to ``docs/results.md`` and a bar chart ``docs/results.png``.
"""

from __future__ import annotations

import contextlib
import datetime as _dt
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from manigpt_bt.errors import DataError, ManiGptError
from manigpt_bt.evaluation.intents import IntentResult, evaluate_intents, percentile
from manigpt_bt.evaluation.provenance import training_data_dir
from manigpt_bt.evaluation.results_page import update_section
from manigpt_bt.evaluation.scoring import EvalCase, load_cases

#: The columns of Table 1, in order.
CATEGORIES: tuple[str, ...] = ("direct", "ambiguous", "absent")
#: Cases per category in the paper's protocol.
PER_CATEGORY = 50
#: Seed and size of the dataset generated when no ``--data`` folder is given.
DEFAULT_DATA_SEED = 1234
DEFAULT_DATA_SIZE = 10000

#: The paper's figures (intent accuracy, %); ``None`` where the paper gives no per-category number.
PAPER_ROWS: dict[str, dict[str, float | None]] = {
    "ReCLIP (paper)": {"direct": None, "ambiguous": None, "absent": None, "overall": 44.0},
    "INGRESS (paper)": {"direct": None, "ambiguous": None, "absent": None, "overall": 41.3},
    "Mani-GPT (paper, GPT-Neo 2.7B)": {"direct": 90.0, "ambiguous": 88.0, "absent": 76.0, "overall": 84.6},
}


@dataclass
class TableRow:
    """One row: a name and its intent accuracy (%) per column; ``None`` prints as a dash."""

    name: str
    values: dict[str, float | None]
    source: str  # "paper" or "measured"
    result: IntentResult | None = None

    def to_json(self) -> dict:
        out = {"name": self.name, "source": self.source, "intent_percent": self.values}
        if self.result is not None:
            out["strict_percent"] = {c: round(100 * s.strict_rate, 1) for c, s in self.result.report.categories.items()}
            out["hallucinated"] = self.result.report.overall.hallucinated
            out["latency_ms_p50"] = round(percentile(self.result.latencies_ms, 50), 2)
        return out


@dataclass
class PaperTable:
    """The rows of Table 1 with what produced them."""

    rows: list[TableRow]
    cases_per_category: dict[str, int]
    data_dir: str
    seed: int
    model_dir: str | None
    #: The command that makes this table again.
    command: str = ""
    notes: list[str] = field(default_factory=list)

    def to_json(self) -> dict:
        return {"rows": [r.to_json() for r in self.rows], "cases_per_category": self.cases_per_category,
                "data": self.data_dir, "seed": self.seed, "model": self.model_dir or "default"}

    def format_text(self) -> str:
        return render_markdown_table(self.rows)


def measured_row(name: str, result: IntentResult) -> TableRow:
    """Intent accuracy (%) per Table 1 column and overall, from a scored run."""
    cats = result.report.categories
    values: dict[str, float | None] = {c: round(100 * cats[c].intent_rate, 1) if c in cats else None
                                       for c in CATEGORIES}
    values["overall"] = round(100 * result.report.overall.intent_rate, 1)
    return TableRow(name, values, "measured", result)


def _cell(v: float | None) -> str:
    return "—" if v is None else f"{v:.1f} %"


def render_markdown_table(rows: list[TableRow]) -> str:
    """Rows × (direct, ambiguous, absent, overall) intent accuracy as a markdown table."""
    lines = ["| method | direct | ambiguous | absent | overall |", "|---|---:|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r.name} | " + " | ".join(_cell(r.values.get(c)) for c in (*CATEGORIES, "overall")) + " |")
    return "\n".join(lines)


def select_protocol_cases(cases: list[EvalCase]) -> list[EvalCase]:
    """Single-turn cases of the three Table 1 categories, checked to be there."""
    chosen = [c for c in cases if c.category in CATEGORIES and not c.history]
    counts = {cat: sum(c.category == cat for c in chosen) for cat in CATEGORIES}
    empty = [cat for cat, n in counts.items() if n == 0]
    if empty:
        raise DataError(f"the exported cases have no single-turn {', '.join(empty)} instructions; "
                        f"Table 1 needs all of {', '.join(CATEGORIES)}")
    return chosen


# --------------------------------------------------------------------------- the data package


def generate_dataset(out_dir: Path, seed: int = DEFAULT_DATA_SEED, n: int = DEFAULT_DATA_SIZE) -> None:
    """Generate a dataset into ``out_dir`` with the data generator's Python API."""
    try:
        from manigpt_bt.data.build import GenerateConfig
        from manigpt_bt.data.build import generate_dataset as _generate
        from manigpt_bt.data.knowledge import load_knowledge
    except ImportError as exc:
        raise ManiGptError(f"the data generator is not available ({exc}); pass --data DIR") from None
    _generate(load_knowledge(), GenerateConfig(n=n, seed=seed), out_dir)


def export_paper_cases(data_dir: Path, out_file: Path, seed: int) -> None:
    """The data package's export of the test split with the ``paper`` preset (3 × 50 cases)."""
    try:
        from manigpt_bt.data.export import export_eval
    except ImportError as exc:
        raise ManiGptError(f"the data package's eval export is not available ({exc})") from None
    export_eval("test", data_dir, out=out_file, preset="paper", seed=seed)


# --------------------------------------------------------------------------- outputs


def write_results_markdown(table: PaperTable, path: Path) -> None:
    """``docs/results.md``: Table 1, how it was made, and the strict scores beside it."""
    measured = [r for r in table.rows if r.result is not None]
    n = table.cases_per_category
    lines = [
        "## The paper's Table 1",
        "",
        "Intent accuracy on single-turn instructions (Mani-GPT, Table 1): `grasp` and `confirm` count as "
        "the same intent, the object set must match the expected one, and an object that is not on the "
        "table must get `respond` (saying it is not there).",
        "",
        render_markdown_table(table.rows),
        "",
        f"Measured rows: {n.get('direct', 0)} direct, {n.get('ambiguous', 0)} ambiguous and "
        f"{n.get('absent', 0)} absent instructions from the held-out test split of `{table.data_dir}` "
        f"(export preset `paper`, seed {table.seed}); model: `{table.model_dir or 'shipped default'}`. "
        "Paper rows are the figures printed in the paper; it gives only overall figures for ReCLIP and "
        "INGRESS (\"—\": not given).",
        "",
        "ReCLIP and INGRESS here are text-only re-implementations (`manigpt_bt/evaluation/baselines.py`): "
        "ReCLIP ranks the visible labels by MiniLM similarity to the request, INGRESS matches the request's "
        "words against each label's name, synonyms and attributes. Like the originals they always grasp "
        "something, so they cannot be right on absent objects.",
        "",
        "### Measured details",
        "",
        "| method | strict direct | strict ambiguous | strict absent | strict overall | hallucinated | p50 latency |",
        "|---|---:|---:|---:|---:|---:|---:|",
    ]
    for r in measured:
        rep = r.result.report
        cells = [f"{100 * rep.categories[c].strict_rate:.1f} %" if c in rep.categories else "—" for c in CATEGORIES]
        lines.append(f"| {r.name} | " + " | ".join(cells) + f" | {100 * rep.overall.strict_rate:.1f} % | "
                     f"{rep.overall.hallucinated} | {percentile(r.result.latencies_ms, 50):.1f} ms |")
    lines += ["", *table.notes, "",
              f"Regenerate: `{table.command}` (run {_dt.date.today().isoformat()}). Chart: `results.png`.", ""]
    update_section(path, "table1", "\n".join(lines))


def write_results_chart(table: PaperTable, path: Path) -> None:
    """Grouped bars of intent accuracy per column; missing paper figures are left out."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    columns = (*CATEGORIES, "overall")
    fig, ax = plt.subplots(figsize=(9, 4.2), dpi=120)
    width = 0.8 / len(table.rows)
    for i, row in enumerate(table.rows):
        xs = [j + (i - (len(table.rows) - 1) / 2) * width for j, c in enumerate(columns) if row.values.get(c) is not None]
        ys = [row.values[c] for c in columns if row.values.get(c) is not None]
        bars = ax.bar(xs, ys, width, label=row.name, hatch="//" if row.source == "paper" else None,
                      edgecolor="white" if row.source == "paper" else None)
        ax.bar_label(bars, fmt="%.0f", fontsize=7, padding=1)
    ax.set_xticks(range(len(columns)), columns)
    ax.set_ylabel("intent accuracy (%)")
    ax.set_ylim(0, 109)
    ax.set_title("Table 1: single-turn intent accuracy (hatched: the paper's figures)")
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=3, frameon=False)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)


# --------------------------------------------------------------------------- the run


def run_paper_table(data_dir: str | None = None, model_dir: str | None = None, seed: int = 0,
                    results_md: str | Path | None = "docs/results.md",
                    results_png: str | Path | None = "docs/results.png",
                    cases_file: str | Path | None = None, policies: dict | None = None,
                    progress: Callable[[str], Callable[[int, int], None] | None] | None = None) -> PaperTable:
    """Run Table 1's protocol and write the results.

    ``cases_file`` skips the export (an eval-format file of the three categories); ``policies``
    (name -> Policy) replaces ReCLIP, INGRESS and the model, for tests.
    """
    caveat = ""
    with contextlib.ExitStack() as stack:
        if cases_file is None:
            tmp = Path(stack.enter_context(tempfile.TemporaryDirectory(prefix="manigpt-table1-")))
            trained_on = training_data_dir(model_dir) if data_dir is None else None
            if data_dir is not None:
                source, shown = Path(data_dir), data_dir
            elif trained_on is not None:  # the model's own held-out test split
                source, shown = trained_on, f"{trained_on} (the model's training data)"
            else:
                generate_dataset(tmp / "data")
                source = tmp / "data"
                shown = f"generated, seed {DEFAULT_DATA_SEED}, n {DEFAULT_DATA_SIZE}"
                caveat = ("Caveat: the model names no training data on disk (train_config.json), so a dataset "
                          "was generated; its test split is held out of that dataset's training split, not "
                          "necessarily of this model's. Pass --data with the model's training data.")
            cases_file = tmp / "table1.jsonl"
            export_paper_cases(source, cases_file, seed)
        else:
            shown = str(cases_file)
        cases = select_protocol_cases(load_cases(cases_file))
    if policies is None:
        from manigpt_bt.evaluation.baselines import IngressBaseline, ReclipBaseline
        from manigpt_bt.model import load_policy

        policies = {"ReCLIP (ours, text-only)": ReclipBaseline(), "INGRESS (ours, text-only)": IngressBaseline(),
                    "Mani-GPT (ours)": load_policy(model_dir)}
    measured = []
    for name, policy in policies.items():
        measured.append(measured_row(name, evaluate_intents(policy, cases, name=name,
                                                            progress=progress(name) if progress else None)))
    paper = [TableRow(name, dict(values), "paper") for name, values in PAPER_ROWS.items()]
    # ReCLIP, INGRESS, the paper's Mani-GPT, then ours: each baseline beside its paper figure
    rows = [paper[0], *measured[:1], paper[1], *measured[1:2], paper[2], *measured[2:]]
    command = "manigpt-bt eval paper-table" + (f" --data {data_dir}" if data_dir else "") \
        + (f" --model {model_dir}" if model_dir else "") + f" --seed {seed}"
    table = PaperTable(rows, {c: sum(x.category == c for x in cases) for c in CATEGORIES}, shown, seed,
                       model_dir, command)
    if caveat:
        table.notes.append(caveat)
    short = [c for c, k in table.cases_per_category.items() if k < PER_CATEGORY]
    if short:
        table.notes.append(f"Note: fewer than {PER_CATEGORY} cases in {', '.join(short)}.")
    if results_md:
        write_results_markdown(table, Path(results_md))
    if results_png:
        write_results_chart(table, Path(results_png))
    return table
