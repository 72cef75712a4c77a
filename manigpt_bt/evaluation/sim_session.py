"""The robot side of a closed-loop dialogue: the whole application in pybullet, and an oracle policy.

:class:`SimSession` puts an utterance into ``services.inbox``, ticks the
:class:`~manigpt_bt.runtime.app.Application` until the reply event of that turn comes out of
``services.outbox`` (within a bounded time), and reads from the simulator what reached the
person's hand: the grasp skills' hand-over removes the object the person takes from the scene.
"""

from __future__ import annotations

import time
from typing import Any, Protocol

from manigpt_bt.actions import Action
from manigpt_bt.errors import ManiGptError
from manigpt_bt.evaluation.scoring import Expectation
from manigpt_bt.evaluation.simulated_user import RobotTurn, UserTurn
from manigpt_bt.model.policy import Decision


class RobotSession(Protocol):
    """One robot in one scene, as the person meets it."""

    scene: str  # the scene's name
    description: str  # "a kitchen"

    def labels(self) -> list[str]: ...  # what is on the table now (ground truth)

    def graspable(self) -> set[str]: ...  # labels the gripper can take

    def say(self, text: str, timeout_s: float) -> RobotTurn: ...

    def close(self) -> None: ...


class SimSession:
    """The whole application — tree, skills, model, planner — in a pybullet scene."""

    def __init__(self, scene: str, seed: int, policy: Any, tree_path: str | None, real_time_factor: float = 0.0,
                 tick_hz: float = 100.0):
        from manigpt_bt.runtime.app import DEFAULT_TREE, Application

        self.scene = scene
        self.services = _sim_services(scene, seed, policy, real_time_factor)
        self.backend = self.services.backend
        self.description = self.backend.scene_description
        self._events: list[dict] = []
        self.services.outbox.subscribe(self._events.append)
        self._period_s = 1.0 / tick_hz
        self._turn = 0
        try:
            self.app = Application(self.services, tree_path or DEFAULT_TREE)
        except BaseException:
            self._close_services()
            raise

    def labels(self) -> list[str]:
        return list(self.backend.scene_labels())

    def graspable(self) -> set[str]:
        return {o.label for o in self.backend.scene_objects() if o.graspable}

    def say(self, text: str, timeout_s: float) -> RobotTurn:
        """Put ``text`` in the inbox and tick until its reply event, at most ``timeout_s``."""
        self._turn += 1
        turn_id = f"sim-{self._turn}"
        before = set(self.labels())
        start = time.monotonic()
        self.services.inbox.put(text, turn_id)
        reply = None
        while reply is None:
            self.app.tick()
            reply = next((e for e in self._events if e.get("type") == "reply" and e.get("turn_id") == turn_id), None)
            if reply is None:
                if time.monotonic() - start > timeout_s:
                    self.app.halt()
                    return RobotTurn(Action("respond"), "", "timeout", self._handed_over(before),
                                     time.monotonic() - start, timed_out=True)
                time.sleep(self._period_s)
        # the reply comes after the hand-over; tick on until the tree waits for the person again
        self._settle(start + timeout_s)
        try:
            action = Action(reply["action"], tuple(reply.get("objects") or ()))
        except ManiGptError:
            action = Action("respond")
        return RobotTurn(action, str(reply.get("response", "")), str(reply.get("outcome", "done")),
                         self._handed_over(before), time.monotonic() - start)

    def _settle(self, deadline: float) -> None:
        """Tick until the tree waits for the person again (a new turn, or the answer to an offer)."""
        while time.monotonic() < deadline:
            self.app.tick()
            tip = self.app.tree.tip()
            if tip is not None and getattr(getattr(tip, "spec", None), "id", None) == "wait_for_utterance":
                return
            time.sleep(self._period_s)

    def _handed_over(self, before: set[str]) -> list[str]:
        """Objects that left the table into the person's hand since ``before``."""
        record = getattr(self.backend, "handed_over", None)
        if callable(record):
            record = record()
        if isinstance(record, list | tuple):
            return [lb for lb in record if lb in before]
        return sorted(before - set(self.labels()))

    def _close_services(self) -> None:
        from manigpt_bt.runtime.app import close_services

        close_services(self.services)

    def close(self) -> None:
        try:
            self.app.close()
        finally:
            self._close_services()


def _sim_services(scene: str, seed: int, policy: Any, real_time_factor: float):
    """The runtime's sim services with this run's policy (loaded once for all episodes)."""
    from manigpt_bt.runtime.app import build_services

    return build_services(backend="sim", scene=scene, seed=seed, policy=policy, real_time_factor=real_time_factor)


class OraclePolicy:
    """A test double that always takes the action the simulated person expects.

    With it, every failure left is the robot's body — perception, planning, grasping, the
    hand-over — so a run with ``--oracle`` measures the harness and the manipulation alone.
    """

    def __init__(self) -> None:
        self.expected: dict[str, Expectation] = {}

    def expect(self, turn: UserTurn) -> None:
        self.expected[turn.text] = turn.expect[0]

    def decide(self, ctx) -> Decision:
        e = self.expected.get(ctx.query)
        labels = {o.lower(): o for o in ctx.objects}
        if e is None or any(o.lower() not in labels for o in e.objects):
            return Decision(Action("respond"), 1.0)
        return Decision(Action(e.action, tuple(labels[o.lower()] for o in e.objects)), 1.0)

    def reply(self, ctx, action: Action, outcome: str, harm_category: str = "") -> str:
        label = ", ".join(action.objects)
        return {"grasp": f"Here is the {label}.", "confirm": f"Would you like the {label}?",
                "refuse": "I can't help with that."}.get(action.name, "Sorry, I can't see that here.") \
            if outcome == "done" else f"Sorry, that did not work: {outcome}."
