"""Programmatic robots for the scaling and memory figures: a vehicle carrying one serial chain,
or several 6-joint arms (a tree), of any size.

Real robots give few points between 6 and 45 DoF and mix fixed costs with per-joint ones;
these give nv from 12 to hundreds with one kind of joint, so a fit ``t = a + c nv^p``
separates the fixed cost ``a`` from the growth ``p`` (``targets.py``). Inertias and offsets
are seeded (the same robot every run), links get positive definite inertias (M is regular),
axes cycle z, y, y, z, y, z as in an industrial 6-axis arm.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..models.robot import Robot

_AXES = (pin.JointModelRZ, pin.JointModelRY, pin.JointModelRY, pin.JointModelRZ, pin.JointModelRY,
         pin.JointModelRZ)
ARM_JOINTS = len(_AXES)


def _inertia(rng: np.random.Generator, mass: float, length: float) -> pin.Inertia:
    """A rod-like link: mass ``mass``, centre of mass half-way along x, inertia of a box."""
    a, b = length, 0.1 * length + 0.02
    I = mass / 12.0 * np.diag([2 * b * b, a * a + b * b, a * a + b * b]) * rng.uniform(0.8, 1.2, 3)
    return pin.Inertia(mass, np.array([0.5 * length, 0.0, 0.0]), I)


def _vehicle(name: str) -> tuple[pin.Model, int]:
    """A new model named ``name`` with the vehicle (a free-flyer), and its joint id."""
    model = pin.Model()
    model.name = name
    j = model.addJoint(0, pin.JointModelFreeFlyer(), pin.SE3.Identity(), "vehicle")
    model.appendBodyToJoint(j, pin.Inertia(120.0, np.array([0.0, 0.0, 0.05]), np.diag([9.0, 14.0, 12.0])),
                            pin.SE3.Identity())
    return model, j


def _arm(model: pin.Model, parent: int, joints: int, mount: pin.SE3, rng: np.random.Generator, name: str) -> None:
    length, mass = 0.3, 4.0
    for k in range(joints):
        placement = mount if k == 0 else pin.SE3(pin.rpy.rpyToMatrix(*rng.uniform(-0.2, 0.2, 3)),
                                                 np.array([length, 0.0, 0.0]))
        parent = model.addJoint(parent, _AXES[k % ARM_JOINTS](), placement, f"{name}_j{k + 1}")
        model.appendBodyToJoint(parent, _inertia(rng, mass, length), pin.SE3.Identity())
        length, mass = max(0.9 * length, 0.05), max(0.85 * mass, 0.05)


def _robot(model: pin.Model, source: str) -> Robot:
    """Joint limits +-3 rad (the free-flyer's stay Pinocchio's), then the robot."""
    lo, hi = model.lowerPositionLimit.copy(), model.upperPositionLimit.copy()
    lo[7:], hi[7:] = -3.0, 3.0
    model.lowerPositionLimit, model.upperPositionLimit = lo, hi
    return Robot(model, name=model.name, source=source)


def chain(nv: int, seed: int = 0) -> Robot:
    """A vehicle with one serial arm of ``nv - 6`` revolute joints (nv >= 7)."""
    if nv < 7:
        raise ValueError(f"a chain needs nv >= 7, got {nv}")
    model, base = _vehicle(f"chain_{nv}")
    _arm(model, base, nv - 6, pin.SE3(np.eye(3), np.array([0.6, 0.0, -0.2])), np.random.default_rng(seed), "arm")
    return _robot(model, "vmpin.bench.robot_set.chain")


def tree(arms: int, seed: int = 0) -> Robot:
    """A vehicle with ``arms`` 6-joint arms mounted around it (nv = 6 + 6 arms)."""
    if arms < 1:
        raise ValueError(f"a tree needs at least one arm, got {arms}")
    rng = np.random.default_rng(seed)
    model, base = _vehicle(f"tree_{6 + ARM_JOINTS * arms}")
    for k in range(arms):
        yaw = 2.0 * np.pi * k / arms
        mount = pin.SE3(pin.rpy.rpyToMatrix(0.0, 0.0, yaw), np.array([0.6 * np.cos(yaw), 0.6 * np.sin(yaw), -0.2]))
        _arm(model, base, ARM_JOINTS, mount, rng, f"arm{k + 1}")
    return _robot(model, "vmpin.bench.robot_set.tree")

