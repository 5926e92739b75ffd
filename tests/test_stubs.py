"""The stubs of the compiled module (python/grasp2d/_core.pyi) match the module itself.

A small stubtest: mypy and the API reference read the stubs, so a name, a parameter or a
default that the bindings (crates/grasp2d-py) changed must change there too. PyO3 gives each
function a ``__text_signature__``, so ``inspect.signature`` sees the real parameters.
"""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

import pytest

from grasp2d import _core

STUBS = Path(__file__).resolve().parents[1] / "python" / "grasp2d" / "_core.pyi"
TREE = ast.parse(STUBS.read_text(encoding="utf-8"))
FUNCTIONS = {n.name: n for n in TREE.body if isinstance(n, ast.FunctionDef)}
CLASSES = {n.name: n for n in TREE.body if isinstance(n, ast.ClassDef)}
CONSTANTS = {
    n.target.id
    for n in TREE.body
    if isinstance(n, ast.AnnAssign) and isinstance(n.target, ast.Name)
}


def test_the_stubs_name_exactly_the_modules_public_names():
    assert set(FUNCTIONS) | set(CLASSES) | CONSTANTS == set(vars(_core)["__all__"])


@pytest.mark.parametrize("name", sorted(FUNCTIONS))
def test_each_function_has_the_stubbed_parameters_and_defaults(name: str):
    stub = FUNCTIONS[name].args
    assert not stub.kwonlyargs and stub.vararg is None and stub.kwarg is None
    params = stub.posonlyargs + stub.args
    defaults = [None] * (len(params) - len(stub.defaults)) + list(stub.defaults)
    real = list(inspect.signature(getattr(_core, name)).parameters.values())
    assert [p.arg for p in params] == [p.name for p in real]
    for param, default, actual in zip(params, defaults, real, strict=True):
        if default is None:
            assert actual.default is inspect.Parameter.empty, (name, param.arg)
        else:
            assert ast.literal_eval(default) == actual.default, (name, param.arg)


@pytest.mark.parametrize("name", sorted(CLASSES))
def test_each_class_has_the_stubbed_base(name: str):
    bases = [ast.unparse(b) for b in CLASSES[name].bases]
    real = getattr(_core, name)
    assert [b.__name__ for b in real.__bases__] == (bases or ["object"])


@pytest.mark.parametrize(
    ("name", "member"),
    [
        (c, n.name)
        for c, node in CLASSES.items()
        for n in node.body
        if isinstance(n, ast.FunctionDef) and not n.name.startswith("__")
    ],
)
def test_each_class_has_the_stubbed_methods_and_properties(name: str, member: str):
    assert hasattr(getattr(_core, name), member), (name, member)


def test_the_constants():
    # The comment above COMMANDS lists them.
    text = STUBS.read_text(encoding="utf-8")
    comment = text[: text.index("\nCOMMANDS:")].rsplit("\n", 1)[-1]
    assert comment.startswith("#: The commands of")
    assert all(f'"{c}"' in comment for c in _core.COMMANDS), comment
    assert isinstance(_core.MAX_DOCUMENT_BYTES, int) and isinstance(_core.__version__, str)
