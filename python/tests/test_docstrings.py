"""Every public class, method and function has a docstring with an example, and every
example runs (doctest), as the Rust crate's rustdoc examples do."""

import doctest
import inspect

import numpy as np
import pytest

import frames3d
from frames3d import gl


def public_items():
    for module in (frames3d, gl):
        yield module.__name__, module
        for name in module.__all__:
            obj = getattr(module, name)
            if inspect.ismodule(obj) or isinstance(obj, int):
                continue
            yield f"{module.__name__}.{name}", obj
            if isinstance(obj, type) and not issubclass(obj, BaseException):
                for attr in vars(obj):
                    member = inspect.getattr_static(obj, attr)
                    if isinstance(member, staticmethod):
                        member = member.__func__
                    # Operators are slots, whose docstrings Python does not keep.
                    if attr.startswith("_"):
                        continue
                    yield f"{module.__name__}.{name}.{attr}", member


ITEMS = dict(public_items())


@pytest.mark.parametrize("name", sorted(ITEMS))
def test_has_an_example_that_runs(name):
    obj = ITEMS[name]
    doc = inspect.getdoc(obj) if not isinstance(obj, property) else obj.__doc__
    if isinstance(obj, type) and issubclass(obj, BaseException):
        assert doc, f"{name} has no docstring"
        return
    assert doc and ">>>" in doc, f"{name} has no docstring with an example"
    parser = doctest.DocTestParser()
    # A method's example may use its class's neighbours, as a reader of the class would.
    names = {n: getattr(frames3d, n) for n in frames3d.__all__}
    test = parser.get_doctest(doc, {"np": np, "frames3d": frames3d, **names}, name, None, 0)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    out = []
    runner.run(test, out=out.append)
    assert runner.failures == 0, "".join(out)


def stub_classes(path):
    import ast

    tree = ast.parse(path.read_text())
    return {
        node.name: {n.name for n in node.body if isinstance(n, ast.FunctionDef) and not n.name.startswith("_")}
        for node in tree.body
        if isinstance(node, ast.ClassDef) and not node.name.startswith("_")
    }


def test_the_type_stubs_name_every_public_method():
    import pathlib

    package = pathlib.Path(frames3d.__file__).parent
    stubs = stub_classes(package / "_frames3d.pyi") | stub_classes(package / "gl.pyi")
    for cls in (frames3d.Rotation, frames3d.Transform, frames3d.Slerp, frames3d.Frame, frames3d.FrameGraph, gl.Context):
        methods = {a for a in vars(cls) if not a.startswith("_")}
        assert stubs[cls.__name__] == methods, cls.__name__
    assert (package / "py.typed").exists()
