"""Drivers at humps: how fast they cross, where they brake, what time they lose.

No SUMO here: pure functions and parameter objects that the traffic layer, routing and
design use alike.

- :mod:`.envelope`: what the occupants feel over a speed grid and its monotone envelope.
- :mod:`.model`: the driver-model interface, the drawn :class:`Drivers`, the registry.
- :mod:`.tolerance`: the tolerance model (each driver crosses at the fastest speed its
  discomfort tolerance allows) and its parameter sets.
- :mod:`.kinematics`: braking onset, speed between humps, time lost.
- :mod:`.observations`: the field observations (measured and guideline) with their sources.
- :mod:`.calibration`: the fit and the leave-one-study-out cross-validation
  (``python -m humpsim.drivers.calibration docs/driver-calibration.md``).
"""

from __future__ import annotations

import math

import numpy as np

from .. import ride
from ..comfort import Threshold
from ..profiles import Profile
from ..vehicles import VehicleModel, get_vehicle
from .envelope import (
    _KMH_PER_MS,
    DEFAULT_RESPONSE_METRIC,
    DEFAULT_SPEED_GRID_KMH,
    RESPONSE_METRICS,
    Envelope,
    acceleration_envelope,
)
from .kinematics import (
    approach_distance_m,
    braking_rate_ms2,
    hump_series_delay_s,
    isolated_hump_delay_s,
    speed_between_humps_kmh,
)
from .model import DEFAULT_MODEL, DriverModel, Drivers, driver_model, model_names, register_model
from .tolerance import TOLERANCE_MODEL_PARAMETERS, TOLERANCE_MODEL_SOURCES, ToleranceModel

CALIBRATION_STREET = {"speed_limit_kmh": 50.0, "speed_factor_sd": 0.1}
"""Desired speeds where a statistic is quoted without its street: a 50 km/h limit times
SUMO's default speedFactor spread (normal, sd 0.1)."""

Z85 = 1.0364333894937898
"""The standard normal's 85th percentile: V85 of desired speeds is limit x (1 + Z85 sd)."""


def default_model() -> DriverModel:
    """The default registered driver model (:data:`DEFAULT_MODEL`) with no overrides."""
    return driver_model()


def crossing_speed_percentile_kmh(
    profile: Profile,
    ride_class: str = "passenger",
    percentile: float = 85.0,
    model: DriverModel | None = None,
    vehicle: VehicleModel | None = None,
    speed_limit_kmh: float = 50.0,
    speed_factor_sd: float = 0.1,
    emergency: bool = False,
) -> float:
    """The ``percentile`` [%] crossing speed [km/h] of a population of ``ride_class`` on
    ``profile`` (85: V85): the one answer to "how fast do they cross this design".

    ``model`` defaults to :func:`default_model`, ``vehicle`` to the class's preset; desired
    speeds are ``speed_limit_kmh`` [km/h] times a normal speed factor (mean 1,
    ``speed_factor_sd`` [-]). Exact (no sampling): :meth:`DriverModel.percentile_speed_kmh`.
    """
    model = model or default_model()
    return model.percentile_speed_kmh(
        profile,
        vehicle or get_vehicle(ride_class),
        percentile,
        speed_limit_kmh,
        speed_factor_sd,
        ride_class,
        emergency,
    )


SHARE_GRID_KMH = np.arange(5.0, 80.0001, 0.25)
"""Crossing speeds [km/h] over which :func:`threshold_exceedance_share` integrates."""


def threshold_exceedance_share(
    profile: Profile,
    threshold: Threshold,
    ride_class: str = "passenger",
    model: DriverModel | None = None,
    vehicle: VehicleModel | None = None,
    speed_limit_kmh: float = CALIBRATION_STREET["speed_limit_kmh"],
    speed_factor_sd: float = CALIBRATION_STREET["speed_factor_sd"],
    emergency: bool = False,
) -> float:
    """Share [-] of a population of free-flowing ``ride_class`` drivers (emergency crews with
    ``emergency``) whose crossing of
    ``profile`` exceeds ``threshold``, each crossing at its own speed (the model's crossing
    speed distribution, :meth:`DriverModel.exceedance_share`, desired speeds ``speed_limit_kmh``
    [km/h] times a normal speed factor of sd ``speed_factor_sd`` [-]) and at constant speed
    (:func:`humpsim.ride.constant_speed`): what a run of such drivers on humps of ``profile``
    would give, up to braking on the hump and platoons. NaN if the class's vehicle has no
    output of the threshold's. Integrated over :data:`SHARE_GRID_KMH`: the probability of each
    0.25 km/h interval counts as exceeding when the metric at its ends' mean does."""
    model = model or default_model()
    vehicle = vehicle or get_vehicle(ride_class)
    result = ride.constant_speed(profile, vehicle, SHARE_GRID_KMH / _KMH_PER_MS)
    if threshold.column not in result.metrics:
        return math.nan
    metric = np.asarray(result[threshold.column], dtype=float)
    faster = np.asarray(
        model.exceedance_share(
            profile,
            vehicle,
            SHARE_GRID_KMH,
            speed_limit_kmh,
            speed_factor_sd,
            ride_class,
            emergency,
        )
    )
    in_interval = -np.diff(faster)  # P(grid[i] < v <= grid[i + 1])
    above = 0.5 * (metric[:-1] + metric[1:]) > threshold.limit
    # Below the grid's first speed and above its last: counted as at those speeds.
    return float(
        (1.0 - faster[0]) * (metric[0] > threshold.limit)
        + in_interval[above].sum()
        + faster[-1] * (metric[-1] > threshold.limit)
    )


def v85_between_humps_kmh(
    profile: Profile,
    spacing_m: float,
    speed_limit_kmh: float,
    model: DriverModel | None = None,
    speed_factor_sd: float = 0.1,
) -> float:
    """Predicted V85 [km/h] of cars midway between humps ``spacing_m`` [m] apart (leading
    edge to leading edge) on a street with limit ``speed_limit_kmh`` [km/h].

    :func:`speed_between_humps_kmh` from the V85 crossing speed
    (:func:`crossing_speed_percentile_kmh`) over the clear distance ``spacing_m - length_m``,
    with the model's median rates, capped at the 85th percentile of desired speeds
    (limit x (1 + 1.036 ``speed_factor_sd``)). Percentiles of the inputs stand for the
    percentile of the result: an approximation, checked against simulated runs in the tests.
    """
    model = model or default_model()
    v_cross = crossing_speed_percentile_kmh(
        profile,
        model=model,
        speed_limit_kmh=speed_limit_kmh,
        speed_factor_sd=speed_factor_sd,
    )
    return midway_speed_kmh(
        model, v_cross, profile, spacing_m, speed_limit_kmh * (1 + Z85 * speed_factor_sd)
    )


def midway_speed_kmh(
    model: DriverModel,
    v_cross_kmh: float,
    profile: Profile,
    spacing_m: float,
    cap_kmh: float,
) -> float:
    """Peak speed [km/h] midway between humps of ``profile`` ``spacing_m`` [m] apart (leading
    edge to leading edge) crossed at ``v_cross_kmh`` [km/h]: :func:`speed_between_humps_kmh`
    over the clear distance ``spacing_m - length_m`` at the model's median rates, capped at
    ``cap_kmh`` [km/h]."""
    return float(
        speed_between_humps_kmh(
            v_cross_kmh,
            spacing_m - profile.length_m,
            model.decel_median_ms2,
            model.accel_median_ms2,
            cap_kmh,
        )
    )


__all__ = [
    "CALIBRATION_STREET",
    "DEFAULT_MODEL",
    "DEFAULT_RESPONSE_METRIC",
    "DEFAULT_SPEED_GRID_KMH",
    "RESPONSE_METRICS",
    "SHARE_GRID_KMH",
    "TOLERANCE_MODEL_PARAMETERS",
    "TOLERANCE_MODEL_SOURCES",
    "Z85",
    "DriverModel",
    "Drivers",
    "Envelope",
    "ToleranceModel",
    "acceleration_envelope",
    "approach_distance_m",
    "braking_rate_ms2",
    "crossing_speed_percentile_kmh",
    "default_model",
    "driver_model",
    "hump_series_delay_s",
    "isolated_hump_delay_s",
    "midway_speed_kmh",
    "model_names",
    "register_model",
    "speed_between_humps_kmh",
    "threshold_exceedance_share",
    "v85_between_humps_kmh",
]
