"""YAML behaviour trees → checked :class:`TreeSpec` → py_trees behaviours.

The format is documented in ``docs/trees.md``. In short, a tree file is::

    blackboard:
      provided: [/scene/description]    # keys the runtime writes (only read in the root file)
    root:
      name: Turn
      memory: true
      sequence:
        - behaviour: wait_for_utterance
        - include: respond.yaml
          remap: {/reply/text: /reply/offer}

Leaves name a registered behaviour id; nothing in a file is imported or evaluated. Every
error is a :class:`~manigpt_bt.errors.TreeError` naming ``file:line:col`` and what was expected.
:func:`parse_tree` checks a tree without constructing anything (no simulator, no model);
:func:`build_tree` constructs the behaviours with the runtime's services.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import py_trees
import yaml
from py_trees.common import OneShotPolicy, ParallelPolicy

from manigpt_bt.config import PosDict, PosList, did_you_mean, load_yaml, load_yaml_text
from manigpt_bt.errors import ConfigError, ManiGptError, TreeError
from manigpt_bt.tree.nodes import CONDITION_OPS, Condition, ConditionLeaf, Guard, TimeoutWithReason
from manigpt_bt.tree.registry import Registry, default_registry
from manigpt_bt.tree.skill import REASON_KEY
from manigpt_bt.tree.treespec import (
    COMPOSITE_KINDS,
    DECORATOR_KINDS,
    NODE_KINDS,
    CompositeSpec,
    ConditionSpec,
    DecoratorSpec,
    LeafSpec,
    NodeSpec,
    TreeSpec,
    walk,
)

_KEY_RE = re.compile(r"^(/[A-Za-z0-9_\-]+)+$")
_FILE_KEYS = ("blackboard", "root")
#: Attribute keys each node kind accepts besides its kind key, and which of them are required.
_ATTRS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "behaviour": (("name", "params", "ports"), ()),
    "sequence": (("name", "memory"), ("memory",)),
    "selector": (("name", "memory"), ("memory",)),
    "parallel": (("name", "policy", "synchronise"), ("policy",)),
    "timeout": (("name", "seconds", "reason"), ("seconds",)),
    "retry": (("name", "attempts"), ("attempts",)),
    "inverter": (("name",), ()),
    "one_shot": (("name", "policy"), ("policy",)),
    "guard": (("name", "when"), ("when",)),
    "condition": (("name",), ()),
    "include": (("name", "remap"), ()),
}
_PARALLEL_POLICIES = ("success_on_all", "success_on_one")
_ONE_SHOT_POLICIES = {"on_completion": OneShotPolicy.ON_COMPLETION,
                      "on_successful_completion": OneShotPolicy.ON_SUCCESSFUL_COMPLETION}
_SCALARS = (str, int, float, bool)


def _where(data: Any, key: Any = None) -> str | None:
    return data.where(key) if isinstance(data, PosDict | PosList) else None


def _check_key(value: Any, what: str, where: str | None) -> str:
    if not isinstance(value, str) or not _KEY_RE.match(value):
        raise TreeError(f"{what}: expected a blackboard key such as '/decision/action', got {value!r}", where=where)
    return value


def _read_yaml(file: str, text: str | None = None) -> Any:
    """YAML of a tree file (or ``text``), every failure a TreeError with a position."""
    try:
        return load_yaml(file) if text is None else load_yaml_text(text, file)
    except ConfigError as exc:
        message = str(exc)
        if exc.where and message.endswith(f" at {exc.where}"):
            message = message[: -len(f" at {exc.where}")]
        raise TreeError(message, where=exc.where) from None
    except yaml.YAMLError as exc:
        # Reader errors (control characters, bad encoding) are not "marked" errors: the
        # shared loader lets them through, so they are caught here.
        position = getattr(exc, "position", None)
        where = f"{file}:char {position}" if position is not None else file
        raise TreeError(f"YAML error: {getattr(exc, 'reason', exc)}", where=where) from None


class _Parser:
    """Parses one root file and its includes; holds the include stack for cycle detection."""

    def __init__(self, registry: Registry):
        self.registry = registry
        self.stack: list[Path] = []
        self.files: list[str] = []

    # -- files -----------------------------------------------------------------------------
    def parse_file(self, path: Path, where: str | None) -> tuple[NodeSpec, frozenset[str]]:
        resolved = path.resolve()
        if resolved in self.stack:
            chain = " → ".join(p.name for p in [*self.stack[self.stack.index(resolved):], resolved])
            raise TreeError(f"include cycle: {chain}", where=where)
        if not path.is_file():
            raise TreeError(f"subtree file not found: {path}", where=where)
        data = _read_yaml(str(path))
        self.files.append(str(path))
        self.stack.append(resolved)
        try:
            return self.parse_document_body(data, str(path), path)
        finally:
            self.stack.pop()

    def parse_document_body(self, data: Any, file: str, path: Path) -> tuple[NodeSpec, frozenset[str]]:
        # The caller keeps the include stack (cycle detection); this checks one file's layout.
        if not isinstance(data, PosDict):
            raise TreeError(f"a tree file must be a mapping with a 'root' node, got {type(data).__name__}",
                            where=_where(data) or f"{file}:1:1")
        for key in data:
            if key not in _FILE_KEYS:
                raise TreeError(f"unknown top-level key {key!r}{did_you_mean(str(key), _FILE_KEYS)}; "
                                f"expected {', '.join(_FILE_KEYS)}", where=data.where(key))
        if "root" not in data:
            raise TreeError("a tree file needs a 'root' node", where=data.where())
        provided = self._parse_blackboard(data.get("blackboard"), data.where("blackboard"))
        return self.parse_node(data["root"], data.where("root"), base=path.parent), provided

    def _parse_blackboard(self, section: Any, where: str) -> frozenset[str]:
        if section is None:
            return frozenset()
        if not isinstance(section, PosDict):
            raise TreeError("blackboard: expected a mapping such as {provided: [/scene/description]}", where=where)
        for key in section:
            if key != "provided":
                raise TreeError(f"unknown key {key!r} in blackboard{did_you_mean(str(key), ['provided'])}; "
                                "expected 'provided'", where=section.where(key))
        keys = section.get("provided", [])
        if not isinstance(keys, list):
            raise TreeError("blackboard.provided: expected a list of keys", where=section.where("provided"))
        return frozenset(_check_key(k, "blackboard.provided", _where(keys, i) or section.where("provided"))
                         for i, k in enumerate(keys))

    # -- nodes -----------------------------------------------------------------------------
    def parse_node(self, data: Any, where: str | None, base: Path) -> NodeSpec:
        if not isinstance(data, PosDict):
            raise TreeError(f"expected a tree node (a mapping with one of {', '.join(NODE_KINDS)}), "
                            f"got {type(data).__name__} {data!r}", where=where)
        kinds = [k for k in data if k in NODE_KINDS]
        if not kinds:
            others = [str(k) for k in data if k not in ("name",)]
            # The misspelt kind is the key that reads most like one ("sequense"), wherever it
            # stands; its siblings (memory, policy) are options of the kind, not kinds.
            misspelt = [k for k in others if did_you_mean(k, NODE_KINDS)]
            if misspelt:
                others = misspelt + [k for k in others if k not in misspelt]
            hint = ""
            if others and others[0] in self.registry:
                hint = f"; a leaf is written 'behaviour: {others[0]}'"
            elif others:
                hint = did_you_mean(others[0], NODE_KINDS)
            if others:
                raise TreeError(f"key {others[0]!r} is not a node kind{hint}; expected one of {', '.join(NODE_KINDS)}",
                                where=data.where(others[0]))
            raise TreeError(f"node has no kind; expected one of {', '.join(NODE_KINDS)}", where=data.where())
        if len(kinds) > 1:
            raise TreeError(f"node has more than one kind ({', '.join(map(repr, kinds))}); "
                            "put each in its own node", where=data.where(kinds[1]))
        kind = kinds[0]
        allowed, required = _ATTRS[kind]
        for key in data:
            if key != kind and key not in allowed:
                raise TreeError(f"unknown key {key!r} in a {kind} node{did_you_mean(str(key), allowed)}; "
                                f"valid keys: {', '.join((kind, *allowed))}", where=data.where(key))
        for key in required:
            if key not in data:
                raise TreeError(f"{kind} node needs '{key}' ({self._explain(kind, key)})", where=data.where(kind))
        name = data.get("name")
        if name is not None and not isinstance(name, str):
            raise TreeError(f"name: expected a string, got {name!r}", where=data.where("name"))
        if kind == "behaviour":
            return self._leaf(data, name)
        if kind in COMPOSITE_KINDS:
            return self._composite(data, kind, name, base)
        if kind in DECORATOR_KINDS:
            return self._decorator(data, kind, name, base)
        if kind == "condition":
            cond = self._condition(data["condition"], data.where("condition"))
            return ConditionSpec(name or cond.describe(), data.where("condition"), cond)
        return self._include(data, name, base)

    @staticmethod
    def _explain(kind: str, key: str) -> str:
        return {
            "memory": "true: resume the running child on the next tick, false: start again from the first child",
            "policy": ("success_on_all or success_on_one" if kind == "parallel"
                       else "on_completion or on_successful_completion"),
            "seconds": "a number of seconds > 0",
            "attempts": "an integer >= 1: failures tolerated before the retry fails",
            "when": "a condition such as {key: /decision/action, field: name, equals: grasp}",
        }[key]

    def _leaf(self, data: PosDict, name: str | None) -> LeafSpec:
        where = data.where("behaviour")
        behaviour_id = data["behaviour"]
        if not isinstance(behaviour_id, str):
            raise TreeError(f"behaviour: expected a registered behaviour id, got {behaviour_id!r}", where=where)
        spec = self.registry.get(behaviour_id, where=where)
        given = data.get("params")
        given = PosDict() if given is None else given
        if not isinstance(given, dict):
            raise TreeError(f"params of {behaviour_id!r}: expected a mapping, got {given!r}", where=data.where("params"))
        names = [p.name for p in spec.params]
        params: dict[str, Any] = {}
        for key, value in given.items():
            param = spec.param(str(key))
            pwhere = _where(given, key) or data.where("params")
            if param is None:
                valid = f"; valid parameters: {', '.join(names)}" if names else f"; {behaviour_id!r} takes no parameters"
                raise TreeError(f"unknown parameter {key!r} of behaviour {behaviour_id!r}"
                                f"{did_you_mean(str(key), names)}{valid}", where=pwhere)
            try:
                params[param.name] = param.check(value)
            except ValueError as exc:
                raise TreeError(f"parameter {param.name!r} of behaviour {behaviour_id!r}: {exc}", where=pwhere) from None
        for param in spec.params:
            if param.name not in params:
                if param.required:
                    raise TreeError(f"behaviour {behaviour_id!r} needs parameter {param.describe()}", where=where)
                params[param.name] = param.default
        keys = dict(spec.reads) | dict(spec.writes) | {"reason": REASON_KEY}
        ports = data.get("ports")
        ports = {} if ports is None else ports
        if not isinstance(ports, dict):
            raise TreeError(f"ports of {behaviour_id!r}: expected a mapping of port: key", where=data.where("ports"))
        for port, key in ports.items():
            pwhere = _where(ports, port) or data.where("ports")
            if port not in keys:
                raise TreeError(f"behaviour {behaviour_id!r} has no port {port!r}{did_you_mean(str(port), keys)}; "
                                f"ports: {', '.join(keys)}", where=pwhere)
            keys[port] = _check_key(key, f"port {port!r} of {behaviour_id!r}", pwhere)
        return LeafSpec(name or behaviour_id, where, spec, params, keys)

    def _children(self, data: PosDict, kind: str, base: Path) -> list[NodeSpec]:
        items = data[kind]
        where = data.where(kind)
        if not isinstance(items, PosList) or not items:
            raise TreeError(f"{kind}: expected a non-empty list of child nodes", where=where)
        return [self.parse_node(item, items.where(i), base) for i, item in enumerate(items)]

    def _composite(self, data: PosDict, kind: str, name: str | None, base: Path) -> CompositeSpec:
        node = CompositeSpec(kind, name or kind.capitalize(), data.where(kind), [])
        if kind == "parallel":
            policy = data["policy"]
            if policy not in _PARALLEL_POLICIES:
                raise TreeError(f"policy: expected one of {', '.join(_PARALLEL_POLICIES)}, got {policy!r}"
                                f"{did_you_mean(str(policy), _PARALLEL_POLICIES)}", where=data.where("policy"))
            node.policy = policy
            if policy == "success_on_all":
                if "synchronise" not in data:
                    raise TreeError("parallel with success_on_all needs 'synchronise' (true: a child that "
                                    "succeeded is not ticked again until all have)", where=data.where(kind))
                node.synchronise = self._bool(data, "synchronise")
            elif "synchronise" in data:
                raise TreeError("synchronise has no meaning with success_on_one; remove it",
                                where=data.where("synchronise"))
        else:
            node.memory = self._bool(data, "memory")
        node.children = self._children(data, kind, base)
        return node

    @staticmethod
    def _bool(data: PosDict, key: str) -> bool:
        value = data[key]
        if not isinstance(value, bool):
            raise TreeError(f"{key}: expected true or false, got {value!r}", where=data.where(key))
        return value

    def _decorator(self, data: PosDict, kind: str, name: str | None, base: Path) -> DecoratorSpec:
        child = self.parse_node(data[kind], data.where(kind), base)
        node = DecoratorSpec(kind, name or kind.replace("_", " ").capitalize(), data.where(kind), child)
        if kind == "timeout":
            seconds = data["seconds"]
            if isinstance(seconds, bool) or not isinstance(seconds, int | float) or seconds <= 0:
                raise TreeError(f"seconds: expected a number of seconds > 0, got {seconds!r}", where=data.where("seconds"))
            node.seconds = float(seconds)
            reason = data.get("reason", f"{child.name} took longer than {seconds:g} s")
            if not isinstance(reason, str):
                raise TreeError(f"reason: expected a string, got {reason!r}", where=data.where("reason"))
            node.reason, node.reason_key = reason, REASON_KEY
        elif kind == "retry":
            attempts = data["attempts"]
            if isinstance(attempts, bool) or not isinstance(attempts, int) or attempts < 1:
                raise TreeError(f"attempts: expected an integer >= 1, got {attempts!r}", where=data.where("attempts"))
            node.attempts = attempts
        elif kind == "one_shot":
            policy = data["policy"]
            if policy not in _ONE_SHOT_POLICIES:
                raise TreeError(f"policy: expected one of {', '.join(_ONE_SHOT_POLICIES)}, got {policy!r}"
                                f"{did_you_mean(str(policy), _ONE_SHOT_POLICIES)}", where=data.where("policy"))
            node.one_shot_policy = policy
        elif kind == "guard":
            node.condition = self._condition(data["when"], data.where("when"))
        return node

    def _condition(self, data: Any, where: str | None) -> Condition:
        example = "{key: /decision/action, field: name, equals: grasp}"
        if not isinstance(data, PosDict):
            raise TreeError(f"expected a condition such as {example}, got {data!r}", where=where)
        allowed = ("key", "field", *CONDITION_OPS)
        for key in data:
            if key not in allowed:
                raise TreeError(f"unknown key {key!r} in a condition{did_you_mean(str(key), allowed)}; "
                                f"valid keys: {', '.join(allowed)}", where=data.where(key))
        if "key" not in data:
            raise TreeError(f"a condition needs 'key' (e.g. {example})", where=data.where())
        key = _check_key(data["key"], "condition key", data.where("key"))
        fld = data.get("field")
        if fld is not None and not (isinstance(fld, str) and fld.isidentifier()):
            raise TreeError(f"field: expected an attribute name such as 'name', got {fld!r}", where=data.where("field"))
        ops = [k for k in data if k in CONDITION_OPS]
        if len(ops) != 1:
            raise TreeError(f"a condition needs exactly one of {', '.join(CONDITION_OPS)}, got "
                            f"{', '.join(ops) or 'none'}", where=data.where(ops[1]) if len(ops) > 1 else data.where())
        op = ops[0]
        operand = data[op]
        owhere = data.where(op)
        if op == "is_set" and not isinstance(operand, bool):
            raise TreeError(f"is_set: expected true or false, got {operand!r}", where=owhere)
        if op == "in":
            if not isinstance(operand, list) or not all(isinstance(v, _SCALARS) for v in operand):
                raise TreeError(f"in: expected {CONDITION_OPS['in']}, got {operand!r}", where=owhere)
            operand = tuple(operand)
        if op in ("equals", "not_equals") and not isinstance(operand, _SCALARS):
            raise TreeError(f"{op}: expected {CONDITION_OPS[op]}, got {operand!r}", where=owhere)
        return Condition(key=key, op=op, operand=operand, field=fld)

    def _include(self, data: PosDict, name: str | None, base: Path) -> NodeSpec:
        where = data.where("include")
        target = data["include"]
        if not isinstance(target, str) or not target.endswith((".yaml", ".yml")):
            raise TreeError(f"include: expected a .yaml file relative to this one, got {target!r}", where=where)
        remap = data.get("remap")
        remap = {} if remap is None else remap
        if not isinstance(remap, dict):
            raise TreeError("remap: expected a mapping of key: key, e.g. {/decision/target: /grasp/target}",
                            where=data.where("remap"))
        checked: dict[str, str] = {}
        for src, dst in remap.items():
            rwhere = _where(remap, src) or data.where("remap")
            checked[_check_key(src, "remap", rwhere)] = _check_key(dst, f"remap of {src}", rwhere)
        root, _provided = self.parse_file(base / target, where)  # an included file's 'provided' is not used
        if checked:
            used = {k for node in walk(root) for k in (*node.reads(), *node.writes())}
            for src in checked:
                if src not in used:
                    raise TreeError(f"remap of {src}: no behaviour in {target} uses this key"
                                    f"{did_you_mean(src, used)}", where=_where(remap, src) or where)
            for node in walk(root):
                node.remap_keys(lambda k: checked.get(k, k))
        if name:
            root.name = name
        return root


def _check_blackboard(root: NodeSpec, provided: frozenset[str]) -> None:
    written = set(provided)
    for node in walk(root):
        written.update(node.writes())
    for node in walk(root):
        for key in node.reads():
            if key not in written:
                raise TreeError(f"blackboard key {key!r} is read by {node.name!r} but nothing in the tree writes it"
                                f"{did_you_mean(key, written)}; write it in the tree or list it under "
                                "'blackboard: {provided: [...]}' in the root file", where=node.where)


def _located(exc: TreeError) -> TreeError:
    """The same error with its place right after what is wrong, before the advice.

    ``unknown behaviour 'grap' at trees/grasp.yaml:12:7; did you mean 'grasp'?`` reads better
    than the position tacked on after the suggestion.
    """
    message, where = str(exc), exc.where
    if not where or not message.endswith(f" at {where}"):
        return exc
    head, sep, advice = message[: -len(f" at {where}")].partition("; ")
    if not sep:
        return exc
    out = TreeError(f"{head} at {where}; {advice}", reason=exc.reason)
    out.where = where
    return out


def parse_tree(path: str | Path, registry: Registry | None = None) -> TreeSpec:
    """Parse and check a tree file and its includes; constructs nothing and needs no services.

    Every problem is a :class:`TreeError` whose ``where`` is ``file:line:col``.
    """
    try:
        return _parse_tree(Path(path), registry)
    except TreeError as exc:
        raise _located(exc) from None


def _parse_tree(path: Path, registry: Registry | None) -> TreeSpec:
    registry = registry if registry is not None else default_registry()
    if not path.is_file():
        raise TreeError(f"tree file not found: {path}")
    data = _read_yaml(str(path))
    parser = _Parser(registry)
    parser.files.append(str(path))
    parser.stack.append(path.resolve())
    root, provided = parser.parse_document_body(data, str(path), path)
    _check_blackboard(root, provided)
    return TreeSpec(str(path), root, provided, tuple(dict.fromkeys(parser.files)))


def parse_tree_text(text: str, registry: Registry, file: str = "<string>", base: str | Path = ".") -> TreeSpec:
    """Parse a tree from YAML text (tests, the daemon's upload); includes resolve against ``base``."""
    try:
        return _parse_tree_text(text, registry, file, base)
    except TreeError as exc:
        raise _located(exc) from None


def _parse_tree_text(text: str, registry: Registry, file: str, base: str | Path) -> TreeSpec:
    data = _read_yaml(file, text)
    parser = _Parser(registry)
    root, provided = parser.parse_document_body(data, file, Path(base) / file)
    _check_blackboard(root, provided)
    return TreeSpec(file, root, provided, tuple(dict.fromkeys([file, *parser.files])))


# -- building -------------------------------------------------------------------------------
def build_node(node: NodeSpec, services: Any = None) -> py_trees.behaviour.Behaviour:
    """Construct the py_trees behaviour of one checked node and its children."""
    if isinstance(node, LeafSpec):
        cls = node.behaviour.cls
        extra = {} if getattr(cls, "spec", None) is not None else {"spec": node.behaviour}
        try:
            return cls(node.name, services=services, keys=dict(node.keys), **extra, **node.params)
        except ManiGptError as exc:
            raise TreeError(f"cannot build behaviour {node.behaviour.id!r}: {exc}", where=node.where) from None
    if isinstance(node, ConditionSpec):
        return ConditionLeaf(node.name, node.condition)
    if isinstance(node, CompositeSpec):
        children = [build_node(c, services) for c in node.children]
        if node.kind == "sequence":
            return py_trees.composites.Sequence(node.name, memory=bool(node.memory), children=children)
        if node.kind == "selector":
            return py_trees.composites.Selector(node.name, memory=bool(node.memory), children=children)
        policy = (ParallelPolicy.SuccessOnAll(synchronise=bool(node.synchronise)) if node.policy == "success_on_all"
                  else ParallelPolicy.SuccessOnOne())
        return py_trees.composites.Parallel(node.name, policy=policy, children=children)
    child = build_node(node.child, services)
    if node.kind == "timeout":
        return TimeoutWithReason(node.name, child, duration=float(node.seconds or 0), reason=node.reason,
                                 reason_key=node.reason_key)
    if node.kind == "retry":
        return py_trees.decorators.Retry(node.name, child, num_failures=int(node.attempts or 1))
    if node.kind == "inverter":
        return py_trees.decorators.Inverter(node.name, child)
    if node.kind == "one_shot":
        return py_trees.decorators.OneShot(node.name, child, policy=_ONE_SHOT_POLICIES[str(node.one_shot_policy)])
    assert node.condition is not None  # guard: set by the parser
    return Guard(node.name, child, node.condition)


def build_tree(spec: TreeSpec, services: Any = None) -> py_trees.behaviour.Behaviour:
    """Construct the checked tree's root behaviour; ``services`` is handed to every skill."""
    return build_node(spec.root, services)


def load_tree(path: str | Path, registry: Registry | None = None, services: Any = None) -> py_trees.behaviour.Behaviour:
    """Parse, check and build ``path``: the root behaviour, ready for ``BehaviourTree(root).setup()``."""
    return build_tree(parse_tree(path, registry), services)
