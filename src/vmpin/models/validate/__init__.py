"""Input checks for model files and built models, with one-line messages.

Two entry points, called by the loader (:mod:`vmpin.models.loading`):

* :func:`validate_file` runs on every URDF or MJCF path *before* Pinocchio's
  C++ parser sees it. It reads at most :data:`MAX_FILE_BYTES`, refuses
  DOCTYPE/ENTITY declarations on the raw bytes (entity-expansion attacks),
  parses the XML with :mod:`xml.etree.ElementTree` and checks the model
  element by element. Every refusal is an :class:`~vmpin.errors.InvalidModel`
  (or :class:`~vmpin.errors.ModelNotFound`) whose message names the file, the
  element and the offending value, e.g.
  ``uvms.urdf: link 'arm_2' <inertial><mass value="-3">: mass must not be negative``.
* :func:`check_model` runs on the built :class:`pinocchio.Model` and raises
  :class:`~vmpin.errors.SingularInertia` when massless bodies leave a joint
  with no inertia behind it.

What is checked where:

* ``files.py``: size, empty and binary (NUL) input, DOCTYPE/ENTITY refusal,
  XML parsing and encoding, whitespace in attribute values, namespaces.
* ``numbers.py``: the number grammar (urdfdom's), vectors, ``<origin>``.
* ``urdf.py``: robot and names, links, inertials, materials, geometry,
  joints, limits, the tree.
* ``meshes.py``: ``package://`` and relative mesh lookup
  (:class:`MissingMeshWarning`, defined in :mod:`vmpin.errors` with the other warnings).
* ``mjcf.py``: finite numbers, magnitudes, masses and inertias of MJCF.
* MJCF features (``<include>``, ``<frame>``, mesh inertia, ``<equality>``, ...) are read by
  MuJoCo's own compiler (``models/mujoco_tree.py``), which refuses what it cannot compile.
* ``inertia.py``: positive semi-definite inertia and the triangle inequality
  (:class:`NonPhysicalInertiaWarning`, in :mod:`vmpin.errors`), shared by URDF and MJCF.
* ``model.py``: :func:`check_model` and :func:`singular_joints`.
* ``limits.py``: the thresholds (:data:`LIMITS`, :data:`MAX_FILE_BYTES`,
  the inertia and singularity tolerances).
* ``messages.py``: how a message names the file, element and value.

Why not let the parser decide? Measured on pin 4.1.0 (urdfdom): an
``<inertial>`` it cannot read (``mass value=" 2 "``, ``"2kg"``, ``"inf"``, a
missing ``ixy``, a tab between vector components) is logged to stderr and then
silently dropped, so the link loads with mass 0; negative masses, indefinite
inertias, zero joint axes, ``lower > upper`` limits and links cut off by a
cycle load without a word. The number grammar (``numbers.py``) therefore
mirrors urdfdom's (no surrounding blanks, vector components separated by
spaces only).

yourdfpy (0.0.60) is not used to parse: measured here, it loads
``mass value=" 2 "`` as 2 kg where urdfdom drops the inertial, accepts a
negative mass, a cycle, two roots and ``<axis/>`` (``validate()`` True), and
raises bare ValueError/TypeError on others, so its verdict differs from the
parser that actually builds the model.
"""

from __future__ import annotations

import os
import warnings
from collections.abc import Iterable
from pathlib import Path

from vmpin.errors import InvalidModel, MissingMeshWarning, NonPhysicalInertiaWarning

from .files import _parse, _read
from .limits import INERTIA_ABS_TOL, INERTIA_REL_TOL, LIMITS, MAX_FILE_BYTES, SINGULAR_REL_TOL
from .meshes import default_package_dirs
from .messages import _show, _Where
from .mjcf import _check_mjcf
from .model import check_model, singular_joints
from .urdf import URDF_JOINT_TYPES, _check_urdf

__all__ = [
    "LIMITS",
    "MAX_FILE_BYTES",
    "MissingMeshWarning",
    "NonPhysicalInertiaWarning",
    "check_model",
    "default_package_dirs",
    "singular_joints",
    "validate_file",
]

# Also importable from here, as before, outside __all__: INERTIA_ABS_TOL,
# INERTIA_REL_TOL, SINGULAR_REL_TOL, URDF_JOINT_TYPES.


def validate_file(path: str | os.PathLike, *, package_dirs: Iterable[str | os.PathLike] = (),
                  strict: bool = False) -> None:
    """Check a URDF or MJCF file before a parser sees it.

    The format follows the root element (``<robot>``: URDF, ``<mujoco>``:
    MJCF); a ``.urdf`` file must be URDF and a ``.mjcf`` file MJCF.
    ``package_dirs`` are searched for ``package://`` meshes before
    :func:`default_package_dirs`. With ``strict``, inertias that break the
    triangle inequality raise instead of warning.

    Raises:
        ModelNotFound: the file does not exist.
        InvalidModel: anything else wrong, with file, element and value.
    Warns:
        MissingMeshWarning: a mesh file cannot be found.
        NonPhysicalInertiaWarning: triangle inequality broken (not ``strict``).
    """
    shown, p, data = _read(path)
    root = _parse(shown, data)
    suffix = p.suffix.lower()
    expected = {".urdf": ("robot",), ".mjcf": ("mujoco",)}.get(suffix, ("robot", "mujoco"))
    if root.tag not in expected:
        wanted = " or ".join(f"<{t}>" for t in expected)
        raise InvalidModel(f"root element is <{_show(root.tag, 40)}>, expected {wanted}",
                           file=shown, value=root.tag)
    top = _Where(shown, "", [])
    if root.tag == "robot":
        dirs = [Path(d) for d in package_dirs] + default_package_dirs()
        _check_urdf(root, top, p.resolve().parent, dirs, strict)
    else:
        _check_mjcf(root, top, strict)
    for message, category in top.notes:
        warnings.warn(message, category, stacklevel=2)

