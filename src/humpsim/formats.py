"""Scenario and study files as declared schemas: every field's type, unit, range, default and
meaning in one place, unknown fields refused at every level.

The schemas are pydantic models (strict: TOML's own types, no silent conversion of ``"5"`` to
5; infinities and NaN refused). Paths are resolved while validating: a path written in a file
is relative to that file's folder (``context={"base": folder}``), as in SUMO configurations.
:func:`validate` turns pydantic's errors into the project's one-line ``FILE: FIELD: problem``.
The field tables of docs/scenario-format.md and docs/study-format.md are generated from these
models (:func:`write_docs`).

This module only declares and checks the formats; traffic/scenario.py and study/study.py
build what the simulation consumes from the validated models.
"""

from __future__ import annotations

import math
import re
import types
import typing
from collections.abc import Sequence
from pathlib import Path
from typing import Annotated, Any, Literal

import annotated_types
from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    ValidationError,
    ValidationInfo,
    create_model,
    model_validator,
)
from pydantic_core import ErrorDetails

from .comfort import RATED, THRESHOLD_METRICS, THRESHOLD_UNITS, THRESHOLDS
from .comfort import Threshold as ComfortThreshold
from .drivers import TOLERANCE_MODEL_SOURCES, DriverModel, driver_model, model_names
from .profiles import PROFILES, make_profile, profile_options
from .vehicles import RIDE_CLASSES, occupant_outputs

DEFAULT_RIDE_CLASS_BY_VCLASS = {
    "passenger": "passenger",
    "private": "passenger",
    "taxi": "passenger",
    "evehicle": "passenger",
    "delivery": "van",
    "bus": "bus",
    "coach": "bus",
    "truck": "heavy-truck",
    "trailer": "heavy-truck",
    "motorcycle": "motorcycle",
    "moped": "motorcycle",
    "emergency": "fire-engine",
    # Bologna's "ignoring" vTypes are cars allowed on the bus lanes (vClass "ignoring" lifts
    # lane permissions): sedan, hatchback and wagon shapes, 4.5-5 m, HBEFA passenger-car
    # emissions. A scenario that uses the class otherwise maps it with by_vclass.
    "ignoring": "passenger",
    # No ride model: the ride and driver models are those of motor vehicles on tyres.
    "bicycle": "none",
    "scooter": "none",
    "pedestrian": "none",
    "wheelchair": "none",
    "tram": "none",
    "rail_urban": "none",
    "rail": "none",
    "rail_electric": "none",
    "rail_fast": "none",
    "subway": "none",
    "cable_car": "none",
    "ship": "none",
    "aircraft": "none",
    "drone": "none",
}
"""SUMO vClass -> ride class (vehicles.RIDE_CLASSES, or :data:`NO_RIDE_CLASS`); a scenario
can override any entry; a vClass not listed is a passenger car."""

NO_RIDE_CLASS = "none"
"""The ride class of vehicles humpsim has no model of (bicycles, pedestrians, rail): they are
neither slowed by humps nor evaluated, and are counted as left out (``no_ride_model``)."""

DEFAULT_VTYPES = {
    "car": {"vClass": "passenger", "speedFactor": "normc(1,0.1,0.2,2)"},
    "bus": {"vClass": "bus"},
    "truck": {"vClass": "truck"},
    "emergency": {"vClass": "emergency", "speedFactor": "1.2"},
}
"""vTypes a demand mix may name without defining them (SUMO's class defaults otherwise)."""

DEFAULT_THRESHOLDS = ("brrc_0.5g",)
"""Comfort thresholds a scenario reports when it names none (humpsim.comfort.THRESHOLDS)."""

THRESHOLD_NAME_PATTERN = r"^[A-Za-z0-9][A-Za-z0-9_.\-]*$"
"""A threshold's name: it becomes part of column names (``exceeds_<name>``)."""

SHARE_TOLERANCE = 1e-6
"""How far a mix's shares may sum from 1 (TOML decimals are not exact binary fractions)."""


class _Table(BaseModel):
    """One table of a file: unknown fields are errors, values keep TOML's types."""

    model_config = ConfigDict(extra="forbid", strict=True, allow_inf_nan=False, frozen=True)


def _field(default=..., description="", unit=None, **constraints):
    """A declared field: ``unit`` goes into the generated docs beside the range."""
    extra = {"unit": unit} if unit else None
    if isinstance(default, (list, dict)):
        constraints["validate_default"] = True
    return Field(default, description=description, json_schema_extra=extra, **constraints)


# --- value types ---------------------------------------------------------------------------


def _existing_file(value, info: ValidationInfo) -> Path:
    """A file path relative to the validated file's folder (``context["base"]``), resolved;
    an error unless the file exists."""
    if isinstance(value, Path):
        value = str(value)
    if not isinstance(value, str) or not value:
        raise ValueError(f"must be a file path, got {value!r}")
    resolved = (Path(info.context["base"]) / value).resolve()
    if not resolved.is_file():
        raise ValueError(f"no such file: {value}")
    return resolved


def _one_or_list(value):
    """A single string where a list of paths is expected means a list of one."""
    return [value] if isinstance(value, str) else value


def _known(names, what):
    def check(value):
        if value not in names:
            raise ValueError(f"unknown {what} {value!r} (known: {', '.join(names)})")
        return value

    return check


class _Named(str):
    """How the generated docs name a value type (pydantic ignores it)."""


File = Annotated[Path, BeforeValidator(_existing_file), _Named("file path")]
Files = Annotated[list[File], BeforeValidator(_one_or_list), _Named("list of file paths")]
RideClass = Annotated[
    str,
    AfterValidator(_known(list(RIDE_CLASSES), "ride class")),
    _Named("ride class (`humpsim vehicles`)"),
]
MappedRideClass = Annotated[
    str,
    AfterValidator(_known([*RIDE_CLASSES, NO_RIDE_CLASS], "ride class")),
    _Named('ride class (`humpsim vehicles`), or "none"'),
]
EdgeId = Annotated[str, annotated_types.MinLen(1), _Named("edge id")]
Share = Annotated[float, annotated_types.Ge(0), _Named("share >= 0")]


def _sums_to_one(mix):
    total = sum(mix.values())
    if abs(total - 1.0) > SHARE_TOLERANCE:
        raise ValueError(f"shares must sum to 1, got {total:.4g}")
    return mix


Mix = Annotated[
    dict[str, Share],
    annotated_types.MinLen(1),
    AfterValidator(_sums_to_one),
    _Named("table of vType = share, summing to 1"),
]


def _vtype_attributes(attrs):
    """SUMO vType attributes as the strings the route file gets; vClass is required."""
    if not isinstance(attrs, dict):
        raise ValueError(f"must be a table of SUMO vType attributes, got {attrs!r}")
    if "vClass" not in attrs:
        raise ValueError("needs a vClass (and any other SUMO vType attributes)")
    if "id" in attrs:
        raise ValueError("the vType's id is its table name; remove id")
    for key, value in attrs.items():
        if not isinstance(value, (str, int, float)) or (
            isinstance(value, float) and not math.isfinite(value)
        ):
            raise ValueError(f"{key}: must be a text, a finite number or a boolean, got {value!r}")
    return {
        key: (str(value).lower() if isinstance(value, bool) else str(value))
        for key, value in attrs.items()
    }


VTypeAttributes = Annotated[
    dict[str, Any],
    AfterValidator(_vtype_attributes),
    _Named("vType table (SUMO attributes, with vClass)"),
]


UNIT_SUFFIXES = {"_ms2": "m/s^2", "_kmh": "km/h", "_g": "g", "_m": "m", "_s": "s"}
"""Units named by a quantity's suffix (the project's naming rule, docs/scenario-format.md)."""


def _unit_of(name):
    return next((unit for suffix, unit in UNIT_SUFFIXES.items() if name.endswith(suffix)), None)


def _driver_fields():
    """``model`` (a registered driver model) and optional overrides of every parameter of
    the default model (the drivers package stays the one authority on its parameters and
    checks them when the model is made)."""
    declared: dict = {
        "file": (
            File | None,
            Field(
                None,
                description="a driver-model file (`humpsim calibrate` writes driver.toml); "
                "the fields given here override its values",
            ),
        ),
        "model": (
            str | None,
            Field(
                None,
                description="the driver model: one of " + ", ".join(model_names()),
                json_schema_extra={"model_default": model_names()[0]},
            ),
        ),
    }
    for name, default in driver_model().to_dict().items():
        if name == "model":
            continue
        kind = (
            dict[str, float]
            if isinstance(default, dict)
            else str
            if isinstance(default, str)
            else float
        )
        extra = {"model_default": default} | ({"unit": _unit_of(name)} if _unit_of(name) else {})
        declared[name] = (
            kind | None,
            Field(None, description=TOLERANCE_MODEL_SOURCES.get(name, ""), json_schema_extra=extra),
        )
    return declared


# --- scenario ------------------------------------------------------------------------------


class SumoTable(_Table):
    """``[sumo]``: the SUMO inputs."""

    net: File | None = _field(None, "the network (.net.xml); default: the sumocfg's net-file")
    sumocfg: File | None = _field(
        None,
        "your own SUMO configuration: its net-file, route-files and additional-files "
        "are used (paths in it relative to it)",
    )
    route_files: Files = _field([], "SUMO route files, with or instead of [demand]")
    additional_files: Files = _field([], "anything else SUMO should load")
    options: list[str] = _field([], "more sumo command-line options, passed as they are")


class HumpsTable(_Table):
    """``[humps]``: speed_hump POIs in SUMO additional files (`humpsim place` writes one)."""

    file: File | None = _field(None, "the hump file")
    files: Files = _field([], "several hump files loaded together (hump ids must differ)")

    @model_validator(mode="after")
    def _one_way(self):
        if self.file is not None and self.files:
            raise ValueError("give humps.file or humps.files, not both")
        return self

    @property
    def paths(self) -> tuple[Path, ...]:
        return (self.file,) if self.file is not None else tuple(self.files)


class FlowTable(_Table):
    """``[[demand.flow]]``: generated demand, Poisson arrivals."""

    id: str | None = _field(None, "flow id (default: flow<number>)", min_length=1)
    edges: list[EdgeId] = _field(
        ...,
        "the route: first and last edge (an origin-destination pair: SUMO routes each "
        "vehicle at insertion, see [routing]), or all of them (a fixed route)",
        min_length=1,
    )
    vehicles_per_hour: float = _field(..., "arrival rate", "veh/h", gt=0)
    mix: Mix = _field({"car": 1.0}, "shares of vTypes (names from [vtypes]), summing to 1")


class DemandTable(_Table):
    """``[demand]``: generated demand."""

    flow: list[FlowTable] = _field([], "generated flows, one [[demand.flow]] table each")


class RideClassesTable(_Table):
    """``[ride_classes]``: which ride class a vehicle is (`humpsim vehicles` lists them)."""

    by_vtype: dict[str, MappedRideClass] = _field(
        {}, 'ride class by vType id, looked up first; "none": not evaluated, not slowed'
    )
    by_vclass: dict[str, MappedRideClass] = _field(
        {}, "ride class by SUMO vClass, overriding the defaults; else passenger"
    )


class VehiclesTable(_Table):
    """``[vehicles]``: the vehicle models of the ride classes (`humpsim vehicles` lists each
    class's presets, outputs and parameters)."""

    model: Literal["half-car", "quarter-car"] | None = _field(
        None,
        "vehicle model kind of every ride class (default: each class's own, half-car "
        "where it has one; `humpsim run --model` overrides it)",
    )
    rated: dict[RideClass, list[str]] = _field(
        {},
        "per ride class, the occupant outputs its summaries rate and its driver protects "
        "(the worst counts; default: a car's driver's seat, a bus's passengers)",
    )
    parameters: dict[RideClass, dict[str, float]] = _field(
        {},
        "per ride class, parameters of its model replaced (keys as in `humpsim vehicles "
        "--json`, e.g. driver_seat.seat_hz)",
    )


DriverTable = create_model(
    "DriverTable",
    __base__=_Table,
    __doc__="``[driver]``: overrides of the driver model "
    "(docs/driver-calibration.md); the model checks the ranges.",
    **_driver_fields(),
)


def _driver_model(table) -> DriverModel:
    """The driver model a table names, with its given overrides (ValueError from the drivers
    package); with ``file``, the file's model with the table's overrides on top."""
    given = table.model_dump(exclude_none=True)
    path = given.pop("file", None)
    name = given.pop("model", None)
    if path is not None:
        file_name, file_overrides = read_driver_file(path)
        if name is not None and name != file_name:
            raise ValueError(
                f"model: {name!r} given beside file {path}, whose model is {file_name!r} "
                "(give one of them)"
            )
        return driver_model(file_name, file_overrides | given)
    return driver_model(name, given)


class DriverFile(_Table):
    """A driver-model file (``humpsim calibrate`` writes one: driver.toml)."""

    driver: dict[str, Any] = _field(..., "the model and its parameters, as a [driver] table")
    calibration: dict[str, Any] = _field({}, "how the parameters were found (shown only)")


def read_driver_file(path: str | Path) -> tuple[str | None, dict]:
    """(model name, parameter overrides) of the driver-model file at ``path``; ValueError
    ``FILE: FIELD: problem`` when it is no such file."""
    path = Path(path)
    declared = validate(DriverFile, read_toml(path), path)
    if "file" in declared.driver:
        raise ValueError(f"{path}: driver.file: a driver-model file cannot name another")
    table = validate(DriverTable, declared.driver, path)
    given = table.model_dump(exclude_none=True)
    try:
        driver_model(given.get("model"), {k: v for k, v in given.items() if k != "model"})
    except ValueError as error:
        raise ValueError(f"{path}: driver: {error}") from None
    return given.pop("model", None), given


def load_driver_file(path: str | Path) -> DriverModel:
    """The driver model of the driver-model file at ``path`` (``--driver FILE``)."""
    name, overrides = read_driver_file(path)
    return driver_model(name, overrides)


def _occupant_output(value):
    if value != RATED and value not in occupant_outputs():
        known = ", ".join([RATED, *occupant_outputs()])
        raise ValueError(f"unknown occupant output {value!r} (known: {known})")
    return value


class ThresholdTable(_Table):
    """``[[comfort.thresholds]]``: a comfort threshold: a built-in one by its name alone, or
    your own with metric, value and unit."""

    name: str = _field(
        ...,
        f"a built-in threshold ({', '.join(THRESHOLDS)}), or your own's name (letters, digits, "
        "_ . -: it names the columns exceeds_<name> and exceedance_rate_<name>)",
        pattern=THRESHOLD_NAME_PATTERN,
    )
    metric: Annotated[str, AfterValidator(_known(list(THRESHOLD_METRICS), "metric"))] | None = (
        _field(
            None,
            "what is limited: "
            + "; ".join(f"{k}: {v['means']}" for k, v in THRESHOLD_METRICS.items()),
        )
    )
    value: float | None = _field(None, "the limit: a crossing above it exceeds it (in unit)", ge=0)
    unit: Annotated[str, AfterValidator(_known(list(THRESHOLD_UNITS), "unit"))] | None = _field(
        None,
        "of value: g or m/s^2 (accelerations, a_w, MTVV), m/s^3 (jerk), m/s^1.75 (VDV)",
    )
    on: Annotated[str, AfterValidator(_occupant_output)] = _field(
        RATED,
        "the occupant output measured: rated (the worst of each class's rated occupants: "
        "a car's driver's seat, a bus's passengers) or one output (`humpsim vehicles`, e.g. "
        "driver_seat; crossings of classes without it are not counted)",
    )

    @model_validator(mode="after")
    def _defined(self):
        given = [k for k in ("metric", "value", "unit") if getattr(self, k) is not None]
        if self.name in THRESHOLDS:
            if given or "on" in self.model_fields_set:
                raise ValueError(f"{self.name!r} is a built-in threshold: give yours another name")
            return self
        if not given:
            raise ValueError(
                f"unknown threshold {self.name!r} (built in: {', '.join(THRESHOLDS)}; or "
                "define one with name, metric, value and unit)"
            )
        missing = [k for k in ("metric", "value", "unit") if getattr(self, k) is None]
        if missing:
            raise ValueError(f"threshold {self.name!r}: {missing[0]}: missing")
        self.threshold()  # a unit of another dimension than the metric's
        return self

    def threshold(self) -> ComfortThreshold:
        """The threshold this table declares (ValueError for a unit that does not fit)."""
        if self.name in THRESHOLDS:
            return THRESHOLDS[self.name]
        assert self.metric is not None and self.value is not None and self.unit is not None
        return ComfortThreshold(self.name, self.metric, self.value, self.unit, self.on)


def _named_thresholds(value):
    """A threshold given by its name alone (a string) is the table of that name."""
    if isinstance(value, list):
        return [{"name": item} if isinstance(item, str) else item for item in value]
    return value


def _unique_threshold_names(tables):
    seen = set()
    for i, table in enumerate(tables):
        if table.name in seen:
            raise ValueError(f"duplicate threshold name {table.name!r} (thresholds[{i}])")
        seen.add(table.name)
    return tables


class ComfortTable(_Table):
    """``[comfort]``: the comfort thresholds each crossing is counted against; their exceedance
    rates are reported per hump, class, design and in studies."""

    thresholds: Annotated[
        list[ThresholdTable],
        BeforeValidator(_named_thresholds),
        AfterValidator(_unique_threshold_names),
        _Named("list of threshold names or tables"),
    ] = _field(
        list(DEFAULT_THRESHOLDS),
        "built-in threshold names and/or [[comfort.thresholds]] tables of your own",
    )

    def defined(self) -> tuple[ComfortThreshold, ...]:
        """The thresholds, in the order given."""
        return tuple(table.threshold() for table in self.thresholds)


class CorridorTable(_Table):
    """``[corridor]``: the street whose travel times are measured."""

    edges: list[EdgeId] | None = _field(
        None,
        "where travel time, delay and the speed profile are measured "
        "(default: the first flow's edges)",
    )


class CaptureTable(_Table):
    """``[capture]``: where the controller watches a hump."""

    approach_m: float = _field(
        50.0, "where approach_speed_kmh is read, upstream of a hump", "m", gt=0
    )
    radius_m: float = _field(
        200.0, "drivers see a hump from this far; at least approach_m + 20", "m", gt=0
    )

    @model_validator(mode="after")
    def _beyond_approach(self):
        if self.radius_m < self.approach_m + 20:
            raise ValueError(
                f"radius_m must exceed approach_m + 20 m "
                f"({self.approach_m + 20:g}), got {self.radius_m:g}"
            )
        return self


class RoutingTable(_Table):
    """``[routing]``: route choice (docs/routing.md)."""

    hump_aware: bool = _field(
        False,
        "the hump run's routing sees each hump's time cost (the passenger car's, from the "
        "driver model) in the edge travel times; the baseline never does",
    )
    adapt_to_traffic: bool = _field(
        True,
        "SUMO's rerouting device updates edge travel times from the speeds it sees (so it "
        "also learns the humps' delays from traffic on humped streets); false keeps the "
        "free-flow times (plus the hump costs with hump_aware)",
    )
    rerouting_period_s: float | None = _field(
        None,
        "every vehicle gets SUMO's rerouting device and is rerouted en route this often, "
        "in both runs (default: only flows given by first and last edge are routed, at "
        "insertion)",
        "s",
        gt=0,
    )
    choice: Literal["fastest", "logit"] = _field(
        "fastest",
        "how vehicles given by origin and destination choose: fastest (SUMO's rerouting "
        "device, every vehicle its fastest route) or logit (each vehicle draws among route "
        "alternatives by their generalised costs, duarouter; docs/routing.md)",
    )
    logit_theta_per_s: float = _field(
        0.1,
        "the logit's dispersion theta: a route costing 1 s more is taken exp(-theta) times "
        "as often (choice = logit)",
        "1/s",
        gt=0,
    )
    discomfort_s_per_g: float = _field(
        10.0,
        "travel time a driver gives to avoid one hump crossing felt at 1 g, added to each "
        "hump's time cost (choice = logit)",
        "s/g",
        ge=0,
    )
    route_alternatives: int = _field(
        3,
        "routes per vehicle to choose from at most: free-flow fastest, fastest around the "
        "humps, fastest by generalised cost, and more by randomly disturbed costs "
        "(choice = logit)",
        ge=2,
        le=10,
    )


class OutputsTable(_Table):
    """``[outputs]``: SUMO's network outputs of both runs (docs/network-outputs.md)."""

    emissions: bool = _field(
        True,
        "SUMO's emission model per edge (CO2, CO, HC, NOx, PMx, fuel by each vType's HBEFA "
        "class); it adds about 40 % to SUMO's own time, so large scenarios may leave it out",
    )
    noise: bool = _field(True, "SUMO's Harmonoise noise model on the humped streets")


class ScenarioFile(_Table):
    """Top level: a scenario file."""

    name: str | None = _field(None, "label in tables and plots (default: the file name)")
    seed: int = _field(42, "SUMO's --seed and the driver draws", ge=0)
    begin_s: float | None = _field(
        None, "simulation start (SUMO's --begin); default: the sumocfg's <begin>, else 0", "s", ge=0
    )
    duration_s: float | None = _field(
        None,
        "simulated time from begin_s: the run ends at begin_s + duration_s (SUMO's "
        "--end); default: the sumocfg's <end> minus begin_s, else when the demand is done "
        "(generated flows then depart for 1800 s)",
        "s",
        gt=0,
    )
    step_length_s: float | None = _field(
        None,
        "SUMO step (any: the ride model reconstructs the motion between steps as SUMO "
        "integrates it); default: the sumocfg's <step-length>, else SUMO's 1 with a sumocfg "
        "(as sumo -c runs it) and 0.1 without",
        "s",
        gt=0,
    )
    sumo: SumoTable = _field({}, "the SUMO inputs")
    humps: HumpsTable = _field({}, "the hump files")
    demand: DemandTable = _field({}, "generated demand")
    vtypes: dict[str, VTypeAttributes] = _field(
        {},
        "SUMO vType attributes per vType id (car, bus, truck, emergency exist by default "
        "and can be redefined)",
    )
    ride_classes: RideClassesTable = _field({}, "ride classes of vehicles")
    vehicles: VehiclesTable = _field({}, "vehicle models of the ride classes")
    driver: DriverTable = _field({}, "driver-model overrides")
    comfort: ComfortTable = _field({}, "comfort thresholds")
    corridor: CorridorTable = _field({}, "the measured corridor")
    capture: CaptureTable = _field({}, "crossing capture")
    routing: RoutingTable = _field({}, "route choice")
    outputs: OutputsTable = _field({}, "network outputs")

    @model_validator(mode="after")
    def _consistent(self):
        # Errors raised here carry their own field path: pydantic has no location for them.
        if self.sumo.net is None and self.sumo.sumocfg is None:
            raise ValueError("sumo.net: missing (give sumo.net or sumo.sumocfg)")
        if self.humps.file is None and not self.humps.files:
            raise ValueError(
                "humps.file: missing (a SUMO additional file of speed_hump POIs; "
                "make one with `humpsim place`)"
            )
        known = set(DEFAULT_VTYPES) | set(self.vtypes)
        for i, flow in enumerate(self.demand.flow):
            for vtype in flow.mix:
                if vtype not in known:
                    raise ValueError(
                        f"demand.flow[{i}].mix.{vtype}: unknown vType (define it "
                        f"under [vtypes.{vtype}])"
                    )
        if not self.demand.flow and not self.sumo.route_files and self.sumo.sumocfg is None:
            raise ValueError(
                "demand: no traffic: give [[demand.flow]], sumo.route_files or sumo.sumocfg"
            )
        try:
            _driver_model(self.driver)
        except ValueError as error:
            raise ValueError(f"driver: {error}") from None
        return self

    def driver_model(self) -> DriverModel:
        return _driver_model(self.driver)


# --- study ---------------------------------------------------------------------------------


class PlacementTable(_Table):
    """``[placement]``: where humps go."""

    edges: list[EdgeId] | None = _field(
        None, "the chain of edges, in driving order (default: the base scenario's corridor)"
    )
    spacings_m: list[Annotated[float, annotated_types.Gt(0)]] = _field(
        [], "one placement per spacing, for every [[design]]", "m"
    )
    offset_m: float | None = _field(
        None, "first hump from the chain start (default: half a spacing)", "m", ge=0
    )
    both_directions: bool = _field(False, "each hump also serves the opposite direction")
    clearance_m: float = _field(20.0, "kept free from junctions", "m", ge=0)
    hump_files: Files = _field([], "explicit placements, used as they are (their own designs)")


def _profile_option_fields():
    """Every profile option of humpsim.profiles, typed by its default (points_csv a file)."""
    declared = {}
    for name in PROFILES:
        for option, default in profile_options(name).items():
            if option in declared:
                continue
            if option == "points_csv":
                kind, unit = File, None
            elif isinstance(default, str):
                kind, unit = str, None
            else:
                kind, unit = float, _unit_of(option)
            owners = [p for p in PROFILES if option in profile_options(p)]
            declared[option] = (
                kind | None,
                Field(
                    None,
                    description=f"option of {', '.join(owners)}",
                    json_schema_extra={"unit": unit} if unit else None,
                ),
            )
    return declared


class _DesignBase(_Table):
    name: str | None = _field(None, "label (default: design<number>)", min_length=1)
    profile: str = _field(..., f"one of {', '.join(PROFILES)}")
    height_m: float | None = _field(None, "hump height", "m", gt=0)
    length_m: float | None = _field(None, "hump length along the road", "m", gt=0)

    @model_validator(mode="after")
    def _buildable(self):
        try:
            make_profile(self.profile, self.height_m, self.length_m, **self.options())
        except TypeError as error:  # e.g. a dimension the profile needs is missing
            raise ValueError(str(error)) from None
        return self

    def options(self) -> dict:
        """The profile options given (points_csv as an absolute path)."""
        return {
            k: (str(v) if isinstance(v, Path) else v)
            for k, v in self.model_dump(exclude_none=True).items()
            if k not in _DesignBase.model_fields
        }


DesignTable = create_model(
    "DesignTable",
    __base__=_DesignBase,
    __doc__="``[[design]]``: one hump design; any profile option may be added.",
    **_profile_option_fields(),
)


class DemandLevel(_Table):
    """``[[demand]]``: a demand level."""

    name: str | None = _field(None, "label (default: demand<number>)", min_length=1)
    scale: float = _field(1.0, "every flow's vehicles/hour times this", gt=0)


class MixLevel(_Table):
    """``[[mix]]``: a vehicle mix."""

    name: str | None = _field(None, "label (default: mix<number>)", min_length=1)
    mix: Mix | None = _field(None, "replaces every generated flow's mix (default: unchanged)")


class _DriverLevelBase(_Table):
    name: str | None = _field(None, "label (default: driver<number>)", min_length=1)

    def overrides(self) -> dict:
        """The driver-model parameters this level sets (a driver-model file as its absolute
        path)."""
        given = self.model_dump(exclude_none=True, exclude={"name"})
        if "file" in given:
            given["file"] = str(given["file"])
        return given


DriverLevel = create_model(
    "DriverLevel",
    __base__=_DriverLevelBase,
    __doc__="``[[driver]]``: a driver-model variant: overrides of the base scenario's [driver].",
    **_driver_fields(),
)


class RankingTable(_Table):
    """``[ranking]``: the report's ranking criterion."""

    design_speed_kmh: float = _field(30.0, "the speed the humps are designed for", "km/h", gt=0)
    ride_class: RideClass = _field("passenger", "whose comfort decides")
    threshold: str | None = _field(
        None,
        "the base scenario's threshold whose exceedance rates the report plots and the "
        "ranking table shows (default: its first, brrc_0.5g unless it defines others)",
        min_length=1,
    )
    limit_g: float | None = _field(
        None,
        "comfort limit on the peak acceleration at the rated occupants at the design speed "
        "(default: this model's value on the BRRC reference hump at that speed, 0.438 g for a "
        "car at 30 km/h, where BRRC printed about 0.5 g: the model's own terms)",
        "g",
        gt=0,
    )


class ReplicationsTable(_Table):
    """``[replications]``: run more seeds until the measure that matters is precise enough
    (FHWA Traffic Analysis Toolbox vol. III, 2004, appendix B; see docs/study-format.md)."""

    measure: str = _field(
        "v85_midway_speed_kmh",
        "the per-run value whose interval must be narrow enough, over all vehicles "
        "(the measures are listed in docs/study-format.md)",
    )
    half_width: float = _field(
        ..., "the precision asked for: +- this around the mean, in the measure's unit", gt=0
    )
    confidence: float = _field(
        0.95,
        "confidence level of that interval, and of the report's intervals and tests",
        gt=0,
        lt=1,
    )
    min_runs: int = _field(
        3, "runs of every configuration before the first decision (FHWA: a few)", ge=2, le=1000
    )
    max_runs: int = _field(
        25, "at most this many runs per configuration (TxDOT's cap: 25)", ge=2, le=1000
    )

    @model_validator(mode="after")
    def _ordered(self):
        if self.max_runs < self.min_runs:
            raise ValueError(f"max_runs ({self.max_runs}) is below min_runs ({self.min_runs})")
        return self


def _unique_names(label):
    def check(levels):
        seen = set()
        for i, level in enumerate(levels):
            name = level.name or f"{label}{i + 1}"
            if name in seen:
                raise ValueError(f"duplicate name {name!r} ({label}[{i}])")
            seen.add(name)
        return levels

    return check


class StudyFile(_Table):
    """Top level: a study file."""

    name: str | None = _field(None, "label of the study (default: the file name)")
    base_scenario: File = _field(..., "the scenario file every run starts from")
    seeds: list[Annotated[int, annotated_types.Ge(0)]] | None = _field(
        None,
        "replications: each configuration runs once per seed (default: the base scenario's "
        "seed); with [replications], the first seeds, continued by consecutive integers",
        min_length=1,
    )
    duration_s: float | None = _field(None, "overrides the base scenario's duration", "s", gt=0)
    placement: PlacementTable = _field({}, "where humps go")
    design: Annotated[list[DesignTable], AfterValidator(_unique_names("design"))] = _field(
        [], "hump designs, placed at every spacing"
    )
    demand: Annotated[list[DemandLevel], AfterValidator(_unique_names("demand"))] = _field(
        [{"name": "base"}], "demand levels", min_length=1
    )
    mix: Annotated[list[MixLevel], AfterValidator(_unique_names("mix"))] = _field(
        [{"name": "base"}], "vehicle mixes", min_length=1
    )
    driver: Annotated[list[DriverLevel], AfterValidator(_unique_names("driver"))] = _field(
        [{"name": "default"}], "driver-model variants", min_length=1
    )
    ranking: RankingTable = _field({}, "the ranking criterion")
    replications: ReplicationsTable | None = _field(
        None, "replications until precise enough (default: exactly the seeds given)"
    )

    @model_validator(mode="after")
    def _seeds(self):
        if self.seeds and len(set(self.seeds)) != len(self.seeds):
            raise ValueError(f"seeds: a seed given twice, got {self.seeds}")
        if self.seeds and self.replications and len(self.seeds) > self.replications.max_runs:
            raise ValueError(
                f"seeds: {len(self.seeds)} seeds, more than replications.max_runs "
                f"({self.replications.max_runs})"
            )
        return self

    @model_validator(mode="after")
    def _something_to_place(self):
        if self.placement.spacings_m and not self.design:
            raise ValueError("design: spacings need at least one [[design]]")
        if not self.placement.spacings_m and not self.placement.hump_files:
            raise ValueError("placement: give spacings_m (with [[design]] tables) or hump_files")
        return self


# --- validation and its messages -----------------------------------------------------------


def read_toml(path: str | Path, error: type[Exception] = ValueError) -> dict:
    """The TOML file at ``path`` as a dict; ``error`` with one line naming the file when it
    cannot be read or is no TOML."""
    import tomllib

    try:
        return tomllib.loads(Path(path).read_text(encoding="utf-8"))
    except OSError as problem:
        raise error(f"{path}: cannot read ({problem.strerror})") from None
    except (tomllib.TOMLDecodeError, UnicodeDecodeError) as problem:
        raise error(f"{path}: not valid TOML: {problem}") from None


def validate(
    model: type[BaseModel],
    raw: dict,
    path: str | Path,
    error: type[ValueError] = ValueError,
) -> Any:  # an instance of model; Any as the create_model tables are no types to mypy
    """``raw`` (a dict read from the TOML file at ``path``) validated as ``model``, paths
    resolved against ``path``'s folder; ``error`` (a ValueError subclass) with one line
    ``FILE: FIELD: problem`` for the first problem found."""
    path = Path(path)
    try:
        return model.model_validate(raw, context={"base": path.parent})
    except ValidationError as problems:
        raise error(f"{path}: {describe(problems.errors(include_url=False), model)}") from None


def describe(errors: Sequence[ErrorDetails], model: type[BaseModel]) -> str:
    """``FIELD: problem`` for the first of pydantic's errors (dotted path, list indices in
    brackets, the refused value)."""
    first = errors[0]
    where = field_path(first["loc"])
    kind, message = first["type"], first["msg"]
    if kind == "value_error":
        message = message.removeprefix("Value error, ")
    elif kind == "extra_forbidden":
        known = _known_fields(model, first["loc"][:-1])
        message = "unknown field" + (f" (known: {', '.join(known)})" if known else "")
    elif kind == "missing":
        message = "missing"
    else:
        message = re.sub(r" or instance of \w+", "", message)
        message = f"{message[0].lower()}{message[1:]}, got {first['input']!r}"
    return f"{where}: {message}" if where else message


def field_path(loc: Sequence[int | str]) -> str:
    """``('demand', 'flow', 2, 'mix')`` -> ``demand.flow[2].mix``."""
    text = ""
    for part in loc:
        if isinstance(part, int):
            text += f"[{part}]"
        elif part == "[key]":
            text += " (key)"
        else:
            text += f".{part}" if text else str(part)
    return text


def _known_fields(model, loc) -> list[str]:
    """The declared fields of the table at ``loc`` (for "unknown field" messages)."""
    current = model
    for part in loc:
        if isinstance(part, int):
            continue
        if (
            not (isinstance(current, type) and issubclass(current, BaseModel))
            or part not in current.model_fields
        ):
            return []
        current = _table_of(current.model_fields[part].annotation)
    if isinstance(current, type) and issubclass(current, BaseModel):
        return sorted(current.model_fields)
    return []


def _table_of(annotation):
    """The model inside an annotation (``list[FlowTable]``, ``Annotated[...]``), or None."""
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in typing.get_args(annotation):
        found = _table_of(arg)
        if found is not None:
            return found
    return None


# --- generated documentation ---------------------------------------------------------------

SCENARIO_TABLES = (
    ("", ScenarioFile),
    ("sumo", SumoTable),
    ("humps", HumpsTable),
    ("demand.flow", FlowTable),
    ("ride_classes", RideClassesTable),
    ("vehicles", VehiclesTable),
    ("driver", DriverTable),
    ("comfort", ComfortTable),
    ("comfort.thresholds", ThresholdTable),
    ("corridor", CorridorTable),
    ("capture", CaptureTable),
    ("routing", RoutingTable),
    ("outputs", OutputsTable),
)
STUDY_TABLES = (
    ("", StudyFile),
    ("placement", PlacementTable),
    ("design", DesignTable),
    ("demand", DemandLevel),
    ("mix", MixLevel),
    ("driver", DriverLevel),
    ("ranking", RankingTable),
    ("replications", ReplicationsTable),
)
DOC_BEGIN = "<!-- BEGIN generated by humpsim.formats.write_docs -->"


def field_tables(tables: Sequence[tuple[str, type[BaseModel]]]) -> str:
    """Markdown tables of every field of ``tables`` ((TOML table name, model) pairs)."""
    parts = []
    for table, model in tables:
        many = typing.get_origin(_annotation_in(tables[0][1], table)) is list
        title = (f"`[[{table}]]`" if many else f"`[{table}]`") if table else "Top level"
        parts.append(f"{title}: {_summary(model.__doc__)}\n")
        parts.append("| field | type | unit | range | default | meaning |")
        parts.append("|---|---|---|---|---|---|")
        for name, info in model.model_fields.items():
            # every field here gives a dict, never pydantic's callable form
            extra = typing.cast(dict[str, Any], info.json_schema_extra or {})
            default = (
                "required"
                if info.is_required()
                else _default(extra.get("model_default", info.default))
            )
            parts.append(
                f"| `{info.alias or name}` | {_type_name(info.annotation, info.metadata)} "
                f"| {extra.get('unit', '')} | {_range(info.annotation, info.metadata)} "
                f"| {default} | {info.description or ''} |"
            )
        parts.append("")
    return "\n".join(parts).rstrip() + "\n"


def _annotation_in(model, dotted):
    """The annotation of the field at ``dotted`` (e.g. ``demand.flow``) below ``model``."""
    annotation = None
    for part in dotted.split(".") if dotted else ():
        annotation = model.model_fields[part].annotation
        model = _table_of(annotation)
    return annotation


def write_docs(docs_dir: str | Path) -> None:
    """Regenerate the field tables of docs/scenario-format.md and docs/study-format.md
    (docs/calibration.md's: :func:`humpsim.calibrate.site.write_docs`)."""
    from ._generated import replace_generated_block

    docs_dir = Path(docs_dir)
    replace_generated_block(
        docs_dir / "scenario-format.md", DOC_BEGIN, field_tables(SCENARIO_TABLES)
    )
    replace_generated_block(docs_dir / "study-format.md", DOC_BEGIN, field_tables(STUDY_TABLES))


def _summary(doc):
    """A table's docstring without its leading ````[name]``: ``."""
    text = " ".join((doc or "").split())
    return text.split(": ", 1)[1] if ": " in text else text


def _type_name(annotation, metadata=()) -> str:
    named = [m for m in metadata if isinstance(m, _Named)]
    if named:
        return str(named[0])
    origin, args = typing.get_origin(annotation), typing.get_args(annotation)
    if origin is Annotated:
        return _type_name(args[0], args[1:])
    if origin in (typing.Union, types.UnionType):
        return " or ".join(_type_name(a) for a in args if a is not type(None))
    if origin is Literal:
        return " or ".join(f'`"{a}"`' for a in args)
    if origin is list:
        item = _type_name(args[0])
        return "list of tables" if item == "table" else f"list of {item}"
    if origin is dict:
        return f"table of {_type_name(args[1])}"
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return "table"
    return {float: "number", int: "integer", str: "text", bool: "boolean"}.get(
        annotation, str(annotation)
    )


def _range(annotation, metadata) -> str:
    """The bounds a field declares, also those of a list's items ("each > 0")."""
    bounds = _bounds(metadata, annotation)
    if typing.get_origin(annotation) is list:
        item = typing.get_args(annotation)[0]
        if typing.get_origin(item) is Annotated:
            inner, *item_metadata = typing.get_args(item)
            bounds += [f"each {b}" for b in _bounds(item_metadata, inner)]
    return ", ".join(bounds)


def _bounds(metadata, annotation):
    text = str in (annotation, *typing.get_args(annotation))
    bounds = []
    for item in metadata:
        for attr, symbol in (("gt", ">"), ("ge", ">="), ("lt", "<"), ("le", "<=")):
            if getattr(item, attr, None) is not None:
                bounds.append(f"{symbol} {getattr(item, attr):g}")
        if getattr(item, "min_length", None) == 1:
            bounds.append("not empty" if text else "at least one")
    return bounds


def _default(value) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return f"`{value:g}`"
    if isinstance(value, str):
        return f'`"{value}"`'
    if isinstance(value, bool):
        return f"`{str(value).lower()}`"
    if isinstance(value, (list, dict)) and not value:
        return ""
    if isinstance(value, list) and len(value) == 1 and isinstance(value[0], dict):
        return f"one level `{value[0]['name']}`, unchanged"
    return f"`{value}`"
