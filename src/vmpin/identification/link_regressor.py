"""The regressor ``Y(q, v, v_r, a_r)`` with ``Y theta = M a_r + C(q, v) v_r + D(q, v) v_r + g(q)``, as link sums.

The paper's sums (eqs. 6, 8) are sums over links of terms linear in each link's spatial inertia
``I_i``; with ``nu_i = P_i v``, ``nu_r = P_i v_r`` and ``alpha_i = P_i a_r + Pdot_i v_r`` (body
frame, Pinocchio's LOCAL Jacobians), each formulation's ``M a_r + C v_r`` is, in Pinocchio's
coordinates,

    body:          sum_i P_i^T (I_i alpha_i + nu_r x* I_i nu_i)        (C = P^T (I Pdot - W(I nu) P))
    newton-euler:  sum_i P_i^T (I_i alpha_i + nu_i x* I_i nu_r)
    pinocchio:     sum_i P_i^T (I_i alpha_i + 1/2 (nu_i x* I_i nu_r + I_i (nu_i x nu_r) + nu_r x* I_i nu_i))

(the last is ``pin.computeCoriolisMatrix``; all three were measured equal to the formulations'
own ``C v_r`` to 1e-15 relative), and gravity adds ``P_i^T I_i (-R_i^T g, 0)``. A formulation
that changes the vehicle's velocity (``v_pin = T v``: euler-zyx, mixed, inertial) has
``M' = T^T M T`` and ``C' = T^T (C T + M Tdot)``, so ``Y' = T^T Y_body(q, T v, T v_r, T a_r + Tdot v_r)``;
with mimic joints ``Y_red = G^T Y(q, G v, G v_r, G a_r)``. ``I_i x = A(x) theta_i`` with
``A(x) = pin.bodyRegressor(0, x)`` (6 x 10), so every block is ``P_i^T [A(alpha_i) + X(nu) A(...)]``:
built from the geometry only, never from the masses (another model with the same joints and
other masses has the same Y). Rotor inertias (``model.armature``), when the model has any, add
one parameter per joint: ``armature_k a_r,k`` on its own row. In water the fluid's added mass,
damping and buoyancy add their columns (``fluid_regressor.py``, parameters ``fluid_parameters.py``).
"""

from __future__ import annotations

from weakref import WeakKeyDictionary

import numpy as np
import pinocchio as pin

from ..errors import InvalidFormulation
from ..kernels import ENABLED
from .compiled_regressor import regressor as compiled
from .compiled_regressor import cached_tables, tables
from .fluid_parameters import FluidLayout, fluid_layout
from .fluid_regressor import added_mass_block, buoyancy_block, damping_columns
from .parameters import armature_joints, body_names, rigid_count

BODY, NEWTON_EULER, PINOCCHIO = "body", "newton-euler", "pinocchio"
if ENABLED:
    from ..kernels.euler_zyx import euler_zyx_state
    from ..kernels.velocity_change import EULER_ZYX, INERTIAL, MIXED, inertial_state, mixed_state

    #: the compiled ``(q_pin, T_b, d/dt T_b, T v)`` of each velocity change, by ``CHANGES`` code
    _STATE = {MIXED: mixed_state, INERTIAL: inertial_state, EULER_ZYX: euler_zyx_state}
#: The fluid's layout of each environment (a robot's environment is rebuilt when its fluid changes).
_LAYOUTS: WeakKeyDictionary = WeakKeyDictionary()
_FORM_OF_NAME = {"body": BODY, "newton-euler": NEWTON_EULER, "pinocchio": PINOCCHIO}


def _force_cross(nu: np.ndarray) -> np.ndarray:
    """``nu x*`` (6 x 6) on a force (linear, angular): minus the transpose of the motion cross."""
    return -pin.Motion(nu).action.T


def _A(x: np.ndarray) -> np.ndarray:
    return pin.bodyRegressor(pin.Motion.Zero(), pin.Motion(x))


def layout_of(robot) -> FluidLayout | None:
    """The fluid's parameter layout of ``robot``'s environment (None when dry), one per environment."""
    env = robot.environment
    if env.hydrodynamics is None:
        return None
    layout = _LAYOUTS.get(env)
    if layout is None:
        layout = _LAYOUTS[env] = fluid_layout(env, body_names(robot.model), rigid_count(robot.model))
    return layout


def pinocchio_regressor(robot, q: np.ndarray, v: np.ndarray, v_r: np.ndarray, a_r: np.ndarray, form: str,
                        w: np.ndarray | None = None, change: np.ndarray | None = None) -> np.ndarray:
    """``Y`` (nv x p) in Pinocchio's coordinates for the factorization ``form`` (the fluid's columns
    too in water, the damping taken at the velocity ``w`` relative to the water): one compiled call
    (``compiled_regressor.py``) when the kernels are on, else :func:`numpy_regressor`. ``change``:
    the compiled route's velocity change (``compiled_regressor.regressor``)."""
    model = robot.model
    if not ENABLED:
        return numpy_regressor(model, robot.data, q, v, v_r, a_r, form, layout_of(robot), w)
    env = robot.environment
    t = cached_tables(env)
    if t is None:
        t = tables(env, layout_of(robot), rigid_count(model), armature_joints(model))
    return compiled(model, robot.data, t, q, v, v_r, a_r, w, form, change)


def numpy_regressor(model: pin.Model, data: pin.Data, q: np.ndarray, v: np.ndarray, v_r: np.ndarray,
                    a_r: np.ndarray, form: str, fluid: FluidLayout | None = None,
                    w: np.ndarray | None = None) -> np.ndarray:
    """The numpy route of :func:`pinocchio_regressor` (Pinocchio's LOCAL ``P_j``, ``Pdot_j`` joint by joint)."""
    pin.computeJointJacobians(model, data, q)
    pin.computeJointJacobiansTimeVariation(model, data, q, v)
    g = np.asarray(model.gravity.linear, dtype=float)
    extra = armature_joints(model)
    rigid = 10 * (model.njoints - 1) + len(extra)
    Y = np.zeros((model.nv, rigid + (0 if fluid is None else fluid.count)))
    P_of = {}
    for j in range(1, model.njoints):
        P = pin.getJointJacobian(model, data, j, pin.LOCAL)
        Pdot = pin.getJointJacobianTimeVariation(model, data, j, pin.LOCAL)
        P_of[j] = P
        nu, nu_r = P @ v, P @ v_r
        gravity = np.concatenate([-data.oMi[j].rotation.T @ g, np.zeros(3)])
        alpha = P @ a_r + Pdot @ v_r
        block = _A(alpha + gravity)
        if form == BODY:
            block += _force_cross(nu_r) @ _A(nu)
        elif form == NEWTON_EULER:
            block += _force_cross(nu) @ _A(nu_r)
        else:
            block += 0.5 * (_force_cross(nu) @ _A(nu_r) + _A(pin.Motion(nu).action @ nu_r)
                            + _force_cross(nu_r) @ _A(nu))
        Y[:, 10 * (j - 1):10 * j] = P.T @ block
        if fluid is not None:
            where = np.flatnonzero(fluid.added_joints == j)
            if where.size:
                c = fluid.added_start + 21 * int(where[0])
                Y[:, c:c + 21] = P.T @ added_mass_block(alpha, nu, nu_r, skew=form != NEWTON_EULER)
            where = np.flatnonzero(fluid.buoyant_joints == j)
            if where.size:
                c = fluid.buoyancy_start + 4 * int(where[0])
                Y[:, c:c + 4] = P.T @ buoyancy_block(data.oMi[j].rotation, g)
    for c, k in enumerate(extra):
        Y[k, 10 * (model.njoints - 1) + c] = a_r[k]
    if fluid is not None:
        c = fluid.damping_start
        w = v if w is None else w
        for body, entries in zip(fluid.damped, fluid.damping):
            Pb = P_of[body.joint] if body.X is None else body.X @ P_of[body.joint]
            Y[:, c:c + entries.count] = damping_columns(Pb, Pb @ w, Pb @ v_r, entries)
            c += entries.count
    return Y


def regressor(f, q: np.ndarray, v: np.ndarray, v_r: np.ndarray, a_r: np.ndarray, *,
              water: np.ndarray | None = None) -> np.ndarray:
    """``Y`` (f.nv x p) of a built-in formulation ``f`` at its own ``(q, v)``, for ``(v_r, a_r)``:
    ``Y theta = M a_r + C(q, v) v_r + D(q, v) v_r + g``. ``D(q, v)`` is taken, as the formulation's
    ``damping(q, v)`` takes it, at the velocity relative to the water ``v - v_c``, or at ``water``
    (f's coordinates) when given."""
    robot = f.robot
    if hasattr(f, "inner") and hasattr(f, "G"):                           # mimic joints: G^T Y G
        G = f.G
        inner = f.inner
        q, v = f.check_q(q), f.check_v(v)
        if water is None and robot.hydrodynamics is not None:
            water = v - f.current_velocity(q)
        return G.T @ regressor(inner, f.full_q(q), G @ v, G @ f.check_v(v_r, "v_r"), G @ f.check_v(a_r, "a_r"),
                               water=None if water is None else G @ water)
    q, v = f.check_q(q), f.check_v(v)
    v_r, a_r = f.check_v(v_r, "v_r"), f.check_v(a_r, "a_r")
    if water is None and robot.hydrodynamics is not None and robot.environment.current.any():
        water = v - f.current_velocity(q)
    if hasattr(f, "base_transform"):                                      # v_pin = T v
        fast = _changed(f, q, v, v_r, a_r, water)
        if fast is not None:
            return fast
        q_pin, _ = f.to_pinocchio(q, v)
        T, Tdot = f.velocity_transform(q), f.velocity_transform_dot(q, v)
        return T.T @ pinocchio_regressor(robot, q_pin, T @ v, T @ v_r, T @ a_r + Tdot @ v_r, BODY,
                                         None if water is None else T @ water)
    form = _FORM_OF_NAME.get(f.name)
    if form is None or not getattr(f, "pinocchio_coordinates", True):
        raise InvalidFormulation(f"{f.name}: vmpin knows the link sums of the built-in formulations only; a user "
                                 "formulation's regressor is not derived")
    return pinocchio_regressor(robot, q, v, v_r, a_r, form, water)


def _changed(f, q: np.ndarray, v: np.ndarray, v_r: np.ndarray, a_r: np.ndarray, water: np.ndarray | None):
    """``T^T Y(q_pin, T v, T v_r, T a_r + Tdot v_r)`` with ``T_b``, ``d/dt T_b`` and Pinocchio's q from the
    compiled twins the link sums use (``kernels/velocity_change.py``, ``kernels/euler_zyx.py``); only
    the vehicle's six rows and velocities change. None without them (or at a non-finite state: the
    numpy route then says what is wrong)."""
    code = getattr(f, "change_code", None)
    if not ENABLED or code is None:
        return None
    model = f.robot.model
    T, v_pin = np.empty((2, 6, 6)), np.empty(model.nv)
    q_pin = np.empty(model.nq) if code == EULER_ZYX else q          # mixed and inertial keep Pinocchio's q
    if not _STATE[code](q, v, q_pin, T, v_pin, True):
        return None
    return pinocchio_regressor(f.robot, q_pin, v_pin, v_r, a_r, BODY, v if water is None else water, change=T)


def water_regressor(f, q: np.ndarray, v: np.ndarray, v_r: np.ndarray, a_r: np.ndarray) -> np.ndarray:
    """``Y`` of the equations relative to the water (``docs/control.md``, with a current ``v_c``):
    ``Y theta = M (a_r - vc_dot) + C(q, w) (v_r - v_c) + D(q, v) (v_r - v_c) + g``, ``w = v - v_c``;
    in still water (or dry) the plain :func:`regressor`."""
    robot = f.robot
    if robot.hydrodynamics is None or not robot.environment.current.any():
        return regressor(f, q, v, v_r, a_r)
    q, v = f.check_q(q), f.check_v(v)
    v_c = f.current_velocity(q)
    w = v - v_c
    return regressor(f, q, w, f.check_v(v_r, "v_r") - v_c, f.check_v(a_r, "a_r") - f.current_acceleration(q, v),
                     water=w)
