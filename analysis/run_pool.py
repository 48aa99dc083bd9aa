"""One analysis function applied to each run of a results folder, on up to `jobs` processes
(forked; the runs are independent and each reads its own file), with one progress line for all:
which runs are done and which frame each busy run is at (analysis/progress.py)."""
from __future__ import annotations

import multiprocessing
import os
import queue as queue_module

from analysis.memory import keep_freed_memory
from analysis.progress import ProgressLine

_queue = None  # the worker's channel back to the parent's progress line


def _init_worker(q) -> None:
    global _queue
    _queue = q


def _call(args):
    fn, label, item = args
    return fn(item, lambda text: _queue.put((label, text)))


def default_jobs(count: int) -> int:
    """Processes to use for `count` runs: at most 2 (the machine the main job targets), one per
    run, and a second only while the cores are not already busy (1-minute load average below the
    usable cores minus one): on the 2-core machine with a simulation beside it, two workers took
    longer than one (bunny_quick: 11.8 s against 10.6 s)."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else 0.0
    return max(1, min(2, cores, count, int(cores - load) + 1))


def map_runs(fn, items: dict, jobs: int | None = None, label: str = "analysis") -> dict:
    """{key: fn(item, report)} for items {key: item}; fn calls report(text) with its progress
    (e.g. "frame 40/161"). Results come back in the input's order."""
    keep_freed_memory()  # before the fork, so that every worker has it
    jobs = default_jobs(len(items)) if jobs is None else max(1, min(jobs, len(items)))
    line = ProgressLine(label)
    busy, done, results = {}, 0, {}

    def show():
        line.update(f"{done}/{len(items)} runs done" + "".join(f"; {k} {t}" for k, t in busy.items()))

    if jobs == 1:
        for key, item in items.items():
            def report(text, key=key):
                busy[key] = text
                show()
            results[key] = fn(item, report)
            busy.pop(key, None)
            done += 1
            line.done(f"{key} done, {done}/{len(items)}")
        return results
    ctx = multiprocessing.get_context("fork")
    q = ctx.Queue()
    with ctx.Pool(jobs, initializer=_init_worker, initargs=(q,)) as pool:
        pending = {key: pool.apply_async(_call, ((fn, key, item),)) for key, item in items.items()}
        while len(results) < len(items):
            try:
                key, text = q.get(timeout=0.2)
                if key not in results:
                    busy[key] = text
            except queue_module.Empty:
                pass
            for key, res in pending.items():
                if key not in results and res.ready():
                    results[key] = res.get()
                    busy.pop(key, None)
                    done += 1
                    line.done(f"{key} done, {done}/{len(items)}")
            show()
    return {key: results[key] for key in items}
