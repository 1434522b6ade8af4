"""Every error and warning of vmpin is exported, and every warning vmpin gives is a VmpinWarning.

The second test reads the source (ast): a ``warnings.warn`` call without a category would be a
plain UserWarning that ``filterwarnings(category=vmpin.VmpinWarning)`` cannot reach.
"""

from __future__ import annotations

import ast
import inspect
from pathlib import Path

import vmpin
import vmpin.errors as errors

SOURCE = Path(vmpin.__file__).parent


def _classes(base: type) -> list[type]:
    return [c for _, c in inspect.getmembers(errors, inspect.isclass)
            if issubclass(c, base) and c.__module__ == errors.__name__]


def test_every_error_and_warning_is_exported():
    for cls in _classes(vmpin.VmpinError) + _classes(Warning):
        assert getattr(vmpin, cls.__name__, None) is cls, cls.__name__
        assert cls.__name__ in vmpin.__all__


def test_warnings_have_one_root():
    for cls in _classes(Warning):
        assert issubclass(cls, vmpin.VmpinWarning), cls.__name__


def test_every_warn_call_names_a_vmpin_warning():
    names = {cls.__name__ for cls in _classes(vmpin.VmpinWarning)}
    unnamed = []
    for path in SOURCE.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if (isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.func.attr == "warn"
                    and isinstance(node.func.value, ast.Name) and node.func.value.id == "warnings"):
                category = node.args[1] if len(node.args) > 1 else next(
                    (k.value for k in node.keywords if k.arg == "category"), None)
                if not (isinstance(category, ast.Name) and (category.id in names or category.id == "category")):
                    unnamed.append(f"{path.relative_to(SOURCE)}:{node.lineno}")
    assert not unnamed, unnamed


def test_no_bare_vmpin_error_is_raised():
    """Each failure raises the subclass that says what failed (VmpinError is the root to catch)."""
    bare = []
    for path in SOURCE.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Raise) and isinstance(node.exc, ast.Call) and \
                    isinstance(node.exc.func, ast.Name) and node.exc.func.id == "VmpinError":
                bare.append(f"{path.relative_to(SOURCE)}:{node.lineno}")
    assert not bare, bare
