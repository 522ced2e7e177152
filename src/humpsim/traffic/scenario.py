"""Scenario files (TOML): what to simulate, validated with one clear message per problem.

A scenario names the SUMO inputs (a network, or a user's own ``.sumocfg``), the hump files,
the demand (flows in vehicles/hour with a vehicle mix, and/or SUMO route files), the vTypes,
the mapping of SUMO vTypes/vClasses to ride classes, driver-model overrides, comfort
thresholds, seed and duration. The format is declared in :mod:`humpsim.formats` and
documented in docs/scenario-format.md; paths resolve relative to the scenario file, and paths
inside a ``.sumocfg`` relative to the ``.sumocfg``, as in SUMO.
"""

from __future__ import annotations

import dataclasses
import math
import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import TypeVar
from xml.etree.ElementTree import ParseError

import sumolib

from .. import comfort, drivers, formats
from ..formats import DEFAULT_RIDE_CLASS_BY_VCLASS, DEFAULT_VTYPES, NO_RIDE_CLASS
from ..vehicles import get_vehicle
from . import humps as hump_files
from . import routing

_PathT = TypeVar("_PathT", str, Path)


class ScenarioError(ValueError):
    """A scenario problem; the message names the file and the field."""


@dataclass(frozen=True)
class Flow:
    """Generated demand: ``vehicles_per_hour`` along ``edges`` (from, to or full route),
    split over vTypes by ``mix`` (shares summing to 1), Poisson arrivals."""

    id: str
    edges: tuple[str, ...]
    vehicles_per_hour: float
    mix: dict


@dataclass(frozen=True)
class Scenario:
    """A validated scenario, every path absolute. ``route_files`` and ``additional_files``
    hold the sumocfg's own files first, then the scenario's."""

    path: Path
    name: str
    seed: int
    duration_s: float | None  # None: until the demand is done (:data:`OPEN_END_CAP_S`)
    step_length_s: float
    net: Path
    sumocfg: Path | None
    route_files: tuple[Path, ...]
    additional_files: tuple[Path, ...]
    sumo_options: tuple[str, ...]
    humps_files: tuple[Path, ...]
    flows: tuple[Flow, ...]
    vtypes: dict
    ride_class_by_vtype: dict
    ride_class_by_vclass: dict
    driver: drivers.DriverModel
    thresholds: tuple[comfort.Threshold, ...]
    corridor_edges: tuple[str, ...]
    approach_m: float = 50.0
    radius_m: float = 200.0
    begin_s: float = 0.0
    vehicle_model: str | None = None
    rated_outputs: dict = field(default_factory=dict)
    vehicle_parameters: dict = field(default_factory=dict)
    routing: routing.Routing = field(default_factory=routing.Routing)
    emissions_output: bool = True  # SUMO's emission model per edge in both runs
    noise_output: bool = True  # SUMO's Harmonoise model on the humped streets in both runs
    raw: dict = field(default_factory=dict, repr=False)

    @property
    def end_s(self) -> float | None:
        """When the simulation ends [s] (SUMO's --end); None: when its demand is done."""
        return None if self.duration_s is None else self.begin_s + self.duration_s

    @property
    def flows_end_s(self) -> float:
        """Until when the generated flows depart [s]: the end, else
        :data:`DEFAULT_FLOWS_DURATION_S` after the begin."""
        end = self.end_s
        return self.begin_s + DEFAULT_FLOWS_DURATION_S if end is None else end

    def ride_class(self, vtype: str, vclass: str) -> str:
        """The ride class of a vehicle: by its vType id, else its vClass, else passenger;
        :data:`humpsim.formats.NO_RIDE_CLASS` for vehicles humpsim has no ride model of."""
        if vtype in self.ride_class_by_vtype:
            return self.ride_class_by_vtype[vtype]
        return self.ride_class_by_vclass.get(vclass, "passenger")

    def vehicle(self, ride_class: str, model: str | None = None):
        """The vehicle model of ``ride_class``: of kind ``model`` (default the scenario's
        ``[vehicles] model``, else the class's own), with the scenario's parameters and rated
        outputs for the class (:func:`humpsim.vehicles.get_vehicle`)."""
        vehicle = get_vehicle(
            ride_class, model or self.vehicle_model, self.vehicle_parameters.get(ride_class)
        )
        rated = self.rated_outputs.get(ride_class)
        if rated is None or tuple(rated) == tuple(vehicle.state_space().rated):
            return vehicle
        if not hasattr(vehicle, "rated"):
            raise ValueError(
                f"ride class {ride_class!r}: a {vehicle.kind} has the one output "
                f"{vehicle.state_space().rated[0]!r}; rated {list(rated)} cannot "
                "be chosen"
            )
        return dataclasses.replace(vehicle, rated=tuple(rated))


def read_toml(path: str | Path, error: type[Exception] | None = None) -> dict:
    """The TOML file at ``path`` as a dict (:func:`humpsim.formats.read_toml`); ``error``
    (default ScenarioError) names the file."""
    return formats.read_toml(path, error or ScenarioError)


def load_scenario(path: str | Path) -> Scenario:
    """Read and validate a scenario file; ScenarioError naming file and field on problems."""
    return scenario_from_dict(read_toml(path), path)


def scenario_from_dict(raw: dict, path: str | Path) -> Scenario:
    """Validate a scenario given as a dict (as read from TOML); relative paths resolve against
    ``path``'s folder and messages name ``path``. Studies build their runs' scenarios so."""
    path = Path(path)
    declared = formats.validate(formats.ScenarioFile, raw, path, ScenarioError)
    sumo = declared.sumo
    try:
        inputs = sumocfg_inputs(sumo.sumocfg) if sumo.sumocfg is not None else SumocfgInputs()
    except ScenarioError as error:  # the scenario and its field first, then the sumocfg's own
        raise ScenarioError(f"{path}: sumo.sumocfg: {error}") from None
    net = sumo.net or inputs.net
    if net is None:
        raise ScenarioError(
            f"{path}: sumo.sumocfg: {sumo.sumocfg} names no <net-file> (give sumo.net)"
        )
    flows = tuple(
        Flow(flow.id or f"flow{i}", tuple(flow.edges), flow.vehicles_per_hour, dict(flow.mix))
        for i, flow in enumerate(declared.demand.flow)
    )
    corridor = declared.corridor.edges
    if corridor is None:
        corridor = flows[0].edges if flows else ()
    # The time window: the scenario's own fields, else its sumocfg's, else humpsim's defaults.
    begin_s = _first_given(declared.begin_s, inputs.begin_s, 0.0)
    duration_s = declared.duration_s
    if duration_s is None and inputs.end_s is not None:
        duration_s = inputs.end_s - begin_s
        if duration_s <= 0:
            raise ScenarioError(
                f"{path}: duration_s: the sumocfg {sumo.sumocfg} ends at "
                f"{inputs.end_s:g} s, not after begin_s {begin_s:g} s: give "
                "duration_s"
            )
    scenario = Scenario(
        path=path.resolve(),
        name=declared.name or path.stem,
        seed=declared.seed,
        duration_s=duration_s,
        # A sumocfg that names no step runs at SUMO's own default, as `sumo -c` runs it.
        step_length_s=_first_given(
            declared.step_length_s,
            inputs.step_length_s,
            DEFAULT_STEP_LENGTH_S if sumo.sumocfg is None else SUMO_DEFAULT_STEP_LENGTH_S,
        ),
        begin_s=begin_s,
        net=net,
        sumocfg=sumo.sumocfg,
        # SUMO's -r and -a on the command line replace the sumocfg's lists: keep its own
        # files by naming them too.
        route_files=inputs.route_files + tuple(sumo.route_files),
        additional_files=inputs.additional_files + tuple(sumo.additional_files),
        sumo_options=tuple(sumo.options),
        humps_files=declared.humps.paths,
        flows=flows,
        vtypes={name: dict(attrs) for name, attrs in DEFAULT_VTYPES.items()}
        | {name: dict(attrs) for name, attrs in declared.vtypes.items()},
        ride_class_by_vtype=dict(declared.ride_classes.by_vtype),
        ride_class_by_vclass=DEFAULT_RIDE_CLASS_BY_VCLASS | dict(declared.ride_classes.by_vclass),
        driver=declared.driver_model(),
        thresholds=declared.comfort.defined(),
        corridor_edges=tuple(corridor),
        approach_m=declared.capture.approach_m,
        radius_m=declared.capture.radius_m,
        vehicle_model=declared.vehicles.model,
        rated_outputs={k: tuple(v) for k, v in declared.vehicles.rated.items()},
        vehicle_parameters={k: dict(v) for k, v in declared.vehicles.parameters.items()},
        routing=routing.Routing(
            **declared.routing.model_dump(), configured="routing" in declared.model_fields_set
        ),
        emissions_output=declared.outputs.emissions,
        noise_output=declared.outputs.noise,
        raw=raw,
    )
    # Each ride class the scenario can meet is built once, to check its vehicle now.
    named = [
        (f"vehicles.{table}.{ride_class}", ride_class)
        for table in ("rated", "parameters")
        for ride_class in getattr(declared.vehicles, table)
    ]
    mapped = {
        "passenger",
        *scenario.ride_class_by_vtype.values(),
        *scenario.ride_class_by_vclass.values(),
    } - {NO_RIDE_CLASS}
    for where, ride_class in named + [("vehicles.model", c) for c in sorted(mapped)]:
        try:
            scenario.vehicle(ride_class)
        except ValueError as error:
            raise ScenarioError(f"{path}: {where}: {error}") from None
    return scenario


DEFAULT_FLOWS_DURATION_S = 1800.0
"""How long [s] generated flows depart in a scenario that gives no end (nor its sumocfg)."""

OPEN_END_CAP_S = 86400.0
"""A scenario without an end runs, as ``sumo -c`` runs it, until its demand is done (no
vehicle left or waiting to depart after the last departure its files name), but at most this
long [s] after that last departure: a safety cap, one simulated day, that no trip of a real
scenario reaches, and that bounds one whose vehicles never arrive (teleporting disabled)."""

DEFAULT_STEP_LENGTH_S = 0.1
"""SUMO step [s] of a scenario without a sumocfg that gives none."""

SUMO_DEFAULT_STEP_LENGTH_S = 1.0
"""SUMO's own default step [s] (``--step-length``): that of a sumocfg that names none."""


def _first_given(*values):
    return next(v for v in values if v is not None)


@dataclass(frozen=True)
class SumocfgInputs:
    """The input files a SUMO configuration names, absolute, and its time window [s] (None
    where it sets none)."""

    net: Path | None = None
    route_files: tuple[Path, ...] = ()
    additional_files: tuple[Path, ...] = ()
    begin_s: float | None = None
    end_s: float | None = None
    step_length_s: float | None = None


SUMOCFG_FILE_OPTIONS = ("net-file", "route-files", "additional-files")
"""The sumocfg inputs humpsim reads (and checks exist); SUMO reads the rest itself."""

SUMOCFG_TIME_OPTIONS = ("begin", "end", "step-length")
"""The sumocfg's time options humpsim reads: it passes them to SUMO itself (see
:func:`humpsim.traffic.simulate.sumo_command`)."""


def sumo_time_s(text: str) -> float:
    """A SUMO time value [s]: seconds, or ``[[[d:]h:]m:]s`` as SUMO also reads it; ValueError
    otherwise."""
    parts = text.strip().split(":")
    if len(parts) > 4 or not all(parts):
        raise ValueError(text)
    seconds = 0.0
    for part, scale in zip(reversed(parts), (1, 60, 3600, 86400)):
        seconds += float(part) * scale
    if not math.isfinite(seconds):
        raise ValueError(text)
    return seconds


def sumocfg_inputs(sumocfg: Path) -> SumocfgInputs:
    """The net, route and additional files of a SUMO configuration, resolved relative to the
    configuration (SUMO's rule); ScenarioError naming the sumocfg and the option for a file
    that does not exist or an unreadable configuration."""
    sumocfg = Path(sumocfg)
    found = {name: () for name in SUMOCFG_FILE_OPTIONS}
    times = {}
    try:
        for element in sumolib.xml.parse(
            str(sumocfg), list(SUMOCFG_FILE_OPTIONS + SUMOCFG_TIME_OPTIONS)
        ):
            value = element.getAttributeSecure("value") or ""
            if element.name in SUMOCFG_TIME_OPTIONS:
                try:
                    times[element.name] = sumo_time_s(value)
                except ValueError:
                    raise ScenarioError(
                        f"{sumocfg}: {element.name}: not a time in seconds: {value!r}"
                    ) from None
                continue
            # SUMO separates the files of a list by commas
            names = [name.strip() for name in value.split(",") if name.strip()]
            resolved = []
            for name in names:
                file = (sumocfg.parent / name).resolve()
                if not file.is_file():
                    raise ScenarioError(f"{sumocfg}: {element.name}: no such file: {name}")
                resolved.append(file)
            found[element.name] += tuple(resolved)
    except ParseError as error:
        raise ScenarioError(f"{sumocfg}: not a readable SUMO configuration ({error.msg})") from None
    nets = found["net-file"]
    if len(nets) > 1:
        raise ScenarioError(f"{sumocfg}: net-file: names {len(nets)} networks, SUMO takes one")
    end = times.get("end")
    return SumocfgInputs(
        nets[0] if nets else None,
        found["route-files"],
        found["additional-files"],
        times.get("begin"),
        None if end is not None and end < 0 else end,  # -1: SUMO's "none"
        times.get("step-length"),
    )


def read_scenario_humps(scenario: Scenario, net: sumolib.net.Net) -> list:
    """The humps of all the scenario's hump files, loaded together
    (:func:`humps.read_hump_files`: ids unique and humps apart across the files)."""
    return hump_files.read_hump_files(scenario.humps_files, net, net_name=scenario.net.name)


@dataclass(frozen=True)
class RunOptions:
    """How a run is made, beyond its scenario: the keywords of
    :func:`humpsim.traffic.run.run_scenario`, passed down its stages (and into each simulation,
    :func:`humpsim.traffic.simulate.run_simulation`) as one object."""

    progress: bool = True
    use_traci: bool = False
    overwrite: bool = False
    plots: bool = True
    vehicle_model: str | None = None
    baseline_cache: Path | None = None
    baseline_humps: list | None = None


@dataclass(frozen=True)
class RunInputs:
    """What a run reads before SUMO starts, once: the scenario, its network (with internal
    lanes, :func:`humps.load_net`), its directional humps (:func:`read_scenario_humps`) and,
    for a scenario without an end, the last departure of its demand [s]
    (:func:`last_departure_s`; None with an end)."""

    scenario: Scenario
    net: sumolib.net.Net
    humps: list
    last_departure_s: float | None = None


def read_run_inputs(scenario: Scenario) -> RunInputs:
    """The :class:`RunInputs` of ``scenario``, checked with one clear message each
    (ScenarioError, HumpFileError, ValueError naming the file): the scenario's own files first
    (hump files UTF-8 text, :func:`utf8_file`; the demand's last departure, for a scenario
    without an end), then the network and what stands on it (the humps, the chain of the
    corridor's edges)."""
    for path in scenario.humps_files:
        utf8_file(path)
    # Without an end the run lasts until its demand is done (the progress counts to it).
    last = None if scenario.end_s is not None else last_departure_s(scenario)
    net = hump_files.load_net(scenario.net)
    humps = read_scenario_humps(scenario, net)
    if scenario.corridor_edges:
        try:
            hump_files.chain_starts_m(net, scenario.corridor_edges)
        except ValueError as error:
            raise ScenarioError(f"{scenario.path}: corridor.edges: {error}") from None
    return RunInputs(scenario, net, humps, last)


def utf8_file(path: _PathT) -> _PathT:
    """``path``, once its contents are known to be UTF-8 text (the encoding of the hump
    files read here), else a ValueError naming the file and the first bad byte."""
    try:
        Path(path).read_bytes().decode("utf-8")
    except UnicodeDecodeError as error:
        raise ValueError(f"{path}: not UTF-8 text ({error.reason} at byte {error.start})") from None
    return path


_NOT_XML = re.compile(r"[\x00-\x08\x0b\x0c\x0e-\x1f\ufffe\uffff]")
"""Characters XML 1.0 has no place for, not even as character references."""


def write_demand(scenario: Scenario, path: str | Path) -> Path | None:
    """Write the scenario's generated flows as a SUMO route file (vTypes + flows), or None.
    Written with an XML library, so no value can add attributes or break the file; a value
    XML cannot hold at all (a control character) is a ScenarioError naming its field."""
    if not scenario.flows:
        return None

    def text(value, where):
        value = str(value)
        if _NOT_XML.search(value):
            raise ScenarioError(
                f"{scenario.path}: {where}: {value!r} holds a control "
                "character, which XML (and so SUMO) cannot read"
            )
        return value

    root = ET.Element(
        "routes",
        {
            "xmlns:xsi": "http://www.w3.org/2001/XMLSchema-instance",
            "xsi:noNamespaceSchemaLocation": "http://sumo.dlr.de/xsd/routes_file.xsd",
        },
    )
    used = {vtype for flow in scenario.flows for vtype, share in flow.mix.items() if share > 0}
    for name in sorted(used):
        attrs = {
            key: text(value, f"vtypes.{name}.{key}") for key, value in scenario.vtypes[name].items()
        }
        ET.SubElement(root, "vType", {"id": text(name, f"vtypes.{name}")} | attrs)
    for i, flow in enumerate(scenario.flows):
        for vtype, share in flow.mix.items():
            rate_per_s = flow.vehicles_per_hour * share / 3600.0
            if rate_per_s <= 0:
                continue
            edges = [text(e, f"demand.flow[{i}].edges") for e in flow.edges]
            route = {"from": edges[0], "to": edges[-1]} | (
                {"via": " ".join(edges[1:-1])} if len(edges) > 2 else {}
            )
            ET.SubElement(
                root,
                "flow",
                {
                    "id": text(f"{flow.id}.{vtype}", f"demand.flow[{i}].id"),
                    "type": vtype,
                    **route,
                    "begin": f"{scenario.begin_s:.15g}",
                    "end": f"{scenario.flows_end_s:.15g}",
                    "period": f"exp({rate_per_s:.6g})",
                    "departLane": "best",
                    "departSpeed": "max",
                },
            )
    ET.indent(root, space="    ")
    path = Path(path)
    ET.ElementTree(root).write(path, encoding="UTF-8", xml_declaration=True)
    return path


_DEPARTING = {"vehicle", "trip", "person", "container"}
_FLOWING = {"flow", "personFlow", "containerFlow"}


def last_departure_s(scenario: Scenario) -> float:
    """The latest departure [s] of the scenario's demand: its generated flows' end
    (:attr:`Scenario.flows_end_s`), and what its route and additional files name: a
    vehicle's, trip's, person's or container's ``depart``, a flow's ``end`` (or, with
    ``number`` and ``period``, its last vehicle's start; SUMO's default end of a flow without
    either: 24 h after its ``begin``). Departures that are no time ("triggered", "now") are not
    counted; the begin if there is none. Streams each file, holding one element at a time."""
    latest = scenario.flows_end_s if scenario.flows else scenario.begin_s
    for path in (*scenario.route_files, *scenario.additional_files):
        try:
            root = None
            for event, element in ET.iterparse(path, events=("start", "end")):
                if root is None:
                    root = element
                if event == "start":
                    continue
                tag = element.tag
                if tag in _DEPARTING:
                    latest = max(latest, _time_or(element.get("depart"), latest))
                elif tag in _FLOWING:
                    latest = max(latest, _flow_end_s(element, latest))
                else:
                    continue
                root.clear()  # what has been read: memory stays that of one element
        except (OSError, ParseError) as error:  # SUMO names the problem when it reads it
            raise ScenarioError(f"{scenario.path}: {path}: cannot be read ({error})") from None
    return latest


def _time_or(text, default):
    try:
        return sumo_time_s(text) if text is not None else default
    except ValueError:
        return default


def _flow_end_s(flow, default):
    begin = _time_or(flow.get("begin"), 0.0)
    if flow.get("end") is not None:
        return _time_or(flow.get("end"), default)
    number, period = flow.get("number"), flow.get("period")
    try:
        if number is not None and period is not None:
            return begin + (float(number) - 1) * sumo_time_s(period)
    except ValueError:
        pass  # "exp(0.1)" and the like: a random period, SUMO's default end
    return begin + 86400.0
