"""What ``humpsim calibrate`` writes: driver.toml, calibration.json, report.md and its plots.

driver.toml is a driver-model file: ``[driver]`` (the model and its fitted parameters, read
by ``[driver] file = "..."`` in scenarios and studies and by ``--driver FILE``), and
``[calibration]`` (each parameter's interval and what it was fitted to, the free speeds per
site, the warnings), which humpsim reads only to show it.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

from .. import __version__
from . import Calibration, predict

SPEED_FACTOR_PARAMETERS = ("speed_factor_mean", "speed_factor_sd")


def _toml_value(value) -> str:
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, (int, float)):
        return repr(round(float(value), 6)) if isinstance(value, float) else str(value)
    if isinstance(value, dict):
        inner = ", ".join(f"{_toml_key(k)} = {_toml_value(v)}" for k, v in value.items())
        return "{ " + inner + " }" if inner else "{}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    return json.dumps(str(value))  # a TOML basic string is a JSON string


def _toml_key(key: str) -> str:
    return key if key.replace("_", "").replace("-", "").isalnum() else json.dumps(key)


def driver_toml(result: Calibration) -> str:
    """The driver-model file of ``result``."""
    lines = [
        f"# Driver model calibrated by humpsim {__version__} from {result.site_file.name}.",
        '# Use it with [driver] file = "driver.toml" in a scenario or study, or with',
        "# --driver driver.toml on humpsim run, study, place and design.",
        "",
        "[driver]",
        f"model = {_toml_value(result.base_model_name)}",
    ]
    factors = {}
    for name, interval in result.response.items():
        if name.startswith("class_tolerance_factors."):
            factors[name.split(".", 1)[1]] = interval.value
        else:
            lines.append(f"{name} = {_toml_value(interval.value)}")
    if factors:
        merged = dict(result.model.to_dict()["class_tolerance_factors"]) | factors
        lines.append(f"class_tolerance_factors = {_toml_value(merged)}")
    lines += [
        "",
        "[calibration]",
        f"site_file = {_toml_value(str(result.site_file))}",
        f"confidence = {_toml_value(result.confidence)}",
        f"bootstrap = {result.bootstrap}",
        f"warnings = {_toml_value(result.warnings)}",
    ]
    for name, interval in result.response.items():
        lines += [
            "",
            f"[calibration.parameters.{_toml_key(name)}]",
            f"value = {_toml_value(interval.value)}",
            f"low = {_toml_value(interval.low)}",
            f"high = {_toml_value(interval.high)}",
            f"fitted_to = {_toml_value(result.fitted_to.get(name, ''))}",
        ]
    lines += ["", "[calibration.fixed]"]
    lines += [f"{k} = {_toml_value(v)}" for k, v in result.fixed.items() if v is not None]
    for site, (mean, sd) in result.speed_factors.items():
        lines += [
            "",
            f"[calibration.free_speed.{_toml_key(site)}]",
            f"fitted = {_toml_value(result.speed_factor_fitted[site])}",
            f"speed_factor_mean = {_toml_value(mean.value)}",
            f"speed_factor_mean_interval = {_toml_value([mean.low, mean.high])}",
            f"speed_factor_sd = {_toml_value(sd.value)}",
            f"speed_factor_sd_interval = {_toml_value([sd.low, sd.high])}",
            f"sumo_speed_factor = {_toml_value(sumo_speed_factor(mean.value, sd.value))}",
        ]
    return "\n".join(lines) + "\n"


def sumo_speed_factor(mean: float, sd: float) -> str:
    """SUMO's vType speedFactor distribution of the fitted free speeds."""
    return f"normc({mean:.3f},{sd:.3f},0.2,2)"


def to_json(result: Calibration) -> dict:
    """The result for machines."""
    return {
        "name": result.name,
        "site_file": str(result.site_file),
        "model": result.base_model_name,
        "confidence": result.confidence,
        "bootstrap": result.bootstrap,
        "parameters": {
            name: {
                "value": i.value,
                "low": i.low,
                "high": i.high,
                "fitted_to": result.fitted_to.get(name, ""),
            }
            for name, i in result.response.items()
        },
        "fixed": result.fixed,
        "free_speed": {
            site: {
                "fitted": result.speed_factor_fitted[site],
                "speed_factor_mean": vars(mean),
                "speed_factor_sd": vars(sd),
                "sumo_speed_factor": sumo_speed_factor(mean.value, sd.value),
            }
            for site, (mean, sd) in result.speed_factors.items()
        },
        "surveys": [
            {
                "site": q.survey.site,
                "survey": q.survey.survey,
                "ride_class": q.survey.ride_class,
                "period": q.survey.period,
                "where": q.description,
                "fitted": q.fitted,
                "n": q.survey.n,
                "required_n": q.required_n,
                "observed": q.observed,
                "predicted": q.predicted,
            }
            for q in result.quality
        ],
        "warnings": result.warnings,
        "notes": result.notes,
    }


def parameter_rows(result: Calibration) -> list[tuple[str, str, str, str]]:
    """(parameter, value, interval, status) rows for people."""
    level = f"{result.confidence:.0%}"
    rows = []
    for name, i in result.response.items():
        rows.append((name, f"{i.value:.4g}", f"{i.low:.4g} - {i.high:.4g} ({level})", "fitted"))
    for site, (mean, sd) in result.speed_factors.items():
        status = "fitted (before survey)" if result.speed_factor_fitted[site] else "assumed"
        for label, i in (("mean", mean), ("sd", sd)):
            rows.append(
                (
                    f"{site}: speed factor {label}",
                    f"{i.value:.4g}",
                    f"{i.low:.4g} - {i.high:.4g} ({level})",
                    status,
                )
            )
    return rows


def survey_rows(result: Calibration) -> list[tuple[str, ...]]:
    """(survey, where, n, observed V50/V85, predicted V50/V85, role) rows."""
    rows: list[tuple[str, ...]] = []
    for q in result.quality:
        role = "fitted" if q.fitted else "held out: predicted"

        def fmt(values, key):
            return f"{values[key]:.1f}" if key in values else "-"

        rows.append(
            (
                q.survey.label,
                q.description,
                str(q.survey.n) + ("" if q.required_n is None else f" (ITE: {q.required_n})"),
                f"{fmt(q.observed, 'median_kmh')} / {fmt(q.observed, 'v85_kmh')}",
                f"{fmt(q.predicted, 'median_kmh')} / {fmt(q.predicted, 'v85_kmh')}",
                role,
            )
        )
    return rows


def _markdown_table(header, rows) -> list[str]:
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(row) + " |" for row in rows]
    return out


def report_markdown(result: Calibration, plots: list[str]) -> str:
    lines = [
        f"# Driver calibration: {result.name}",
        "",
        f"Driver model `{result.base_model_name}` fitted to the surveys of "
        f"`{result.site_file.name}` by maximum likelihood; intervals are "
        f"{result.confidence:.0%} bootstrap percentiles over {result.bootstrap} resamples of "
        "the vehicles. Use the model with `--driver driver.toml`.",
        "",
        "## Parameters",
        "",
        *_markdown_table(("parameter", "value", "interval", "status"), parameter_rows(result)),
        "",
        "Free speeds enter a scenario through its vTypes: for a site's fitted factor, "
        '`[vtypes.car] vClass = "passenger"`, `speedFactor = "normc(mean,sd,0.2,2)"`.',
        "",
        "## Surveys: observed against predicted",
        "",
        "Speeds in km/h, of the vehicles the filters keep; n against the sample the ITE "
        "formula asks for the percentile checked.",
        "",
        *_markdown_table(
            ("survey", "where", "n", "observed V50 / V85", "predicted V50 / V85", "role"),
            survey_rows(result),
        ),
        "",
    ]
    for plot in plots:
        lines += [f"![{plot}]({plot})", ""]
    lines += ["## Warnings", ""]
    lines += [f"- {w}" for w in result.warnings] or ["- none"]
    lines += ["", "## Data", ""]
    lines += [f"- {n}" for n in result.notes] or ["- none"]
    return "\n".join(lines) + "\n"


def plot_fit(result: Calibration, directory: Path) -> list[str]:
    """speeds.png (observed against predicted cumulative distributions, one panel per
    survey) and qq.png (observed against predicted quantiles); the file names written."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    quality = result.quality
    columns = min(3, len(quality))
    rows = math.ceil(len(quality) / columns)
    figure, axes = plt.subplots(
        rows, columns, figsize=(4.2 * columns, 3.3 * rows), squeeze=False, layout="constrained"
    )
    grid = predict.GRID_KMH
    for axis, q in zip(axes.flat, quality):
        s = q.survey
        t = s.truncation_kmh
        base = float(predict.cdf_at(q.cdf, t))
        conditional = np.clip((q.cdf - base) / max(1 - base, 1e-12), 0, 1)
        axis.plot(grid, conditional * 100, color="C0", label="predicted")
        if s.speeds_kmh is not None:
            ordered = np.sort(s.speeds_kmh)
            shares = np.arange(1, len(ordered) + 1) / len(ordered)
            axis.step(ordered, shares * 100, where="post", color="C1", label="observed")
        elif s.has_distribution:
            edges, observed = s.observed_cdf()
            axis.plot(edges, observed * 100, "o-", ms=3, color="C1", label="observed (bins)")
        else:
            for stat, value in s.summaries.items():
                if stat == "mean_kmh":  # no share of its own: a mark on the axis
                    axis.axvline(value, color="C1", ls=":", label="observed mean")
                    continue
                share = {"median_kmh": 50, "v85_kmh": 85, "v15_kmh": 15}[stat]
                axis.plot(value, share, "o", color="C1", label=f"observed {stat[:-4]}")
        low, high = predict.quantile_kmh(q.cdf, [0.002, 0.998], t)
        axis.set_xlim(max(low - 3, 0), high + 3)
        axis.set_ylim(0, 100)
        axis.set_title(f"{s.label}\n{q.description}", fontsize=9)
        axis.set_xlabel("speed (km/h)")
        axis.set_ylabel("vehicles slower (%)")
        axis.grid(alpha=0.3)
    for axis in list(axes.flat)[len(quality) :]:
        axis.set_visible(False)
    for axis in list(axes.flat)[: len(quality)]:
        axis.legend(fontsize=7, loc="lower right")
    figure.savefig(directory / "speeds.png", dpi=110)
    plt.close(figure)

    figure, axis = plt.subplots(figsize=(5, 5), layout="constrained")
    shares = np.linspace(0.05, 0.95, 19)
    top = 0.0
    for k, q in enumerate(quality):
        s = q.survey
        if s.speeds_kmh is not None:
            observed = np.quantile(s.speeds_kmh, shares)
        elif s.has_distribution:
            edges, cumulative = s.observed_cdf()
            observed = np.interp(shares, cumulative, edges)
        else:
            continue
        predicted = predict.quantile_kmh(q.cdf, shares, s.truncation_kmh)
        axis.plot(predicted, observed, "o-", ms=3, color=f"C{k % 10}", label=s.label)
        top = max(top, observed.max(), predicted.max())
    axis.plot([0, top + 5], [0, top + 5], color="grey", lw=0.8)
    axis.set_xlabel("predicted speed quantile (km/h)")
    axis.set_ylabel("observed speed quantile (km/h)")
    axis.set_title("Quantiles 5 % to 95 % (surveys with distributions)", fontsize=10)
    if axis.get_legend_handles_labels()[0]:
        axis.legend(fontsize=7)
    axis.grid(alpha=0.3)
    figure.savefig(directory / "qq.png", dpi=110)
    plt.close(figure)
    return ["speeds.png", "qq.png"]


def write_outputs(result: Calibration, out_dir: str | Path, overwrite: bool = False) -> Path:
    """Write driver.toml, calibration.json, report.md, speeds.png and qq.png into ``out_dir``,
    whole or not at all (:mod:`humpsim.result_dirs`: an existing directory is replaced only
    with ``overwrite``, and only if humpsim wrote it)."""
    from ..result_dirs import check_result_dir, new_result_dir

    out_dir = Path(out_dir)
    check_result_dir(out_dir, overwrite)
    with new_result_dir(out_dir) as work:
        (work / "driver.toml").write_text(driver_toml(result))
        (work / "calibration.json").write_text(json.dumps(to_json(result), indent=2) + "\n")
        plots = plot_fit(result, work)
        (work / "report.md").write_text(report_markdown(result, plots))
    return out_dir
