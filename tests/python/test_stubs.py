"""The type stubs (lightpack/_lightpack.pyi) name exactly what the compiled module has: every
public function and class, and every class's public attributes and methods."""
import ast
import pathlib

import lightpack
from lightpack import _lightpack


def stub_names():
    tree = ast.parse(pathlib.Path(_lightpack.__file__).with_name("_lightpack.pyi").read_text())
    top, members = set(), {}
    for node in tree.body:
        if isinstance(node, ast.ClassDef):
            top.add(node.name)
            members[node.name] = {n.target.id if isinstance(n, ast.AnnAssign) else n.name for n in node.body
                                  if isinstance(n, (ast.FunctionDef, ast.AnnAssign))}
        elif isinstance(node, ast.FunctionDef):
            top.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            top.add(node.target.id)
    return top, members


def public(names):
    return {n for n in names if not n.startswith("_") or n == "__version__"}


def test_the_stubs_name_the_modules_functions_and_classes():
    top, _ = stub_names()
    assert public(dir(_lightpack)) - {"Vec3", "StrPath", "Falloff"} == public(top) - {"Vec3", "StrPath", "Falloff"}
    assert set(lightpack.__all__) == public(dir(_lightpack))


def test_the_stubs_name_each_classs_members():
    _, members = stub_names()
    container_methods = {"__len__", "__getitem__", "__setitem__", "__delitem__", "__iter__", "__contains__", "__init__"}
    for name, stubbed in members.items():
        cls = getattr(_lightpack, name)
        if issubclass(cls, Exception):
            continue
        have = public(n for n in vars(cls))
        assert have == public(stubbed), f"{name}: module {sorted(have - public(stubbed))}, stubs {sorted(public(stubbed) - have)}"
        for method in container_methods & stubbed:
            assert hasattr(cls, method), f"{name}.{method}"
