"""The tolerance model: each driver crosses at the fastest speed its discomfort tolerance allows.

1. What the occupants feel on a design, E(v) [g], is the monotone envelope of
   :mod:`humpsim.drivers.envelope` (by default the peak ISO 2631-1 Wk-weighted acceleration at
   the vehicle's rated occupants: a car's driver's seat, a bus's passengers).
2. Driver i of ride class k has a discomfort tolerance A_i = median x f_k x exp(sigma Z_i)
   [g] (lognormal), times ``non_compliant_factor`` for the non-compliant share, or
   ``emergency_urgency_factor`` for emergency vehicles on call. On a hump of length L it is
   scaled by (L / L_ref)^gamma (``length_exponent``; a long table, which costs more time to
   cross slowly, is taken faster).
3. Driver i crosses at v_i = min(desired speed, largest v with E(v) <= A_i (L/L_ref)^gamma).
4. It brakes ahead of the hump at b_i and re-accelerates after it at a_i (lognormal), within
   an anticipation distance (:mod:`humpsim.drivers.kinematics`).

Every percentile of the population follows exactly: the crossing speed is min(desired, H(A))
with H non-decreasing, so P(v > x) = P(desired > x) P(A > E(x)) (:meth:`exceedance_share`).
The parameter sets (:data:`TOLERANCE_MODEL_PARAMETERS`) are fitted in
:mod:`humpsim.drivers.calibration`; docs/driver-calibration.md shows the fit.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields

import numpy as np

from ..profiles import Profile
from ..vehicles import RIDE_CLASSES, VehicleModel
from .envelope import (
    DEFAULT_RESPONSE_METRIC,
    DEFAULT_SPEED_GRID_KMH,
    RESPONSE_METRICS,
    cached_envelope,
)
from .model import DriverModel, Drivers, check_number, register_model


@dataclass(frozen=True)
class ToleranceModel(DriverModel):
    """Parameters of the tolerance model. Sources: :data:`TOLERANCE_MODEL_SOURCES`.

    Attributes
    ----------
    response_metric : str
        What the tolerance acts on (:data:`~humpsim.drivers.envelope.RESPONSE_METRICS`).
    tolerance_median_g : float
        Median discomfort tolerance of compliant car drivers [g] of the response metric.
    tolerance_sigma : float
        Log-standard deviation of the tolerance [-].
    non_compliant_share : float
        Share of drivers with a much higher tolerance [-], in [0, 1].
    non_compliant_factor : float
        Tolerance multiplier of non-compliant drivers [-].
    class_tolerance_factors : dict
        Tolerance multiplier per ride class [-] (a :data:`RIDE_CLASSES` name); classes not
        listed use 1. Professional drivers (bus drivers protecting standing passengers, truck
        drivers their loads) differ from what their seats alone give.
    emergency_urgency_factor : float
        Tolerance multiplier of emergency vehicles on call [-].
    length_exponent : float
        gamma [-]: the tolerance on a hump of length L is scaled by (L / L_ref)^gamma.
    reference_length_m : float
        L_ref [m] of the length scaling.
    decel_median_ms2, decel_sigma : float
        Comfortable braking rate ahead of a hump [m/s^2], lognormal median and log-sd [-].
    accel_median_ms2, accel_sigma : float
        Re-acceleration rate after a hump [m/s^2], lognormal median and log-sd [-].
    anticipation_m : float or None
        Drivers start braking at most this far ahead of a hump [m] (harder than their
        comfortable rate if they must); None: no limit but the sight distance.
    """

    response_metric: str = DEFAULT_RESPONSE_METRIC
    tolerance_median_g: float = 0.221
    tolerance_sigma: float = 0.2
    non_compliant_share: float = 0.05
    non_compliant_factor: float = 2.5
    class_tolerance_factors: dict = field(default_factory=dict)
    emergency_urgency_factor: float = 3.107
    length_exponent: float = 0.0
    reference_length_m: float = 3.7
    decel_median_ms2: float = 1.3
    decel_sigma: float = 0.3
    accel_median_ms2: float = 1.0
    accel_sigma: float = 0.3
    anticipation_m: float | None = None
    preset: str = "guideline-anchors"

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
            elif f.name == "preset":
                continue
            elif f.name == "anticipation_m" and value is None:
                continue
            elif f.name == "non_compliant_share":
                check_number(f.name, value)
                if not 0.0 <= value <= 1.0:
                    raise ValueError(f"driver model: {f.name} must be in [0, 1], got {value!r}")
            elif f.name == "length_exponent":
                check_number(f.name, value)
                if not -2.0 <= value <= 2.0:
                    raise ValueError(f"driver model: {f.name} must be in [-2, 2], got {value!r}")
            else:
                check_number(f.name, value)
                if value <= 0:
                    raise ValueError(f"driver model: {f.name} must be positive, got {value!r}")

    # -- parameters ---------------------------------------------------------------------

    def class_factor(self, ride_class: str) -> float:
        """Tolerance multiplier [-] of ``ride_class`` (a :data:`RIDE_CLASSES` name)."""
        _check_ride_class(ride_class)
        return float(self.class_tolerance_factors.get(ride_class, 1.0))

    def design_factor(self, profile: Profile) -> float:
        """Tolerance multiplier [-] on ``profile``: (L / L_ref)^gamma."""
        return (profile.length_m / self.reference_length_m) ** self.length_exponent

    def to_dict(self) -> dict:
        """All parameters as plain values (a new dict; nested dict copied); ``model`` is the
        preset this model was made from."""
        out = {"model": self.preset}
        out |= {f.name: getattr(self, f.name) for f in fields(self) if f.name != "preset"}
        out["class_tolerance_factors"] = dict(self.class_tolerance_factors)
        return out

    def replace(self, **changes) -> ToleranceModel:
        """This model with ``changes`` to its parameters (checked as in :meth:`from_dict`)."""
        values = self.to_dict() | changes
        values.pop("model")
        return ToleranceModel.from_dict(values, preset=self.preset)

    @classmethod
    def from_dict(cls, values: dict, preset: str = "guideline-anchors") -> ToleranceModel:
        """The model of ``preset`` (:data:`TOLERANCE_MODEL_PARAMETERS`) with the parameters
        in ``values`` replaced.

        Raises ValueError naming the field and value for an unknown key, a non-numeric or
        non-positive value, or a share outside [0, 1]. ``class_tolerance_factors`` replaces
        the preset's per-class factors as a whole (omit a class to give it factor 1).
        """
        known = {f.name for f in fields(cls)} - {"preset"}
        for key in values:
            if key not in known:
                raise ValueError(
                    f"driver model: unknown parameter {key!r}; known: {', '.join(sorted(known))}"
                )
        given = dict(TOLERANCE_MODEL_PARAMETERS.get(preset, {})) | dict(values)
        if "class_tolerance_factors" in given:
            _check_class_factors(given["class_tolerance_factors"])
            given["class_tolerance_factors"] = {
                k: float(v) for k, v in given["class_tolerance_factors"].items()
            }
        return cls(**given, preset=preset)

    # -- the population -----------------------------------------------------------------

    def draw(self, rng, n, ride_class="passenger", emergency=False) -> Drivers:
        """Draw ``n`` drivers of ``ride_class``; deterministic given ``rng``'s state.

        Tolerance A = median * class factor * exp(sigma Z), times ``non_compliant_factor`` for
        the non-compliant share, or times ``emergency_urgency_factor`` for every emergency
        driver (a crew on call is not counted as non-compliant). Rates are lognormal and
        independent of the tolerance (no data on their correlation).
        """
        if n < 0:
            raise ValueError(f"n must be a non-negative number of drivers, got {n!r}")
        base = self.tolerance_median_g * self.class_factor(ride_class)
        u = rng.random(n)
        z = rng.standard_normal((3, n))
        tolerance = base * np.exp(self.tolerance_sigma * z[0])
        if emergency:
            non_compliant = np.zeros(n, dtype=bool)
            tolerance = tolerance * self.emergency_urgency_factor
        else:
            non_compliant = u < self.non_compliant_share
            tolerance = np.where(non_compliant, tolerance * self.non_compliant_factor, tolerance)
        return Drivers(
            tolerance_g=tolerance,
            decel_ms2=self.decel_median_ms2 * np.exp(self.decel_sigma * z[1]),
            accel_ms2=self.accel_median_ms2 * np.exp(self.accel_sigma * z[2]),
            non_compliant=non_compliant,
            ride_class=ride_class,
            emergency=emergency,
        )

    def envelope(self, profile: Profile, vehicle: VehicleModel):
        """The :class:`~humpsim.drivers.envelope.Envelope` of this model's metric on the
        default grid (the cached table itself: the metric and grid are checked already, and
        the controller asks once per driver and design)."""
        return cached_envelope(profile, vehicle, DEFAULT_SPEED_GRID_KMH, self.response_metric)

    def speed_for_tolerance_kmh(self, profile: Profile, vehicle: VehicleModel, tolerance_g):
        """Largest speed [km/h] a tolerance [g] (before the design factor) allows on
        ``profile``. Vectorised."""
        scaled = np.asarray(tolerance_g, dtype=float) * self.design_factor(profile)
        return self.envelope(profile, vehicle).max_speed_kmh(scaled)

    def crossing_speed_kmh(self, profile, vehicle, drivers: Drivers) -> np.ndarray:
        return self.speed_for_tolerance_kmh(profile, vehicle, drivers.tolerance_g)

    def median_crossing_speed_kmh(self, profile, vehicle, ride_class="passenger") -> float:
        tolerance = self.tolerance_median_g * self.class_factor(ride_class)
        return float(self.speed_for_tolerance_kmh(profile, vehicle, tolerance))

    def exceedance_share(
        self,
        profile,
        vehicle,
        speed_kmh,
        speed_limit_kmh=50.0,
        speed_factor_sd=0.1,
        ride_class="passenger",
        emergency=False,
    ) -> np.ndarray:
        """P(v > x) = P(desired > x) P(A (L/L_ref)^gamma > E(x)), A the mixture of compliant
        and non-compliant (or emergency) lognormal tolerances; SUMO's truncation of the speed
        factor (0.2-2) is ignored. Vectorised over ``speed_kmh``."""
        # The normal's survival function as scipy.stats.norm.sf computes it (ndtr(-z)), from
        # scipy.special: a run's terminal summary calls this, and scipy.stats takes 0.3-0.5 s
        # of CPU to import.
        from scipy.special import ndtr

        envelope = self.envelope(profile, vehicle)
        base = self.tolerance_median_g * self.class_factor(ride_class) * self.design_factor(profile)
        if emergency:
            groups = ((1.0, base * self.emergency_urgency_factor),)
        else:
            p = self.non_compliant_share
            groups = ((1.0 - p, base), (p, base * self.non_compliant_factor))
        x = np.asarray(speed_kmh, dtype=float)
        log_e = np.log(envelope.at(x))
        tolerant = sum(w * ndtr(-(log_e - math.log(m)) / self.tolerance_sigma) for w, m in groups)
        v = envelope.speeds_kmh
        tolerant = np.where(x < v[0], 1.0, np.where(x >= v[-1], 0.0, tolerant))
        return tolerant * ndtr(-(x - speed_limit_kmh) / (speed_limit_kmh * speed_factor_sd))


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
        check_number(f"class_tolerance_factors[{ride_class!r}]", value)
        if value <= 0:
            raise ValueError(
                f"driver model: class_tolerance_factors[{ride_class!r}] must be "
                f"positive, got {value!r}"
            )


TOLERANCE_MODEL_PARAMETERS: dict[str, dict] = {
    # Written by hand from `python -m humpsim.drivers.calibration` (docs/driver-calibration.md
    # shows the fit these values come from; a test checks they agree with it).
    "field": {
        "response_metric": "peak_accel_g",
        "tolerance_median_g": 0.2889,
        "tolerance_sigma": 0.2,
        "non_compliant_share": 0.05,
        "non_compliant_factor": 2.5,
        "class_tolerance_factors": {"van": 1.6981, "bus": 1.42532, "heavy-truck": 2.6199},
        "emergency_urgency_factor": 4.157,
        "length_exponent": 0.8448,
        "decel_median_ms2": 0.5987,
        "accel_median_ms2": 0.4606,
        "anticipation_m": 30.0,
    },
    "guideline-anchors": {},
}
"""Named parameter sets of the tolerance model, as changes to :class:`ToleranceModel`'s own
defaults. ``field``: fitted to the measured field observations (docs/driver-calibration.md);
``guideline-anchors``: the class defaults, the earlier fit to six anchors, five of them design
guidelines (kept for comparison)."""

TOLERANCE_MODEL_SOURCES = {
    "tolerance_median_g": "fitted to the field observations (docs/driver-calibration.md)",
    "tolerance_sigma": "fitted to the field observations' spread V85/V50 where both were "
    "measured (docs/driver-calibration.md)",
    "non_compliant_share": "assumption bounded by the Danish Road Directorate's 1999 survey "
    "(about 15 % cross faster than the design speed ~ V85): a third of those 15 %",
    "non_compliant_factor": "assumption: 2.5 times the tolerance puts ordinary humps below "
    "their tolerance up to the speed limit; harsher bumps still slow them",
    "response_metric": "chosen by leave-one-study-out cross-validation over the field "
    "observations (docs/driver-calibration.md)",
    "class_tolerance_factors": "fitted to the field observations of each class "
    "(docs/driver-calibration.md)",
    "emergency_urgency_factor": "fitted: the fire engine's median crew on call crosses "
    "Portland's 14-foot hump at the Fire Bureau's maximum comfortable 20 mph (Batson, "
    "ITE 2004)",
    "length_exponent": "chosen by cross-validation over the field observations "
    "(docs/driver-calibration.md)",
    "reference_length_m": "the standard 3.7 m (12 ft) round-top hump",
    "decel_median_ms2": "field speed profiles at humps (docs/driver-calibration.md)",
    "decel_sigma": "assumption: driver-to-driver spread of about 30 %",
    "accel_median_ms2": "field speed profiles at humps (docs/driver-calibration.md)",
    "accel_sigma": "assumption: driver-to-driver spread of about 30 %",
    "anticipation_m": "field speed profiles at humps: where drivers begin to slow "
    "(docs/driver-calibration.md)",
}
"""Source or assumption of each :class:`ToleranceModel` parameter."""


for _preset in TOLERANCE_MODEL_PARAMETERS:
    register_model(
        _preset, lambda overrides, _p=_preset: ToleranceModel.from_dict(overrides, preset=_p)
    )
