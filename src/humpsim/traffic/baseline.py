"""The no-hump baseline, simulated once per traffic and shared through a cache.

Without humps nobody is slowed: the controller only watches, so the baseline's traffic depends
only on what SUMO is given (network, demand and its vTypes, seed, time window, SUMO options and
input files), and what it records only on where it watches (the hump locations, each as far as
its longest hump and the ride model's wheelbase) and on the ride classes. :func:`baseline_key`
hashes exactly that; runs with the same key (the designs of a study on one demand and seed,
or the same scenario run again) share one simulation. The baseline watches *locations*
(:func:`capture_points`: one per lane and position, the longest hump there), so a study's runs
can share one baseline over the union of their placements; :func:`for_humps` hands each run
the traces at its own humps, under its own hump ids (the capture counts, what was left out,
stay those of all the locations watched).

A cache entry is a directory named by the key: ``meta.json`` (the traces' descriptions, the
capture counts, SUMO's version, end time and motion), ``traces.npz`` (the samples, no pickles)
and ``outputs/``, every file SUMO wrote in the run (humpsim's tripinfo and FCD, the scenario's
own outputs, SUMO's messages), copied into each run's ``sumo/`` so its results stand on
their own. Entries are written into a temporary directory and renamed into place, so a reader
sees a whole entry or none; an unreadable entry counts as missing and is replaced.
"""

from __future__ import annotations

import dataclasses
import hashlib
import importlib.metadata
import json
import shutil
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from ..filemodes import usual_mkdtemp
from ..provenance import code_sha256
from .controller import CaptureCounts, CrossingTrace
from .network_outputs import meandata_paths
from .simulate import SimulationRecord, sumo_command

if TYPE_CHECKING:  # annotations only: scenario and humps need not load with this module
    from .humps import Hump
    from .scenario import Scenario

CACHE_FORMAT = 2
"""Version of the cache entries' layout: part of the key, so old entries are never misread."""

_TRACE_FIELDS = (
    "vehicle_id",
    "vtype",
    "vclass",
    "ride_class",
    "hump_id",
    "emergency",
    "target_speed_ms",
    "desired_speed_ms",
    "length_m",
    "end_m",
    "approach_speed_ms",
)


def location_id(hump: Hump) -> str:
    """The id of a hump's location: its lane and the lane position of its leading edge."""
    return f"{hump.lane_id}@{hump.pos_m!r}"


def capture_points(humps: Iterable[Hump]) -> list:
    """One hump per location of ``humps`` (:func:`location_id` as its id), the longest one
    there: the baseline records each location as far as any hump placed there needs."""
    longest = {}
    for hump in humps:
        key = location_id(hump)
        if key not in longest or hump.profile.length_m > longest[key].profile.length_m:
            longest[key] = hump
    return [dataclasses.replace(h, id=key) for key, h in sorted(longest.items())]


def _sha256(path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def baseline_key(
    scenario: Scenario,
    routes: Path | None,
    points: Iterable[Hump],
    vehicle_model: str | None = None,
) -> str:
    """The content hash [hex] of everything the baseline of ``scenario`` at capture
    ``points`` (:func:`capture_points`) depends on; ``routes`` is the demand file humpsim
    wrote for it (or None)."""
    inputs = [scenario.net, scenario.sumocfg, *scenario.route_files, *scenario.additional_files]
    identity = {
        # The code's own digest, not its version: an editable install keeps its version.
        "format": CACHE_FORMAT,
        "humpsim_code": code_sha256(),
        "sumo": importlib.metadata.version("eclipse-sumo"),
        # Output paths as the run names them inside its sumo/ folder: the same every run.
        "command": sumo_command(
            scenario,
            Path("demand.rou.xml") if routes else None,
            Path("sumo"),
            "baseline.",
            write=False,
        )[1:],
        "inputs": {str(p): _sha256(p) for p in inputs if p is not None},
        "demand": _sha256(routes) if routes else None,
        "corridor_edges": list(scenario.corridor_edges),
        "capture": [(p.id, p.edge_id, p.lane_id, p.pos_m, p.profile.length_m) for p in points],
        "ride_class_by_vtype": scenario.ride_class_by_vtype,
        "ride_class_by_vclass": scenario.ride_class_by_vclass,
        # The ride models set where a trace ends (the last axle off the hump).
        "vehicle_model": vehicle_model or scenario.vehicle_model,
        "vehicle_parameters": scenario.vehicle_parameters,
        "network_outputs": [scenario.emissions_output, scenario.noise_output],
    }
    canonical = json.dumps(identity, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(canonical.encode()).hexdigest()


def load(cache_dir: str | Path, key: str, sumo_dir: Path, prefix: str) -> SimulationRecord | None:
    """The cached baseline ``key`` under ``cache_dir``, its SUMO outputs copied into
    ``sumo_dir`` as ``<prefix><name>`` (``<prefix>tripinfo.xml``, ``<prefix>fcd.csv``, ...);
    None if there is no readable entry."""
    entry = Path(cache_dir) / key
    try:
        meta = json.loads((entry / "meta.json").read_text())
        with np.load(entry / "traces.npz", allow_pickle=False) as arrays:
            samples = {
                name: arrays[name] for name in ("time_s", "position_m", "speed_ms", "counts")
            }
        traces = []
        start = 0
        for described, count in zip(meta["traces"], samples["counts"].tolist()):
            stop = start + count
            traces.append(
                CrossingTrace(
                    **dict(zip(_TRACE_FIELDS, described)),
                    time_s=samples["time_s"][start:stop].tolist(),
                    position_m=samples["position_m"][start:stop].tolist(),
                    speed_ms=samples["speed_ms"][start:stop].tolist(),
                )
            )
            start = stop
        outputs = []
        for name in meta["outputs"]:
            outputs.append(Path(sumo_dir) / f"{prefix}{name}")
            shutil.copyfile(entry / "outputs" / name, outputs[-1])
        edge_data = meandata_paths(Path(sumo_dir), prefix)[1]
        return SimulationRecord(
            traces,
            CaptureCounts(**meta["counts"]),
            Path(sumo_dir) / f"{prefix}tripinfo.xml",
            Path(sumo_dir) / f"{prefix}fcd.csv",
            meta["sumo_version"],
            meta["end_time_s"],
            meta["motion"],
            tuple(outputs),
            meta["no_ride_model"],
            edge_data if edge_data in outputs else None,
        )
    except (OSError, ValueError, KeyError, TypeError):
        return None  # missing, partial (cannot be: see store) or from elsewhere: simulate


def store(cache_dir: str | Path, key: str, record: SimulationRecord) -> None:
    """Put ``record`` into the cache as entry ``key``, whole or not at all."""
    cache_dir = Path(cache_dir)
    cache_dir.mkdir(parents=True, exist_ok=True)
    work = usual_mkdtemp(f".{key}.partial-", cache_dir)
    try:
        names = [_unprefixed(p, record.tripinfo) for p in record.outputs]
        meta = {
            "traces": [[getattr(t, name) for name in _TRACE_FIELDS] for t in record.traces],
            "counts": dataclasses.asdict(record.counts),
            "sumo_version": record.sumo_version,
            "end_time_s": record.end_time_s,
            "motion": record.motion,
            "outputs": names,  # without the run's prefix
            "no_ride_model": record.no_ride_model,
        }
        (work / "meta.json").write_text(json.dumps(meta))

        def joined(name):
            return np.array([v for t in record.traces for v in getattr(t, name)], dtype=float)

        np.savez(
            work / "traces.npz",
            time_s=joined("time_s"),
            position_m=joined("position_m"),
            speed_ms=joined("speed_ms"),
            counts=np.array([len(t.time_s) for t in record.traces], dtype=np.int64),
        )
        (work / "outputs").mkdir()
        for path, name in zip(record.outputs, names):
            shutil.copyfile(path, work / "outputs" / name)
        entry = cache_dir / key
        if entry.exists():  # unreadable (load said so) or just written by another run
            shutil.rmtree(entry, ignore_errors=True)
        try:
            work.rename(entry)
        except OSError:
            pass  # another run put the same entry in place meanwhile
    finally:
        shutil.rmtree(work, ignore_errors=True)


def _unprefixed(path, tripinfo):
    """``path``'s name without the run's prefix (simulate.sumo_command names the tripinfo
    ``<prefix>tripinfo.xml``)."""
    return path.name[len(tripinfo.name.removesuffix("tripinfo.xml")) :]


def for_humps(record: SimulationRecord, humps: Iterable[Hump]) -> SimulationRecord:
    """``record`` (captured at :func:`capture_points`) with the traces at ``humps``' own
    locations only, each under its hump's id."""
    hump_at = {location_id(h): h.id for h in humps}
    traces = [
        dataclasses.replace(t, hump_id=hump_at[t.hump_id])
        for t in record.traces
        if t.hump_id in hump_at
    ]
    return dataclasses.replace(record, traces=traces)
