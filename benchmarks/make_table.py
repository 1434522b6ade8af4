"""The README's benchmark table, generated from ``benchmarks/results/bench.json`` (and the
sentences on scaling, memory, start-up and check time from their JSON files beside it).

    python benchmarks/make_table.py           # rewrite benchmarks/results/table.md and the README block
    python benchmarks/make_table.py --check   # exit 1 when either is stale (tests/test_bench.py runs it)

The README block lies between ``<!-- bench-table:start -->`` and
``<!-- bench-table:end -->``; nothing else in README.md is touched.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
RESULTS = ROOT / "benchmarks" / "results"
#: The body formulation on Pinocchio's kinematics (``vmpin.bench.targets.PINOCCHIO_KINEMATICS``).
PINOCCHIO_KINEMATICS = "body (pinocchio kinematics)"
#: Optional sentences: result file -> the function that writes its line.
EXTRA = (("scaling.json", "scaling_line"), ("memory.json", "memory_line"), ("startup.json", "startup_line"),
         ("check_time.json", "check_time_line"))
START, END = "<!-- bench-table:start -->", "<!-- bench-table:end -->"


def _get(model: dict, formulation: str, quantity: str) -> dict | None:
    for r in model["results"]:
        if r["formulation"] == formulation and r["quantity"] == quantity:
            return r
    return None


def _cell(model: dict, formulation: str, quantity: str, ratio: bool = True) -> str:
    r = _get(model, formulation, quantity)
    if r is None:
        return "-"
    if r["status"] != "ok":
        return r["status"]
    us = r["median_us"]
    text = f"{us:,.0f}" if us >= 100 else f"{us:.1f}"
    if ratio and r["ratio_to_pinocchio"] is not None:
        text += f" (x{r['ratio_to_pinocchio']:.1f})"
    return text


def table(doc: dict) -> str:
    """Markdown for the README: per-model figures, the targets and the machine."""
    m, s = doc["machine"], doc["settings"]
    lines = [
        "Median microseconds per call (ratio to the matching Pinocchio call of the same interleaved run: "
        "`pin.crba`, `pin.computeCoriolisMatrix`, or both; `bounded` = M and its extreme eigenvalues per "
        "sampled configuration, against `pin.crba`; `body, pin kin.` = the body formulation on Pinocchio's "
        "kinematics, the route of every joint type; `M+C` = `inertia` then `coriolis`, two calls; `one call` = "
        "`inertia_and_coriolis`). Peers: mass matrix only (ratio to `pin.crba` timed in the peers' own "
        "interleaved run).",
        "",
        "| model | nv | pin crba | pin C | body M+C | body one call | body M+C, pin kin. | body one call, pin kin. | "
        "body bounded | euler-zyx M+C | mixed M+C | adam M | iDynTree M | MuJoCo M |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for model in sorted(doc["models"], key=lambda x: x["nv"]):
        lines.append("| " + " | ".join([
            model["name"], str(model["nv"]),
            _cell(model, "pin", "inertia", False), _cell(model, "pin", "coriolis", False),
            _cell(model, "body", "both"), _cell(model, "body", "together"), _cell(model, PINOCCHIO_KINEMATICS, "both"),
            _cell(model, PINOCCHIO_KINEMATICS, "together"), _cell(model, "body", "bounded"),
            _cell(model, "euler-zyx", "both"), _cell(model, "mixed", "both"),
            _cell(model, "adam", "inertia"), _cell(model, "idyntree", "inertia"),
            _cell(model, "mujoco", "inertia")]) + " |")
    lines += ["", "| target | model | value | verdict |", "| --- | --- | ---: | --- |"]
    for t in doc["targets"]:
        lines.append(f"| {t['target']} | {t['model']} | {t['value']} | {'met' if t['met'] else '**missed**'} |")
    problems: dict[tuple[str, str, str], list[str]] = {}
    for model in doc["models"]:
        for r in model["results"]:
            if r["status"] != "ok" and r["quantity"] == "inertia":
                problems.setdefault((r["formulation"], r["status"], r["note"]), []).append(model["name"])
    if problems:
        lines += [""] + [f"- {peer} {status} on {', '.join(models)}: {note}"
                         for (peer, status, note), models in problems.items()]
    load0, load1 = m.get("load_average"), m.get("load_average_end")
    lines += ["", f"Machine: {m['cpu']}, {m['cores']} cores, Python {m['python']}, pin {m['pin']}, numpy "
                  f"{m['numpy']}, vmpin {m['vmpin_commit']}, {m.get('backend', 'numpy')} route"
                  f"{' (numba ' + m['numba'] + ')' if m.get('numba') else ''}; "
                  f"{s['states']} seeded states (seed {s['seed']}), "
                  f"up to {s['repeat']} interleaved passes; load average {load0} at the start, {load1} at the end"
                  f" ({len(doc.get('noisy', []))} figures with p90/p10 > 2). "
                  f"Regenerate: `python benchmarks/run.py && python benchmarks/make_table.py`."]
    return "\n".join(lines) + "\n"


def scaling_line(doc: dict) -> str:
    """One sentence on ``scaling.json``: ``t = a + c nv^p`` of body and Pinocchio, chains and trees."""
    parts = []
    for kind in ("chain", "tree"):
        fits, sizes = doc[kind]["fits"], [p["nv"] for p in doc[kind]["points"]]
        cells = []
        for label, name in (("body M+C", "body M+C"), ("pin M+C", "`crba` + `computeCoriolisMatrix`")):
            f = fits.get(label)
            if f:
                cells.append(f"{name} {f['a_us']:.1f} + {f['c_us']:.3g} nv^{f['p']:.2f} us")
        parts.append(f"{kind}s (nv {min(sizes)} to {max(sizes)}): " + "; ".join(cells))
    return ("Scaling, fitted `t = a + c nv^p` on programmatic vehicles with one arm (chains) and with "
            "6-joint arms (trees), `benchmarks/scaling.py`: " + "; ".join(parts)
            + ". Plot `benchmarks/results/scaling.png`.")


def memory_line(doc: dict) -> str:
    """One sentence on ``memory.json``: peak memory beside Pinocchio's own Data, the largest models."""
    cells = []
    for kind in ("chain", "tree"):
        rows = [r for r in doc["rows"] if r["kind"] == kind and "peak_rss_mb" in r["vmpin"]]
        if rows:
            r = max(rows, key=lambda x: x["nv"])
            loaded = f"{r['load']['peak_rss_mb']:.0f} MB to load the robot, " if "peak_rss_mb" in r.get("load", {}) else ""
            cells.append(f"{kind} nv {r['nv']}: {loaded}{r['vmpin']['peak_rss_mb']:.0f} MB to evaluate every "
                         f"formulation, {r['check']['peak_rss_mb']:.0f} MB for `vmpin.check` (body), beside "
                         f"{r['pinocchio']['peak_rss_mb']:.0f} MB for Pinocchio's own `pin.Data`")
    before = [r for r in doc["rows"] if "peak_rss_mb" in r.get("before", {})]
    tail = ""
    if before:
        r = max(before, key=lambda x: x["nv"])
        tail = f" (the probe-model version: {r['before']['peak_rss_mb']:.0f} MB at {r['kind']} nv {r['nv']})"
    return ("Peak memory above the process's own, `benchmarks/memory.py`: " + "; ".join(cells) + tail + ".")


def startup_line(doc: dict) -> str:
    """One sentence on ``startup.json``: import and first-call costs of a fresh process."""
    imp, warm, cold = doc["import_s"], doc["warm cache"], doc["cold cache"]
    return (f"A fresh process (`benchmarks/startup.py`): `import vmpin` {imp['vmpin (numba route)']:.2f} s "
            f"({imp['vmpin (numpy route)']:.2f} s with `VMPIN_NO_NUMBA=1`; numpy and pinocchio alone "
            f"{imp['numpy + pinocchio']:.2f} s); the first M and C of every formulation and the first "
            f"extremes of a stack {warm['first_calls_s']:.2f} s with numba's disk cache warm, "
            f"{cold['first_calls_s']:.0f} s cold (compiling, once per installation).")


def check_time_line(doc: dict) -> str:
    """One sentence on ``check_time.json``: the default ``vmpin check`` wall time."""
    cells = [f"{model} {routes['numba']['median_s']:.2f} s ({routes['numpy']['median_s']:.2f} s numpy route)"
             for model, routes in doc["models"].items()]
    line = (f"`vmpin check MODEL` ({doc['default_samples']} samples, a fresh process, `benchmarks/check_time.py`): "
            + ", ".join(cells))
    before = doc.get("before")
    if before and before.get("label"):
        samples = before.get("default_samples")
        old = [f"{model} {routes['numba']['median_s']:.2f} s" for model, routes in before["models"].items()]
        line += (f"; interleaved in the same run, vmpin at {before['label']}"
                 + (f" ({samples} samples)" if samples else " (its own default sample count)") + ": " + ", ".join(old))
    return line + "."


def fallback_line(doc: dict) -> str:
    """One line on the numpy route (``bench_numpy.json``, ``VMPIN_NO_NUMBA=1``)."""
    cells = []
    for model in sorted(doc["models"], key=lambda x: x["nv"]):
        if model["name"] in ("falcon_bravo7_no_ee", "talos"):
            cells.append(f"{model['name']} body M+C {_cell(model, 'body', 'both')}, "
                         f"euler-zyx M+C {_cell(model, 'euler-zyx', 'both')}")
    return "Without numba (`VMPIN_NO_NUMBA=1`, `benchmarks/results/bench_numpy.json`): " + "; ".join(cells) + "."


def readme_with(readme: str, block: str) -> str:
    """README text with the block between the markers replaced (markers appended when absent)."""
    if START not in readme or END not in readme:
        return readme.rstrip("\n") + f"\n\n{START}\n{block}{END}\n"
    head, rest = readme.split(START, 1)
    _, tail = rest.split(END, 1)
    return f"{head}{START}\n{block}{END}{tail}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 when the table or README is stale")
    parser.add_argument("--json", type=Path, default=RESULTS / "bench.json")
    parser.add_argument("--readme", type=Path, default=ROOT / "README.md")
    args = parser.parse_args(argv)
    block = table(json.loads(args.json.read_text()))
    numpy_json = args.json.parent / "bench_numpy.json"
    if numpy_json.is_file():
        block += "\n" + fallback_line(json.loads(numpy_json.read_text())) + "\n"
    for name, writer in EXTRA:
        path = args.json.parent / name
        if path.is_file():
            block += "\n" + globals()[writer](json.loads(path.read_text())) + "\n"
    table_md = args.json.parent / "table.md"
    readme = args.readme.read_text()
    wanted = readme_with(readme, block)
    if args.check:
        stale = [str(p) for p, ok in ((table_md, table_md.is_file() and table_md.read_text() == block),
                                      (args.readme, wanted == readme)) if not ok]
        if stale:
            print(f"stale: {', '.join(stale)}; run python benchmarks/make_table.py", file=sys.stderr)
            return 1
        return 0
    table_md.write_text(block)
    if wanted != readme:
        args.readme.write_text(wanted)
    print(f"wrote {table_md} and the README block")
    return 0


if __name__ == "__main__":
    sys.exit(main())
