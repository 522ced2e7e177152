"""How well one site's calibration predicts other sites: the published field observations
(:mod:`humpsim.drivers.observations`), each fitted alone as a user would fit their own survey,
and every other one predicted with that fit.

``python -m humpsim.calibrate.transfer docs/calibration.md`` rewrites the table in that doc.
Each observation is one summary statistic (a V85, mean or median, at a hump or midway between
humps of a stated spacing) with no before survey, so one parameter is fitted: the median
tolerance, the others keep the field model's values, and the free speeds are the street's
(the limit, or the study's un-humped speed, times SUMO's default speedFactor).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np

from ..drivers import default_model
from ..drivers.calibration import usable
from ..drivers.observations import Observation
from . import predict
from .fit import DEFAULT_SPEED_FACTOR, Problem, SiteGeometry, fit_once, predicted_cdf
from .predict import CommonDraws, Street
from .surveys import ASSUMED_SUMMARY_N, SUMMARY_STATISTICS, Position, SurveyData

STATISTIC_FIELDS = {"v85": "v85_kmh", "mean": "mean_kmh", "median": "median_kmh"}
START_M = 100.0
"""Where the first hump of an observation's street is [m]: far enough for desired speeds."""


def _site_and_survey(o: Observation) -> tuple[SiteGeometry, SurveyData]:
    """The street of an observation (one hump, or two at its spacing) and its statistic as a
    summary survey."""
    assert o.profile is not None and o.ride_class is not None
    if o.position == "at_hump":
        centres: tuple[float, ...] = (START_M,)
        position = Position("hump", index=0, distance_m=START_M)
    else:
        spacing = o.spacing_m or 0.0
        centres = (START_M, START_M + spacing)
        position = Position("point", distance_m=START_M + spacing / 2)
    street = Street(o.limit_kmh, centres, (o.profile,) * len(centres))
    site = SiteGeometry(o.label, street, street, [f"h{i + 1}" for i in centres], False)
    survey = SurveyData(
        site=o.label,
        survey=o.statistic,
        period="after",
        ride_class=o.ride_class,
        position=position,
        summaries={STATISTIC_FIELDS[o.statistic]: o.value_kmh},
        summary_n=ASSUMED_SUMMARY_N,
    )
    return site, survey


def _predicted_kmh(problem, model, survey) -> float:
    cdf = predicted_cdf(problem, model, survey, DEFAULT_SPEED_FACTOR)
    return predict.statistic_kmh(cdf, SUMMARY_STATISTICS[next(iter(survey.summaries))])


def transfer_table(drivers: int = 8000, seed: int = 1) -> list[dict]:
    """One row per usable measured observation: the median tolerance fitted to it alone, and
    the errors [km/h] of that fit's predictions of every other observation (their RMS and the
    largest), beside the default model's RMS over the same others."""
    rows = [o for o in usable("measured") if o.statistic in STATISTIC_FIELDS]
    draws = CommonDraws.make(drivers, seed)
    pairs = [_site_and_survey(o) for o in rows]
    base = default_model()

    def problem_of(site, survey):
        return Problem(base, {site.name: site}, [survey], 0.5, draws, ["tolerance_median_g"])

    problems = [problem_of(*pair) for pair in pairs]
    default_pred = [_predicted_kmh(p, base, p.surveys[0]) for p in problems]
    table = []
    for i, (o, problem) in enumerate(zip(rows, problems)):
        fitted = fit_once(problem, problem.surveys)
        model = base.replace(**fitted.response)  # type: ignore[attr-defined]
        errors, default_errors = [], []
        for j, (other, other_problem) in enumerate(zip(rows, problems)):
            if j == i or other.study == o.study:  # a study's other rows are no transfer
                continue
            errors.append(
                _predicted_kmh(other_problem, model, other_problem.surveys[0]) - other.value_kmh
            )
            default_errors.append(default_pred[j] - other.value_kmh)
        table.append(
            {
                "observation": o.label,
                "observed_kmh": o.value_kmh,
                "tolerance_median_g": fitted.response["tolerance_median_g"],
                "rms_others_kmh": float(np.sqrt(np.mean(np.square(errors)))),
                "worst_others_kmh": float(max(errors, key=abs)),
                "default_rms_others_kmh": float(np.sqrt(np.mean(np.square(default_errors)))),
                "others": len(errors),
            }
        )
    return table


def report() -> str:
    """The doc's table in markdown."""
    table = transfer_table()
    lines = [
        "| fitted to | observed (km/h) | tolerance fitted (g) | RMS error on the other "
        "studies (km/h) | largest error (km/h) | default model's RMS on them (km/h) |",
        "|---|---|---|---|---|---|",
    ]
    for row in table:
        lines.append(
            f"| {row['observation']} | {row['observed_kmh']:.1f} | "
            f"{row['tolerance_median_g']:.3f} | {row['rms_others_kmh']:.1f} | "
            f"{row['worst_others_kmh']:+.1f} | {row['default_rms_others_kmh']:.1f} |"
        )
    return "\n".join(lines) + "\n"


TRANSFER_BEGIN = "<!-- BEGIN generated by humpsim.calibrate.transfer -->"


def main(argv: list[str]) -> int:
    from .._generated import replace_generated_block

    if len(argv) != 1:
        print("usage: python -m humpsim.calibrate.transfer docs/calibration.md", file=sys.stderr)
        return 2
    replace_generated_block(Path(argv[0]), TRANSFER_BEGIN, report())
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
