"""Simulation steps per second for each formulation, beside MuJoCo's ``mj_step`` (RK4 and Euler)
on the same model file and a loop of Pinocchio's ``aba`` + ``integrate``, and the controllers'
per-call cost beside ``pin.rnea``; ratios from one interleaved run (every candidate once per round,
medians over rounds), the machine's load recorded before and after.

    python benchmarks/sim_bench.py [MODEL ...]     # writes benchmarks/results/sim_bench.{json,md}

Candidates, all torque-free with gravity off from the same seeded state (dt = 2 ms), on the
rigid body in vacuum (``hydrodynamics=False``, ``model.gravity.setZero()``):

- ``vmpin.simulate`` (rk4 and semi-implicit Euler) in each formulation, end to end as a user
  runs it (a fresh call per round: set-up, the guarded solve, the step-error estimate, the
  per-step record with sigma_min and cond of M and the Pinocchio state). Body, newton-euler and
  euler-zyx rk4 take the compiled stepping loop here (``simulation/compiled_run.py``: gravity off,
  dry, no force); the others the Python loop. The trajectory's ``sigma_min``, ``cond`` and
  ``scaled_cond`` are computed when first read: the row "sigma_min/cond read" reads them;
- ``aba + integrate``: a Python loop of ``pin.aba`` and ``pin.integrate`` (semi-implicit Euler);
- ``aba RKMK4``: vmpin's reference run (four ``aba``, ``dIntegrate`` solves, per step);
- MuJoCo ``mj_step`` with ``mjINT_RK4`` and ``mjINT_EULER``. An MJCF model (``ball_wrist_rov``)
  is compiled by MuJoCo from the very file vmpin loads (``MjSpec.from_file``, gravity 0); a URDF
  one is read by MuJoCo's own parser (``MjSpec.from_string``, visuals and collisions stripped, a
  free joint added to the root body, gravity 0). The state is mapped joint by joint (free joint
  ``(p, w x y z)`` with the world-frame linear velocity, ball joints ``w x y z``).

Controllers (per call, cycling through 8 states near the run's initial state, so that no call
meets a cache of the call before): ``pin.rnea``, the ``torque`` of PD+gravity, Slotine-Li and
adaptive Slotine-Li (all on body: the compiled law, ``vmpin/control/compiled_law.py``), and
Slotine-Li's ``record`` (the Python path).

Reported, never asserted (tests never assert times).
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import pinocchio as pin

import vmpin
from vmpin.bench.machine import machine
from vmpin.control import AdaptiveSlotineLi, PDGravity, SlotineLi, screw_motion
from vmpin.simulation import reference_run, simulate
from vmpin.state import base_rotation

RESULTS = Path(__file__).resolve().parent / "results"
DT = 0.002


def mujoco_model(robot: vmpin.Robot):
    """MuJoCo's model of the robot's own file: an MJCF compiled as it is, a URDF through MuJoCo's parser
    (visuals stripped, a free joint on the root body); gravity 0, dt = DT."""
    import mujoco

    if robot.path is not None and robot.path.suffix.lower() == ".xml":
        spec = mujoco.MjSpec.from_file(str(robot.path))
    else:
        from vmpin.bench.peers.common import urdf_text

        spec = mujoco.MjSpec.from_string(urdf_text(robot))
        spec.worldbody.first_body().add_freejoint()
    m = spec.compile()
    m.opt.gravity[:] = 0.0
    m.opt.timestep = DT
    return m


def mujoco_state(robot: vmpin.Robot, m, q: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """MuJoCo's ``(qpos, qvel)`` of a Pinocchio state: joints matched by name, the free joint
    (Pinocchio's joint 1) to MuJoCo's free joint."""
    import mujoco

    model = robot.model
    qpos, qvel = np.zeros(m.nq), np.zeros(m.nv)
    free = [j for j in range(m.njnt) if m.jnt_type[j] == mujoco.mjtJoint.mjJNT_FREE]
    for j in range(1, model.njoints):
        joint = model.joints[j]
        iq, iv = joint.idx_q, joint.idx_v
        kind = joint.shortname()
        mj = free[0] if kind == "JointModelFreeFlyer" else mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_JOINT,
                                                                             model.names[j])
        if mj < 0:
            raise ValueError(f"joint '{model.names[j]}' is not in MuJoCo's model")
        aq, av = m.jnt_qposadr[mj], m.jnt_dofadr[mj]
        if kind == "JointModelFreeFlyer":
            qpos[aq:aq + 3] = q[iq:iq + 3]
            qpos[aq + 3:aq + 7] = [q[iq + 6], q[iq + 3], q[iq + 4], q[iq + 5]]
            qvel[av:av + 3] = base_rotation(q) @ v[iv:iv + 3]
            qvel[av + 3:av + 6] = v[iv + 3:iv + 6]
        elif kind == "JointModelSpherical":
            qpos[aq:aq + 4] = [q[iq + 3], q[iq], q[iq + 1], q[iq + 2]]
            qvel[av:av + 3] = v[iv:iv + 3]
        elif joint.nq == 2:                                  # continuous: (cos, sin)
            qpos[aq] = np.arctan2(q[iq + 1], q[iq])
            qvel[av] = v[iv]
        else:
            qpos[aq], qvel[av] = q[iq], v[iv]
    return qpos, qvel


def mujoco_stepper(robot: vmpin.Robot, q: np.ndarray, v: np.ndarray, integrator: str):
    import mujoco

    m = mujoco_model(robot)
    m.opt.integrator = getattr(mujoco.mjtIntegrator, integrator)
    d = mujoco.MjData(m)
    qpos, qvel = mujoco_state(robot, m, q, v)

    def run(n: int) -> None:
        d.qpos[:], d.qvel[:] = qpos, qvel
        for _ in range(n):
            mujoco.mj_step(m, d)

    return run


def aba_loop(robot: vmpin.Robot, q0: np.ndarray, v0: np.ndarray):
    model = robot.model.copy()
    data = model.createData()
    zero = np.zeros(model.nv)

    def run(n: int) -> None:
        q, v = q0.copy(), v0.copy()
        for _ in range(n):
            v = v + DT * pin.aba(model, data, q, v, zero)
            q = pin.integrate(model, q, DT * v)

    return run


def candidates(robot: vmpin.Robot, q0: np.ndarray, v0: np.ndarray) -> dict:
    out = {}
    for name in robot.formulations():
        f = robot.formulation(name)
        qf, vf = f.from_pinocchio(q0, v0)
        out[f"vmpin {name} rk4"] = (lambda n, f=f, qf=qf, vf=vf: simulate(robot, f, qf, vf, n * DT, DT))
    body = robot.formulation("body")
    out["vmpin body rk4, sigma_min/cond read"] = lambda n: simulate(robot, body, q0, v0, n * DT, DT).cond
    out["vmpin body semi-implicit-euler"] = lambda n: simulate(robot, body, q0, v0, n * DT, DT,
                                                               integrator="semi-implicit-euler")
    out["aba + integrate (Euler)"] = aba_loop(robot, q0, v0)
    out["aba RKMK4 (vmpin reference)"] = lambda n: reference_run(robot, q0, v0, n * DT, DT)
    try:
        out["MuJoCo mj_step RK4"] = mujoco_stepper(robot, q0, v0, "mjINT_RK4")
        out["MuJoCo mj_step Euler"] = mujoco_stepper(robot, q0, v0, "mjINT_EULER")
    except (ImportError, ValueError, KeyError) as exc:
        print(f"{robot.name}: no MuJoCo ({exc})", file=sys.stderr)
    return out


def per_call(fn, calls: int) -> float:
    start = time.perf_counter()
    for _ in range(calls):
        fn()
    return (time.perf_counter() - start) / calls


def controller_costs(robot: vmpin.Robot, q: np.ndarray, v: np.ndarray, rounds: int) -> dict:
    """Per-call cost of each controller call, cycling through 8 states and times near the run's
    initial state (a call at the state of the call before would measure a law's cache: the
    adaptive law keeps the last state's regressor, the desired motions the last 4 times)."""
    model = robot.model.copy()
    data = model.createData()
    zero = np.zeros(robot.nv)
    rng = np.random.default_rng(1)
    states = [(0.1 + 0.013 * k, pin.integrate(model, q, 0.01 * rng.normal(size=robot.nv)),
               v + 0.01 * rng.normal(size=robot.nv)) for k in range(8)]
    slotine = SlotineLi(robot, "body", screw_motion(robot), rate=5.0)
    adaptive = AdaptiveSlotineLi(robot, "body", screw_motion(robot), rate=5.0)
    pd = PDGravity(robot, "body", pin.neutral(robot.model))
    laws = {"pin.rnea": lambda t, q, v: pin.rnea(model, data, q, v, zero),
            "pd-gravity torque": pd.torque, "slotine-li torque": slotine.torque,
            "adaptive slotine-li torque": adaptive.torque, "slotine-li record": slotine.record}
    times = {k: [] for k in laws}
    for _ in range(rounds):
        for k, law in laws.items():
            times[k].append(per_call(lambda law=law: [law(*s) for s in states], 25) / len(states))
    base = statistics.median(times["pin.rnea"])
    return {k: {"median_us": 1e6 * statistics.median(t), "ratio_to_rnea": statistics.median(t) / base}
            for k, t in times.items()}


def bench_model(name: str, steps: int, rounds: int) -> dict:
    robot = vmpin.load(name, hydrodynamics=False)       # the same physics for every candidate:
    robot.model.gravity.setZero()                       # a rigid body in vacuum, gravity off
    rng = np.random.default_rng(0)
    q0 = robot.state_space.random_configuration(rng)
    q0[:3] = 0.0
    q0 = vmpin.state.with_base_rpy(q0, 0.3, -0.2, 0.5)
    v0 = 0.5 * rng.normal(size=robot.nv)
    runs = candidates(robot, q0, v0)
    load_before = machine()["load_average"]
    for fn in runs.values():
        fn(5)                                               # warm up (numba, caches)
    times = {k: [] for k in runs}
    for _ in range(rounds):                                 # interleaved: every candidate per round
        for k, fn in runs.items():
            start = time.perf_counter()
            fn(steps)
            times[k].append((time.perf_counter() - start) / steps)
    base = statistics.median(times["aba + integrate (Euler)"])
    mj = statistics.median(times["MuJoCo mj_step RK4"]) if "MuJoCo mj_step RK4" in times else None
    rows = {k: {"us_per_step": 1e6 * statistics.median(t), "steps_per_second": 1 / statistics.median(t),
                "ratio_to_aba_loop": statistics.median(t) / base,
                "ratio_to_mujoco_rk4": None if mj is None else statistics.median(t) / mj}
            for k, t in times.items()}
    controllers = controller_costs(robot, q0, v0, rounds)
    return {"model": name, "file": None if robot.path is None else robot.path.name, "nv": robot.nv, "steps": steps,
            "rounds": rounds, "dt": DT, "load_average_before": load_before,
            "load_average_after": machine()["load_average"], "simulation": rows, "controller": controllers}


def table(doc: dict) -> str:
    lines = [f"Simulation, dt = {DT * 1e3:g} ms, torque-free, gravity off; medians of {doc['rounds']} interleaved "
             f"rounds of {doc['steps']} steps ({doc['machine']['cpu']}, {doc['machine']['cores']} cores, load "
             f"{doc['machine']['load_average']} at the start, {doc['machine_after']['load_average']} at the end; "
             f"commit {doc['machine']['vmpin_commit']}, {doc['machine']['backend']}). `{doc['command']}`", ""]
    for m in doc["models"]:
        lines += [f"### {m['model']} (nv {m['nv']}, {m['file']}; load {m['load_average_before']} before, "
                  f"{m['load_average_after']} after)", "",
                  "| candidate | us / step | steps / s | x aba loop | x mj_step RK4 |", "| --- | ---: | ---: | ---: | ---: |"]
        for k, r in m["simulation"].items():
            mj = "" if r["ratio_to_mujoco_rk4"] is None else f"{r['ratio_to_mujoco_rk4']:.1f}"
            lines.append(f"| {k} | {r['us_per_step']:.1f} | {r['steps_per_second']:,.0f} | "
                         f"{r['ratio_to_aba_loop']:.1f} | {mj} |")
        sim = m["simulation"]
        if "MuJoCo mj_step RK4" in sim:
            body, euler = sim["vmpin body rk4"]["us_per_step"], sim["vmpin euler-zyx rk4"]["us_per_step"]
            lines += ["", f"Targets of issue 26 item 3: body rk4 {sim['vmpin body rk4']['ratio_to_mujoco_rk4']:.2f}x "
                          f"MuJoCo's RK4 (<= 3), euler-zyx {euler / body:.2f}x body (<= 1.3)."]
        lines += ["", "| controller call | us | x pin.rnea |", "| --- | ---: | ---: |"]
        for k, r in m["controller"].items():
            lines.append(f"| {k} | {r['median_us']:.1f} | {r['ratio_to_rnea']:.1f} |")
        lines.append("")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("models", nargs="*", default=["ball_wrist_rov", "falcon_bravo7_no_ee", "talos"])
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--out", type=Path, default=RESULTS)
    args = parser.parse_args(argv)
    doc = {"command": "python benchmarks/sim_bench.py " + " ".join(sys.argv[1:] if argv is None else argv),
           "machine": machine(), "steps": args.steps, "rounds": args.rounds,
           "models": [bench_model(name, args.steps, args.rounds) for name in args.models]}
    args.out.mkdir(parents=True, exist_ok=True)
    doc["machine_after"] = machine()
    (args.out / "sim_bench.json").write_text(json.dumps(doc, indent=1) + "\n")
    (args.out / "sim_bench.md").write_text(table(doc) + "\n")
    print(table(doc))


if __name__ == "__main__":
    main()
