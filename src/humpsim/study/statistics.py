"""The statistics of a study, as pure functions over per-run values (one value per seed):
confidence intervals that respect a quantity's bounds, the number of replications a stated
precision needs, and paired comparisons of alternatives on common random numbers.

A run (one seed) is the replication unit: the crossings or vehicles within a run are not
independent of each other (a driver crosses several humps, vehicles follow each other), the
runs are. Every interval and test here is over per-run values.

References
----------
.. [1] Dowling, R., Skabardonis, A., Alexiadis, V. (2004). Traffic Analysis Toolbox Volume
   III: Guidelines for Applying Traffic Microsimulation Modeling Software, FHWA-HRT-04-040,
   appendix B (confidence intervals; the number of repetitions, iterated from the standard
   deviation of preliminary runs).
   https://ops.fhwa.dot.gov/trafficanalysistools/tat_vol3/sectapp_b.htm
.. [2] Wunderlich, K., Vasudevan, M., Wang, P. (2019). TAT Volume III: Guidelines for
   Applying Traffic Microsimulation Modeling Software, 2019 Update to the 2004 Version,
   FHWA-HOP-18-036, chapter 6 (the number of replications of each alternative).
.. [3] Texas Department of Transportation, Traffic analysis manual, 13.7.2 Number of
   Simulation Runs: generally at least 10 runs, capped at 25 per project.
   https://www.txdot.gov/manuals/des/tsp/chapter-13-microsimulation-analysis/13-7-alternatives-analysis/13-7-2-number-of-simulation-runs.html
.. [4] Holm, S. (1979). A simple sequentially rejective multiple test procedure.
   Scandinavian Journal of Statistics 6(2), 65-70.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

UNBOUNDED = (-math.inf, math.inf)


def t_half_width(std, runs, confidence):
    """Half-width of the Student-t confidence interval of a mean, t(1 - a/2, n - 1) s / sqrt(n)
    ([1] B-1); NaN for fewer than 2 runs.

    Parameters
    ----------
    std : float or array
        Sample standard deviation of the per-run values [their unit].
    runs : int or array
        Number of runs n.
    confidence : float
        Confidence level 1 - a, e.g. 0.95.
    """
    # here, not at the top: every study run's process imports this module and needs none of
    # scipy.stats (0.5 s to load); only the study process that pools the runs does
    from scipy import stats

    runs = np.asarray(runs, dtype=float)
    enough = runs >= 2
    t = stats.t.ppf(0.5 + confidence / 2, np.where(enough, runs - 1, 1))
    return np.where(enough, t * np.asarray(std, dtype=float) / np.sqrt(np.maximum(runs, 1)), np.nan)


@dataclass(frozen=True)
class Interval:
    """Mean of per-run values with its confidence interval [the values' unit]: ``low`` and
    ``high`` are the t interval clipped to the quantity's bounds (:func:`mean_interval`)."""

    mean: float
    std: float
    runs: int
    half_width: float
    low: float
    high: float


def mean_interval(values: Sequence[float], confidence: float, bounds=UNBOUNDED) -> Interval:
    """The mean of ``values`` (one per run) and its Student-t interval, clipped to ``bounds``
    (low, high) of the quantity: a speed is never below 0, a share never outside [0, 1].

    Clipping keeps the interval's coverage: the true mean lies within the bounds, so the
    clipped interval contains it whenever the t interval does. ``half_width`` is the t
    interval's, before clipping (what the precision of a replication rule is judged on).
    """
    array = np.asarray(values, dtype=float)
    runs = len(array)
    mean = float(array.mean()) if runs else math.nan
    if runs < 2:
        return Interval(mean, math.nan, runs, math.nan, math.nan, math.nan)
    std = float(array.std(ddof=1))
    half = float(t_half_width(std, runs, confidence))
    low, high = bounds
    return Interval(mean, std, runs, half, max(mean - half, low), min(mean + half, high))


def required_runs(std: float, half_width: float, confidence: float, max_runs: int) -> int:
    """The smallest number of runs N (2 to ``max_runs``) whose t interval, with standard
    deviation ``std``, is no wider than +-``half_width``: t(1 - a/2, N - 1) std / sqrt(N) <=
    half_width. [1] B-1 solved for N; since t depends on N itself, every N is tried in turn
    (the iteration of [1]); ``max_runs`` if none up to it suffices."""
    candidates = np.arange(2, max_runs + 1)
    enough = t_half_width(std, candidates, confidence) <= half_width
    return int(candidates[np.argmax(enough)]) if enough.any() else int(max_runs)


@dataclass(frozen=True)
class ReplicationRule:
    """How many runs a configuration takes: ``min_runs`` first, then as many as the
    ``measure``'s interval at ``confidence`` needs to be within +-``half_width``, at most
    ``max_runs`` ([1] appendix B, [3])."""

    measure: str
    half_width: float
    confidence: float
    min_runs: int
    max_runs: int


CONVERGED = "converged"
MAXIMUM = "maximum reached"
UNDEFINED = "measure undefined"
RUNNING = "more runs"
"""Statuses of a configuration's replications (:class:`Replications`)."""


@dataclass(frozen=True)
class Replications:
    """A configuration's replications: ``runs`` it takes in all (the target while ``status``
    is :data:`RUNNING`, else the runs taken), the ``status`` and the measure's interval over
    the runs so far (``half_width`` NaN before two runs)."""

    runs: int
    status: str
    mean: float
    half_width: float


def replication_decision(values: Sequence[float], rule: ReplicationRule) -> Replications:
    """What the runs so far (``values``: the measure, one value per run, in seed order) say:
    stop (:data:`CONVERGED` within the precision, :data:`MAXIMUM` at ``max_runs`` without it,
    :data:`UNDEFINED` if a run has no value of the measure: more seeds do not give a run
    vehicles it cannot measure) or run up to the returned number of runs ([1] B: the required
    number from the standard deviation of the runs so far, at least one more)."""
    values = np.asarray(values, dtype=float)
    n = len(values)
    if n < rule.min_runs:
        return Replications(rule.min_runs, RUNNING, math.nan, math.nan)
    if not np.isfinite(values).all():
        return Replications(n, UNDEFINED, math.nan, math.nan)
    interval = mean_interval(values, rule.confidence)
    if interval.half_width <= rule.half_width:
        return Replications(n, CONVERGED, interval.mean, interval.half_width)
    if n >= rule.max_runs:
        return Replications(n, MAXIMUM, interval.mean, interval.half_width)
    needed = required_runs(interval.std, rule.half_width, rule.confidence, rule.max_runs)
    return Replications(
        min(max(needed, n + 1), rule.max_runs), RUNNING, interval.mean, interval.half_width
    )


def replication_plan(values: Sequence[float | None], rule: ReplicationRule) -> Replications:
    """The replication loop replayed over a configuration's results: ``values[i]`` is the
    measure of the run with the i-th seed of the study's seed list, None while that run is not
    done. Starting at ``min_runs``, each decision (:func:`replication_decision`) is taken on
    the values of the runs it follows, so an interrupted study resumed, or its results
    reread, continue the loop exactly where it was: the plan is a function of the per-run
    values alone. Status :data:`RUNNING` with the runs wanted while some are not done."""
    runs = rule.min_runs
    while True:
        head = list(values[:runs])
        if len(head) < runs or any(value is None for value in head):
            return Replications(runs, RUNNING, math.nan, math.nan)
        decision = replication_decision([float(v) for v in head if v is not None], rule)
        if decision.status != RUNNING:
            return decision
        runs = decision.runs


# --- comparisons of alternatives ----------------------------------------------------------


@dataclass(frozen=True)
class Difference:
    """Paired difference a - b over the seeds both have [the values' unit]: mean, interval
    at the confidence asked for, and the two-sided p-value of the paired t test."""

    seeds: int
    mean: float
    low: float
    high: float
    p_value: float


def paired_difference(a: Sequence[float], b: Sequence[float], confidence: float) -> Difference:
    """The paired comparison of two alternatives run on the same seeds (``a[i]``, ``b[i]``
    the same seed: common random numbers, so each difference cancels the seed's own
    traffic): the t interval of the mean difference and the paired t test of no difference.
    Fewer than 2 seeds: no test (p NaN). All differences equal: p is 0, or 1 if they are 0."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    n = len(d)
    if n < 2:
        mean = float(d.mean()) if n else math.nan
        return Difference(n, mean, math.nan, math.nan, math.nan)
    mean, std = float(d.mean()), float(d.std(ddof=1))
    half = float(t_half_width(std, n, confidence))
    if std == 0.0:
        p = 1.0 if mean == 0.0 else 0.0
    else:
        from scipy import stats  # here, not at the top: as in t_half_width

        p = float(2.0 * stats.t.sf(abs(mean) / (std / math.sqrt(n)), n - 1))
    return Difference(n, mean, mean - half, mean + half, p)


def holm(p_values: Sequence[float]) -> np.ndarray:
    """Holm's step-down adjusted p-values ([4]): the i-th smallest of m times (m - i + 1),
    kept non-decreasing, at most 1. Rejecting where the adjusted p is below a keeps the
    chance of any false difference among the m comparisons below a, whatever their
    dependence. NaN (no test) stays NaN and does not count in m."""
    p = np.asarray(p_values, dtype=float)
    adjusted = np.full(p.shape, np.nan)
    tested = np.flatnonzero(np.isfinite(p))
    m = len(tested)
    order = tested[np.argsort(p[tested], kind="stable")]
    running = 0.0
    for i, index in enumerate(order):
        running = max(running, min(1.0, (m - i) * p[index]))
        adjusted[index] = running
    return adjusted


def ranks_from_wins(names: Sequence[str], better: set[tuple[str, str]]) -> dict[str, int]:
    """Rank of each alternative: 1 + the number of alternatives significantly better than it
    (``better`` holds pairs (winner, loser)). Alternatives that nothing separates share a
    rank, and the next rank counts them (1, 1, 3: "competition" ranking)."""
    return {name: 1 + sum(1 for winner, loser in better if loser == name) for name in names}
