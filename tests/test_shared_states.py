"""The formulations in Pinocchio's coordinates are checked at one set of states, and what they compute
alike there is computed once (``search/shared_states.py``): the same verdicts and figures as each
formulation checked alone, which computes everything itself."""

from __future__ import annotations

import numpy as np
import pytest

import vmpin
from vmpin.linksums.engine import LinkKinematics
from vmpin.search.sampling import SearchBox, sample_stack
from vmpin.search.shared_states import SharedStacks, in_pinocchio_coordinates, states_seed

FAMILY = ("body", "newton-euler", "pinocchio")


def test_shared_stacks_compute_once_per_function_and_bits():
    calls = []
    shared = SharedStacks()
    x = np.linspace(0.0, 1.0, 7)

    def make(tag):
        return lambda: calls.append(tag) or np.full(3, float(len(calls)))

    first = shared.get("a", (x,), make("a"))
    assert shared.get("a", (x.copy(),), make("again")) is first          # the same bits: held
    shared.get("b", (x,), make("b"))                                      # another function: computed
    y = x.copy()
    y[3] = np.nextafter(y[3], 2.0)                                        # one bit apart: computed
    shared.get("a", (y,), make("a, y"))
    shared.get("a", (x.reshape(1, 7),), make("a, shape"))                 # another shape: computed
    assert calls == ["a", "b", "a, y", "a, shape"] and len(shared) == 4


def test_the_formulations_in_pinocchio_coordinates_draw_the_same_states():
    robot = vmpin.load("falcon_bravo7_no_ee")
    box = SearchBox.for_robot(robot)
    seeds = {name: states_seed(robot.formulation(name), robot, 3, i) for i, name in enumerate(robot.formulations())}
    assert seeds["body"] == seeds["newton-euler"] == seeds["pinocchio"]
    assert len({tuple(seeds[n]) for n in ("body", "mixed", "inertial", "euler-zyx")}) == 4
    states = {name: sample_stack(robot.formulation(name), robot, box, 16, np.random.default_rng(seeds[name]))[0]
              for name in FAMILY}
    for name in FAMILY[1:]:
        for (q, v), (q0, v0) in zip(states[name], states["body"]):
            assert np.array_equal(q, q0) and np.array_equal(v, v0), name
    # so a check draws them once and gives each a copy of the draw: the same numbers, other arrays
    shared = SharedStacks()
    once = {name: sample_stack(robot.formulation(name), robot, box, 16, np.random.default_rng(seeds[name]),
                               shared=shared) for name in FAMILY}
    assert len(shared) == 2                     # the draw and the robot's M
    for name in FAMILY:
        (states_once, accelerations, _, stack), alone = once[name], sample_stack(
            robot.formulation(name), robot, box, 16, np.random.default_rng(seeds[name]))
        assert stack.f is robot.formulation(name)
        for (q, v), (q0, v0) in zip(states_once, alone[0]):
            assert np.array_equal(q, q0) and np.array_equal(v, v0), name
        assert all(np.array_equal(a, a0) for a, a0 in zip(accelerations, alone[1]))
        if name != "body":
            assert not any(np.shares_memory(v, v0) for (_, v), (_, v0) in zip(states_once, once["body"][0]))
    # one made with other link inertias has another M: its own states
    inertias = robot.formulation("body").link_inertias.copy()
    inertias[-1] *= 2.0
    assert not in_pinocchio_coordinates(robot.formulation("newton-euler", inertias=inertias), robot)
    assert not in_pinocchio_coordinates(robot.formulation("mixed"), robot)


def _figures(report, name):
    """Every figure of a formulation's consistency, skew and boundedness but those drawn from a
    generator of the formulation's place in the check (the restoring check, the pose dependence)."""
    rows = report.formulations[name]
    out = {check: dict(rows.checks[check].to_dict()) for check in ("consistency", "skew", "bounded")}
    out["bounded"].pop("pose_dependence")
    return out


@pytest.mark.parametrize("model", ["falcon_bravo7_no_ee", "bluerov2_heavy_arm4"])
def test_each_formulation_checked_with_the_others_gives_its_figures_alone(model, monkeypatch):
    """The shared stacks stand for what each would compute: newton-euler's (the same link sums as
    body's, bit for bit) and pinocchio's (its own CRBA and C, Pinocchio's RNEA shared) figures in the
    full check are those of each checked alone; the central differences of M at the full stack are
    formed once for body and newton-euler."""
    robot = vmpin.load(model)
    sizes = []
    original = LinkKinematics.inertia_difference_batch
    monkeypatch.setattr(LinkKinematics, "inertia_difference_batch",
                        lambda self, qa, *a, **k: sizes.append(len(qa)) or original(self, qa, *a, **k))
    own = []
    pinocchio = type(robot.formulation("pinocchio"))
    crba_differences = pinocchio.inertia_difference_stack
    monkeypatch.setattr(pinocchio, "inertia_difference_stack",
                        lambda self, qa, *a: own.append(len(qa)) or crba_differences(self, qa, *a))
    full = vmpin.check(robot, list(FAMILY), samples=48, refine=False)
    assert sizes.count(48) == 1 or not vmpin.kernels.ENABLED      # body's; newton-euler's from the shared stacks
    assert own.count(48) == 1                                       # pinocchio's own, from pin.crba
    for name in FAMILY[1:]:
        alone = vmpin.check(robot, [name], samples=48, refine=False)
        a, b = _figures(alone, name), _figures(full, name)
        if name == "newton-euler":
            assert a == b
        else:                        # pin.crba's last bits may depend on what its Data held before
            assert a["skew"]["holds"] == b["skew"]["holds"] and a["bounded"] == b["bounded"]
            assert a["skew"]["max_rel_residual"] == pytest.approx(b["skew"]["max_rel_residual"], rel=1e-6, abs=1e-12)
            assert a["consistency"]["max_rel_error"] == pytest.approx(b["consistency"]["max_rel_error"], abs=1e-13)


def test_the_shared_stacks_are_held_only_while_two_or_more_read_them(monkeypatch):
    """A check of one formulation in Pinocchio's coordinates holds no shared stacks (nothing else would
    read them: its memory is what it was); a check of the three holds them until the last is done."""
    from vmpin.checks import run as check_run

    made, cleared = [], []

    class Counted(SharedStacks):
        def __init__(self):
            super().__init__()
            made.append(self)

        def clear(self):
            cleared.append(len(self))
            super().clear()

    monkeypatch.setattr(check_run, "SharedStacks", Counted)
    robot = vmpin.load("falcon_bravo7_no_ee")
    vmpin.check(robot, ["body", "mixed"], samples=12, refine=False)
    assert made == []
    vmpin.check(robot, ["body", "mixed", "pinocchio", "newton-euler"], samples=12, refine=False)
    # the draw of states, the robot's M, Pinocchio's RNEA, the link sums' and pin.crba's central
    # differences of M
    assert len(made) == 1 and cleared == [5] and len(made[0]) == 0
