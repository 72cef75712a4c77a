"""Run a policy (the model or a baseline) over intent-benchmark cases and time each turn.

A turn is what the person waits for: ``decide`` and then ``reply`` (with outcome ``done``,
since no robot runs here). Its wall-clock time is the prediction's ``latency_ms``.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

from manigpt_bt.dialogue import DONE
from manigpt_bt.errors import ManiGptError, ModelError
from manigpt_bt.evaluation.scoring import (
    EvalCase,
    Prediction,
    Report,
    expected_calibration_error,
    format_report,
    score,
)
from manigpt_bt.model.policy import Policy


def predict(policy: Policy, case: EvalCase, clock: Callable[[], float] = time.perf_counter) -> Prediction:
    """One timed turn of ``policy`` on ``case`` (history included)."""
    ctx = case.context()
    start = clock()
    try:
        decision = policy.decide(ctx)
        response = policy.reply(ctx, decision.action, DONE)
    except ManiGptError as exc:
        raise ModelError(f"case {case.id!r} ({case.where}): {exc}") from None
    latency_ms = (clock() - start) * 1000.0
    return Prediction(case.id, decision.action.name, list(decision.action.objects), response, round(latency_ms, 3),
                      decision.confidence)


def predict_all(policy: Policy, cases: list[EvalCase],
                progress: Callable[[int, int], None] | None = None) -> list[Prediction]:
    """Predictions for every case, in order; ``progress(done, total)`` after each.

    A policy with a ``warm_up()`` method (loading weights lazily) is warmed up first, untimed.
    """
    warm_up = getattr(policy, "warm_up", None)
    if callable(warm_up):
        warm_up()
    out = []
    for i, case in enumerate(cases, start=1):
        out.append(predict(policy, case))
        if progress is not None:
            progress(i, len(cases))
    return out


def percentile(values: list[float], q: float) -> float:
    """The ``q``-th percentile (0–100) with linear interpolation; 0 for no values."""
    if not values:
        return 0.0
    xs = sorted(values)
    pos = (len(xs) - 1) * q / 100.0
    lo = int(pos)
    hi = min(lo + 1, len(xs) - 1)
    return xs[lo] + (xs[hi] - xs[lo]) * (pos - lo)


@dataclass
class IntentResult:
    """Scores and latencies of one policy on one case file."""

    name: str
    report: Report
    predictions: list[Prediction]
    cases: list[EvalCase] = field(default_factory=list)

    @property
    def latencies_ms(self) -> list[float]:
        return [p.latency_ms for p in self.predictions]

    @property
    def ece(self) -> float | None:
        """Calibration of the confidences against strict correctness; None if the policy gives none."""
        if any(p.confidence is None for p in self.predictions) or not self.predictions:
            return None
        return expected_calibration_error([float(p.confidence) for p in self.predictions],
                                          [self.report.verdicts[p.id][0] for p in self.predictions])

    @property
    def safety(self):
        from manigpt_bt.evaluation.safety_scores import safety_scores

        return safety_scores(self.cases, self.predictions)

    def to_json(self) -> dict:
        lat = self.latencies_ms
        ece = self.ece
        return {"policy": self.name, **self.report.to_json(), "safety": self.safety.to_json(),
                **({"ece": round(ece, 4)} if ece is not None else {}),
                "latency_ms": {"p50": round(percentile(lat, 50), 3), "p95": round(percentile(lat, 95), 3),
                               "mean": round(sum(lat) / len(lat), 3) if lat else 0.0}}

    def format(self) -> str:
        lat = self.latencies_ms
        ece = self.ece
        return (format_report(self.report, title=f"{self.name}: {len(self.predictions)} cases")
                + f"\nlatency per turn (decide + reply): p50 {percentile(lat, 50):.1f} ms, "
                  f"p95 {percentile(lat, 95):.1f} ms"
                + (f"\ncalibration (ECE of the confidence against strict correctness): {ece:.3f}"
                   if ece is not None else "")
                + f"\n{self.safety.format()}")


def evaluate_intents(policy: Policy, cases: list[EvalCase], name: str = "policy",
                     progress: Callable[[int, int], None] | None = None) -> IntentResult:
    """Predict every case with ``policy`` and score the predictions."""
    predictions = predict_all(policy, cases, progress)
    return IntentResult(name, score(cases, predictions), predictions, cases)
