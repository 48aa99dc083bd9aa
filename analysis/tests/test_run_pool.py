"""The analysis' progress line and process pool (analysis/progress.py, analysis/run_pool.py): on
a terminal the line is rewritten in place and names the run and its frame, elsewhere only a line
per finished run is written; results come back in the input's order, on one process or two."""
from __future__ import annotations

import io

import pytest

from analysis.progress import ProgressLine
from analysis.run_pool import map_runs


class Terminal(io.StringIO):
    def isatty(self):
        return True


def test_the_line_is_rewritten_on_a_terminal_and_kept_at_the_end():
    out = Terminal()
    line = ProgressLine("wake_summary s", stream=out, interval=0.0)
    line.update("filament frame 3/161")
    line.done("filament done, 1/1")
    text = out.getvalue()
    assert text.startswith("\rwake_summary s: filament frame 3/161")
    assert "\rwake_summary s: filament done, 1/1 (" in text and text.endswith("\n")


def test_only_finished_items_are_written_elsewhere():
    out = io.StringIO()
    line = ProgressLine("x", stream=out, interval=0.0)
    line.update("frame 1/2")
    line.done("run done")
    assert out.getvalue().startswith("x: run done (") and "frame" not in out.getvalue()


def _square(item, report):
    for k in range(3):
        report(f"frame {k + 1}/3")
    return item * item


@pytest.mark.parametrize("jobs", [1, 2])
def test_results_come_back_in_the_input_order(jobs, capsys):
    items = {f"run{k}": k for k in range(5)}
    assert map_runs(_square, items, jobs, label="test") == {f"run{k}": k * k for k in range(5)}
    assert capsys.readouterr().err.count("done") == 5


def test_a_second_process_only_while_a_core_is_free(monkeypatch):
    from analysis import run_pool

    monkeypatch.setattr(run_pool.os, "sched_getaffinity", lambda pid: {0, 1}, raising=False)
    monkeypatch.setattr(run_pool.os, "getloadavg", lambda: (0.3, 0.0, 0.0))
    assert run_pool.default_jobs(8) == 2 and run_pool.default_jobs(1) == 1
    monkeypatch.setattr(run_pool.os, "getloadavg", lambda: (4.5, 0.0, 0.0))
    assert run_pool.default_jobs(8) == 1
