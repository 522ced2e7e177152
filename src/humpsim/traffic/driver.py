"""Driver response to humps: crossing speeds from discomfort tolerance, and the speeds between.

Drivers slow down for a hump because crossing it fast is uncomfortable (BRRC [1]; TRL report
614 [2]: "increased discomfort is the mechanism which persuades drivers to slow down"). The
model:

1. Per hump design and ride class, what the occupants feel, a(v) [g], is tabulated over a
   speed grid (:func:`ride.constant_speed`): by default the peak of the ISO 2631-1
   Wk-weighted acceleration at the vehicle's rated occupant outputs (a car's driver's seat; a
   bus's passengers, the worst of them: what its driver is told to protect). It is replaced by
   its running maximum from low speed up, the envelope E(v): a short hump that the suspension
   filters at speed is still avoided at speed, because drivers do not try speeds beyond the
   first uncomfortable one.
2. Driver i has a discomfort tolerance A_i [g], lognormal (median, sigma), times a factor for
   the ride class (none by default) and, for the non-compliant share, a large factor; it
   crosses at v_i = min(desired speed, largest v with E(v) <= A_i).
3. It brakes to v_i ahead of the hump at a rate b_i and re-accelerates at a_i (both lognormal,
   gentle field rates); between humps a spacing S apart the peak speed is
   min(v_desired, sqrt(v_i^2 + 2 S a_i b_i / (a_i + b_i))).

The tolerance median is fitted by :func:`calibrate` to the field anchors C1-C6
(:data:`CALIBRATION_ANCHORS`), C8 is a check of the buses' physics; the fit, the choice of
the response metric, its errors and the assumptions are in
docs/driver-calibration.md, which ``python -m humpsim.traffic.driver docs/driver-calibration.md``
regenerates. Units: speeds in km/h where the name says ``_kmh`` (the unit of the anchors and of
SUMO's speed limits in scenarios), rates in m/s^2, accelerations in g.

References
----------
.. [1] Belgian Road Research Centre (BRRC/CRR), "The comfort and effectiveness of road humps"
   (Belgian reference hump: V85 = 30 km/h at about 0.5 g).
.. [2] TRL report 614 (discomfort as the mechanism of speed reduction).
.. [3] CROW (NL) design rules for sinusoidal ramps (design passing speeds 30 and 50 km/h).
.. [4] IRC:99, Tentative guidelines on the provision of speed breakers (IN) (circular hump,
   advisory 25 km/h).
.. [5] Danish Road Directorate, speed bump survey, 1999 (C7, C8).
.. [6] humpsim's own measurement with libsumo 1.28: ``vehicle.slowDown`` starts about 39 m ahead at
   a mean 1.3 m/s^2.
"""

from __future__ import annotations

import functools
import math
import numbers
import sys
from collections.abc import Sequence
from dataclasses import dataclass, field, fields, replace

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike

from .. import ride
from .._generated import replace_generated_block
from ..profiles import Profile, make_profile
from ..vehicles import RIDE_CLASSES, VehicleModel, get_vehicle

DEFAULT_SPEED_GRID_KMH = tuple(float(v) for v in range(5, 81))
"""Speeds [km/h] at which envelopes are tabulated: 5 to 80 km/h every 1 km/h."""

RESPONSE_METRICS = {
    "peak_accel_g": "peak |vertical acceleration| [g]",
    "peak_upward_accel_g": "largest upward acceleration [g] (the 'momentary weight increase')",
    "peak_weighted_accel_g": "peak |ISO 2631-1 Wk-weighted acceleration| [g]",
}
"""What a driver's tolerance may act on: a metric of :mod:`humpsim.ride` at the vehicle's
rated occupant outputs (the worst of them), in g."""

_KMH_PER_MS = 3.6


@dataclass(frozen=True, eq=False)
class Envelope:
    """The response metric of one (profile, vehicle) over a speed grid, and its envelope.

    Attributes
    ----------
    speeds_kmh : ndarray
        Crossing speeds [km/h], increasing.
    response_g : ndarray
        The response metric (:data:`RESPONSE_METRICS`) of a constant-speed crossing at each
        speed [g], at the worst of the vehicle's rated occupant outputs.
    envelope_g : ndarray
        Running maximum of ``response_g`` from the lowest speed up [g] (non-decreasing).
    metric : str
    """

    speeds_kmh: np.ndarray
    response_g: np.ndarray
    envelope_g: np.ndarray
    metric: str

    def max_speed_kmh(self, tolerance_g):
        """Largest speed [km/h] whose envelope value is at most ``tolerance_g`` [g].

        Linear interpolation between grid speeds; on a flat stretch of the envelope, its end.
        A tolerance the envelope never exceeds gives the grid's top speed (80 km/h on the
        default grid: extend the grid for faster roads); a tolerance below the envelope at the
        lowest grid speed gives that lowest speed (5 km/h on the default grid), not zero.
        Vectorised over ``tolerance_g``.
        """
        a = np.asarray(tolerance_g, dtype=float)
        v, e = self.speeds_kmh, self.envelope_g
        k = np.searchsorted(e, a, side="right") - 1  # last grid point with e <= a
        inner = np.clip(k, 0, len(v) - 2)
        e0, e1 = e[inner], e[inner + 1]
        # e0 <= a < e1 wherever 0 <= k < last, so the denominator is positive there.
        fraction = np.where(e1 > e0, (a - e0) / np.where(e1 > e0, e1 - e0, 1.0), 0.0)
        interpolated = v[inner] + fraction * (v[inner + 1] - v[inner])
        return np.where(k < 0, v[0], np.where(k >= len(v) - 1, v[-1], interpolated))


def acceleration_envelope(
    profile: Profile,
    vehicle: VehicleModel,
    speeds_kmh: Sequence[float] = DEFAULT_SPEED_GRID_KMH,
    metric: str | None = None,
) -> Envelope:
    """Response curve of ``vehicle`` over ``profile`` and its monotone envelope.

    Parameters
    ----------
    profile : Profile
        The hump design.
    vehicle : a model of :mod:`humpsim.vehicles`
        The ride class's vehicle model; the worst of its rated occupant outputs counts.
    speeds_kmh : sequence of float
        Constant crossing speeds [km/h], positive and increasing.
    metric : str
        A key of :data:`RESPONSE_METRICS`; default the :class:`DriverModel`'s.

    Returns
    -------
    Envelope
        Cached per (profile, vehicle, speeds, metric): one batched solver call per design and
        class; its arrays are read-only.
    """
    metric = metric or DriverModel.response_metric
    if metric not in RESPONSE_METRICS:
        raise ValueError(
            f"unknown response metric {metric!r}; known: {', '.join(RESPONSE_METRICS)}"
        )
    speeds = tuple(float(v) for v in speeds_kmh)
    if len(speeds) < 2 or speeds[0] <= 0 or any(b <= a for a, b in zip(speeds, speeds[1:])):
        raise ValueError("speeds_kmh must be at least two positive, increasing speeds [km/h]")
    return _envelope(profile, vehicle, speeds, metric)


@functools.lru_cache(maxsize=256)
def _envelope(profile, vehicle, speeds_kmh, metric):
    v = np.array(speeds_kmh)
    response = ride.constant_speed(profile, vehicle, v / _KMH_PER_MS)[f"rated_{metric}"]
    envelope = np.maximum.accumulate(response)
    for array in (v, response, envelope):
        array.flags.writeable = False  # shared by every caller through the cache
    return Envelope(v, response, envelope, metric)


# Fitted by calibrate() to the anchors C1-C6 and E1; see docs/driver-calibration.md.
_FITTED_TOLERANCE_MEDIAN_G = 0.221
_FITTED_URGENCY_FACTOR = 3.107


@dataclass(frozen=True)
class DriverModel:
    """Parameters of the driver response; defaults are the calibrated values.

    Every parameter's source or assumption is in :data:`DRIVER_MODEL_SOURCES`; the calibration
    is documented in docs/driver-calibration.md. Override with :meth:`from_dict`.

    Attributes
    ----------
    response_metric : str
        What the tolerance acts on (:data:`RESPONSE_METRICS`), at the vehicle's rated
        occupant outputs: the driver's seat of a car, the passengers of a bus.
    tolerance_median_g : float
        Median discomfort tolerance of compliant car drivers [g] of the response metric
        (fitted).
    tolerance_sigma : float
        Log-standard deviation of the tolerance [-] (assumed; not identifiable from the anchors).
    non_compliant_share : float
        Share of drivers with a much higher tolerance [-], in [0, 1].
    non_compliant_factor : float
        Tolerance multiplier of non-compliant drivers [-].
    class_tolerance_factors : dict
        Tolerance multiplier per ride class [-] (a :data:`RIDE_CLASSES` name); classes not
        listed use 1.
    emergency_urgency_factor : float
        Tolerance multiplier of emergency vehicles on call [-].
    decel_median_ms2, decel_sigma : float
        Braking rate ahead of a hump [m/s^2], lognormal median and log-standard deviation [-].
    accel_median_ms2, accel_sigma : float
        Re-acceleration rate after a hump [m/s^2], lognormal median and log-sd [-].
    """

    response_metric: str = "peak_weighted_accel_g"
    tolerance_median_g: float = _FITTED_TOLERANCE_MEDIAN_G
    tolerance_sigma: float = 0.2
    non_compliant_share: float = 0.05
    non_compliant_factor: float = 2.5
    class_tolerance_factors: dict = field(default_factory=dict)
    emergency_urgency_factor: float = _FITTED_URGENCY_FACTOR
    decel_median_ms2: float = 1.3
    decel_sigma: float = 0.3
    accel_median_ms2: float = 1.0
    accel_sigma: float = 0.3

    def __post_init__(self):
        for f in fields(self):
            value = getattr(self, f.name)
            if f.name == "class_tolerance_factors":
                _check_class_factors(value)
            elif f.name == "response_metric":
                if value not in RESPONSE_METRICS:
                    raise ValueError(
                        f"driver model: response_metric must be one of "
                        f"{', '.join(RESPONSE_METRICS)}, got {value!r}"
                    )
            elif f.name == "non_compliant_share":
                _check_number(f.name, value)
                if not 0.0 <= value <= 1.0:
                    raise ValueError(f"driver model: {f.name} must be in [0, 1], got {value!r}")
            else:
                _check_number(f.name, value)
                if value <= 0:
                    raise ValueError(f"driver model: {f.name} must be positive, got {value!r}")

    def class_factor(self, ride_class: str) -> float:
        """Tolerance multiplier [-] of ``ride_class`` (a :data:`RIDE_CLASSES` name)."""
        _check_ride_class(ride_class)
        return float(self.class_tolerance_factors.get(ride_class, 1.0))

    def to_dict(self) -> dict:
        """All parameters as plain values (a new dict; nested dict copied)."""
        out = {f.name: getattr(self, f.name) for f in fields(self)}
        out["class_tolerance_factors"] = dict(self.class_tolerance_factors)
        return out

    @classmethod
    def from_dict(cls, values: dict) -> DriverModel:
        """The default model with the parameters in ``values`` replaced.

        Raises ValueError naming the field and value for an unknown key, a non-numeric or
        non-positive value, or a share outside [0, 1]. ``class_tolerance_factors`` replaces
        the default per-class factors as a whole (omit a class to give it factor 1).
        """
        known = {f.name for f in fields(cls)}
        for key in values:
            if key not in known:
                raise ValueError(
                    f"driver model: unknown parameter {key!r}; known: {', '.join(sorted(known))}"
                )
        given = dict(values)
        if "class_tolerance_factors" in given:
            _check_class_factors(given["class_tolerance_factors"])
            given["class_tolerance_factors"] = {
                k: float(v) for k, v in given["class_tolerance_factors"].items()
            }
        return cls(**given)


DRIVER_MODEL_SOURCES = {
    "tolerance_median_g": "fitted by calibrate() to the V85 anchors C1-C6 "
    "(docs/driver-calibration.md)",
    "tolerance_sigma": "assumption: V85/V50 of 1.1-1.35 on the anchors, a plausible spread of "
    "spot speeds; the anchors are all V85s and cannot fix it "
    "(docs/driver-calibration.md)",
    "non_compliant_share": "assumption bounded by C7 (Danish Road Directorate 1999: about 15 % "
    "cross faster than the design speed ~ V85): a third of those 15 %",
    "non_compliant_factor": "assumption: 2.5 times the tolerance puts the anchors' humps below "
    "their tolerance up to the speed limit; harsher bumps still slow them",
    "response_metric": "chosen by the fit to the anchors C1-C6 and ISO 2631-1 (Wk weights "
    "vertical vibration by human sensitivity); the comparison is in "
    "docs/driver-calibration.md",
    "class_tolerance_factors": "none: with the bus's passengers rated, its physics gives most "
    "of C8 (Danish Road Directorate 1999: buses need about 15 km/h "
    "less than cars) on its own (docs/driver-calibration.md)",
    "emergency_urgency_factor": "fitted by calibrate(): the fire engine's median crew on call "
    "crosses Portland's 14-foot hump at the Fire Bureau's maximum "
    "comfortable 20 mph (EMERGENCY_ANCHOR); checked against "
    "Portland's measured delays of up to 9.4 s per hump",
    "decel_median_ms2": "libsumo slowDown: onset about 39 m ahead at a mean 1.3 m/s^2 "
    "(measured with libsumo 1.28); effective rates between humps in the field "
    "are gentle",
    "decel_sigma": "assumption: driver-to-driver spread of about 30 %",
    "accel_median_ms2": "assumption: a gentle rate, below the braking rate (effective rates "
    "between humps are well under textbook comfort rates)",
    "accel_sigma": "assumption: driver-to-driver spread of about 30 %",
}
"""Source or assumption of each :class:`DriverModel` parameter."""


def _check_number(name, value):
    if isinstance(value, bool) or not isinstance(value, numbers.Real) or not math.isfinite(value):
        raise ValueError(f"driver model: {name} must be a finite number, got {value!r}")


def _check_ride_class(ride_class):
    if ride_class not in RIDE_CLASSES:
        raise ValueError(f"unknown ride class {ride_class!r}; known: {', '.join(RIDE_CLASSES)}")


def _check_class_factors(factors):
    if not isinstance(factors, dict):
        raise ValueError(
            "driver model: class_tolerance_factors must be a mapping of ride class "
            f"to factor, got {factors!r}"
        )
    for ride_class, value in factors.items():
        if ride_class not in RIDE_CLASSES:
            raise ValueError(
                f"driver model: class_tolerance_factors has unknown ride class "
                f"{ride_class!r}; known: {', '.join(RIDE_CLASSES)}"
            )
        _check_number(f"class_tolerance_factors[{ride_class!r}]", value)
        if value <= 0:
            raise ValueError(
                f"driver model: class_tolerance_factors[{ride_class!r}] must be "
                f"positive, got {value!r}"
            )


@dataclass(frozen=True)
class Drivers:
    """A sample of drivers of one ride class: one array entry per driver.

    Attributes
    ----------
    tolerance_g : ndarray
        Discomfort tolerance [g] (class, non-compliance and urgency factors applied).
    decel_ms2 : ndarray
        Braking rate ahead of a hump [m/s^2].
    accel_ms2 : ndarray
        Re-acceleration rate after a hump [m/s^2].
    non_compliant : ndarray of bool
        Drawn into the non-compliant share.
    ride_class : str
    emergency : bool
    """

    tolerance_g: np.ndarray
    decel_ms2: np.ndarray
    accel_ms2: np.ndarray
    non_compliant: np.ndarray
    ride_class: str = "passenger"
    emergency: bool = False

    def __len__(self):
        return len(self.tolerance_g)

    def to_pandas(self) -> pd.DataFrame:
        """One row per driver."""
        return pd.DataFrame(
            {
                "tolerance_g": self.tolerance_g,
                "decel_ms2": self.decel_ms2,
                "accel_ms2": self.accel_ms2,
                "non_compliant": self.non_compliant,
            }
        )


def draw_drivers(
    model: DriverModel,
    rng: np.random.Generator,
    n: int,
    ride_class: str = "passenger",
    emergency: bool = False,
) -> Drivers:
    """Draw ``n`` drivers of ``ride_class`` from ``model``; deterministic given ``rng``'s state.

    Tolerance A = median * class factor * exp(sigma Z), times ``non_compliant_factor`` for the
    non-compliant share, or times ``emergency_urgency_factor`` for every emergency driver (an
    emergency crew on call is not counted as non-compliant). Rates are lognormal and
    independent of the tolerance (no data on their correlation).
    """
    if n < 0:
        raise ValueError(f"n must be a non-negative number of drivers, got {n!r}")
    base = model.tolerance_median_g * model.class_factor(ride_class)
    u = rng.random(n)
    z = rng.standard_normal((3, n))
    tolerance = base * np.exp(model.tolerance_sigma * z[0])
    if emergency:
        non_compliant = np.zeros(n, dtype=bool)
        tolerance = tolerance * model.emergency_urgency_factor
    else:
        non_compliant = u < model.non_compliant_share
        tolerance = np.where(non_compliant, tolerance * model.non_compliant_factor, tolerance)
    return Drivers(
        tolerance_g=tolerance,
        decel_ms2=model.decel_median_ms2 * np.exp(model.decel_sigma * z[1]),
        accel_ms2=model.accel_median_ms2 * np.exp(model.accel_sigma * z[2]),
        non_compliant=non_compliant,
        ride_class=ride_class,
        emergency=emergency,
    )


def crossing_speed_kmh(
    envelope: Envelope, tolerance_g: ArrayLike, desired_speed_kmh: ArrayLike
) -> np.ndarray:
    """Crossing speed [km/h]: min(desired speed [km/h], largest speed the tolerance [g] allows
    on ``envelope``, :meth:`Envelope.max_speed_kmh`). Vectorised, broadcasting."""
    return np.minimum(
        np.asarray(desired_speed_kmh, dtype=float), envelope.max_speed_kmh(tolerance_g)
    )


def speed_between_humps_kmh(
    v_cross_kmh: ArrayLike,
    spacing_m: ArrayLike,
    decel_ms2: ArrayLike,
    accel_ms2: ArrayLike,
    v_desired_kmh: ArrayLike,
) -> np.ndarray:
    """Peak speed [km/h] between two humps crossed at ``v_cross_kmh`` [km/h].

    A driver accelerates from the crossing speed at ``accel_ms2`` (a) [m/s^2] and brakes back to
    it at ``decel_ms2`` (b) [m/s^2] over the clear distance ``spacing_m`` (S) [m] from one
    hump's trailing edge to the next one's leading edge: v^2 = v_cross^2 + 2 S a b / (a + b),
    capped at ``v_desired_kmh`` [km/h]. Vectorised, broadcasting.
    """
    v_cross = np.asarray(v_cross_kmh, dtype=float) / _KMH_PER_MS
    a, b = np.asarray(accel_ms2, dtype=float), np.asarray(decel_ms2, dtype=float)
    gain = 2 * np.maximum(np.asarray(spacing_m, dtype=float), 0.0) * a * b / (a + b)
    return np.minimum(
        np.asarray(v_desired_kmh, dtype=float), np.sqrt(v_cross**2 + gain) * _KMH_PER_MS
    )


def approach_distance_m(
    v_current_kmh: ArrayLike, v_cross_kmh: ArrayLike, decel_ms2: ArrayLike
) -> np.ndarray:
    """Distance [m] ahead of a hump at which braking at ``decel_ms2`` [m/s^2] must start to
    reach ``v_cross_kmh`` [km/h] from ``v_current_kmh`` [km/h]: (v^2 - v_cross^2) / 2b, 0 when
    already slow enough. Vectorised."""
    v0 = np.asarray(v_current_kmh, dtype=float) / _KMH_PER_MS
    v1 = np.asarray(v_cross_kmh, dtype=float) / _KMH_PER_MS
    return np.maximum(v0**2 - v1**2, 0.0) / (2 * np.asarray(decel_ms2, dtype=float))


def isolated_hump_delay_s(
    v_desired_kmh: ArrayLike,
    v_cross_kmh: ArrayLike,
    decel_ms2: ArrayLike,
    accel_ms2: ArrayLike,
    length_m: float = 0.0,
) -> np.ndarray:
    """Time lost [s] at one isolated hump against cruising at the desired speed.

    Braking at b [m/s^2] from v0 to v and re-accelerating at a [m/s^2] costs
    (v0 - v)^2 / (2 v0) (1/b + 1/a); crossing the hump's ``length_m`` [m] at v adds
    L (1/v - 1/v0). Speeds in km/h. Vectorised.
    """
    v0 = np.asarray(v_desired_kmh, dtype=float) / _KMH_PER_MS
    v = np.minimum(np.asarray(v_cross_kmh, dtype=float) / _KMH_PER_MS, v0)
    a, b = np.asarray(accel_ms2, dtype=float), np.asarray(decel_ms2, dtype=float)
    return (v0 - v) ** 2 / (2 * v0) * (1 / b + 1 / a) + length_m * (1 / v - 1 / v0)


def exceedance_share(
    envelope: Envelope,
    model: DriverModel,
    speed_kmh: ArrayLike,
    speed_limit_kmh: float = 50.0,
    speed_factor_sd: float = 0.1,
    ride_class: str = "passenger",
    emergency: bool = False,
) -> np.ndarray:
    """Share [-] of the driver population crossing faster than ``speed_kmh`` [km/h], exactly.

    Desired speeds are ``speed_limit_kmh`` [km/h] times a normal speed factor (mean 1,
    ``speed_factor_sd`` [-], as SUMO's speedFactor), independent of the tolerance. The
    crossing speed is min(desired, H(A)) with H non-decreasing, so
    P(v > x) = P(desired > x) P(A > E(x)), A the mixture of compliant and non-compliant (or
    emergency) lognormal tolerances; H stays within the envelope's speed grid. SUMO's
    truncation of the speed factor (0.2-2) is ignored. Vectorised over ``speed_kmh``.
    """
    import scipy.stats  # here, not at the top: a run never needs it, and it takes 0.5 s to load

    base = model.tolerance_median_g * model.class_factor(ride_class)
    if emergency:
        groups = ((1.0, base * model.emergency_urgency_factor),)
    else:
        p = model.non_compliant_share
        groups = ((1.0 - p, base), (p, base * model.non_compliant_factor))
    x = np.asarray(speed_kmh, dtype=float)
    log_e = np.log(np.interp(x, envelope.speeds_kmh, envelope.envelope_g))
    tolerant = sum(
        w * scipy.stats.norm.sf((log_e - math.log(m)) / model.tolerance_sigma) for w, m in groups
    )
    tolerant = np.where(
        x < envelope.speeds_kmh[0], 1.0, np.where(x >= envelope.speeds_kmh[-1], 0.0, tolerant)
    )
    return tolerant * scipy.stats.norm.sf(
        (x - speed_limit_kmh) / (speed_limit_kmh * speed_factor_sd)
    )


def crossing_speed_percentile_kmh(
    envelope: Envelope,
    model: DriverModel,
    percentile: float = 85.0,
    speed_limit_kmh: float = 50.0,
    speed_factor_sd: float = 0.1,
    ride_class: str = "passenger",
    emergency: bool = False,
) -> float:
    """Percentile [km/h] of the population's crossing speed (85: V85), without sampling noise.

    :func:`exceedance_share` inverted by root finding; population and parameters as there.
    Clipped to the envelope's speed grid (5-80 km/h by default).
    """
    import scipy.optimize  # here, not at the top: a run never needs it (0.1 s to load)

    v = envelope.speeds_kmh

    def excess(x):
        return float(
            exceedance_share(
                envelope, model, x, speed_limit_kmh, speed_factor_sd, ride_class, emergency
            )
        ) - (1.0 - percentile / 100.0)

    if excess(v[0]) <= 0:
        return float(v[0])
    if excess(v[-1]) >= 0:
        return float(v[-1])
    return float(scipy.optimize.brentq(excess, v[0], v[-1], xtol=1e-6))


@dataclass(frozen=True)
class Anchor:
    """A field value the driver model is calibrated on.

    ``target_v85_kmh`` [km/h] is the V85 the design should produce for cars; ``weight_kmh`` is
    the anchor's uncertainty as a V85 [km/h]: its residual is divided by it.
    """

    id: str
    profile: Profile
    target_v85_kmh: float
    weight_kmh: float
    source: str
    note: str = ""


def _crow(height_m, ramp_m, plateau_m=0.0):
    """A CROW hump of sinusoidal ramps: without a plateau, one cosine hump of length twice
    the ramp (h/2 (1 - cos 2 pi x / L))."""
    if plateau_m == 0.0:
        return make_profile("sinusoidal", height_m, 2 * ramp_m)
    return make_profile(
        "flat-top", height_m, 2 * ramp_m + plateau_m, plateau_m=plateau_m, ramp_shape="sinusoidal"
    )


CALIBRATION_ANCHORS = (
    Anchor(
        "C1",
        make_profile("sinusoidal", 0.12, 4.8),
        30.0,
        1.0,
        "BRRC/CRR, The comfort and effectiveness of road humps",
        "observed V85 of cars: the one measured anchor",
    ),
    Anchor(
        "C2",
        _crow(0.08, 1.75),
        30.0,
        5.0,
        "CROW",
        "design passing speed; no plateau (the CROW dimensions as quoted: a plateau only "
        "for the 12 cm / 50 km/h hump)",
    ),
    Anchor(
        "C3",
        _crow(0.12, 2.40),
        30.0,
        5.0,
        "CROW",
        "design passing speed; no plateau: the same hump as C1 ('a 30-hump is almost five "
        "metres long')",
    ),
    Anchor("C4", _crow(0.08, 3.00), 50.0, 5.0, "CROW", "design passing speed; no plateau"),
    Anchor(
        "C5",
        _crow(0.12, 4.80, 2.4),
        50.0,
        5.0,
        "CROW",
        "design passing speed; the one CROW hump with a plateau (2.4 m)",
    ),
    Anchor(
        "C6",
        make_profile("circular", 0.10, 3.7),
        25.0,
        7.0,
        "IRC:99",
        "advisory speed, taken as V85 at lower weight",
    ),
)
"""V85 anchors C1-C6 (sources in each anchor). The weights (uncertainty as a V85, km/h) say how
closely each is meant as a measured V85: C1 was measured, C2-C5 are a guideline's design
speeds, C6 is an advisory sign."""

C7_SHARE_ABOVE_DESIGN_SPEED = 0.15
"""C7: share of drivers faster than the design speed of correctly designed Danish bumps [-]."""

C8_BUS_SPEED_DEFICIT_KMH = 15.0
"""C8: buses need about this much less speed than cars on the same bumps [km/h]."""

EMERGENCY_ANCHOR = Anchor(
    "E1",
    make_profile("parabolic", 0.0762, 4.267),
    32.2,
    1.0,
    "Portland Office of Transportation, 1992 speed hump tests, phase III (reported by "
    "S. Batson, 'Offset Speed Tables for Reduced Emergency Response Delay', ITE 2004)",
    "fire apparatus on call: the Fire Bureau's maximum comfortable speed, 20 mph, on the "
    "14-foot speed hump (3 in high; parabolic assumed: a circular arc gives the same within "
    "0.1 km/h), taken as the median crew's crossing speed",
)
"""The anchor of the emergency crews' urgency (target: fire engine V50 [km/h])."""

CALIBRATION_CORRIDOR = {"speed_limit_kmh": 50.0, "speed_factor_sd": 0.1}
"""Desired speeds of the calibration: the corridor's limit times SUMO's default speedFactor
spread (normal, sd 0.1)."""


@dataclass
class Calibration:
    """Result of :func:`calibrate`: the fitted model and one row per anchor.

    ``table`` columns: anchor, design, target_v85_kmh, weight_kmh, model_v85_kmh, error_kmh,
    model_v50_kmh, share_above_target (share of cars faster than the target speed [-]),
    share_over_brrc_0.5g (share of car crossings whose peak |a| at the driver's seat exceeds
    0.5 g, BRRC's limit, measured on the driver [-]),
    bus_v85_kmh, car_minus_bus_kmh, bus_v85_car_tolerance_kmh (bus V85 with no bus factor),
    ``bus_factor_for_c8``: the bus tolerance factor that would fit C8 best [-].
    fire_v50_kmh (fire engine on call, median crew), fire_delay_s and car_delay_s (time lost
    at the hump by the median driver from 50 km/h at the median rates).
    """

    model: DriverModel
    table: pd.DataFrame
    fitted: tuple
    anchors: tuple
    bus_factor_for_c8: float

    def to_markdown(self) -> str:
        """Parameters, anchor table and checks, as in docs/driver-calibration.md."""
        lines = ["Anchors (targets and weights in km/h):", ""]
        lines += [
            f"- {a.id} ({a.source}): {a.profile.describe()}, V85 {a.target_v85_kmh:.0f}, "
            f"weight {a.weight_kmh:.0f}; {a.note}"
            for a in self.anchors
        ]
        e = EMERGENCY_ANCHOR
        lines.append(
            f"- {e.id} ({e.source}): {e.profile.describe()}, fire engine on call V50 "
            f"{e.target_v85_kmh:.1f}; {e.note}"
        )
        lines += [
            "",
            "Fitted: " + ", ".join(self.fitted) + ".",
            "",
            "| parameter | value |",
            "|---|---|",
        ]
        for key, value in self.model.to_dict().items():
            shown = (
                ", ".join(f"{k} {v:.3f}" for k, v in value.items()) or "none"
                if isinstance(value, dict)
                else value
                if isinstance(value, str)
                else f"{value:.3f}"
            )
            lines.append(f"| {key} | {shown} |")
        t = self.table
        lines += [
            "",
            "| anchor | target V85 | weight | model V85 | error | model V50 "
            "| cars above target | car crossings > 0.5 g at the driver | bus V85 "
            "| car - bus |",
            "|---|---|---|---|---|---|---|---|---|---|",
        ]
        for r in t.itertuples():
            lines.append(
                f"| {r.anchor} | {r.target_v85_kmh:.0f} | {r.weight_kmh:.0f} | "
                f"{r.model_v85_kmh:.1f} | {r.error_kmh:+.1f} | {r.model_v50_kmh:.1f} | "
                f"{r.share_above_target:.0%} | {t['share_over_brrc_0.5g'][r.Index]:.0%} | "
                f"{r.bus_v85_kmh:.1f} | {r.car_minus_bus_kmh:.1f} |"
            )
        lines += [
            "",
            "Speeds and errors in km/h. RMS error "
            f"{math.sqrt(float(np.mean(t.error_kmh**2))):.1f} km/h (unweighted); car - bus "
            f"{t.car_minus_bus_kmh.mean():.1f} km/h on average (C8: "
            f"{C8_BUS_SPEED_DEFICIT_KMH:.0f}); the bus tolerance factor that would fit "
            f"C8 best is {self.bus_factor_for_c8:.2f}. Where the model V85 meets the target, "
            f"{C7_SHARE_ABOVE_DESIGN_SPEED:.0%} of cars are above it (C7).",
            "",
            "| anchor | bus V85 with the car tolerance | fire engine on call V50 "
            "| its delay (s) | car delay (s) |",
            "|---|---|---|---|---|",
        ]
        for r in t.itertuples():
            lines.append(
                f"| {r.anchor} | {r.bus_v85_car_tolerance_kmh:.1f} | "
                f"{r.fire_v50_kmh:.1f} | {r.fire_delay_s:.1f} | {r.car_delay_s:.1f} |"
            )
        return "\n".join(lines)


def _anchor_v85(anchor, model, vehicle, ride_class="passenger", percentile=85.0):
    return crossing_speed_percentile_kmh(
        acceleration_envelope(anchor.profile, vehicle, metric=model.response_metric),
        model,
        percentile,
        ride_class=ride_class,
        **CALIBRATION_CORRIDOR,
    )


def _emergency_v50(model, vehicle, anchor=EMERGENCY_ANCHOR):
    return crossing_speed_percentile_kmh(
        acceleration_envelope(anchor.profile, vehicle, metric=model.response_metric),
        model,
        50.0,
        ride_class="fire-engine",
        emergency=True,
        **CALIBRATION_CORRIDOR,
    )


def _fit_urgency(model, fire, anchor=EMERGENCY_ANCHOR, bounds=(1.0, 10.0)):
    """``model`` with the ``emergency_urgency_factor`` that puts the fire engine's median crew
    on call at ``anchor``'s target speed (root of the V50 error in ``bounds``, or the bound
    nearest to it)."""
    import scipy.optimize  # here, not at the top: a run never needs it (0.1 s to load)

    def with_factor(factor):
        return DriverModel.from_dict(model.to_dict() | {"emergency_urgency_factor": factor})

    def error(factor):
        return _emergency_v50(with_factor(factor), fire, anchor) - anchor.target_v85_kmh

    low, high = bounds
    if error(low) >= 0:
        return with_factor(low)
    if error(high) <= 0:
        return with_factor(high)
    return with_factor(scipy.optimize.brentq(error, low, high, xtol=1e-4))


def calibrate(
    base: DriverModel | None = None,
    fit_sigma: bool = False,
    anchors: Sequence[Anchor] = CALIBRATION_ANCHORS,
    vehicle_model: str | None = None,
    fit_bus_factor: bool = False,
) -> Calibration:
    """Fit the tolerance distribution to the field anchors, and check the buses on C8.

    1. Cars (passenger preset): ``tolerance_median_g`` (and ``tolerance_sigma`` if
       ``fit_sigma``) by least squares on the V85 errors of ``anchors``, each divided by its
       ``weight_kmh``; V85 exact by :func:`crossing_speed_percentile_kmh`.
    2. Buses (bus preset): the bus tolerance factor that fits (car V85 - bus V85) - 15 km/h
       best over the same anchors (C8), by least squares: reported as
       ``Calibration.bus_factor_for_c8``, and applied only if ``fit_bus_factor`` (the
       default model needs none: the bus's passengers feel the difference).

    3. Emergency crews: ``emergency_urgency_factor`` so that the fire engine's median crew
       on call crosses :data:`EMERGENCY_ANCHOR` at its target (Portland's 20 mph).

    C7 is not fitted: where the model V85 meets the design speed, 15 % of cars are faster than
    it by definition of V85, whatever the split between non-compliant drivers and the
    compliant tail; it bounds ``non_compliant_share`` at 0.15. The other parameters come from
    ``base`` (default :class:`DriverModel`); the vehicles are the presets of kind
    ``vehicle_model`` (default: each class's default model). Takes a few seconds (envelopes
    are cached).
    """
    import scipy.optimize  # here, not at the top: a run never needs it (0.1 s to load)

    base = base or DriverModel()
    car, bus = (get_vehicle(c, vehicle_model) for c in ("passenger", "bus"))
    params = base.to_dict()

    def car_model(theta):
        update = {"tolerance_median_g": math.exp(theta[0])}
        if fit_sigma:
            update["tolerance_sigma"] = math.exp(theta[1])
        return DriverModel.from_dict(params | update)

    def car_residuals(theta):
        m = car_model(theta)
        return [(_anchor_v85(a, m, car) - a.target_v85_kmh) / a.weight_kmh for a in anchors]

    start = [math.log(base.tolerance_median_g)] + (
        [math.log(base.tolerance_sigma)] if fit_sigma else []
    )
    car_fit = car_model(scipy.optimize.least_squares(car_residuals, start, diff_step=1e-3).x)
    car_v85 = [_anchor_v85(a, car_fit, car) for a in anchors]
    others = {k: v for k, v in car_fit.class_tolerance_factors.items() if k != "bus"}

    def bus_model(theta):
        return DriverModel.from_dict(
            car_fit.to_dict() | {"class_tolerance_factors": others | {"bus": math.exp(theta[0])}}
        )

    def bus_residuals(theta):
        m = bus_model(theta)
        return [
            v - _anchor_v85(a, m, bus, "bus") - C8_BUS_SPEED_DEFICIT_KMH
            for a, v in zip(anchors, car_v85)
        ]

    bus_fit = bus_model(
        scipy.optimize.least_squares(
            bus_residuals, [math.log(base.class_factor("bus"))], diff_step=1e-3
        ).x
    )
    fire = get_vehicle("fire-engine", vehicle_model)
    model = _fit_urgency(bus_fit if fit_bus_factor else car_fit, fire)
    no_bus_factor = DriverModel.from_dict(model.to_dict() | {"class_tolerance_factors": others})
    metric = model.response_metric
    limit = CALIBRATION_CORRIDOR["speed_limit_kmh"]
    rows = []
    for a, v85 in zip(anchors, car_v85):
        bus_v85 = _anchor_v85(a, model, bus, "bus")
        car_v50 = _anchor_v85(a, model, car, percentile=50.0)
        fire_v50 = crossing_speed_percentile_kmh(
            acceleration_envelope(a.profile, fire, metric=metric),
            model,
            50.0,
            ride_class="fire-engine",
            emergency=True,
            **CALIBRATION_CORRIDOR,
        )
        rows.append(
            {
                "anchor": a.id,
                "design": a.profile.describe(),
                "target_v85_kmh": a.target_v85_kmh,
                "weight_kmh": a.weight_kmh,
                "model_v85_kmh": v85,
                "error_kmh": v85 - a.target_v85_kmh,
                "model_v50_kmh": car_v50,
                "share_above_target": float(
                    exceedance_share(
                        acceleration_envelope(a.profile, car, metric=metric),
                        model,
                        a.target_v85_kmh,
                        **CALIBRATION_CORRIDOR,
                    )
                ),
                "share_over_brrc_0.5g": float(
                    exceedance_share(
                        acceleration_envelope(a.profile, car, metric=metric),
                        model,
                        acceleration_envelope(a.profile, car, metric="peak_accel_g").max_speed_kmh(
                            0.5
                        ),
                        **CALIBRATION_CORRIDOR,
                    )
                ),
                "bus_v85_kmh": bus_v85,
                "car_minus_bus_kmh": v85 - bus_v85,
                "bus_v85_car_tolerance_kmh": _anchor_v85(a, no_bus_factor, bus, "bus"),
                "fire_v50_kmh": fire_v50,
                "fire_delay_s": float(
                    isolated_hump_delay_s(
                        limit,
                        fire_v50,
                        model.decel_median_ms2,
                        model.accel_median_ms2,
                        a.profile.length_m,
                    )
                ),
                "car_delay_s": float(
                    isolated_hump_delay_s(
                        limit,
                        car_v50,
                        model.decel_median_ms2,
                        model.accel_median_ms2,
                        a.profile.length_m,
                    )
                ),
            }
        )
    fitted = (
        ("tolerance_median_g",)
        + (("tolerance_sigma",) if fit_sigma else ())
        + (("class_tolerance_factors['bus']",) if fit_bus_factor else ())
        + ("emergency_urgency_factor",)
    )
    return Calibration(
        model, pd.DataFrame(rows), fitted, tuple(anchors), bus_fit.class_factor("bus")
    )


def calibration_report() -> str:
    """The generated block of docs/driver-calibration.md: :meth:`Calibration.to_markdown` of
    the default calibration, then the fit under other assumptions (sensitivity)."""
    default = calibrate()
    equal = tuple(replace(a, weight_kmh=7.0 if a.id == "C6" else 5.0) for a in CALIBRATION_ANCHORS)
    metrics = {
        f"response: {metric}": calibrate(DriverModel.from_dict({"response_metric": metric}))
        for metric in RESPONSE_METRICS
    }
    quarter_car = {
        f"quarter car, {metric}, bus factor fitted": calibrate(
            DriverModel.from_dict({"response_metric": metric}),
            vehicle_model="quarter-car",
            fit_bus_factor=True,
        )
        for metric in ("peak_accel_g", "peak_weighted_accel_g")
    }
    variants = {
        "as fitted": default,
        **metrics,
        **quarter_car,
        "tolerance_sigma 0.15": calibrate(DriverModel.from_dict({"tolerance_sigma": 0.15})),
        "tolerance_sigma 0.35": calibrate(DriverModel.from_dict({"tolerance_sigma": 0.35})),
        "tolerance_sigma fitted too": calibrate(fit_sigma=True),
        "non_compliant_share 0": calibrate(DriverModel.from_dict({"non_compliant_share": 0.0})),
        "non_compliant_share 0.15": calibrate(DriverModel.from_dict({"non_compliant_share": 0.15})),
        "C1 weighted as the CROW anchors (5 km/h)": calibrate(anchors=equal),
    }
    ids = list(default.table.anchor)
    lines = [
        default.to_markdown(),
        "",
        "Sensitivity (V85 error per anchor, km/h; the last "
        "column is the spread V85/V50 over the anchors; 'car - bus' is the mean over "
        "the anchors, C8 asks for 15):",
        "",
        "| variant | median (g) | sigma | bus factor | "
        + " | ".join(ids)
        + " | RMS | car - bus | C1 car crossings > 0.5 g | V85/V50 |",
        "|---" * (len(ids) + 8) + "|",
    ]
    for label, c in variants.items():
        m, t = c.model, c.table
        spread = t.model_v85_kmh / t.model_v50_kmh
        rms = math.sqrt(float(np.mean(t.error_kmh**2)))
        lines.append(
            f"| {label} | {m.tolerance_median_g:.3f} | {m.tolerance_sigma:.2f} | "
            f"{m.class_factor('bus'):.3f} | "
            + " | ".join(f"{e:+.1f}" for e in t.error_kmh)
            + f" | {rms:.1f} | {t.car_minus_bus_kmh.mean():.1f} | "
            f"{t['share_over_brrc_0.5g'].iloc[0]:.0%} | "
            f"{spread.min():.2f}-{spread.max():.2f} |"
        )
    return "\n".join(lines)


_BEGIN = "<!-- BEGIN generated by calibrate() -->"


if __name__ == "__main__":
    if len(sys.argv) > 1:
        replace_generated_block(sys.argv[1], _BEGIN, calibration_report())
    else:
        print(calibration_report())
