"""Fuzzing: mutated URDFs either load with a symmetric positive definite M or
raise a VmpinError; never another exception, never a crash or a hang.

Good seeds (tests/data/good/ and example-robot-data's borinot and hextilt with
their meshes stripped) are mutated by hypothesis: delete an element or an
attribute, replace a number by NaN/inf/negative/huge/garbage text, duplicate or
rename an element, change a joint type, swap a joint's ends, move an element,
then maybe prefix an XML declaration, BOM or DOCTYPE, truncate the bytes or
splice in junk bytes. Loaded mutants must also keep the file's total mass
and (with nothing locked) its number of DoF: urdfdom drops unreadable
elements silently, and these two oracles catch it.

Each mutant is loaded by ``vmpin.load(path, massless=...)`` (``"error"`` or
``"lock"``) in ONE long-lived worker subprocess, because Pinocchio's C++
parser could take the interpreter down. The worker reads JSON requests on
stdin and answers JSON lines; if it dies or hangs the example fails, naming
the mutant, and a fresh worker serves the next one. Examples:
``VMPIN_FUZZ_EXAMPLES`` (default 500).
"""

from __future__ import annotations

import copy
import json
import os
import select
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st

from vmpin.structure import SINGULAR_TOL  # the loader's threshold of singularity (issue 10)

REPO = Path(__file__).resolve().parent.parent
GOOD = Path(__file__).parent / "data" / "good"
EXAMPLES = int(os.environ.get("VMPIN_FUZZ_EXAMPLES", 500))
TIMEOUT_S = 60.0  # per mutant; a load takes milliseconds

#: Replacement numbers and garbage for attribute values.
NASTY = ["nan", "NaN", "inf", "-inf", "Infinity", "-1", "-0", "0", "1e-300", "1e12", "-1e300",
         "1e400", "1e9", "abc", "", " ", " 2 ", "0x1F", "1,5", "${x}", "1 2", "1 2 3 4", "\t1",
         "\n", "1e", "--1", ".", "+"]
JOINT_TYPES = ["revolute", "continuous", "prismatic", "fixed", "floating", "planar",
               "hinge", "", "REVOLUTE", "spherical"]
DECLARATIONS = ['<?xml version="1.0"?>\n', '<?xml version="1.0" encoding="utf-8"?>',
                '<?xml version="1.0" encoding="UTF-16"?>', '<?xml version="1.0" encoding="foo"?>',
                '<?xml version="1.0" encoding="latin-1"?>', '<?xml version="2.0"?>', "\ufeff",
                '<!DOCTYPE robot [<!ENTITY a "b">]>', "<!-- <!DOCTYPE x> -->", "<?pi x?>"]
NAMES = ["", "ghost", "a b", "root_joint", "universe", "\u00fcn\u00efc\u00f8de", "x" * 300]

# --------------------------------------------------------------------------
# the worker (runs in the subprocess: `python test_fuzz_urdf.py --worker`)


def _worker() -> None:
    """Serve load requests until stdin closes. One JSON line per request."""
    import traceback
    import warnings

    protocol = os.fdopen(os.dup(1), "w")
    os.dup2(2, 1)  # anything printed by C++ or Python goes to stderr, not the protocol
    warnings.simplefilter("ignore")

    import numpy as np
    import pinocchio as pin

    import vmpin
    from vmpin.errors import VmpinError

    for line in sys.stdin:
        request = json.loads(line)
        try:
            robot = vmpin.load(request["path"], massless=request["massless"])
            model = robot.model
            rng = np.random.default_rng(1)
            q = pin.integrate(model, pin.neutral(model), rng.standard_normal(model.nv))
            mass_matrix = np.array(pin.crba(model, model.createData(), q))
            eig = np.linalg.eigvalsh((mass_matrix + mass_matrix.T) / 2) if model.nv else [0.0]
            # singularity as the loader judges it (issue 10): the Jacobi-scaled D^-1/2 M D^-1/2
            d = np.sqrt(np.abs(np.diagonal(mass_matrix)))
            scaled = mass_matrix / np.outer(d, d) if model.nv and np.all(d > 0) else np.zeros((1, 1))
            scaled_eig = np.linalg.eigvalsh((scaled + scaled.T) / 2)
            answer = {"status": "loaded", "nv": model.nv,
                      "free_flyer": model.njoints > 1
                      and model.joints[1].shortname() == "JointModelFreeFlyer",
                      "finite": bool(np.all(np.isfinite(mass_matrix))),
                      "asymmetry": float(np.max(np.abs(mass_matrix - mass_matrix.T), initial=0.0)),
                      "min_eig": float(eig[0]), "max_eig": float(eig[-1]),
                      "scaled_min_eig": float(scaled_eig[0]),
                      "mass": float(sum(model.inertias[j].mass for j in range(1, model.njoints)))}
        except VmpinError as exc:
            answer = {"status": "refused", "error": type(exc).__name__, "message": str(exc)}
        except BaseException as exc:  # noqa: BLE001 - reporting it is the point
            answer = {"status": "other", "error": type(exc).__name__, "message": str(exc),
                      "traceback": traceback.format_exc()}
        protocol.write(json.dumps(answer) + "\n")
        protocol.flush()


if __name__ == "__main__" and sys.argv[1:] == ["--worker"]:
    _worker()
    sys.exit(0)


class Worker:
    """The long-lived loader subprocess; restarted after a death or a hang."""

    def __init__(self) -> None:
        self.proc: subprocess.Popen | None = None
        self.log = tempfile.TemporaryFile()
        self.deaths = 0

    def _start(self) -> subprocess.Popen:
        env = dict(os.environ, PYTHONPATH=os.pathsep.join(
            [str(REPO / "src")] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]))
        self.log.seek(0)
        self.log.truncate()
        return subprocess.Popen([sys.executable, __file__, "--worker"], stdin=subprocess.PIPE,
                                stdout=subprocess.PIPE, stderr=self.log, env=env, text=True,
                                bufsize=1)

    def load(self, path: Path, massless: str) -> dict:
        """The worker's answer, or {"status": "died"/"hung", ...}."""
        if self.proc is None or self.proc.poll() is not None:
            self.proc = self._start()
        assert self.proc.stdin is not None and self.proc.stdout is not None
        try:
            self.proc.stdin.write(json.dumps({"path": str(path), "massless": massless}) + "\n")
            self.proc.stdin.flush()
        except BrokenPipeError:
            pass
        ready, _, _ = select.select([self.proc.stdout], [], [], TIMEOUT_S)
        line = self.proc.stdout.readline() if ready else ""
        if line:
            return json.loads(line)
        hung = self.proc.poll() is None
        if hung:
            self.proc.kill()
        code = self.proc.wait()
        self.log.seek(0)
        tail = self.log.read()[-2000:].decode("utf-8", "replace")
        self.deaths += 1
        self.proc = None
        return {"status": "hung" if hung else "died", "returncode": code, "stderr": tail}

    def close(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            assert self.proc.stdin is not None
            self.proc.stdin.close()
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        self.log.close()


# --------------------------------------------------------------------------
# seeds and mutations


def _stripped(path: str) -> bytes:
    """A URDF without <visual>/<collision> (meshes are not the point here)."""
    root = ET.parse(path).getroot()
    for link in root.iter("link"):
        for shape in link.findall("visual") + link.findall("collision"):
            link.remove(shape)
    return ET.tostring(root, encoding="utf-8")


def _seeds() -> dict[str, bytes]:
    seeds = {p.name: p.read_bytes() for p in sorted(GOOD.glob("*.urdf"))}
    from example_robot_data import ROBOTS, getModelPath

    for name in ("borinot", "hextilt"):
        loader = ROBOTS[name]
        rel = os.path.join(loader.path, loader.urdf_subpath, loader.urdf_filename)
        seeds[f"{name}.urdf"] = _stripped(os.path.join(getModelPath(rel), rel))
    return seeds


SEEDS = _seeds()
OPS = ["delete_element", "delete_attribute", "set_number", "duplicate", "rename", "joint_type",
       "swap_ends", "move_element"]
_text = st.text(st.characters(blacklist_categories=("Cs",)), max_size=6)


@st.composite
def mutants(draw) -> tuple[str, list[str], bytes]:
    """(seed name, what was done, mutant bytes)."""
    seed = draw(st.sampled_from(sorted(SEEDS)))
    root = ET.fromstring(SEEDS[seed])
    done: list[str] = []
    for _ in range(draw(st.integers(1, 3))):
        elements = list(root.iter())
        parents = {child: parent for parent in elements for child in parent}
        target = elements[draw(st.integers(0, len(elements) - 1))]
        op = draw(st.sampled_from(OPS))
        where = f"<{target.tag} name={target.get('name')!r}>"
        if op == "delete_element" and target in parents:
            parents[target].remove(target)
        elif op == "delete_attribute" and target.attrib:
            key = draw(st.sampled_from(sorted(target.attrib)))
            del target.attrib[key]
            where += f" @{key}"
        elif op == "set_number" and target.attrib:
            key = draw(st.sampled_from(sorted(target.attrib)))
            tokens = target.get(key, "").split(" ") or [""]
            i = draw(st.integers(0, len(tokens) - 1))
            tokens[i] = draw(st.sampled_from(NASTY) | st.floats().map(repr) | _text)
            target.set(key, " ".join(tokens))
            where += f" @{key}={target.get(key)!r}"
        elif op == "duplicate" and target in parents:
            parent = parents[target]
            parent.insert(list(parent).index(target) + 1, copy.deepcopy(target))
        elif op == "rename":
            links = [e.get("name", "") for e in root.iter("link")]
            key = "link" if "link" in target.attrib else "name"
            target.set(key, draw(st.sampled_from(links + NAMES) | _text))
            where += f" @{key}={target.get(key)!r}"
        elif op == "joint_type" and root.findall("joint"):
            joint = draw(st.sampled_from(root.findall("joint")))
            joint.set("type", draw(st.sampled_from(JOINT_TYPES)))
            where = f"<joint name={joint.get('name')!r}> type={joint.get('type')!r}"
        elif op == "swap_ends" and root.findall("joint"):
            joint = draw(st.sampled_from(root.findall("joint")))
            parent, child = joint.find("parent"), joint.find("child")
            if parent is not None and child is not None:
                p, c = parent.get("link"), child.get("link")
                parent.set("link", c or "")
                child.set("link", p or "")
            where = f"<joint name={joint.get('name')!r}>"
        elif op == "move_element" and target in parents:
            destination = elements[draw(st.integers(0, len(elements) - 1))]
            if destination is not target and target not in list(destination.iter()):
                parents[target].remove(target)
                destination.append(target)
                where += f" -> <{destination.tag}>"
        else:
            continue
        done.append(f"{op} {where}")
    data = ET.tostring(root, encoding="utf-8")
    if draw(st.integers(0, 9)) == 0:
        head = draw(st.sampled_from(DECLARATIONS))
        data = head.encode() + data
        done.append(f"prefix {head!r}")
    cut = draw(st.sampled_from(["none", "none", "truncate", "splice"]))
    if cut == "truncate":
        at = draw(st.integers(0, len(data)))
        data = data[:at]
        done.append(f"truncate at byte {at}")
    elif cut == "splice":
        at = draw(st.integers(0, len(data)))
        junk = draw(st.binary(min_size=1, max_size=8))
        data = data[:at] + junk + data[at:]
        done.append(f"splice {junk!r} at byte {at}")
    return seed, done, data


# --------------------------------------------------------------------------
# the test

#: ``vmpin.load(massless=...)`` modes fuzzed: "error" (a singular M is a
#: SingularInertia, the contract of issue 7) and "lock" (massless joints are
#: locked; the rest must be regular). "warn", the loader's default, returns
#: singular models by design, so it cannot satisfy the property.
MASSLESS_MODES = ["error", "lock"]


@pytest.fixture(scope="module")
def worker():
    w = Worker()
    yield w
    w.close()


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    return tmp_path_factory.mktemp("fuzz")


def test_seeds_load(worker, workdir):
    """Unmutated seeds load: the property below is not vacuous."""
    for name, data in SEEDS.items():
        path = workdir / name
        path.write_bytes(data)
        answer = worker.load(path, "error")
        assert answer["status"] == "loaded", answer


@settings(max_examples=EXAMPLES, deadline=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(mutant=mutants(), massless=st.sampled_from(MASSLESS_MODES))
def test_mutant_loads_or_is_refused_cleanly(worker, workdir, mutant, massless):
    seed, done, data = mutant
    path = workdir / "mutant.urdf"
    path.write_bytes(data)
    answer = worker.load(path, massless)

    def why() -> str:  # evaluated only when an assertion fails
        return (f"seed {seed}, massless={massless}, mutations {done}; mutant kept at "
                f"{_keep(workdir, data)}; answer {answer}")

    status = answer["status"]
    by_parser = " (by Pinocchio's parser)" if "parser refused" in answer.get("message", "") else ""
    event(f"{status}: {answer.get('error', '')}{by_parser}")  # --hypothesis-show-statistics
    assert status in ("loaded", "refused"), why()
    if status == "refused":
        assert "\n" not in answer["message"], why()
        assert path.name in answer["message"], why()
        return
    assert answer["free_flyer"] and answer["nv"] >= 6, why()
    assert answer["finite"], why()
    scale = answer["max_eig"]
    assert answer["asymmetry"] <= 1e-12 * scale, why()
    assert answer["min_eig"] > 0 and answer["scaled_min_eig"] > SINGULAR_TOL, why()
    # oracle for silently dropped elements: Pinocchio's total mass is the file's
    expected = _file_mass(data)
    assert abs(answer["mass"] - expected) <= 1e-9 * max(expected, 1.0), why()
    if massless == "error":  # nothing locked: every moving joint of the file is in M
        assert answer["nv"] == 6 + _file_dofs(data), why()


def _file_mass(data: bytes) -> float:
    """Sum of the first <inertial><mass value> of every link, read independently."""
    total = 0.0
    for link in ET.fromstring(data).findall("link"):
        inertial = link.find("inertial")
        if inertial is not None:
            total += float(inertial.find("mass").get("value"))
    return total


def _file_dofs(data: bytes) -> int:
    """Velocity dimension of the file's joints, read independently."""
    dofs = {"revolute": 1, "continuous": 1, "prismatic": 1, "planar": 3, "floating": 6}
    return sum(dofs.get(j.get("type"), 0) for j in ET.fromstring(data).findall("joint"))


MANIFEST = json.loads((Path(__file__).parent / "data" / "bad" / "manifest.json").read_text())["models"]


@pytest.mark.parametrize("massless", ["error", "lock"])
def test_bad_corpus_through_the_loader(worker, massless):
    """The real loader (in the worker) on every bad model: refused with the
    manifest's class, or, for singular-M models in "lock" mode, loaded regular."""
    bad = Path(__file__).parent / "data" / "bad"
    for entry in MANIFEST:
        if entry.get("strict"):
            continue  # the loader is not strict: a warning only
        answer = worker.load(bad / entry["file"], massless)
        context = f"{entry['file']}: {answer}"
        if answer["status"] == "loaded":
            assert entry.get("stage") == "check_model" and massless == "lock", context
            assert answer["free_flyer"] and answer["scaled_min_eig"] > SINGULAR_TOL, context
            continue
        assert answer["status"] == "refused", context
        assert answer["error"] == entry["error"], context
        assert entry["fragment"] in answer["message"], context
        assert "\n" not in answer["message"] and entry["file"] in answer["message"], context


def _keep(workdir: Path, data: bytes) -> Path:
    """Save a mutant under a name of its own, so a failure can be replayed."""
    kept = workdir / f"failed_{abs(hash(data)) % 10**8}.urdf"
    kept.write_bytes(data)
    return kept




def test_lock_mode_with_a_joint_named_like_a_link(worker, workdir):
    """Found by the fuzzer: pin.buildReducedModel raised ValueError ("Several frames
    match the filter"). Joint/link name clashes are legal (anymal_c, so100 ship them)."""
    root = ET.fromstring(SEEDS["twin_arm_drone.urdf"])
    for link in root.findall("link"):
        if link.get("name") in ("right_1", "right_2"):  # the right arm becomes massless
            link.remove(link.find("inertial"))
    root.find("joint[@name='left_shoulder']").set("name", "body")  # the body link's name
    path = workdir / "clash.urdf"
    path.write_bytes(ET.tostring(root))
    answer = worker.load(path, "lock")
    assert answer["status"] == "loaded" and answer["nv"] == 8, answer  # right arm locked
