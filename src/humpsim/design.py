"""Design tools: inverse design, speed discrimination and curvature-continuous optimisation.

The seed paper's practical message is a design rule: how long must a hump of a given height be
(or how high may a hump of a given length be) for a target speed and a comfort limit, and what
shape should it have [1]. This module answers both with the vehicle models of
:mod:`humpsim.vehicles` at constant speed (what the rated occupants feel: a car's driver's
seat, a bus's passengers; the paper's quarter car on request), and predicts what drivers do
with the result through the driver-response model of :mod:`humpsim.drivers`.

Inverse design (:func:`minimum_length_m`, :func:`maximum_height_m`, :func:`inverse_design`). A
design meets the limit when the peak |acceleration| at the rated occupants in a constant-speed
crossing at the target speed V is at most the limit A [g]. Peak acceleration is not monotone in
length for short humps (under about 2 m the suspension filters the hump and the peak falls
again: BRRC; Weber and Braaksma 2000), so the *minimum length* is the shortest L from which
every longer hump in the search range meets the limit: peaks are tabulated on a grid of lengths
(:data:`LENGTH_SEARCH_M`, every :data:`LENGTH_GRID_STEP_M`), the longest grid length above the
limit brackets the answer with its neighbour, and Brent's method finds it. The *maximum height*
assumes the peak grows with height (it is proportional to it for every family whose shape scales
with h, i.e. all but the circular arc, whose radius changes with h) and solves by Brent's method
in :data:`HEIGHT_SEARCH_M`.

Speed discrimination (:func:`speed_discrimination`). A hump must be comfortable when obeyed
and uncomfortable when not: peak acceleration [g], VDV [m/s^1.75] and peak jerk [m/s^3] at V
and at V + :data:`DISCRIMINATION_STEPS_KMH`.

Optimisation (:func:`optimise_shape`). The ``c2-spline`` family
(:class:`humpsim.profiles.C2Spline`: symmetric, z = z' = z'' = 0 at both ends, fixed h and L,
n offsets y_i = z/h) is searched for the shape minimising

    J = max over ride classes k of max(w_a a_k(V) / a_k^P(V), w_j j_k(V) / j_k^P(V))

where a, j are the peak acceleration and peak jerk at the rated occupants at the design speed V
and P is the seed paper's parabola of equal h and L: J is the largest fraction of the parabola's
acceleration or jerk left in any class (a weighted Chebyshev scalarisation: both are cut,
neither is traded away for the other). Subject to: a_k(V + dV) >= a_k^R(V + dV) for every step
dV in :data:`DISCRIMINATION_STEPS_KMH` and every class k (or the ``deterrence_classes`` of
:class:`Objective`), with R a reference design of equal size (the sinusoidal hump by default),
so the optimised hump is at least as uncomfortable as R when drivers do not slow down; and z' >=
0 on the rising half (the crest is the top). Search: a seeded differential evolution
(deterministic), polished by SLSQP on the epigraph of J from its best point.

Units: lengths and heights in m, speeds in km/h where the name says ``_kmh`` (m/s inside the
solver), accelerations in g where the name says ``_g``.

References
----------
.. [1] A. N. Mazumder, "Curvature-Continuous Parabolic Speed Breakers: Vehicle Response and
   Design Implications", IJERT 15(03), 2026, doi:10.5281/zenodo.18910673 (sections 5-7:
   Table 2, the 4.5-5 m statement, C2 profiles).
.. [2] Belgian Road Research Centre (BRRC/CRR), "The comfort and effectiveness of road humps"
   (0.5 g limit; short humps filtered at speed).
.. [3] R. Storn, K. Price, "Differential Evolution - A Simple and Efficient Heuristic for
   Global Optimization over Continuous Spaces", J. Global Optim. 11, 341-359, 1997,
   doi:10.1023/A:1008202821328 (scipy.optimize.differential_evolution).
.. [4] D. Kraft, "A software package for sequential quadratic programming", DFVLR-FB 88-28,
   1988 (SLSQP, scipy.optimize.minimize).
"""

from __future__ import annotations

import math
import sys
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
import scipy.optimize
from numpy.typing import ArrayLike

from . import ride
from ._generated import replace_generated_block
from .comfort import STANDARD_GRAVITY_MS2, THRESHOLDS
from .drivers import CALIBRATION_STREET, DriverModel, crossing_speed_percentile_kmh
from .profiles import C2Spline, Profile, make_profile
from .vehicles import VehicleModel, get_vehicle

_KMH_PER_MS = 3.6

DISCRIMINATION_STEPS_KMH = (10.0, 20.0)
"""Speeds above the design speed [km/h] at which discomfort is compared (V + 10, V + 20)."""

LENGTH_SEARCH_M = (1.0, 20.0)
"""Range of hump lengths [m] searched for the minimum length: from a short hump (below it,
a bump the suspension filters) to a long speed table."""

LENGTH_GRID_STEP_M = 0.1
"""Grid step [m] of the length search: well under the shortest oscillation of peak
acceleration with length (wheel hop, 9 Hz: about 0.6 m of hump at 20 km/h)."""

HEIGHT_SEARCH_M = (0.01, 0.30)
"""Range of hump heights [m] searched for the maximum height."""

RIDE_CLASSES = ("passenger", "bus")
"""Default ride classes: the car and the bus (presets of :data:`humpsim.vehicles.RIDE_CLASSES`)."""

V85_CLASSES = {"cars": "passenger", "buses": "bus"}
"""Populations whose V85 is predicted, by their ride class (preset and driver-model class)."""

DEFAULT_PLATEAU_M = 2.0
"""Plateau of the flat-top families in the design tables [m]: FlatTop's default, the order of
the CROW 50 km/h hump's 2.4 m plateau."""

FILLET_FRACTION = 0.25
"""Fillet of the parabolic-filleted family as a fraction of its length [-]: the profile's
default 1 m on the paper's 4 m hump, kept in proportion as the length changes."""


@dataclass(frozen=True)
class DesignFamily:
    """A profile family for design: a :data:`humpsim.profiles.PROFILES` name with fixed
    options and options proportional to the length (``length_fractions``, [-])."""

    label: str
    profile: str
    options: dict = field(default_factory=dict)
    length_fractions: dict = field(default_factory=dict)

    def build(self, height_m, length_m) -> Profile:
        """The family's hump of ``height_m`` [m] and ``length_m`` [m]."""
        scaled = {k: f * length_m for k, f in self.length_fractions.items()}
        return make_profile(self.profile, height_m, length_m, **self.options, **scaled)

    def describe(self) -> str:
        """The family and its options, e.g. ``flat-top (plateau_m=2.0, ramp_shape=straight)``."""
        parts = [f"{k}={v}" for k, v in self.options.items()]
        parts += [f"{k}={f:g} L" for k, f in self.length_fractions.items()]
        return f"{self.profile} ({', '.join(parts)})" if parts else self.profile


def design_families(
    plateau_m: float = DEFAULT_PLATEAU_M, shape: str | None = None
) -> tuple[DesignFamily, ...]:
    """The families of the design tables: every analytic profile, flat-top with both ramp
    shapes on a ``plateau_m`` [m] plateau, and the optimised ``c2-spline`` with ``shape``
    (default: C2Spline's default, the shape optimised for 0.10 m x 4 m at 30 km/h)."""
    spline = {} if shape is None else {"shape": shape}
    make_profile("c2-spline", 0.1, 4.0, **spline)  # a bad shape is bad at any size: say so now
    return (
        DesignFamily("parabolic", "parabolic"),
        DesignFamily("circular", "circular"),
        DesignFamily("sinusoidal", "sinusoidal"),
        DesignFamily(
            "flat-top straight", "flat-top", {"plateau_m": plateau_m, "ramp_shape": "straight"}
        ),
        DesignFamily(
            "flat-top sinusoidal", "flat-top", {"plateau_m": plateau_m, "ramp_shape": "sinusoidal"}
        ),
        DesignFamily("c2-polynomial", "c2-polynomial"),
        DesignFamily(
            "parabolic-filleted",
            "parabolic-filleted",
            length_fractions={"fillet_m": FILLET_FRACTION},
        ),
        DesignFamily("c2-spline", "c2-spline", spline),
    )


def _vehicle(vehicle: str | VehicleModel) -> VehicleModel:
    """A vehicle model: ``vehicle`` itself, or the preset of a ride class name."""
    return get_vehicle(vehicle) if isinstance(vehicle, str) else vehicle


def _vehicles(vehicles) -> list:
    """Vehicle models of ``vehicles``: a ride class name, a model, or a sequence of them."""
    cars = [_vehicle(v) for v in ([vehicles] if isinstance(vehicles, str) else vehicles)]
    if not cars:
        raise ValueError("give at least one ride class")
    return cars


def _check_model(model):
    if model not in MODELS:
        raise ValueError(f"model must be one of {', '.join(MODELS)}, got {model!r}")


def _check_positive(**values):
    for name, value in values.items():
        if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
            raise ValueError(f"{name} must be a positive number, got {value!r}")


def crossings_at_speed(
    profiles: Sequence[Profile],
    vehicle: str | VehicleModel,
    speed_kmh: float,
    dt_s: float = ride.DEFAULT_DT_S,
) -> ride.RideResult:
    """Constant-speed crossings of several ``profiles`` at one ``speed_kmh`` [km/h] in one
    batched solver call: :func:`humpsim.ride.constant_speed`'s sampling, batched over
    profiles instead of speeds. Metrics as in :class:`humpsim.ride.RideResult`."""
    v_ms = float(speed_kmh) / _KMH_PER_MS
    vehicle = _vehicle(vehicle)
    offsets_m = vehicle.state_space().axle_offsets_m
    n_exit = [int(np.ceil((p.length_m + offsets_m.max()) / (v_ms * dt_s))) for p in profiles]
    rows = [
        ride.axle_road(p, v_ms * dt_s * np.arange(n + 1), offsets_m)
        for p, n in zip(profiles, n_exit)
    ]
    return ride.evaluate_road_input(vehicle, rows, n_exit, dt_s)


def peak_accel_g(profile: Profile, vehicle: str | VehicleModel, speed_kmh: float) -> float:
    """Peak |acceleration| [g] at the rated occupants of ``vehicle`` (a car's driver's seat)
    in one constant-speed crossing at ``speed_kmh`` [km/h]."""
    return float(
        ride.constant_speed(profile, _vehicle(vehicle), float(speed_kmh) / _KMH_PER_MS)[
            "rated_peak_accel_g"
        ][0]
    )


MODELS = ("vehicle", "rigid")
"""Ride models of the sizing functions: the vehicle model given (its rated occupants), or
the rigid follower (the body follows the road: peak |a| = max |z''| V^2,
:func:`humpsim.ride.rigid_peaks`, the paper's kinematic formula)."""


def _peak_g(profile, vehicle, speed_kmh, model):
    if model == "rigid":
        return float(ride.rigid_peaks(profile, speed_kmh / _KMH_PER_MS)[0]) / STANDARD_GRAVITY_MS2
    return peak_accel_g(profile, vehicle, speed_kmh)


@dataclass(frozen=True)
class Sizing:
    """Result of :func:`minimum_length_m` or :func:`maximum_height_m`.

    ``value_m`` [m] is the length or height found (None when outside the search range);
    ``status`` one of "ok", "shortest searched" (every length in the range meets the limit:
    the minimum is at most the range's start), "longer than searched", "lower than searched",
    "higher than searched", "not buildable" (e.g. a flat-top shorter than its plateau);
    ``note`` says more (e.g. that shorter, suspension-filtered humps also pass).
    """

    value_m: float | None
    status: str
    note: str = ""


def minimum_length_m(
    family: DesignFamily,
    height_m: float,
    speed_kmh: float,
    limit_g: float,
    vehicle: str | VehicleModel,
    search_m: tuple[float, float] = LENGTH_SEARCH_M,
    step_m: float = LENGTH_GRID_STEP_M,
    model: str = "vehicle",
) -> Sizing:
    """Shortest length [m] of ``family`` at ``height_m`` [m] from which every longer hump keeps
    the peak acceleration at the rated occupants at ``speed_kmh`` [km/h] at or under
    ``limit_g`` [g].

    ``model``: one of :data:`MODELS` (``vehicle`` is unused by the rigid follower). Grid
    bracketing then Brent's method (module docstring), lengths in ``search_m`` every
    ``step_m``; Brent stops within 1e-5 m.
    """
    _check_positive(height_m=height_m, speed_kmh=speed_kmh, limit_g=limit_g)
    _check_model(model)
    # Rounded so that grid lengths are the decimal ones (2.0, not 2.0000000000000004: a
    # flat-top on a 2 m plateau must not get ramps of 1e-16 m)
    grid = np.round(np.arange(search_m[0], search_m[1] + step_m / 2, step_m), 9)
    built, reason = [], ""
    for length in grid:
        try:
            built.append(family.build(height_m, float(length)))
        except ValueError as error:  # too short for the family (a plateau)
            reason = str(error)
    if not built:
        return Sizing(
            None,
            "not buildable",
            f"no {family.label} hump of {height_m} m height "
            f"in {search_m[0]}-{search_m[1]} m: {reason}",
        )
    lengths = np.array([p.length_m for p in built])

    def peaks(profiles):
        if model == "rigid":
            return np.array([_peak_g(p, vehicle, speed_kmh, model) for p in profiles])
        return crossings_at_speed(profiles, vehicle, speed_kmh)["rated_peak_accel_g"]

    over = peaks(built) > limit_g
    if over[-1]:
        return Sizing(
            None,
            "longer than searched",
            f"{built[-1].describe()} still exceeds {limit_g} g at {speed_kmh} km/h",
        )
    if not over.any():
        return Sizing(
            float(lengths[0]),
            "shortest searched",
            f"every length from {lengths[0]:.1f} m meets the limit",
        )
    k = int(np.flatnonzero(over)[-1])
    length = scipy.optimize.brentq(
        lambda L: peaks([family.build(height_m, L)])[0] - limit_g,
        lengths[k],
        lengths[k + 1],
        xtol=1e-5,
    )
    note = ""
    if not over[0]:
        shorter = lengths[:k][~over[:k]]
        note = (
            f"shorter humps also pass ({shorter[0]:.1f}-{shorter[-1]:.1f} m on the grid): "
            "the suspension filters them"
        )
    return Sizing(float(length), "ok", note)


def maximum_height_m(
    family: DesignFamily,
    length_m: float,
    speed_kmh: float,
    limit_g: float,
    vehicle: str | VehicleModel,
    search_m: tuple[float, float] = HEIGHT_SEARCH_M,
    model: str = "vehicle",
) -> Sizing:
    """Largest height [m] of ``family`` at ``length_m`` [m] whose peak acceleration at the
    rated occupants at ``speed_kmh`` [km/h] is at most ``limit_g`` [g] (``model`` of
    :data:`MODELS`, the vehicle model ``vehicle`` by default).

    Peak acceleration is taken to grow with height (module docstring); Brent's method in
    ``search_m``, stopping within 1e-7 m.
    """
    _check_positive(length_m=length_m, speed_kmh=speed_kmh, limit_g=limit_g)
    _check_model(model)

    def excess(h):
        return _peak_g(family.build(h, length_m), vehicle, speed_kmh, model) - limit_g

    try:
        low, high = excess(search_m[0]), excess(search_m[1])
    except ValueError as error:
        return Sizing(None, "not buildable", str(error))
    if low > 0:
        return Sizing(
            None,
            "lower than searched",
            f"even {search_m[0]} m exceeds {limit_g} g at {speed_kmh} km/h",
        )
    if high <= 0:
        return Sizing(None, "higher than searched", f"{search_m[1]} m still meets the limit")
    return Sizing(float(scipy.optimize.brentq(excess, *search_m, xtol=1e-7)), "ok")


@dataclass(frozen=True)
class Discrimination:
    """Discomfort of one design at the design speed and above (:func:`speed_discrimination`).

    Arrays over ``speeds_kmh`` [km/h] (V, then V + each step): ``peak_accel_g`` [g],
    ``vdv_ms175`` [m/s^1.75] (ISO 2631 VDV of the crossing), ``peak_jerk_ms3`` [m/s^3].
    """

    speeds_kmh: np.ndarray
    peak_accel_g: np.ndarray
    vdv_ms175: np.ndarray
    peak_jerk_ms3: np.ndarray

    def record(self, steps_kmh=DISCRIMINATION_STEPS_KMH) -> dict:
        """Flat dict: ``peak_accel_g`` at V, ``peak_accel_g_plus10`` at V + 10, and so on."""
        out = {}
        suffixes = [""] + [f"_plus{s:g}" for s in steps_kmh]
        for name in ("peak_accel_g", "vdv_ms175", "peak_jerk_ms3"):
            for suffix, value in zip(suffixes, getattr(self, name)):
                out[f"{name}{suffix}"] = float(value)
        return out


def speed_discrimination(
    profile: Profile,
    vehicle: str | VehicleModel,
    design_speed_kmh: float,
    steps_kmh: ArrayLike = DISCRIMINATION_STEPS_KMH,
) -> Discrimination:
    """Peak acceleration [g], VDV [m/s^1.75] and peak jerk [m/s^3] of ``profile`` at
    ``design_speed_kmh`` [km/h] and at that speed plus each of ``steps_kmh`` [km/h]: the
    rated occupants of ``vehicle`` at constant speed, one batched solver call."""
    speeds = float(design_speed_kmh) + np.concatenate([[0.0], np.asarray(steps_kmh, float)])
    result = ride.constant_speed(profile, _vehicle(vehicle), speeds / _KMH_PER_MS)
    return Discrimination(
        speeds,
        result["rated_peak_accel_g"],
        result["rated_vdv_ms175"],
        result["rated_peak_jerk_ms3"],
    )


def predicted_v85_kmh(profile: Profile, model: DriverModel | None = None) -> dict[str, float]:
    """V85 crossing speed [km/h] of cars and buses (:data:`V85_CLASSES`) over ``profile``:
    :func:`humpsim.drivers.crossing_speed_percentile_kmh`, the default driver model unless
    ``model`` is given, desired speeds of the calibration corridor (50 km/h
    limit, speed factor sd 0.1)."""
    return {
        population: crossing_speed_percentile_kmh(
            profile, ride_class, 85.0, model=model, **CALIBRATION_STREET
        )
        for population, ride_class in V85_CLASSES.items()
    }


@dataclass(frozen=True)
class Design:
    """One row of :func:`inverse_design`: a family sized for one ride class.

    ``solved_for`` is "length_m" or "height_m"; ``sizing`` the :class:`Sizing`; ``profile``
    the sized hump (None if none was found), with its ``discrimination`` (for the class it
    was sized for) and ``v85_kmh`` ({"cars": .., "buses": ..} [km/h]).
    """

    family: DesignFamily
    ride_class: str
    target_speed_kmh: float
    limit_g: float
    solved_for: str
    sizing: Sizing
    profile: Profile | None
    discrimination: Discrimination | None
    v85_kmh: dict | None

    def record(self) -> dict:
        """A flat dict for tables and JSON."""
        out = {
            "family": self.family.label,
            "ride_class": self.ride_class,
            "target_speed_kmh": self.target_speed_kmh,
            "limit_g": self.limit_g,
            "solved_for": self.solved_for,
            "height_m": self.profile.height_m if self.profile else None,
            "length_m": self.profile.length_m if self.profile else None,
            "status": self.sizing.status,
            "note": self.sizing.note,
            "design": self.profile.describe() if self.profile else None,
            "profile": self.family.profile,
            "options": self.profile.options() if self.profile else None,
            "continuity": f"C{self.profile.continuity}" if self.profile else None,
        }
        if self.discrimination is not None:
            out |= self.discrimination.record()
            out["accel_rise_plus10"] = out["peak_accel_g_plus10"] / out["peak_accel_g"]
            out["accel_rise_plus20"] = out["peak_accel_g_plus20"] / out["peak_accel_g"]
        if self.v85_kmh is not None:
            out |= {f"v85_{population}_kmh": v for population, v in self.v85_kmh.items()}
        return out


def inverse_design(
    target_speed_kmh: float,
    limit_g: float,
    height_m: float | None = None,
    length_m: float | None = None,
    vehicles: str | VehicleModel | Sequence[str | VehicleModel] = RIDE_CLASSES,
    families: Sequence[DesignFamily] | None = None,
    driver_model: DriverModel | None = None,
    v85: bool = True,
) -> list[Design]:
    """Size every family for every ride class: the minimum length at ``height_m`` [m] or the
    maximum height at ``length_m`` [m] (exactly one of them) that keeps the peak
    acceleration at ``target_speed_kmh`` [km/h] at or under ``limit_g`` [g]; then each sized
    hump's speed discrimination and (``v85``) the V85 of cars and buses over it.

    ``vehicles``: ride-class names of :data:`humpsim.vehicles.RIDE_CLASSES`; ``families``:
    :class:`DesignFamily` tuple (default :func:`design_families`). Raises ValueError on
    non-positive inputs, both or neither of height and length, or an unknown class.
    """
    _check_positive(target_speed_kmh=target_speed_kmh, limit_g=limit_g)
    if (height_m is None) == (length_m is None):
        raise ValueError(
            "give exactly one of height_m (to find the minimum length) and "
            "length_m (to find the maximum height)"
        )
    _check_positive(**({"height_m": height_m} if length_m is None else {"length_m": length_m}))
    cars = _vehicles(vehicles)
    designs = []
    for family in families or design_families():
        for car in cars:
            if length_m is None:
                sizing = minimum_length_m(family, height_m, target_speed_kmh, limit_g, car)
                size = (height_m, sizing.value_m)
            else:
                sizing = maximum_height_m(family, length_m, target_speed_kmh, limit_g, car)
                size = (sizing.value_m, length_m)
            profile = family.build(*size) if sizing.value_m is not None else None
            designs.append(
                Design(
                    family,
                    car.name,
                    float(target_speed_kmh),
                    float(limit_g),
                    "length_m" if length_m is None else "height_m",
                    sizing,
                    profile,
                    speed_discrimination(profile, car, target_speed_kmh) if profile else None,
                    predicted_v85_kmh(profile, driver_model) if (profile and v85) else None,
                )
            )
    return designs


def designs_to_pandas(designs: Iterable[Design]) -> pd.DataFrame:
    """One row per :class:`Design` (:meth:`Design.record`)."""
    return pd.DataFrame([d.record() for d in designs])


def design_table(
    heights_m: Iterable[float],
    speeds_kmh: Iterable[float],
    limit_g: float,
    vehicles: str | VehicleModel | Sequence[str | VehicleModel] = RIDE_CLASSES,
    families: Sequence[DesignFamily] | None = None,
) -> pd.DataFrame:
    """Minimum lengths [m] over heights [m] x design speeds [km/h] at ``limit_g`` [g]:
    columns ride_class, family, height_m, speed_kmh, length_m, status."""
    rows = []
    for car in _vehicles(vehicles):
        for family in families or design_families():
            for h in heights_m:
                for v in speeds_kmh:
                    sizing = minimum_length_m(family, h, v, limit_g, car)
                    rows.append(
                        {
                            "ride_class": car.name,
                            "family": family.label,
                            "height_m": h,
                            "speed_kmh": v,
                            "length_m": sizing.value_m,
                            "status": sizing.status,
                        }
                    )
    return pd.DataFrame(rows)


# --- the seed paper's design statements ---------------------------------------------------


def rigid_minimum_length_parabola_m(
    height_m: ArrayLike, speed_kmh: ArrayLike, limit_g: ArrayLike
) -> np.ndarray:
    """The paper's kinematic rule solved for length: 8 h V^2 / L^2 = A gives
    L = V sqrt(8 h / A) [m], with V [m/s] and A [m/s^2] (section 5.1 of [1]). Vectorised."""
    v = np.asarray(speed_kmh, dtype=float) / _KMH_PER_MS
    return v * np.sqrt(
        8
        * np.asarray(height_m, dtype=float)
        / (np.asarray(limit_g, dtype=float) * STANDARD_GRAVITY_MS2)
    )


PAPER_STATEMENTS = (
    # (where, what it says, quantity, (h [m], L [m], V [km/h]) or ratio, the paper's range)
    (
        "section 7",
        "a 100 mm hump should be at least approximately 4.5-5 m long at 30 km/h to "
        "keep peak acceleration near or below 0.5 g",
        "minimum length [m]",
        ("length", 0.10, None, 30),
        (4.5, 5.0),
    ),
    (
        "Table 2 discussion",
        "keeping a < 0.5 g at 30 km/h might require L = 4.5 m",
        "peak acceleration [g]",
        ("accel", 0.10, 4.5, 30),
        (0.0, 0.5),
    ),
    (
        "Table 2 discussion",
        "at h = 0.10 m and 20 km/h a 3 m hump already hits nearly 0.6 g",
        "peak acceleration [g]",
        ("accel", 0.10, 3.0, 20),
        (0.6, 0.6),
    ),
    (
        "Table 2 discussion",
        "at h = 0.10 m and 20 km/h a 5 m hump is safer (~0.37 g)",
        "peak acceleration [g]",
        ("accel", 0.10, 5.0, 20),
        (0.37, 0.37),
    ),
    (
        "abstract",
        "at 40 km/h a 0.10 m x 3 m hump gives about 1.3 g under a rigid-body model",
        "peak acceleration [g]",
        ("accel", 0.10, 3.0, 40),
        (1.3, 1.3),
    ),
    (
        "abstract",
        "increasing the length to 5 m reduces it to about 0.37 g (40 km/h)",
        "peak acceleration [g]",
        ("accel", 0.10, 5.0, 40),
        (0.37, 0.37),
    ),
    (
        "section 5.1",
        "the rigid formula gives 0.44 g for 0.10 m x 4 m at 20 km/h",
        "peak acceleration [g]",
        ("accel", 0.10, 4.0, 20),
        (0.44, 0.44),
    ),
    (
        "Table 1 discussion",
        "peak acceleration grows with V^2: it nearly quadruples from 20 to 40 km/h (0.10 m x 4 m)",
        "a(40 km/h) / a(20 km/h) [-]",
        ("ratio", 0.10, 4.0, (20, 40)),
        (4.0, 4.0),
    ),
    (
        "section 2",
        "US humps: 75-100 mm high, 3.6 m (12 ft) long for 20-25 mph; 0.5 g tolerable",
        "maximum height at 0.5 g, 20 mph [m]",
        ("height", None, 3.6, 32.2),
        (0.075, 0.100),
    ),
    (
        "section 2",
        "US humps: 75-100 mm high, 3.6 m (12 ft) long for 20-25 mph; 0.5 g tolerable",
        "maximum height at 0.5 g, 25 mph [m]",
        ("height", None, 3.6, 40.2),
        (0.075, 0.100),
    ),
)
"""The seed paper's design statements [1] as computable claims, for :func:`paper_design_checks`.
Each names the paper's parabola (h, L, V) and the range it claims (a single number: "about")."""

PAPER_CHECK_TOLERANCE = 0.05
"""A model agrees with a statement when it lands within 5 % of the claimed range [-] (the
paper's "about", and humpsim's 3 % agreement with the paper's own tables)."""


def paper_design_checks() -> pd.DataFrame:
    """The seed paper's design statements (:data:`PAPER_STATEMENTS`) recomputed with its
    parabola at constant speed, by the rigid follower (the paper's kinematic formula), by the
    paper's quarter car, and at the occupant (the passenger half car's driver's seat, where
    the 0.5 g limit is measured).

    Columns: where, statement, quantity, paper_low, paper_high, rigid, quarter_car, occupant,
    verdict ("occupant agrees/higher/lower; quarter car ...; rigid ..." against the range
    widened by :data:`PAPER_CHECK_TOLERANCE`). The comfort limit of the sizing rows is 0.5 g.
    """
    cars = {
        "quarter_car": get_vehicle("passenger", "quarter-car"),
        "occupant": get_vehicle("passenger"),
    }
    parabola = DesignFamily("parabolic", "parabolic")

    def value(kind, h, L, V, model, car):
        if kind == "length":
            return minimum_length_m(parabola, h, V, 0.5, car, model=model).value_m
        if kind == "height":
            return maximum_height_m(parabola, L, V, 0.5, car, model=model).value_m
        if kind == "ratio":
            return value("accel", h, L, V[1], model, car) / value("accel", h, L, V[0], model, car)
        return _peak_g(parabola.build(h, L), car, V, model)

    def compare(x, low, high):
        if x > high * (1 + PAPER_CHECK_TOLERANCE):
            return "higher"
        return "lower" if x < low * (1 - PAPER_CHECK_TOLERANCE) else "agrees"

    rows = []
    for where, says, quantity, (kind, h, L, V), (low, high) in PAPER_STATEMENTS:
        rigid = value(kind, h, L, V, "rigid", cars["quarter_car"])
        models = {name: value(kind, h, L, V, "vehicle", car) for name, car in cars.items()}
        rows.append(
            {
                "where": where,
                "statement": says,
                "quantity": quantity,
                "paper_low": low,
                "paper_high": high,
                "rigid": rigid,
                **models,
                "verdict": f"occupant {compare(models['occupant'], low, high)}; "
                f"quarter car {compare(models['quarter_car'], low, high)}; "
                f"rigid {compare(rigid, low, high)}",
            }
        )
    return pd.DataFrame(rows)


# --- profile optimisation ----------------------------------------------------------------

REFERENCE_DESIGNS = ("sinusoidal", "parabolic")
"""Designs the optimised hump must match in discomfort above the design speed."""

_MARGIN = 1e-3  # deterrence imposed 0.1 % above the reference: rounding the offsets moves ~1e-4


@dataclass(frozen=True)
class Objective:
    """Settings of the optimisation objective and constraints (module docstring).

    ``accel_weight`` w_a and ``jerk_weight`` w_j [-]; ``steps_kmh`` the speeds above the
    design speed [km/h] where the discomfort of the ``deterrence_classes`` (None: every
    optimised class) must reach the ``reference`` design's.
    """

    accel_weight: float = 1.0
    jerk_weight: float = 1.0
    steps_kmh: tuple = DISCRIMINATION_STEPS_KMH
    reference: str = "sinusoidal"
    deterrence_classes: tuple | None = None

    def __post_init__(self):
        _check_positive(accel_weight=self.accel_weight, jerk_weight=self.jerk_weight)
        if self.reference not in REFERENCE_DESIGNS:
            raise ValueError(
                f"reference must be one of {', '.join(REFERENCE_DESIGNS)}, got {self.reference!r}"
            )
        if not self.steps_kmh or any(not (s > 0) for s in self.steps_kmh):
            raise ValueError(f"steps_kmh must be positive speeds, got {self.steps_kmh!r}")


def objective_terms(discrimination: dict, parabola: dict, objective: Objective) -> np.ndarray:
    """The weighted fractions [-] of the parabola's peak acceleration and peak jerk at the
    design speed, w_a a_k / a_k^P then w_j j_k / j_k^P for each ride class k.
    ``discrimination`` and ``parabola`` map ride class to :class:`Discrimination` (first
    speed: the design speed)."""
    accel = [
        objective.accel_weight * d.peak_accel_g[0] / parabola[k].peak_accel_g[0]
        for k, d in discrimination.items()
    ]
    jerk = [
        objective.jerk_weight * d.peak_jerk_ms3[0] / parabola[k].peak_jerk_ms3[0]
        for k, d in discrimination.items()
    ]
    return np.array(accel + jerk)


def objective_value(discrimination: dict, parabola: dict, objective: Objective) -> float:
    """J [-]: the largest of :func:`objective_terms` (module docstring)."""
    return float(np.max(objective_terms(discrimination, parabola, objective)))


def deterrence_margins(discrimination: dict, reference: dict) -> dict:
    """a(V + dV) / a_ref(V + dV) - 1 [-] per (ride class, dV [km/h]): at least 0 when the
    design is as uncomfortable as the reference above the design speed."""
    return {
        (k, float(d.speeds_kmh[i] - d.speeds_kmh[0])): float(
            d.peak_accel_g[i] / reference[k].peak_accel_g[i] - 1
        )
        for k, d in discrimination.items()
        for i in range(1, len(d.speeds_kmh))
    }


@dataclass
class ShapeOptimisation:
    """Result of :func:`optimise_shape`.

    ``profile`` the optimised :class:`humpsim.profiles.C2Spline` (its shape rounded to 4
    decimals, the precision of the offsets); ``objective`` its J [-]; ``objectives`` J of the
    optimised hump, the parabola and the sinusoidal hump of equal size; ``margins`` the
    deterrence margins [-] of the constrained classes (:func:`deterrence_margins`);
    ``metrics`` one row per design,
    ride class and speed (peak_accel_g, peak_jerk_ms3, vdv_ms175); ``v85_kmh`` per design;
    ``settings`` the inputs; ``evaluations`` ride evaluations used; ``message`` the local
    optimiser's.
    """

    profile: C2Spline
    objective: float
    objectives: dict
    margins: dict
    metrics: pd.DataFrame
    v85_kmh: dict
    settings: dict
    evaluations: int
    message: str

    def to_dict(self) -> dict:
        """Plain values for JSON."""
        return {
            "profile": self.profile.name,
            "shape": self.profile.shape,
            "design": self.profile.describe(),
            "objective": self.objective,
            "objectives": self.objectives,
            "margins": [
                {"ride_class": k, "step_kmh": s, "margin": m} for (k, s), m in self.margins.items()
            ],
            "v85_kmh": self.v85_kmh,
            "settings": self.settings,
            "evaluations": self.evaluations,
            "message": self.message,
            "metrics": self.metrics.to_dict("records"),
        }


def optimise_shape(
    height_m: float,
    length_m: float,
    target_speed_kmh: float,
    vehicles: str | VehicleModel | Sequence[str | VehicleModel] = RIDE_CLASSES,
    objective: Objective | None = None,
    n_offsets: int = 4,
    seed: int = 0,
    popsize: int = 10,
    maxiter: int = 40,
    driver_model: DriverModel | None = None,
    v85: bool = True,
) -> ShapeOptimisation:
    """The ``c2-spline`` shape of ``n_offsets`` offsets minimising J (module docstring) for a
    hump of ``height_m`` [m] x ``length_m`` [m] at the design speed ``target_speed_kmh``
    [km/h], for the ride classes ``vehicles`` at once.

    Search: :func:`scipy.optimize.differential_evolution` (``seed``, ``popsize``,
    ``maxiter``; the sinusoidal hump's offsets among the first population) with the
    constraints, then SLSQP on the epigraph of J from its best point; deterministic for a
    given seed. The offsets are rounded to 4 decimals (0.01 mm on a 0.1 m hump) and the
    deterrence constraint is imposed 0.1 % above the reference so that the rounded shape
    still meets it. Cost: about
    popsize x n_offsets x (maxiter + 1) ride evaluations, each one batched solver call per
    class (a few ms): about 15 s with the defaults for two classes. ``v85``: also predict
    the V85 of cars and buses over each design (:func:`predicted_v85_kmh`).
    """
    _check_positive(height_m=height_m, length_m=length_m, target_speed_kmh=target_speed_kmh)
    objective = objective or Objective()
    for name, given, low, high in (
        ("n_offsets", n_offsets, 1, 12),
        ("popsize", popsize, 2, 1000),
        ("maxiter", maxiter, 1, 100_000),
    ):
        if not (isinstance(given, int) and low <= given <= high):
            raise ValueError(f"{name} must be an integer from {low} to {high}, got {given!r}")
    cars = {car.name: car for car in _vehicles(vehicles)}

    def discriminate(profile):
        return {
            k: speed_discrimination(profile, car, target_speed_kmh, objective.steps_kmh)
            for k, car in cars.items()
        }

    deterrence_classes = tuple(objective.deterrence_classes or cars)
    unknown = set(deterrence_classes) - set(cars)
    if unknown:
        raise ValueError(
            f"deterrence class {sorted(unknown)[0]!r} is not one of the optimised "
            f"classes ({', '.join(cars)})"
        )
    designs = {name: make_profile(name, height_m, length_m) for name in REFERENCE_DESIGNS}
    known = {name: discriminate(p) for name, p in designs.items()}
    parabola, reference = known["parabolic"], known[objective.reference]
    cache = {}

    def evaluate(y):
        """(objective terms, deterrence margins) of offsets y, None if the shape falls back."""
        key = tuple(float(v) for v in y)
        if key not in cache:
            cache[key] = None
            if C2Spline.lowest_slope(y) >= 0:
                d = discriminate(C2Spline(height_m, length_m, _format_shape(y)))
                margins = deterrence_margins({k: d[k] for k in deterrence_classes}, reference)
                cache[key] = (
                    objective_terms(d, parabola, objective),
                    np.array(list(margins.values())),
                )
        return cache[key]

    n_margins = len(deterrence_classes) * len(objective.steps_kmh)

    def deterrence(y):
        # A shape that falls back is infeasible; its ride is not simulated.
        found = evaluate(y)
        return found[1] - _MARGIN if found else np.full(n_margins, -1.0)

    def slope(y):
        return C2Spline.lowest_slope(y)

    def value(y: np.ndarray) -> float:
        found = evaluate(y)
        return float(np.max(found[0])) if found else np.inf

    bounds = [(1e-3, 1 - 1e-3)] * n_offsets
    start = 0.5 * (1 - np.cos(np.pi * np.arange(1, n_offsets + 1) / (n_offsets + 1)))
    found = scipy.optimize.differential_evolution(
        value,
        bounds,
        seed=seed,
        popsize=popsize,
        maxiter=maxiter,
        tol=1e-6,
        polish=False,
        x0=start,
        constraints=[
            scipy.optimize.NonlinearConstraint(slope, 0.0, np.inf),
            scipy.optimize.NonlinearConstraint(deterrence, 0.0, np.inf),
        ],
    )

    # Polish: min t over (y, t) subject to t >= every objective term (the epigraph of the
    # max, smooth where the peaks are) and the constraints, by SLSQP.
    def above_terms(yt):
        found = evaluate(yt[:-1])
        return yt[-1] - found[0] if found else np.full(2 * len(cars), -1.0)

    local = scipy.optimize.minimize(
        lambda yt: yt[-1],
        np.append(found.x, min(value(found.x), 10.0)),
        method="SLSQP",
        bounds=bounds + [(0.0, None)],
        constraints=[
            {"type": "ineq", "fun": above_terms},
            {"type": "ineq", "fun": lambda yt: slope(yt[:-1])},
            {"type": "ineq", "fun": lambda yt: deterrence(yt[:-1])},
        ],
        options={"eps": 1e-4, "maxiter": 60, "ftol": 1e-7},
    )
    candidates = [found.x, local.x[:-1]]
    feasible = [y for y in candidates if slope(y) >= 0 and np.min(deterrence(y)) >= -1e-9]
    best = min(feasible or candidates, key=value)
    if C2Spline.lowest_slope(np.round(best, 4)) >= 0:
        best = np.round(best, 4)
    optimised = C2Spline(height_m, length_m, _format_shape(best))
    known["c2-spline"] = discriminate(optimised)
    designs["c2-spline"] = optimised
    rows = []
    for name in ("c2-spline", *REFERENCE_DESIGNS):
        for k, d in known[name].items():
            for i, v in enumerate(d.speeds_kmh):
                rows.append(
                    {
                        "design": name,
                        "ride_class": k,
                        "speed_kmh": float(v),
                        "peak_accel_g": float(d.peak_accel_g[i]),
                        "peak_jerk_ms3": float(d.peak_jerk_ms3[i]),
                        "vdv_ms175": float(d.vdv_ms175[i]),
                    }
                )
    settings = {
        "height_m": float(height_m),
        "length_m": float(length_m),
        "target_speed_kmh": float(target_speed_kmh),
        "vehicles": list(cars),
        "accel_weight": objective.accel_weight,
        "jerk_weight": objective.jerk_weight,
        "steps_kmh": list(objective.steps_kmh),
        "reference": objective.reference,
        "deterrence_classes": list(deterrence_classes),
        "n_offsets": n_offsets,
        "seed": seed,
        "popsize": popsize,
        "maxiter": maxiter,
    }
    return ShapeOptimisation(
        optimised,
        objective_value(known["c2-spline"], parabola, objective),
        {name: objective_value(known[name], parabola, objective) for name in known},
        deterrence_margins({k: known["c2-spline"][k] for k in deterrence_classes}, reference),
        pd.DataFrame(rows),
        {name: predicted_v85_kmh(p, driver_model) for name, p in designs.items()} if v85 else {},
        settings,
        len(cache),
        f"differential evolution: {found.message}; SLSQP: {local.message}",
    )


def _format_shape(values) -> str:
    return ",".join(repr(float(v)) for v in values)


# --- construction output -------------------------------------------------------------------


def offsets(profile: Profile, interval_m: float = 0.25) -> pd.DataFrame:
    """Setting-out offsets of ``profile``: x_m [m] from the leading edge every ``interval_m``
    [m] (and the trailing edge), z_m [m] and z_mm [mm] above the road. The x_m, z_m columns
    read back as a ``measured`` profile (:func:`humpsim.profiles.read_points_csv`)."""
    _check_positive(interval_m=interval_m)
    x = np.arange(0.0, profile.length_m, interval_m)
    if profile.length_m - x[-1] < 1e-9 * profile.length_m:
        x = x[:-1]
    x = np.append(x, profile.length_m)
    z = profile.z(x)
    return pd.DataFrame({"x_m": x, "z_m": z, "z_mm": z * 1000.0})


def write_offsets_csv(profile: Profile, path: str | Path, interval_m: float = 0.25) -> Path:
    """Write :func:`offsets` to ``path`` (x_m to 1 mm, z_m to 1 um, z_mm to 0.1 mm)."""
    table = offsets(profile, interval_m)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("w") as handle:
        handle.write("x_m,z_m,z_mm\n")
        for x, z, mm in table.itertuples(index=False):
            handle.write(f"{x:.3f},{z:.6f},{mm:.1f}\n")
    return path


def write_optimisation_outputs(
    result: ShapeOptimisation, out_dir: str | Path, interval_m: float = 0.25
) -> list:
    """Write offsets.csv (:func:`write_offsets_csv`), metrics.csv and profile.png (the
    optimised hump beside the parabola and the sinusoidal hump of equal size: elevation,
    curvature, peak acceleration and jerk over speed) into ``out_dir``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = [
        write_offsets_csv(result.profile, out / "offsets.csv", interval_m),
        out / "metrics.csv",
        out / "profile.png",
    ]
    result.metrics.to_csv(written[1], index=False, float_format="%.5g")
    h, L = result.profile.height_m, result.profile.length_m
    designs = {
        "c2-spline (optimised)": result.profile,
        "parabolic": make_profile("parabolic", h, L),
        "sinusoidal": make_profile("sinusoidal", h, L),
    }
    x = np.linspace(0.0, L, 801)
    V = result.settings["target_speed_kmh"]
    speeds = np.arange(max(5.0, V - 20), V + 30.5, 1.0)
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    styles = ("-", "--", ":", "-.")
    for (label, profile), color in zip(designs.items(), ("C3", "C0", "C2")):
        z, _, d2z, _ = profile.derivatives(x)
        axes[0, 0].plot(x, z * 1000, color=color, label=label)
        axes[0, 1].plot(x, d2z, color=color, label=label)
        for ride_class, style in zip(result.settings["vehicles"], styles):
            r = ride.constant_speed(profile, get_vehicle(ride_class), speeds / _KMH_PER_MS)
            axes[1, 0].plot(
                speeds,
                r["rated_peak_accel_g"],
                color=color,
                ls=style,
                label=f"{label}, {ride_class}",
            )
            axes[1, 1].plot(speeds, r["rated_peak_jerk_ms3"], color=color, ls=style)
    axes[0, 0].set(
        xlabel="x from the leading edge [m]",
        ylabel="z [mm]",
        title=f"{h:.3g} m x {L:.3g} m, equal size",
    )
    axes[0, 1].set(
        xlabel="x from the leading edge [m]",
        ylabel="z'' [1/m]",
        title="curvature (the rigid body's a / V^2)",
    )
    axes[1, 0].set(xlabel="speed [km/h]", ylabel="peak acceleration at the occupants [g]")
    axes[1, 1].set(xlabel="speed [km/h]", ylabel="peak jerk [m/s^3]")
    for ax in axes[1]:
        ax.axvline(V, color="grey", lw=0.8, ls=":")
    axes[0, 0].legend(fontsize=8)
    axes[1, 0].legend(fontsize=7)
    fig.suptitle(
        f"{result.profile.describe()}, optimised for {V:g} km/h "
        f"(J = {result.objective:.3f}; parabola 1, sinusoidal "
        f"{result.objectives['sinusoidal']:.3f})",
        fontsize=10,
    )
    fig.tight_layout()
    fig.savefig(written[2], dpi=120)
    plt.close(fig)
    return written


# --- the design document -------------------------------------------------------------------

TABLE_HEIGHTS_M = (0.05, 0.075, 0.10, 0.12)
"""Heights [m] of the design tables in docs/design-tables.md."""

TABLE_SPEEDS_KMH = (20.0, 30.0, 40.0, 50.0)
"""Design speeds [km/h] of the design tables."""

TABLE_LIMIT_G = THRESHOLDS["brrc_0.5g"].value
"""Comfort limit of the design tables [g]: the BRRC's printed 0.5 g, the ``brrc_0.5g``
threshold's (the peak acceleration at the rated occupants)."""

OPTIMISATION_CASE = {"height_m": 0.10, "length_m": 4.0, "target_speed_kmh": 30.0}
"""The optimisation of docs/design-tables.md: the paper's 0.10 m x 4 m hump at 30 km/h."""


def _length_cell(length_m, status):
    if status == "shortest searched":
        return f"<= {length_m:.1f}"
    if length_m is None:
        return f"> {LENGTH_SEARCH_M[1]:.0f}" if status == "longer than searched" else "-"
    return f"{length_m:.2f}"


def _markdown(frame, float_format="{:.3f}"):
    """A pipe table of ``frame`` (floats formatted, None as '-')."""

    def cell(value):
        if value is None or (isinstance(value, float) and math.isnan(value)):
            return "-"
        return float_format.format(value) if isinstance(value, float) else str(value)

    lines = ["| " + " | ".join(map(str, frame.columns)) + " |", "|" + "---|" * len(frame.columns)]
    lines += [
        "| " + " | ".join(cell(v) for v in row) + " |" for row in frame.itertuples(index=False)
    ]
    return "\n".join(lines)


def design_tables_report() -> str:
    """The generated block of docs/design-tables.md: design tables, the paper's statements,
    one full design with discrimination and V85, and the optimised profile. Takes a few
    minutes (256 length searches, four optimisations)."""
    families = design_families()
    lines = [
        f"Limit: peak |acceleration| at the rated occupants <= {TABLE_LIMIT_G} g at the "
        f"design speed (BRRC, measured on the driver). Vehicles: the `passenger` half car "
        f"(its driver's seat) and the `bus` half car (the worst of its passengers), "
        f"`humpsim vehicles`. Lengths searched {LENGTH_SEARCH_M[0]}-{LENGTH_SEARCH_M[1]} m "
        f"on a {LENGTH_GRID_STEP_M} m grid, then Brent's method. Families:",
        "",
    ]
    lines += [f"- `{f.label}`: {f.describe()}" for f in families]
    table = design_table(TABLE_HEIGHTS_M, TABLE_SPEEDS_KMH, TABLE_LIMIT_G, families=families)
    for ride_class, title in (("passenger", "Cars (passenger)"), ("bus", "Buses (bus)")):
        lines += [
            "",
            f"### Minimum length [m], {title}",
            "",
            "| family | h [m] | " + " | ".join(f"{v:g} km/h" for v in TABLE_SPEEDS_KMH) + " |",
            "|---|---|" + "---|" * len(TABLE_SPEEDS_KMH),
        ]
        part = table[table.ride_class == ride_class]
        for family in families:
            for h in TABLE_HEIGHTS_M:
                cells = part[(part.family == family.label) & (part.height_m == h)]
                lines.append(
                    f"| {family.label} | {h:g} | "
                    + " | ".join(
                        _length_cell(r.length_m if r.length_m == r.length_m else None, r.status)
                        for r in cells.itertuples()
                    )
                    + " |"
                )
    lines += [
        "",
        "`<= 1.0` (`<= 2.1` for the flat-tops: the plateau plus one grid step): "
        "every length searched meets the limit, the shortest included (the suspension "
        "filters short humps); `> 20`: none does.",
        "",
        "### The seed paper's design statements",
        "",
        _markdown(paper_design_checks(), "{:.3f}"),
    ]

    designs = inverse_design(30.0, TABLE_LIMIT_G, height_m=0.10, families=families)
    frame = designs_to_pandas(designs)
    lines += [
        "",
        "### One design in full: 0.10 m high, 30 km/h, 0.5 g",
        "",
        "Peak acceleration at the rated occupants a [g], VDV [m/s^1.75] at the design "
        "speed and 10 and 20 km/h above it, peak jerk [m/s^3] at the design speed, "
        "V85 [km/h] of cars and buses under the calibrated driver model "
        "(50 km/h street):",
        "",
        _markdown(
            frame[
                [
                    "family",
                    "ride_class",
                    "length_m",
                    "peak_accel_g",
                    "peak_accel_g_plus10",
                    "peak_accel_g_plus20",
                    "vdv_ms175",
                    "vdv_ms175_plus10",
                    "vdv_ms175_plus20",
                    "peak_jerk_ms3",
                    "v85_cars_kmh",
                    "v85_buses_kmh",
                ]
            ]
        ),
    ]

    case = OPTIMISATION_CASE
    runs = {
        "default: cars and buses, deterrence of both, sinusoidal reference": optimise_shape(**case),
        "cars alone": optimise_shape(**case, vehicles=("passenger",)),
        "cars and buses, deterrence of cars only": optimise_shape(
            **case, objective=Objective(deterrence_classes=("passenger",))
        ),
        "cars and buses, parabolic reference": optimise_shape(
            **case, objective=Objective(reference="parabolic")
        ),
    }
    lines += [
        "",
        "### Optimised curvature-continuous profile",
        "",
        f"{case['height_m']} m x {case['length_m']} m at {case['target_speed_kmh']:g} "
        "km/h; J is the largest weighted fraction of the parabola's peak acceleration or "
        "peak jerk at the design speed over the classes (parabola: 1); margins are the "
        "discomfort at +10/+20 km/h relative to the reference. Offsets n = 4, "
        "differential evolution seed 0, population 10 per offset, 40 generations, "
        "SLSQP polish.",
        "",
        "| run | shape | J | J sinusoidal | smallest margin | largest departure from "
        "the sinusoid [mm] | V85 cars / buses [km/h] | same for the sinusoid |",
        "|---|---|---|---|---|---|---|---|",
    ]
    x = np.linspace(0.0, case["length_m"], 2001)
    sinusoid = make_profile("sinusoidal", case["height_m"], case["length_m"]).z(x)
    for label, r in runs.items():
        departure_mm = 1000 * np.max(np.abs(r.profile.z(x) - sinusoid))
        lines.append(
            f"| {label} | `{r.profile.shape}` | {r.objective:.3f} | "
            f"{r.objectives['sinusoidal']:.3f} | {min(r.margins.values()):+.1%} | "
            f"{departure_mm:.1f} | "
            f"{r.v85_kmh['c2-spline']['cars']:.1f} / "
            f"{r.v85_kmh['c2-spline']['buses']:.1f} | "
            f"{r.v85_kmh['sinusoidal']['cars']:.1f} / "
            f"{r.v85_kmh['sinusoidal']['buses']:.1f} |"
        )
    default = next(iter(runs.values()))
    view = default.metrics.pivot_table(
        index=["ride_class", "design"],
        columns="speed_kmh",
        values=["peak_accel_g", "peak_jerk_ms3", "vdv_ms175"],
        sort=False,
    )
    view.columns = [f"{name} @{speed:g}" for name, speed in view.columns]
    lines += [
        "",
        f"Ride metrics of the default run (`{default.profile.describe()}`), "
        "beside the parabola and the sinusoidal hump of equal size:",
        "",
        _markdown(view.reset_index()),
        "",
        "Construction offsets of the default run every 0.25 m "
        "(`humpsim optimise` writes them as offsets.csv):",
        "",
        _markdown(offsets(default.profile, 0.25), "{:.4g}"),
    ]
    return "\n".join(lines)


_BEGIN = "<!-- BEGIN generated by design_tables_report() -->"


if __name__ == "__main__":
    if len(sys.argv) > 1:
        replace_generated_block(sys.argv[1], _BEGIN, design_tables_report())
    else:
        print(design_tables_report())
