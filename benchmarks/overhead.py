"""Overhead of humpsim's hump run against SUMO's own hump model and against plain SUMO.

On the corridor, the city and any real scenario added.

Run by hand, pinned to one core so that the SUMO subprocesses and the in-process libsumo
run compete for the same CPU the same way::

    taskset -c 0 python benchmarks/overhead.py [--repeat 3] [--scenario corridor city]
    taskset -c 0 python benchmarks/overhead.py --add-scenario bologna=path/to/bologna.toml
    taskset -c 0 python benchmarks/overhead.py --profile city     # where the time goes

Per scenario (scenarios/corridor.toml, scenarios/city.toml, and each ``--add-scenario
NAME=TOML``), with the route file generated once by ``scenario.write_demand`` and shared by
every variant (same seed, step length and end time, since every command line comes from
``simulate.sumo_command``):

plain sumo, no outputs
    ``sumolib.checkBinary("sumo")`` in a subprocess, humpsim's command line with its output
    options (tripinfo, FCD) removed.
plain sumo, outputs
    The same with the tripinfo and FCD outputs humpsim adds (FCD every 1 s on the corridor
    edges).
split-edge sumo
    SUMO's own way of modelling the same humps (the SUMO maintainers' advice in sumo issue
    #17501, :func:`build_split_edge_model`): plain sumo with the same outputs on the network
    with every humped edge split by netconvert at each hump's leading and trailing edges, the
    hump piece's speed limit humpsim's mean crossing speed at that hump (from an untimed hump
    run), the routes, stops and detectors moved onto the pieces. The hump run's target is at
    most 1.15x this.
humpsim (libsumo)
    The hump run: ``run_simulation(control=True)`` (libsumo start with the network load,
    controller set-up, the step loop with the controller, close) plus ``evaluate_crossings``
    of its traces. The baseline run, the set-up shared with it (reading network and
    humps, writing the demand) and the process start-up (imports, loading the ride solver's
    compiled code: :func:`humpsim.ride.load_compiled_code`) are excluded. The controller's own
    CPU time (``SimulationRecord.controller_cpu_s``, its step timed by run_simulation) is
    reported beside it.
humpsim (traci)
    The same with ``use_traci=True``, corridor only, with ``--traci``.
humpsim run, whole
    A whole ``humpsim run SCENARIO --no-plots --no-baseline-cache`` as a user runs it (start-up,
    baseline, hump run, ride evaluation, tables), in a subprocess, at the scenario's own step;
    against what a user would run instead: plain sumo without humps plus the split-edge model,
    both with the whole run's outputs (tripinfo, corridor FCD, edge data with emissions and
    with noise on the humped streets), timed as their own variants (target <= 1.3).
humpsim run, cached baseline
    The same with ``--baseline-cache`` holding the scenario's baseline already (filled once,
    untimed): the baseline is read, not simulated; against the split-edge run alone.

Times are CPU seconds (user + system of the process and its children, so SUMO's own
subprocess counts for traci and plain sumo) and wall seconds; the ratio is taken on CPU time,
which other load on a shared machine inflates less (under ``taskset -c 0`` wall time also
counts the time spent waiting for the core; in a VM even CPU time varies by some 10 % then).

Once per scenario, outside the table, a bare libsumo step loop (no humps, no outputs) counts
the vehicle-steps without humps, and one more, untimed hump run counts them with humps:
vehicles slowed by humps stay longer in the network, which costs SUMO time by itself.

Every humpsim run is a fresh worker process (this script with ``--worker``), as one
``humpsim run`` is: libsumo allows one simulation per process, and the ride solver's caches
start cold as in a real run. Workers import everything and load the compiled code first
(:func:`humpsim.ride.load_compiled_code`) and time only the run itself.
Variants are interleaved (each repeat runs every variant once, the order rotating between
repeats); the tables show the fastest of the repeats (other load only ever slows a run), and
each repeat's own ratio (sorted) beside them.

``--profile SCENARIO`` runs one hump run with per-call timers on the SUMO step, the
controller's step and the libsumo calls it makes, then one under cProfile (the top functions
are printed and the full profile written as a .prof file).

``--place-city-humps`` rewrites scenarios/city.humps.add.xml (see scenarios/city.toml) with
``humps.place_humps``.
"""

from __future__ import annotations

import argparse
import cProfile
import io
import json
import os
import platform
import pstats
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import sumo  # noqa: F401  sets SUMO_HOME before sumolib/libsumo are imported
import sumolib

from humpsim.profiles import make_profile
from humpsim.ride import load_compiled_code
from humpsim.traffic import humps as hump_files
from humpsim.traffic import network_outputs
from humpsim.traffic import scenario as scenario_files
from humpsim.traffic.network_outputs import meandata_paths
from humpsim.traffic.simulate import run_window, still_running, sumo_command

ROOT = Path(__file__).resolve().parents[1]
SCENARIOS = {
    "corridor": ROOT / "scenarios" / "corridor.toml",
    "city": ROOT / "scenarios" / "city.toml",
}
CITY_NET = ROOT / "networks" / "city.net.xml"
CITY_HUMPS = ROOT / "scenarios" / "city.humps.add.xml"
SPLIT_EDGE_TARGET_RATIO = 1.15  # the hump run over SUMO's split-edge model of the humps
# A whole humpsim run over the two plain sumo runs a user would run instead (no humps; SUMO's
# split-edge humps), with the same outputs; with a cached baseline, over the split-edge run.
WHOLE_TARGET_RATIO = 1.3
CACHED_TARGET_RATIO = 1.3

# Output options of sumo_command, each followed by its value: removed for the "no outputs" run.
_OUTPUT_OPTIONS = (
    "--tripinfo-output",
    "--fcd-output",
    "--device.fcd.period",
    "--fcd-output.filter-edges.input-file",
    "--fcd-output.attributes",
)


# --- the city's humps -----------------------------------------------------------------------


def _city_row(row):
    """Edge ids of city row ``row`` (along x), west to east."""
    cols = "ABCDEFGHIJ"
    return [f"{cols[i]}{row}{cols[i + 1]}{row}" for i in range(len(cols) - 1)]


def _city_column(col):
    """Edge ids of city column ``col`` (a letter, along y), south to north."""
    return [f"{col}{j}{col}{j + 1}" for j in range(9)]


def place_city_humps(path=CITY_HUMPS):
    """Write the city's hump file: two arterials and four residential streets, both directions.

    Returns the list of placed humps (with their opposite-direction copies).
    """
    net = hump_files.load_net(CITY_NET)
    table = make_profile("flat-top", 0.075, 6.0, plateau_m=2.0)
    hump = make_profile("sinusoidal", 0.10, 3.7)
    chains = [  # (id prefix, edges, profile, spacing, offset)
        ("a4-", _city_row(4), table, 160.0, 80.0),
        ("aE-", _city_column("E"), table, 160.0, 80.0),
        ("r2-", _city_row(2), hump, 80.0, 40.0),
        ("r6-", _city_row(6), hump, 80.0, 40.0),
        ("rC-", _city_column("C"), hump, 160.0, 80.0),
        ("rG-", _city_column("G"), hump, 160.0, 80.0),
    ]
    placed = []
    for prefix, edges, profile, spacing_m, offset_m in chains:
        report = hump_files.place_humps(
            net,
            edges,
            spacing_m,
            profile,
            offset_m=offset_m,
            both_directions=True,
            id_prefix=prefix,
        )
        for note in report.notes:
            print(f"note: {prefix}: {note}", file=sys.stderr)
        placed += report.humps
    hump_files.write_humps(placed, path)
    hump_files.read_humps(path, net, net_name=CITY_NET.name)  # validates: no overlaps etc.
    return placed


# --- plain sumo ------------------------------------------------------------------------------


def plain_command(scenario, routes, out_dir, outputs, noise_edges=()):
    """humpsim's sumo command line for ``scenario``, with or without its output options (with
    them, noise on ``noise_edges``)."""
    command = sumo_command(scenario, routes, out_dir, "plain.", noise_edges=noise_edges)
    if outputs:
        return command
    stripped, skip = [], False
    for arg in command:
        if skip:
            skip = False
        elif arg in _OUTPUT_OPTIONS:
            skip = True
        else:
            stripped.append(arg)
    # and the edge data outputs' additional file (humpsim.traffic.network_outputs)
    edge_data = str(meandata_paths(out_dir, "plain.")[0])
    at = stripped.index("-a")
    others = [p for p in stripped[at + 1].split(",") if p != edge_data]
    return stripped[:at] + (["-a", ",".join(others)] if others else []) + stripped[at + 2 :]


def timed_process(command, what):
    """Run ``command`` to its end: its wall and CPU seconds (the child's own, from wait4);
    its output, on failure, in the error naming ``what``."""
    with tempfile.TemporaryFile("w+") as log:
        start = time.perf_counter()
        process = subprocess.Popen(command, stdout=log, stderr=subprocess.STDOUT)
        _, status, usage = os.wait4(process.pid, 0)
        elapsed = time.perf_counter() - start
        if os.waitstatus_to_exitcode(status) != 0:
            log.seek(0)
            raise RuntimeError(f"{what} failed:\n{' '.join(command)}\n{log.read()}")
    return {"total_s": elapsed, "total_cpu_s": usage.ru_utime + usage.ru_stime}


def run_plain(scenario, routes, out_dir, outputs, noise_edges=()):
    command = plain_command(scenario, routes, out_dir, outputs, noise_edges)
    info = timed_process(command, "plain sumo")
    if outputs:
        info["vehicles"] = _count_trips(out_dir / "plain.tripinfo.xml")
    return info


def _count_trips(tripinfo):
    return sum(1 for _ in sumolib.xml.parse_fast(str(tripinfo), "tripinfo", ["id"]))


# --- SUMO's own hump model: split edges ------------------------------------------------------

_PIECE = "~"  # edge piece ids: E (up to the first hump), E~h1 (on it), E~a1 (after it), ...
_POSITION_ATTRIBUTES = ("pos", "startPos", "endPos", "position")


def split_edge_pieces(humps, speeds_ms):
    """Per humped edge, its pieces in order: (start [m], piece id, speed [m/s] or None for
    the edge's own). A hump's piece runs from its leading to its trailing edge, at
    ``speeds_ms[hump id]``."""
    by_edge = {}
    for hump in humps:
        by_edge.setdefault(hump.edge_id, []).append(hump)
    pieces = {}
    for edge_id, on_edge in by_edge.items():
        pieces[edge_id] = [(0.0, edge_id, None)]
        for k, hump in enumerate(sorted(on_edge, key=lambda h: h.pos_m), 1):
            pieces[edge_id].append((hump.pos_m, f"{edge_id}{_PIECE}h{k}", speeds_ms[hump.id]))
            pieces[edge_id].append((hump.end_m, f"{edge_id}{_PIECE}a{k}", None))
    return pieces


def _move_onto_piece(attrib, pieces, length_m, piece_lengths):
    """Move the lane positions of an element (a detector, a stop) onto the piece of a split
    edge they fall on; a stretch (startPos .. endPos) onto the piece holding most of it,
    clipped to it (and to the piece's length in the split network, which netconvert
    measures along the geometry). The piece's id goes to ``attrib["_piece"]``."""
    names = [a for a in _POSITION_ATTRIBUTES if a in attrib]
    values = {
        n: float(attrib[n]) % length_m if float(attrib[n]) < 0 else float(attrib[n]) for n in names
    }
    bounds = [
        (start, end, piece)
        for (start, piece, _), (end, *_) in zip(pieces, pieces[1:] + [(length_m, None, None)])
    ]
    if "startPos" in values and "endPos" in values:
        a, b = values["startPos"], values["endPos"]
        start, end, piece = max(bounds, key=lambda p: min(b, p[1]) - max(a, p[0]))
        values["startPos"], values["endPos"] = max(a, start), min(b, end)
    else:
        first = next(iter(values.values()), 0.0)
        start, end, piece = [p for p in bounds if p[0] <= first][-1]
    room = min(end - start, piece_lengths[piece])
    for name, value in values.items():
        attrib[name] = f"{min(max(value - start, 0.0), room):.3f}"
    attrib["_piece"] = piece


def build_split_edge_model(scenario, net, humps, speeds_ms, routes, out_dir):
    """SUMO's own way of modelling humps (the SUMO maintainers' advice in sumo issue #17501):
    every humped edge split with netconvert at each hump's leading and trailing edges, the
    hump piece's speed limit ``speeds_ms`` (humpsim's mean crossing speed at that hump). The
    scenario's route and additional files are rewritten onto the pieces (routes through a
    split edge drive all its pieces; lane positions on it move to the piece they fall on).
    Returns the scenario to run with plain sumo and its generated demand (``routes``
    rewritten, or None)."""
    import dataclasses
    import xml.etree.ElementTree as ET

    pieces = split_edge_pieces(humps, speeds_ms)
    root = ET.Element("edges")
    for edge_id, parts in pieces.items():
        edge = ET.SubElement(root, "edge", {"id": edge_id})
        speed = net.getEdge(edge_id).getSpeed()
        for (_, before, _), (start, after, piece_speed) in zip(parts, parts[1:]):
            ET.SubElement(
                edge,
                "split",
                {
                    "pos": f"{start:.3f}",
                    "idBefore": before,
                    "idAfter": after,
                    "speed": f"{piece_speed if piece_speed is not None else speed:.4f}",
                },
            )
    patch = out_dir / "split.edg.xml"
    ET.ElementTree(root).write(patch)
    split_net = out_dir / "split.net.xml"
    subprocess.run(
        [
            sumolib.checkBinary("netconvert"),
            "-s",
            str(scenario.net),
            "-e",
            str(patch),
            "-o",
            str(split_net),
            "--no-warnings",
            "true",
        ],
        check=True,
        capture_output=True,
    )
    ids = {edge_id: [p[1] for p in parts] for edge_id, parts in pieces.items()}
    split = sumolib.net.readNet(str(split_net))
    piece_lengths = {p: split.getEdge(p).getLength() for parts in ids.values() for p in parts}

    def expand(edges):
        return " ".join(piece for e in edges.split() for piece in ids.get(e, [e]))

    def rewrite(path):
        tree = ET.parse(path)
        for element in tree.iter():
            attrib = element.attrib
            if "edges" in attrib:
                attrib["edges"] = expand(attrib["edges"])
            if "via" in attrib:
                attrib["via"] = expand(attrib["via"])
            if attrib.get("to") in ids and element.tag in ("trip", "flow", "person", "walk"):
                attrib["to"] = ids[attrib["to"]][-1]
            lane = attrib.get("lane", "")
            edge_id, _, index = lane.rpartition("_")
            if edge_id in pieces:
                length = net.getEdge(edge_id).getLength()
                _move_onto_piece(attrib, pieces[edge_id], length, piece_lengths)
                attrib["lane"] = f"{attrib.pop('_piece')}_{index}"
        target = out_dir / f"split.{Path(path).name}"
        tree.write(target, encoding="UTF-8", xml_declaration=True)
        return target

    native = dataclasses.replace(
        scenario,
        net=split_net,
        route_files=tuple(rewrite(p) for p in scenario.route_files),
        additional_files=tuple(rewrite(p) for p in scenario.additional_files),
        corridor_edges=tuple(expand(" ".join(scenario.corridor_edges)).split()),
    )
    return native, (rewrite(routes) if routes else None)


def run_split_edge(native, routes, out_dir, noise_edges=()):
    """Plain sumo on the split-edge model (``native``, from :func:`build_split_edge_model`,
    ``routes`` its rewritten generated demand), with the hump run's outputs (and noise on
    ``noise_edges``, edges of the split network)."""
    command = sumo_command(native, routes, out_dir, "native.", noise_edges=noise_edges)
    return timed_process(command, "split-edge sumo")


# --- humpsim hump run (worker process) -------------------------------------------------------


def run_worker(args):
    """One hump run in this process; prints a JSON line with the timings."""
    import libsumo  # noqa: F401  imported before timing, as a humpsim run has it loaded
    import traci  # noqa: F401

    from humpsim.traffic.run import evaluate_crossings
    from humpsim.traffic.simulate import Simulation, run_simulation

    load_compiled_code()
    setup_start = time.perf_counter()
    scenario = scenario_files.load_scenario(args.scenario_file)
    inputs = scenario_files.read_run_inputs(scenario)
    humps = inputs.humps
    setup_s = time.perf_counter() - setup_start
    out_dir = Path(args.out_dir)
    args.routes = Path(args.routes) if args.routes else None  # None: no generated demand
    if args.worker == "steps":
        print("RESULT " + json.dumps(_bare_loop(scenario, args.routes, out_dir)))
        return
    use_traci = args.worker == "traci"
    timers = _install_timers() if args.breakdown else None
    counts = None if use_traci else _count_vehicles(per_step=args.count_steps)

    profiler = cProfile.Profile() if args.cprofile else None
    if profiler:
        profiler.enable()
    start, start_cpu = time.perf_counter(), _cpu_s()
    record = run_simulation(
        inputs,
        Simulation("humps.", humps, True, args.routes, out_dir),
        scenario_files.RunOptions(use_traci=use_traci),
    )
    sim_s, sim_cpu_s = time.perf_counter() - start, _cpu_s() - start_cpu
    crossings = evaluate_crossings(record.traces, humps, scenario)
    eval_s = time.perf_counter() - start - sim_s
    eval_cpu_s = _cpu_s() - start_cpu - sim_cpu_s
    if profiler:
        profiler.disable()
        profiler.dump_stats(args.cprofile)

    result = {
        "source": _source_state(),
        "sim_s": sim_s,
        "eval_s": eval_s,
        "total_s": sim_s + eval_s,
        "setup_s": setup_s,
        "sim_cpu_s": sim_cpu_s,
        "eval_cpu_s": eval_cpu_s,
        "total_cpu_s": sim_cpu_s + eval_cpu_s,
        "crossings": len(crossings),
        "traces": len(record.traces),
        "humps": len(humps),
        "declared_humps": sum(h.reverse_of is None for h in humps),
        "vehicles": _count_trips(record.tripinfo),
        "excluded": vars(record.counts),
        "trace_samples": sum(len(t.time_s) for t in record.traces),
    }
    if counts is not None:
        result.update(counts)
    if timers is None:  # the per-call timers would count themselves into it
        result["controller_cpu_s"] = record.controller_cpu_s
    # Each hump's mean crossing speed: the speed limit of its piece in the split-edge model.
    if len(crossings):
        speeds = crossings.groupby("hump_id").crossing_speed_mean_kmh.mean() / 3.6
        result["mean_crossing_speed_ms"] = {
            h.id: float(speeds.get(h.id, speeds.mean())) for h in humps
        }
    if timers is not None:
        result["breakdown"] = {name: {"s": t[0], "calls": t[1]} for name, t in timers.items()}
    print("RESULT " + json.dumps(result))


def _cpu_s():
    """CPU seconds of this process and its reaped children (traci's sumo)."""
    own = os.times()
    return own.user + own.system + own.children_user + own.children_system


def _count_vehicles(per_step):
    """Inserted vehicles of a libsumo run, read once before ``close``; with ``per_step`` also
    the vehicle-steps (two getters after every step, which cost time: untimed runs only)."""
    import libsumo

    counts = {"inserted": 0}
    close = libsumo.close

    def counted_close(*a, **k):
        counts["inserted"] = int(libsumo.simulation.getParameter("", "stats.vehicles.inserted"))
        return close(*a, **k)

    libsumo.close = counted_close
    if per_step:
        counts["vehicle_steps"] = 0
        step, vehicle_count = libsumo.simulationStep, libsumo.vehicle.getIDCount

        def counted_step(*a, **k):
            result = step(*a, **k)
            counts["vehicle_steps"] += vehicle_count()
            return result

        libsumo.simulationStep = counted_step
    return counts


def _last_departure_s(scenario):
    """What a scenario without an end runs until (humpsim.traffic.simulate.run_window)."""
    return None if scenario.end_s is not None else scenario_files.last_departure_s(scenario)


def _bare_loop(scenario, routes, out_dir):
    """libsumo step loop without humps or outputs: time, vehicle-steps, inserted vehicles."""
    import libsumo

    command = plain_command(scenario, routes, out_dir, outputs=False)
    # The window humpsim's runs step through (a scenario without an end: until its demand
    # is done), so that both loops simulate the same time.
    _, end, departing_until = run_window(scenario, _last_departure_s(scenario))
    start, start_cpu = time.perf_counter(), _cpu_s()
    libsumo.start(command)
    vehicle_steps = inserted = 0
    try:
        while still_running(libsumo, end, departing_until):
            libsumo.simulationStep()
            vehicle_steps += libsumo.vehicle.getIDCount()
            inserted += libsumo.simulation.getDepartedNumber()
    finally:
        libsumo.close()
    return {
        "total_s": time.perf_counter() - start,
        "total_cpu_s": _cpu_s() - start_cpu,
        "vehicle_steps": vehicle_steps,
        "inserted": inserted,
    }


def _install_timers():
    """Wrap the SUMO step and the libsumo calls the controller makes in per-call CPU timers."""
    import libsumo

    from humpsim.traffic import controller

    timers = {}

    def timed(name, function):
        timers[name] = [0.0, 0]
        slot = timers[name]

        def wrapper(*a, **k):
            t0 = time.process_time()
            try:
                return function(*a, **k)
            finally:
                slot[0] += time.process_time() - t0
                slot[1] += 1

        return wrapper

    libsumo.simulationStep = timed("simulationStep (SUMO)", libsumo.simulationStep)
    # Every libsumo call a controller may make, and every method of the controller; timers
    # that are never called are left out of the report.
    for module, names in _TIMED_LIBSUMO.items():
        owner = getattr(libsumo, module)
        for name in names:
            if hasattr(owner, name):
                setattr(owner, name, staticmethod(timed(f"{module}.{name}", getattr(owner, name))))
    cls = controller.HumpController
    for name, member in list(vars(cls).items()):
        if callable(member) and not name.startswith("__"):
            label = f"HumpController.{name}" + (" (all)" if name == "step" else "")
            setattr(cls, name, timed(label, member))
    return timers


_TIMED_LIBSUMO = {
    "poi": ("getAllContextSubscriptionResults",),
    "vehicle": (
        "setSpeed",
        "slowDown",
        "getSpeed",
        "getDistance",
        "getDrivingDistance",
        "getRoute",
        "getRoadID",
        "getLanePosition",
        "getTypeID",
        "getVehicleClass",
        "getSpeedFactor",
        "getMaxSpeed",
        "getAccel",
        "getAllowedSpeed",
        "getLength",
        "getAllSubscriptionResults",
        "getSubscriptionResults",
        "subscribe",
        "unsubscribe",
    ),
    "simulation": (
        "getArrivedIDList",
        "getDepartedIDList",
        "getStartingTeleportIDList",
        "getEndingTeleportIDList",
        "getDeltaT",
        "getTime",
    ),
    "inductionloop": ("getLastStepVehicleIDs", "getVehicleData"),
    "lane": ("getLastStepVehicleIDs",),
    "edge": ("getLastStepVehicleIDs",),
}


def run_humpsim(
    scenario_file, routes, out_dir, backend, breakdown=False, cprofile=None, count_steps=False
):
    command = [
        sys.executable,
        __file__,
        "--worker",
        backend,
        "--scenario-file",
        str(scenario_file),
        *(["--routes", str(routes)] if routes else []),
        "--out-dir",
        str(out_dir),
    ]
    if breakdown:
        command.append("--breakdown")
    if breakdown or count_steps:
        command.append("--count-steps")
    if cprofile:
        command += ["--cprofile", str(cprofile)]
    result = subprocess.run(command, capture_output=True, text=True)
    lines = [line for line in result.stdout.splitlines() if line.startswith("RESULT ")]
    if result.returncode != 0 or not lines:
        raise RuntimeError(f"humpsim worker failed:\n{result.stdout}\n{result.stderr}")
    return json.loads(lines[-1][len("RESULT ") :])


# --- a whole humpsim run, as a user runs it ---------------------------------------------------


def run_whole(scenario_file, out_dir, cache=None):
    """``humpsim run`` of ``scenario_file`` in a subprocess (no plots; the baseline from
    ``cache`` if given, else simulated): CPU and wall seconds."""
    command = [
        sys.executable,
        "-m",
        "humpsim.cli",
        "run",
        str(scenario_file),
        "--out",
        str(out_dir / "whole"),
        "--overwrite",
        "--quiet",
        "--no-plots",
    ]
    command += ["--baseline-cache", str(cache)] if cache else ["--no-baseline-cache"]
    timed = timed_process(command, "humpsim run")
    # Where the run's own CPU went, as it records it (run.json cpu_s).
    timed["parts"] = json.loads((out_dir / "whole" / "run.json").read_text())["cpu_s"]
    return timed


def whole_table(results, names, cpu=True):
    """The markdown table of whole runs against what a user would run instead (fastest of the
    repeats), CPU seconds (``cpu``) or wall seconds: plain sumo without humps and SUMO's
    split-edge model of the humps, both with the whole run's outputs (tripinfo, corridor FCD,
    edge data with emissions and noise); with a cached baseline, the split-edge run alone."""
    unit, kind = ("cpu_s", "CPU s") if cpu else ("s", "wall s")
    lines = [
        f"| scenario | step [s] | plain sumo {kind} (no outputs) | plain sumo {kind} (run's "
        f"outputs) | split-edge sumo {kind} (run's outputs) | humpsim run {kind} "
        f"| ratio to the two (target <= {WHOLE_TARGET_RATIO}) | ratio per repeat "
        f"| controllers, ride evaluation | with cached baseline {kind} "
        f"| ratio to split-edge (target <= {CACHED_TARGET_RATIO}) | controller, ride evaluation |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    key = f"total_{unit}"
    for name in names:
        if (name, "whole") not in results:
            continue
        plain = _fastest(results[name, "plain"], key)
        plain_out = _fastest(results[name, "plain+run-outputs"], key)
        split_out = _fastest(results[name, "split-edge+run-outputs"], key)
        whole = _fastest_run(results[name, "whole"], key)
        cached = _fastest_run(results[name, "whole+cache"], key)
        paired = sorted(
            w[key] / (p[key] + n[key])
            for w, p, n in zip(
                results[name, "whole"],
                results[name, "plain+run-outputs"],
                results[name, "split-edge+run-outputs"],
            )
        )
        step = scenario_files.load_scenario(SCENARIOS[name]).step_length_s
        lines.append(
            f"| {name} | {step:g} | {plain:.2f} | {plain_out:.2f} | {split_out:.2f} "
            f"| {whole[key]:.2f} | {whole[key] / (plain_out + split_out):.2f} "
            f"| {' / '.join(f'{r:.2f}' for r in paired)} | {_shares(whole)} "
            f"| {cached[key]:.2f} | {cached[key] / split_out:.2f} | {_shares(cached)} |"
        )
    return "\n".join(lines)


def _shares(run):
    """The controllers' and the ride evaluation's shares of a whole run's CPU time, as the
    run recorded them (run.json cpu_s)."""
    parts = run["parts"]
    controllers = sum(v for k, v in parts.items() if k.endswith("_controller") and v)
    total = run["total_cpu_s"]
    return f"{controllers / total:.0%}, {parts['ride_evaluation'] / total:.0%}"


# --- the benchmark ---------------------------------------------------------------------------


def _prepare(name, work):
    scenario = scenario_files.load_scenario(SCENARIOS[name])
    out_dir = work / name
    out_dir.mkdir(parents=True, exist_ok=True)
    routes = scenario_files.write_demand(scenario, out_dir / "demand.rou.xml")
    return scenario, out_dir, routes


def benchmark(names, repeat, traci, work):
    variants, bare = [], {}
    for name in names:
        scenario, out_dir, routes = _prepare(name, work)
        bare[name] = run_humpsim(SCENARIOS[name], routes, out_dir, "steps")
        counted = run_humpsim(SCENARIOS[name], routes, out_dir, "libsumo", count_steps=True)
        bare[name]["hump_vehicle_steps"] = counted["vehicle_steps"]
        net = hump_files.load_net(scenario.net)
        humps = scenario_files.read_scenario_humps(scenario, net)
        speeds = counted["mean_crossing_speed_ms"]
        native, native_routes = build_split_edge_model(
            scenario, net, humps, speeds, routes, out_dir
        )
        # A whole run's outputs: the hump run's and noise on the humped streets (both runs
        # of `humpsim run` measure it there), on the split network's pieces of those edges.
        noise = network_outputs.noise_edges(net, humps) if scenario.noise_output else []
        pieces = split_edge_pieces(humps, speeds)
        split_noise = [p[1] for e in noise for p in pieces.get(e, [(0.0, e, None)])]
        variants += [
            (
                name,
                "plain",
                lambda s=scenario, r=routes, o=out_dir: run_plain(s, r, o, outputs=False),
            ),
            (
                name,
                "plain+outputs",
                lambda s=scenario, r=routes, o=out_dir: run_plain(s, r, o, outputs=True),
            ),
            (
                name,
                "libsumo",
                lambda n=name, r=routes, o=out_dir: run_humpsim(SCENARIOS[n], r, o, "libsumo"),
            ),
            (
                name,
                "split-edge",
                lambda s=native, r=native_routes, o=out_dir: run_split_edge(s, r, o),
            ),
            (
                name,
                "plain+run-outputs",
                lambda s=scenario, r=routes, o=out_dir, e=noise: run_plain(s, r, o, True, e),
            ),
            (
                name,
                "split-edge+run-outputs",
                lambda s=native, r=native_routes, o=out_dir, e=split_noise: run_split_edge(
                    s, r, o, e
                ),
            ),
        ]
        if traci and name == "corridor":
            variants.append(
                (
                    name,
                    "traci",
                    lambda n=name, r=routes, o=out_dir: run_humpsim(SCENARIOS[n], r, o, "traci"),
                )
            )
        cache = out_dir / "baselines"
        run_whole(SCENARIOS[name], out_dir, cache)  # fills the cache (untimed)
        variants += [
            (name, "whole", lambda n=name, o=out_dir: run_whole(SCENARIOS[n], o)),
            (name, "whole+cache", lambda n=name, o=out_dir, c=cache: run_whole(SCENARIOS[n], o, c)),
        ]
    results = {(name, kind): [] for name, kind, _ in variants}
    for i in range(repeat):
        shift = i % len(variants)
        for name, kind, run in variants[shift:] + variants[:shift]:
            result = run()
            results[name, kind].append(result)
            print(
                f"  repeat {i + 1}/{repeat} {name:9s} {kind:14s} "
                f"cpu {result['total_cpu_s']:7.2f} s  wall {result['total_s']:7.2f} s",
                file=sys.stderr,
                flush=True,
            )
    return results, bare


def _fastest(runs, key):
    """The fastest of the repeats: other load on a shared machine only ever slows a run."""
    return _fastest_run(runs, key)[key]


def _fastest_run(runs, key):
    """The repeat that was fastest by ``key``."""
    return min(runs, key=lambda r: r[key])


def table(results, names, cpu=True):
    """The markdown table of the hump run against SUMO's split-edge model of the same humps
    and against plain sumo (fastest of the repeats), CPU seconds (``cpu``) or wall seconds."""
    unit = "cpu_s" if cpu else "s"
    kind = "CPU s" if cpu else "wall s"
    lines = [
        f"| scenario | vehicles | humps | crossings | plain sumo {kind} (tripinfo+FCD) "
        f"| split-edge sumo {kind} | humpsim hump run {kind} | controller {kind} "
        f"| ride evaluation {kind} | ratio to split-edge (target <= {SPLIT_EDGE_TARGET_RATIO}) "
        f"| ratio per repeat | ratio to plain sumo |",
        "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for name in names:
        if (name, "libsumo") not in results:
            continue
        plain_out = _fastest(results[name, "plain+outputs"], f"total_{unit}")
        native = _fastest(results[name, "split-edge"], f"total_{unit}")
        runs = results[name, "libsumo"]
        first = runs[0]
        total = _fastest(runs, f"total_{unit}")
        # Each repeat's hump run over its own split-edge run: the machine's speed drifts
        # between repeats, and a repeat's runs are close in time.
        paired = sorted(
            run[f"total_{unit}"] / base[f"total_{unit}"]
            for run, base in zip(runs, results[name, "split-edge"])
        )
        per_repeat = " / ".join(f"{r:.2f}" for r in paired)
        controller = (
            f"{min(r['controller_cpu_s'] for r in runs):.2f}" if cpu else "-"
        )  # a CPU timer
        if (name, "traci") in results:
            traci = _fastest(results[name, "traci"], f"total_{unit}")
            lines.append(
                f"| {name} (traci) | | | | | | {traci:.2f} | | | {traci / native:.2f} | | "
                f"{traci / plain_out:.2f} |"
            )
        lines.append(
            f"| {name} | {first['inserted']} | {first['declared_humps']} "
            f"({first['humps']} directional) | {first['crossings']} | {plain_out:.2f} "
            f"| {native:.2f} | {total:.2f} | {controller} "
            f"| {_fastest(runs, f'eval_{unit}'):.2f} | {total / native:.2f} | {per_repeat} "
            f"| {total / plain_out:.2f} |"
        )
    return "\n".join(lines)


def profile(name, work):
    scenario, out_dir, routes = _prepare(name, work)
    plain = run_plain(scenario, routes, out_dir, outputs=True)["total_cpu_s"]
    bare = run_humpsim(SCENARIOS[name], routes, out_dir, "steps")
    timed = run_humpsim(SCENARIOS[name], routes, out_dir, "libsumo", breakdown=True)
    print(f"## {name}: per-call CPU timers\n")
    print(
        f"plain sumo with outputs {plain:.2f} CPU s; bare libsumo step loop "
        f"{bare['total_cpu_s']:.2f} CPU s ({bare['vehicle_steps']} vehicle-steps)\n"
    )
    print(
        f"hump run {timed['total_cpu_s']:.2f} CPU s = simulation+controller "
        f"{timed['sim_cpu_s']:.2f} s + ride evaluation {timed['eval_cpu_s']:.2f} s "
        f"(timers included); {timed['crossings']} crossings, {timed['trace_samples']} trace "
        f"samples, {timed['vehicle_steps']} vehicle-steps\n"
    )
    print(
        "Nested: HumpController.step includes the libsumo getters/setters and the "
        "HumpController helpers it calls; simulationStep is SUMO's step (with any "
        "subscription work SUMO does for the controller).\n"
    )
    print("| timer | CPU s | calls | us/call |\n|---|---:|---:|---:|")
    for key, value in sorted(timed["breakdown"].items(), key=lambda kv: -kv[1]["s"]):
        if not value["calls"]:
            continue
        per_call = 1e6 * value["s"] / value["calls"] if value["calls"] else 0.0
        print(f"| {key} | {value['s']:.3f} | {value['calls']} | {per_call:.1f} |")
    prof = out_dir / f"{name}.prof"
    run_humpsim(SCENARIOS[name], routes, out_dir, "libsumo", cprofile=prof)
    for sort in ("tottime", "cumulative"):
        stream = io.StringIO()
        pstats.Stats(str(prof), stream=stream).strip_dirs().sort_stats(sort).print_stats(30)
        print(f"\n## {name}: cProfile, top 30 by {sort}\n\n```")
        print(stream.getvalue().split("\n", 4)[-1].strip("\n"))
        print("```")
    kept = Path(tempfile.gettempdir()) / f"humpsim-overhead-{name}.prof"
    shutil.copy(prof, kept)
    print(f"\nfull profile: {kept} (e.g. python -m pstats {kept})")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="interleaved repeats (fastest)")
    parser.add_argument(
        "--add-scenario",
        action="append",
        default=[],
        metavar="NAME=TOML",
        help="time this scenario file too (a real one, e.g. the Bologna scenario), as NAME",
    )
    parser.add_argument("--scenario", nargs="+", help="scenarios to time (default: all)")
    parser.add_argument("--traci", action="store_true", help="time the corridor with traci too")
    parser.add_argument(
        "--profile",
        metavar="SCENARIO",
        help="profile one hump run of this scenario instead of timing",
    )
    parser.add_argument(
        "--work-dir", type=Path, help="keep the runs' files here (default: a temporary directory)"
    )
    parser.add_argument(
        "--place-city-humps",
        action="store_true",
        help=f"rewrite {CITY_HUMPS.relative_to(ROOT)} and exit",
    )
    # worker mode (internal): one hump run in this process
    parser.add_argument("--worker", choices=["libsumo", "traci", "steps"], help=argparse.SUPPRESS)
    parser.add_argument("--scenario-file", help=argparse.SUPPRESS)
    parser.add_argument("--routes", help=argparse.SUPPRESS)
    parser.add_argument("--out-dir", help=argparse.SUPPRESS)
    parser.add_argument("--breakdown", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--count-steps", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--cprofile", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    for added in args.add_scenario:
        name, _, path = added.partition("=")
        SCENARIOS[name] = Path(path).resolve()
    unknown = set(args.scenario or ()) - set(SCENARIOS) - {None} | (
        {args.profile} - set(SCENARIOS) if args.profile else set()
    )
    if unknown:
        parser.error(f"unknown scenario(s) {sorted(unknown)}: choose from {list(SCENARIOS)}")
    args.scenario = args.scenario or list(SCENARIOS)

    if args.worker:
        run_worker(args)
        return
    if args.place_city_humps:
        placed = place_city_humps()
        declared = sum(h.reverse_of is None for h in placed)
        print(
            f"{declared} humps (+{len(placed) - declared} for the opposite direction) "
            f"written to {CITY_HUMPS}"
        )
        return

    cpus = sorted(os.sched_getaffinity(0))
    if len(cpus) > 1:
        print(
            f"warning: not pinned (CPUs {cpus}); run under `taskset -c 0` for stable numbers",
            file=sys.stderr,
        )
    work = args.work_dir or Path(tempfile.mkdtemp(prefix="humpsim-overhead-"))
    try:
        if args.profile:
            profile(args.profile, work)
            return
        results, bare = benchmark(args.scenario, args.repeat, args.traci, work)
        sources = {r["source"] for runs in results.values() for r in runs if "source" in r}
        if len(sources) > 1 or sources != {_source_state()}:
            print(
                "warning: humpsim's source changed during the benchmark; the runs mix "
                "code versions",
                file=sys.stderr,
            )
        print(
            f"\nhumpsim {_git_state()} (source {_source_state()}), {_sumo_version()}, "
            f"Python {platform.python_version()}, CPUs {cpus}, "
            f"{args.repeat} interleaved repeats, fastest of them. vehicles: inserted in the "
            f"hump run; humps: declared POIs (directional humps); ratio: humpsim hump run / "
            f"SUMO's split-edge model of the same humps, with the same outputs (target <= "
            f"{SPLIT_EDGE_TARGET_RATIO})\n"
        )
        print(table(results, args.scenario, cpu=True))
        print("\nThe same in wall-clock seconds:\n")
        print(table(results, args.scenario, cpu=False))
        print(
            "\nA whole `humpsim run` (no plots) against plain sumo without humps plus SUMO's "
            "split-edge humps, both with the run's outputs, at the scenario's own step:\n"
        )
        print(whole_table(results, args.scenario, cpu=True))
        print()
        print(whole_table(results, args.scenario, cpu=False))
        print()
        for name in args.scenario:
            runs = results[name, "libsumo"]
            first = runs[0]
            steps = bare[name]
            more = steps["hump_vehicle_steps"] / steps["vehicle_steps"]
            print(
                f"- {name}: bare libsumo step loop without humps {steps['total_cpu_s']:.2f} "
                f"CPU s, {steps['vehicle_steps']} vehicle-steps; the hump run has "
                f"{steps['hump_vehicle_steps']} ({more:.2f}x; counted in an extra, untimed "
                f"run); {first['trace_samples']} trace samples; left-out vehicle-hump pairs "
                f"{first['excluded']}; reading network and humps "
                f"{_fastest(runs, 'setup_s'):.2f} s (excluded, shared with the baseline)"
            )
    finally:
        if args.work_dir is None:
            shutil.rmtree(work, ignore_errors=True)


def _source_state():
    """A hash of humpsim's source files: runs of one benchmark must all see the same code."""
    import hashlib

    digest = hashlib.sha1()
    for path in sorted((ROOT / "src" / "humpsim").rglob("*.py")):
        digest.update(path.read_bytes())
    return digest.hexdigest()[:12]


def _git_state():
    def git(*args):
        result = subprocess.run(["git", *args], cwd=ROOT, capture_output=True, text=True)
        return result.stdout.strip() if result.returncode == 0 else ""

    commit = git("rev-parse", "--short", "HEAD") or "?"
    dirty = git("status", "--porcelain", "--", "src")
    return commit + (" with uncommitted changes in src/" if dirty else "")


def _sumo_version():
    result = subprocess.run(
        [sumolib.checkBinary("sumo"), "--version"], capture_output=True, text=True
    )
    return result.stdout.splitlines()[0] if result.stdout else "?"


if __name__ == "__main__":
    main()
