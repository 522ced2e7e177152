"""One SUMO simulation of a scenario, with the hump controller in the loop.

libsumo by default (one simulation per process: each call starts and closes its own);
``use_traci=True`` is the socket fallback (slower, but survives a SUMO crash).
"""

from __future__ import annotations

import contextlib
import ctypes
import glob
import importlib
import io
import math
import os
import sys
import time
from collections.abc import Callable, Collection, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import ModuleType
from typing import TYPE_CHECKING

import sumo as _sumo_data  # noqa: F401  sets SUMO_HOME before sumolib/libsumo are imported
import sumolib

from .checks import option_name, sumo_refusal
from .controller import CaptureCounts, CrossingTrace, HumpController
from .network_outputs import meandata_paths, write_meandata_file
from .routing import reserved_options as reserved_routing_options
from .routing import sumo_options as routing_options

if TYPE_CHECKING:  # annotations only: scenario and humps need not load with this module
    from .humps import Hump
    from .scenario import RunInputs, RunOptions, Scenario


@dataclass
class SimulationRecord:
    """What one simulation produced: finished crossing traces, what was left out, the paths
    of SUMO's own outputs (tripinfo, FCD on the corridor edges, edge data: traffic, emissions
    and noise per edge, :mod:`.network_outputs`; ``outputs``: every file of the run, the
    scenario's own outputs and SUMO's messages included), the vehicle-hump pairs of vehicles
    without a ride model per vClass (ride class "none", left to SUMO by the controller), and
    how SUMO moved the vehicles between steps (``motion``: "euler" or "ballistic",
    :func:`sumo_motion`): the ride evaluation reconstructs the traces' paths so
    (:func:`humpsim.ride.speed_traces`); the CPU time [s] the simulation took (``cpu_s``: SUMO's
    start, steps and close with the controller, TraCI's SUMO process included) and of that the
    controller's (``controller_cpu_s``)."""

    traces: list[CrossingTrace]
    counts: CaptureCounts
    tripinfo: Path
    fcd: Path
    sumo_version: str
    end_time_s: float
    motion: str = "euler"
    outputs: tuple[Path, ...] = ()
    no_ride_model: dict[str, int] = field(default_factory=dict)  # vClass -> pairs left out
    edge_data: Path | None = None
    cpu_s: float = math.nan
    controller_cpu_s: float = math.nan


def sumo_motion(sumo: ModuleType) -> str:
    """How the running SUMO advances positions: "ballistic" (constant acceleration within a
    step) with ``--step-method.ballistic``, or with a default action step length other than
    the step length (SUMO then switches to it, docs: Simulation/Basic_Definition, "Defining
    the Action Step Length"); else "euler" (the step's speed held over the step), SUMO's
    default. A vType's own ``actionStepLength`` is not looked at."""
    if sumo.simulation.getOption("step-method.ballistic").lower() in (
        "true",
        "1",
        "yes",
        "on",
        "x",
    ):
        return "ballistic"
    action_s = float(sumo.simulation.getOption("default.action-step-length"))
    if action_s > 0 and abs(action_s - sumo.simulation.getDeltaT()) > 1e-9:
        return "ballistic"
    return "euler"


def sumo_command(
    scenario: Scenario,
    routes: Path | None,
    out_dir: Path,
    prefix: str,
    write: bool = True,
    noise_edges: Collection[str] = (),
) -> list[str]:
    """The sumo command line for ``scenario`` (binary first); every output SUMO writes goes to
    ``out_dir`` (absolute for a command that runs), its name prefixed by ``prefix``
    (:func:`output_prefix`). ``write`` writes the corridor edge selection the FCD output is
    filtered by and the edge data outputs' additional file (noise on ``noise_edges``,
    :mod:`.network_outputs`)."""
    own = _own_command(scenario, routes, out_dir, prefix, write, noise_edges)
    return own + list(scenario.sumo_options)


def run_window(scenario: Scenario, last_departure_s: float | None) -> tuple[float, float, float]:
    """(begin, end, departing_until) [s] of a run: it steps while before ``end`` and while a
    vehicle is left or expected (SUMO's getMinExpectedNumber, which counts only the route
    files read so far) or the time is before ``departing_until``. With the scenario's end:
    (begin, end, begin), SUMO's own rule. Without, as ``sumo -c`` runs it, until the demand
    is done: departing until ``last_departure_s`` (:func:`.scenario.last_departure_s`), and
    at most :data:`.scenario.OPEN_END_CAP_S` after it."""
    from .scenario import OPEN_END_CAP_S

    if scenario.end_s is not None:
        return scenario.begin_s, scenario.end_s, scenario.begin_s
    if last_departure_s is None:
        raise ValueError("a scenario without an end needs its last departure")
    return scenario.begin_s, last_departure_s + OPEN_END_CAP_S, last_departure_s


def still_running(sumo: ModuleType, end_s: float, departing_until_s: float) -> bool:
    """Whether a run in the window of :func:`run_window` takes another step now."""
    now = sumo.simulation.getTime()
    return now < end_s and (sumo.simulation.getMinExpectedNumber() > 0 or now < departing_until_s)


OUTPUT_PREFIX_UP = 64
"""How many ``..`` the output prefix climbs (:func:`output_prefix`): more directories deep than
any output's folder, and short next to the 4096 bytes of a Linux path."""


def output_prefix(out_dir: Path, prefix: str, up: int = OUTPUT_PREFIX_UP) -> str:
    """The value of SUMO's ``--output-prefix`` that puts every output file of a run into
    ``out_dir`` as ``<prefix><its file name>`` (replacing a sumocfg's own output-prefix).

    SUMO inserts the prefix before the last component of each output's path, once that path
    is resolved (relative to the sumocfg or additional file naming it, or to the current
    directory on the command line) and whichever file names it: the sumocfg's outputs and log,
    the detectors and meandata of additional files, the command line's (SUMO's
    FileHelpers::prependToLastPathComponent, used by OutputDevice::getDevice). A prefix of
    enough ``../`` to reach the root from any folder, then ``out_dir`` from the root, moves
    them all there without editing the scenario's files (and outputs of one run with one file
    name in two folders would meet in one file)."""
    out_dir = Path(out_dir)
    below_root = out_dir.relative_to(out_dir.anchor) if out_dir.is_absolute() else out_dir
    return "../" * up + below_root.as_posix() + "/" + prefix


PASTED_PREFIX = "pasted."
"""The file name prefix of the outputs of a pasted :func:`pasteable_command`."""

SUBFOLDER_MARGIN = 3
"""Folders below its own file's folder an output may name (``file="det/e1.xml"``) and still
land where :func:`pasteable_command` sends it: its ``..`` climb this many more."""


def pasteable_command(scenario: Scenario, routes: Path | None, out_dir: Path) -> str:
    """The hump run's sumo command as one shell line to paste in any directory: absolute
    paths (SUMO's binary, the scenario's files, the demand file ``routes`` and the edge data
    definitions in the result's ``out_dir`` (absolute), which a finished run holds), every
    output into ``out_dir`` as ``pasted.<name>`` (:data:`PASTED_PREFIX`), the output prefix
    climbing only as many folders as the deepest one an output is named from (SUMO resolves
    each relative to its sumocfg or additional file) plus :data:`SUBFOLDER_MARGIN`. SUMO
    alone: without humpsim's controller its drivers do not slow for the humps."""
    import shlex

    out_dir = Path(out_dir).absolute()
    folders = [out_dir, *(Path(p).absolute().parent for p in scenario.additional_files)]
    if scenario.sumocfg is not None:
        folders.append(Path(scenario.sumocfg).absolute().parent)
    up = max(len(folder.parts) - 1 for folder in folders) + SUBFOLDER_MARGIN
    command = sumo_command(scenario, routes, out_dir, "humps.", write=False)
    at = command.index("--output-prefix") + 1
    command[at] = output_prefix(out_dir, PASTED_PREFIX, up)
    absolute = {"-c", "-n", "-r", "-a"}
    for i in range(1, len(command) - 1):
        if command[i] in absolute:
            command[i + 1] = ",".join(str(Path(p).absolute()) for p in command[i + 1].split(","))
    return shlex.join(command)


def own_option_names(scenario: Scenario) -> set[str]:
    """The SUMO options (long names, no dashes) humpsim sets itself, or that a scenario sets
    with its own fields: a scenario's ``sumo.options`` must not set them again."""
    command = _own_command(scenario, Path("routes.xml"), Path("sumo"), "", write=False)
    fields = {"configuration-file", "net-file", "route-files", "additional-files", "end"}
    own = {name for name in map(option_name, command[1:]) if name}
    return fields | own | reserved_routing_options(scenario.routing)


def _own_command(scenario, routes, out_dir, prefix, write, noise_edges=()):
    args = [sumolib.checkBinary("sumo")]
    if scenario.sumocfg is not None:
        args += ["-c", str(scenario.sumocfg)]
    args += ["-n", str(scenario.net)]
    route_files = [str(p) for p in scenario.route_files] + ([str(routes)] if routes else [])
    if route_files:
        args += ["-r", ",".join(route_files)]
    meandata = meandata_paths(out_dir, prefix)[0]
    if write:
        write_meandata_file(out_dir, prefix, noise_edges, scenario.emissions_output)
    args += ["-a", ",".join([*(str(p) for p in scenario.additional_files), str(meandata)])]
    # 15 significant digits: ":g" keeps 6 and would end a 1 000 000.5 s run early.
    args += ["--begin", f"{scenario.begin_s:.15g}"]
    if scenario.end_s is not None:  # else none: until the demand is done (run_window)
        args += ["--end", f"{scenario.end_s:.15g}"]
    return args + [
        "--step-length",
        f"{scenario.step_length_s:.15g}",
        "--seed",
        str(scenario.seed),
        "--no-step-log",
        "true",
        "--duration-log.disable",
        "true",
        "--output-prefix",
        output_prefix(out_dir, prefix),
        # Named without the prefix: SUMO adds it.
        "--tripinfo-output",
        str(out_dir / "tripinfo.xml"),
        *_corridor_fcd_options(scenario, out_dir, prefix, write),
        *routing_options(scenario.routing, out_dir),
    ]


def _corridor_fcd_options(scenario, out_dir, prefix, write):
    """The FCD output on the corridor's edges, every 1 s (:func:`.run.corridor_tables`);
    none without a corridor: SUMO's FCD device looks at every vehicle each period, whatever
    its edge filter keeps (about 15 % of a 1 s step on the Bologna scenario)."""
    if not scenario.corridor_edges:
        return []
    edge_selection = out_dir / f"{prefix}corridor-edges.txt"
    if write:
        # A netedit selection file (one "edge:<id>" a line, not XML); the ids are the
        # network's own (run_scenario checks corridor.edges against it), so hold no newline.
        edge_selection.write_text("".join(f"edge:{e}\n" for e in scenario.corridor_edges))
    return [
        "--fcd-output",
        str(out_dir / "fcd.csv"),
        "--device.fcd.period",
        "1",
        "--fcd-output.filter-edges.input-file",
        str(edge_selection),
        "--fcd-output.attributes",
        "id,lane,pos,speed",
    ]


_LIBC = ctypes.CDLL(None)


class _ConsoleInto:
    """While entered, what the process prints to stdout and stderr (file descriptors 1 and 2:
    SUMO's messages, warnings, statistics and errors) goes to the file at ``path``; a TraCI
    SUMO started inside keeps them for life."""

    _FDS = (1, 2)

    def __init__(self, path):
        self._log = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_APPEND, 0o644)
        self._saved = [os.dup(fd) for fd in self._FDS]

    def __enter__(self):
        sys.stdout.flush()
        sys.stderr.flush()
        for fd in self._FDS:
            os.dup2(self._log, fd)

    def __exit__(self, *exc):
        _LIBC.fflush(None)  # SUMO's buffered C output belongs in the log, not after it
        for fd, saved in zip(self._FDS, self._saved):
            os.dup2(saved, fd)

    @contextlib.contextmanager
    def released(self):
        """Within an entered console: stdout and stderr back where they were while inside."""
        self.__exit__()
        try:
            yield
        finally:
            self.__enter__()

    def close(self):
        os.close(self._log)
        for saved in self._saved:
            os.close(saved)


@dataclass(frozen=True)
class Simulation:
    """One simulation of a run's inputs (:class:`.scenario.RunInputs`): the humps it watches
    (``watched``: their crossings are traced), whether drivers respond to them (``control``;
    the baseline's do not), its demand file (``routes``, written by humpsim; None: the
    scenario's route files alone), where SUMO's outputs go (``out_dir``, each file named
    ``<prefix><name>``), the edges of SUMO's noise output (``noise_edges``,
    :func:`.network_outputs.noise_edges`), and the scenario it simulates when that is not the
    inputs' own (``scenario``: the hump run's with hump-aware route weights,
    :func:`.routing.with_hump_costs`)."""

    prefix: str
    watched: Sequence[Hump]
    control: bool
    routes: Path | None
    out_dir: Path
    noise_edges: Collection[str] = ()
    scenario: Scenario | None = None


PROGRESS_EVERY_S = 10.0
"""Simulated time [s] between two calls of :func:`run_simulation`'s ``progress``."""


def run_simulation(
    inputs: RunInputs,
    simulation: Simulation,
    options: RunOptions | None = None,
    progress: Callable[[float], object] | None = None,
) -> SimulationRecord:
    """Run one ``simulation`` of ``inputs`` with the controller in the loop: its drivers
    respond to each ride class's vehicle model (``scenario.vehicle``, of kind
    ``options.vehicle_model`` if given), through libsumo, or TraCI with ``options.use_traci``
    (``options``: :class:`.scenario.RunOptions`, default all defaults).
    ``progress(elapsed_s)`` is called every :data:`PROGRESS_EVERY_S` simulated seconds with the
    time simulated since the scenario's begin. A scenario without an end runs until its demand
    is done (``inputs.last_departure_s``, :func:`run_window`)."""
    if options is None:
        from .scenario import RunOptions

        options = RunOptions()
    scenario = simulation.scenario or inputs.scenario
    use_traci, routes, prefix = options.use_traci, simulation.routes, simulation.prefix
    out_dir = Path(simulation.out_dir).resolve()  # the output prefix climbs to it from the root
    start_cpu_s, controller_cpu_s = process_cpu_s(), 0.0
    sumo = importlib.import_module("traci" if use_traci else "libsumo")
    refused = (sumo.TraCIException, sumo.FatalTraCIError)
    command = sumo_command(scenario, routes, out_dir, prefix, noise_edges=simulation.noise_edges)
    log_path = out_dir / f"{prefix}sumo-messages.log"
    sumo_console = _ConsoleInto(log_path)
    try:
        if not use_traci:
            with sumo_console:
                if sumo.simulation.isLoaded():
                    sumo.close()  # one libsumo simulation per process: never replace one
        try:
            # TraCI prints its connection retries: not for the user's stdout
            with sumo_console, contextlib.redirect_stdout(io.StringIO()):
                sumo.start(command)
        except refused as error:
            if use_traci:  # TraCI keeps the refused connection as its active one: drop it
                with sumo_console, contextlib.suppress(*refused):
                    sumo.close()
            raise sumo_refusal(scenario, error, log_path, routes) from None
        try:
            motion = sumo_motion(sumo)
            controller = HumpController(
                sumo,
                simulation.watched,
                scenario.ride_class,
                lambda ride_class: scenario.vehicle(ride_class, options.vehicle_model),
                scenario.driver,
                scenario.seed,
                control=simulation.control,
                net=inputs.net,
                approach_m=scenario.approach_m,
                radius_m=scenario.radius_m,
                motion=motion,
            )
            begin, end, departing_until = run_window(scenario, inputs.last_departure_s)
            next_report, clock = begin + PROGRESS_EVERY_S, time.process_time
            # SUMO's and the controller's output goes to the log for the whole loop; only the
            # progress (the bar writes to the terminal) is let out.
            with sumo_console:
                while still_running(sumo, end, departing_until):
                    sumo.simulationStep()
                    step_start_s = clock()  # two clock reads a step: cheap
                    controller.step()
                    controller_cpu_s += clock() - step_start_s
                    if progress is not None and sumo.simulation.getTime() >= next_report:
                        with sumo_console.released():
                            progress(sumo.simulation.getTime() - begin)
                        next_report += PROGRESS_EVERY_S
            controller.finish()
            end_time = sumo.simulation.getTime()
            version = sumo.getVersion()[1]
        except refused as error:
            raise sumo_refusal(scenario, error, log_path, routes) from None
        finally:
            with sumo_console:
                sumo.close()
    finally:
        sumo_console.close()
    return SimulationRecord(
        controller.finished,
        controller.counts,
        out_dir / f"{prefix}tripinfo.xml",
        out_dir / f"{prefix}fcd.csv",
        version,
        end_time,
        motion,
        run_outputs(out_dir, prefix),
        dict(sorted(controller.no_ride_model.items())),
        meandata_paths(out_dir, prefix)[1],
        process_cpu_s() - start_cpu_s,
        controller_cpu_s,
    )


def process_cpu_s() -> float:
    """CPU seconds [s] of this process and of its ended children: TraCI's SUMO is one, waited
    for when the simulation closes."""
    spent = os.times()
    return spent.user + spent.system + spent.children_user + spent.children_system


def run_outputs(out_dir: Path, prefix: str) -> tuple[Path, ...]:
    """The files of the run named ``prefix`` in ``out_dir``, sorted."""
    return tuple(sorted(p for p in Path(out_dir).glob(f"{glob.escape(prefix)}*") if p.is_file()))
