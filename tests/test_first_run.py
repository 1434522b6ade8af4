"""The first command of an installation compiles every command's kernels once (commands/first_run.py)."""

from __future__ import annotations

import pytest

from vmpin import kernels
from vmpin.commands import first_run

pytestmark = pytest.mark.skipif(not kernels.ENABLED, reason="the numpy route compiles nothing")


def test_the_test_session_left_the_kernels_compiled():
    # conftest's session fixture ran ensure_compiled: the stamp matches the caches' own stamps
    assert first_run.compiled()


def test_a_stale_stamp_compiles_again_with_a_progress_line(monkeypatch, capsys):
    stamp = first_run._cache_folders()[0] / first_run.STAMP
    kept = stamp.read_text()
    calls = []
    monkeypatch.setattr(first_run, "compile_kernels", lambda: calls.append(1))
    try:
        stamp.write_text("an older installation")
        assert not first_run.compiled()
        first_run.ensure_compiled("check")
        assert calls == [1]
        err = capsys.readouterr().err
        assert "compiling the kernels of every command, once" in err and "kernels compiled in" in err
        assert first_run.compiled()                 # stamped: the next command loads
        first_run.ensure_compiled("bench")
        assert calls == [1]
    finally:
        stamp.write_text(kept)


def test_commands_that_compute_nothing_compile_nothing(monkeypatch):
    calls = []
    monkeypatch.setattr(first_run, "compile_kernels", lambda: calls.append(1))
    monkeypatch.setattr(first_run, "compiled", lambda: False)
    first_run.ensure_compiled("models")
    assert calls == []
