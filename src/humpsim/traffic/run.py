"""One scenario end to end: the no-hump baseline, the hump run, the ride evaluation of every
crossing, summaries, plots and ``run.json``, written whole or not at all
(:mod:`humpsim.result_dirs`).
"""

from __future__ import annotations

import json
import sys
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pandas as pd

from .. import comfort, ride
from ..provenance import provenance
from ..result_dirs import check_result_dir, new_result_dir
from ..tables import write_csv
from ..vehicles import flat_parameters
from . import baseline as baselines
from . import humps as hump_files
from . import logit_routes, network_outputs, routing
from . import scenario as scenario_files
from .checks import check_before_sumo
from .controller import CrossingTrace
from .scenario import RunInputs, RunOptions
from .simulate import (
    Simulation,
    SimulationRecord,
    own_option_names,
    pasteable_command,
    process_cpu_s,
    run_simulation,
)

PERCENTILE_85 = 85.0

if TYPE_CHECKING:  # annotations only: sumolib is imported after `import sumo` (simulate)
    import sumolib


@dataclass
class RunResult:
    """Tables of one run (pandas DataFrames) and where they were written."""

    crossings: pd.DataFrame
    by_hump: pd.DataFrame
    by_class: pd.DataFrame
    by_design: pd.DataFrame
    out_dir: Path
    metadata: dict


def run_scenario(
    scenario: str | Path | scenario_files.Scenario,
    out_dir: str | Path,
    progress: bool = True,
    use_traci: bool = False,
    overwrite: bool = False,
    plots: bool = True,
    vehicle_model: str | None = None,
    baseline_cache: str | Path | None = None,
    baseline_humps: list | None = None,
) -> RunResult:
    """Run ``scenario`` (a scenario file or a loaded :class:`scenario.Scenario`) and write its
    results into ``out_dir``; ``plots=False`` skips the plots (studies plot in their report);
    ``vehicle_model`` picks the vehicle model kind of every ride class over the scenario's
    ``[vehicles] model`` (default: each class's own, :func:`humpsim.vehicles.get_vehicle`).

    ``baseline_cache``: a directory where no-hump baselines are kept and looked up by content
    (:mod:`.baseline`; default None: none kept). ``baseline_humps``: the humps whose
    locations the baseline records (default the run's own): a study gives every run of one
    traffic the union of their placements, so they share one baseline.

    The run's stages, in order: its inputs read and checked (:func:`check_inputs`), the two
    simulations (:func:`simulate_both`), the ride evaluation of every crossing
    (:func:`evaluate`), and its tables and files (:func:`write_tables_and_files`)."""
    options = RunOptions(
        progress,
        use_traci,
        overwrite,
        plots,
        vehicle_model,
        None if baseline_cache is None else Path(baseline_cache),
        baseline_humps,
    )
    out_dir = Path(out_dir)
    inputs = check_inputs(scenario, out_dir, options)
    with new_result_dir(out_dir) as work:
        # The bar is closed before any error is printed, so the message stands on its own line.
        with _progress_bar(options.progress, total=2 * _span_s(inputs)) as bar:
            simulations = simulate_both(inputs, work / "sumo", options, bar)
            bar.set_description(f"{inputs.scenario.name}: ride evaluation")
            evaluation = evaluate(inputs, simulations, options)
            result = write_tables_and_files(inputs, simulations, evaluation, work, out_dir, options)
    result.out_dir = out_dir
    return result


def check_inputs(
    scenario: str | Path | scenario_files.Scenario, out_dir: Path, options: RunOptions
) -> RunInputs:
    """The first stage of a run: the scenario (read if a file), the result directory (new, or
    ``options.overwrite``), the network, humps and corridor (:func:`.scenario.read_run_inputs`)
    and what SUMO would refuse (:func:`.checks.check_before_sumo`), each checked with one clear
    message, before anything is written."""
    if not isinstance(scenario, scenario_files.Scenario):
        scenario = scenario_files.load_scenario(scenario)
    check_result_dir(out_dir, options.overwrite)
    inputs = scenario_files.read_run_inputs(scenario)
    check_before_sumo(scenario, inputs.net, own_option_names(scenario))
    return inputs


def _span_s(inputs):
    """Simulated time [s] a run's progress counts: to its end, else to its last departure."""
    scenario, last_departure = inputs.scenario, inputs.last_departure_s
    return (scenario.end_s if last_departure is None else last_departure) - scenario.begin_s


@dataclass
class Simulations:
    """The second stage's results (:func:`simulate_both`): each run's record (``records``:
    "baseline" and "humps"; the baseline's cut to the run's own humps,
    :func:`.baseline.for_humps`), the demand file written (``routes``, None without generated
    flows), the logit route choice (``logit``, :func:`.logit_routes.route_demand`; None
    without), the baseline's cache key, the locations it records and whether it came from the
    cache (``cached``), and the folder of SUMO's files (``sumo_dir``)."""

    records: dict[str, SimulationRecord]
    routes: Path | None
    logit: dict | None
    key: str
    points: list
    cached: bool
    sumo_dir: Path


def simulate_both(inputs: RunInputs, sumo_dir: Path, options: RunOptions, bar) -> Simulations:
    """The second stage of a run: the demand written into ``sumo_dir`` (and routed, with
    ``[routing] choice = "logit"``), the no-hump baseline (from ``options.baseline_cache`` if
    it holds it) and the hump run, counted on the progress ``bar``."""
    scenario, net, humps = inputs.scenario, inputs.net, inputs.humps
    baseline_cache = options.baseline_cache
    sumo_dir.mkdir()
    routes = scenario_files.write_demand(scenario, sumo_dir / "demand.rou.xml")
    # [routing] choice = "logit": each run drives its own routed demand (logit_routes)
    logit = logit_routes.route_demand(scenario, net, humps, sumo_dir)
    routes_of = {"baseline": routes, "humps": routes} if logit is None else logit["routes"]
    points = baselines.capture_points(
        humps if options.baseline_humps is None else options.baseline_humps
    )
    key = baselines.baseline_key(scenario, routes_of["baseline"], points, options.vehicle_model)
    span_s = _span_s(inputs)
    last_departure = inputs.last_departure_s
    until = "" if last_departure is None else f" (until done; last departure {last_departure:g} s)"
    # Both runs measure noise on the streets of every hump the baseline watches (the key
    # holds those places): one baseline serves all of a study's placements.
    noise_edges = network_outputs.noise_edges(net, points) if scenario.noise_output else []

    def simulate(label, watched, control, simulated=None):
        bar.set_description(f"{scenario.name}: {label}{until}")
        start = bar.n

        def report(sim_time):
            bar.update(start + min(sim_time, span_s) - bar.n)

        simulation = Simulation(
            f"{label}.", watched, control, routes_of[label], sumo_dir, noise_edges, simulated
        )
        record = run_simulation(inputs, simulation, options, progress=report)
        bar.update(start + span_s - bar.n)
        return record

    baseline_record = (
        None
        if baseline_cache is None
        else baselines.load(baseline_cache, key, sumo_dir, "baseline.")
    )
    cached = baseline_record is not None
    if not cached:
        baseline_record = simulate("baseline", points, control=False)
        if baseline_cache is not None:
            baselines.store(baseline_cache, key, baseline_record)
    bar.update(span_s - bar.n)
    records = {
        "baseline": baselines.for_humps(baseline_record, humps),
        "humps": simulate(
            "humps", humps, True, routing.with_hump_costs(scenario, net, humps, sumo_dir)
        ),
    }
    return Simulations(records, routes, logit, key, points, cached, sumo_dir)


@dataclass
class Evaluation:
    """The third stage's results (:func:`evaluate`): one row per crossing of the hump run
    (:func:`evaluate_crossings`) with the baseline's speed at each, and the process's CPU
    time [s] when the ride evaluation began and what it took (``run.json`` ``cpu_s``)."""

    crossings: pd.DataFrame
    start_cpu_s: float
    cpu_s: float


def evaluate(inputs: RunInputs, simulations: Simulations, options: RunOptions) -> Evaluation:
    """The third stage of a run: every crossing of the hump run evaluated on its ride class's
    vehicle model, with the same vehicle's crossing speed at that hump in the baseline
    (``baseline_speed_kmh``, before the rated metrics; empty where it did not cross it)."""
    records = simulations.records
    start_cpu_s = process_cpu_s()
    crossings = evaluate_crossings(
        records["humps"].traces,
        inputs.humps,
        inputs.scenario,
        options.vehicle_model,
        motion=records["humps"].motion,
    )
    cpu_s = process_cpu_s() - start_cpu_s
    baseline = crossing_speeds(
        records["baseline"].traces, inputs.humps, records["baseline"].motion
    ).rename(columns={"crossing_speed_mean_kmh": "baseline_speed_kmh"})
    crossings = crossings.merge(
        baseline[["vehicle_id", "hump_id", "baseline_speed_kmh"]],
        on=["vehicle_id", "hump_id"],
        how="left",
    )
    crossings.insert(
        crossings.columns.get_loc("rated_peak_accel_ms2"),
        "baseline_speed_kmh",
        crossings.pop("baseline_speed_kmh"),
    )
    return Evaluation(crossings, start_cpu_s, cpu_s)


def write_tables_and_files(
    inputs: RunInputs,
    simulations: Simulations,
    evaluation: Evaluation,
    work: Path,
    final_dir: Path,
    options: RunOptions,
) -> RunResult:
    """The last stage of a run: the summaries, corridor and network tables, the crossings,
    plots (``options.plots``) and ``run.json``, written into ``work`` (the result directory
    that becomes ``final_dir``)."""
    scenario, net, humps = inputs.scenario, inputs.net, inputs.humps
    records, crossings = simulations.records, evaluation.crossings
    # Without a corridor there is no travel time, midway speed or speed profile to give:
    # those columns and files are left out (NO_CORRIDOR says so), not written empty.
    corridor = corridor_tables(scenario, net, humps, records) if scenario.corridor_edges else None
    names = [t.name for t in scenario.thresholds]
    by_hump = summarise_humps(crossings, humps, names)
    by_class = summarise(crossings, "ride_class", names)
    by_design = summarise(crossings, "design", names, corridor)
    # Every simulation of a run writes its edge data (run_simulation), a cached baseline's too.
    edge_data: dict = {label: record.edge_data for label, record in records.items()}
    network = network_outputs.network_tables(net, humps, edge_data)
    by_design = by_design.merge(network_outputs.design_columns(network), on="design", how="left")
    network_outputs.write_tables(network, work)
    crossings.to_parquet(work / "crossings.parquet", index=False)
    write_csv(crossings, work / "crossings.csv")
    for name, table in (("by_hump", by_hump), ("by_class", by_class), ("by_design", by_design)):
        write_csv(table, work / f"summary_{name}.csv")
    if corridor is not None:
        write_csv(corridor["profile"], work / "speed_along_corridor.csv")
        if corridor["hump_distances_m"]:  # a spot-speed survey midway between humps, per vehicle
            write_csv(corridor["spot_midway"], work / "spot_speeds_midway.csv")
    if options.plots:
        from .plots import write_run_plots

        write_run_plots(work, crossings, corridor, scenario)
        from .maps import write_network_maps

        write_network_maps(work, net, humps, network["edges"], scenario.name)
    baseline_cache, routes = options.baseline_cache, simulations.routes
    metadata = _metadata(
        scenario,
        records,
        crossings,
        options.vehicle_model,
        final_dir.absolute() / "sumo",
        routes,
    ) | {
        "window": _window(scenario, inputs.last_departure_s, records),
        "sumo_outputs": {
            label: [p.name for p in record.outputs] for label, record in records.items()
        },
        "baseline": {
            "key": simulations.key,
            "cached": simulations.cached,
            "cache": None if baseline_cache is None else str(baseline_cache),
            "locations": len(simulations.points),
        },
        "routing": routing.write_route_choice(
            work, simulations.sumo_dir, scenario, net, humps, network["edges"], simulations.logit
        ),
        "network": network_outputs.summary(network),
        "humps": hump_counts(humps, by_hump),
        "left_out": [] if corridor is not None else [NO_CORRIDOR],
    }
    metadata["cpu_s"] = _cpu_breakdown(
        records, simulations.cached, evaluation.cpu_s, evaluation.start_cpu_s
    )
    (work / "run.json").write_text(json.dumps(metadata, indent=2, default=str) + "\n")
    return RunResult(crossings, by_hump, by_class, by_design, work, metadata)


def _window(scenario, last_departure, records):
    """How each run ended: at the scenario's end, or (none given) when its demand was done,
    unless the safety cap came first (:data:`.scenario.OPEN_END_CAP_S`)."""
    if last_departure is None:
        rule, cap = "the scenario's end", scenario.end_s
    else:
        rule, cap = "until the demand is done", last_departure + scenario_files.OPEN_END_CAP_S
    return {
        "rule": rule,
        "last_departure_s": last_departure,
        "cap_s": cap,
        "ended_s": {label: record.end_time_s for label, record in records.items()},
        "capped": {
            label: last_departure is not None and record.end_time_s >= cap
            for label, record in records.items()
        },
    }


def _progress_bar(enabled, total):
    """A tqdm bar on a terminal; where stderr is a file or pipe (a log, CI), whole lines
    instead (:class:`_ProgressLines`), which a log can hold; nothing shown unless
    ``enabled``."""
    if not enabled or not sys.stderr.isatty():
        return _ProgressLines(total, shown=enabled)
    from tqdm import tqdm

    return tqdm(
        total=total,
        unit="sim s",
        leave=False,
        bar_format="{desc}: {percentage:3.0f}%|{bar}| {n:.0f}/{total:.0f} sim s "
        "[{elapsed}<{remaining}]",
    )


class _ProgressLines:
    """Progress as a line on stderr when a phase begins (``set_description``) and at most one
    every :attr:`interval_s` of wall time in between (none unless ``shown``): the part of
    tqdm's interface a run uses."""

    interval_s = 60.0

    def __init__(self, total, shown=True):
        self.total, self.n, self.desc, self.shown = total, 0.0, "", shown
        self._last = time.monotonic()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False

    def set_description(self, desc):
        self.desc = desc
        self._line()

    def update(self, amount):
        self.n += amount
        if time.monotonic() - self._last >= self.interval_s:
            self._line()

    def _line(self):
        if not self.shown:
            return
        self._last = time.monotonic()
        print(f"{self.desc}: {self.n:.0f}/{self.total:.0f} sim s", file=sys.stderr, flush=True)


def _cpu_breakdown(records, cached, evaluation_s, evaluation_start_s):
    """Where the run's CPU time [s] went: each simulation and its controller (the baseline's
    none when it came from the cache), the ride evaluation, what followed it (tables, files,
    plots), and the process so far (its start-up, imports and reading the inputs included, and
    TraCI's SUMO processes)."""
    spent = {}
    for label, record in records.items():
        simulated = not (label == "baseline" and cached)
        spent[f"{label}_simulation"] = record.cpu_s if simulated else None
        spent[f"{label}_controller"] = record.controller_cpu_s if simulated else None
    now_s = process_cpu_s()
    return spent | {
        "ride_evaluation": evaluation_s,
        "tables_and_files": now_s - evaluation_start_s - evaluation_s,
        "process": now_s,
    }


def _metadata(scenario, records, crossings, vehicle_model, sumo_dir, routes):
    """``run.json`` but for the parts of the run's end; ``sumo_dir``: where the result's
    SUMO outputs end up (absolute), ``routes``: the demand file written, if any."""
    hump_record = records["humps"]
    return {
        **provenance(),
        "sumo_version": hump_record.sumo_version,
        "scenario": str(scenario.path),
        "seed": scenario.seed,
        "resolved": {
            "name": scenario.name,
            "begin_s": scenario.begin_s,
            "duration_s": scenario.duration_s,
            "end_s": scenario.end_s,
            "step_length_s": scenario.step_length_s,
            "motion": hump_record.motion,
            "net": str(scenario.net),
            "sumocfg": str(scenario.sumocfg) if scenario.sumocfg else None,
            "route_files": [str(p) for p in scenario.route_files],
            "additional_files": [str(p) for p in scenario.additional_files],
            "sumo_options": list(scenario.sumo_options),
            "humps_files": [str(p) for p in scenario.humps_files],
            "flows": [vars(f) | {"edges": list(f.edges)} for f in scenario.flows],
            "vtypes": scenario.vtypes,
            "ride_class_by_vtype": scenario.ride_class_by_vtype,
            "ride_class_by_vclass": scenario.ride_class_by_vclass,
            "driver": scenario.driver.to_dict(),
            "thresholds": {t.name: t.record() for t in scenario.thresholds},
            "corridor_edges": list(scenario.corridor_edges),
            "capture": {"approach_m": scenario.approach_m, "radius_m": scenario.radius_m},
            "ride_solver_dt_s": ride.DEFAULT_DT_S,
            "vehicles": {
                rc: {"kind": v.kind, "name": v.name, "source": v.source, **flat_parameters(v)}
                for rc in sorted(set(crossings.ride_class))
                if len(crossings)
                for v in [scenario.vehicle(rc, vehicle_model)]
            },
        },
        "sumo_command": pasteable_command(
            scenario, None if routes is None else sumo_dir / routes.name, sumo_dir
        ),
        "crossings": int(len(crossings)),
        "excluded": {
            label: vars(record.counts) | {"no_ride_model": sum(record.no_ride_model.values())}
            for label, record in records.items()
        },
        "no_ride_model_by_vclass": {
            label: record.no_ride_model for label, record in records.items()
        },
    }


# --- per-crossing evaluation ---------------------------------------------------------------


def crossing_speeds(
    traces: Iterable[CrossingTrace], humps: Iterable[hump_files.Hump], motion: str = "euler"
) -> pd.DataFrame:
    """Kinematics of each trace: entry time [s], minimum and mean speed over the hump [km/h]
    (:func:`humpsim.ride.trace_kinematics`, all traces over humps of one length at once,
    along SUMO's ``motion`` between steps, :data:`humpsim.ride.MOTIONS`)."""
    columns = [
        "vehicle_id",
        "hump_id",
        "entry_time_s",
        "crossing_speed_min_kmh",
        "crossing_speed_mean_kmh",
    ]
    lengths = {h.id: h.profile.length_m for h in humps}
    by_length: dict[float, list] = {}
    for trace in traces:
        by_length.setdefault(lengths[trace.hump_id], []).append(trace)
    tables = []
    for length_m, group in by_length.items():
        kinematics = ride.trace_kinematics(group, length_m, motion)
        duration_s = np.maximum(kinematics.exit_time_s - kinematics.entry_time_s, 1e-9)
        tables.append(
            pd.DataFrame(
                {
                    "vehicle_id": [t.vehicle_id for t in group],
                    "hump_id": [t.hump_id for t in group],
                    "entry_time_s": kinematics.entry_time_s,
                    "crossing_speed_min_kmh": kinematics.min_speed_ms * 3.6,
                    "crossing_speed_mean_kmh": length_m / duration_s * 3.6,
                }
            )
        )
    return pd.concat(tables, ignore_index=True) if tables else pd.DataFrame(columns=columns)


TRACE_BATCH_S = 2000.0
"""Time [s] the traces of one call of the ride solver span in all: 1e6 road samples of 2 ms
(about 8 MB an axle), so that a city's tens of thousands of crossings, queues on the humps
included, are evaluated in bounded memory and far from the solver's per-call limit."""


def trace_batches(
    index: Sequence[int], traces: Sequence[CrossingTrace], budget_s: float
) -> list[list[int]]:
    """``index`` (positions in ``traces``) cut, in order, into runs whose traces span at most
    ``budget_s`` [s] in all (first to last sample; a longer trace makes a run of its own)."""
    batches: list[list[int]] = [[]]
    spent_s = 0.0
    for i in index:
        times = traces[i].time_s
        span_s = float(times[-1] - times[0]) if len(times) else 0.0
        if batches[-1] and spent_s + span_s > budget_s:
            batches.append([])
            spent_s = 0.0
        batches[-1].append(int(i))
        spent_s += span_s
    return [batch for batch in batches if batch]


def evaluate_crossings(
    traces: Sequence[CrossingTrace],
    humps: Sequence[hump_files.Hump],
    scenario: scenario_files.Scenario,
    vehicle_model: str | None = None,
    motion: str = "euler",
) -> pd.DataFrame:
    """One row per vehicle and hump, in the order of arrival at the hump: who, where, speeds,
    ride metrics and one ``exceeds_<threshold>`` flag per configured threshold
    (:func:`exceedances`).

    Traces are evaluated in batches of one hump design and one ride class (each cut to at most
    :data:`TRACE_BATCH_S` of traces, :func:`trace_batches`), on each class's
    vehicle model (``scenario.vehicle``: the scenario's ``[vehicles]``, of kind
    ``vehicle_model`` if given), each trace's path between SUMO's steps reconstructed as SUMO moved
    it (``motion``, :data:`humpsim.ride.MOTIONS`). Metrics (:class:`humpsim.ride.RideResult`): first
    ``rated_<metric>`` (the worst of the class's rated occupants: comparable across classes),
    then ``<occupant>_<metric>`` and ``<axle>_<metric>`` of each class's outputs (empty in
    the rows of classes without that output)."""
    by_id = {h.id: h for h in humps}
    design = {h.id: h.design for h in humps}  # a hump's design name is formatted on each use
    speeds = crossing_speeds(traces, humps, motion)
    frame = pd.DataFrame(
        {
            "vehicle_id": [t.vehicle_id for t in traces],
            "vtype": [t.vtype for t in traces],
            "vclass": [t.vclass for t in traces],
            "ride_class": [t.ride_class for t in traces],
            "hump_id": [t.hump_id for t in traces],
            "design": [design[t.hump_id] for t in traces],
            "emergency": [t.emergency for t in traces],
            "desired_speed_kmh": [t.desired_speed_ms * 3.6 for t in traces],
            "target_speed_kmh": [t.target_speed_ms * 3.6 for t in traces],
            "approach_speed_kmh": [t.approach_speed_ms * 3.6 for t in traces],
        }
    )
    rated = [f"rated_{m}" for m in ride.OCCUPANT_METRICS]
    if frame.empty:
        columns = [
            "vehicle_id",
            "vtype",
            "vclass",
            "ride_class",
            "hump_id",
            "design",
            "emergency",
            "desired_speed_kmh",
            "target_speed_kmh",
            "approach_speed_kmh",
            "entry_time_s",
            "crossing_speed_min_kmh",
            "crossing_speed_mean_kmh",
            *rated,
            *(f"exceeds_{t.name}" for t in scenario.thresholds),
        ]
        return pd.DataFrame(columns=columns)
    # Each metric's column over all traces, filled batch by batch (empty, NaN or NA, in the
    # rows of classes without that output).
    metrics: dict[str, np.ndarray] = {}
    groups = frame.groupby(["design", "ride_class"], sort=True).indices
    for (_design, ride_class), index in groups.items():
        profile = by_id[frame.hump_id.iloc[index[0]]].profile
        vehicle = scenario.vehicle(ride_class, vehicle_model)
        for batch in trace_batches(index, traces, TRACE_BATCH_S):
            # CrossingTrace has SpeedTrace's fields: time_s, position_m, speed_ms.
            result = ride.speed_traces(profile, vehicle, [traces[i] for i in batch], motion=motion)
            for name, values in result.metrics.items():
                if name not in metrics:
                    metrics[name] = np.full(len(traces), np.nan)
                metrics[name][batch] = values
    outputs = sorted(set(metrics) - set(rated))
    metric_columns: dict[str, object] = {}
    for name in rated + outputs:
        column = metrics[name]
        if name.endswith("_wheel_lift_off"):
            missing = np.isnan(column)
            boolean = pd.arrays.BooleanArray(np.where(missing, 0.0, column) != 0, missing)
            metric_columns[name] = boolean
        else:
            metric_columns[name] = column
    frame = frame.merge(speeds, on=["vehicle_id", "hump_id"])
    # Time gap to the vehicle ahead at the same hump: spot-speed surveys keep free-flowing
    # vehicles (headway of 4-5 s or more) apart from those held up by a leader.
    frame["headway_s"] = frame.sort_values("entry_time_s").groupby("hump_id").entry_time_s.diff()
    frame = pd.concat([frame, pd.DataFrame(metric_columns)], axis=1)
    for threshold in scenario.thresholds:
        frame[f"exceeds_{threshold.name}"] = exceedances(frame, threshold)
    # In the order of arrival at each hump: the same rows in the same order whatever order the
    # simulation finished its traces in (libsumo and TraCI report a step's vehicles apart).
    return frame.sort_values(["entry_time_s", "hump_id", "vehicle_id"], kind="stable").reset_index(
        drop=True
    )


def exceedances(crossings: pd.DataFrame, threshold: comfort.Threshold) -> pd.Series:
    """Whether each crossing is above ``threshold`` (strictly: a crossing at the limit meets
    it), on its column of ``crossings`` (:attr:`humpsim.comfort.Threshold.column`). Crossings
    without that output (a class without the occupant the threshold names) are missing
    (nullable booleans), not counted either way."""
    values = (
        crossings[threshold.column].astype(float)
        if threshold.column in crossings
        else pd.Series(np.nan, index=crossings.index)
    )
    above = values > threshold.limit
    if not values.isna().any():
        return above
    return above.astype("boolean").mask(values.isna())


def threshold_notes(
    thresholds: Iterable[comfort.Threshold], ride_classes: Iterable[str]
) -> list[str]:
    """How to read the exceedance rates of ``thresholds`` in a result with ``ride_classes``:
    per threshold what it is measured on and what is typical (the share of free-flowing cars
    above it on the BRRC reference hump, :func:`humpsim.drivers.threshold_exceedance_share`,
    default driver model), and for classes in an assumed cab
    (:data:`humpsim.vehicles.ASSUMED_CABS`) why their rates sit near 100 %."""
    from ..drivers import threshold_exceedance_share
    from ..profiles import make_profile
    from ..vehicles import ASSUMED_CABS

    thresholds = list(thresholds)
    reference = make_profile(**comfort.BRRC_REFERENCE_HUMP)
    hump = "the BRRC reference hump (sinusoidal, 0.12 m x 4.8 m, built for 30 km/h"
    car_shares = [threshold_exceedance_share(reference, t, "passenger") for t in thresholds]
    notes = [
        f"{threshold.describe()}; typical: {100 * share:.0f} % of free-flowing cars exceed it "
        f"on {hump}; driver model, 50 km/h street)."
        if share == share
        else f"{threshold.describe()}; no typical value: cars have no such output."
        for threshold, share in zip(thresholds, car_shares)
    ]
    for ride_class in sorted(set(ride_classes) & set(ASSUMED_CABS)):
        compared = ""
        if thresholds and car_shares[0] == car_shares[0]:
            drivers, crews = (
                threshold_exceedance_share(reference, thresholds[0], ride_class, emergency=e)
                for e in (False, True)
            )
            compared = (
                f" (on the reference hump {100 * drivers:.0f} % of its drivers' crossings "
                f"exceed {thresholds[0].name} and {100 * crews:.0f} % of its emergency "
                f"crews', against {100 * car_shares[0]:.0f} % of cars')"
            )
        notes.append(
            f"{ride_class}: its occupants sit in an assumed cab ({ASSUMED_CABS[ride_class]}; "
            "no published measurement of such a cab and seat), so its rates are indicative "
            f"only, and sit near 100 % where a car's are moderate{compared}."
        )
    return notes


# --- corridor: travel time, delay, speed profile ------------------------------------------


def corridor_tables(
    scenario: scenario_files.Scenario,
    net: sumolib.net.Net,
    humps: Sequence[hump_files.Hump],
    records: dict[str, SimulationRecord],
) -> dict:
    """Speed along the corridor (percentile bands per 10 m, with and without humps), speeds
    midway between consecutive humps (summaries, and per vehicle: a simulated spot-speed
    survey as ``humpsim calibrate`` reads one), and per-vehicle corridor travel times and
    delays."""
    edges = list(scenario.corridor_edges)
    empty = {
        "profile": pd.DataFrame(
            columns=["run", "distance_m", "p15_kmh", "p50_kmh", "p85_kmh", "mean_kmh", "count"]
        ),
        "midway": pd.DataFrame(
            columns=["run", "after_hump", "distance_m", "mean_kmh", "p85_kmh", "count"]
        ),
        "spot_midway": pd.DataFrame(
            columns=["run", "after_hump", "distance_m", "vehicle_id", "time_s", "speed_kmh"]
        ),
        "travel": pd.DataFrame(
            columns=[
                "vehicle_id",
                "vtype",
                "emergency",
                "humps_crossed",
                "travel_time_s",
                "baseline_travel_time_s",
                "delay_s",
            ]
        ),
        "hump_distances_m": {},
    }
    if not edges:
        return empty
    starts = hump_files.chain_starts_m(net, edges)
    hump_at = {
        h.id: starts[h.edge_id] + h.pos_m + h.profile.length_m / 2
        for h in humps
        if h.edge_id in starts
    }
    ordered = sorted(hump_at.items(), key=lambda item: item[1])
    midpoints = [(a, (xa + xb) / 2) for (a, xa), (_, xb) in zip(ordered, ordered[1:])]
    profiles, midway, spot, durations = [], [], [], {}
    for label, record in records.items():
        fcd = _read_fcd(record.fcd, starts)
        if fcd.empty:
            continue
        fcd["bin_m"] = (fcd.distance_m // 10) * 10 + 5
        grouped = fcd.groupby("bin_m").speed_kmh
        profiles.append(
            pd.DataFrame(
                {
                    "run": label,
                    "distance_m": grouped.quantile(0.5).index,
                    "p15_kmh": grouped.quantile(0.15).to_numpy(),
                    "p50_kmh": grouped.quantile(0.5).to_numpy(),
                    "p85_kmh": grouped.quantile(0.85).to_numpy(),
                    "mean_kmh": grouped.mean().to_numpy(),
                    "count": grouped.size().to_numpy(),
                }
            )
        )
        tracks = _tracks(fcd)
        for hump_id, distance in midpoints:
            ids, times, at = _speeds_at(tracks, distance)
            spot.append(
                pd.DataFrame(
                    {
                        "run": label,
                        "after_hump": hump_id,
                        "distance_m": distance,
                        "vehicle_id": ids,
                        "time_s": times,
                        "speed_kmh": at,
                    }
                )
            )
            if len(at):
                midway.append(
                    {
                        "run": label,
                        "after_hump": hump_id,
                        "distance_m": distance,
                        "mean_kmh": at.mean(),
                        "p85_kmh": np.percentile(at, 85),
                        "count": len(at),
                    }
                )
        durations[label] = _corridor_times(
            tracks, starts[edges[-1]] + net.getEdge(edges[-1]).getLength()
        )
    if "humps" not in durations:
        return empty | {"hump_distances_m": hump_at}
    travel = durations["humps"].merge(
        durations.get("baseline", pd.DataFrame(columns=["vehicle_id", "duration_s"])).rename(
            columns={"duration_s": "baseline_travel_time_s"}
        ),
        on="vehicle_id",
        how="left",
    )
    travel = travel.rename(columns={"duration_s": "travel_time_s"})
    travel["delay_s"] = travel.travel_time_s - travel.baseline_travel_time_s
    traces = [t for record in records.values() for t in record.traces]
    who = {t.vehicle_id: (t.vtype, t.emergency) for t in traces}  # emergency: its vClass
    travel["vtype"] = travel.vehicle_id.map(lambda v: who.get(v, ("", False))[0])
    travel["emergency"] = travel.vehicle_id.map(lambda v: who.get(v, ("", False))[1])
    crossed = pd.Series([t.vehicle_id for t in records["humps"].traces]).value_counts()
    travel["humps_crossed"] = travel.vehicle_id.map(crossed).fillna(0).astype(int)
    return {
        "profile": pd.concat(profiles, ignore_index=True) if profiles else empty["profile"],
        "midway": pd.DataFrame(midway, columns=empty["midway"].columns),
        "spot_midway": pd.concat(spot, ignore_index=True) if spot else empty["spot_midway"],
        "travel": travel,
        "hump_distances_m": hump_at,
    }


def _read_fcd(path, starts):
    """SUMO's FCD CSV on the corridor edges with the distance along the corridor [m]."""
    columns = ["timestep_time", "vehicle_id", "vehicle_speed", "vehicle_pos", "vehicle_lane"]
    frame = pd.read_csv(path, sep=";")
    if not set(columns) <= set(frame.columns):  # no vehicle seen at all: a time column only
        frame = pd.DataFrame(
            {
                name: pd.Series(dtype=str if name in ("vehicle_id", "vehicle_lane") else float)
                for name in columns
            }
        )
    frame = frame[columns].dropna()
    # A lane's id is its edge's and "_<index>": split once per lane, not once per record.
    lane_edge = {lane: lane.rsplit("_", 1)[0] for lane in frame.vehicle_lane.unique()}
    edge = frame.vehicle_lane.map(lane_edge)
    frame = frame[edge.isin(starts.keys())]
    return pd.DataFrame(
        {
            "time_s": frame.timestep_time.astype(float),
            "vehicle_id": frame.vehicle_id,
            # as floats also when no vehicle was seen (an empty column keeps the ids' dtype)
            "distance_m": edge[frame.index].map(starts).astype(float) + frame.vehicle_pos,
            "speed_kmh": frame.vehicle_speed * 3.6,
        }
    )


def _tracks(fcd):
    """Each vehicle's records in ``fcd`` (:func:`_read_fcd`) as (vehicle id, times [s],
    distances [m], speeds [km/h]), vehicles in the order of their ids, each one's records in
    the file's order: what ``fcd.groupby("vehicle_id")`` yields, split once for every use."""
    codes, ids = pd.factorize(fcd.vehicle_id, sort=True)
    order = np.argsort(codes, kind="stable")
    ends = np.cumsum(np.bincount(codes, minlength=len(ids)))[:-1]

    def split(column):
        return np.split(fcd[column].to_numpy()[order], ends)

    return list(zip(ids, split("time_s"), split("distance_m"), split("speed_kmh")))


def _speeds_at(tracks, distance_m):
    """(vehicle ids, times [s], speeds [km/h]) of the vehicles that passed ``distance_m``,
    interpolated in position (``tracks``: :func:`_tracks`): a spot-speed survey there."""
    rows = [
        (vehicle_id, np.interp(distance_m, d, t), np.interp(distance_m, d, speed_kmh))
        for vehicle_id, t, d, speed_kmh in tracks
        if d.size > 1 and d[0] <= distance_m <= d[-1] and np.all(np.diff(d) >= 0)
    ]
    ids, times, speeds = zip(*rows) if rows else ((), (), ())
    return list(ids), np.asarray(times, dtype=float), np.asarray(speeds, dtype=float)


def _corridor_times(tracks, corridor_length_m, margin_m=30.0):
    """Time [s] each vehicle took from ``margin_m`` after the corridor's start to ``margin_m``
    before its end, interpolated in SUMO's FCD (1 s records; ``tracks``: :func:`_tracks`);
    only vehicles that drove that whole stretch within the simulation (the margins let
    vehicles enter and leave at the ends' junctions)."""
    start, end = margin_m, corridor_length_m - margin_m
    rows = []
    for vehicle_id, t, d, _ in tracks:
        if d[0] <= start and d[-1] >= end and np.all(np.diff(d) >= 0):
            rows.append((vehicle_id, np.interp(end, d, t) - np.interp(start, d, t)))
    return pd.DataFrame(rows, columns=["vehicle_id", "duration_s"])


# --- summaries ----------------------------------------------------------------------------

NO_CORRIDOR = (
    "no [corridor] edges in the scenario: corridor travel time and delay, speeds midway "
    "between humps, emergency delay per hump, speed_along_corridor.png/.csv and "
    "spot_speeds_midway.csv are left out (name a chain of edges in driving order in "
    "[corridor] edges to get them)"
)
"""What a run without a corridor leaves out, and why (``run.json`` ``left_out``, printed)."""

HUMP_COLUMNS = ["hump_id", "declared_as", "edge_id", "lane_id", "pos_m", "design"]
"""Where each row of :func:`summarise_humps` is: the directional hump, the POI of the hump
file it comes from (the same id, or the declared hump of a both-directions copy), its edge,
lane, lane position of the leading edge [m] and design."""


def summarise_humps(
    crossings: pd.DataFrame, humps: Sequence[hump_files.Hump], thresholds: Sequence[str]
) -> pd.DataFrame:
    """:func:`summarise` per hump with a row for every directional hump of ``humps``, in
    their order, where it is (:data:`HUMP_COLUMNS`) first: a hump no vehicle crossed has
    0 crossings (and no speeds or rates), it is not left out."""
    where = pd.DataFrame(
        [(h.id, h.reverse_of or h.id, h.edge_id, h.lane_id, h.pos_m, h.design) for h in humps],
        columns=HUMP_COLUMNS,
    )
    table = where.merge(summarise(crossings, "hump_id", thresholds), on="hump_id", how="left")
    table["crossings"] = table.crossings.fillna(0).astype(int)
    return table


def hump_counts(humps: Sequence[hump_files.Hump], by_hump: pd.DataFrame) -> dict:
    """What the humps of a run count: ``declared`` (the POIs of its hump files),
    ``directional`` (one per direction served: a both-directions hump counts twice, as its
    rows of ``summary_by_hump.csv`` do), of those ``crossed`` (at least one crossing
    evaluated) and ``no_traffic`` (none: the ids)."""
    idle = by_hump.hump_id[by_hump.crossings == 0].tolist()
    return {
        "declared": sum(h.reverse_of is None for h in humps),
        "directional": len(humps),
        "crossed": len(humps) - len(idle),
        "no_traffic": idle,
    }


def describe_hump_counts(counts: dict) -> str:
    """One line for people on :func:`hump_counts`."""
    declared, directional = counts["declared"], counts["directional"]
    idle = len(counts["no_traffic"])
    return (
        f"humps: {declared} in the hump file(s)"
        + (
            f", {directional} directional ({directional - declared} serve both directions)"
            if directional != declared
            else ""
        )
        + f"; {counts['crossed']} of the {directional} crossed by traffic"
        + (f", {idle} carried none (0 crossings in summary_by_hump.csv)" if idle else "")
    )


def summarise(
    crossings: pd.DataFrame, by: str, thresholds: Sequence[str], corridor: dict | None = None
) -> pd.DataFrame:
    """Counts, mean and 85th-percentile crossing speed, speed reduction against the baseline,
    mean peak acceleration at the rated occupants [g], exceedance rate per threshold (the
    share of crossings above it, among those measured on its output) per value of column ``by``;
    given the ``corridor`` tables and ``by="design"``, also corridor travel time and delay,
    speeds midway between humps and emergency-vehicle delay per hump."""
    columns = [
        by,
        "crossings",
        "mean_crossing_speed_kmh",
        "v85_crossing_speed_kmh",
        "mean_baseline_speed_kmh",
        "mean_speed_reduction_kmh",
        "mean_rated_peak_accel_g",
        *(f"exceedance_rate_{t}" for t in thresholds),
    ]
    if crossings.empty:
        return pd.DataFrame(columns=columns)
    grouped = crossings.groupby(by)
    table = pd.DataFrame(
        {
            "crossings": grouped.size(),
            "mean_crossing_speed_kmh": grouped.crossing_speed_mean_kmh.mean(),
            "v85_crossing_speed_kmh": grouped.crossing_speed_mean_kmh.quantile(0.85),
            "mean_baseline_speed_kmh": grouped.baseline_speed_kmh.mean(),
            "mean_speed_reduction_kmh": (
                crossings.baseline_speed_kmh - crossings.crossing_speed_mean_kmh
            )
            .groupby(crossings[by])
            .mean(),
            "mean_rated_peak_accel_g": grouped.rated_peak_accel_g.mean(),
            **{
                f"exceedance_rate_{t}": crossings[f"exceeds_{t}"]
                .astype(float)
                .groupby(crossings[by])
                .mean()
                for t in thresholds
            },
        }
    ).reset_index()
    if by == "design" and corridor is not None:
        travel, midway = corridor["travel"], corridor["midway"]
        paired = travel.dropna(subset=["delay_s"])  # in both runs: one set for every figure
        normal = paired[~paired.emergency.astype(bool)]
        emergency = paired[paired.emergency.astype(bool) & (paired.humps_crossed > 0)]
        humps_run = midway[midway.run == "humps"]
        base_run = midway[midway.run == "baseline"]
        extra = {
            "corridor_vehicles": len(normal),
            "mean_travel_time_s": normal.travel_time_s.mean(),
            "mean_baseline_travel_time_s": normal.baseline_travel_time_s.mean(),
            "mean_delay_s": normal.delay_s.mean(),
            "mean_midway_speed_kmh": humps_run.mean_kmh.mean(),
            "v85_midway_speed_kmh": humps_run.p85_kmh.mean(),
            "baseline_mean_midway_speed_kmh": base_run.mean_kmh.mean(),
            "emergency_vehicles": len(emergency),
            "emergency_delay_per_hump_s": (emergency.delay_s / emergency.humps_crossed).mean(),
        }
        # Corridor figures belong to the corridor's design when it has one design.
        for key, value in extra.items():
            table[key] = value if len(table) == 1 else np.nan
    return table
