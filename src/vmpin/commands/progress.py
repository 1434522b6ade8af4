"""A one-line progress indicator on stderr (used only on a terminal or with --progress)."""

from __future__ import annotations

import sys
import time
from collections.abc import Callable


def progress_printer(label: str) -> Callable[[str, int, int], None]:
    start = time.perf_counter()

    def show(item: str, done: int, total: int) -> None:
        width = 24
        filled = int(width * done / max(total, 1))
        bar = "#" * filled + "." * (width - filled)
        end = "\n" if done >= total else ""
        sys.stderr.write(f"\r{label} [{bar}] {done}/{total} {item:<14} {time.perf_counter() - start:5.1f}s{end}")
        sys.stderr.flush()

    return show
