"""A fresh clone stands on its own and behaves the same wherever it is put.

- A clone in a folder named ``vmpin``, with a script run from its parent, imports the real
  package, not the clone's root as an empty namespace package (the src layout: the root has
  no ``vmpin/__init__.py``, and a regular package anywhere on ``sys.path`` wins over a
  namespace portion).
- No file points outside the repository (the project's docs are in ``docs/``), and every
  relative link of its Markdown files resolves.
- ``make demo`` installs what the README's examples use.
"""

from __future__ import annotations

import importlib.metadata
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
#: What a working copy holds besides the project (make test puts .venv in the clone).
IGNORE = (".git", ".venv", "__pycache__", ".pytest_cache", ".hypothesis", "build", "dist", ".ipynb_checkpoints")
SCRIPT = "import vmpin\nprint(vmpin.__file__)\nprint(vmpin.mount.__module__)\n"


def project_files() -> list[Path]:
    """Every file of the working copy but the ignored folders and egg-info."""
    return sorted(p for p in ROOT.rglob("*") if p.is_file()
                  and not any(part in IGNORE or part.endswith(".egg-info") for part in p.relative_to(ROOT).parts))


@pytest.fixture(scope="module")
def clone(tmp_path_factory) -> Path:
    """A copy of the working copy in ``<tmp>/vmpin``, and ``<tmp>/script.py`` beside it."""
    parent = tmp_path_factory.mktemp("parent")
    target = parent / "vmpin"
    for path in project_files():
        dest = target / path.relative_to(ROOT)
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(path, dest)
    (parent / "script.py").write_text(SCRIPT)
    return target


def run_script(clone: Path, *flags: str, env: dict[str, str] | None = None) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, *flags, "script.py"], cwd=clone.parent, env=env or dict(os.environ),
                          capture_output=True, text=True, timeout=300)


def test_a_clone_named_vmpin_does_not_shadow_the_package(clone):
    """The script's folder (the clone's parent) comes first on ``sys.path``; the vmpin this
    suite tests (installed, or on PYTHONPATH) is still the one imported."""
    out = run_script(clone)
    assert out.returncode == 0, out.stderr
    init = Path(out.stdout.splitlines()[0])
    assert init.name == "__init__.py" and clone not in init.parents, init
    assert out.stdout.splitlines()[1] == "vmpin.models.mounting"


def test_the_clone_imports_its_own_src_when_installed(clone):
    """An editable install of the clone puts ``<clone>/src`` on ``sys.path`` (see the next test);
    then the clone's own package is imported, not its root."""
    out = run_script(clone, env={**os.environ, "PYTHONPATH": str(clone / "src")})
    assert out.returncode == 0, out.stderr
    assert Path(out.stdout.splitlines()[0]) == clone / "src" / "vmpin" / "__init__.py"


def test_the_editable_install_is_a_path_not_an_import_hook():
    """setuptools installs a src layout editable as a plain path in a ``.pth`` file. An import hook
    instead (what a flat layout gets) runs after the namespace-package lookup, and the clone's
    root would win: the trap this layout removes."""
    try:
        dist = importlib.metadata.distribution("vmpin")
    except importlib.metadata.PackageNotFoundError:
        pytest.skip("vmpin is not installed here (PYTHONPATH only): nothing to inspect")
    pth = [f for f in dist.files or [] if f.name.endswith(".pth")]
    for f in pth:
        lines = [line for line in Path(f.locate()).read_text().splitlines() if line.strip()]
        assert lines and not any(line.startswith("import") for line in lines), (f, lines)
        assert all(Path(line).name == "src" for line in lines), lines


def test_control_without_any_installed_vmpin_the_root_is_an_empty_namespace(clone):
    """The control that shows the first test can fail: with no site-packages and no PYTHONPATH
    (``-S -E``) the only ``vmpin`` is the clone's root, an empty namespace package. (Python's
    rule; only an ``__init__.py`` at the root could change it, and that would shadow the package.)"""
    out = run_script(clone, "-S", "-E")
    assert out.returncode != 0 and "has no attribute 'mount'" in out.stderr, (out.stdout, out.stderr)
    assert out.stdout.splitlines()[0] == "None"


# --- the docs stand alone ----------------------------------------------------------------------
TEXT = {".py", ".md", ".ipynb", ".toml", ".txt", ".json", ".cfg", ".yml", ".yaml", ".urdf", ".xml", ".sh"}
#: Places outside the repository the project must not point at (split so this file does not match).
OUTSIDE = ("math" + ".md", "../" + "shared", "/work/" + "shared")


def test_no_file_points_outside_the_repository():
    hits = []
    for path in project_files():
        if path.suffix not in TEXT and path.name != "Makefile":
            continue
        text = path.read_text(errors="replace")
        hits += [f"{path.relative_to(ROOT)}: {word}" for word in OUTSIDE if word in text]
    assert not hits, hits


MARKDOWN_LINK = re.compile(r"\]\(([^)\s]+)\)")


def test_relative_links_of_the_markdown_files_resolve():
    broken = []
    for path in project_files():
        if path.suffix != ".md":
            continue
        for target in MARKDOWN_LINK.findall(path.read_text()):
            if re.match(r"[a-z]+:", target) or target.startswith("#"):
                continue                                   # a URL or an anchor in the same page
            if not (path.parent / target.split("#")[0]).exists():
                broken.append(f"{path.relative_to(ROOT)} -> {target}")
    assert not broken, broken


def test_make_demo_installs_what_the_readme_examples_use():
    """The README's check example offers ``--plot``, which needs matplotlib (the ``plot`` extra)."""
    make = (ROOT / "Makefile").read_text()
    assert re.search(r"^demo: \$\(VENV\)/\.installed-run", make, re.M)
    recipe = re.search(r"^\$\(VENV\)/\.installed-run:.*\n((?:\t.*\n)+)", make, re.M).group(1)
    assert "install" in recipe and "[plot]" in recipe, recipe
    pyproject = (ROOT / "pyproject.toml").read_text()
    plot = re.search(r"^plot = \[(.*)\]", pyproject, re.M).group(1)
    assert "matplotlib" in plot
    assert "--plot" in (ROOT / "README.md").read_text()
