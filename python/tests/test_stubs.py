"""The type stubs (python/varm/_varm.pyi) against the compiled module varm._varm, both ways:
every name the stub declares exists in the module, as the same kind of thing (class, function,
static method, method, read-only property, attribute, enum member), and every public name of the
module (functions, classes and, within classes, methods, properties, attributes, enum members and
the special methods a class defines beyond pybind11's own) is in the stub.

Stub conventions the comparison reads (ast, nothing is imported from the stub):
- top level: `def` a function, `class` a class, `name: T` a module attribute; `Name = ...` is a
  type alias of the stub alone (ArrayLike, Vector) and is not looked for in the module;
- in a class: `def` a method, with `@staticmethod` a static method, with `@property` a read-only
  property; `name: T` a readable and writable attribute; in a class derived from Enum, `Name = ...`
  an enum member (and `name`, `value` come from Enum); a nested `class` a nested class.
"""
import ast
import pathlib

import pytest

from varm import _varm

STUB = pathlib.Path(__file__).resolve().parents[1] / "varm" / "_varm.pyi"

# What pybind11 puts on every class or enum it makes, whether bound or not: not part of the API
# the stub describes (__init__ is checked only where the stub declares it).
PYBIND11_OWN = {"__doc__", "__module__", "__dict__", "__weakref__", "__init__", "__repr__", "__str__",
                "__entries", "__members__", "__eq__", "__ne__", "__hash__", "__int__", "__index__",
                "__getstate__", "__setstate__", "__pybind11_module_local_v4__"}


def decorators(node):
    return {d.id if isinstance(d, ast.Name) else d.attr if isinstance(d, ast.Attribute) else ""
            for d in node.decorator_list}


def base_names(node):
    return {b.id if isinstance(b, ast.Name) else b.attr if isinstance(b, ast.Attribute) else "" for b in node.bases}


def stub_members(body, in_enum):
    """{name: kind} of a class body or the module's body."""
    members = {}
    for node in body:
        if isinstance(node, ast.ClassDef):
            members[node.name] = ("class", node)
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            d = decorators(node)
            kind = "property" if "property" in d else "staticmethod" if "staticmethod" in d else "function"
            if "setter" in d:  # @x.setter: x is a writable property
                kind = "attribute"
            if members.get(node.name, ("",))[0] != "attribute":
                members[node.name] = (kind, node)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            members[node.target.id] = ("attribute", node)
        elif isinstance(node, ast.Assign):
            for t in node.targets:
                if isinstance(t, ast.Name):
                    members[t.id] = ("enum member" if in_enum else "alias", node)
    return members


def kind_of(owner, name):
    """The kind of owner.name in the module, in the stub's words (None when it is not there)."""
    raw = owner.__dict__.get(name) if isinstance(owner, type) else None
    if raw is None and not hasattr(owner, name):
        return None
    value = getattr(owner, name)
    if isinstance(owner, type) and isinstance(value, owner) and getattr(owner, "__members__", {}).get(name) is value:
        return "enum member"
    if isinstance(raw, staticmethod):
        return "staticmethod"
    if isinstance(raw, property):
        return "property" if raw.fset is None else "attribute"
    if isinstance(value, type):
        return "class"
    if callable(value):
        return "function"
    return "attribute"


def compare(owner, body, where, in_enum):
    """The mismatches between the stub body and the module object owner, as readable lines."""
    problems = []
    declared = stub_members(body, in_enum)
    if in_enum:
        declared.setdefault("name", ("property", None))
        declared.setdefault("value", ("property", None))
    for name, (kind, node) in declared.items():
        if kind == "alias":
            continue
        found = kind_of(owner, name)
        if found is None:
            problems.append(f"{where}{name}: in the stub ({kind}), not in the module")
            continue
        if kind == "class":
            if found != "class":
                problems.append(f"{where}{name}: in the stub: class, in the module: {found}")
                continue
            problems += compare(getattr(owner, name), node.body, f"{where}{name}.",
                                "Enum" in base_names(node))
        elif found != kind and not (kind == "function" and name.startswith("__")):
            problems.append(f"{where}{name}: in the stub: {kind}, in the module: {found}")
    names = vars(owner) if isinstance(owner, type) else {n: None for n in dir(owner)}
    for name in names:
        if isinstance(owner, type):
            if name in PYBIND11_OWN or (name.startswith("_") and not name.startswith("__")):
                continue  # private members (Solver._time_solve_loop) are the module's own
        elif name.startswith("__") and name != "__version__":
            continue  # the module's own __name__, __doc__, ...
        if name not in declared:
            problems.append(f"{where}{name}: in the module ({kind_of(owner, name)}), not in the stub")
    return problems


def test_stub_and_module_name_the_same_things():
    tree = ast.parse(STUB.read_text(), filename=str(STUB))
    problems = compare(_varm, tree.body, "varm._varm.", in_enum=False)
    assert not problems, "the stub and the module differ:\n" + "\n".join(problems)


def without(lines, node):
    """The stub's lines without node's (its decorators included)."""
    first = min([node.lineno] + [d.lineno for d in getattr(node, "decorator_list", [])])
    return "\n".join(lines[:first - 1] + lines[node.end_lineno:])


def test_the_comparison_sees_each_kind_of_name_left_out_and_a_name_the_module_lacks():
    """The check itself, on the stub's own first instance of each kind: without a module function,
    a class, a method, a static method, a property, an attribute or an enum member the stub fails
    (the module has the name, the stub not); with an attribute the module lacks it fails too."""
    text = STUB.read_text()
    lines = text.split("\n")
    tree = ast.parse(text)
    assert not compare(_varm, tree.body, "", in_enum=False)
    firsts = {}  # kind: (qualified name, node), the first in the stub
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and not node.name.startswith("_"):
            firsts.setdefault("module function", (node.name, node))
        if isinstance(node, ast.ClassDef):
            firsts.setdefault("class", (node.name, node))
            in_enum = "Enum" in base_names(node)
            for name, (kind, member) in stub_members(node.body, in_enum).items():
                if member is not None and not name.startswith("_") and kind != "class":
                    firsts.setdefault("method" if kind == "function" else kind, (node.name + "." + name, member))
    assert set(firsts) == {"module function", "class", "method", "staticmethod", "property", "attribute",
                           "enum member"}, sorted(firsts)
    for kind, (name, node) in firsts.items():
        problems = compare(_varm, ast.parse(without(lines, node)).body, "", in_enum=False)
        assert f"{name}: in the module" in "\n".join(problems), (kind, name, problems)
    # A read-only property written as an attribute (which Python code could assign).
    name, prop = firsts["property"]
    indent = " " * prop.col_offset
    as_attribute = without(lines, prop).split("\n")
    first = min([prop.lineno] + [d.lineno for d in prop.decorator_list])
    as_attribute.insert(first - 1, f"{indent}{prop.name}: int")
    problems = compare(_varm, ast.parse("\n".join(as_attribute)).body, "", in_enum=False)
    assert problems == [f"{name}: in the stub: attribute, in the module: property"], problems
    cls = firsts["class"][1]
    added = lines[:cls.end_lineno] + ["    not_in_the_module: int"] + lines[cls.end_lineno:]
    problems = compare(_varm, ast.parse("\n".join(added)).body, "", in_enum=False)
    assert problems == [f"{cls.name}.not_in_the_module: in the stub (attribute), not in the module"]


if __name__ == "__main__":
    pytest.main([__file__, "-q"])
