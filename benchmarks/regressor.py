"""The regressor's cost beside Pinocchio's: ``formulation.regressor(q, v, v, a)`` against
``pin.computeJointTorqueRegressor(model, data, q, v, a)`` on the same states, interleaved.

    python benchmarks/regressor.py [--repeat 200]

Prints the median microseconds per call of each and their ratio, per formulation, for
falcon_bravo7_no_ee (nv 12) and talos (nv 38) dry, and bluerov2_heavy_arm4 (nv 10) in water,
whose regressor also has the fluid's 154 columns (Pinocchio's has only the rigid bodies'; it is
timed on the same model as the yardstick); the machine may be shared (load average printed).
With ``VMPIN_NO_NUMBA=1`` the numpy route is timed.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np
import pinocchio as pin

import vmpin


def median_us(call, states, repeat: int) -> float:
    times = []
    for k in range(repeat):
        state = states[k % len(states)]
        start = time.perf_counter_ns()
        call(*state)
        times.append(time.perf_counter_ns() - start)
    return float(np.median(times)) / 1e3


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=200)
    args = parser.parse_args()
    print(f"load average {os.getloadavg()[0]:.2f}")
    for name, wet in (("falcon_bravo7_no_ee", False), ("talos", False), ("bluerov2_heavy_arm4", True)):
        robot = vmpin.load(name, hydrodynamics=wet)
        model, data = robot.model, robot.model.createData()
        rng = np.random.default_rng(0)
        states = [(*robot.random_state(rng), rng.normal(size=model.nv)) for _ in range(20)]
        for formulation in ("body", "pinocchio", "newton-euler", "euler-zyx", "mixed", "inertial"):
            f = robot.formulation(formulation)
            mine = [(*f.from_pinocchio(q, v), a) for q, v, a in states]
            ours = median_us(lambda q, v, a: f.regressor(q, v, v, a), mine, args.repeat)
            theirs = median_us(lambda q, v, a: pin.computeJointTorqueRegressor(model, data, q, v, a), states,
                               args.repeat)
            print(f"{name}{' wet' if wet else ''} (nv {robot.nv}, p {len(robot.parameters())}) {formulation}: regressor {ours:.1f} us, "
                  f"computeJointTorqueRegressor {theirs:.1f} us, ratio {ours / theirs:.1f}x")


if __name__ == "__main__":
    main()
