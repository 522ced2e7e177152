"""The comparison report of a study: per configuration (design, placement, demand, mix, driver
variant) across its runs, with confidence intervals; the replications each configuration
took; a ranking of the alternatives (design and placement) under each traffic condition
(demand, mix, driver) from paired comparisons; CSV/Parquet tables and one self-contained HTML
page with embedded plots.

Intervals are over per-run values (one value per seed: the run is the replication unit),
Student t, clipped to the quantity's bounds (:mod:`humpsim.study.statistics`,
:mod:`humpsim.study.measures`); with one run they are NaN.
"""

from __future__ import annotations

import base64
import html
import io
import itertools
import math
import re
from collections.abc import Iterable
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
import pandas as pd

from .. import ride
from ..comfort import BRRC_REFERENCE_HUMP, Threshold
from ..profiles import make_profile
from ..tables import natural_key
from ..traffic.run import threshold_notes
from ..vehicles import get_vehicle
from . import statistics
from .measures import (
    CORRIDOR_METRICS,
    EXCEEDANCE_PREFIX,
    FLEET_METRICS,
    SHARE,
    metric_bounds,
    run_metrics,
)
from .study import DEFAULT_CONFIDENCE, FIXED_SEEDS, STOPPED, read_json, run_error, run_status

FACTORS = ["design", "placement", "demand", "mix", "driver"]
"""Columns that identify a configuration; seeds are its replications."""

ALTERNATIVE = ["design", "placement"]
TRAFFIC = ["demand", "mix", "driver"]
"""A configuration is an alternative (what a user chooses) under a traffic condition (what
the user does not): rankings compare alternatives within one traffic condition."""

RANKING_MEASURE = "v85_midway_speed_kmh"
"""What the ranking orders by (lower is better)."""

INCOMPLETE = "incomplete: rerun the study to continue"


def _spec_paths(out_dir: Path, keys):
    """The spec files of the study's current runs (``study.json``'s keys): runs left over
    from an earlier version of the study file must not be pooled with them."""
    return [
        out_dir / "runs" / key / "spec.json"
        for key in sorted(keys)
        if (out_dir / "runs" / key / "spec.json").is_file()
    ]


def collect(out_dir: Path, ranking: dict, keys: Iterable[str]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(long per-run metrics, runs table with status and errors) of a study directory."""
    long_rows, runs = [], []
    for spec_path in _spec_paths(out_dir, keys):
        run_dir = spec_path.parent
        spec = read_json(spec_path)
        row = {"key": spec["key"], **spec["factors"]}
        row["status"] = run_status(run_dir)
        row["error"] = run_error(run_dir) if row["status"] == "failed" else ""
        if row["status"] == "done":
            metrics = run_metrics(run_dir, ranking)
            for name, value in row.items():
                if name not in ("status", "error"):
                    metrics[name] = value
            long_rows.append(metrics)
        runs.append(row)
    long = (
        pd.concat(long_rows, ignore_index=True)
        if long_rows
        else pd.DataFrame(columns=["key", *FACTORS, "seed", "ride_class", "metric", "value"])
    )
    return long, pd.DataFrame(runs)


def summarise(long: pd.DataFrame, confidence: float = DEFAULT_CONFIDENCE) -> pd.DataFrame:
    """Mean, standard deviation and number of runs (``seeds``) per configuration, ride class
    and metric, and the t interval of the mean over the runs at ``confidence``: its
    half-width ``ci_halfwidth`` and its ends ``ci_low``, ``ci_high``, clipped to the metric's
    bounds (:func:`humpsim.study.measures.metric_bounds`)."""
    rows = []
    for key, values in long.groupby([*FACTORS, "ride_class", "metric"], sort=True).value:
        values = values.dropna()
        interval = statistics.mean_interval(values, confidence, metric_bounds(key[-1]))
        rows.append(
            (
                *key,
                interval.mean,
                interval.std,
                interval.runs,
                interval.half_width,
                interval.low,
                interval.high,
            )
        )
    table = pd.DataFrame(
        rows,
        columns=[
            *FACTORS,
            "ride_class",
            "metric",
            "mean",
            "std",
            "seeds",
            "ci_halfwidth",
            "ci_low",
            "ci_high",
        ],
    )
    table["confidence"] = confidence
    return table


def per_run(long: pd.DataFrame, metric: str) -> pd.DataFrame:
    """One metric over all vehicles: a row per configuration, a column per seed."""
    rows = long[(long.ride_class == "all") & (long.metric == metric)]
    if rows.empty:
        return pd.DataFrame(columns=FACTORS).set_index(FACTORS)
    return rows.pivot_table(index=FACTORS, columns="seed", values="value", aggfunc="first")


def compare_alternatives(values: pd.DataFrame, confidence: float) -> pd.DataFrame:
    """Paired differences a - b of every two alternatives under the same traffic condition
    (``values``: a row per configuration, a column per seed; the seeds both ran: common
    random numbers), with the interval of each at ``confidence``, the paired t test's p, Holm's
    adjustment over the comparisons of that traffic condition and whether the difference is
    significant (adjusted p below 1 - ``confidence``)."""
    rows = []
    for traffic, group in values.groupby(level=TRAFFIC, sort=True):
        found = []
        for (a, va), (b, vb) in itertools.combinations(group.iterrows(), 2):
            both = va.notna() & vb.notna()
            diff = statistics.paired_difference(va[both], vb[both], confidence)
            found.append(
                {
                    **dict(zip(TRAFFIC, traffic)),
                    "a": _alternative(a),
                    "b": _alternative(b),
                    "seeds": diff.seeds,
                    "mean_difference": diff.mean,
                    "ci_low": diff.low,
                    "ci_high": diff.high,
                    "p_value": diff.p_value,
                }
            )
        adjusted = statistics.holm([row["p_value"] for row in found])
        for row, p in zip(found, adjusted):
            row["p_holm"] = p
            row["significant"] = bool(p < 1.0 - confidence)
        rows += found
    return pd.DataFrame(
        rows,
        columns=[
            *TRAFFIC,
            "a",
            "b",
            "seeds",
            "mean_difference",
            "ci_low",
            "ci_high",
            "p_value",
            "p_holm",
            "significant",
        ],
    )


def _alternative(index) -> str:
    """An alternative's label, from a configuration's index (FACTORS order)."""
    factors = dict(zip(FACTORS, index))
    return ", ".join(str(factors[name]) for name in ALTERNATIVE)


def ranking_table(
    long: pd.DataFrame,
    summary: pd.DataFrame,
    designs: pd.DataFrame,
    ranking: dict,
    confidence: float = DEFAULT_CONFIDENCE,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """(ranked configurations, the paired differences between the feasible alternatives)
    by the stated criterion (see :func:`criterion_text`): under each traffic condition, an
    alternative's rank is 1 + the number of alternatives significantly better
    (:func:`compare_alternatives`), so alternatives nothing separates share a rank."""
    wide = summary[summary.ride_class.isin(["all", ranking["ride_class"]])].copy()
    wide["column"] = np.where(
        wide.ride_class == "all", wide.metric, wide.ride_class + ":" + wide.metric
    )
    intervals = wide[wide.column == RANKING_MEASURE].set_index(FACTORS)
    wide = wide.pivot_table(
        index=FACTORS, columns="column", values="mean", dropna=False
    ).reset_index()
    wide.columns.name = None
    for column in (RANKING_MEASURE, "mean_delay_s"):
        if column not in wide:
            wide[column] = np.nan  # e.g. runs too short for a vehicle to drive the corridor
    at_design = f"peak_accel_g_at_{ranking['design_speed_kmh']:g}_kmh"
    limit = ranking_limit_g(ranking)
    comfort = designs.set_index("design")[at_design] if len(designs) else pd.Series(dtype=float)
    wide[at_design] = wide.design.map(comfort)
    wide["feasible"] = wide[at_design] <= limit + 1e-9
    index = pd.MultiIndex.from_frame(wide[FACTORS])
    wide["runs"] = intervals.seeds.reindex(index).to_numpy()
    wide[f"{RANKING_MEASURE}_low"] = intervals.ci_low.reindex(index).to_numpy()
    wide[f"{RANKING_MEASURE}_high"] = intervals.ci_high.reindex(index).to_numpy()

    values = per_run(long, RANKING_MEASURE)
    feasible = pd.MultiIndex.from_frame(wide.loc[wide.feasible, FACTORS])
    differences = compare_alternatives(values[values.index.isin(feasible)], confidence)
    better = set()  # (traffic condition, better alternative, worse alternative)
    for row in differences[differences.significant].itertuples():
        traffic = tuple(getattr(row, name) for name in TRAFFIC)
        winner, loser = (row.a, row.b) if row.mean_difference < 0 else (row.b, row.a)
        better.add((traffic, winner, loser))
    wide["alternative"] = [_alternative(i) for i in index]
    wide["rank"] = np.nan
    for traffic, group in wide[wide.feasible].groupby(TRAFFIC, sort=False):
        wins = {(winner, loser) for t, winner, loser in better if t == traffic}
        ranks = statistics.ranks_from_wins(list(group.alternative), wins)
        wide.loc[group.index, "rank"] = group.alternative.map(ranks)
    shared = wide.groupby([*TRAFFIC, "rank"]).alternative.transform("size")
    wide["shares_rank"] = wide["rank"].notna() & (shared > 1)
    wide = wide.sort_values(
        [*TRAFFIC, "feasible", "rank", RANKING_MEASURE, "mean_delay_s"],
        ascending=[True, True, True, False, True, True, True],
    ).reset_index(drop=True)
    keep = [
        "rank",
        "shares_rank",
        *FACTORS,
        "feasible",
        at_design,
        "runs",
        RANKING_MEASURE,
        f"{RANKING_MEASURE}_low",
        f"{RANKING_MEASURE}_high",
        "mean_midway_speed_kmh",
        "mean_delay_s",
        "emergency_delay_per_hump_s",
        f"{ranking['ride_class']}:v85_crossing_speed_kmh",
        f"{ranking['ride_class']}:exceedance_rate_at_design_speed",
    ]
    return wide[[c for c in keep if c in wide]], differences


def replications_table(runs: pd.DataFrame, long: pd.DataFrame, study: dict) -> pd.DataFrame:
    """Per configuration: the runs it took, the status of the replication rule (converged,
    maximum reached, measure undefined, stopped by a failed run, or incomplete) and the
    measure's mean and half-width, replayed from the per-run values
    (:func:`humpsim.study.statistics.replication_plan`)."""
    if runs.empty:
        return pd.DataFrame(columns=[*FACTORS, "runs", "status"])
    given = study.get("replications")
    rule = None if given is None else statistics.ReplicationRule(**given)
    seeds = study.get("seeds") or sorted(runs.seed.unique())
    values = per_run(long, rule.measure if rule else RANKING_MEASURE)
    rows = []
    for key, group in runs.groupby(FACTORS, sort=True):
        status = dict(zip(group.seed, group.status))
        row = dict(zip(FACTORS, key)) | {"runs": int((group.status == "done").sum())}
        if rule is None:
            state = FIXED_SEEDS if row["runs"] == len(group) else INCOMPLETE
            state = STOPPED if (group.status == "failed").any() else state
            rows.append(row | {"status": state})
            continue
        measured = values.loc[key] if key in values.index else pd.Series(dtype=float)
        plan = statistics.replication_plan(
            [measured.get(s, np.nan) if status.get(s) == "done" else None for s in seeds], rule
        )
        state = plan.status
        if state == statistics.RUNNING:
            failed = any(status.get(s) == "failed" for s in seeds[: plan.runs])
            state = STOPPED if failed else INCOMPLETE
        rows.append(
            row
            | {
                "status": state,
                "measure": rule.measure,
                "mean": plan.mean,
                "half_width": plan.half_width,
                "asked": rule.half_width,
            }
        )
    return pd.DataFrame(rows)


def ranking_limit_g(ranking: dict) -> float:
    """The comfort limit [g] of the ranking: ``limit_g`` if given, else the peak |a| at the
    rated occupants of the ride class on the BRRC reference hump at the design speed (as
    comfortable when obeyed as the reference hump). It is the quantity of the ``brrc_0.5g``
    threshold and of ``humpsim design``, taken from the model on the hump the BRRC measured
    rather than from its printed number: the BRRC's "about 0.5 g" on the driver there (sensor
    and filter not stated) is 0.44 g at a car's driver's seat at 30 km/h in this model."""
    if ranking.get("limit_g") is not None:
        return float(ranking["limit_g"])
    profile = make_profile(**BRRC_REFERENCE_HUMP)
    result = ride.constant_speed(
        profile, get_vehicle(ranking["ride_class"]), ranking["design_speed_kmh"] / 3.6
    )
    return float(result["rated_peak_accel_g"][0])


def criterion_text(ranking: dict, confidence: float = DEFAULT_CONFIDENCE) -> str:
    source = (
        "given"
        if ranking.get("limit_g") is not None
        else "this model's value on the BRRC reference hump, sinusoidal 0.12 x 4.8 m, at "
        "that speed: a design as comfortable when obeyed as that hump, in the model's own "
        "terms; BRRC printed about 0.5 g there on the driver, of unstated sensor and filter, "
        "the brrc_0.5g threshold, and the model gives less on the same hump"
    )
    return (
        f"Under each traffic condition (demand, mix, driver variant), the alternatives "
        f"(design and placement) whose peak acceleration at the rated occupants of the "
        f"{ranking['ride_class']} class at the design speed of "
        f"{ranking['design_speed_kmh']:g} km/h is at most {ranking_limit_g(ranking):.3g} g "
        f"({source}) are ranked by the 85th-percentile speed midway between humps, lower "
        f"better: a hump must be comfortable when obeyed and slow traffic between humps. "
        f"An alternative's rank is 1 + the number of alternatives with a significantly lower "
        f"value: paired per-seed differences (the same seeds: the same demand and drivers), "
        f"paired t test, Holm-adjusted over the comparisons of that traffic condition, "
        f"significant below {1 - confidence:.2g}. Alternatives that share a rank are not "
        f"told apart by the runs; choose among them on the other columns (e.g. delay)."
    )


def design_curves(out_dir: Path, ranking: dict, keys: Iterable[str]) -> pd.DataFrame:
    """Peak acceleration at the rated occupants at the design speed and +10/+20 km/h of each
    generated design, for the ranking's ride class (what drivers obeying the design speed feel)."""
    rows, seen = [], set()
    for spec_path in _spec_paths(out_dir, keys):
        spec = read_json(spec_path)
        humps = spec["config"]["humps"]
        name = spec["factors"]["design"]
        if "generate" not in humps or name in seen:
            continue
        seen.add(name)
        d = humps["generate"]["design"]
        profile = make_profile(d["profile"], d["height_m"], d["length_m"], **d["options"])
        speeds = ranking["design_speed_kmh"] + np.array([0.0, 10.0, 20.0])
        result = ride.constant_speed(profile, get_vehicle(ranking["ride_class"]), speeds / 3.6)
        rows.append(
            {
                "design": name,
                "profile": profile.describe(),
                **{
                    f"peak_accel_g_at_{v:g}_kmh": a
                    for v, a in zip(speeds, result["rated_peak_accel_g"])
                },
            }
        )
    return pd.DataFrame(rows)


# --- plots --------------------------------------------------------------------------------
# Each figure is a function (summary, ranking) -> matplotlib figure, or None when the study
# has nothing to show in it; FIGURES lists them in the order of the page.


def _figure_png(fig, dpi: int = 100) -> str:
    import matplotlib.pyplot as plt

    buffer = io.BytesIO()
    # cropped to what the figure draws: no label or legend cut off at its edge
    fig.savefig(buffer, format="png", dpi=dpi, bbox_inches="tight", pad_inches=0.1)
    plt.close(fig)
    return base64.b64encode(buffer.getvalue()).decode()


def error_bars(rows: pd.DataFrame) -> np.ndarray:
    """(2, n) distances from each mean down to ``ci_low`` and up to ``ci_high``, for
    matplotlib's ``yerr``: the clipped interval, so no bar passes the quantity's bounds."""
    return np.vstack([rows["mean"] - rows.ci_low, rows.ci_high - rows["mean"]])


def speed_versus_spacing(summary, ranking):
    """V85 midway between humps and at the humps against spacing, one line per design and
    traffic condition, with the interval of each point."""
    import matplotlib.pyplot as plt

    fleet = summary[(summary.ride_class == "all") & summary.placement.str.startswith("spacing ")]
    if fleet.empty:
        return None
    fleet = fleet.assign(
        spacing_m=fleet.placement.str.extract(r"spacing ([\d.]+)", expand=False).astype(float)
    )
    varied = [name for name in TRAFFIC if fleet[name].nunique() > 1]
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    for ax, metric, title in (
        (axes[0], "v85_midway_speed_kmh", "midway between humps"),
        (axes[1], "v85_crossing_speed_kmh", "at the humps"),
    ):
        rows = fleet[fleet.metric == metric]
        for label, line in rows.groupby(["design", *varied]):
            line = line.sort_values("spacing_m")
            ax.errorbar(
                line.spacing_m,
                line["mean"],
                yerr=error_bars(line),
                marker="o",
                capsize=3,
                label=", ".join(str(part) for part in label),
            )
        ax.set_title(f"V85 {title}")
        ax.set_xlabel("hump spacing [m]")
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
    confidence = summary.confidence.iloc[0]
    axes[0].set_ylabel("speed [km/h]")
    fig.suptitle(f"bars: {confidence:.0%} confidence interval of the mean over runs", fontsize=9)
    axes[1].legend(fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    return fig


def exceedance_by_class(summary, ranking):
    """Exceedance rate of the ranking's threshold per design and ride class."""
    import matplotlib.pyplot as plt

    metric = f"exceedance_rate_{ranking['threshold']}"
    rates = summary[(summary.metric == metric) & (summary.ride_class != "all")]
    if rates.empty:
        return None
    table = rates.groupby(["design", "ride_class"])["mean"].mean().unstack()
    fig, ax = plt.subplots(figsize=(9, 4))
    (100 * table).plot.bar(ax=ax, rot=0 if len(table) <= 4 else 30)
    ax.legend(title="ride class", fontsize=8, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.set_xlabel("design")
    ax.set_ylabel(f"crossings exceeding {ranking['threshold']} [%]")
    ax.set_title("Exceedance rate per design and ride class (all placements and traffic)")
    ax.grid(alpha=0.3, axis="y")
    return fig


def reduction_versus_comfort(summary, ranking):
    """Speed reduction at the humps against the exceedance rate, one point per design."""
    import matplotlib.pyplot as plt

    metric = f"exceedance_rate_{ranking['threshold']}"
    fleet = summary[summary.ride_class == "all"]
    pivot = fleet[fleet.metric.isin(["mean_speed_reduction_kmh", metric])].pivot_table(
        index="design", columns="metric", values="mean"
    )
    if not {"mean_speed_reduction_kmh", metric} <= set(pivot.columns):
        return None
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    ax.scatter(100 * pivot[metric], pivot.mean_speed_reduction_kmh)
    for design, row in pivot.iterrows():
        ax.annotate(
            design,
            (100 * row[metric], row.mean_speed_reduction_kmh),
            textcoords="offset points",
            xytext=(4, 4),
            fontsize=8,
        )
    ax.set_xlabel(f"crossings exceeding {ranking['threshold']} [%]")
    ax.set_ylabel("mean speed reduction at the humps [km/h]")
    ax.set_title("Speed reduction versus comfort, one point per design")
    ax.grid(alpha=0.3)
    return fig


FIGURES = {
    "Speed versus spacing": speed_versus_spacing,
    "Exceedance per design and class": exceedance_by_class,
    "Speed reduction versus comfort": reduction_versus_comfort,
}
"""The report's figures, by title."""


def _plots(summary, ranking) -> dict[str, str]:
    import matplotlib

    matplotlib.use("Agg")
    pngs = {}
    for title, figure in FIGURES.items():
        fig = figure(summary, ranking) if len(summary) else None
        if fig is not None:
            fig.tight_layout()
            pngs[title] = _figure_png(fig)
    return pngs


# --- the report ---------------------------------------------------------------------------


def _network_maps(out_dir, runs) -> dict[str, str]:
    """The change in vehicles per edge of the first complete run of each design and placement
    (humpsim.traffic.maps), in the natural order of their names (spacing 80 m before 120 m);
    at 120 dpi, so that the hump labels read at the page's width."""
    from ..traffic.maps import result_map_figure

    done = runs[runs.status == "done"] if len(runs) else runs
    groups = dict(list(done.groupby(["design", "placement"]))) if len(done) else {}
    pngs = {}
    for design, placement in sorted(groups, key=lambda k: tuple(natural_key(str(p)) for p in k)):
        result = out_dir / "runs" / groups[design, placement].key.iloc[0] / "result"
        if not (result / "network_edges.csv").is_file():
            continue  # run by a humpsim without network outputs
        title = f"Change in vehicles per edge: {design}, {placement}"
        pngs[title] = _figure_png(result_map_figure(result, "change_vehicles", title), dpi=120)
    return pngs


def _with_ci(summary, metrics, index=FACTORS, ride_class="all"):
    """Wide table of (mean, low, high) cells per configuration (:func:`_cell` writes them)."""
    rows = summary[summary.metric.isin(metrics)]
    rows = rows[rows.ride_class == ride_class] if ride_class else rows[rows.ride_class != "all"]
    rows = rows.assign(interval=list(zip(rows["mean"], rows.ci_low, rows.ci_high)))
    wide = rows.pivot_table(index=index, columns="metric", values="interval", aggfunc="first")
    wide = wide[[m for m in metrics if m in wide]].reset_index()
    wide.columns.name = None
    return wide


def write_report(out_dir: str | Path) -> Path:
    """Write ``report/`` (CSV, Parquet, HTML) of the study in ``out_dir``; returns the HTML."""
    out_dir = Path(out_dir)
    study = read_json(out_dir / "study.json")
    ranking = study["ranking"]
    confidence = float(study.get("confidence", DEFAULT_CONFIDENCE))
    long, runs = collect(out_dir, ranking, study["runs"])
    summary = summarise(long, confidence)
    curves = design_curves(out_dir, ranking, study["runs"])
    ranked, differences = ranking_table(long, summary, curves, ranking, confidence)
    replications = replications_table(runs, long, study)
    report_dir = out_dir / "report"
    report_dir.mkdir(exist_ok=True)
    tables = {
        "run_metrics": long,
        "summary": summary,
        "ranking": ranked,
        "differences": differences,
        "replications": replications,
        "runs": runs,
        "designs": curves,
    }
    for name, table in tables.items():
        table.to_csv(report_dir / f"{name}.csv", index=False, float_format="%.6g")
        table.to_parquet(report_dir / f"{name}.parquet", index=False)
    pngs = _plots(summary, ranking) | _network_maps(out_dir, runs)
    page = _html(study, tables, pngs, ranking, confidence)
    path = report_dir / "report.html"
    tmp = path.with_name(".report.html.tmp")
    tmp.write_text(page)
    tmp.replace(path)
    return path


# --- the page: what people read ------------------------------------------------------
# The CSV and Parquet tables keep their machine names and shares in [0, 1]; the page names
# every column in words with its unit, gives shares in percent (as the plots do), and writes
# numbers to the precision their unit needs, never in scientific notation.

COLUMN_LABELS = {
    "rank": "rank",
    "design": "design",
    "placement": "placement",
    "demand": "demand",
    "mix": "vehicle mix",
    "driver": "driver variant",
    "ride_class": "ride class",
    "runs": "runs",
    "seeds": "seeds (runs both made)",
    "seed": "seed",
    "status": "replications",
    "measure": "measure",
    "a": "alternative a",
    "b": "alternative b",
    "p_value": "p (paired t test)",
    "p_holm": "p, Holm-adjusted",
    "significant": "significant",
    "profile": "profile",
    "key": "run",
    "error": "error",
}
"""Page headers of the report's columns that are not metrics."""

DECIMALS = {"km/h": 1, "s": 1, "g": 3, "%": 1, "m": 0, "veh": 0}
"""Decimals a number of each unit is written with on the page."""

COUNTS = {"crossings", "runs", "seeds", "seed"}
"""Columns that count things: whole numbers (means over runs rounded), with thousands
separated."""


def column_label(name: str, ranking: dict | None = None) -> str:
    """A column's header as people read it, its unit in brackets: the metric's description
    (:mod:`humpsim.study.measures`) with shares in [%], ``<ride class>:<metric>`` as
    "<ride class>: ...", ``peak_accel_g_at_<v>_kmh`` as the peak acceleration at that
    speed; given the study's ``ranking``, the exceedance rate at the design speed with that
    speed and threshold."""
    if name in COLUMN_LABELS:
        return COLUMN_LABELS[name]
    ride_class, _, metric = name.rpartition(":")
    if ride_class:
        return f"{ride_class}: {column_label(metric, ranking)}"
    if name == "exceedance_rate_at_design_speed" and ranking:
        return (
            f"crossings at or below {ranking['design_speed_kmh']:g} km/h exceeding "
            f"{ranking['threshold']} [%]"
        )
    known = FLEET_METRICS | CORRIDOR_METRICS
    if name in known:
        text, bounds = known[name]
        return f"{text} [%]" if bounds == SHARE else text
    if name.startswith(EXCEEDANCE_PREFIX):
        return f"crossings exceeding {name.removeprefix(EXCEEDANCE_PREFIX)} [%]"
    speed = re.fullmatch(r"peak_accel_g_at_([\d.]+)_kmh", name)
    if speed:
        return f"peak acceleration at {speed.group(1)} km/h [g]"
    return name.replace("_", " ")


def _unit(label: str) -> str | None:
    found = re.search(r"\[([^\]]+)\]$", label)
    return found.group(1) if found else None


def _number(value, unit: str | None, count: bool = False) -> str:
    """``value`` for the page: shares (unit %) times 100, the decimals of :data:`DECIMALS`,
    counts whole with thousands separated, else 3 significant digits; never 1e+04."""
    if value is None or (isinstance(value, float) and math.isnan(value)):
        return "&ndash;"
    value = float(value) * (100.0 if unit == "%" else 1.0)
    if count:
        decimals = 0
    elif unit in DECIMALS:
        decimals = DECIMALS[unit]
    else:
        decimals = 0 if value == 0 else max(0, min(6, 2 - math.floor(math.log10(abs(value)))))
    return f"{value:,.{decimals}f}".replace("-", "&minus;")


def _cell(name: str, value, unit: str | None) -> str:
    """One table cell's HTML: an interval (mean, low, high) as the mean over its bracket,
    p-values to 3 decimals (below 0.001 as such), yes/no, numbers by :func:`_number`, text
    escaped (metric names in words)."""
    count = name in COUNTS
    if isinstance(value, tuple):
        mean, low, high = value
        text = _number(mean, unit, count)
        if not math.isnan(low):
            text += (
                f'<br><span class="ci">[{_number(low, unit, count)}, '
                f"{_number(high, unit, count)}]</span>"
            )
        return text
    if isinstance(value, bool | np.bool_):
        return "yes" if value else "no"
    if name in ("p_value", "p_holm") and isinstance(value, float | np.floating):
        return "&ndash;" if np.isnan(value) else "&lt; 0.001" if value < 0.001 else f"{value:.3f}"
    if isinstance(value, int | float | np.integer | np.floating):
        return _number(value, unit, count)
    if name == "measure":
        return html.escape(column_label(str(value)))
    return html.escape(str(value))


def html_table(
    frame: pd.DataFrame, labels: dict[str, str] | None = None, ranking: dict | None = None
) -> str:
    """``frame`` as an HTML table in a box that scrolls sideways if the page is narrower:
    headers :func:`column_label` (or ``labels``), cells :func:`_cell`; text columns left
    (long text wraps), numbers right."""
    labels = {
        name: (labels or {}).get(name) or column_label(name, ranking) for name in frame.columns
    }

    def kind(name):
        if frame.empty or name == "rank" or not frame[name].map(lambda v: isinstance(v, str)).all():
            return ""
        return ' class="long"' if frame[name].str.len().max() > 40 else ' class="text"'

    kinds = {name: kind(name) for name in frame.columns}
    head = "".join(f"<th{kinds[name]}>{html.escape(labels[name])}</th>" for name in frame.columns)
    rows = []
    for record in frame.itertuples(index=False):
        cells = [
            f"<td{kinds[name]}>{_cell(name, value, _unit(labels[name]))}</td>"
            for name, value in zip(frame.columns, record)
        ]
        rows.append("<tr>" + "".join(cells) + "</tr>")
    return (
        f'<div class="wide"><table class="t"><thead><tr>{head}</tr></thead><tbody>'
        + "\n".join(rows)
        + "</tbody></table></div>"
    )


def _ranking_view(ranked: pd.DataFrame, ranking: dict) -> tuple[pd.DataFrame, dict]:
    """The ranking as people read it: "1 (shared)" for a shared rank, the interval of the
    ranking measure in its cell, the comfort column named after the design speed."""
    view = ranked.copy()
    view["rank"] = [
        "not ranked" if np.isnan(r) else f"{r:.0f}" + (" (shared)" if shared else "")
        for r, shared in zip(view["rank"], view.shares_rank)
    ]
    view[RANKING_MEASURE] = list(
        zip(
            view[RANKING_MEASURE],
            view.pop(f"{RANKING_MEASURE}_low"),
            view.pop(f"{RANKING_MEASURE}_high"),
        )
    )
    view = view.drop(columns="shares_rank")
    speed = ranking["design_speed_kmh"]
    labels = {
        f"peak_accel_g_at_{speed:g}_kmh": f"{ranking['ride_class']}: peak acceleration at the "
        f"rated occupants at {speed:g} km/h [g]",
        "feasible": f"comfortable enough to rank (at most {ranking_limit_g(ranking):.3f} g)",
    }
    return view, labels


def _differences_view(differences: pd.DataFrame) -> tuple[pd.DataFrame, dict]:
    view = differences.copy()
    view["mean_difference"] = list(
        zip(view.mean_difference, view.pop("ci_low"), view.pop("ci_high"))
    )
    return view, {"mean_difference": f"a minus b: {column_label(RANKING_MEASURE)}"}


def _replications_view(replications: pd.DataFrame, rule: dict | None) -> tuple[pd.DataFrame, dict]:
    if not rule or "mean" not in replications:
        return replications, {}
    unit = _unit(column_label(rule["measure"]))
    units = f" [{unit}]" if unit else ""
    return replications, {
        "mean": f"mean of the measure{units}",
        "half_width": f"half-width of its interval{units}",
        "asked": f"half-width asked{units}",
    }


def _html(study, tables, pngs, ranking, confidence) -> str:
    runs, summary, curves = tables["runs"], tables["summary"], tables["designs"]
    replications, differences = tables["replications"], tables["differences"]
    done = int((runs.status == "done").sum()) if len(runs) else 0
    failed = runs[runs.status == "failed"] if len(runs) else runs
    # Traffic conditions every run shares are said once, not repeated in every row.
    same = {f: runs[f].iloc[0] for f in TRAFFIC if len(runs) and runs[f].nunique() == 1}

    def table(frame, labels=None, ordered=True):
        """The page's table of ``frame``: without the columns every run shares, its rows in
        the natural order of their labels (spacing 80 m before 120 m) unless ``ordered``
        is False (the ranking keeps its order)."""
        frame = frame.drop(columns=[c for c in same if c in frame])
        keys = [c for c in [*FACTORS, "ride_class", "a", "b"] if c in frame]
        if ordered and keys and len(frame):
            frame = frame.sort_values(keys, key=lambda labels: labels.astype(str).map(natural_key))
        return html_table(frame, labels, ranking)

    fleet_metrics = [
        "crossings",
        "mean_crossing_speed_kmh",
        "v85_crossing_speed_kmh",
        "mean_speed_reduction_kmh",
        f"exceedance_rate_{ranking['threshold']}",
        *CORRIDOR_METRICS,
    ]
    by_class = _with_ci(
        summary,
        sorted(m for m in summary.metric.unique() if m.startswith("exceedance_rate_")),
        [*FACTORS, "ride_class"],
        ride_class=None,
    )
    rule = study.get("replications")
    measure = html.escape(column_label(RANKING_MEASURE))
    if rule:
        open_ = replications[replications.status != statistics.CONVERGED]
        unit = _unit(column_label(rule["measure"])) or ""
        replication_text = (
            f"Each configuration ran {rule['min_runs']} seeds, then more until the "
            f"{confidence:.0%} interval of the measure, "
            f"{html.escape(column_label(rule['measure']))}, was within &plusmn; "
            f"{rule['half_width']:g} {html.escape(unit)} (at most {rule['max_runs']} runs; "
            f"FHWA Traffic Analysis Toolbox vol. III, appendix B). "
            f"{len(replications) - len(open_)} of {len(replications)} configurations reached "
            "that precision"
            + (f"; not: {len(open_)} (listed with their status)." if len(open_) else ".")
        )
    else:
        replication_text = (
            "Every configuration ran the seeds given (no [replications] rule in the study)."
        )
    traffic_text = (
        "Every run has the same "
        + ", ".join(f"{COLUMN_LABELS[f]} ({html.escape(str(v))})" for f, v in same.items())
        + "; the tables leave those columns out. "
        if same
        else ""
    )
    significant = int(differences.significant.sum()) if len(differences) else 0
    ranked, ranked_labels = _ranking_view(tables["ranking"], ranking)
    notes = threshold_notes(
        [Threshold.from_record(r) for r in study.get("thresholds", {}).values()],
        set(summary.ride_class) - {"all"} if len(summary) else (),
    )
    sections = [
        f"<h1>Study {html.escape(study['name'])}</h1>",
        f"<p>{done} of {len(runs)} runs complete, {len(failed)} failed. Written "
        f"{datetime.now(UTC):%Y-%m-%d %H:%M} UTC. {traffic_text}Values are means over runs "
        f"(one value per run and seed) with their {confidence:.0%} confidence intervals in "
        "brackets below them: Student t over the per-run values, clipped to what the "
        "quantity can take (speeds and counts from 0, shares from 0 to 100 %). Shares are "
        "in percent, as in the plots; the CSV and Parquet tables beside this page keep the "
        "column names of the program and shares from 0 to 1.</p>",
        "<h2>Replications</h2>",
        f"<p>{replication_text}</p>",
        table(*_replications_view(replications, rule)),
        "<h2>Ranking</h2>",
        f"<p>{html.escape(criterion_text(ranking, confidence))}</p>",
        table(ranked, ranked_labels, ordered=False),
        "<h2>Differences between alternatives</h2>",
        f"<p>{significant} of {len(differences)} differences significant. Each row: the "
        f"{measure} of a minus that of b, mean over the seeds both ran, its {confidence:.0%} "
        "interval (each difference on its own) and the paired t test's p, Holm-adjusted for "
        "the comparisons under the same traffic condition.</p>",
        table(*_differences_view(differences)),
        "<h2>Per configuration (all vehicles, corridor)</h2>",
        table(_with_ci(summary, fleet_metrics)),
        "<h2>Exceedance rates per ride class</h2>",
        "<ul>" + "".join(f"<li>{html.escape(note)}</li>" for note in notes) + "</ul>",
        table(by_class),
        "<h2>Designs at and above the design speed (rated occupants, constant speed)</h2>",
        table(curves, {"design": "design"}),
    ]
    for title, png in pngs.items():
        sections += [
            f"<h2>{html.escape(title)}</h2>",
            f'<img alt="{html.escape(title)}" src="data:image/png;base64,{png}">',
        ]
    if len(failed):
        sections += ["<h2>Failed runs</h2>", table(failed[["key", *FACTORS, "seed", "error"]])]
    style = (
        "body{font-family:sans-serif;margin:2em auto;max-width:80em;padding:0 1.5em;"
        "line-height:1.4}"
        "p{max-width:60em}"
        ".wide{max-width:100%;overflow-x:auto;margin-bottom:1.2em}"
        "table.t{border-collapse:collapse;font-size:0.85em}"
        "table.t td,table.t th{border-bottom:1px solid #ccc;padding:3px 8px;"
        "text-align:right;vertical-align:top}"
        "table.t th{vertical-align:bottom;max-width:10em;font-weight:600}"
        "table.t td{white-space:nowrap}"
        "table.t .text,table.t .long{text-align:left}"
        "table.t td.long{white-space:normal;min-width:20em}"
        ".ci{color:#555;font-size:0.9em}"
        "img{max-width:100%;height:auto}"
        # on paper a wide table cannot scroll: smaller type instead, figures kept whole
        "@media print{body{margin:0;padding:0;max-width:none}.wide{overflow:visible}"
        "table.t{font-size:0.6em}table.t td,table.t th{padding:2px 4px}"
        "h2{break-after:avoid}img,tr{break-inside:avoid}}"
    )
    return (
        '<!DOCTYPE html><html lang="en"><head><meta charset="utf-8">'
        f"<title>humpsim study {html.escape(study['name'])}</title><style>{style}</style>"
        "</head><body>" + "\n".join(sections) + "</body></html>\n"
    )
