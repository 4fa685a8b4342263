"""The add-on's module structure (read from its sources, no Blender needed): no import cycle,
each module that defines Blender classes registers them itself, and the one error helper."""
import ast
import os
import sys

import pytest

ADDON = os.path.join(os.path.dirname(__file__), "..", "..", "blender_addon", "hitmm_addon")
sys.path.insert(0, ADDON)

import reporting  # noqa: E402


def _sources():
    return {f[:-3]: ast.parse(open(os.path.join(ADDON, f), encoding="utf-8").read())
            for f in sorted(os.listdir(ADDON)) if f.endswith(".py")}


def _local_imports(tree):
    """Names of the add-on's own modules a module imports (from . import x; from .x import y),
    at its top or inside functions."""
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            out |= {node.module.split(".")[0]} if node.module else {a.name for a in node.names}
    return out


def test_no_module_of_the_addon_imports_a_module_that_imports_it():
    graph = {name: _local_imports(tree) for name, tree in _sources().items()}
    for start in graph:
        seen, todo = set(), list(graph[start])
        while todo:
            name = todo.pop()
            if name not in seen:
                seen.add(name)
                todo += graph.get(name, ())
        assert start not in seen, f"{start} imports itself through {sorted(seen & set(graph))}"


def _defines_blender_classes(tree):
    return any(isinstance(node, ast.ClassDef) and any(
        isinstance(b, ast.Attribute) and isinstance(b.value, ast.Attribute) and b.value.attr == "types"
        for b in node.bases) for node in tree.body)


def test_each_module_with_blender_classes_registers_them_and_init_calls_it():
    sources = _sources()
    init = sources.pop("__init__")
    registering = sorted(n for n, t in sources.items() if _defines_blender_classes(t))
    assert {"operators", "preferences", "properties", "ui"} <= set(registering)
    for name in registering:
        functions = {f.name for f in sources[name].body if isinstance(f, ast.FunctionDef)}
        assert {"register", "unregister"} <= functions, f"{name} does not register its own classes"
    modules = next(n.value for n in init.body if isinstance(n, ast.Assign) and n.targets[0].id == "MODULES")
    assert sorted(e.id for e in modules.elts) == registering
    called = [c for c in ast.walk(init) if isinstance(c, ast.Call) and getattr(c.func, "attr", "") == "register_class"]
    assert not called, "__init__ registers classes of other modules"


class _Operator:
    def __init__(self):
        self.reports = []

    def report(self, kind, text):
        self.reports.append((kind, text))


class _Status:
    last_status = ""


def test_one_error_helper_reports_expected_errors_and_lets_others_through():
    op, status = _Operator(), _Status()
    assert reporting.run_reported(op, lambda: {'FINISHED'}, status) == {'FINISHED'}
    assert op.reports == [] and status.last_status == ""

    def bad():
        raise ValueError("Type a prompt first")
    assert reporting.run_reported(op, bad, status) == {'CANCELLED'}
    assert op.reports == [({'ERROR'}, "HiTMM: Type a prompt first")]
    assert status.last_status == "Failed: Type a prompt first"

    def gone():
        raise RuntimeError("model gone")
    assert reporting.run_reported(op, gone) == {'CANCELLED'}
    assert op.reports[-1] == ({'ERROR'}, "HiTMM: model gone")
    with pytest.raises(KeyError):
        reporting.run_reported(op, lambda: {}["missing"])


def test_no_operator_has_its_own_copy_of_the_report_block():
    tree = _sources()["operators"]
    handlers = [h for h in ast.walk(tree) if isinstance(h, ast.ExceptHandler)]
    assert not handlers, f"operators.py catches errors itself on lines {[h.lineno for h in handlers]}"
