"""The README's benchmark table, generated from ``benchmarks/results/bench.json``.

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
    """Markdown for the README: per-model figures, the targets, the scaling fit and the machine."""
    m, s = doc["machine"], doc["settings"]
    lines = [
        "Median microseconds per call (ratio to the matching Pinocchio call of the same run: "
        "`pin.crba`, `pin.computeCoriolisMatrix`, or both; `bounded` = `inertia` + extreme "
        "eigenvalues, against `pin.crba`). Peers: mass matrix only (ratio to `pin.crba`).",
        "",
        "| model | nv | pin crba | pin C | body M+C | body bounded | euler-zyx M+C | mixed M+C | "
        "adam M | iDynTree M | MuJoCo M |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for model in sorted(doc["models"], key=lambda x: x["nv"]):
        lines.append("| " + " | ".join([
            model["name"], str(model["nv"]),
            _cell(model, "pin", "inertia", False), _cell(model, "pin", "coriolis", False),
            _cell(model, "body", "both"), _cell(model, "body", "bounded"),
            _cell(model, "euler-zyx", "both"), _cell(model, "mixed", "both"),
            _cell(model, "adam", "inertia"), _cell(model, "idyntree", "inertia"),
            _cell(model, "mujoco", "inertia")]) + " |")
    lines += ["", "| target (issue 4) | model | value | verdict |", "| --- | --- | ---: | --- |"]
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
    sc = doc.get("scaling") or {}
    if "exponent" in sc:
        lines += ["", f"Scaling: body C time ~ nv^{sc['exponent']:.2f} (least squares on log-log over "
                      f"{len(sc['points'])} models; `pin.computeCoriolisMatrix` ~ nv^"
                      f"{sc.get('pinocchio_exponent', float('nan')):.2f}), plot "
                      "`benchmarks/results/scaling.png`."]
    load0, load1 = m.get("load_average"), m.get("load_average_end")
    lines += ["", f"Machine: {m['cpu']}, {m['cores']} cores, Python {m['python']}, pin {m['pin']}, numpy "
                  f"{m['numpy']}, vmpin {m['vmpin_commit']}, {m.get('backend', 'numpy')} route"
                  f"{' (numba ' + m['numba'] + ')' if m.get('numba') else ''}; "
                  f"{s['states']} seeded states (seed {s['seed']}), "
                  f"up to {s['repeat']} passes; load average {load0} at the start, {load1} at the end"
                  f" ({len(doc.get('noisy', []))} figures with p90/p10 > 2). "
                  f"Regenerate: `python benchmarks/run.py && python benchmarks/make_table.py`."]
    return "\n".join(lines) + "\n"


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
