"""The site file of ``humpsim calibrate``: surveyed streets, their humps and their surveys.

A declared schema (pydantic, as the scenario and study files: unknown fields refused, types
and ranges checked, one line ``FILE: FIELD: problem`` for the first problem). The field
tables of docs/calibration.md are generated from it (:data:`SITE_TABLES`).
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Literal

import annotated_types
from pydantic import create_model, model_validator

from ..formats import (
    File,
    RideClass,
    _DesignBase,
    _field,
    _profile_option_fields,
    _Table,
    _unique_names,
)

SURVEY_COLUMNS = ("speed_kmh", "time", "direction", "class", "headway_s")
"""Columns of a per-vehicle survey file humpsim reads (``speed_kmh`` required); a site file
maps its own names onto them (``[site.survey.columns]``)."""

BIN_COLUMNS = ("speed_low_kmh", "speed_high_kmh", "count", "class")
"""Columns of a binned survey file (``class`` optional; an ``interval`` or ``time`` column,
if present, is summed over)."""

SUMMARY_STATISTICS = {"mean_kmh": None, "median_kmh": 50.0, "v85_kmh": 85.0, "v15_kmh": 15.0}
"""Summary statistics a survey may give, with the percentile each is (None: the mean)."""


class _HumpBase(_DesignBase):
    position_m: float = _field(..., "the hump's centre, metres along the street", "m", ge=0)

    def options(self) -> dict:
        """The profile options given (not the hump's position)."""
        return {k: v for k, v in super().options().items() if k != "position_m"}


SiteHump = create_model(
    "SiteHump",
    __base__=_HumpBase,
    __doc__="``[[site.hump]]``: a hump of the street: its design (any profile of "
    "`humpsim design`, measured included) and where it is.",
    **_profile_option_fields(),
)


if TYPE_CHECKING:  # create_model's class is no type to mypy; its base has every attribute used
    SiteHumpTable = _HumpBase
else:
    SiteHumpTable = SiteHump


class FiltersTable(_Table):
    """``[filters]``: which surveyed vehicles are kept, as practice does it."""

    min_headway_s: float = _field(
        4.0,
        "free-flowing vehicles only: headway to the vehicle ahead over this (TRB 1980, "
        "trid.trb.org/view/269322); needs a headway_s or time column, else no headway filter",
        "s",
        ge=0,
    )
    min_speed_kmh: float = _field(
        15.0,
        "speeds at or below this are dropped (parking, turning, cyclists); the fit is "
        "conditional on speeds above it",
        "km/h",
        ge=0,
    )


class FitTable(_Table):
    """``[fit]``: what is fitted and how precisely."""

    model: str | None = _field(
        None, "the driver model fitted (a registered name; default: humpsim's default)"
    )
    free: list[str] | None = _field(
        None,
        "parameters fitted (default: those the surveys identify: see docs/calibration.md); "
        "the others keep the model's values",
    )
    bootstrap: int = _field(100, "bootstrap resamples for the intervals", ge=0, le=10_000)
    confidence: float = _field(0.95, "level of the intervals", gt=0, lt=1)
    seed: int = _field(1, "random seed of the bootstrap and the simulated drivers", ge=0)
    simulated_drivers: int = _field(
        8_000,
        "drivers simulated per survey for the predicted speed distribution",
        ge=1000,
        le=1_000_000,
    )
    measurement_error_kmh: float = _field(
        0.5, "speed measurement error (normal sd) of the instruments", "km/h", gt=0, le=10
    )
    percentile: float = _field(
        85.0, "the percentile whose sample size is checked (ITE formula)", gt=0, lt=100
    )
    permitted_error_kmh: float = _field(
        2.0, "permitted error of that percentile at 95 % (ITE formula)", "km/h", gt=0
    )


class ColumnsTable(_Table):
    """``[site.survey.columns]``: the survey file's own column names for humpsim's."""

    speed_kmh: str | None = _field(None, "column of speeds")
    time: str | None = _field(None, "column of passing times (seconds or date-times)")
    direction: str | None = _field(None, "column of directions")
    class_: str | None = _field(None, "column of vehicle classes", alias="class")
    headway_s: str | None = _field(None, "column of headways")
    speed_low_kmh: str | None = _field(None, "binned files: column of bin lower edges")
    speed_high_kmh: str | None = _field(None, "binned files: column of bin upper edges")
    count: str | None = _field(None, "binned files: column of counts")

    def mapping(self) -> dict[str, str]:
        """File column -> humpsim column, for the columns renamed."""
        given = self.model_dump(exclude_none=True, by_alias=True)
        return {theirs: ours for ours, theirs in given.items()}


class SurveyTable(_Table):
    """``[[site.survey]]``: one spot-speed survey at one position."""

    name: str | None = _field(None, "label (default: survey<number>)", min_length=1)
    period: Literal["before", "after"] = _field(
        ..., "before the humps (free speeds) or after (the drivers' response)"
    )
    position_m: float | None = _field(None, "metres along the street", "m", ge=0)
    at_hump: str | None = _field(None, "at this hump (its name)", min_length=1)
    midway: list[str] | None = _field(
        None, "midway between these two humps (their names)", min_length=2, max_length=2
    )
    travel: Literal["forward", "backward"] = _field(
        "forward",
        "forward: the direction of increasing position; backward: the other one "
        "(positions are mirrored)",
    )
    direction: str | None = _field(
        None, "keep only the file's rows with this value in its direction column"
    )
    where: dict[str, str] = _field(
        {},
        "keep only the file's rows whose columns have these values (e.g. a run's "
        'spot_speeds_midway.csv: { run = "humps", after_hump = "h3" })',
    )
    file: File | None = _field(
        None, "per-vehicle records (speed_kmh, ...) or binned counts (speed_low_kmh, ...)"
    )
    columns: ColumnsTable = _field({}, "the file's own column names")
    class_map: dict[str, RideClass] = _field(
        {}, "the file's vehicle classes -> ride classes (unmapped classes are dropped)"
    )
    ride_class: RideClass = _field("passenger", "ride class of a file without a class column")
    resolution_kmh: float | None = _field(
        None,
        "per-vehicle speeds are recorded to this (default: 1 if all are whole numbers, else 0.1)",
        "km/h",
        gt=0,
    )
    vehicles_per_hour: float | None = _field(
        None,
        "flow in the surveyed direction, all vehicles (default: from the file's passing "
        "times or headways; none: drivers are taken to meet no one)",
        "veh/h",
        gt=0,
    )
    min_headway_s: float | None = _field(
        None,
        "binned or summary data: the headway over which the counter kept free-flowing "
        "vehicles (per-vehicle files are filtered by [filters])",
        "s",
        ge=0,
    )
    mean_kmh: float | None = _field(None, "summary: mean speed", "km/h", gt=0)
    median_kmh: float | None = _field(None, "summary: median speed", "km/h", gt=0)
    v85_kmh: float | None = _field(None, "summary: 85th percentile speed", "km/h", gt=0)
    v15_kmh: float | None = _field(None, "summary: 15th percentile speed", "km/h", gt=0)
    sd_kmh: float | None = _field(None, "summary: standard deviation", "km/h", gt=0)
    n: int | None = _field(None, "summary: vehicles measured", ge=1)

    @model_validator(mode="after")
    def _one_position_and_data(self):
        given = [x is not None for x in (self.position_m, self.at_hump, self.midway)]
        if sum(given) != 1:
            raise ValueError("give exactly one of position_m, at_hump, midway")
        stats = [getattr(self, k) is not None for k in SUMMARY_STATISTICS]
        if self.file is None and not any(stats):
            raise ValueError("no data: give a file or summary statistics (mean_kmh, v85_kmh, ...)")
        if self.file is not None and any(stats):
            raise ValueError("give a file or summary statistics, not both")
        return self

    def summaries(self) -> dict[str, float]:
        return {k: getattr(self, k) for k in SUMMARY_STATISTICS if getattr(self, k) is not None}


class SiteTable(_Table):
    """``[[site]]``: one surveyed street."""

    name: str | None = _field(None, "label (default: site<number>)", min_length=1)
    speed_limit_kmh: float = _field(..., "the posted limit", "km/h", gt=0, le=200)
    length_m: float = _field(..., "length of the surveyed street", "m", gt=0, le=20_000)
    hold_out: bool = _field(
        False, "not fitted: its after surveys are predicted from the others' fit"
    )
    hump: list[SiteHumpTable] = _field(
        [], "the humps (none before they are built)", max_length=1000
    )
    survey: list[SurveyTable] = _field(..., "the surveys", min_length=1)

    @model_validator(mode="after")
    def _positions(self):
        names = [h.name or f"hump{i + 1}" for i, h in enumerate(self.hump)]
        if len(set(names)) != len(names):
            raise ValueError(f"hump: two humps named alike in {names}")
        for i, hump in enumerate(self.hump):
            if hump.position_m > self.length_m:
                raise ValueError(
                    f"hump[{i}].position_m: {hump.position_m:g} m is off the street "
                    f"(length_m {self.length_m:g})"
                )
        for i, survey in enumerate(self.survey):
            where = f"survey[{i}]"
            if survey.position_m is not None and survey.position_m > self.length_m:
                raise ValueError(
                    f"{where}.position_m: {survey.position_m:g} m is off the street "
                    f"(length_m {self.length_m:g})"
                )
            for key in ("at_hump", "midway"):
                for name in [getattr(survey, key)] if key == "at_hump" else survey.midway or []:
                    if name is not None and name not in names:
                        raise ValueError(
                            f"{where}.{key}: no hump named {name!r} (humps: "
                            f"{', '.join(names) or 'none'})"
                        )
            if survey.period == "after" and not self.hump:
                raise ValueError(f"{where}.period: 'after' but the site has no [[site.hump]]")
        return self

    def hump_names(self) -> list[str]:
        return [h.name or f"hump{i + 1}" for i, h in enumerate(self.hump)]


class SiteFile(_Table):
    """Top level: a site file of ``humpsim calibrate``."""

    name: str | None = _field(None, "label of the calibration (default: the file name)")
    fit: FitTable = _field({}, "what is fitted")
    filters: FiltersTable = _field({}, "which vehicles are kept")
    site: Annotated[list[SiteTable], annotated_types.MinLen(1)] = _field(
        ..., "the surveyed streets, one [[site]] table each"
    )

    @model_validator(mode="after")
    def _names(self):
        _unique_names("site")([s for s in self.site])
        if all(s.hold_out for s in self.site):
            raise ValueError("site: every site is held out; nothing to fit")
        return self


SITE_TABLES = (
    ("", SiteFile),
    ("fit", FitTable),
    ("filters", FiltersTable),
    ("site", SiteTable),
    ("site.hump", SiteHump),
    ("site.survey", SurveyTable),
    ("site.survey.columns", ColumnsTable),
)
"""The tables of a site file, for the generated docs."""

DOC_BEGIN = "<!-- BEGIN generated by humpsim.calibrate.site.write_docs -->"


def write_docs(docs_dir: str | Path) -> None:
    """Regenerate the field tables of docs/calibration.md."""
    from .._generated import replace_generated_block
    from ..formats import field_tables

    path = Path(docs_dir) / "calibration.md"
    replace_generated_block(path, DOC_BEGIN, field_tables(SITE_TABLES))


def load_site_file(path: str | Path):
    """The validated :class:`SiteFile` at ``path`` (ValueError: ``FILE: FIELD: problem``)."""
    from ..formats import read_toml, validate

    return validate(SiteFile, read_toml(path), path)
