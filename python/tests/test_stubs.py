"""The type stubs (__init__.pyi, shipped with py.typed) describe the module as it is: every
function with its parameters in order, every Model method, the exceptions."""

import ast
import inspect
import os

import modern_robotics_rs as mr

PKG = os.path.dirname(mr.__file__)


def stub():
    with open(os.path.join(PKG, "__init__.pyi"), encoding="utf-8") as f:
        return ast.parse(f.read())


def test_stubs_and_py_typed_are_installed():
    assert os.path.isfile(os.path.join(PKG, "py.typed"))
    assert os.path.isfile(os.path.join(PKG, "__init__.pyi"))


def test_stub_functions_match_the_module():
    tree = stub()
    funcs = {n.name: n for n in tree.body
             if isinstance(n, ast.FunctionDef) and n.name not in mr.BEYOND_REFERENCE}
    assert set(funcs) == set(mr.FUNCTIONS)
    for name, node in funcs.items():
        assert [a.arg for a in node.args.args] == list(inspect.signature(getattr(mr, name)).parameters), name
        assert ast.get_docstring(node), name


def test_stub_classes_match_the_module():
    tree = stub()
    classes = {n.name: n for n in tree.body if isinstance(n, ast.ClassDef)}
    for exc in ("ModernRoboticsError", "DimensionMismatch", "InvalidArgument", "Singular"):
        assert exc in classes and issubclass(getattr(mr, exc), ValueError)
    methods = {n.name: n for n in classes["Model"].body if isinstance(n, ast.FunctionDef)}
    public = {m for m in dir(mr.Model) if not m.startswith("_")}
    assert public == set(methods) - {"__init__"}
    for name, node in methods.items():
        if name in ("__init__", "dof"):
            continue
        params = list(inspect.signature(getattr(mr.Model, name)).parameters)
        assert [a.arg for a in node.args.args] == params, name
