"""One table of what vmpin knows about each Pinocchio joint kind.

Every other file asks this table (:func:`kind_of`) instead of naming ``JointModel...`` types:
adding a joint kind is one row here and, when the compiled kinematics should know it, its
transform in ``linksums`` (the kernel reads :attr:`JointKind.code`).

Per kind (Pinocchio's ``joint.shortname()``):

- ``code``: the compiled forward kinematics' code (:data:`FREE_FLYER` ... :data:`TRANSLATION`),
  -1 when Pinocchio computes the kinematics (the route for every other kind);
- ``axis``: the fixed axis of an aligned revolute, prismatic or helical joint (None: the joint
  model's own ``axis``);
- ``quaternion``/``circle``: the offset in the joint's ``q`` of its unit quaternion (x y z w) or
  of its (cos, sin) pair, None without one: the unit-norm groups that ``vmpin.state`` checks;
- ``lengths``: the velocity offsets whose coordinate is a length (metres or millimetres: what the
  unit-invariant scalings multiply by a length); the others are angles (rad) or angle rates;
- ``translations``: the velocity offsets whose coordinate *moves the subtree along a line without
  bound* unless the joint has limits (``limitable``): Property 1 can fail along them. A prismatic
  slide is one; so is a helical joint's coordinate (an angle whose travel ``pitch * theta`` is a
  translation, issue #25); a free-flyer's or planar joint's translations are never limited;
- ``leading_translations``: how many first velocity coordinates translate the subtree before any
  rotation (free-flyer 3, planar 2; a pure translation joint all of them: ``pure_translation``);
- ``constant_subspace``: the motion subspace ``S`` is constant in the joint frame, so the
  world Jacobian's rate is ``nu x J`` and Pinocchio's RNEA derivatives and Coriolis matrix are
  right for it (upstream #2053 is about the others: spherical ZYX, universal, composite, mimic);
- ``span_invariant``: the joint's own coordinates leave the span of its world motion subspace
  unchanged (``structure.py``'s rank-loss argument);
- ``revolute``: one angle with a 2 pi period (a turn covers every angle: ``search``);
- ``mimicable``: one coordinate, revolute or prismatic (what URDF mimic joints may couple);
- ``rate_singular``: ``(k, at)`` when the motion subspace loses rank wherever the joint's
  coordinate ``k`` (its q offset) is ``at + n pi``: spherical ZYX's Euler-angle rates at a middle
  angle of +-pi/2, where M is singular whatever the link inertias (``search/rank_loss``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pinocchio as pin

#: Codes of the compiled forward kinematics (``linksums``), -1 for Pinocchio's.
FREE_FLYER, REVOLUTE, REVOLUTE_UNBOUNDED, PRISMATIC, SPHERICAL, PLANAR, TRANSLATION = range(7)
PINOCCHIO = -1

_X, _Y, _Z = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)


@dataclass(frozen=True)
class JointKind:
    """What vmpin knows about one Pinocchio joint kind (the module docstring says each field)."""

    shortname: str
    code: int = PINOCCHIO
    axis: tuple[float, float, float] | None = None
    quaternion: int | None = None
    circle: int | None = None
    lengths: tuple[int, ...] = ()
    translations: tuple[int, ...] = ()
    limitable: bool = False
    leading_translations: int = 0
    pure_translation: bool = False
    constant_subspace: bool = False
    span_invariant: bool = False
    revolute: bool = False
    mimicable: bool = False
    rate_singular: tuple[int, float] | None = None

    @property
    def compiled(self) -> bool:
        """Whether the compiled forward kinematics knows this kind."""
        return self.code != PINOCCHIO

    @property
    def unbounded_translations(self) -> tuple[int, ...]:
        """Translations that no limit bounds (free-flyer, translation and planar joints)."""
        return () if self.limitable else self.translations


def _revolute(name: str, axis, code: int = REVOLUTE, circle: int | None = None) -> JointKind:
    return JointKind(name, code, axis, circle=circle, constant_subspace=True, span_invariant=True,
                     revolute=circle is None, mimicable=circle is None, limitable=circle is None)


def _prismatic(name: str, axis) -> JointKind:
    return JointKind(name, PRISMATIC, axis, lengths=(0,), translations=(0,), limitable=True,
                     leading_translations=1, pure_translation=True, constant_subspace=True,
                     span_invariant=True, mimicable=True)


def _helical(name: str, axis) -> JointKind:
    # one angle (rad) whose travel, pitch * angle, is a translation: unbounded unless limited
    return JointKind(name, PINOCCHIO, axis, translations=(0,), limitable=True, constant_subspace=True)


_KINDS = (
    JointKind("JointModelFreeFlyer", FREE_FLYER, quaternion=3, lengths=(0, 1, 2), translations=(0, 1, 2),
              leading_translations=3, constant_subspace=True, span_invariant=True),
    _revolute("JointModelRX", _X), _revolute("JointModelRY", _Y), _revolute("JointModelRZ", _Z),
    _revolute("JointModelRevoluteUnaligned", None),
    _revolute("JointModelRUBX", _X, REVOLUTE_UNBOUNDED, circle=0),
    _revolute("JointModelRUBY", _Y, REVOLUTE_UNBOUNDED, circle=0),
    _revolute("JointModelRUBZ", _Z, REVOLUTE_UNBOUNDED, circle=0),
    _revolute("JointModelRevoluteUnboundedUnaligned", None, REVOLUTE_UNBOUNDED, circle=0),
    _prismatic("JointModelPX", _X), _prismatic("JointModelPY", _Y), _prismatic("JointModelPZ", _Z),
    _prismatic("JointModelPrismaticUnaligned", None),
    JointKind("JointModelSpherical", SPHERICAL, quaternion=0, constant_subspace=True, span_invariant=True),
    JointKind("JointModelPlanar", PLANAR, circle=2, lengths=(0, 1), translations=(0, 1), leading_translations=2,
              constant_subspace=True, span_invariant=True),
    JointKind("JointModelTranslation", TRANSLATION, lengths=(0, 1, 2), translations=(0, 1, 2),
              leading_translations=3, pure_translation=True, constant_subspace=True, span_invariant=True),
    _helical("JointModelHX", _X), _helical("JointModelHY", _Y), _helical("JointModelHZ", _Z),
    _helical("JointModelHelicalUnaligned", None),
    JointKind("JointModelSphericalZYX", rate_singular=(1, 0.5 * math.pi)),
    JointKind("JointModelUniversal"),
    JointKind("JointModelComposite"),
    JointKind("JointModelMimic"),
    JointKind("JointModelEllipsoid"),
)

#: Every kind vmpin knows, by Pinocchio shortname.
KINDS: dict[str, JointKind] = {kind.shortname: kind for kind in _KINDS}


def kind_of(joint: object) -> JointKind:
    """The :class:`JointKind` of a ``pin.JointModel`` (or of its shortname); a kind this table does
    not know gets the cautious row: Pinocchio's kinematics, a varying motion subspace, angles."""
    name = joint if isinstance(joint, str) else joint.shortname()
    found = KINDS.get(name)
    return found if found is not None else JointKind(name)


def joint_kind(model: pin.Model, joint: int) -> JointKind:
    """The :class:`JointKind` of joint ``joint`` of ``model``."""
    return kind_of(model.joints[joint])


def is_free_flyer(model: pin.Model, joint: int) -> bool:
    """Whether joint ``joint`` of ``model`` is a free-flyer."""
    return joint_kind(model, joint).code == FREE_FLYER


def is_composite(model: pin.Model, joint: int) -> bool:
    """Whether joint ``joint`` of ``model`` is a composite (several joints in one body, MJCF)."""
    return model.joints[joint].shortname() == "JointModelComposite"


def free_flyer() -> pin.JointModel:
    """A new free-flyer joint model (the vehicle's root)."""
    return pin.JointModelFreeFlyer()


def _aligned(axis) -> int | None:
    """The index of the coordinate axis ``axis`` is (exactly), else None."""
    for k, unit in enumerate((_X, _Y, _Z)):
        if tuple(float(a) for a in axis) == unit:
            return k
    return None


def revolute_joint(axis) -> pin.JointModel:
    """A revolute joint about the unit ``axis`` of its frame (an aligned kind when it is x, y or z)."""
    k = _aligned(axis)
    return (pin.JointModelRX, pin.JointModelRY, pin.JointModelRZ)[k]() if k is not None \
        else pin.JointModelRevoluteUnaligned(*(float(a) for a in axis))


def prismatic_joint(axis) -> pin.JointModel:
    """A prismatic joint along the unit ``axis`` of its frame (an aligned kind when it is x, y or z)."""
    k = _aligned(axis)
    return (pin.JointModelPX, pin.JointModelPY, pin.JointModelPZ)[k]() if k is not None \
        else pin.JointModelPrismaticUnaligned(*(float(a) for a in axis))


def spherical_joint() -> pin.JointModel:
    """A ball joint (unit quaternion x y z w, body angular velocity)."""
    return pin.JointModelSpherical()
