# The type stubs say what the compiled module has: every function and class of _facedrive
# is in _facedrive.pyi with the same keyword names as pybind11's signatures, so editors
# complete and check the calls the module takes.
import ast
import os
import re

import facedrive
from facedrive import _facedrive


def stub_tree():
    path = os.path.join(os.path.dirname(facedrive.__file__), "_facedrive.pyi")
    return ast.parse(open(path).read())


def parameters_of_signature(doc):
    """The parameter names of the first line of a pybind11 docstring: name(a: int, b: str = 1) -> ..."""
    inside = re.match(r"\w+\((.*)\) ->", doc.splitlines()[0]).group(1)
    return [p.split(":")[0].strip() for p in re.split(r",\s*(?![^\[\]]*\])", inside) if p]


def test_every_function_has_a_stub_with_its_keywords():
    stubs = {node.name: node for node in stub_tree().body if isinstance(node, ast.FunctionDef)}
    functions = [name for name in dir(_facedrive) if not name.startswith("_") and callable(getattr(_facedrive, name))
                 and not isinstance(getattr(_facedrive, name), type)]
    assert functions, "the module has functions"
    for name in functions:
        assert name in stubs, f"{name} has no stub"
        assert [a.arg for a in stubs[name].args.args] == parameters_of_signature(getattr(_facedrive, name).__doc__), name


def test_every_class_has_a_stub():
    stubs = {node.name for node in stub_tree().body if isinstance(node, ast.ClassDef)}
    classes = {name for name in dir(_facedrive) if isinstance(getattr(_facedrive, name), type)}
    assert classes - stubs == set()


def test_the_package_documents_what_it_exports():
    for name in facedrive.__all__:
        item = getattr(facedrive, name)
        if callable(item):
            assert item.__doc__, f"facedrive.{name} has no docstring"
