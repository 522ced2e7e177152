"""The speed distribution a driver model predicts at a survey position.

A population of drivers is simulated on the street as the controller drives them
(:mod:`humpsim.traffic.controller`): driver i has a desired speed v0 = limit x f (f normal,
SUMO's speedFactor, cut to [0.2, 2]), crosses hump k at v_k = min(v0, the model's crossing
speed), re-accelerates at its rate a after a hump and brakes at its rate b, or harder within
the model's anticipation distance D (:func:`humpsim.drivers.braking_rate_ms2`), before the
next one. On its own (:func:`simulated_speeds_kmh`, closed form) its speed at a point x
between humps k and k+1 is

    min(v0, sqrt(v_k^2 + 2 a (x - e_k)), sqrt(v_(k+1)^2 + 2 b (s_(k+1) - x)))

(e_k where the front is when the rear clears hump k: its trailing edge plus the vehicle's
length; s_(k+1) the leading edge of the next), on a hump its crossing speed, and with no
humps v0. In traffic (:func:`simulated_stream`) the same drivers arrive in a Poisson stream
and follow their leaders (Newell's car following). The predicted distribution adds the
instrument's measurement error (normal): its cumulative distribution function is the
simulated speeds' smoothed by that error, on a 0.05 km/h grid (:data:`GRID_KMH`). The drivers
are drawn once per fit (common random numbers), so the prediction is a smooth function of the
parameters.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np
from scipy.special import ndtr

from ..drivers import DriverModel, braking_rate_ms2
from ..profiles import Profile
from ..vehicles import get_vehicle
from .surveys import Position

GRID_STEP_KMH = 0.05
GRID_TOP_KMH = 250.0
GRID_KMH = np.arange(0.0, GRID_TOP_KMH + GRID_STEP_KMH / 2, GRID_STEP_KMH)
"""Speeds [km/h] the predicted distributions are given at."""

VEHICLE_LENGTH_M = {
    "passenger": 5.0,
    "suv": 5.0,
    "van": 6.5,
    "bus": 12.0,
    "heavy-truck": 7.1,
    "fire-engine": 6.5,
    "motorcycle": 2.2,
    "golden-car": 5.0,
}
"""Vehicle length [m] per ride class: SUMO's default vType lengths of the vClasses mapped to
them (passenger, delivery, bus, truck, emergency, motorcycle). A driver re-accelerates once
its rear has cleared a hump, with its front (where a survey reads it) this far beyond."""

SPEED_FACTOR_BOUNDS = (0.2, 2.0)
"""SUMO's default cut of a vType's speedFactor distribution (``normc(mean, sd, 0.2, 2)``)."""


@dataclass(frozen=True)
class Street:
    """A surveyed street in one direction of travel: its limit [km/h] and its humps'
    centres [m from the start] and profiles, in order."""

    speed_limit_kmh: float
    centres_m: tuple[float, ...]
    profiles: tuple[Profile, ...]


@dataclass(frozen=True)
class CommonDraws:
    """Standard normal (desired speeds) and exponential (arrival gaps) variates of ``n``
    drivers, drawn once per fit."""

    speed_z: np.ndarray
    gap_e: np.ndarray
    """Standard exponential variates of the arrival gaps."""
    seed: int

    @classmethod
    def make(cls, n: int, seed: int) -> CommonDraws:
        rng = np.random.default_rng([seed, 1])
        return cls(rng.standard_normal(n), rng.standard_exponential(n), seed)


def desired_speeds_kmh(
    speed_limit_kmh: float, speed_factor_mean: float, speed_factor_sd: float, z: np.ndarray
) -> np.ndarray:
    """Desired speeds [km/h]: the limit times SUMO's speedFactor, normal with mean and sd
    [-] (``z`` standard normal variates), cut to :data:`SPEED_FACTOR_BOUNDS`."""
    factor = np.clip(speed_factor_mean + speed_factor_sd * z, *SPEED_FACTOR_BOUNDS)
    return speed_limit_kmh * factor


def simulated_speeds_kmh(
    model: DriverModel,
    street: Street,
    position: Position,
    ride_class: str,
    speed_factor: tuple[float, float],
    draws: CommonDraws,
    memo: dict | None = None,
) -> np.ndarray:
    """Each simulated driver's speed [km/h] at ``position`` of ``street``. ``memo`` (a dict
    kept while ``model`` is unchanged) saves drawing the drivers and their crossing speeds
    again for each survey of one likelihood evaluation."""
    v0 = desired_speeds_kmh(street.speed_limit_kmh, *speed_factor, draws.speed_z)
    if position.kind == "free":
        return v0
    drivers = _drivers(model, ride_class, draws, memo)

    def crossing(k):
        return _crossing_kmh(model, street.profiles[k], ride_class, drivers, v0, memo)

    if position.kind == "hump":
        return crossing(position.index)
    x = position.distance_m
    half = [p.length_m / 2 for p in street.profiles]
    on = [k for k, c in enumerate(street.centres_m) if abs(x - c) <= half[k]]
    if on:
        return crossing(on[0])
    speed = v0 / 3.6
    before = [k for k, c in enumerate(street.centres_m) if c < x]
    after = [k for k, c in enumerate(street.centres_m) if c > x]
    if before:
        k = before[-1]
        gone_m = np.maximum(x - (street.centres_m[k] + half[k]) - VEHICLE_LENGTH_M[ride_class], 0)
        speed = np.minimum(
            speed, np.sqrt((crossing(k) / 3.6) ** 2 + 2 * drivers.accel_ms2 * gone_m)
        )
    if after:
        k = after[0]
        ahead_m = street.centres_m[k] - half[k] - x
        v_next = crossing(k)
        rate = braking_rate_ms2(v0, v_next, drivers.decel_ms2, _anticipation_m(model))
        speed = np.minimum(speed, np.sqrt((v_next / 3.6) ** 2 + 2 * rate * ahead_m))
    return speed * 3.6


def _drivers(model: DriverModel, ride_class: str, draws: CommonDraws, memo: dict | None):
    """The fit's drivers of ``ride_class`` under ``model``, drawn once per ``memo`` (common
    random numbers: the same seed whatever the parameters)."""
    memo = {} if memo is None else memo
    if ("drivers", ride_class) not in memo:
        rng = np.random.default_rng([draws.seed, 2])
        memo["drivers", ride_class] = model.draw(rng, len(draws.speed_z), ride_class)
    return memo["drivers", ride_class]


def _crossing_kmh(model, profile, ride_class, drivers, v0_kmh, memo) -> np.ndarray:
    """Each driver's crossing speed [km/h] of ``profile``, at most its desired speed
    ``v0_kmh``; the model's own speed kept in ``memo`` per design."""
    memo = {} if memo is None else memo
    key = ("crossing", ride_class, id(profile))
    if key not in memo:
        memo[key] = model.crossing_speed_kmh(profile, get_vehicle(ride_class), drivers)
    return np.minimum(v0_kmh, memo[key])


def _anticipation_m(model: DriverModel) -> float:
    """How far ahead [m] the model's drivers start braking at most (inf: no limit)."""
    return model.anticipation_m if model.anticipation_m is not None else np.inf


MIN_HEADWAY_S = 1.0
"""Newell's time shift [s] of a follower behind its leader: SUMO's default tau (reaction
time) of the Krauss model."""
MIN_GAP_M = 2.5
"""SUMO's default minGap [m] between a leader's rear and its follower's front."""
STEP_M = 1.0
"""Step [m] along the street of the stream's simulation."""


def simulated_stream(
    model: DriverModel,
    street: Street,
    positions_m: np.ndarray,
    ride_class: str,
    speed_factor: tuple[float, float],
    draws: CommonDraws,
    vehicles_per_hour: float | None,
    memo: dict | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """(speeds [km/h], headways [s]) of each simulated driver at each of ``positions_m`` [m
    along ``street``], shape (drivers, positions).

    Drivers arrive at the street's start in a Poisson stream of ``vehicles_per_hour`` (gaps
    of at least :data:`MIN_HEADWAY_S`; None: so far apart that none meets another), each at
    its desired speed, in one lane without overtaking. Each follows its own speed envelope
    (module docstring) but, by Newell's simplified car following (Newell 2002, Transp. Res.
    B 36(3)), is never nearer its leader than a time shift :data:`MIN_HEADWAY_S` and a space
    shift of the leader's length plus :data:`MIN_GAP_M`: a fast driver behind a slow one
    crosses the humps at the slow one's speed, and its headway is short. ``memo`` (a dict kept
    while ``model`` is unchanged) saves drawing the drivers again for each survey.
    """
    v0_kmh = desired_speeds_kmh(street.speed_limit_kmh, *speed_factor, draws.speed_z)
    v0 = v0_kmh / 3.6
    drivers = _drivers(model, ride_class, draws, memo)
    crossing_kmh = np.column_stack(
        [_crossing_kmh(model, p, ride_class, drivers, v0_kmh, memo) for p in street.profiles]
        or [np.empty((len(v0), 0))]
    )
    rate = braking_rate_ms2(
        v0_kmh[:, None], crossing_kmh, drivers.decel_ms2[:, None], _anticipation_m(model)
    )
    crossing = crossing_kmh / 3.6
    length_m = VEHICLE_LENGTH_M[ride_class]
    centres = np.asarray(street.centres_m, dtype=float)
    halves = np.array([p.length_m / 2 for p in street.profiles])
    if vehicles_per_hour is None:
        gaps = np.full(len(v0), 1e6)  # no driver ever meets another
    else:
        mean_gap = max(3600.0 / vehicles_per_hour - MIN_HEADWAY_S, 1e-3)
        gaps = MIN_HEADWAY_S + mean_gap * draws.gap_e
    end_m = float(np.max(positions_m)) + STEP_M
    speeds, times = _stream_kernel(
        np.cumsum(gaps),
        v0,
        np.asarray(drivers.accel_ms2, dtype=float),
        crossing,
        rate,
        centres - halves,
        centres + halves + length_m,
        end_m,
        STEP_M,
        MIN_HEADWAY_S,
        length_m + MIN_GAP_M,
        np.asarray(positions_m, dtype=float),
    )
    headways = np.empty_like(times)
    headways[0] = np.inf
    headways[1:] = np.diff(times, axis=0)
    return speeds * 3.6, headways


@numba.njit(cache=True)
def _stream_kernel(
    arrival_s,
    v0,
    accel,
    crossing,
    rate,
    hump_start_m,
    hold_end_m,
    end_m,
    step_m,
    tau_s,
    space_m,
    positions_m,
):  # pragma: no cover - compiled
    """Each driver's speed [m/s] and time [s] at ``positions_m``, drivers in arrival order,
    each one stepped along the street over the grid of ``step_m`` behind its leader's
    trajectory (:func:`simulated_stream`)."""
    n = len(v0)
    cells = int(end_m / step_m) + 2
    k = len(hump_start_m)
    leader_t = np.full(cells, -1e18)
    leader_u = np.full(cells, 1e3)
    own_t = np.empty(cells)
    own_u = np.empty(cells)
    shift = int(round(space_m / step_m))
    out_u = np.empty((n, len(positions_m)))
    out_t = np.empty((n, len(positions_m)))
    for i in range(n):
        u = v0[i]
        t = arrival_s[i]
        for c in range(cells):
            x = c * step_m
            # the driver's own envelope at x: desired speed, a hump's crossing speed from its
            # leading edge until the rear has cleared it, braking towards the humps ahead
            cap = v0[i]
            for h in range(k):
                if hump_start_m[h] <= x <= hold_end_m[h]:
                    cap = min(cap, crossing[i, h])
                elif x < hump_start_m[h]:
                    brake = np.sqrt(crossing[i, h] ** 2 + 2 * rate[i, h] * (hump_start_m[h] - x))
                    cap = min(cap, brake)
            if c > 0:
                grown = np.sqrt(u * u + 2 * accel[i] * step_m)
                new_u = min(cap, grown)
                new_t = t + 2 * step_m / (u + new_u) if u + new_u > 0 else t + 1e3
            else:
                new_u = min(cap, u)
                new_t = t
            # Newell: at x no earlier than tau after the leader was space_m further on
            ahead = min(c + shift, cells - 1)
            earliest = leader_t[ahead] + tau_s
            if new_t < earliest:
                new_t = earliest
                new_u = min(new_u, leader_u[ahead])
            u, t = new_u, new_t
            own_u[c] = u
            own_t[c] = t
        for p in range(len(positions_m)):
            c = int(positions_m[p] / step_m)
            f = positions_m[p] / step_m - c
            out_u[i, p] = own_u[c] * (1 - f) + own_u[c + 1] * f
            out_t[i, p] = own_t[c] * (1 - f) + own_t[c + 1] * f
        leader_t[:] = own_t
        leader_u[:] = own_u
    return out_u, out_t


def smoothed_cdf(speeds_kmh: np.ndarray, error_kmh: float) -> np.ndarray:
    """The cumulative distribution [-] on the grid (0 to 250 km/h, 0.05 km/h) of
    ``speeds_kmh`` plus a normal measurement error of sd ``error_kmh`` [km/h]: the speeds
    linearly binned onto the grid (continuous in the speeds), convolved with the error's
    density, summed."""
    position = np.clip(speeds_kmh / GRID_STEP_KMH, 0, len(GRID_KMH) - 1.000001)
    index = position.astype(int)
    upper = position - index
    mass = np.bincount(index, 1 - upper, len(GRID_KMH)) + np.bincount(
        index + 1, upper, len(GRID_KMH)
    )
    mass = mass / len(speeds_kmh)
    half_width = int(np.ceil(5 * error_kmh / GRID_STEP_KMH))
    offsets = np.arange(-half_width, half_width + 1) * GRID_STEP_KMH
    kernel = np.diff(
        ndtr(np.append(offsets - GRID_STEP_KMH / 2, offsets[-1] + GRID_STEP_KMH / 2) / error_kmh)
    )
    density = np.convolve(mass, kernel / kernel.sum(), mode="same")
    return np.clip(np.cumsum(density), 0.0, 1.0)


def cdf_at(cdf: np.ndarray, speeds_kmh) -> np.ndarray:
    """The grid's cumulative distribution interpolated at ``speeds_kmh`` [km/h]."""
    return np.interp(speeds_kmh, GRID_KMH, cdf)


def quantile_kmh(cdf: np.ndarray, share, truncation_kmh: float = 0.0) -> np.ndarray:
    """Speed [km/h] below which ``share`` [-] of the distribution lies, among speeds above
    ``truncation_kmh`` (a survey's filter)."""
    base = float(cdf_at(cdf, truncation_kmh))
    conditional = (cdf - base) / max(1.0 - base, 1e-12)
    increasing = np.maximum.accumulate(conditional + np.arange(len(cdf)) * 1e-15)
    return np.interp(share, increasing, GRID_KMH)


def mean_kmh(cdf: np.ndarray, truncation_kmh: float = 0.0) -> float:
    """Mean speed [km/h] of the distribution above ``truncation_kmh``."""
    density = np.diff(cdf, prepend=0.0)
    above = GRID_KMH > truncation_kmh
    total = density[above].sum()
    return float((density[above] * GRID_KMH[above]).sum() / max(total, 1e-12))


def sd_kmh(cdf: np.ndarray) -> float:
    """Standard deviation [km/h] of the distribution."""
    density = np.diff(cdf, prepend=0.0)
    mean = float((density * GRID_KMH).sum())
    return float(np.sqrt(max((density * (GRID_KMH - mean) ** 2).sum(), 1e-6)))


def statistic_kmh(cdf: np.ndarray, percentile: float | None) -> float:
    """The distribution's mean (``percentile`` None) or ``percentile`` [%] speed [km/h]."""
    if percentile is None:
        return mean_kmh(cdf)
    return float(quantile_kmh(cdf, percentile / 100))
