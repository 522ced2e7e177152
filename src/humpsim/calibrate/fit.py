"""The fit: free speeds from the before surveys, the drivers' response from the after surveys.

1. Free speeds, per site: SUMO's speedFactor (mean, sd) of the desired speeds, by maximum
   likelihood over the site's before surveys; with none, SUMO's default car factor N(1, 0.1)
   (a warning says so).
2. The response, shared by the fitted sites: the driver model's free parameters by maximum
   likelihood over every after survey, each survey's speeds predicted at its position
   (:mod:`.predict`) with its site's free speeds.

The likelihood of counts in intervals (per-vehicle records at their resolution, or bins) is
conditional on speeds above the survey's filter; a summary statistic contributes a normal term
with the ITE standard error (:func:`.surveys.summary_standard_error_kmh`). Intervals are
bootstrap percentiles: vehicles resampled with replacement within each survey (summaries
drawn about their values), both stages refitted.

Which parameters the data identify (the defaults of ``[fit] free``):

- ``tolerance_median_g``: any after survey;
- ``tolerance_sigma``: an after survey with a distribution (records or bins), or two summary
  statistics;
- ``accel_median_ms2``: after surveys both on a hump and between humps (a survey between
  humps alone cannot separate the tolerance from the re-acceleration; ``decel_median_ms2``
  is then fixed: one speed profile fixes a combination of the two rates);
- ``length_exponent``: after surveys at humps of at least two lengths;
- ``class_tolerance_factors.CLASS``: after surveys of that class beside passenger cars'.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
import scipy.optimize

from ..drivers import DriverModel
from . import predict
from .predict import CommonDraws, Street
from .surveys import SUMMARY_STATISTICS, SurveyData, summary_standard_error_kmh

DEFAULT_SPEED_FACTOR = (1.0, 0.1)
"""SUMO's default car speedFactor normc(1, 0.1, 0.2, 2): the free speeds of a site with no
before survey."""

RESPONSE_PARAMETERS = (
    "tolerance_median_g",
    "tolerance_sigma",
    "non_compliant_factor",
    "length_exponent",
    "decel_median_ms2",
    "accel_median_ms2",
)
"""Driver-model parameters ``[fit] free`` may name (and ``class_tolerance_factors.CLASS``)."""

_BOUNDS = {
    "tolerance_median_g": (1e-3, 10.0),
    "tolerance_sigma": (0.01, 2.0),
    "non_compliant_factor": (1.0, 20.0),
    "length_exponent": (-2.0, 2.0),
    "decel_median_ms2": (0.05, 8.0),
    "accel_median_ms2": (0.05, 8.0),
    "class_tolerance_factors": (0.05, 20.0),
    "speed_factor_mean": (0.3, 1.9),
    "speed_factor_sd": (0.005, 0.6),
}
"""Search ranges of the parameters (the model's own checks are wider)."""


@dataclass
class SiteGeometry:
    """A site's streets in both directions of travel."""

    name: str
    forward: Street
    backward: Street
    hump_names: list[str]
    hold_out: bool

    def street_of(self, survey: SurveyData) -> Street:
        """The street as ``survey``'s vehicles drive it: in its direction, and without humps
        for a survey before they were built."""
        street = self.backward if survey.position.backward else self.forward
        if survey.position.kind == "free":
            return Street(street.speed_limit_kmh, (), ())
        return street


@dataclass
class Problem:
    """Everything a fit needs: the base model, the sites, the surveys, the settings."""

    model: DriverModel
    sites: dict[str, SiteGeometry]
    surveys: list[SurveyData]
    error_kmh: float
    draws: CommonDraws
    free: list[str]
    warnings: list[str] = field(default_factory=list)
    corrections: dict[str, tuple[np.ndarray, np.ndarray]] = field(default_factory=dict)
    """Per survey label: the traffic correction (:func:`update_traffic_corrections`)."""

    def street(self, survey: SurveyData) -> Street:
        """:meth:`SiteGeometry.street_of` the survey's site."""
        return self.sites[survey.site].street_of(survey)


@dataclass
class Fit:
    """Point estimates of one fit."""

    response: dict[str, float]
    speed_factors: dict[str, tuple[float, float]]
    log_likelihood: float


# --- the likelihood ----------------------------------------------------------------------------


def predicted_cdf(
    problem: Problem, model: DriverModel, survey: SurveyData, factor, memo: dict | None = None
) -> np.ndarray:
    """The distribution of speeds [cumulative, on :mod:`.predict`'s grid] ``model`` predicts
    for ``survey`` with its site's speedFactor ``factor`` (mean, sd): each simulated driver's
    speed there on its own (:func:`.predict.simulated_speeds_kmh`), times its traffic
    correction (:func:`update_traffic_corrections`), of the drivers the survey's headway
    filter keeps."""
    speeds = predict.simulated_speeds_kmh(
        model,
        problem.street(survey),
        survey.position,
        survey.ride_class,
        factor,
        problem.draws,
        memo,
    )
    correction = problem.corrections.get(survey.label)
    if correction is not None:
        ratio, kept = correction
        speeds = (speeds * ratio)[kept]
    return predict.smoothed_cdf(speeds, problem.error_kmh)


def update_traffic_corrections(problem: Problem, estimate: Fit) -> None:
    """Each survey's traffic correction at ``estimate``: per simulated driver, the ratio of
    its speed in the stream of drivers (:func:`.predict.simulated_stream`: leaders slow it,
    at the survey's flow) to its speed on its own, and whether the survey's headway filter
    keeps it. Simulating the stream at every step of the fit would cost seconds per
    evaluation; the correction varies slowly with the parameters, so it is computed at the
    estimate and the fit repeated (:func:`fit_in_traffic`)."""
    model = response_model(problem.model, estimate.response)
    for survey in problem.surveys:
        if survey.vehicles_per_hour is None:
            continue  # drivers meet no one: no correction
        street = problem.street(survey)
        factor = estimate.speed_factors[survey.site]
        memo: dict = {}
        alone = predict.simulated_speeds_kmh(
            model, street, survey.position, survey.ride_class, factor, problem.draws, memo
        )
        in_traffic, headways = predict.simulated_stream(
            model,
            street,
            np.array([survey.position.distance_m]),
            survey.ride_class,
            factor,
            problem.draws,
            survey.vehicles_per_hour,
            memo,
        )
        ratio = np.where(alone > 0, in_traffic[:, 0] / np.maximum(alone, 1e-9), 1.0)
        kept = np.ones(len(ratio), dtype=bool)
        if survey.min_headway_s is not None:
            kept = headways[:, 0] > survey.min_headway_s
            if kept.sum() < 100:  # too few drivers left to describe: the filter is not copied
                kept[:] = True
        problem.corrections[survey.label] = (ratio, kept)


def survey_log_likelihood(survey: SurveyData, cdf: np.ndarray) -> float:
    """Log-likelihood of one survey's data under a predicted distribution."""
    if survey.has_distribution:
        above = 1.0 - float(predict.cdf_at(cdf, survey.truncation_kmh))
        p = predict.cdf_at(cdf, survey.high_kmh) - predict.cdf_at(cdf, survey.low_kmh)
        p = np.maximum(p / max(above, 1e-300), 1e-12)
        return float(np.sum(survey.count * np.log(p)))
    total = 0.0
    sd = survey.summary_sd_kmh or predict.sd_kmh(cdf)
    for stat, value in survey.summaries.items():
        percentile = SUMMARY_STATISTICS[stat]
        pred = predict.statistic_kmh(cdf, percentile)
        se = max(summary_standard_error_kmh(sd, survey.summary_n, percentile), 0.05)
        total += -0.5 * ((value - pred) / se) ** 2 - math.log(se)
    return total


def response_model(base: DriverModel, response: dict[str, float]) -> DriverModel:
    """``base`` with the response parameters replaced (``class_tolerance_factors.X`` keys
    update that class's factor)."""
    changes: dict = {}
    factors = dict(base.to_dict().get("class_tolerance_factors", {}))
    for name, value in response.items():
        if name.startswith("class_tolerance_factors."):
            factors[name.split(".", 1)[1]] = value
        else:
            changes[name] = value
    if factors != base.to_dict().get("class_tolerance_factors", {}):
        changes["class_tolerance_factors"] = factors
    return base.replace(**changes) if changes else base  # type: ignore[attr-defined]


def _bounds(name):
    return _BOUNDS[name.split(".")[0]]


def _to_free(name, value):
    low, high = _bounds(name)
    value = min(max(value, low * 1.0001), high / 1.0001) if low > 0 else value
    return math.log(value) if low > 0 else value


def _from_free(name, x):
    low, high = _bounds(name)
    value = math.exp(x) if low > 0 else x
    return value if low <= value <= high else None


def _minimise(objective, names, start):
    """Minimum of ``objective(dict)`` over ``names`` from ``start`` (log space for positive
    parameters), by Nelder-Mead (robust to the grid's small steps)."""
    x0 = np.array([_to_free(n, start[n]) for n in names])

    def f(x):
        values = {n: _from_free(n, v) for n, v in zip(names, x)}
        if any(v is None for v in values.values()):
            return 1e300
        return objective(values)

    steps = np.where([_bounds(n)[0] > 0 for n in names], 0.1, 0.05)
    simplex = np.vstack([x0] + [x0 + np.eye(len(x0))[i] * steps[i] for i in range(len(x0))])
    result = scipy.optimize.minimize(
        f,
        x0,
        method="Nelder-Mead",
        options={"initial_simplex": simplex, "xatol": 1e-4, "fatol": 1e-3, "maxiter": 2000},
    )
    return {n: _from_free(n, v) for n, v in zip(names, result.x)}, float(result.fun)


def fit_speed_factor(problem: Problem, surveys: list[SurveyData], free: list[str]):
    """(mean, sd) of a site's speedFactor from its before surveys, with the free ones of
    ``free`` fitted (the others at :data:`DEFAULT_SPEED_FACTOR`)."""
    if not surveys or not free:
        return DEFAULT_SPEED_FACTOR
    start = dict(zip(("speed_factor_mean", "speed_factor_sd"), DEFAULT_SPEED_FACTOR))
    names = [n for n in ("speed_factor_mean", "speed_factor_sd") if n in free]
    model = problem.model

    def objective(values):
        factor = (
            values.get("speed_factor_mean", start["speed_factor_mean"]),
            values.get("speed_factor_sd", start["speed_factor_sd"]),
        )
        return -sum(
            survey_log_likelihood(s, predicted_cdf(problem, model, s, factor)) for s in surveys
        )

    # start from the data's own mean where there is one
    first = surveys[0]
    limit = problem.sites[first.site].forward.speed_limit_kmh
    observed = _observed_centre_kmh(first)
    if observed is not None:
        start["speed_factor_mean"] = min(max(observed / limit, 0.35), 1.8)
    best, _ = _minimise(objective, names, start)
    return (
        best.get("speed_factor_mean", start["speed_factor_mean"]),
        best.get("speed_factor_sd", start["speed_factor_sd"]),
    )


def _observed_centre_kmh(survey: SurveyData) -> float | None:
    if survey.has_distribution:
        mid = (survey.low_kmh + survey.high_kmh) / 2
        return float(np.average(mid, weights=survey.count))
    for stat in ("mean_kmh", "median_kmh", "v85_kmh"):
        if stat in survey.summaries:
            return survey.summaries[stat] / (1.1 if stat == "v85_kmh" else 1.0)
    return None


def fit_once(
    problem: Problem, surveys: list[SurveyData], start: dict[str, float] | None = None
) -> Fit:
    """Both stages on ``surveys`` (the observed ones, or a bootstrap resample)."""
    factors = {}
    for name in problem.sites:
        before = [s for s in surveys if s.site == name and s.period == "before"]
        free = _free_speed_parameters(before)
        factors[name] = fit_speed_factor(problem, before, free)
    after = [s for s in surveys if s.period == "after" and not problem.sites[s.site].hold_out]
    names = problem.free
    base = problem.model
    initial = start or _initial(base, names)

    def objective(values):
        model = response_model(base, values)
        memo: dict = {}  # drivers and crossing speeds of this model, for every survey
        return -sum(
            survey_log_likelihood(s, predicted_cdf(problem, model, s, factors[s.site], memo))
            for s in after
        )

    if names and after:
        best, value = _minimise(objective, names, initial)
    else:
        best, value = {}, objective({})
    return Fit(best, factors, -value)


TRAFFIC_ITERATIONS = 2
"""Refits with the traffic corrections updated at the estimate (two settle the estimates to
well within their intervals in the recovery tests)."""


def fit_in_traffic(problem: Problem) -> Fit:
    """The fit with each survey's traffic correction updated at the estimate and refitted
    :data:`TRAFFIC_ITERATIONS` times (no refit when no survey gives its flow)."""
    problem.corrections.clear()
    estimate = fit_once(problem, problem.surveys)
    if all(s.vehicles_per_hour is None for s in problem.surveys):
        return estimate
    for _ in range(TRAFFIC_ITERATIONS):
        update_traffic_corrections(problem, estimate)
        estimate = fit_once(problem, problem.surveys, start=estimate.response or None)
    return estimate


def _initial(base: DriverModel, names):
    values = base.to_dict()
    out = {}
    for name in names:
        if name.startswith("class_tolerance_factors."):
            out[name] = float(values["class_tolerance_factors"].get(name.split(".", 1)[1], 1.0))
        else:
            out[name] = float(values[name])
    return out


def _free_speed_parameters(before: list[SurveyData]) -> list[str]:
    """What a site's before surveys identify: both (mean, sd) from a distribution or two
    statistics, the mean alone from one statistic."""
    if any(s.has_distribution for s in before):
        return ["speed_factor_mean", "speed_factor_sd"]
    stats = sum(len(s.summaries) for s in before)
    return ["speed_factor_mean", "speed_factor_sd"][: min(stats, 2)]


def identifiable(
    surveys: list[SurveyData], sites: dict[str, SiteGeometry], asked: list[str] | None
) -> tuple[list[str], list[str]]:
    """(free parameters, warnings): the parameters ``asked`` (default: all the data
    identify), less those the after surveys of the fitted sites cannot identify."""
    after = [s for s in surveys if s.period == "after" and not sites[s.site].hold_out]
    distribution = any(s.has_distribution for s in after)
    stats = sum(len(s.summaries) for s in after)
    on_hump = any(s.position.kind == "hump" or _on_a_hump(s, sites) for s in after)
    between = any(s.position.kind != "hump" and not _on_a_hump(s, sites) for s in after)
    lengths = {
        round(sites[s.site].street_of(s).profiles[s.position.index].length_m, 2)
        for s in after
        if s.position.kind == "hump"
    }
    classes = {s.ride_class for s in after}
    reasons = {
        "tolerance_median_g": None if after else "no after survey",
        "tolerance_sigma": None
        if distribution or stats >= 2
        else "one summary statistic fixes one quantile, not the spread",
        "accel_median_ms2": None
        if on_hump and between
        else "surveys between humps alone cannot separate the tolerance from the "
        "re-acceleration; surveys on a hump and between humps can"
        if between
        else "no survey between humps",
        "decel_median_ms2": "one speed profile between humps fixes one combination of the "
        "braking and re-acceleration rates, not both",
        "length_exponent": None
        if len(lengths) >= 2
        else "after surveys at humps of one length only",
        "non_compliant_factor": "the non-compliant drivers' factor and the spread of tolerances "
        "are separated only by large samples",
    }
    for ride_class in classes - {"passenger"}:
        reasons[f"class_tolerance_factors.{ride_class}"] = (
            None
            if "passenger" in classes
            else f"no passenger-car survey beside the {ride_class} one to measure the "
            "class factor against"
        )
    warnings = []
    if asked is None:
        free = [n for n, why in reasons.items() if why is None]
        for name in ("accel_median_ms2", "tolerance_sigma"):
            if after and reasons[name] is not None and (name != "accel_median_ms2" or between):
                warnings.append(f"{name} fixed at the model's value: {reasons[name]}")
        if "passenger" not in classes:
            for name, why in reasons.items():
                if name.startswith("class_tolerance_factors.") and why:
                    warnings.append(f"{name} fixed at the model's value: {why}")
        return free, warnings
    free = []
    for name in asked:
        known = name in RESPONSE_PARAMETERS or (
            name.startswith("class_tolerance_factors.") and name.split(".", 1)[1]
        )
        if not known:
            raise ValueError(
                f"fit.free: unknown parameter {name!r}; known: "
                f"{', '.join(RESPONSE_PARAMETERS)}, class_tolerance_factors.CLASS"
            )
        why = reasons.get(name, f"no after survey of ride class {name.split('.', 1)[-1]!r}")
        if why is None or (name == "non_compliant_factor" and distribution):
            free.append(name)
        else:
            warnings.append(f"{name} fixed at the model's value: {why}")
    return free, warnings


def _on_a_hump(survey: SurveyData, sites) -> bool:
    if survey.position.kind != "point":
        return False
    street = sites[survey.site].street_of(survey)
    x = survey.position.distance_m
    return any(abs(x - c) <= p.length_m / 2 for c, p in zip(street.centres_m, street.profiles))
