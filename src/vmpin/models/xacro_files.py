"""``.xacro`` files expanded to URDF with the ``xacro`` package, without ROS installed.

:func:`expand` runs ``xacro.process_file`` with the user's ``<xacro:arg>`` values and writes
the URDF to a temporary file (Pinocchio's parser reads files). ``$(find pkg)`` is the
directory of package ``pkg``, looked up (:func:`find_package`) in:

1. ``package_dirs`` (``--package-dir``): a directory named ``pkg``, or one holding ``pkg/``;
   then the directories above the file itself (a file inside its own package finds it);
2. ``ROS_PACKAGE_PATH`` (ROS 1): ``pkg/`` with a ``package.xml`` up to three levels below each entry;
3. ``AMENT_PREFIX_PATH`` (ROS 2): ``<prefix>/share/pkg``.

``package://pkg/`` in an ``<xacro:include filename>`` is resolved the same way, and the same
directories' parents let Pinocchio resolve ``package://pkg/`` meshes. xacro's warnings become
notes of the robot. Every failure
is one :class:`~vmpin.errors.InvalidModel` line naming xacro, the file and what was missing.
"""

from __future__ import annotations

import io
import os
import re
from collections.abc import Iterable, Mapping
from contextlib import contextmanager, redirect_stderr
from pathlib import Path

from .scratch import scratch_folder
from ..errors import InvalidModel

#: What marks an unexpanded xacro file: its namespace or an element of it.
XACRO_MARK = re.compile(rb"xmlns:xacro|<xacro:")
#: An unexpanded ``${...}`` expression in an attribute value.
EXPRESSION = re.compile(rb"=\s*[\"'][^\"']*\$\{")


class MissingPackage(Exception):
    """``$(find pkg)`` found no directory for ``pkg``."""


def find_package(name: str, package_dirs: Iterable[str | os.PathLike] = ()) -> Path:
    """The directory of package ``name`` (module docstring), or :class:`MissingPackage`."""
    for entry in package_dirs:
        d = Path(entry).expanduser()
        if d.name == name and d.is_dir():
            return d.resolve()
        if (d / name).is_dir():
            return (d / name).resolve()
    for entry in filter(None, os.environ.get("ROS_PACKAGE_PATH", "").split(os.pathsep)):
        found = _package_below(Path(entry), name, depth=3)
        if found is not None:
            return found
    for prefix in filter(None, os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep)):
        share = Path(prefix) / "share" / name
        if share.is_dir():
            return share.resolve()
    raise MissingPackage(name)


def _package_below(root: Path, name: str, depth: int) -> Path | None:
    if (root / name / "package.xml").is_file() or (root.name == name and (root / "package.xml").is_file()):
        return (root / name if root.name != name else root).resolve()
    if depth == 0 or not root.is_dir():
        return None
    for child in sorted(root.iterdir()):
        if child.is_dir() and not child.name.startswith("."):
            found = _package_below(child, name, depth - 1)
            if found is not None:
                return found
    return None


@contextmanager
def _packages_from(package_dirs: list[str], said: io.StringIO):
    """xacro's ``$(find)`` (ROS 2's ament index in the package) answered by :func:`find_package`,
    ``package://pkg/`` include paths resolved the same way, and xacro's own warnings (printed to
    stderr) kept in ``said``."""
    import xacro
    from xacro import substitution_args

    find, absolute = substitution_args._eval_find, xacro.abs_filename_spec

    def resolved(spec: str) -> str:
        if spec.startswith("package://"):
            name, _, rest = spec[len("package://"):].partition("/")
            return str(find_package(name, package_dirs) / rest)
        return absolute(spec)

    substitution_args._eval_find = lambda pkg: str(find_package(pkg, package_dirs))
    xacro.abs_filename_spec = resolved
    try:
        with redirect_stderr(said):
            yield
    finally:
        substitution_args._eval_find, xacro.abs_filename_spec = find, absolute


def expand(path: Path, package_dirs: Iterable[str] = (), args: Mapping[str, str] | None = None) \
        -> tuple[Path, list[str]]:
    """The URDF that xacro makes of ``path``, in a temporary file, and xacro's warnings."""
    import xacro

    dirs = [str(d) for d in package_dirs] + [str(p) for p in Path(path).resolve().parents]
    said = io.StringIO()
    try:
        with _packages_from(dirs, said):
            doc = xacro.process_file(str(path), mappings=dict(args or {}))
        text = doc.toprettyxml(indent="  ")
    except Exception as exc:            # xacro raises its own, substitution and XML errors, NameError ...
        missing = exc if isinstance(exc, MissingPackage) else getattr(exc, "exc", None)
        if isinstance(missing, MissingPackage):
            name = missing.args[0]
            raise InvalidModel(f"xacro: $(find {name}): no package '{name}' in --package-dir / package_dirs, the "
                               "file's own directories, ROS_PACKAGE_PATH or AMENT_PREFIX_PATH", file=str(path)) from None
        reason = " ".join(str(exc).split()) or type(exc).__name__
        inner = getattr(exc, "exc", None)
        if "ArgException" in (type(exc).__name__, type(inner).__name__):
            name = (inner or exc).args[0] if (inner or exc).args else reason.split()[-1]
            reason = f"$(arg {name}) has no value: give xacro_args={{'{name}': ...}} / --xacro-arg {name}:=VALUE"
        raise InvalidModel(f"xacro could not expand it: {reason}", file=str(path)) from None
    out = scratch_folder("vmpin-xacro-") / (path.name.removesuffix(".xacro").removesuffix(".urdf")
                                                           + ".urdf")
    out.write_text(text, encoding="utf-8")
    warned = [line.strip() for line in said.getvalue().splitlines() if line.strip().startswith("warning")]
    return out, [f"xacro {line}" for line in warned]


def needs_xacro(data: bytes) -> bool:
    """Whether a file's text is xacro (its namespace or elements)."""
    return XACRO_MARK.search(data) is not None


def unexpanded_expression_line(data: bytes) -> int | None:
    """The line of the first ``${...}`` in an attribute value, None without one."""
    match = EXPRESSION.search(data)
    return None if match is None else data.count(b"\n", 0, match.start()) + 1
