"""A study's per-run fixed cost: a run in a fresh process against one forked from a warm one.

    taskset -c 0 python benchmarks/study_run_cost.py [--repeat 3] [--duration-s 20]

A small study on the corridor (one design, two spacings, two seeds, ``--duration-s`` simulated
per run) is executed once, untimed, to make its run directories; then, interleaved in each
repeat, every run is run again (its result removed first) in each of the two ways
``humpsim.study.study.execute_run`` can run it:

fresh process
    ``python -m humpsim.study.study RUN_DIR``, as every run was before warm processes (and
    still is where there is no ``fork``): its CPU time from ``os.wait4``, start-up, imports,
    loading the compiled code and interpreter teardown included.
forked from a warm process
    :class:`humpsim.study.study._WarmProcess`: one warm process per repeat (started, used for
    every run, closed), its CPU time and its runs' from ``getrusage(RUSAGE_CHILDREN)`` once it
    has ended; its own start-up is shown apart and counted into the per-run figure spread
    over the runs.

CPU seconds (user + system), the fastest repeat of each; the per-run fixed cost is the
fresh process's CPU less what the run itself records (run.json ``cpu_s``: its simulations,
controller, ride evaluation, tables and files), and the same for the forked run.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from humpsim.study.study import PARENT_PID_VARIABLE, _WarmProcess, run_study

ROOT = Path(__file__).resolve().parents[1]

STUDY = """
name = "run cost"
base_scenario = "{base}"
seeds = [1, 2]
duration_s = {duration}

[placement]
spacings_m = [100, 200]
offset_m = 60
both_directions = true

[[design]]
name = "sinusoidal"
profile = "sinusoidal"
height_m = 0.10
length_m = 3.7
"""


def children_cpu_s():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run_work_s(run_dir):
    """What the run itself records it spent (run.json cpu_s, the process's start excluded)."""
    parts = json.loads((run_dir / "result" / "run.json").read_text())["cpu_s"]
    # The controllers' time is part of their simulations'.
    return sum(v for k, v in parts.items() if v and k != "process" and "controller" not in k)


def fresh(run_dirs):
    """(CPU s per run, work s per run) of each run in a fresh process."""
    spent = []
    for run_dir in run_dirs:
        shutil.rmtree(run_dir / "result")
        process = subprocess.Popen(
            [sys.executable, "-m", "humpsim.study.study", str(run_dir)],
            stdout=subprocess.DEVNULL,
            env=os.environ | {PARENT_PID_VARIABLE: str(os.getpid())},
        )
        _, status, usage = os.wait4(process.pid, 0)
        assert os.waitstatus_to_exitcode(status) == 0, run_dir
        spent.append((usage.ru_utime + usage.ru_stime, run_work_s(run_dir)))
    return spent


def warm(run_dirs):
    """(CPU s of the warm process's start-up alone, CPU s of start-up and every run, work s
    of each run)."""
    before = children_cpu_s()
    _WarmProcess().close()  # start-up only: what a warm process costs before its first run
    start_up = children_cpu_s() - before
    before = children_cpu_s()
    process = _WarmProcess()
    works = []
    for run_dir in run_dirs:
        shutil.rmtree(run_dir / "result")
        code, stderr = process.run(run_dir)
        assert code == 0, stderr
        works.append(run_work_s(run_dir))
    process.close()
    return start_up, children_cpu_s() - before, works


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--duration-s", type=float, default=20.0)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        study = Path(tmp) / "cost.toml"
        study.write_text(
            STUDY.format(base=ROOT / "scenarios" / "corridor.toml", duration=args.duration_s)
        )
        outcome = run_study(study, Path(tmp) / "out", workers=1, progress=False)
        assert not outcome.failed, outcome.failed
        run_dirs = sorted(p for p in (Path(tmp) / "out" / "runs").iterdir() if p.is_dir())
        fresh_runs, warm_runs = [], []
        for repeat in range(args.repeat):
            for way in (fresh, warm) if repeat % 2 == 0 else (warm, fresh):
                if way is fresh:
                    fresh_runs.append(fresh(run_dirs))
                else:
                    warm_runs.append(warm(run_dirs))
    n = len(run_dirs)
    fresh_best = min(fresh_runs, key=lambda r: sum(c for c, _ in r))
    fresh_cpu = sum(c for c, _ in fresh_best) / n
    fresh_work = sum(w for _, w in fresh_best) / n
    start_up, total, works = min(warm_runs, key=lambda r: r[1])
    warm_cpu = total / n
    warm_work = sum(works) / n
    print(
        f"{n} runs of {args.duration_s:g} s on the corridor, fastest of {args.repeat} "
        "interleaved repeats, CPU seconds per run\n"
    )
    print(
        "| way | CPU per run (s) | of which the run's own work (s) | fixed cost per run (s) |\n"
        "|---|---:|---:|---:|"
    )
    print(f"| fresh process | {fresh_cpu:.2f} | {fresh_work:.2f} | {fresh_cpu - fresh_work:.2f} |")
    print(
        f"| forked from a warm process (its start-up, {start_up:.2f} s, spread over the {n} "
        f"runs) | {warm_cpu:.2f} | {warm_work:.2f} | {warm_cpu - warm_work:.2f} |"
    )
    print(
        f"\nfixed cost per run: {(warm_cpu - warm_work) / (fresh_cpu - fresh_work):.2f}x the "
        "fresh process's"
    )


if __name__ == "__main__":
    main()
