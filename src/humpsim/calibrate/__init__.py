"""``humpsim calibrate``: a driver model fitted to the user's own spot-speed surveys.

- :mod:`.site`: the site file (streets, humps, surveys) as a declared schema.
- :mod:`.surveys`: per-vehicle records, binned counts and summary statistics as the fit sees
  them, with the filters of practice (free-flowing vehicles, slow vehicles dropped) and the
  ITE sample-size check.
- :mod:`.predict`: the speed distribution a driver model predicts at a survey position.
- :mod:`.fit`: free speeds from the before surveys, the response from the after surveys, by
  maximum likelihood; which parameters the data identify.
- :mod:`.outputs`: driver.toml (read by ``[driver] file`` and ``--driver``), the report, JSON.

Unlike :mod:`humpsim.drivers.calibration` (which fits humpsim's default model to published
observations), this fits one city's drivers to that city's surveys. docs/calibration.md.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..drivers import DriverModel, driver_model
from ..profiles import make_profile
from . import predict
from .fit import (
    DEFAULT_SPEED_FACTOR,
    Fit,
    Problem,
    SiteGeometry,
    fit_in_traffic,
    fit_once,
    identifiable,
    predicted_cdf,
    response_model,
)
from .predict import CommonDraws, Street
from .site import SiteFile, load_site_file
from .surveys import Position, SurveyData, ite_sample_size, read_survey


@dataclass
class Interval:
    """A parameter's estimate and bootstrap interval."""

    value: float
    low: float
    high: float


@dataclass
class SurveyQuality:
    """How well the fitted model reproduces one survey."""

    survey: SurveyData
    description: str
    fitted: bool
    observed: dict[str, float]
    predicted: dict[str, float]
    required_n: int | None
    cdf: np.ndarray = field(repr=False)


@dataclass
class Calibration:
    """What ``humpsim calibrate`` found."""

    name: str
    site_file: Path
    model: DriverModel
    """The calibrated model (the base model with the fitted parameters)."""
    base_model_name: str
    response: dict[str, Interval]
    fixed: dict[str, float]
    speed_factors: dict[str, tuple[Interval, Interval]]
    speed_factor_fitted: dict[str, bool]
    quality: list[SurveyQuality]
    warnings: list[str]
    notes: list[str]
    confidence: float
    bootstrap: int
    fitted_to: dict[str, str]


def calibrate(site_path: str | Path, progress=None) -> Calibration:
    """Fit the driver model to the surveys of the site file at ``site_path``.

    ``progress`` (optional) is called with (done, total) bootstrap resamples. ValueError with
    one line naming file, field and value for bad input."""
    site_path = Path(site_path)
    spec = load_site_file(site_path)
    problem = build_problem(spec, site_path)
    estimate = fit_in_traffic(problem)
    rng = np.random.default_rng([spec.fit.seed, 3])
    samples = []
    for b in range(spec.fit.bootstrap):
        resampled = [s.resampled(rng) for s in problem.surveys]
        samples.append(fit_once(problem, resampled, start=estimate.response or None))
        if progress is not None:
            progress(b + 1, spec.fit.bootstrap)
    return _summarise(spec, site_path, problem, estimate, samples)


def build_problem(spec: SiteFile, site_path: Path) -> Problem:
    """The :class:`~.fit.Problem` of a validated site file: its streets in both directions,
    its surveys read and filtered, the free parameters chosen."""
    model = driver_model(spec.fit.model)
    sites: dict[str, SiteGeometry] = {}
    surveys: list[SurveyData] = []
    for i, site in enumerate(spec.site):
        name = site.name or f"site{i + 1}"
        names = site.hump_names()
        order = np.argsort([h.position_m for h in site.hump], kind="stable")
        profiles = [
            make_profile(h.profile, h.height_m, h.length_m, **h.options()) for h in site.hump
        ]
        forward = Street(
            site.speed_limit_kmh,
            tuple(site.hump[k].position_m for k in order),
            tuple(profiles[k] for k in order),
        )
        backward = Street(
            site.speed_limit_kmh,
            tuple(site.length_m - site.hump[k].position_m for k in order[::-1]),
            tuple(profiles[k] for k in order[::-1]),
        )
        ordered_names = [names[k] for k in order]
        sites[name] = SiteGeometry(name, forward, backward, ordered_names, site.hold_out)
        for j, survey in enumerate(site.survey):
            label = survey.name or f"survey{j + 1}"
            position = _position(survey, site, ordered_names)
            try:
                surveys += read_survey(name, survey, position, spec.filters, label)
            except ValueError as error:
                raise ValueError(f"{site_path}: site[{i}].survey[{j}]: {error}") from None
    free, warnings = identifiable(surveys, sites, spec.fit.free)
    for name in sites:
        before = [s for s in surveys if s.site == name and s.period == "before"]
        if not before:
            warnings.append(
                f"{name}: no before survey: free speeds assumed the limit times SUMO's "
                f"default car speedFactor N({DEFAULT_SPEED_FACTOR[0]:g}, "
                f"{DEFAULT_SPEED_FACTOR[1]:g})"
            )
        elif (
            not any(s.has_distribution for s in before)
            and sum(len(s.summaries) for s in before) < 2
        ):
            warnings.append(
                f"{name}: one before statistic: the speedFactor's sd fixed at "
                f"{DEFAULT_SPEED_FACTOR[1]:g}"
            )
    problem = Problem(
        model=model,
        sites=sites,
        surveys=surveys,
        error_kmh=spec.fit.measurement_error_kmh,
        draws=CommonDraws.make(spec.fit.simulated_drivers, spec.fit.seed),
        free=free,
        warnings=warnings,
    )
    return problem


def _position(survey, site, ordered_names) -> Position:
    """A survey's :class:`Position` in its direction of travel."""
    backward = survey.travel == "backward"
    centre = dict(zip(site.hump_names(), (h.position_m for h in site.hump)))
    if survey.at_hump is not None:
        forward_m = centre[survey.at_hump]
    elif survey.midway is not None:
        forward_m = (centre[survey.midway[0]] + centre[survey.midway[1]]) / 2
    else:
        forward_m = survey.position_m
    distance = float(site.length_m - forward_m if backward else forward_m)
    if survey.period == "before":
        return Position("free", distance_m=distance, backward=backward)
    if survey.at_hump is not None:
        index = ordered_names.index(survey.at_hump)
        if backward:
            index = len(ordered_names) - 1 - index
        return Position("hump", index=index, distance_m=distance, backward=backward)
    return Position("point", distance_m=distance, backward=backward)


def _percentile_interval(values, confidence):
    tail = (1 - confidence) / 2 * 100
    return float(np.percentile(values, tail)), float(np.percentile(values, 100 - tail))


def _summarise(spec, site_path, problem, estimate: Fit, samples: list[Fit]) -> Calibration:
    confidence = spec.fit.confidence
    response = {}
    for name, value in estimate.response.items():
        drawn = [s.response[name] for s in samples] or [value]
        response[name] = Interval(value, *_percentile_interval(drawn, confidence))
    factors, fitted_factor = {}, {}
    for site, (mean, sd) in estimate.speed_factors.items():
        means = [s.speed_factors[site][0] for s in samples] or [mean]
        sds = [s.speed_factors[site][1] for s in samples] or [sd]
        factors[site] = (
            Interval(mean, *_percentile_interval(means, confidence)),
            Interval(sd, *_percentile_interval(sds, confidence)),
        )
        fitted_factor[site] = any(s.site == site and s.period == "before" for s in problem.surveys)
    model = response_model(problem.model, estimate.response)
    fixed = {
        k: v
        for k, v in model.to_dict().items()
        if k not in estimate.response and isinstance(v, (int, float)) and k != "model"
    }
    quality = []
    for survey in problem.surveys:
        cdf = predicted_cdf(problem, model, survey, estimate.speed_factors[survey.site])
        quality.append(_quality(spec, problem, survey, cdf))
    fitted_to = {}
    after = [q.survey for q in quality if q.survey.period == "after" and q.fitted]
    for name in estimate.response:
        fitted_to[name] = "; ".join(f"{s.label} ({s.n} vehicles)" for s in after)
    warnings = list(problem.warnings)
    for q in quality:
        if q.required_n is not None and q.survey.n < q.required_n:
            warnings.append(
                f"{q.survey.label}: {q.survey.n} vehicles, fewer than the {q.required_n} the ITE "
                f"formula asks for V{spec.fit.percentile:g} within "
                f"{spec.fit.permitted_error_kmh:g} km/h"
            )
    return Calibration(
        name=spec.name or site_path.stem,
        site_file=site_path,
        model=model,
        base_model_name=str(model.to_dict()["model"]),
        response=response,
        fixed=fixed,
        speed_factors=factors,
        speed_factor_fitted=fitted_factor,
        quality=quality,
        warnings=warnings,
        notes=[f"{s.label}: {note}" for s in problem.surveys for note in s.notes],
        confidence=confidence,
        bootstrap=spec.fit.bootstrap,
        fitted_to=fitted_to,
    )


def _quality(spec, problem, survey: SurveyData, cdf) -> SurveyQuality:
    """Observed against predicted mean, median, V85 (of speeds above the survey's filter)."""
    t = survey.truncation_kmh
    predicted = {
        "mean_kmh": predict.mean_kmh(cdf, t),
        "median_kmh": float(predict.quantile_kmh(cdf, 0.5, t)),
        "v85_kmh": float(predict.quantile_kmh(cdf, 0.85, t)),
    }
    if survey.speeds_kmh is not None:
        speeds = survey.speeds_kmh
        observed = {
            "mean_kmh": float(np.mean(speeds)),
            "median_kmh": float(np.median(speeds)),
            "v85_kmh": float(np.percentile(speeds, 85)),
            "sd_kmh": float(np.std(speeds, ddof=1)) if len(speeds) > 1 else 0.0,
        }
    elif survey.has_distribution:
        observed = _binned_statistics(survey)
    else:
        observed = dict(survey.summaries)
    sd = observed.get("sd_kmh") or survey.summary_sd_kmh
    required = (
        ite_sample_size(sd, spec.fit.percentile, spec.fit.permitted_error_kmh) if sd else None
    )
    site = problem.sites[survey.site]
    fitted = not site.hold_out or survey.period == "before"
    return SurveyQuality(
        survey,
        f"{survey.period}, {survey.position.describe(site.hump_names)}",
        fitted,
        observed,
        predicted,
        required,
        cdf,
    )


def _binned_statistics(survey: SurveyData) -> dict[str, float]:
    """Mean (bin midpoints), median and V85 (linear within a bin) and sd of binned counts."""
    mid = (survey.low_kmh + survey.high_kmh) / 2
    weights = survey.count / survey.count.sum()
    mean = float(np.sum(mid * weights))
    edges, cumulative = survey.observed_cdf()
    return {
        "mean_kmh": mean,
        "median_kmh": float(np.interp(0.5, cumulative, edges)),
        "v85_kmh": float(np.interp(0.85, cumulative, edges)),
        "sd_kmh": float(np.sqrt(np.sum(weights * (mid - mean) ** 2))),
    }


__all__ = ["Calibration", "Interval", "SurveyQuality", "build_problem", "calibrate"]
