"""Survey data as the fit sees it: interval-censored counts, or summary statistics.

Every kind of survey becomes one :class:`SurveyData` per ride class:

- per-vehicle records: each speed is an interval of the recording resolution around it
  (a record of 27 km/h is a speed in [26.5, 27.5)), identical intervals counted together;
- binned counts: the bins are the intervals;
- summary statistics: values with their sample size (weak constraints: one or two
  quantiles).

so that the per-vehicle and binned data share one likelihood (:mod:`.fit`), conditional on
speeds above the lowest speed the filters keep.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

from ..vehicles import RIDE_CLASSES
from .site import SUMMARY_STATISTICS

ASSUMED_SUMMARY_N = 50
"""Sample size assumed for summary statistics given without ``n``: the least a spot-speed
survey should have (Iowa State CTRE, Handbook of Simplified Practice for Traffic Studies)."""


@dataclass(frozen=True)
class Position:
    """Where a survey was taken, in the direction of travel.

    ``kind`` is ``"hump"`` (on hump ``index``), ``"point"`` (``distance_m`` from the
    street's start in the direction of travel) or ``"free"`` (before the humps were built:
    the free-speed distribution)."""

    kind: str
    index: int = -1
    distance_m: float = 0.0
    backward: bool = False
    """Travel against the street's positions: ``index`` and ``distance_m`` are then those of
    the street seen in that direction (:attr:`humpsim.calibrate.fit.SiteGeometry.backward`)."""

    def describe(self, names: list[str]) -> str:
        way = ", backward" if self.backward else ""
        if self.kind == "hump":
            ordered = names[::-1] if self.backward else names
            return f"at {ordered[self.index]}{way}"
        if self.kind == "free":
            return f"{self.distance_m:g} m along{way}, no humps"
        return f"{self.distance_m:g} m along{way}"


@dataclass
class SurveyData:
    """One survey's data of one ride class."""

    site: str
    survey: str
    period: str
    ride_class: str
    position: Position
    low_kmh: np.ndarray = field(default_factory=lambda: np.zeros(0))
    high_kmh: np.ndarray = field(default_factory=lambda: np.zeros(0))
    count: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    truncation_kmh: float = 0.0
    summaries: dict[str, float] = field(default_factory=dict)
    summary_n: int = 0
    summary_sd_kmh: float | None = None
    speeds_kmh: np.ndarray | None = None
    """The kept per-vehicle speeds (plots and quantiles), None for binned or summary data."""
    min_headway_s: float | None = None
    """The headway filter applied to the data [s] (None: none; the prediction applies the
    same one to the simulated drivers)."""
    vehicles_per_hour: float | None = None
    """The flow in the surveyed direction [veh/h], all vehicles (None: unknown)."""
    notes: list[str] = field(default_factory=list)

    @property
    def label(self) -> str:
        suffix = "" if self.ride_class == "passenger" else f" ({self.ride_class})"
        return f"{self.site}/{self.survey}{suffix}"

    @property
    def has_distribution(self) -> bool:
        return len(self.count) > 0

    @property
    def n(self) -> int:
        return int(self.count.sum()) if self.has_distribution else self.summary_n

    def observed_cdf(self) -> tuple[np.ndarray, np.ndarray]:
        """(speeds [km/h], share of the vehicles slower [-]) at the intervals' edges, for
        data with a distribution (the first interval's lower edge, then each upper edge)."""
        edges = np.concatenate([[self.low_kmh[0]], self.high_kmh])
        return edges, np.concatenate([[0.0], np.cumsum(self.count) / self.count.sum()])

    def resampled(self, rng: np.random.Generator) -> SurveyData:
        """A bootstrap copy: counts drawn multinomially from the observed shares (vehicles
        resampled with replacement), or summaries drawn about their values with their
        standard errors (:func:`summary_standard_error_kmh`, sd as given or 15 % of the
        value when not)."""
        from dataclasses import replace

        if self.has_distribution:
            n = int(self.count.sum())
            return replace(self, count=rng.multinomial(n, self.count / n), speeds_kmh=None)
        sd = self.summary_sd_kmh or 0.15 * np.mean(list(self.summaries.values()))
        drawn = {
            stat: value
            + rng.standard_normal()
            * summary_standard_error_kmh(sd, self.summary_n, SUMMARY_STATISTICS[stat])
            for stat, value in self.summaries.items()
        }
        return replace(self, summaries=drawn)


def summary_standard_error_kmh(sd_kmh: float, n: int, percentile: float | None) -> float:
    """Standard error [km/h] of a survey's mean (``percentile`` None) or percentile [%] from
    ``n`` vehicles of speed sd ``sd_kmh`` [km/h]: S sqrt((2 + U^2) / (2 n)), U the standard
    normal's quantile of the percentile (0 for the mean and the median) (ITE, Manual of
    Transportation Engineering Studies: its sample-size formula solved for the error)."""
    from scipy.stats import norm

    u = 0.0 if percentile is None else float(norm.ppf(percentile / 100.0))
    return float(sd_kmh * np.sqrt((2.0 + u * u) / (2.0 * n)))


def ite_sample_size(sd_kmh: float, percentile: float, permitted_error_kmh: float) -> int:
    """Vehicles needed for a ``percentile`` [%] speed within ``permitted_error_kmh`` [km/h]
    at 95 %: N = S^2 z^2 (2 + U^2) / (2 E^2), z = 1.96 (ITE, Manual of Transportation
    Engineering Studies; S = 5.3 mph, E = 3 mph at the 85th gives 18)."""
    from scipy.stats import norm

    u = float(norm.ppf(percentile / 100.0))
    z = 1.959963984540054
    # rounded to the nearest vehicle, as ITE's example does (18.4 -> 18)
    return int(round(sd_kmh**2 * z**2 * (2 + u * u) / (2 * permitted_error_kmh**2)))


# --- reading ---------------------------------------------------------------------------------


def read_survey(
    site_name: str, survey, position: Position, filters, label: str
) -> list[SurveyData]:
    """The :class:`SurveyData` of one ``[[site.survey]]`` (one per ride class in its data).
    ValueError naming the file, column and value for unreadable or empty data."""
    base = dict(site=site_name, survey=label, period=survey.period, position=position)
    if survey.file is None:
        n = survey.n
        base["vehicles_per_hour"] = survey.vehicles_per_hour
        base["min_headway_s"] = survey.min_headway_s
        notes = []
        if n is None:
            n = ASSUMED_SUMMARY_N
            notes.append(f"no n given: {n} vehicles assumed (the least a survey should have)")
        return [
            SurveyData(
                **base,
                ride_class=survey.ride_class,
                summaries=survey.summaries(),
                summary_n=n,
                summary_sd_kmh=survey.sd_kmh,
                notes=notes,
            )
        ]
    path = Path(survey.file)
    frame = _read_csv(path).rename(columns=survey.columns.mapping())
    if "speed_kmh" in frame.columns:
        return _per_vehicle(path, frame, survey, filters, base)
    if {"speed_low_kmh", "speed_high_kmh", "count"} <= set(frame.columns):
        return _binned(path, frame, survey, filters, base)
    raise ValueError(
        f"{path}: columns: no speed_kmh column (per-vehicle records) nor speed_low_kmh, "
        f"speed_high_kmh, count (binned counts); found {', '.join(map(str, frame.columns))} "
        "(map yours in [site.survey.columns])"
    )


def _read_csv(path: Path) -> pd.DataFrame:
    try:
        frame = pd.read_csv(path, dtype=str, skipinitialspace=True)
    except pd.errors.EmptyDataError:
        raise ValueError(f"{path}: empty file") from None
    except (pd.errors.ParserError, UnicodeDecodeError) as error:
        first = str(error).strip().splitlines()[0]
        raise ValueError(f"{path}: not a readable CSV: {first}") from None
    frame.columns = [str(c).strip() for c in frame.columns]
    return frame


def _numbers(path, frame, column, blank=None) -> np.ndarray:
    """The column as floats; ValueError naming the first row that is not a finite number
    (a blank cell is ``blank`` when that is given)."""
    values = pd.to_numeric(frame[column], errors="coerce").to_numpy(dtype=float)
    if blank is not None:
        values = np.where(frame[column].isna().to_numpy(), blank, values)
    bad = ~np.isfinite(values) & ~(frame[column].isna().to_numpy() & (blank is not None))
    if bad.any():
        row = int(np.flatnonzero(bad)[0])
        raise ValueError(
            f"{path}: {column}: row {row + 2} is not a number: {frame[column].iloc[row]!r}"
        )
    return values


def _classes(path, frame, survey) -> np.ndarray:
    """Ride class per row: the class column mapped by ``class_map`` (rows of unmapped classes
    get ``""`` and are dropped), or the survey's ``ride_class``."""
    if "class" not in frame.columns:
        return np.full(len(frame), survey.ride_class, dtype=object)
    raw = frame["class"].fillna("").astype(str).str.strip()
    if survey.class_map:
        return raw.map(survey.class_map).fillna("").to_numpy(dtype=object)
    unknown = sorted(set(raw) - set(RIDE_CLASSES))
    if unknown:
        raise ValueError(
            f"{path}: class: {unknown[0]!r} is no ride class ({', '.join(RIDE_CLASSES)}); "
            "map the file's classes with class_map"
        )
    return raw.to_numpy(dtype=object)


def _selected_rows(path, frame, survey) -> np.ndarray:
    """The rows of the survey's direction and ``where`` values."""
    wanted = dict(survey.where) | (
        {"direction": survey.direction} if survey.direction is not None else {}
    )
    keep = np.ones(len(frame), dtype=bool)
    for column, value in wanted.items():
        if column not in frame.columns:
            raise ValueError(f"{path}: {column}: no such column (to keep rows of {value!r})")
        keep &= frame[column].astype(str).str.strip().to_numpy() == value
    return keep


def _passing_s(path, frame) -> np.ndarray | None:
    """Passing time [s] of each row from a ``time`` column (seconds, or date-times counted
    from the first), None without one; ValueError naming the first row that is neither."""
    if "time" not in frame.columns:
        return None
    seconds = pd.to_numeric(frame["time"], errors="coerce")
    if seconds.isna().any():
        stamps = pd.to_datetime(frame["time"], errors="coerce", utc=True)
        if stamps.isna().any():
            row = int(np.flatnonzero(stamps.isna().to_numpy())[0])
            raise ValueError(
                f"{path}: time: row {row + 2} is neither seconds nor a date-time: "
                f"{frame['time'].iloc[row]!r}"
            )
        seconds = (stamps - stamps.min()).dt.total_seconds()
    return seconds.to_numpy(dtype=float)


def _headways_s(path, frame, direction, passing_s) -> np.ndarray | None:
    """Headway [s] of each row to the previous vehicle in its direction, from a headway_s
    column (a blank: no vehicle ahead seen, a free-flowing one) or the passing times; None
    when neither is given."""
    if "headway_s" in frame.columns:
        return _numbers(path, frame, "headway_s", blank=np.inf)
    if passing_s is None:
        return None
    times = pd.DataFrame({"t": passing_s, "d": direction})
    gaps = times.sort_values("t", kind="stable").groupby("d", sort=False)["t"].diff()
    return gaps.reindex(times.index).fillna(np.inf).to_numpy()


def _flow_veh_h(passing_s, headways) -> float | None:
    """Vehicles per hour of a per-vehicle file's rows: their count over the time their
    passing times span (a file of several days: give vehicles_per_hour), else from their
    mean headway; None without either."""
    if passing_s is not None and len(passing_s) > 2:
        span = float(np.ptp(passing_s))
        return 3600.0 * (len(passing_s) - 1) / span if span > 0 else None
    if headways is not None:
        finite = headways[np.isfinite(headways)]
        return 3600.0 / float(np.mean(finite)) if len(finite) and np.mean(finite) > 0 else None
    return None


def _per_vehicle(path, frame, survey, filters, base) -> list[SurveyData]:
    speeds = _numbers(path, frame, "speed_kmh")
    if (speeds < 0).any():
        row = int(np.flatnonzero(speeds < 0)[0])
        raise ValueError(f"{path}: speed_kmh: row {row + 2} is negative: {speeds[row]:g}")
    selected = _selected_rows(path, frame, survey)
    counts = {"read": len(frame), "direction": int((~selected).sum())}
    # headways between the vehicles of the selected rows only (one direction, one position)
    frame, speeds = frame[selected].reset_index(drop=True), speeds[selected]
    keep = np.ones(len(frame), dtype=bool)
    direction = frame["direction"].astype(str).to_numpy() if "direction" in frame else 0
    passing_s = _passing_s(path, frame)
    headways = _headways_s(path, frame, direction, passing_s)
    classes = _classes(path, frame, survey)
    flow = survey.vehicles_per_hour
    if flow is None:
        flow = _flow_veh_h(passing_s, headways)
    notes = []
    if headways is None:
        notes.append("no headway_s or time column: no free-flow (headway) filter")
    else:
        platooned = keep & (headways <= filters.min_headway_s)
        counts["headway"] = int(platooned.sum())
        keep &= ~platooned
    slow = keep & (speeds <= filters.min_speed_kmh)
    counts["slow"] = int(slow.sum())
    keep &= ~slow
    unmapped = keep & (classes == "")
    counts["class"] = int(unmapped.sum())
    keep &= ~unmapped
    dropped = ", ".join(
        f"{counts[k]} {what}"
        for k, what in (
            ("direction", "of other directions or rows"),
            ("headway", f"with headways of {filters.min_headway_s:g} s or less"),
            ("slow", f"at {filters.min_speed_kmh:g} km/h or less"),
            ("class", "of unmapped classes"),
        )
        if counts.get(k)
    )
    if not keep.any():
        raise ValueError(
            f"{path}: speed_kmh: no vehicles left after the filters ({counts['read']} read"
            + (f"; dropped {dropped})" if dropped else ")")
        )
    notes.append(
        f"{int(keep.sum())} of {counts['read']} vehicles kept"
        + (f" (dropped {dropped})" if dropped else "")
    )
    resolution = survey.resolution_kmh
    kept = speeds[keep]
    if resolution is None:
        resolution = 1.0 if np.all(np.isclose(kept, np.round(kept))) else 0.1
    out = []
    for ride_class in sorted(set(classes[keep])):
        mine = kept[classes[keep] == ride_class]
        values, count = np.unique(np.round(mine / resolution) * resolution, return_counts=True)
        out.append(
            SurveyData(
                **base,
                min_headway_s=None if headways is None else filters.min_headway_s,
                vehicles_per_hour=flow,
                ride_class=ride_class,
                low_kmh=values - resolution / 2,
                high_kmh=values + resolution / 2,
                count=count,
                truncation_kmh=float(filters.min_speed_kmh),
                speeds_kmh=mine,
                notes=list(notes),
            )
        )
    return out


def _binned(path, frame, survey, filters, base) -> list[SurveyData]:
    low = _numbers(path, frame, "speed_low_kmh")
    high = _numbers(path, frame, "speed_high_kmh")
    count = _numbers(path, frame, "count")
    if (count < 0).any() or not np.allclose(count, np.round(count)):
        row = int(np.flatnonzero((count < 0) | ~np.isclose(count, np.round(count)))[0])
        raise ValueError(
            f"{path}: count: row {row + 2} is not a whole number of vehicles: {count[row]:g}"
        )
    if (high <= low).any() or (low < 0).any():
        row = int(np.flatnonzero((high <= low) | (low < 0))[0])
        raise ValueError(
            f"{path}: speed_high_kmh: row {row + 2}: bin {low[row]:g}-{high[row]:g} km/h is "
            "empty or negative"
        )
    keep = _selected_rows(path, frame, survey)
    classes = _classes(path, frame, survey)
    table = pd.DataFrame({"low": low, "high": high, "count": count, "cls": classes})[keep]
    table = table[table.cls != ""]
    out = []
    for ride_class, group in table.groupby("cls", sort=True):
        # several intervals or days of one bin: summed
        bins = group.groupby(["low", "high"], as_index=False)["count"].sum()
        bins = bins.sort_values(["low", "high"]).reset_index(drop=True)
        overlap = np.flatnonzero(bins.low.to_numpy()[1:] < bins.high.to_numpy()[:-1])
        if len(overlap):
            a, b = bins.iloc[overlap[0]], bins.iloc[overlap[0] + 1]
            raise ValueError(
                f"{path}: speed_low_kmh: bins {a.low:g}-{a.high:g} and {b.low:g}-{b.high:g} "
                "km/h overlap"
            )
        bins = bins[bins.high > filters.min_speed_kmh]
        if bins["count"].sum() <= 0:
            continue
        out.append(
            SurveyData(
                **base,
                min_headway_s=survey.min_headway_s,
                vehicles_per_hour=survey.vehicles_per_hour,
                ride_class=str(ride_class),
                low_kmh=bins.low.to_numpy(dtype=float),
                high_kmh=bins.high.to_numpy(dtype=float),
                count=bins["count"].to_numpy(dtype=int),
                truncation_kmh=float(bins.low.min()),
                notes=[
                    f"{int(bins['count'].sum())} vehicles in {len(bins)} bins above "
                    f"{filters.min_speed_kmh:g} km/h"
                ],
            )
        )
    if not out:
        raise ValueError(
            f"{path}: count: no vehicles left after the filters (bins above "
            f"{filters.min_speed_kmh:g} km/h of the kept directions and classes)"
        )
    return out
