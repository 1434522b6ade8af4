"""Certified d1 and d2 (issue 28): the targets, and how the cost grows with the number of joints.

    python benchmarks/certify.py                    # writes benchmarks/results/certify.json
    python benchmarks/certify.py --time-limit 30 --out /tmp/c     # a quick look elsewhere
    python benchmarks/certify.py --box-loss chain_10              # one box's d1 loss, with and without
                                                                  # the projected quadratic spread

Targets (issue 28): a 2-joint arm on a vehicle to 1 % in seconds; bluerov2_heavy_arm4 (4 joints,
added mass) and a 4-6 joint arm to 10 % within 120 s. For each model: ``vmpin.certify`` with the
target gap and time limit, its bounds, the gaps reached, boxes and seconds; and the cost of one
box beside one raw ``pin.crba`` call in the same run (the ratio is what carries over between
machines). Growth with the joints: ``chain_<6+j>`` (``vmpin.bench.robot_set``, j revolute joints
on a vehicle) for j = 1..6 at 10 %: the boxes and seconds to the gap (or the gaps reached at the
time limit), and the cost per box (a batch of 256 boxes: ``2^j`` vertex matrices each, one process).
Each certificate runs on ``--workers`` processes (default 2: the targets' 2 cores); the boxes per
second it reached are in its row, beside the one-process cost per box.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np
import pinocchio as pin

import vmpin
from vmpin.bench.robot_set import chain
from vmpin import certify
from vmpin.certification.eigen_bounds import box_bounds
from vmpin.certification.enclosure import InertiaEnclosure

HERE = Path(__file__).resolve().parent
DATA = HERE.parent / "tests" / "data"
#: (label, source, gap, time limit)
TARGETS = (("2-joint arm on a vehicle (arm2_vehicle)", DATA / "certify" / "arm2_vehicle.urdf", 0.01, 120.0),
           ("bluerov2_heavy_arm4 (4 joints, added mass)", "bluerov2_heavy_arm4", 0.1, 120.0),
           ("bluerov2_heavy_arm4, wrist symmetry broken by 1e-9 (4 coordinates)", "bluerov2_heavy_arm4:asymmetric",
            0.1, 120.0),
           ("rov_arm4 (4 joints, soundness set)", DATA / "soundness" / "rov_arm4.urdf", 0.1, 120.0))
#: the 4-6 joint arms of the targets are chain_10, chain_11, chain_12 of the growth sweep below


def load(source):
    """A model by name or path; ``chain_N`` from the robot set; ``NAME:asymmetric``: its leaf links' rotational
    inertia ``I_yy`` times ``1 + 1e-9``, so that no leaf is exactly symmetric about its axis and every joint
    stays in the box (the second-order enclosure's reach on the full 4-coordinate box of bluerov2_heavy_arm4)."""
    source = str(source)
    if source.startswith("chain_"):
        return chain(int(source.split("_")[1]))
    if source.endswith(":asymmetric"):
        robot = vmpin.load(source.split(":")[0])
        model = robot.model
        for j in range(1, model.njoints):
            if not any(model.parents[k] == j for k in range(1, model.njoints)):
                I = model.inertias[j]
                inertia = I.inertia.copy()
                inertia[1, 1] *= 1 + 1e-9
                model.inertias[j] = pin.Inertia(I.mass, I.lever, inertia)
        return robot
    return vmpin.load(source)


def crba_seconds(robot, repeat: int = 2000) -> float:
    """Median seconds of one raw ``pin.crba`` call (the unit of the ratios)."""
    model, data = robot.model, robot.data
    qs = [pin.randomConfiguration(model, -np.ones(model.nq), np.ones(model.nq)) for _ in range(16)]
    times = []
    for k in range(repeat):
        t = time.perf_counter()
        pin.crba(model, data, qs[k % 16])
        times.append(time.perf_counter() - t)
    return float(np.median(times))


def box_seconds(robot, batch: int = 256) -> float:
    """Seconds per box of the enclosure and its eigenvalue bounds, over one batch of boxes."""
    enclosure = InertiaEnclosure(robot)
    d = len(enclosure.coordinates)
    rng = np.random.default_rng(0)
    centres = enclosure.lo + (enclosure.hi - enclosure.lo) * rng.random((batch, d))
    radii = np.full((batch, d), 0.05)
    best = np.inf
    for _ in range(3):
        t = time.perf_counter()
        box_bounds(enclosure.enclose(centres, radii))
        best = min(best, time.perf_counter() - t)
    return best / batch


def box_loss(source, radii=(0.1, 0.2), boxes: int = 16, samples: int = 232) -> None:
    """Print, per radius, the median over random boxes of ``(sampled min lambda_min - lower_min) /
    sampled min``: what a box's d1 bound loses, with the quadratic part's spread bounded both ways
    (``eigen_bounds.basis_spread`` and ``|W|^T T |W|``) and with the elementwise ``T`` alone."""
    from vmpin.certification import eigen_bounds
    from vmpin.structure import pinocchio_inertia

    robot = load(source)
    enclosure = InertiaEnclosure(robot)
    inertia = pinocchio_inertia(robot)
    d = len(enclosure.coordinates)
    rng = np.random.default_rng(0)
    original = eigen_bounds.basis_spread
    for radius in radii:
        centres = enclosure.lo + (enclosure.hi - enclosure.lo) * rng.random((boxes, d))
        M = enclosure.enclose(centres, np.full((boxes, d), radius))
        lowest = np.array([min(np.linalg.eigvalsh(inertia(enclosure.configuration(c + radius * u)))[0]
                               for u in np.concatenate([rng.choice([-1.0, 1.0], (32, d)),
                                                        rng.uniform(-1, 1, (samples - 32, d))]))
                           for c in centres])
        both = box_bounds(M).lower_min
        try:
            eigen_bounds.basis_spread = lambda form, W: np.full(W.shape, np.inf)
            elementwise = box_bounds(M).lower_min
        finally:
            eigen_bounds.basis_spread = original
        print(f"{robot.name} radius {radius:g}: median d1 loss of {boxes} boxes: {np.median((lowest - both) / lowest):.3g} "
              f"(projected and elementwise), {np.median((lowest - elementwise) / lowest):.3g} (elementwise alone)")


def split_gain(source, radius: float = 0.25, boxes: int = 8) -> None:
    """Print, for random boxes of ``radius``, the d1 bound after halving each coordinate alone (the
    worse of the two halves) and the order ``branch_and_bound._scores`` ranks the coordinates in:
    whether the split rule halves the coordinates that gain most."""
    from vmpin.certification.branch_and_bound import _scores

    robot = load(source)
    enclosure = InertiaEnclosure(robot)
    d = len(enclosure.coordinates)
    rng = np.random.default_rng(0)
    centres = enclosure.lo + (enclosure.hi - enclosure.lo) * rng.random((boxes, d))
    print(f"{robot.name}, radius {radius:g}: coordinates {[c.name for c in enclosure.coordinates]}")
    hits = 0
    for c in np.clip(centres, enclosure.lo + radius, enclosure.hi - radius):
        M = enclosure.enclose(c[None], np.full((1, d), radius))
        whole = box_bounds(M).lower_min[0]
        halves = []
        for k in range(d):
            R = np.full((2, d), radius)
            R[:, k] = radius / 2
            C = np.stack([c, c])
            C[0, k] -= radius / 2
            C[1, k] += radius / 2
            halves.append(float(box_bounds(enclosure.enclose(C, R)).lower_min.min()))
        gain = np.argsort(halves)[::-1]
        ranked = np.argsort(-_scores(M, np.ones(d))[0])
        hits += set(gain[:2]) == set(ranked[:2])
        print(f"  whole {whole:.4g}; halving each: {', '.join(f'{h:.4g}' for h in halves)}; best first {gain.tolist()}, "
              f"scores rank {ranked.tolist()}")
    print(f"  the two best halvings ranked first by the scores in {hits} of {boxes} boxes")


def loss_parts(source, radii=(0.2, 0.25, 0.3), boxes: int = 8, samples: int = 100) -> None:
    """Print, per radius, the median over random boxes of a box's d1 loss ``1 - lower_min / (sampled
    min lambda_min)`` with the remainder ``E`` as enclosed, a quarter of it and none (the quadratic
    part's interval kept: what the eigenvalue step loses to each; the last two are not bounds), and how
    much of ``E`` Pinocchio's M uses: ``|M - (M0 + M_k delta_k + H_kl delta_k delta_l)| / E`` over vertices
    and random points of the boxes (median and largest over the entries with ``E`` above 1e-3 of its
    largest)."""
    from vmpin.certification.taylor import Form
    from vmpin.structure import pinocchio_inertia

    robot = load(source)
    enclosure = InertiaEnclosure(robot)
    inertia = pinocchio_inertia(robot)
    d = len(enclosure.coordinates)
    rng = np.random.default_rng(0)
    for radius in radii:
        centres = np.clip(enclosure.lo + (enclosure.hi - enclosure.lo) * rng.random((boxes, d)),
                          enclosure.lo + radius, enclosure.hi - radius)
        M = enclosure.enclose(centres, np.full((boxes, d), radius))
        lowest, used = [], []
        for b, c in enumerate(centres):
            steps = radius * np.concatenate([rng.choice([-1.0, 1.0], (samples // 2, d)),
                                             rng.uniform(-1, 1, (samples - samples // 2, d))])
            values = [inertia(enclosure.configuration(c + delta)) for delta in steps]
            lowest.append(min(np.linalg.eigvalsh(v)[0] for v in values))
            residual = np.max([np.abs(v - M.c[b] - np.einsum("k,kij->ij", delta, M.g[b])
                                      - np.einsum("k,l,klij->ij", delta, delta, M.h[b]))
                               for v, delta in zip(values, steps)], axis=0)
            big = M.e[b] > 1e-3 * M.e[b].max()
            used.extend((residual[big] / M.e[b][big]).tolist())
        lowest = np.array(lowest)
        loss = [np.median(1 - box_bounds(Form(M.c, M.g, M.h, f * M.e, M.r)).lower_min / lowest) for f in (1.0, 0.25, 0.0)]
        print(f"{robot.name} radius {radius:g}: median d1 loss of {boxes} boxes {loss[0]:.3g} (E as enclosed), "
              f"{loss[1]:.3g} (E / 4), {loss[2]:.3g} (E = 0); Pinocchio's M uses {np.median(used):.2f} of E "
              f"(median entry), {np.max(used):.2f} (largest)")


def row(label: str, robot, gap: float, limit: float, workers: int = 1) -> dict:
    load_before = os.getloadavg()
    c = certify(robot, gap=gap, time_limit=limit, workers=workers)
    load_after = os.getloadavg()
    per_box, crba = box_seconds(robot), crba_seconds(robot)
    out = {"label": label, "model": robot.name, "joints": len(InertiaEnclosure(robot).coordinates), "nv": robot.nv,
           "invariant": c.invariant, "load_average_1min": [load_before[0], load_after[0]], "workers": workers,
           "target_gap": gap, "time_limit_s": limit, **{k: getattr(c, k) for k in (
               "certified", "d1_lower", "d1_upper", "d2_lower", "d2_upper", "d1_gap", "d2_gap", "boxes", "seconds",
               "reason")},
           "seconds_per_box": per_box, "crba_seconds": crba, "box_over_crba": per_box / crba,
           "boxes_per_second": c.boxes / c.seconds if c.seconds > 0 else None}
    for key in ("d1_gap", "d2_gap"):
        if out[key] is not None and not np.isfinite(out[key]):
            out[key] = None
    print(f"{label}: {'certified' if c.certified else 'NOT certified'} d1 [{c.d1_lower:.4g}, {c.d1_upper:.4g}] "
          f"d2 [{c.d2_lower:.4g}, {c.d2_upper:.4g}] gaps {out['d1_gap']}, {out['d2_gap']}; {c.boxes} boxes "
          f"{c.seconds:.1f} s; one box = {out['box_over_crba']:.0f} crba", flush=True)
    return out


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--time-limit", type=float, default=None, help="override every time limit (s)")
    parser.add_argument("--joints", type=int, default=6, help="largest chain of the growth sweep")
    parser.add_argument("--workers", type=int, default=2, help="processes per certificate (default 2: the target's 2 cores)")
    parser.add_argument("--out", type=Path, default=HERE / "results", help="directory of certify.json")
    parser.add_argument("--box-loss", metavar="MODEL", help="only print one box's d1 loss on MODEL (box_loss)")
    parser.add_argument("--loss-parts", metavar="MODEL", help="only print what a box's d1 bound loses to E (loss_parts)")
    parser.add_argument("--split-gain", metavar="MODEL", help="only print what halving each coordinate gains (split_gain)")
    args = parser.parse_args(argv)
    if args.loss_parts:
        loss_parts(DATA / "soundness" / "rov_arm4.urdf" if args.loss_parts == "rov_arm4" else args.loss_parts)
        return 0
    if args.split_gain:
        split_gain(DATA / "soundness" / "rov_arm4.urdf" if args.split_gain == "rov_arm4" else args.split_gain)
        return 0
    if args.box_loss:
        box_loss(args.box_loss)
        return 0
    began = time.time()
    load_before = os.getloadavg()
    targets = [row(label, load(src), gap, args.time_limit or limit, args.workers) for label, src, gap, limit in TARGETS]
    growth = [row(f"chain_{6 + j}", chain(6 + j), 0.1, args.time_limit or 120.0, args.workers)
              for j in range(1, args.joints + 1)]
    doc = {"command": "python benchmarks/certify.py " + " ".join(argv if argv is not None else sys.argv[1:]),
           "started_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime(began)), "cores": os.cpu_count(),
           "workers": args.workers,
           "load_average_start": load_before, "load_average_end": os.getloadavg(),
           "targets": targets, "growth_with_joints": growth}
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "certify.json").write_text(json.dumps(doc, indent=1, allow_nan=False) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
