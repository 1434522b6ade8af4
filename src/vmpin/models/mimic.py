"""Mimic joints: a joint whose coordinate is a fixed linear function of another's.

A URDF ``<mimic joint="a" multiplier="k" offset="c"/>`` on joint ``m`` says
``q_m = k q_a + c``, so ``qdot_m = k qdot_a``. Pinocchio's URDF parser (``mimic=False``,
its default) makes ``m`` an independent joint; with ``mimic=True`` (pin 4.1) its ``rnea``
agrees with the reduction below but its ``crba`` and ``computeCoriolisMatrix`` do not
(``tests/test_mimic.py``). vmpin keeps the
unconstrained Pinocchio model and the constraint as a constant map ``G`` from the
independent velocities to the model's (``v_full = G v``; rows of kept coordinates are
unit rows, the mimic joint's row is ``k`` at the mimicked joint's column):

    M_red = G^T M G,   C_red = G^T C(q, G v) G,   tau_red = G^T tau

Along a motion that keeps the constraint, ``M qddot + C qdot = tau + G_perp-forces`` with
``qdot = G v`` and ``qddot = G vdot`` (``G`` is constant), and the constraint forces do
no work along ``G``, so ``G^T`` removes them: these are the dynamics of the independent
coordinates. Both properties carry over by the congruence: ``Mdot_red - 2 C_red =
G^T (Mdot - 2C) G`` is skew when ``Mdot - 2C`` is, and ``sigma_min(M_red) >=
sigma_min(M) sigma_min(G)^2 >= sigma_min(M)`` and ``sigma_max(M_red) <= sigma_max(M)
sigma_max(G)^2``: ``G^T G`` is diagonal, 1 plus the squared multipliers of the joints
mimicking each column.

:class:`MimicMap` holds the resolved constraints of one model (a mimic of a mimic is
followed to the independent joint); :meth:`MimicMap.reduction` gives the index maps and
``G`` in a formulation's coordinates (its joints are Pinocchio's, at the end of ``q``
and ``v``).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..errors import InvalidModel, InvalidState
from ..joints import kind_of

#: Largest constraint violation |q_m - (k q_a + c)| accepted in a Pinocchio state (round-off).
MIMIC_TOLERANCE = 1e-9


@dataclass(frozen=True)
class MimicJoint:
    """``q[joint] = multiplier * q[mimicked] + offset``."""

    joint: str
    mimicked: str
    multiplier: float = 1.0
    offset: float = 0.0

    def renamed(self, names: dict[str, str]) -> MimicJoint:
        return MimicJoint(names.get(self.joint, self.joint), names.get(self.mimicked, self.mimicked),
                          self.multiplier, self.offset)


def urdf_mimic_joints(root: ET.Element) -> list[MimicJoint]:
    """The ``<mimic>`` tags of a parsed URDF's movable joints (those of fixed joints are void)."""
    out = []
    for joint in root.iter("joint"):
        mimic = joint.find("mimic")
        if mimic is None or joint.get("type") == "fixed":
            continue
        out.append(MimicJoint(joint.get("name", ""), mimic.get("joint", ""),
                              float(mimic.get("multiplier", "1")), float(mimic.get("offset", "0"))))
    return out


@dataclass(frozen=True)
class Reduction:
    """Index maps and ``G`` between a formulation's full coordinates and the independent ones."""

    keep_q: np.ndarray        #: (nq_red,) indices of the full q kept
    keep_v: np.ndarray        #: (nv_red,) indices of the full v kept
    pairs_q: np.ndarray       #: (n, 2) int: (mimic index, mimicked index) in the full q
    pairs_v: np.ndarray       #: (n, 2) int: the same in the full v
    multiplier: np.ndarray    #: (n,)
    offset: np.ndarray        #: (n,)
    G: np.ndarray             #: (nv_full, nv_red): v_full = G v_red

    @property
    def nq(self) -> int:
        return len(self.keep_q)

    @property
    def nv(self) -> int:
        return len(self.keep_v)

    def expand_q(self, q: np.ndarray) -> np.ndarray:
        full = np.zeros(len(self.keep_q) + len(self.pairs_q))
        full[self.keep_q] = q
        full[self.pairs_q[:, 0]] = self.multiplier * full[self.pairs_q[:, 1]] + self.offset
        return full

    def expand_v(self, v: np.ndarray) -> np.ndarray:
        return self.G @ v

    def reduce_q(self, q: np.ndarray) -> np.ndarray:
        return np.asarray(q)[self.keep_q]

    def reduce_v(self, v: np.ndarray) -> np.ndarray:
        return np.asarray(v)[self.keep_v]

    def violation(self, q: np.ndarray, v: np.ndarray | None = None) -> tuple[int, float]:
        """The constraint most violated by a full ``(q, v)``: (its index in the pairs, |violation|)."""
        q = np.asarray(q)
        gap = np.abs(q[self.pairs_q[:, 0]] - self.multiplier * q[self.pairs_q[:, 1]] - self.offset)
        if v is not None:
            v = np.asarray(v)
            gap = np.maximum(gap, np.abs(v[self.pairs_v[:, 0]] - self.multiplier * v[self.pairs_v[:, 1]]))
        k = int(np.argmax(gap))
        return k, float(gap[k])


class MimicMap:
    """The mimic constraints of one Pinocchio model, resolved to independent joints."""

    def __init__(self, model: pin.Model, mimics: Iterable[MimicJoint], source: str | None = None) -> None:
        given = {m.joint: m for m in mimics}
        self.model = model
        self.mimics = [self._resolve(m, given, model, source) for m in given.values()]
        self._q = [(self._joint(model, m.joint).idx_q, self._joint(model, m.mimicked).idx_q) for m in self.mimics]
        self._v = [(self._joint(model, m.joint).idx_v, self._joint(model, m.mimicked).idx_v) for m in self.mimics]

    def __repr__(self) -> str:
        return f"<MimicMap {', '.join(f'{m.joint} = {m.multiplier:g} {m.mimicked} + {m.offset:g}' for m in self.mimics)}>"

    @staticmethod
    def _joint(model: pin.Model, name: str):
        return model.joints[model.getJointId(name)]

    @staticmethod
    def _resolve(m: MimicJoint, given: dict[str, MimicJoint], model: pin.Model, source: str | None) -> MimicJoint:
        """Follow a mimic of a mimic to the independent joint; refuse cycles and joints that are
        not one revolute or prismatic coordinate."""
        k, c, seen, target = m.multiplier, m.offset, [m.joint], m.mimicked
        while target in given:
            if target in seen:
                raise InvalidModel(f"mimic joints form a cycle: {' -> '.join(seen + [target])}", file=source)
            seen.append(target)
            nxt = given[target]
            k, c, target = k * nxt.multiplier, k * nxt.offset + c, nxt.mimicked
        for name in (m.joint, target):
            if not model.existJointName(name):
                raise InvalidModel(f"mimic joint '{m.joint}': joint '{name}' is not in the model", file=source)
            joint = model.joints[model.getJointId(name)]
            if not (joint.nq == 1 and joint.nv == 1 and kind_of(joint).mimicable):
                raise InvalidModel(f"mimic joint '{m.joint}': joint '{name}' is a {joint.shortname()}; only "
                                   "revolute and prismatic joints (one coordinate) can mimic or be mimicked",
                                   file=source)
        if not np.isfinite(k) or k == 0 or not np.isfinite(c):
            raise InvalidModel(f"mimic joint '{m.joint}': multiplier {k:g} and offset {c:g} must be finite, "
                               "the multiplier non-zero", file=source)
        return MimicJoint(m.joint, target, k, c)

    @property
    def count(self) -> int:
        return len(self.mimics)

    def reduction(self, nq: int | None = None, nv: int | None = None) -> Reduction:
        """The maps in coordinates of size ``nq``, ``nv`` whose tails are Pinocchio's joint
        coordinates (default: Pinocchio's own)."""
        model = self.model
        dq = (model.nq if nq is None else nq) - model.nq
        dv = (model.nv if nv is None else nv) - model.nv
        pq = np.array(self._q, dtype=int).reshape(-1, 2) + dq
        pv = np.array(self._v, dtype=int).reshape(-1, 2) + dv
        nq_full, nv_full = model.nq + dq, model.nv + dv
        keep_q = np.setdiff1d(np.arange(nq_full), pq[:, 0])
        keep_v = np.setdiff1d(np.arange(nv_full), pv[:, 0])
        column = {int(i): c for c, i in enumerate(keep_v)}
        G = np.zeros((nv_full, len(keep_v)))
        G[keep_v, np.arange(len(keep_v))] = 1.0
        mult = np.array([m.multiplier for m in self.mimics])
        G[pv[:, 0], [column[int(a)] for a in pv[:, 1]]] = mult
        return Reduction(keep_q, keep_v, pq, pv, mult, np.array([m.offset for m in self.mimics]), G)

    def check_state(self, q: np.ndarray, v: np.ndarray | None = None, what: str = "q") -> None:
        """Refuse a Pinocchio state that breaks a constraint (beyond round-off)."""
        red = self.reduction()
        k, gap = red.violation(q, v)
        scale = max(1.0, float(np.abs(q).max()), 0.0 if v is None else float(np.abs(v).max()))
        if gap > MIMIC_TOLERANCE * scale:
            m = self.mimics[k]
            raise InvalidState(f"{what}: joint '{m.joint}' must equal {m.multiplier:g} * '{m.mimicked}' + "
                               f"{m.offset:g} (mimic joint), off by {gap:.3g}", what=what,
                               index=int(red.pairs_q[k, 0]), joint=m.joint)

    def describe(self) -> list[str]:
        return [f"joint '{m.joint}' = {m.multiplier:g} * '{m.mimicked}' + {m.offset:g}" for m in self.mimics]
