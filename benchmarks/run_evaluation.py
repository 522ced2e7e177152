"""The ride evaluation of a run's crossings: crossings per CPU second, and where the time goes.

    taskset -c 1 python benchmarks/run_evaluation.py [--repeat 3] [--scenario corridor city]
    taskset -c 1 python benchmarks/run_evaluation.py \
        --add-scenario bologna=benchmarks/bologna-900s.toml

Per scenario, one hump run (``run_simulation(control=True)``, untimed) gives the traces a run
evaluates; then ``humpsim.traffic.run.evaluate_crossings`` of them (what a run calls: the
crossing speeds, the traces batched by design and ride class, the solver, the table) is timed,
the first call as a run makes it (each ride class's model discretised on first use) and the
fastest of ``--repeat`` more. Inside each call, the solver's compiled per-crossing pass
(``ride._ride_kernel``) and the profile heights under the axles (``Profile.z``) are timed
apart; the rest is everything else of the evaluation (reading the traces, their paths between
SUMO's steps, batching, the table). CPU seconds of this process.
"""

from __future__ import annotations

import argparse
import collections
import sys
import tempfile
import time
from pathlib import Path

import sumo  # noqa: F401  sets SUMO_HOME before sumolib/libsumo are imported

from humpsim import profiles, ride
from humpsim.traffic import run
from humpsim.traffic import scenario as scenario_files
from humpsim.traffic.simulate import Simulation, run_simulation

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = {
    "corridor": ROOT / "scenarios" / "corridor.toml",
    "city": ROOT / "scenarios" / "city.toml",
}


class Timers:
    """CPU seconds spent in the solver's compiled pass and in the profile heights."""

    def __init__(self):
        self.spent = collections.Counter()
        kernel, heights = ride._ride_kernel, profiles.Profile.z

        def timed_kernel(*args):
            start = time.process_time()
            try:
                return kernel(*args)
            finally:
                self.spent["solver"] += time.process_time() - start

        def timed_heights(profile, x):
            start = time.process_time()
            try:
                return heights(profile, x)
            finally:
                self.spent["heights"] += time.process_time() - start

        ride._ride_kernel = timed_kernel
        profiles.Profile.z = timed_heights

    def evaluate(self, traces, humps, scenario, motion):
        """(CPU s of one evaluate_crossings, {part: CPU s}, crossings)."""
        self.spent.clear()
        start = time.process_time()
        crossings = run.evaluate_crossings(traces, humps, scenario, motion=motion)
        return time.process_time() - start, dict(self.spent), len(crossings)


def hump_run(path, work):
    """The traces of one hump run of the scenario at ``path``, its humps and scenario."""
    scenario = scenario_files.load_scenario(path)
    inputs = scenario_files.read_run_inputs(scenario)
    routes = scenario_files.write_demand(scenario, work / "demand.rou.xml")
    record = run_simulation(inputs, Simulation("humps.", inputs.humps, True, routes, work))
    return record, inputs.humps, scenario


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--scenario", nargs="+", help="scenarios to time (default: all)")
    parser.add_argument("--add-scenario", action="append", default=[], metavar="NAME=TOML")
    args = parser.parse_args()
    for added in args.add_scenario:
        name, _, path = added.partition("=")
        SCENARIOS[name] = Path(path).resolve()
    names = args.scenario or list(SCENARIOS)
    ride.load_compiled_code()
    timers = Timers()
    rows = []
    for name in names:
        with tempfile.TemporaryDirectory() as tmp:
            record, humps, scenario = hump_run(SCENARIOS[name], Path(tmp))
        evaluation = (record.traces, humps, scenario, record.motion)
        first = timers.evaluate(*evaluation)
        best = min((timers.evaluate(*evaluation) for _ in range(args.repeat)), key=lambda r: r[0])
        mix = collections.Counter(t.ride_class for t in record.traces)
        rows.append((name, mix, first, best))
        print(f"  {name}: {best[2]} crossings, {best[0]:.2f} CPU s", file=sys.stderr, flush=True)

    print(
        f"ride evaluation of a hump run's crossings, first call and fastest of {args.repeat} "
        "more, CPU seconds of one process\n"
    )
    print(
        "| scenario | crossings | ride classes | first call (crossings/CPU-s) | fastest "
        "(crossings/CPU-s) | us per crossing | of which the solver's pass (us) | profile "
        "heights (us) | the rest (us) |\n|---|---:|---|---:|---:|---:|---:|---:|---:|"
    )
    for name, mix, first, best in rows:
        n = best[2]
        us = 1e6 * best[0] / n
        solver, heights = (1e6 * best[1].get(k, 0.0) / n for k in ("solver", "heights"))
        classes = ", ".join(f"{c} {k / n:.0%}" for c, k in mix.most_common())
        print(
            f"| {name} | {n:,} | {classes} | {n / first[0]:,.0f} | {n / best[0]:,.0f} | {us:.1f} "
            f"| {solver:.1f} | {heights:.1f} | {us - solver - heights:.1f} |"
        )


if __name__ == "__main__":
    main()
