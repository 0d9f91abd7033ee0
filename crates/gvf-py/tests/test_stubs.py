"""The typed stubs `_gvf.pyi` match the compiled module: the same classes and functions, each
class with the same public members, and every stubbed item documented."""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

import gvf
from gvf import _gvf

STUB = Path(gvf.__file__).with_name("_gvf.pyi")


def stub_tree():
    return ast.parse(STUB.read_text())


def stub_classes():
    out = {}
    for node in stub_tree().body:
        if isinstance(node, ast.ClassDef):
            members = {
                n.name
                for n in node.body
                if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef))
                or (isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name))
            }
            members |= {n.target.id for n in node.body if isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name)}
            bases = [b.id for b in node.bases if isinstance(b, ast.Name)]
            out[node.name] = (node, {m for m in members if not m.startswith("_")}, bases)
    # Members inherited from stubbed base classes.
    def all_members(name):
        _, members, bases = out[name]
        return members.union(*(all_members(b) for b in bases if b in out))
    return {name: (node, all_members(name)) for name, (node, _, _) in out.items()}


def public(obj):
    return {n for n in dir(obj) if not n.startswith("_")}


def test_stub_file_ships_with_py_typed():
    assert STUB.exists()
    assert STUB.with_name("py.typed").exists()


def test_same_classes_and_functions():
    compiled = {n for n in public(_gvf) if inspect.isclass(getattr(_gvf, n)) or callable(getattr(_gvf, n))}
    stubbed = set(stub_classes()) | {
        n.name for n in stub_tree().body if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")
    }
    assert compiled - stubbed == set(), "compiled but not stubbed"
    assert stubbed - compiled == set(), "stubbed but not compiled"


def test_same_members_per_class():
    for name, (_, members) in stub_classes().items():
        cls = getattr(_gvf, name)
        compiled = public(cls)
        if issubclass(cls, BaseException):
            compiled -= public(BaseException)
        assert members - compiled == set(), f"{name}: stubbed but not compiled"
        assert compiled - members == set(), f"{name}: compiled but not stubbed"


def test_every_stubbed_class_and_method_is_documented():
    for name, (node, _) in stub_classes().items():
        assert ast.get_docstring(node), name
        for n in node.body:
            if isinstance(n, ast.FunctionDef) and not n.name.startswith("_"):
                assert ast.get_docstring(n), f"{name}.{n.name}"
