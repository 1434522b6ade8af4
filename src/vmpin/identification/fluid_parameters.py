"""The fluid's parameters of a wet robot, named and laid out so that every fluid term is linear.

A robot in water (``docs/hydrodynamics.md``) adds to ``M a_r + C v_r + g`` the terms

    M_A a_r + C_A(q, v) v_r = sum_j P_j^T (A_j alpha_j + (cross term with A_j))     (added mass)
    D(q, v) v_r             = sum_b Pb^T D_b(Pb w) Pb v_r                          (damping)
    g_B(q)                  = sum_j P_j^T [R_j^T g; c_j x R_j^T g] rho V_j          (buoyancy)

(``w = v - v_c`` the velocity relative to the water, ``Pb = X_b P_j`` a damped link's Jacobian,
``c_j`` the centre of buoyancy in joint j's frame). Each is linear in a set of numbers:

- **added mass**, per Pinocchio body with added mass (lumped in its joint's frame as
  ``environment.py`` lumps it, ``X^T A X`` for a link merged by a fixed joint): the 21 entries
  ``A_ik, i <= k`` of the symmetric 6 x 6 ``A_j``, named ``"body.Ma_ik"`` (1-based, twist order
  ``[linear; angular]``: ``Ma_11`` surge, ``Ma_44`` roll, ``Ma_15`` the surge-pitch coupling);
- **damping**, per damped link (a URDF link, its own frame; ``D_b`` is not lumped, since its
  ``|nu|`` terms are taken at the link's own twist): every entry that is non-zero in the loaded
  model of ``L`` (``"link.D_lin_ik"``: ``D_ik += L_ik``), ``Q`` (``"link.D_quad_ikl"``:
  ``D_ik += Q_ikl |nu_l|``) and ``S`` (``"link.D_signed_ikl"``: ``D_ik += S_ikl nu_l``). ``D_b(nu)
  nu = sum L_ik nu_k e_i + sum Q_ikl |nu_l| nu_k e_i + ...`` is linear in each of them. A
  damping model has up to 468 such numbers per link, of which a model uses a dozen (diagonal
  linear and quadratic terms): the pattern of the loaded model is the parameterization, so
  another model with the same pattern and other values has the same ``Y``;
- **buoyancy**, per Pinocchio body with displaced volume (its links' volumes lumped): the
  buoyant mass ``rho V`` (``"body.rhoV"``, kg) and its first moment ``rho V c`` about the joint
  frame (``"body.rhoV_cb_x"``, ..., kg m). The buoyancy is the weight of a body of mass ``rho V``
  at ``c``, upside down: linear in ``(rho V, rho V c)`` exactly as the weight is in ``(m, m c)``.

Bodies without added mass or volume, and links without damping, have no fluid parameters (their
terms are structurally zero). The fluid density and the current are not parameters: the
density is inside ``rho V``, the current (a velocity) inside the regressor's relative velocity.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

#: The 21 entries (i <= k) of a symmetric 6 x 6, row by row.
UPPER = tuple((i, k) for i in range(6) for k in range(i, 6))
AXES = "xyz"


@dataclass(frozen=True)
class DampingEntries:
    """The non-zero entries of one damped link's ``L`` (pairs), ``Q`` and ``S`` (triples)."""

    linear: np.ndarray      #: (n, 2) int: (i, k)
    quadratic: np.ndarray   #: (n, 3) int: (i, k, l)
    signed: np.ndarray      #: (n, 3) int

    @property
    def count(self) -> int:
        return len(self.linear) + len(self.quadratic) + len(self.signed)


@dataclass(frozen=True)
class FluidLayout:
    """Where each fluid term's parameters sit in ``theta`` (from ``offset`` on), of one environment."""

    offset: int
    added_joints: np.ndarray               #: Pinocchio joints (1-based) with added mass, in order
    damped: tuple                          #: ``environment.damped`` (DampedBody records)
    damping: tuple[DampingEntries, ...]    #: one per damped body
    buoyant_joints: np.ndarray             #: joints with displaced volume
    names: tuple[str, ...]
    values: np.ndarray

    @property
    def count(self) -> int:
        return len(self.names)

    @property
    def added_start(self) -> int:
        return self.offset

    @property
    def damping_start(self) -> int:
        return self.offset + 21 * len(self.added_joints)

    @property
    def buoyancy_start(self) -> int:
        return self.damping_start + sum(e.count for e in self.damping)


def _entries(record) -> DampingEntries:
    return DampingEntries(np.argwhere(record.linear_damping != 0), np.argwhere(record.quadratic_damping != 0),
                          np.argwhere(record.signed_damping != 0))


def _digits(index) -> str:
    return "".join(str(int(i) + 1) for i in index)


def fluid_layout(environment, body_names: list[str], offset: int) -> FluidLayout:
    """The fluid's parameters of ``environment`` (names and the loaded values), from ``offset``."""
    names: list[str] = []
    values: list[float] = []
    added_joints = np.asarray(environment.added_links, dtype=int) + 1
    for j, A in zip(added_joints, environment.added_mass):
        names += [f"{body_names[j - 1]}.Ma_{i + 1}{k + 1}" for i, k in UPPER]
        values += [A[i, k] for i, k in UPPER]
    damped = tuple(environment.damped)
    damping = tuple(_entries(b.record) for b in damped)
    for body, entries in zip(damped, damping):
        record, link = body.record, body.record.link
        for kind, matrix, index in (("lin", record.linear_damping, entries.linear),
                                    ("quad", record.quadratic_damping, entries.quadratic),
                                    ("signed", record.signed_damping, entries.signed)):
            names += [f"{link}.D_{kind}_{_digits(ix)}" for ix in index]
            values += [matrix[tuple(ix)] for ix in index]
    restoring = environment.restoring_terms
    buoyant_joints = np.array(sorted({b.joint for b in restoring.bodies}), dtype=int)
    for j in buoyant_joints:
        on = [b for b in restoring.bodies if b.joint == j]
        rho_v = restoring.rho * sum(b.volume for b in on)
        moment = restoring.rho * sum(b.volume * b.center for b in on)
        names += [f"{body_names[j - 1]}.rhoV"] + [f"{body_names[j - 1]}.rhoV_cb_{a}" for a in AXES]
        values += [rho_v, *moment]
    return FluidLayout(offset, added_joints, damped, damping, buoyant_joints, tuple(names),
                       np.array(values, dtype=float))
