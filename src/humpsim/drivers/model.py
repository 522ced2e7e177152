"""The driver-model interface, the drawn drivers, and the registry of models.

A driver model answers, for a hump design and a ride class's vehicle: how fast each drawn
driver crosses it, and what share of a population crosses faster than a speed (from which
every percentile follows exactly, :meth:`DriverModel.percentile_speed_kmh`). It also gives
each driver braking and re-acceleration rates and an anticipation distance for the
kinematics (:mod:`humpsim.drivers.kinematics`). Models are registered by name
(:func:`register_model`); a scenario or study chooses one with ``[driver] model = "..."``.
"""

from __future__ import annotations

import abc
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pandas as pd
from numpy.typing import ArrayLike

from ..profiles import Profile
from ..vehicles import VehicleModel, get_vehicle
from .envelope import Envelope


@dataclass(frozen=True)
class Drivers:
    """A sample of drivers of one ride class: one array entry per driver.

    Attributes
    ----------
    tolerance_g : ndarray
        Discomfort tolerance [g] (class, non-compliance and urgency factors applied; the
        design's own factor, if the model has one, is applied per design).
    decel_ms2 : ndarray
        Comfortable braking rate ahead of a hump [m/s^2].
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


class DriverModel(abc.ABC):
    """What every driver model provides. Subclasses are frozen dataclasses of parameters.

    Speeds in km/h, rates in m/s^2, distances in m. ``vehicle`` is a model of
    :mod:`humpsim.vehicles` (the ride class's preset when ``None``).
    """

    decel_median_ms2: float
    """Median comfortable braking rate [m/s^2] (routing and design use the median driver)."""
    accel_median_ms2: float
    """Median re-acceleration rate [m/s^2]."""
    anticipation_m: float | None
    """Distance [m] ahead of a hump within which drivers start braking (None: no limit)."""

    @abc.abstractmethod
    def draw(
        self, rng: np.random.Generator, n: int, ride_class: str = "passenger", emergency=False
    ) -> Drivers:
        """``n`` drivers of ``ride_class``, deterministic given ``rng``'s state."""

    @abc.abstractmethod
    def crossing_speed_kmh(
        self, profile: Profile, vehicle: VehicleModel, drivers: Drivers
    ) -> np.ndarray:
        """The speed [km/h] each of ``drivers`` would cross ``profile`` at, before the cap at
        its desired speed."""

    @abc.abstractmethod
    def envelope(self, profile: Profile, vehicle: VehicleModel) -> Envelope:
        """What the occupants feel on ``profile`` over the speed grid, the response this
        model's tolerances act on (:class:`~humpsim.drivers.envelope.Envelope`)."""

    @abc.abstractmethod
    def median_crossing_speed_kmh(
        self, profile: Profile, vehicle: VehicleModel, ride_class: str = "passenger"
    ) -> float:
        """Crossing speed [km/h] of the median compliant driver of ``ride_class``."""

    @abc.abstractmethod
    def exceedance_share(
        self,
        profile: Profile,
        vehicle: VehicleModel,
        speed_kmh: ArrayLike,
        speed_limit_kmh: float = 50.0,
        speed_factor_sd: float = 0.1,
        ride_class: str = "passenger",
        emergency: bool = False,
    ) -> np.ndarray:
        """Share [-] of the population crossing faster than ``speed_kmh`` [km/h], exactly:
        desired speeds are ``speed_limit_kmh`` times a normal speed factor (mean 1,
        ``speed_factor_sd``, as SUMO's speedFactor)."""

    @abc.abstractmethod
    def to_dict(self) -> dict:
        """Every parameter as plain values, ``model`` (the registry key) first."""

    def percentile_speed_kmh(
        self,
        profile: Profile,
        vehicle: VehicleModel | None = None,
        percentile: float = 85.0,
        speed_limit_kmh: float = 50.0,
        speed_factor_sd: float = 0.1,
        ride_class: str = "passenger",
        emergency: bool = False,
        grid_kmh: tuple[float, float] = (5.0, 80.0),
    ) -> float:
        """The ``percentile`` [%] of the population's crossing speed [km/h] on ``profile``
        (85: V85), without sampling noise: :meth:`exceedance_share` inverted by root finding,
        clipped to ``grid_kmh``."""
        import scipy.optimize  # here, not at the top: a run never needs it (0.1 s to load)

        vehicle = vehicle or get_vehicle(ride_class)
        low, high = grid_kmh

        def excess(x):
            share = self.exceedance_share(
                profile, vehicle, x, speed_limit_kmh, speed_factor_sd, ride_class, emergency
            )
            return float(share) - (1.0 - percentile / 100.0)

        if excess(low) <= 0:
            return float(low)
        if excess(high) >= 0:
            return float(high)
        return float(scipy.optimize.brentq(excess, low, high, xtol=1e-6))


_MODELS: dict[str, Callable[..., DriverModel]] = {}


def register_model(name: str, factory: Callable[..., DriverModel]) -> None:
    """Make ``factory`` (called with a model's parameter overrides as keywords, e.g. a
    :class:`DriverModel` subclass's ``from_dict``) available as ``[driver] model = name``."""
    _MODELS[name] = factory


def model_names() -> tuple[str, ...]:
    """Registered model names, the default first."""
    return tuple(_MODELS)


DEFAULT_MODEL = "field"
"""The default model's registry name."""


def driver_model(name: str | None = None, overrides: dict | None = None) -> DriverModel:
    """The registered model ``name`` (default :data:`DEFAULT_MODEL`) with ``overrides`` of its
    parameters. Raises ValueError naming an unknown model or parameter."""
    name = name or DEFAULT_MODEL
    if name not in _MODELS:
        raise ValueError(f"driver model: unknown model {name!r}; known: {', '.join(_MODELS)}")
    return _MODELS[name](dict(overrides or {}))


def check_number(name: str, value) -> None:
    """Raise ValueError unless ``value`` is a finite real number (not a bool)."""
    import numbers

    if isinstance(value, bool) or not isinstance(value, numbers.Real) or not math.isfinite(value):
        raise ValueError(f"driver model: {name} must be a finite number, got {value!r}")
