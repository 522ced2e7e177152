"""Batch studies: a base scenario times designs, placements, demand, mixes, driver variants and
seeds, expanded into runs and executed on local cores or a Dask cluster.

Every run executes in a process of its own: libsumo allows one simulation per process, and a
crashed SUMO then takes down only its own run. On Linux each executing thread (a local pool's,
a Dask worker's) keeps one warm process (``python -m humpsim.study.study --serve``) with
humpsim, libsumo and the ride solver's compiled code loaded, which forks a process per run
(:class:`_WarmProcess`): a run then pays for none of that start-up (about 0.6 CPU-s). Elsewhere
each run is a fresh ``python -m humpsim.study.study RUN_DIR``. Each run lives in
``runs/<key>/``, the key a hash of its resolved configuration, so a rerun of the study skips
runs already complete (``result/run.json`` exists; results are moved into place only when
complete) and an interrupted study loses at most the runs in flight
(recorded ``interrupted``, rerun on resume). A failing run leaves ``error.json`` and the others
go on. One study process at a time works in a study directory (:func:`run_study` holds a lock
on it), and a run's process ends when the study process that started it dies.

With a replication rule (``[replications]``) the study runs in rounds: each configuration
takes seeds from the front of one shared seed list until its measure is precise enough or it
reaches the maximum (:mod:`humpsim.study.statistics`); which runs it takes is replayed from
the per-run values on disk, so a resumed study continues the loop where it stopped.

The study file format is documented in docs/study-format.md.
"""

from __future__ import annotations

import contextlib
import copy
import ctypes
import errno
import fcntl
import hashlib
import importlib
import itertools
import json
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
import traceback
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor, as_completed
from dataclasses import asdict, dataclass
from pathlib import Path

from .. import formats
from ..provenance import code_sha256
from ..traffic import humps as hump_files
from ..traffic import scenario as scenario_files
from ..traffic.checks import SEED_LIMIT
from . import statistics
from .measures import measure_names, run_measure


class StudyError(ValueError):
    """A study-file problem; the message names the file and the field."""


@dataclass(frozen=True)
class RunSpec:
    """One run of a study: its factor levels (labels) and its resolved configuration;
    ``baseline`` says where its no-hump baseline is shared (:func:`share_baselines`): not
    part of its identity, as it changes nothing in its results."""

    key: str
    factors: dict
    config: dict
    baseline: dict | None = None

    def to_dict(self):
        return {"key": self.key, "factors": self.factors, "config": self.config} | (
            {"baseline": self.baseline} if self.baseline else {}
        )


@dataclass(frozen=True)
class Study:
    """A study expanded: every run it may take (each configuration once per seed of
    ``seeds``), the ranking criterion and, if given, the replication rule (then ``seeds``
    holds ``max_runs`` seeds, of which each configuration takes as many as the rule says)."""

    path: Path
    name: str
    runs: tuple[RunSpec, ...]
    ranking: dict
    seeds: tuple[int, ...]
    replications: statistics.ReplicationRule | None
    confidence: float
    thresholds: tuple = ()  # the base scenario's comfort thresholds (humpsim.comfort.Threshold)

    def configurations(self) -> list[list[RunSpec]]:
        """The runs grouped by configuration (every factor but the seed), each group in the
        order of ``seeds``."""
        groups: dict[tuple, list[RunSpec]] = {}
        for spec in self.runs:
            label = tuple((k, v) for k, v in spec.factors.items() if k != "seed")
            groups.setdefault(label, []).append(spec)
        order = {seed: i for i, seed in enumerate(self.seeds)}
        return [sorted(runs, key=lambda r: order[r.factors["seed"]]) for runs in groups.values()]


def seed_sequence(seeds: Sequence[int], count: int) -> list[int]:
    """``count`` seeds: ``seeds``, continued by consecutive integers after the largest of
    them. Every configuration takes its seeds from the front of this one list, so any two
    configurations share their first seeds (common random numbers)."""
    start = max(seeds) + 1
    return list(seeds[:count]) + list(range(start, start + count - len(seeds)))


def load_study(path: str | Path, driver_file: str | Path | None = None) -> Study:
    """Read, validate and expand a study file into its runs.

    The study is validated whole before anything runs: the file against
    :class:`humpsim.formats.StudyFile` (paths relative to the study file), and the base
    scenario with every combination of demand, mix and driver levels applied, so a bad level
    is one StudyError, not a failure of every run it touches.
    """
    path = Path(path)
    raw = scenario_files.read_toml(path, StudyError)
    declared = formats.validate(formats.StudyFile, raw, path, StudyError)

    def fail(where, message):
        raise StudyError(f"{path}: {where}: {message}")

    base_path = declared.base_scenario
    try:
        base_raw = scenario_files.read_toml(base_path)
        if driver_file is not None:  # --driver FILE: the base scenario's [driver] replaced
            base_raw["driver"] = {"file": str(Path(driver_file).resolve())}
        base = scenario_files.scenario_from_dict(base_raw, base_path)
    except ValueError as error:
        fail("base_scenario", str(error))

    ranking = declared.ranking.model_dump()
    threshold_names = [t.name for t in base.thresholds]
    if ranking["threshold"] is None:
        ranking["threshold"] = next(iter(threshold_names), None)
    elif ranking["threshold"] not in threshold_names:
        fail(
            "ranking.threshold",
            f"{ranking['threshold']!r} is not one of the base scenario's [comfort] thresholds "
            f"({', '.join(threshold_names) or 'none'})",
        )
    rule = None
    seeds = declared.seeds or [base.seed]
    if declared.replications is not None:
        given = declared.replications
        rule = statistics.ReplicationRule(
            given.measure, given.half_width, given.confidence, given.min_runs, given.max_runs
        )
        known = measure_names([t.name for t in base.thresholds])
        if rule.measure not in known:
            fail(
                "replications.measure",
                f"unknown measure {rule.measure!r} (known: {', '.join(known)})",
            )
        seeds = seed_sequence(seeds, rule.max_runs)
        if seeds[-1] >= SEED_LIMIT:
            fail(
                "replications.max_runs",
                f"the seeds would reach {seeds[-1]}, past SUMO's largest, {SEED_LIMIT - 1}",
            )
    duration = declared.duration_s or base.duration_s
    placement = declared.placement
    edges = placement.edges or list(base.corridor_edges)
    if placement.spacings_m:
        if not edges:
            fail("placement.edges", "missing (the base scenario has no corridor edges)")
        try:
            hump_files.chain_starts_m(hump_files.load_net(base.net), edges)
        except ValueError as error:
            fail("placement.edges", str(error))
    designs = {
        design.name or f"design{i + 1}": {
            "profile": design.profile,
            "height_m": design.height_m,
            "length_m": design.length_m,
            "options": design.options(),
        }
        for i, design in enumerate(declared.design)
    }
    layout = {
        "edges": list(edges),
        "offset_m": placement.offset_m,
        "both_directions": placement.both_directions,
        "clearance_m": placement.clearance_m,
    }
    placements = [
        (
            {"design": name, "placement": f"spacing {s:g} m"},
            {"generate": layout | {"design": d, "spacing_m": float(s)}},
        )
        for (name, d), s in itertools.product(designs.items(), placement.spacings_m)
    ]
    placements += [
        ({"design": "as in file", "placement": f.name}, {"file": str(f), "sha256": _sha256(f)})
        for f in placement.hump_files
    ]

    demands = [
        (level.name or f"demand{i + 1}", level.scale) for i, level in enumerate(declared.demand)
    ]
    mixes = [
        (level.name or f"mix{i + 1}", None if level.mix is None else dict(level.mix))
        for i, level in enumerate(declared.mix)
    ]
    drivers = [
        (level.name or f"driver{i + 1}", level.overrides())
        for i, level in enumerate(declared.driver)
    ]
    for (demand, scale), (mix, mix_value), (driver, overrides) in itertools.product(
        demands, mixes, drivers
    ):
        scenario_raw = _run_scenario_raw(
            base_raw, base_path, duration, seeds[0], scale, mix_value, overrides
        )
        scenario_raw["humps"] = {"files": [str(f) for f in base.humps_files]}
        try:
            scenario_files.scenario_from_dict(scenario_raw, base_path)
        except ValueError as error:
            fail(f"demand {demand!r}, mix {mix!r}, driver {driver!r}", str(error))

    # The contents of the SUMO inputs are part of a run's identity: an edited network or
    # route file must not be mistaken for a finished run.
    inputs = {
        str(p): _sha256(p)
        for p in (base.net, base.sumocfg, *base.route_files, *base.additional_files)
        if p is not None
    }
    code = code_sha256()
    runs = []
    for (labels, humps), (demand, scale), (mix, mix_value), (
        driver,
        overrides,
    ), seed in itertools.product(placements, demands, mixes, drivers, seeds):
        scenario_raw = _run_scenario_raw(
            base_raw, base_path, duration, seed, scale, mix_value, overrides
        )
        # The code is part of it too: results of other code (an edit, committed or not) are
        # never taken for this code's (humpsim.provenance).
        driver_file = scenario_raw.get("driver", {}).get("file")
        config = {
            "base_scenario": str(base_path),
            "scenario": scenario_raw,
            "humps": humps,
            "inputs_sha256": inputs | ({driver_file: _sha256(driver_file)} if driver_file else {}),
            "code_sha256": code,
        }
        factors = labels | {"demand": demand, "mix": mix, "driver": driver, "seed": seed}
        runs.append(RunSpec(_key(config), factors, config))
    keys = [r.key for r in runs]
    if len(set(keys)) != len(keys):
        fail("design", "two runs resolve to the same configuration (duplicate levels?)")
    return Study(
        path.resolve(),
        declared.name or path.stem,
        tuple(runs),
        ranking,
        tuple(seeds),
        rule,
        rule.confidence if rule else DEFAULT_CONFIDENCE,
        base.thresholds,
    )


DEFAULT_CONFIDENCE = 0.95
"""Confidence level of the report's intervals and tests without a replication rule."""


def _run_scenario_raw(base_raw, base_path, duration, seed, scale, mix, driver_overrides):
    """The base scenario's dict with one run's levels applied; paths made absolute."""
    raw = copy.deepcopy(base_raw)
    raw["seed"] = seed
    if duration is not None:  # else the base's own end, or until its demand is done
        raw["duration_s"] = duration
    sumo = raw.setdefault("sumo", {})
    for key in ("net", "sumocfg"):
        if key in sumo:
            sumo[key] = str((base_path.parent / sumo[key]).resolve())
    for key in ("route_files", "additional_files"):
        if key in sumo:
            values = [sumo[key]] if isinstance(sumo[key], str) else sumo[key]
            sumo[key] = [str((base_path.parent / v).resolve()) for v in values]
    for flow in raw.get("demand", {}).get("flow", []):
        flow["vehicles_per_hour"] = flow["vehicles_per_hour"] * scale
        if mix is not None:
            flow["mix"] = dict(mix)
    driver = raw.get("driver", {})
    if "file" in driver:
        driver["file"] = str((base_path.parent / driver["file"]).resolve())
    if driver_overrides and "file" in driver_overrides:
        raw["driver"] = dict(
            driver_overrides
        )  # a level's own driver-model file replaces the base's
    elif driver_overrides:
        raw["driver"] = driver | driver_overrides
    raw.pop("humps", None)  # each run gets its own hump file
    return raw


def _sha256(path):
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def _key(config):
    canonical = json.dumps(config, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(canonical.encode()).hexdigest()[:16]


# --- one run, in its own process ----------------------------------------------------------


def materialise(spec: dict, run_dir: Path) -> scenario_files.Scenario:
    """Write the run's hump file and return its validated Scenario."""
    config = spec["config"]
    # absolute: the scenario below resolves relative paths against its own folder
    humps_file = _place(config, Path(run_dir).resolve() / "humps.add.xml")
    raw = config["scenario"] | {"humps": {"file": str(humps_file)}}
    return scenario_files.scenario_from_dict(raw, Path(config["base_scenario"]))


def _place(config, out_path: Path) -> Path:
    """The hump file of a run's ``config``: its own file, or its placement written to
    ``out_path``."""
    humps = config["humps"]
    if "file" in humps:
        return Path(humps["file"])
    g = humps["generate"]
    design = g["design"]
    sumo = config["scenario"]["sumo"]
    net_path = (
        sumo["net"] if "net" in sumo else scenario_files.sumocfg_inputs(Path(sumo["sumocfg"])).net
    )
    hump_files.place_command(
        net_path,
        g["edges"],
        g["spacing_m"],
        design["profile"],
        design["height_m"],
        design["length_m"],
        design["options"],
        g["offset_m"],
        g["both_directions"],
        out_path,
        clearance_m=g["clearance_m"],
    )
    return out_path


# --- one baseline per traffic -------------------------------------------------------------


def traffic_key(config: dict) -> str:
    """What a run's no-hump baseline depends on: its configuration without the humps."""
    return _key({name: value for name, value in config.items() if name != "humps"})


def placement_key(config: dict) -> str:
    """What a run's hump placement depends on: its humps, its network and the code."""
    return _key(
        {
            "humps": config["humps"],
            "sumo": config["scenario"]["sumo"],
            "inputs_sha256": config["inputs_sha256"],
            "code_sha256": config["code_sha256"],
        }
    )


def share_baselines(runs: Sequence[RunSpec], out_dir: Path) -> list[RunSpec]:
    """``runs`` with their baseline shared per traffic (:func:`traffic_key`): every run of
    one traffic records its baseline at the union of the hump locations of all of them (each
    placement written once, under ``out_dir/baselines/placements/``), looked up in the cache
    ``out_dir/baselines`` (:mod:`humpsim.traffic.baseline`). The union is over all the
    study's runs, done or not, also those a replication rule may never ask for, so a resumed
    study finds the same baseline."""
    cache = (Path(out_dir) / "baselines").resolve()
    placements = cache / "placements"
    placements.mkdir(parents=True, exist_ok=True)
    written: dict[str, str | None] = {}  # placement key -> file, None if it cannot be made
    files: dict[str, list[str]] = {}
    for spec in runs:
        key = placement_key(spec.config)
        if key not in written:
            written[key] = _write_placement(spec.config, placements / f"{key}.humps.add.xml")
        if written[key] is not None:
            traffic = files.setdefault(traffic_key(spec.config), [])
            if written[key] not in traffic:
                traffic.append(written[key])
    return [
        RunSpec(
            spec.key,
            spec.factors,
            spec.config,
            {"cache": str(cache), "humps": files[traffic_key(spec.config)]}
            if written[placement_key(spec.config)] is not None
            else None,
        )
        for spec in runs
    ]


def _write_placement(config, path):
    """The placement of ``config`` written to ``path`` (unless there already); None if it
    cannot be made (the run then fails on its own)."""
    if not path.is_file():
        # Written whole, then renamed: a run reading it never sees half a file.
        partial = path.with_name(f".partial-{os.getpid()}-{path.name}")
        try:
            source = _place(config, partial)
            if source != partial:
                partial.write_bytes(source.read_bytes())
        except ValueError:
            partial.unlink(missing_ok=True)
            return None
        os.replace(partial, path)
    return str(path)


def _baseline_humps(baseline, net):
    """The humps a shared baseline records (:func:`share_baselines`), each file on its own:
    placements of different runs may overlap."""
    return [hump for path in baseline["humps"] for hump in hump_files.read_hump_files([path], net)]


EXIT_INTERRUPTED = 130
"""A run process's exit code when it was stopped (SIGINT or SIGTERM), as a shell reports it."""

PARENT_PID_VARIABLE = "HUMPSIM_STUDY_PID"
"""Environment variable naming the study process a run's process must not outlive."""


def run_one(run_dir: str | Path) -> int:
    """Entry point of a run's process: materialise and run; error.json on failure, nothing
    (exit code :data:`EXIT_INTERRUPTED`) when stopped."""
    from ..traffic.run import run_scenario

    _end_with_parent(os.environ.get(PARENT_PID_VARIABLE))
    # SIGTERM (also what the dying parent sends) unwinds like Ctrl-C: the partial result
    # directory is removed on the way out.
    signal.signal(signal.SIGTERM, signal.default_int_handler)
    run_dir = Path(run_dir)
    try:
        spec = read_json(run_dir / "spec.json")
        (run_dir / "error.json").unlink(missing_ok=True)
        (run_dir / "interrupted.json").unlink(missing_ok=True)
        scenario = materialise(spec, run_dir)
        baseline = spec.get("baseline")
        cache, baseline_humps = None, None
        if baseline:
            cache = Path(baseline["cache"])
            baseline_humps = _baseline_humps(baseline, hump_files.load_net(scenario.net))
        run_scenario(
            scenario,
            run_dir / "result",
            progress=False,
            overwrite=True,
            plots=False,
            baseline_cache=cache,
            baseline_humps=baseline_humps,
        )
    except KeyboardInterrupt:
        return EXIT_INTERRUPTED
    except Exception as error:  # recorded, the study goes on with the other runs
        _write_json(run_dir / "error.json", {"error": f"{type(error).__name__}: {error}"})
        return 1
    return 0


def _end_with_parent(parent_pid):
    """Have Linux send this process SIGTERM when the process that started it dies
    (prctl PR_SET_PDEATHSIG); if it is already gone, stop now. Elsewhere, nothing."""
    if parent_pid is None or not sys.platform.startswith("linux"):
        return
    pr_set_pdeathsig = 1
    libc = ctypes.CDLL(None, use_errno=True)
    if libc.prctl(pr_set_pdeathsig, signal.SIGTERM, 0, 0, 0) != 0:
        return
    if os.getppid() != int(parent_pid):  # died before prctl took effect
        raise SystemExit(EXIT_INTERRUPTED)


def _write_json(path, payload):
    """Write JSON atomically (temporary file in the same folder, then rename)."""
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    tmp.write_text(json.dumps(payload, indent=2, default=str) + "\n")
    os.replace(tmp, path)


def read_json(path: str | Path) -> dict:
    """The JSON object in the study file at ``path``; a StudyError naming the file if it
    cannot be read or is not a JSON object."""
    try:
        payload = json.loads(Path(path).read_text())
    except OSError as problem:
        raise StudyError(f"{path}: cannot read ({problem.strerror})") from None
    except (UnicodeDecodeError, json.JSONDecodeError) as problem:
        raise StudyError(
            f"{path}: not valid JSON ({problem}); delete it to start that part of the study afresh"
        ) from None
    if not isinstance(payload, dict):
        raise StudyError(f"{path}: not a JSON object")
    return payload


def run_error(run_dir: Path) -> str:
    """The error recorded in a failed run's ``error.json``."""
    path = Path(run_dir) / "error.json"
    error = read_json(path).get("error")
    if not isinstance(error, str):
        raise StudyError(f"{path}: error: missing (a failed run records its error as a string)")
    return error


def run_status(run_dir: Path) -> str:
    """ "done", "failed", "interrupted" (stopped; rerun on resume) or "pending"."""
    if (run_dir / "result" / "run.json").is_file():
        return "done"
    if (run_dir / "error.json").is_file():
        return "failed"
    return "interrupted" if (run_dir / "interrupted.json").is_file() else "pending"


_running: set[int] = set()
_running_lock = threading.Lock()
"""The pids of the run processes this study process has in flight, to stop on interrupt."""


def execute_run(spec: dict, runs_dir: str) -> dict:
    """Run one study run in a process of its own (forked from this thread's warm process where
    there is fork, else a fresh one); returns its status and error, if any. The same function
    runs on the local pool's threads and on Dask workers."""
    run_dir = Path(runs_dir) / spec["key"]
    started = time.monotonic()
    if hasattr(os, "fork"):
        returncode, stderr = _WarmProcess.of_this_thread().run(run_dir)
    else:
        returncode, stderr = _fresh_process(run_dir)
    status = run_status(run_dir)
    error = None
    stopped = returncode in (EXIT_INTERRUPTED, -signal.SIGINT, -signal.SIGTERM)
    if status == "done":
        pass
    elif stopped and status != "failed":
        status = "interrupted"
        _write_json(run_dir / "interrupted.json", {"returncode": returncode})
    elif status == "failed":
        error = run_error(run_dir)
    else:  # the process died without a word: a crash (e.g. SUMO segfault) or a kill
        lines = stderr.strip().splitlines()
        error = f"process ended with code {returncode}" + (f": {lines[-1]}" if lines else "")
        _write_json(run_dir / "error.json", {"error": error})
        status = "failed"
    return {
        "key": spec["key"],
        "status": status,
        "error": error,
        "seconds": time.monotonic() - started,
    }


def _fresh_process(run_dir):
    """Run ``run_dir`` in a fresh Python process: (its return code, its stderr)."""
    # The run's process ends with this one (see _end_with_parent): Linux signals it when the
    # thread that started it ends, and the pool's threads live as long as the pool.
    process = subprocess.Popen(
        [sys.executable, "-m", "humpsim.study.study", str(run_dir)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        env=os.environ | {PARENT_PID_VARIABLE: str(os.getpid())},
    )
    with _running_lock:
        _running.add(process.pid)
    try:
        _, stderr = process.communicate()
    finally:
        with _running_lock:
            _running.discard(process.pid)
    return process.returncode, stderr


class _WarmProcess:
    """A process of this thread with humpsim loaded (:func:`serve`) that forks one process per
    run: the run starts with the imports done and the compiled code loaded.

    It ends with the thread that started it (as a run's process does, see
    :func:`_end_with_parent`), and each run it forks ends with it; it also ends when its
    requests' pipe closes (:func:`close_warm_processes`, or this process's exit)."""

    _local = threading.local()
    _all: list[_WarmProcess] = []

    def __init__(self):
        self.process = subprocess.Popen(
            [sys.executable, "-m", "humpsim.study.study", "--serve"],
            stdin=subprocess.PIPE,
            stdout=subprocess.PIPE,
            text=True,
            env=os.environ | {PARENT_PID_VARIABLE: str(os.getpid())},
        )

    @classmethod
    def of_this_thread(cls) -> _WarmProcess:
        warm = getattr(cls._local, "warm", None)
        if warm is None or warm.process.poll() is not None:
            warm = cls._local.warm = cls()
            with _running_lock:
                cls._all.append(warm)
        return warm

    def run(self, run_dir):
        """Run ``run_dir`` in a process forked for it: (its return code, its stderr); the code
        is None if this warm process died meanwhile (it is replaced on the next run)."""
        fd, stderr_path = tempfile.mkstemp(prefix="humpsim-run-", suffix=".stderr")
        os.close(fd)
        pid = None
        try:
            self.process.stdin.write(json.dumps([str(run_dir), stderr_path]) + "\n")
            self.process.stdin.flush()
            pid = int(self.process.stdout.readline())
            with _running_lock:
                _running.add(pid)
            returncode = int(self.process.stdout.readline())
        except (OSError, ValueError):  # it died: a pipe closed, or an empty line
            self.process.kill()
            self.process.wait()
            returncode = None
        finally:
            if pid is not None:
                with _running_lock:
                    _running.discard(pid)
            stderr = Path(stderr_path).read_text(errors="replace")
            os.unlink(stderr_path)
        return returncode, stderr

    def close(self):
        with contextlib.suppress(OSError):
            self.process.stdin.close()
        self.process.wait()


def close_warm_processes():
    """End this process's warm processes (their CPU time then counts as this process's
    children's)."""
    with _running_lock:
        warm, _WarmProcess._all[:] = list(_WarmProcess._all), []
    for process in warm:
        process.close()


def serve():
    """The warm process (``python -m humpsim.study.study --serve``): load what a run needs,
    then for each request on stdin (a JSON [run directory, stderr file]) fork a process that
    runs it (:func:`run_one`, its stderr into that file), and answer its pid, then its exit
    code, one line each."""
    _end_with_parent(os.environ.get(PARENT_PID_VARIABLE))
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is for the runs: they stop
    from ..ride import load_compiled_code
    from ..traffic import run as _run  # noqa: F401  what a run imports, loaded once

    importlib.import_module("libsumo")
    load_compiled_code()
    # Each run ends with this process (run_one's _end_with_parent).
    os.environ[PARENT_PID_VARIABLE] = str(os.getpid())
    answers = sys.stdout
    for line in sys.stdin:
        run_dir, stderr_path = json.loads(line)
        pid = os.fork()
        if pid == 0:
            _forked_run(run_dir, stderr_path)
        answers.write(f"{pid}\n")
        answers.flush()
        _, status = os.waitpid(pid, 0)
        answers.write(f"{os.waitstatus_to_exitcode(status)}\n")
        answers.flush()


def _forked_run(run_dir, stderr_path):
    """In the process forked for a run: run it, with stdout to /dev/null and stderr to
    ``stderr_path``, and end (no interpreter teardown: the run has written its files)."""
    code = 1
    try:
        signal.signal(signal.SIGINT, signal.default_int_handler)
        devnull = os.open(os.devnull, os.O_RDWR)
        os.dup2(devnull, 0)
        os.dup2(devnull, 1)
        os.dup2(os.open(stderr_path, os.O_WRONLY | os.O_TRUNC), 2)
        sys.stdin = open(os.devnull)
        sys.stdout = open(os.devnull, "w")
        code = run_one(run_dir)
    except BaseException:
        with contextlib.suppress(BaseException):
            traceback.print_exc()
    finally:
        with contextlib.suppress(BaseException):
            sys.stderr.flush()
        os._exit(code)


def _interrupt_running():
    """Ctrl-C for the run processes in flight: each stops and is recorded interrupted."""
    with _running_lock:
        for pid in _running:
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGINT)


STUDY_LOCK = ".humpsim-study.lock"
"""The file in a study directory a running study holds locked; removed when the study ends."""


def _lock_study_dir(out_dir: Path):
    """Hold an exclusive lock on ``out_dir`` (flock on its :data:`STUDY_LOCK`) for as long as
    the returned file stays open; :func:`_unlock_study_dir` removes it. A second study process
    on the same directory is refused rather than made to wait: it would find every run it
    could start already taken by the first, and a command that silently waits for another
    looks hung. A lock file removed by the study that held it while this one opened it is no
    lock: opened again until the file locked is the one at the path."""
    path = out_dir / STUDY_LOCK
    while True:
        handle = open(path, "a+")
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError as problem:
            handle.seek(0)
            holder = handle.read().strip()
            handle.close()
            if problem.errno not in (errno.EAGAIN, errno.EACCES):
                raise
            raise StudyError(
                f"{out_dir}: another humpsim study is running in this directory"
                f"{f' (pid {holder})' if holder else ''}; wait for it to finish or "
                "choose another --out"
            ) from None
        try:
            same = os.stat(path).st_ino == os.fstat(handle.fileno()).st_ino
        except FileNotFoundError:
            same = False
        if same:
            break
        handle.close()
    handle.truncate(0)
    handle.write(f"{os.getpid()}\n")
    handle.flush()
    return handle


def _unlock_study_dir(out_dir: Path, handle) -> None:
    """Remove the lock file of :func:`_lock_study_dir` while still holding it, then let go."""
    try:
        (out_dir / STUDY_LOCK).unlink(missing_ok=True)
    finally:
        handle.close()


# --- the study ----------------------------------------------------------------------------


@dataclass
class StudyOutcome:
    """Outcomes (dicts of :func:`execute_run`) of the runs executed now, by status; keys of
    the runs skipped (complete, or failed before and kept by ``retry_failed=False``: the
    outcomes of those are also in ``kept_failed``); ``replications``, one row per
    configuration: its factors, the runs it took and the status of its replication rule
    (:mod:`humpsim.study.statistics`; "fixed seeds" without a rule)."""

    done: list
    failed: list
    skipped: list
    out_dir: Path
    kept_failed: list
    interrupted: list
    replications: list


def run_study(
    study_path: str | Path,
    out_dir: str | Path,
    workers: int | None = None,
    dask_address: str | None = None,
    progress: bool = True,
    retry_failed: bool = True,
    driver_file: str | Path | None = None,
) -> StudyOutcome:
    """Execute the study's runs not yet complete under ``out_dir``; write the report.

    With a replication rule the study runs in rounds: every configuration's ``min_runs``
    first seeds, then, after each round, the seeds each configuration still needs
    (:func:`humpsim.study.statistics.replication_plan`), until all have converged, reached
    ``max_runs`` or cannot go on (a failed or stopped run). ``driver_file``: a driver-model
    file replacing the base scenario's ``[driver]`` (``--driver``)."""
    study = load_study(study_path, driver_file)
    out_dir = Path(out_dir)
    runs_dir = out_dir / "runs"
    runs_dir.mkdir(parents=True, exist_ok=True)
    lock = _lock_study_dir(out_dir)
    try:
        return _run_study(study, out_dir, runs_dir, workers, dask_address, progress, retry_failed)
    finally:
        _unlock_study_dir(out_dir, lock)


FIXED_SEEDS = "fixed seeds"
STOPPED = "stopped: a run failed or was interrupted"
"""Replication statuses besides those of :mod:`humpsim.study.statistics`."""


def _run_study(study, out_dir, runs_dir, workers, dask_address, progress, retry_failed):
    configurations = _by_key(share_baselines(study.runs, out_dir), study.configurations())
    measured: dict[str, float] = {}

    def value(spec):
        """The replication measure of a run, None until the run is done."""
        if run_status(runs_dir / spec.key) != "done":
            return None
        if spec.key not in measured:
            measured[spec.key] = run_measure(
                runs_dir / spec.key, study.ranking, study.replications.measure
            )
        return measured[spec.key]

    attempted: set[str] = set()  # run here, or failed and kept: never started again
    written: set[str] = set()
    by_status: dict[str, list] = {"done": [], "failed": [], "interrupted": []}
    kept_failed = []
    executor = _Executor(runs_dir, workers, dask_address)
    bar = _bar(progress)
    try:
        while True:
            planned, rows, to_run = [], [], []
            for runs in configurations:
                plan = _plan(runs, study.replications, value)
                wanted = runs[: plan.runs]
                missing = [s for s in wanted if run_status(runs_dir / s.key) != "done"]
                for spec in missing:
                    failed = run_status(runs_dir / spec.key) == "failed"
                    if failed and not retry_failed and spec.key not in attempted:
                        attempted.add(spec.key)
                        kept_failed.append(
                            {
                                "key": spec.key,
                                "status": "failed",
                                "error": run_error(runs_dir / spec.key),
                            }
                        )
                status = plan.status
                if study.replications is not None and any(s.key in attempted for s in missing):
                    status, missing = STOPPED, []  # its loop cannot go on without them
                missing = [s for s in missing if s.key not in attempted]
                planned += wanted
                rows.append(
                    _replication_row(runs[0], wanted, plan, status, runs_dir, study.replications)
                )
                to_run += missing
            _write_study_json(out_dir, study, planned)
            for spec in planned:
                if spec.key not in written:  # labels may have been renamed
                    (runs_dir / spec.key).mkdir(exist_ok=True)
                    _write_json(runs_dir / spec.key / "spec.json", spec.to_dict())
                    written.add(spec.key)
            if not to_run:
                break
            attempted.update(spec.key for spec in to_run)
            bar.total += len(to_run)
            bar.refresh()  # show the new total now, not when the first run of the round ends
            for outcome in executor.run(_leaders_first(to_run)):
                by_status[outcome["status"]].append(outcome)
                bar.set_postfix_str(
                    f"done {len(by_status['done'])}, failed {len(by_status['failed'])}, "
                    f"remaining {bar.total - bar.n - 1}"
                )
                bar.update(1)
    finally:
        bar.close()
        executor.close()
    from .report import write_report

    write_report(out_dir)
    executed = {o["key"] for outcomes in by_status.values() for o in outcomes}
    return StudyOutcome(
        by_status["done"],
        by_status["failed"],
        [spec.key for spec in planned if spec.key not in executed],
        out_dir,
        kept_failed,
        by_status["interrupted"],
        rows,
    )


def _by_key(specs, configurations):
    """``configurations`` (lists of RunSpecs) with each run replaced by the one of ``specs``
    with its key (the same run with its baseline filled in)."""
    by_key = {spec.key: spec for spec in specs}
    return [[by_key[spec.key] for spec in runs] for runs in configurations]


def _plan(runs, rule, value):
    """How many of a configuration's ``runs`` (in seed order) the study takes, and why."""
    if rule is None:
        return statistics.Replications(len(runs), FIXED_SEEDS, float("nan"), float("nan"))
    return statistics.replication_plan([value(spec) for spec in runs], rule)


def _replication_row(first, wanted, plan, status, runs_dir, rule):
    done = sum(run_status(runs_dir / spec.key) == "done" for spec in wanted)
    return {
        **{k: v for k, v in first.factors.items() if k != "seed"},
        "runs": done,
        "planned_runs": len(wanted),
        "status": status,
        "measure": None if rule is None else rule.measure,
        "mean": plan.mean,
        "half_width": plan.half_width,
    }


def _write_study_json(out_dir, study, planned):
    """``study.json``: the study and the runs it takes so far (the report reads only those)."""
    rule = study.replications
    _write_json(
        out_dir / "study.json",
        {
            "study": str(study.path),
            "name": study.name,
            "ranking": study.ranking,
            "confidence": study.confidence,
            "seeds": list(study.seeds),
            "replications": None if rule is None else asdict(rule),
            "thresholds": {t.name: t.record() for t in study.thresholds},
            "runs": [spec.key for spec in planned],
        },
    )


def _leaders_first(pending):
    """``pending`` with the first run of each traffic first: those simulate (and cache) the
    baseline; the others start once those are done, and find it."""
    first = {}
    for spec in pending:
        first.setdefault(traffic_key(spec.config), spec)
    leaders = list(first.values())
    return [leaders, [spec for spec in pending if spec not in leaders]]


def _bar(enabled):
    from tqdm import tqdm

    return tqdm(
        total=0,
        unit="run",
        disable=not enabled,
        desc="study",
        bar_format="{desc}: {n}/{total} runs |{bar}| {postfix} [{elapsed}]",
    )


class _Executor:
    """Runs study runs on local processes or on Dask, one pool or cluster client for the
    whole study (started when first needed), yielding each run's outcome as it completes."""

    def __init__(self, runs_dir, workers, dask_address):
        self.runs_dir = Path(runs_dir).resolve()
        self.workers = workers or os.cpu_count() or 1
        self.dask_address = dask_address
        self.pool = self.client = self.cluster = None

    def run(self, batches):
        """Outcomes of the runs of ``batches`` (lists of RunSpecs), each batch started once
        the one before it is done."""
        for batch in batches:
            if batch:
                yield from self._run_batch([spec.to_dict() for spec in batch])

    def _run_batch(self, specs):
        if self.dask_address is not None:
            client = self._client()
            from dask.distributed import as_completed as dask_completed

            futures = [
                client.submit(execute_run, spec, str(self.runs_dir), pure=False) for spec in specs
            ]
            for future in dask_completed(futures):
                yield future.result()
            return
        if self.pool is None:
            self.pool = ThreadPoolExecutor(max_workers=self.workers)
        futures = [self.pool.submit(execute_run, spec, str(self.runs_dir)) for spec in specs]
        try:
            for future in as_completed(futures):
                yield future.result()
        except BaseException:
            for future in futures:
                future.cancel()  # runs not started yet
            _interrupt_running()  # those in flight stop and are recorded interrupted
            raise

    def _client(self):
        if self.client is None:
            try:
                from dask.distributed import Client, LocalCluster
            except ImportError:
                raise ValueError(
                    "--dask needs the optional extra: pip install 'humpsim[cluster]'"
                ) from None
            if self.dask_address == "local":
                self.cluster = LocalCluster(
                    n_workers=self.workers,
                    threads_per_worker=1,
                    processes=True,
                    dashboard_address=None,
                )
                self.client = Client(self.cluster)
            else:
                self.client = Client(self.dask_address)
        return self.client

    def close(self):
        if self.pool is not None:
            self.pool.shutdown()
            close_warm_processes()
        if self.client is not None:
            self.client.close()
        if self.cluster is not None:
            self.cluster.close()


if __name__ == "__main__":
    if sys.argv[1] == "--serve":
        serve()
    else:
        sys.exit(run_one(sys.argv[1]))
