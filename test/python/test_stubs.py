"""The type stubs (__init__.pyi) say what the module has: every public name, every method and
property, every parameter name in order, so they cannot drift from the code."""
import ast
import inspect
import os
import re

import swarmform

STUB = os.path.join(os.path.dirname(swarmform.__file__), "__init__.pyi")


def _stub():
    with open(STUB, encoding="utf-8") as f:
        return ast.parse(f.read())


def _params(fn_node):
    a = fn_node.args
    names = [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs]
    if a.kwarg:
        names.append("**" + a.kwarg.arg)
    return [n for n in names if n not in ("self", "cls")]


def _real_params(obj):
    try:
        sig = inspect.signature(obj)
        return [("**" + p.name if p.kind == p.VAR_KEYWORD else p.name) for p in sig.parameters.values()
                if p.name not in ("self", "cls")]
    except (TypeError, ValueError):
        # A pybind11 function: its docstring starts with "name(arg: type, ...) -> type".
        first = (obj.__doc__ or "").strip().splitlines()[0]
        inner = first[first.index("(") + 1:first.rindex(")")]
        inner = inner[:inner.rindex(")")] if inner.count("(") < inner.count(")") else inner
        names = re.findall(r"(?:^|, )(\w+):", inner)
        return [n for n in names if n != "self"]


def test_every_public_name_is_in_the_stub():
    tree = _stub()
    stubbed = set()
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            stubbed.add(node.name)
        elif isinstance(node, ast.ImportFrom):
            stubbed.update(a.asname or a.name for a in node.names)
    assert set(swarmform.__all__) <= stubbed, set(swarmform.__all__) - stubbed
    for name in stubbed - {"os", "np", "pd"}:
        if name in ("Any", "Callable", "Dict", "List", "Optional", "Sequence", "Tuple", "Union"):
            continue
        assert hasattr(swarmform, name), f"the stub names swarmform.{name}, which does not exist"


def test_functions_and_methods_match():
    for node in _stub().body:
        if isinstance(node, ast.FunctionDef):
            assert _params(node) == _real_params(getattr(swarmform, node.name)), node.name
        if isinstance(node, ast.ClassDef):
            cls = getattr(swarmform, node.name)
            members = [n for n in node.body if isinstance(n, ast.FunctionDef)]
            for m in members:
                assert hasattr(cls, m.name), f"{node.name}.{m.name} is in the stub, not in the class"
                if m.name == "__init__" or not any(isinstance(d, ast.Name) and d.id == "property"
                                                   for d in m.decorator_list):
                    assert _params(m) == _real_params(getattr(cls, m.name)), f"{node.name}.{m.name}"
            public = {k for k in dir(cls) if not k.startswith("_")}
            described = {m.name for m in members} | {n.target.id for n in node.body if isinstance(n, ast.AnnAssign)}
            if node.name != "BenchResult":  # its attributes are set per instance
                assert public <= described, f"{node.name}: not in the stub: {public - described}"
