"""Ride model: the rigid follower and the exact, batched solver for any linear vehicle model.

A vehicle model (:mod:`humpsim.vehicles`) is a linear state-space model with one road input
per axle, axle a meeting the road ``axle_offsets_m[a]`` [m] behind the front axle, and named
outputs: occupant accelerations [m/s^2] (a seat, a standing passenger's floor, or the body
over an axle in the seed paper's quarter car [1]), per axle the suspension travel [m] and the
dynamic tyre force [N]. The solver adds, per occupant output, its jerk [m/s^3] taken from the
state (C A x + C B u: no differencing) and its ISO 2631-1 Wk-weighted acceleration [m/s^2]
(the filter is cascaded to the model, so the weighting acts on the continuous response, not
on samples of it).

Solver. The road elevation under each axle is sampled every ``dt_s`` and taken as linear in
between (first-order hold). For that input the cascade model + Wk filters is discretised
exactly, once per (vehicle, dt), with one matrix exponential of a block matrix (as
python-control's ``forced_response``), and diagonalised: each mode is then a one-term complex
recursion, and the outputs are fixed combinations of the modes. The cascade is block lower
triangular (body and wheels, then seats, then filters), so its eigenvectors are built block by
block, which keeps identical seats and filters (shared modes) exact. One compiled pass per
crossing (numba) runs the recursion, keeping the modal state of each of the crossing's samples,
then forms each output in one sweep over those samples (no sample of an output depends on
another, so the compiler can vectorise the sweep) and takes each metric in one sweep over an
output: nothing of size crossings x samples is stored. After the last axle has left the hump
and its wheel-hop transient has died out (0.25 s), the road is flat and the response is a free
decay: the modes are then advanced 20 ms at a time, which is just as exact at the samples and
ten times cheaper; a mode decayed below 1e-280 is set to 0 there (subnormal numbers cost about
a hundred times the arithmetic of normal ones, and a mode that small adds nothing to any
output). Extremes between samples are found by a parabola through the three samples around the
largest one.

Evaluation window: from the front axle's arrival at the hump's leading edge (t = 0, the
system at rest) until three time constants of the slowest mode of model and Wk filter after
the last axle leaves the trailing edge (the response has decayed to 5 %): ``tail_s``. The
ISO 2631 quantities (a_w, MTVV, VDV, crest factor) are taken over this window: they describe
one crossing, not an ISO 2631 Annex C exposure (which needs a defined exposure period).

References
----------
.. [1] A. N. Mazumder, IJERT 15(03), 2026, doi:10.5281/zenodo.18910673.
.. [2] G. F. Franklin, J. D. Powell, M. Workman, Digital Control of Dynamic Systems, 3rd ed.,
   1998, section 6.3.2 (triangle-hold equivalent).
.. [3] ISO 2631-1:1997, Mechanical vibration and shock - Evaluation of human exposure to
   whole-body vibration.
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

import numba
import numpy as np
import pandas as pd
import scipy.linalg
from numpy.typing import ArrayLike

from . import comfort
from .comfort import STANDARD_GRAVITY_MS2
from .profiles import Profile, make_profile
from .vehicles import VehicleModel, get_vehicle
from .vehicles.linear import LinearVehicle

DEFAULT_DT_S = 0.002
"""Sample interval [s] of the production solver: 500 Hz, 40 samples per wheel-hop period."""

OCCUPANT_METRICS = (
    "peak_accel_ms2",
    "peak_accel_g",
    "peak_upward_accel_g",
    "peak_weighted_accel_g",
    "peak_jerk_ms3",
    "wk_rms_ms2",
    "mtvv_ms2",
    "vdv_ms175",
    "crest_factor",
)
"""Metrics per occupant output, named ``<output>_<metric>`` in a :class:`RideResult`:
peak |a| [m/s^2] and [g], the largest upward a [g], the peak |Wk-weighted a| [g], peak
|jerk| [m/s^3], and over the evaluation window the Wk-weighted r.m.s. a_w [m/s^2], MTVV
(1 s) [m/s^2], VDV [m/s^1.75] and the crest factor peak |a_w| / a_w [-]."""

AXLE_METRICS = ("suspension_travel_m", "min_tyre_load_n", "wheel_lift_off")
"""Metrics per axle, ``<axle>_<metric>``: peak |suspension travel| [m], the lowest tyre load
(static plus dynamic) [N], and whether it went below zero (the wheel left the road)."""

_SETTLED_TIME_CONSTANTS = 3.0  # e^-3 = 5 %: the window's tail after the trailing edge
_MAX_TAIL_S = 60.0  # a vehicle that rings longer is not a road vehicle (or a typo)
_MAX_MODE_HZ_DT = 0.06  # fastest vehicle mode x sample interval: 30 Hz at 2 ms (module doc)
_MIN_SAMPLES_ON_HUMP = 4  # fewer do not resolve the hump at all; the solver refuses
_MAX_SAMPLES = 50_000_000  # road samples of one call [-]: 400 MB per axle of float64
_FREE_FINE_S = 0.25  # fine sampling past the trailing edge: wheel hop (~10 Hz) has decayed
_FREE_DT_S = 0.02  # sampling of the free decay after that: 50 per body period (~1 Hz)
_MTVV_TAU_S = 1.0  # ISO 2631-1 running r.m.s. integration time
_NEGLIGIBLE = 1e-280  # a decayed mode, set to 0 before it becomes subnormal (100x slower)


@dataclass(frozen=True, eq=False)
class RideStateSpace:
    """A :class:`LinearVehicle` cascaded with one Wk filter per occupant output.

    x' = A x + B u, y = C x + D u with u the road under each axle [m] and the rows of y:
    occupant accelerations (k), their jerks (k), axle travels (p), dynamic tyre forces (p),
    then the occupants' Wk-weighted accelerations (k). ``blocks``: sizes of the diagonal
    blocks of the block lower triangular A.
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    blocks: tuple


def ride_state_space(vehicle: LinearVehicle) -> RideStateSpace:
    """The cascade of ``vehicle`` and one ISO 2631-1 Wk filter per occupant output."""
    A, B = vehicle.A, vehicle.B
    accel = vehicle.occupant_accel
    Aw, Bw, Cw, Dw = comfort.weighting_state_space("Wk")
    k, n, m, p = accel.shape[0], A.shape[0], Aw.shape[0], B.shape[1]
    A_full = scipy.linalg.block_diag(A, *([Aw] * k))
    for o in range(k):
        A_full[n + o * m : n + (o + 1) * m, :n] = Bw @ accel[o : o + 1]
    B_full = np.vstack([B, np.zeros((k * m, p))])
    weighted = []
    for o in range(k):
        row = np.zeros((1, n + k * m))
        row[0, :n] = Dw[0, 0] * accel[o]
        row[0, n + o * m : n + (o + 1) * m] = Cw[0]
        weighted.append(row)
    C = np.vstack(
        [
            np.hstack([accel, np.zeros((k, k * m))]),
            np.hstack([accel @ A, np.zeros((k, k * m))]),
            np.hstack([vehicle.axle_travel, np.zeros((p, k * m))]),
            np.hstack([vehicle.tyre_force, np.zeros((p, k * m))]),
            *weighted,
        ]
    )
    D = np.vstack(
        [np.zeros((k, p)), accel @ B, np.zeros((p, p)), vehicle.tyre_force_direct, np.zeros((k, p))]
    )
    return RideStateSpace(A_full, B_full, C, D, tuple(vehicle.state_blocks) + (m,) * k)


def _block_eigenvectors(A, blocks):
    """Eigenvalues and eigenvectors of a block lower triangular ``A`` (diagonal blocks of
    sizes ``blocks``), built block by block: an eigenpair (mu, w) of diagonal block i gives
    the eigenvector that is 0 above block i, w in it, and below it solves
    (mu I - A_jj) v_j = sum_l A_jl v_l (0 where nothing drives block j). Exact where blocks
    repeat the same modes, as identical seats and filters do."""
    edges = np.concatenate([[0], np.cumsum(blocks)])
    n = A.shape[0]
    values, vectors = [], []
    for i in range(len(blocks)):
        lo, hi = edges[i], edges[i + 1]
        mu, w = np.linalg.eig(A[lo:hi, lo:hi])
        for value, vector in zip(mu, w.T):
            v = np.zeros(n, dtype=complex)
            v[lo:hi] = vector
            for j in range(i + 1, len(blocks)):
                jlo, jhi = edges[j], edges[j + 1]
                drive = A[jlo:jhi, :jlo] @ v[:jlo]
                if np.any(drive):
                    v[jlo:jhi] = np.linalg.solve(
                        value * np.eye(jhi - jlo) - A[jlo:jhi, jlo:jhi], drive
                    )
            values.append(value)
            vectors.append(v)
    return np.array(values), np.array(vectors).T


@dataclass(frozen=True)
class DiscreteRideModel:
    """The exact first-order-hold discretisation of :func:`ride_state_space` in modal form.

    With xi = x - Gamma2 u (module docstring) and xi = V q, each mode evolves as
    q[k+1] = lam q[k] + beta u[k] and the outputs are y[k] = Re(gamma q[k]) + d u[k]. Of a
    complex-conjugate pair only one mode is kept, its gamma doubled. ``tail_s`` [s] is the
    evaluation window's tail after the trailing edge.
    """

    dt_s: float
    eigenvalues: np.ndarray = field(repr=False)  # lam, complex [m]
    input_gain: np.ndarray = field(repr=False)  # beta, complex [m, p]
    output_gain: np.ndarray = field(repr=False)  # gamma, complex [outputs, m]
    direct_gain: np.ndarray = field(repr=False)  # d, real [outputs, p]
    tail_s: float
    # Per output, the modes it sees (gamma != 0), padded: an occupant's acceleration does not
    # see its own or anyone's filter, nor another seat, so most of gamma is exactly 0.
    support: np.ndarray = field(repr=False)  # int [outputs, max support]
    support_size: np.ndarray = field(repr=False)  # int [outputs]


@functools.lru_cache(maxsize=64)
def linear_model(vehicle: VehicleModel) -> LinearVehicle:
    """``vehicle.state_space()``, once per vehicle (cached: building it costs about 0.6 ms,
    paid by every call of the solver otherwise). Shared: not to be modified."""
    return vehicle.state_space()


@functools.lru_cache(maxsize=64)
def discretise(vehicle: VehicleModel, dt_s: float = DEFAULT_DT_S) -> DiscreteRideModel:
    """Discretise the ride model of ``vehicle`` (a model of :mod:`humpsim.vehicles`) exactly
    for a road input linear over each ``dt_s`` [s]; see the module docstring. Cached: one
    matrix exponential per (vehicle, dt)."""
    linear = linear_model(vehicle)
    ss = ride_state_space(linear)
    A, B, C, D = ss.A, ss.B, ss.C, ss.D
    continuous, V = _block_eigenvectors(A, ss.blocks)
    slowest_rate = -np.max(continuous.real)  # [1/s]
    # The vehicle's own modes (not the filters', which see the exact response): the road's
    # first-order hold errs by O((f dt)^2) on them, 0.3 % at f dt = 0.06.
    fastest_hz = np.max(np.abs(np.linalg.eigvals(linear.A))) / (2 * np.pi)
    tail_s = _SETTLED_TIME_CONSTANTS / slowest_rate if slowest_rate > 0 else np.inf
    if not tail_s <= _MAX_TAIL_S:
        raise ValueError(
            f"vehicle {vehicle.name!r} is too lightly damped: its response "
            f"takes {tail_s:.3g} s to settle (at most {_MAX_TAIL_S:g} s)"
        )
    if not fastest_hz * dt_s <= _MAX_MODE_HZ_DT:
        raise ValueError(
            f"vehicle {vehicle.name!r} has a mode at {fastest_hz:.3g} Hz, too fast "
            f"for road samples every {dt_s:g} s (at most "
            f"{_MAX_MODE_HZ_DT / dt_s:g} Hz): use a smaller dt_s"
        )
    n, p = A.shape[0], B.shape[1]
    # Franklin-Powell triangle hold: expm of [[A dt, B dt, 0], [0, 0, I], [0, 0, 0]].
    block = np.zeros((n + 2 * p, n + 2 * p))
    block[:n, :n] = A * dt_s
    block[:n, n : n + p] = B * dt_s
    block[n : n + p, n + p :] = np.eye(p)
    E = scipy.linalg.expm(block)
    Phi, Gamma1, Gamma2 = E[:n, :n], E[:n, n : n + p], E[:n, n + p :]
    # x[k+1] = Phi x[k] + (Gamma1 - Gamma2) u[k] + Gamma2 u[k+1]; with xi = x - Gamma2 u this is
    # xi[k+1] = Phi xi[k] + b u[k], y = C xi + d u: strictly causal, no look-ahead.
    b = Phi @ Gamma2 + Gamma1 - Gamma2
    d = C @ Gamma2 + D
    eigenvalues = np.exp(continuous * dt_s)
    residual = np.abs(Phi @ V - V * eigenvalues).max() / max(np.abs(V).max(), 1e-300)
    if not residual < 1e-8:
        raise ValueError(
            f"vehicle {vehicle.name!r}: its modes cannot be separated (repeated "
            "modes in the body and wheels); change a parameter slightly"
        )
    keep = continuous.imag >= -1e-9  # one mode of each conjugate pair, and the real ones
    beta = np.linalg.solve(V, b)[keep]
    gamma = (C @ V)[:, keep] * np.where(continuous[keep].imag > 1e-9, 2.0, 1.0)
    seen = gamma != 0
    support = np.zeros((len(gamma), max(int(seen.sum(axis=1).max()), 1)), dtype=np.int64)
    for o, row in enumerate(seen):
        support[o, : row.sum()] = np.flatnonzero(row)
    return DiscreteRideModel(
        dt_s,
        eigenvalues[keep].astype(complex),
        beta.astype(complex),
        gamma.astype(complex),
        d.astype(float),
        tail_s,
        support,
        seen.sum(axis=1).astype(np.int64),
    )


@dataclass
class RideResult:
    """Per-crossing ride metrics, one array entry per crossing, and if asked time histories.

    ``metrics``: ``{name: array}`` with ``<occupant>_<metric>`` for each occupant output and
    metric of :data:`OCCUPANT_METRICS`, ``<axle>_<metric>`` for each axle and metric of
    :data:`AXLE_METRICS`, and ``rated_<metric>``: the worst (largest) of the vehicle's rated
    occupant outputs (the driver's seat of a car, the passengers of a bus). ``window_s``:
    the evaluation window [s] (module docstring); ``crossing_time_s``: from the front axle at
    the leading edge to the last axle at the trailing edge [s]. ``histories``: per crossing,
    ``time_s`` and every output (``<occupant>_accel_ms2``, ``_jerk_ms3``,
    ``_weighted_accel_ms2``, ``<axle>_suspension_travel_m``, ``_tyre_force_n``), when kept.
    """

    occupants: tuple
    axles: tuple
    rated: tuple
    metrics: dict
    window_s: np.ndarray
    crossing_time_s: np.ndarray
    histories: dict | None = field(default=None, repr=False)

    def __getitem__(self, name) -> np.ndarray:
        try:
            return self.metrics[name]
        except KeyError:
            raise KeyError(f"no metric {name!r}; known: {', '.join(self.metrics)}") from None

    def to_pandas(self) -> pd.DataFrame:
        """One row per crossing, one column per metric, then the window and crossing time."""
        return pd.DataFrame(
            {**self.metrics, "window_s": self.window_s, "crossing_time_s": self.crossing_time_s}
        )

    def records(self) -> list[dict]:
        """One plain dict per crossing (for JSON)."""
        return [
            {k: (v.item() if hasattr(v, "item") else v) for k, v in row.items()}
            for row in self.to_pandas().to_dict("records")
        ]


def output_names(vehicle: LinearVehicle) -> list[str]:
    """Names of the rows of :func:`ride_state_space`'s outputs, as in
    :attr:`RideResult.histories`."""
    k = vehicle.occupants
    return (
        [f"{o}_accel_ms2" for o in k]
        + [f"{o}_jerk_ms3" for o in k]
        + [f"{a}_suspension_travel_m" for a in vehicle.axle_names]
        + [f"{a}_tyre_force_n" for a in vehicle.axle_names]
        + [f"{o}_weighted_accel_ms2" for o in k]
    )


def evaluate_road_input(
    vehicle: VehicleModel,
    road_z_m: Sequence[ArrayLike],
    n_exit: ArrayLike,
    dt_s: float = DEFAULT_DT_S,
    keep_histories: bool = False,
) -> RideResult:
    """Ride metrics of crossings given as sampled road elevations under each axle.

    The response is sampled every ``dt_s`` until ``_FREE_FINE_S`` after the last axle's
    trailing edge (the wheel-hop transients), then every ``_FREE_DT_S`` in the free decay to
    the end of the window, each coarse sample at the middle of the interval it stands for (a
    midpoint rule for the ISO integrals). Both grids are exact at their samples: no input
    acts between them. The window is rounded up to the coarse grid; ``window_s`` is the one
    used.

    Parameters
    ----------
    vehicle : a model of :mod:`humpsim.vehicles`
    road_z_m : sequence of 2-D arrays [axles, samples]
        Road elevation under each axle [m] of each crossing, sampled every ``dt_s`` from the
        front axle at the hump's leading edge to the last axle at the trailing edge
        (samples past it are taken as z = 0). A 1-D array is one axle.
    n_exit : array of int [n]
        Samples from the front axle at the leading edge to the last axle at the trailing edge.
    dt_s : float
        Sample interval [s].
    keep_histories : bool
        Keep each crossing's time histories.
    """
    rows = [np.atleast_2d(np.asarray(r, dtype=float)) for r in road_z_m]
    axles = len(linear_model(vehicle).axle_names)
    if any(r.shape[0] != axles for r in rows):
        raise ValueError(
            f"vehicle {vehicle.name!r} has {axles} axles, a road input has "
            f"{next(r.shape[0] for r in rows if r.shape[0] != axles)}"
        )
    lengths = np.array([r.shape[1] for r in rows], dtype=np.int64)
    # Every sample of a row as the axle's stretch on the hump.
    values = np.concatenate([r[a] for a in range(axles) for r in rows]) if rows else np.zeros(0)
    start = (np.cumsum(np.tile(lengths, axles)) - np.tile(lengths, axles)).reshape(axles, -1)
    road = AxleRoad(values, start, np.zeros_like(start), np.tile(lengths, (axles, 1)))
    return _evaluate_flat_road(vehicle, road, n_exit, dt_s, keep_histories)


@dataclass(frozen=True)
class AxleRoad:
    """The road under each axle of a batch of crossings, only where the axle is on the hump.

    For axle a and crossing i, samples k = ``first[a, i]`` .. ``first[a, i] + count[a, i] - 1``
    (k counted from the front axle at the leading edge) have elevations
    ``values[start[a, i]:start[a, i] + count[a, i]]`` [m]; every other sample is 0 (off the
    hump). Arrays ``start``, ``first``, ``count``: int [axles, crossings].
    """

    values: np.ndarray
    start: np.ndarray
    first: np.ndarray
    count: np.ndarray


def _evaluate_flat_road(vehicle, road: AxleRoad, n_exit, dt_s, keep_histories):
    """:func:`evaluate_road_input` of crossings whose road under each axle is ``road``."""
    model = discretise(vehicle, float(dt_s))
    linear = linear_model(vehicle)
    n_exit = np.asarray(n_exit, dtype=np.int64)
    if np.any(n_exit < _MIN_SAMPLES_ON_HUMP):
        worst = int(np.argmin(n_exit))
        raise ValueError(
            f"dt_s = {dt_s:g} s is too coarse: a crossing of "
            f"{n_exit[worst] * dt_s:.3g} s needs at least {_MIN_SAMPLES_ON_HUMP} "
            f"samples on the hump"
        )
    # An even stride puts each coarse sample exactly in the middle of its interval.
    stride = max(2 * int(round(_FREE_DT_S / (2 * dt_s))), 2)
    tail = int(np.ceil(model.tail_s / dt_s))
    fine_extra = min(int(np.ceil(_FREE_FINE_S / dt_s)), tail)
    n_fine = n_exit + 1 + fine_extra
    n_free = np.ceil((n_exit + tail - n_fine) / stride).astype(np.int64)
    length = n_fine + n_free
    n_outputs = model.output_gain.shape[0]
    k, p = len(linear.occupants), len(linear.axle_names)
    if keep_histories and len(n_exit) * int(length.max()) * (n_outputs + 1) > _MAX_SAMPLES:
        raise ValueError("too many samples to keep every history: evaluate fewer crossings")
    histories = np.zeros((len(n_exit), int(length.max()) if keep_histories else 0, n_outputs + 1))
    # The extremes the metrics need: both signs of the accelerations (peak |a| and the
    # largest upward a), |jerk| and |travel|, and the lowest dynamic tyre force of each axle;
    # the weighted accelerations' peaks come with their ISO quantities. Sign 0 is |y|.
    channel_output = np.concatenate(
        [np.repeat(np.arange(k), 2), np.arange(k, 2 * k + p), 2 * k + p + np.arange(p)]
    )
    channel_sign = np.concatenate([np.tile([1.0, -1.0], k), np.zeros(k + p), -np.ones(p)])
    extremes = np.empty((len(n_exit), len(channel_output)))
    iso = np.empty((len(n_exit), k, 4))
    window = np.empty(len(n_exit))
    _ride_kernel(
        road.values,
        road.start.astype(np.int64),
        road.first.astype(np.int64),
        road.count.astype(np.int64),
        n_exit,
        n_fine,
        n_free,
        stride,
        float(dt_s),
        model.eigenvalues,
        model.input_gain,
        model.output_gain,
        model.direct_gain,
        model.support,
        model.support_size,
        channel_output,
        channel_sign,
        k,
        _MTVV_TAU_S,
        extremes,
        iso,
        window,
        histories,
    )
    upward, downward = extremes[:, 0 : 2 * k : 2], extremes[:, 1 : 2 * k : 2]
    peak_accel = np.maximum(upward, downward)
    absolute = extremes[:, 2 * k : 3 * k + p]  # |jerk| of each occupant, |travel| of each axle
    metrics = {}
    for o, name in enumerate(linear.occupants):
        rms, mtvv, vdv, peak_aw = iso[:, o].T
        metrics |= {
            f"{name}_peak_accel_ms2": peak_accel[:, o],
            f"{name}_peak_accel_g": peak_accel[:, o] / STANDARD_GRAVITY_MS2,
            f"{name}_peak_upward_accel_g": upward[:, o] / STANDARD_GRAVITY_MS2,
            f"{name}_peak_weighted_accel_g": peak_aw / STANDARD_GRAVITY_MS2,
            f"{name}_peak_jerk_ms3": absolute[:, o],
            f"{name}_wk_rms_ms2": rms,
            f"{name}_mtvv_ms2": mtvv,
            f"{name}_vdv_ms175": vdv,
            f"{name}_crest_factor": peak_aw / rms,
        }
    for a, name in enumerate(linear.axle_names):
        min_load = linear.static_tyre_load_n[a] - extremes[:, 3 * k + p + a]
        metrics |= {
            f"{name}_suspension_travel_m": absolute[:, k + a],
            f"{name}_min_tyre_load_n": min_load,
            f"{name}_wheel_lift_off": min_load < 0,
        }
    for metric in OCCUPANT_METRICS:
        metrics[f"rated_{metric}"] = np.max(
            [metrics[f"{o}_{metric}"] for o in linear.rated], axis=0
        )
    kept = None
    if keep_histories:
        names = ["time_s", *output_names(linear)]
        kept = {
            name: [histories[i, : length[i], j] for i in range(len(n_exit))]
            for j, name in enumerate(names)
        }
    return RideResult(
        linear.occupants, linear.axle_names, linear.rated, metrics, window, n_exit * dt_s, kept
    )


@numba.njit(cache=True)
def _refined_peak(left, peak, right):
    """Vertex of the parabola through three equally spaced samples around the largest,
    ``peak``; ``peak`` itself where a neighbour is missing (NaN) or the samples are not
    concave."""
    curvature = left - 2.0 * peak + right
    if not (curvature < 0.0):  # also False for a missing (NaN) neighbour
        return peak
    return peak - (right - left) ** 2 / (8.0 * curvature)


@numba.njit(cache=True, error_model="numpy")
def _ride_kernel(
    road,
    road_start,
    road_first,
    road_count,
    n_exit,
    n_fine,
    n_free,
    stride,
    dt,
    lam,
    beta,
    gamma,
    direct,
    support,
    support_size,
    channel_output,
    channel_sign,
    n_weighted,
    tau,
    extremes,
    iso,
    windows,
    histories,
):
    """The recursion, every output and every metric, crossing by crossing.

    Output o is the sum over its ``support[o, :support_size[o]]`` modes of Re(gamma q), plus its
    direct term. extremes[i, c] = the largest ``channel_sign[c] y[channel_output[c]]`` (|y| for
    sign 0), refined by a parabola on the grid where it occurs; the last ``n_weighted`` outputs
    are weighted accelerations, whose iso[i, w] = (a_w, MTVV, VDV, max |a_w|); windows[i] the
    window [s]. ISO integrals use each sample's duration (dt fine, stride dt coarse); MTVV from
    the cumulative energy, linear within a sample, 0 before t = 0.

    Each crossing runs in stages over whole rows of samples: the modal recursion keeps every
    sample's modal state, then each output is one sweep over the samples of its modes'
    contributions (independent from sample to sample, which the compiler can vectorise) and
    each metric one sweep over an output. Done sample by sample, all stages interleaved, the
    same arithmetic took about 1.6x as long.
    """
    m = lam.shape[0]
    n_in = beta.shape[1]
    n_out = gamma.shape[0]
    n_ch = channel_output.shape[0]
    first_weighted = n_out - n_weighted
    keep = histories.shape[1] > 0
    longest = 0
    for i in range(n_fine.shape[0]):
        longest = max(longest, n_fine[i] + n_free[i])
    ends = np.empty(longest + 1)
    energy = np.empty(longest + 1)
    path_re = np.empty((m, longest))  # modal state at every sample, real and imaginary parts
    path_im = np.empty((m, longest))
    y = np.empty((n_out, longest))
    u = np.zeros((n_in, longest))
    lam_stride = lam**stride
    lam_offset = lam ** (stride // 2)
    # lam^j for j = -stride..stride: the fine-grid response around a coarse sample, exactly.
    around = np.empty((2 * stride + 1, m), dtype=np.complex128)
    for j in range(-stride, stride + 1):
        around[j + stride] = lam**j
    q_re = np.empty(m)
    q_im = np.empty(m)
    lam_re, lam_im = lam.real.copy(), lam.imag.copy()
    stride_re, stride_im = lam_stride.real.copy(), lam_stride.imag.copy()
    beta_re, beta_im = beta.real.copy(), beta.imag.copy()
    around_values = np.empty(2 * stride + 1)
    # beta u of each axle's latest input (the same products: a vehicle standing on the hump
    # keeps its input for many samples).
    push_re = np.zeros((n_in, m))
    push_im = np.zeros((n_in, m))
    pushed_by = np.zeros(n_in)
    pushing = np.zeros(n_in, dtype=np.int64)
    for i in range(n_fine.shape[0]):
        fine_n = n_fine[i]
        total = fine_n + n_free[i]
        loaded_n = min(n_exit[i] + 1, fine_n)  # samples an axle can be on the hump
        for a in range(n_in):
            u[a, :loaded_n] = 0.0
            for on_hump in range(road_count[a, i]):
                k = road_first[a, i] + on_hump
                if 0 <= k < loaded_n:
                    u[a, k] = road[road_start[a, i] + on_hump]
        # The modal recursion: q[k + 1] = lam q[k] + beta u[k] on the fine grid, then the free
        # decay, shifted half a stride to the middle of the first coarse interval, lam^stride.
        q_re[:] = 0.0
        q_im[:] = 0.0
        for k in range(fine_n):
            loaded = 0  # axles on the hump at sample k, into pushing[:loaded]
            if k < loaded_n:
                for a in range(n_in):
                    if u[a, k] != 0.0:  # many samples: an axle off the hump
                        if u[a, k] != pushed_by[a]:  # else the vehicle stands still
                            pushed_by[a] = u[a, k]
                            for j in range(m):
                                push_re[a, j] = beta_re[j, a] * u[a, k]
                                push_im[a, j] = beta_im[j, a] * u[a, k]
                        pushing[loaded] = a
                        loaded += 1
            # Each mode once per sample: lam q, then each loaded axle's beta u in axle order
            # (spelt out for none, one and two axles: a loop over them cost more than it does).
            if loaded == 0:
                for j in range(m):
                    path_re[j, k] = q_re[j]
                    path_im[j, k] = q_im[j]
                    re = q_re[j] * lam_re[j] - q_im[j] * lam_im[j]
                    q_im[j] = q_re[j] * lam_im[j] + q_im[j] * lam_re[j]
                    q_re[j] = re
            elif loaded == 1:
                a = pushing[0]
                for j in range(m):
                    path_re[j, k] = q_re[j]
                    path_im[j, k] = q_im[j]
                    re = q_re[j] * lam_re[j] - q_im[j] * lam_im[j]
                    im = q_re[j] * lam_im[j] + q_im[j] * lam_re[j]
                    q_re[j] = re + push_re[a, j]
                    q_im[j] = im + push_im[a, j]
            elif loaded == 2:
                a, b = pushing[0], pushing[1]
                for j in range(m):
                    path_re[j, k] = q_re[j]
                    path_im[j, k] = q_im[j]
                    re = q_re[j] * lam_re[j] - q_im[j] * lam_im[j]
                    im = q_re[j] * lam_im[j] + q_im[j] * lam_re[j]
                    q_re[j] = (re + push_re[a, j]) + push_re[b, j]
                    q_im[j] = (im + push_im[a, j]) + push_im[b, j]
            else:
                for j in range(m):
                    path_re[j, k] = q_re[j]
                    path_im[j, k] = q_im[j]
                    re = q_re[j] * lam_re[j] - q_im[j] * lam_im[j]
                    im = q_re[j] * lam_im[j] + q_im[j] * lam_re[j]
                    for axle in range(loaded):
                        re += push_re[pushing[axle], j]
                        im += push_im[pushing[axle], j]
                    q_re[j] = re
                    q_im[j] = im
        if total > fine_n:
            for j in range(m):
                z = complex(q_re[j], q_im[j]) * lam_offset[j]
                q_re[j], q_im[j] = z.real, z.imag
        for k in range(fine_n, total):
            for j in range(m):
                path_re[j, k] = q_re[j]
                path_im[j, k] = q_im[j]
                re = q_re[j] * stride_re[j] - q_im[j] * stride_im[j]
                im = q_re[j] * stride_im[j] + q_im[j] * stride_re[j]
                if abs(re) < _NEGLIGIBLE and abs(im) < _NEGLIGIBLE:
                    re = im = 0.0
                q_re[j], q_im[j] = re, im
        # Outputs: the direct terms while an axle can be on the hump, then the modes.
        for o in range(n_out):
            row = y[o]
            row[:total] = 0.0
            for a in range(n_in):
                gain = direct[o, a]
                for k in range(loaded_n):
                    row[k] += gain * u[a, k]
            for jj in range(support_size[o]):
                j = support[o, jj]
                g_re, g_im = gamma[o, j].real, gamma[o, j].imag
                for k in range(total):
                    row[k] += g_re * path_re[j, k] - g_im * path_im[j, k]
        # Extremes: the first largest sample of each grid; the fine grid's refined by the
        # parabola through its neighbours (none past the grid's end), the coarse grid's by
        # the fine grid around it, from its modal state.
        for c in range(n_ch):
            row = y[channel_output[c]]
            sign = channel_sign[c]
            top = _first_largest(row, sign, 0, fine_n)
            best = _signed(row[top], sign)
            if top == fine_n - 1:
                refined = best
            else:
                left = _signed(row[top - 1], sign) if top > 0 else np.nan
                refined = _refined_peak(left, best, _signed(row[top + 1], sign))
            if total > fine_n:
                top = _first_largest(row, sign, fine_n, total)
                o = channel_output[c]
                for j in range(2 * stride + 1):
                    acc = 0.0
                    for mode in range(m):
                        z = around[j, mode] * complex(path_re[mode, top], path_im[mode, top])
                        acc += gamma[o, mode].real * z.real - gamma[o, mode].imag * z.imag
                    around_values[j] = _signed(acc, sign)
                peak = np.argmax(around_values)
                if 0 < peak < 2 * stride:
                    fine_peak = _refined_peak(
                        around_values[peak - 1], around_values[peak], around_values[peak + 1]
                    )
                else:
                    fine_peak = around_values[peak]
                refined = max(refined, fine_peak)
            extremes[i, c] = refined
        ends[0] = 0.0
        for k in range(total):
            ends[k + 1] = ends[k] + (dt if k < fine_n else stride * dt)
        window = ends[total]
        windows[i] = window
        for w in range(n_weighted):
            row = y[first_weighted + w]
            sum_sq = 0.0
            sum_quad = 0.0
            peak_aw = 0.0
            running = 0.0
            s = 0  # first sample boundary inside the current MTVV window
            energy[0] = 0.0
            for k in range(total):
                duration = dt if k < fine_n else stride * dt
                aw = row[k]
                aw2 = aw * aw
                sum_sq += aw2 * duration
                sum_quad += aw2 * aw2 * duration
                peak_aw = max(peak_aw, abs(aw))
                energy[k + 1] = energy[k] + aw2 * duration
                begin = ends[k + 1] - tau
                while s < k and ends[s + 1] <= begin:
                    s += 1
                if begin <= 0.0:
                    before = 0.0
                else:
                    fraction = (begin - ends[s]) / (ends[s + 1] - ends[s])
                    before = energy[s] + min(max(fraction, 0.0), 1.0) * (energy[s + 1] - energy[s])
                running = max(running, energy[k + 1] - before)
            iso[i, w, 0] = np.sqrt(sum_sq / window)
            iso[i, w, 1] = np.sqrt(running / tau)
            iso[i, w, 2] = sum_quad**0.25
            iso[i, w, 3] = peak_aw
        if keep:
            for k in range(total):
                histories[i, k, 0] = ends[k] + (0.0 if k < fine_n else (stride // 2) * dt)
                for o in range(n_out):
                    histories[i, k, o + 1] = y[o, k]


@numba.njit(cache=True, inline="always")
def _signed(value, sign):
    """A channel's value of output sample ``value``: ``sign`` times it, or |value| for sign 0."""
    return abs(value) if sign == 0.0 else sign * value


@numba.njit(cache=True)
def _first_largest(row, sign, begin, end):
    """Index of the first largest of ``_signed(row[k], sign)`` for k in ``begin..end - 1``
    (``begin`` if none is larger than -inf, e.g. all NaN); one sweep, the channel's values
    not stored."""
    top = begin
    best = -np.inf
    if sign == 0.0:
        for k in range(begin, end):
            value = abs(row[k])
            if value > best:
                best = value
                top = k
    elif sign == 1.0:  # the same values, without the multiplication
        for k in range(begin, end):
            if row[k] > best:
                best = row[k]
                top = k
    else:
        for k in range(begin, end):
            value = sign * row[k]
            if value > best:
                best = value
                top = k
    return top


def axle_road(
    profile: Profile, front_positions_m: ArrayLike, axle_offsets_m: ArrayLike
) -> np.ndarray:
    """Road elevation [m] under each axle [axles, samples] when the front axle is at
    ``front_positions_m`` [m] past the leading edge (0 off the hump); the profile is
    evaluated only where an axle is on the hump."""
    x = np.asarray(front_positions_m, dtype=float)
    road = np.zeros((len(axle_offsets_m), x.size))
    for a, offset_m in enumerate(axle_offsets_m):
        shifted = x - offset_m
        on_hump = np.flatnonzero((shifted >= 0.0) & (shifted <= profile.length_m))
        road[a, on_hump] = profile.z(shifted[on_hump])
    return road


def constant_speed(
    profile: Profile,
    vehicle: VehicleModel,
    speed_ms: ArrayLike,
    dt_s: float = DEFAULT_DT_S,
    keep_histories: bool = False,
) -> RideResult:
    """Crossings of ``profile`` at constant horizontal speeds ``speed_ms`` [m/s] (the paper's
    case), one per speed; metrics as in :class:`RideResult`."""
    speeds = np.atleast_1d(np.asarray(speed_ms, dtype=float))
    if np.any(~np.isfinite(speeds)) or np.any(speeds <= 0):
        raise ValueError(f"speeds must be positive, got {speeds.tolist()}")
    offsets_m = linear_model(vehicle).axle_offsets_m
    span_m = profile.length_m + offsets_m.max()
    samples = span_m / (speeds * dt_s)
    if samples.sum() > _MAX_SAMPLES:
        raise ValueError(
            f"{samples.sum():.3g} road samples (hump and wheelbase "
            f"{span_m:.3g} m at {speeds.min():.3g} m/s every {dt_s:g} s) exceed "
            f"the limit of {_MAX_SAMPLES:.0e}: use a higher speed or a longer dt"
        )
    n_exit = np.ceil(samples).astype(np.int64)
    counts = n_exit + 1
    step_m = speeds * dt_s
    # One vectorised profile evaluation per axle over the samples it spends on the hump only:
    # sample k of crossing i is at k step_m[i] - offset past the leading edge.
    values, first, count = [], [], []
    for offset_m in offsets_m:
        first_k = np.minimum(np.ceil(offset_m / step_m), counts).astype(np.int64)
        last = np.minimum(np.floor((offset_m + profile.length_m) / step_m), n_exit)
        on_hump = np.maximum(last.astype(np.int64) - first_k + 1, 0)
        values.append(profile.z(_on_hump_positions(step_m, first_k, on_hump, offset_m)))
        first.append(first_k)
        count.append(on_hump)
    return _evaluate_flat_road(
        vehicle, _axle_road(values, first, count), n_exit, dt_s, keep_histories
    )


@numba.njit(cache=True)
def _on_hump_positions(step_m, first, count, offset_m):
    """Positions past the leading edge [m] of an axle ``offset_m`` [m] behind the front one,
    at samples ``first[i]`` .. ``first[i] + count[i] - 1`` of each crossing i whose front
    axle advances ``step_m[i]`` [m] per sample, all crossings in order."""
    positions = np.empty(count.sum())
    n = 0
    for i in range(count.shape[0]):
        for k in range(first[i], first[i] + count[i]):
            positions[n] = k * step_m[i] - offset_m
            n += 1
    return positions


def _axle_road(values, first, count) -> AxleRoad:
    """An :class:`AxleRoad` from per axle: the elevations on the hump [m] of all crossings
    in order, and each crossing's first sample on the hump and number of them."""
    count = np.array(count, dtype=np.int64)
    flat = count.ravel()  # axle by axle, crossings in order: the order of ``values``
    start = (np.cumsum(flat) - flat).reshape(count.shape)
    return AxleRoad(
        np.concatenate(values) if values else np.zeros(0),
        start,
        np.array(first, dtype=np.int64),
        count,
    )


@dataclass(frozen=True)
class SpeedTrace:
    """A vehicle's passage: times [s], positions of its front axle relative to the hump's
    leading edge [m] (increasing in time, from before 0 to past the hump's length plus the
    vehicle's wheelbase) and speeds [m/s] at those times, e.g. a SUMO vehicle's steps. How
    the path runs between the samples is the ``motion`` of :func:`speed_traces`."""

    time_s: np.ndarray
    position_m: np.ndarray
    speed_ms: np.ndarray


MOTIONS = ("hermite", "euler", "ballistic")
"""How a trace's path runs between its samples (the ``motion`` of :func:`speed_traces`):

- ``"hermite"``: the cubic Hermite curve of positions and speeds (exact for constant
  acceleration), for measured traces;
- ``"euler"``: SUMO's default update, which holds the speed of a step over the step and
  advances the position by v dt [1]_: the position is linear in time between samples, at
  the speed of the step's end;
- ``"ballistic"``: SUMO's ``--step-method.ballistic``, constant acceleration within a step
  (the position advances by the mean of the two speeds times dt) [1]_: the Hermite curve,
  which is that parabola; a vehicle that comes to rest within the step (speed 0 at its end,
  less than half the step at its start's speed covered) brakes evenly to a stop where the
  next sample finds it.

References
----------
.. [1] SUMO documentation, Simulation/Basic Definition, "Defining the Integration Method",
   https://sumo.dlr.de/docs/Simulation/Basic_Definition.html
"""

_HERMITE, _EULER, _BALLISTIC = range(3)


def _motion_code(motion):
    if motion not in MOTIONS:
        raise ValueError(f"unknown motion {motion!r} (known: {', '.join(MOTIONS)})")
    return MOTIONS.index(motion)


def speed_traces(
    profile: Profile,
    vehicle: VehicleModel,
    traces: Iterable,
    dt_s: float = DEFAULT_DT_S,
    keep_histories: bool = False,
    motion: str = "hermite",
) -> RideResult:
    """Crossings of ``profile`` along measured or simulated ``traces`` (:class:`SpeedTrace`,
    or anything with its three fields as arrays or lists), e.g. a vehicle that brakes on the
    hump. Between trace points the position follows ``motion`` (:data:`MOTIONS`: the cubic
    Hermite curve of positions and speeds for measured traces, SUMO's own update for SUMO's
    steps, so a step longer than the hump is no loss); samples at a time that does not
    increase are dropped and negative speeds are taken as 0. Each crossing is sampled every
    ``dt_s`` [s] from the front axle's arrival at the leading edge until the last axle has
    left the hump; the other axles follow the front one's path at their offsets."""
    offsets_m = linear_model(vehicle).axle_offsets_m
    length_m = profile.length_m + offsets_m.max()
    samples, offsets, kept, kinematics = _prepare_traces(traces, length_m, motion)
    duration_s = kinematics.exit_time_s - kinematics.entry_time_s
    if np.sum(duration_s) / dt_s > _MAX_SAMPLES:
        raise ValueError(
            f"the traces take {np.sum(duration_s):.3g} s over the hump: more than "
            f"{_MAX_SAMPLES:.0e} samples of {dt_s:g} s"
        )
    n_exit = np.ceil(duration_s / dt_s).astype(np.int64)
    # Each axle's positions on the hump, then the profile once over all of them.
    shape = (len(offsets_m), len(kept))
    start, first, count = (np.empty(shape, dtype=np.int64) for _ in range(3))
    on_hump_m = np.empty(len(offsets_m) * int(n_exit.sum() + len(kept)))
    used = _path_on_hump(
        samples,
        offsets,
        kept,
        kinematics.entry_time_s,
        float(dt_s),
        n_exit + 1,
        _motion_code(motion),
        offsets_m,
        profile.length_m,
        on_hump_m,
        start,
        first,
        count,
    )
    road = AxleRoad(profile.z(on_hump_m[:used]), start, first, count)
    return _evaluate_flat_road(vehicle, road, n_exit, dt_s, keep_histories)


@numba.njit(cache=True)
def _path_on_hump(
    samples,
    offsets,
    kept,
    entry_time,
    dt,
    row_lengths,
    motion,
    axle_offsets,
    length_m,
    on_hump_m,
    start,
    first,
    count,
):
    """Where each axle is on the hump along the path of each prepared trace
    (:func:`_prepare_traces`, ``motion`` an index of :data:`MOTIONS`).

    Trace i's front axle is at the path's position at ``entry_time[i] + dt k`` [s],
    k < ``row_lengths[i]`` (clipped at 0: the first sample may land a hair before the edge);
    axle a ``axle_offsets[a]`` [m] behind it. The path is non-decreasing, so each axle is on
    the hump (0 <= x <= ``length_m`` [m] past the leading edge) for one run of samples: its
    first sample k into ``first[a, i]``, their number into ``count[a, i]`` (0, 0 if none) and
    their positions past the leading edge [m] into ``on_hump_m`` from ``start[a, i]``, trace
    by trace. Returns the number of positions written."""
    longest = 0
    for i in range(offsets.shape[0]):
        longest = max(longest, row_lengths[i])
    front = np.empty(longest)
    n = 0
    for i in range(offsets.shape[0]):
        begin, stop = offsets[i], offsets[i] + kept[i]
        t, x, v = samples[0, begin:stop], samples[1, begin:stop], samples[2, begin:stop]
        rows = row_lengths[i]
        before = np.searchsorted(t, entry_time[i], side="right")
        for k in range(rows):
            query = entry_time[i] + dt * k
            before = _samples_up_to(t, query, before)
            interval = min(max(before - 1, 0), t.shape[0] - 2)  # as _interval
            front[k] = max(_path_in(t, x, v, query, motion, interval), 0.0)
        for a in range(axle_offsets.shape[0]):
            offset = axle_offsets[a]
            k = 0
            while k < rows and not (front[k] - offset >= 0.0):
                k += 1
            start[a, i] = n
            first[a, i] = k
            while k < rows and front[k] - offset <= length_m:
                on_hump_m[n] = front[k] - offset
                n += 1
                k += 1
            count[a, i] = n - start[a, i]
            if count[a, i] == 0:
                first[a, i] = 0
    return n


@dataclass(frozen=True)
class TraceKinematics:
    """Kinematics of speed traces over a hump of length L [m], arrays of one value per trace.

    ``entry_time_s``, ``exit_time_s`` [s]: when the path of :func:`speed_traces` (its
    ``motion``, :data:`MOTIONS`) reaches x = 0 and x = L.
    ``min_speed_ms`` [m/s]: the lowest speed on the hump. Hermite: of the speeds interpolated
    linearly in position at x = 0 and x = L and the trace's speeds at positions strictly
    inside (0, L). Euler: of the held speeds of the steps the vehicle spends partly on the
    hump. Ballistic: of the path's speeds at entry and exit and the trace's speeds strictly
    inside (the speed is linear in time within a step).
    """

    entry_time_s: np.ndarray
    exit_time_s: np.ndarray
    min_speed_ms: np.ndarray


def trace_kinematics(traces: Iterable, length_m: float, motion: str = "hermite") -> TraceKinematics:
    """Entry and exit times and minimum speed (:class:`TraceKinematics`) of ``traces``
    (:class:`SpeedTrace`) over a hump ``length_m`` [m] long, the traces prepared as in
    :func:`speed_traces` with the same ``motion``."""
    return _prepare_traces(traces, length_m, motion)[3]


_CROSSING_GRID = 64  # intervals of a trace step searched for a crossing: see _crossing_time

# The path's helpers (_interval, _samples_up_to, _stop_time, _path, _path_in, _path_speed,
# _hermite, _hermite_in, _speed_at, _crossing_time) are inlined into the kernels (numba's
# inline="always": the same operations, the same floats): as calls they took 9/10 of
# _path_on_hump's time (one call per 2 ms sample) and of _trace_kernel's.


def _prepare_traces(traces, length_m, motion="hermite"):
    """Check ``traces`` and prepare them, laid one after another, in one compiled pass.

    Returns ``samples`` [3, N] (times [s], positions [m], speeds [m/s]; trace i's prepared
    samples are columns ``offsets[i]`` to ``offsets[i] + kept[i]``), ``offsets``, ``kept`` and
    the :class:`TraceKinematics` along the path of ``motion`` (:data:`MOTIONS`).
    """
    code = _motion_code(motion)
    length_m = float(length_m)
    traces = list(traces)
    columns = [
        [getattr(trace, name) for trace in traces] for name in ("time_s", "position_m", "speed_ms")
    ]
    counts = np.array([[len(a) for a in column] for column in columns], dtype=np.int64).reshape(
        3, -1
    )
    if np.any(counts != counts[0]) or np.any(counts[0] == 0):
        raise ValueError("a trace needs as many times as positions and speeds, at least one")
    t, x, v = (_laid_end_to_end(column, int(counts[0].sum())) for column in columns)
    counts = counts[0]
    offsets = np.cumsum(counts) - counts
    first, last = x[offsets], x[offsets + counts - 1]
    outside = ~((first <= 0) & (last >= length_m))
    if np.any(outside):
        i = int(np.argmax(outside))
        raise ValueError(
            f"a trace must run from before the hump (x <= 0) to past it "
            f"(x >= {length_m} m); it spans {first[i]:.2f}..{last[i]:.2f} m"
        )
    samples = np.empty((3, len(t)))
    kept = np.empty(len(traces), dtype=np.int64)
    kinematics = np.empty((3, len(traces)))
    _trace_kernel(t, x, v, offsets, counts, length_m, samples, kept, kinematics, code)
    if np.any(kept < 2):
        raise ValueError("a trace needs samples at two or more increasing times")
    return samples, offsets, kept, TraceKinematics(*kinematics)


def _laid_end_to_end(column, size):
    """One float array [size] of a column of traces' sequences laid one after another: from
    lists (SUMO's traces arrive as lists) by one iteration over all their numbers, half the
    time of converting each list to an array first; arrays as they are."""
    if all(isinstance(values, np.ndarray) for values in column):
        return np.concatenate(column, dtype=float) if column else np.zeros(0)
    return np.fromiter(itertools.chain.from_iterable(column), dtype=float, count=size)


@numba.njit(cache=True)
def _trace_kernel(t, x, v, offsets, counts, length_m, samples, kept, kinematics, motion):
    """Per trace i (``counts[i]`` samples from ``offsets[i]`` of times ``t`` [s], positions
    ``x`` [m], speeds ``v`` [m/s]): the samples at increasing times, speeds clamped at 0, into
    ``samples`` from ``offsets[i]`` (``kept[i]`` of them), then ``kinematics[:, i]`` = entry
    time [s], exit time [s] and minimum speed [m/s] over a hump ``length_m`` [m] long
    (:class:`TraceKinematics`) along the path of ``motion`` (an index of :data:`MOTIONS`);
    NaN for a trace of fewer than two kept samples."""
    grid = np.empty((2, _CROSSING_GRID + 1))
    for i in range(offsets.shape[0]):
        start = offsets[i]
        n = 0
        for j in range(start, start + counts[i]):
            # A repeated time (a stop recorded twice, say) would make an empty interval:
            # the first sample at that time is kept.
            if n == 0 or t[j] > samples[0, start + n - 1]:
                samples[0, start + n] = t[j]
                samples[1, start + n] = x[j]
                samples[2, start + n] = max(v[j], 0.0)
                n += 1
        kept[i] = n
        if n < 2:
            kinematics[:, i] = np.nan
            continue
        tk, xk, vk = (
            samples[0, start : start + n],
            samples[1, start : start + n],
            samples[2, start : start + n],
        )
        entry = _crossing_time(tk, xk, vk, 0.0, grid, motion)
        exit_ = _crossing_time(tk, xk, vk, length_m, grid, motion)
        kinematics[0, i] = entry
        kinematics[1, i] = exit_
        if motion == _EULER:
            # The speed is the chord's over each step: the lowest of the steps on the hump.
            lowest = np.inf
            for j in range(n - 1):
                if xk[j + 1] > 0.0 and xk[j] < length_m:
                    lowest = min(lowest, (xk[j + 1] - xk[j]) / (tk[j + 1] - tk[j]))
        elif motion == _BALLISTIC:
            lowest = min(
                _path_speed(tk, xk, vk, entry, motion), _path_speed(tk, xk, vk, exit_, motion)
            )
        else:
            lowest = min(_speed_at(xk, vk, 0.0), _speed_at(xk, vk, length_m))
        if motion != _EULER:
            for j in range(n):
                if 0.0 < xk[j] < length_m:
                    lowest = min(lowest, vk[j])
        kinematics[2, i] = lowest


@numba.njit(cache=True, inline="always")
def _interval(t, query):
    """The index k of the sample interval [t[k], t[k + 1]] holding ``query`` (the first or
    last interval beyond the ends)."""
    return min(max(np.searchsorted(t, query, side="right") - 1, 0), t.shape[0] - 2)


@numba.njit(cache=True, inline="always")
def _samples_up_to(t, query, known):
    """``np.searchsorted(t, query, side="right")``, the number of samples of ``t`` at or
    before ``query``, given ``known`` of them at or before an earlier query: a walk forward
    from there, which a sweep of increasing queries (a few per trace step) needs instead of
    a search each."""
    n = known
    while n < t.shape[0] and t[n] <= query:
        n += 1
    return n


@numba.njit(cache=True, inline="always")
def _stop_time(x, v, h, k):
    """Within a ballistic step k of ``h`` [s] that ends at rest having covered less than
    half the step at its start speed: the time [s] into the step at which an even
    deceleration stops the vehicle where the next sample finds it; else infinity."""
    covered = x[k + 1] - x[k]
    if v[k + 1] == 0.0 and v[k] > 0.0 and covered < 0.5 * v[k] * h:
        return 2.0 * covered / v[k]
    return np.inf


@numba.njit(cache=True, inline="always")
def _path(t, x, v, query, motion):
    """Position [m] at time ``query`` [s] along the path of samples ``t`` [s], ``x`` [m],
    ``v`` [m/s] moving as ``motion`` (an index of :data:`MOTIONS`)."""
    return _path_in(t, x, v, query, motion, _interval(t, query))


@numba.njit(cache=True, inline="always")
def _path_in(t, x, v, query, motion, k):
    """:func:`_path` at ``query`` [s] in its sample interval ``k`` (:func:`_interval`)."""
    h = t[k + 1] - t[k]
    if motion == _EULER:
        return x[k] + (x[k + 1] - x[k]) * (query - t[k]) / h
    if motion == _BALLISTIC:
        stop = _stop_time(x, v, h, k)
        if stop < np.inf:
            tau = min(max(query - t[k], 0.0), stop)
            return x[k] + v[k] * tau - 0.5 * v[k] / stop * tau**2
    return _hermite_in(t, x, v, query, k)


@numba.njit(cache=True, inline="always")
def _path_speed(t, x, v, query, motion):
    """Speed [m/s] at time ``query`` [s] along the path of :func:`_path`."""
    k = _interval(t, query)
    h = t[k + 1] - t[k]
    if motion == _EULER:
        return (x[k + 1] - x[k]) / h
    s = (query - t[k]) / h
    if motion == _BALLISTIC:
        stop = _stop_time(x, v, h, k)
        if stop < np.inf:
            return max(v[k] * (1.0 - (query - t[k]) / stop), 0.0)
    d00, d10 = 6 * s**2 - 6 * s, 3 * s**2 - 4 * s + 1
    d01, d11 = 6 * s - 6 * s**2, 3 * s**2 - 2 * s
    return (d00 * x[k] + d01 * x[k + 1]) / h + d10 * v[k] + d11 * v[k + 1]


@numba.njit(cache=True, inline="always")
def _hermite(t, x, v, query):
    """Cubic Hermite interpolation [m] of positions ``x`` [m] with slopes ``v`` [m/s] at
    increasing times ``t`` [s], evaluated at ``query`` [s] (extrapolated by the end cubics)."""
    return _hermite_in(t, x, v, query, _interval(t, query))


@numba.njit(cache=True, inline="always")
def _hermite_in(t, x, v, query, k):
    """:func:`_hermite` at ``query`` [s] in its sample interval ``k`` (:func:`_interval`)."""
    h = t[k + 1] - t[k]
    s = (query - t[k]) / h
    h00, h10 = (1 + 2 * s) * (1 - s) ** 2, s * (1 - s) ** 2
    h01, h11 = s**2 * (3 - 2 * s), s**2 * (s - 1)
    return h00 * x[k] + h10 * h * v[k] + h01 * x[k + 1] + h11 * h * v[k + 1]


@numba.njit(cache=True, inline="always")
def _crossing_time(t, x, v, target_m, grid, motion):
    """First time [s] the path (``motion``, :func:`_path`) reaches ``target_m`` [m]: inside
    the trace interval where it is crossed, on a grid of 1/64 of the interval, then linearly
    and by two Newton steps along the path within that grid cell (the path is nearly straight
    over 1/64 of a SUMO step: the result is exact to rounding for Euler's straight steps and
    to far below a microsecond otherwise, also at 1 s steps). ``grid`` [2, 65] is scratch
    space."""
    k = min(max(np.searchsorted(x, target_m), 1), t.shape[0] - 1)
    step = (t[k] - t[k - 1]) / _CROSSING_GRID
    for j in range(_CROSSING_GRID + 1):
        grid[0, j] = t[k] if j == _CROSSING_GRID else j * step + t[k - 1]  # as np.linspace
        grid[1, j] = _path(t, x, v, grid[0, j], motion)
    j = np.searchsorted(grid[1], target_m)
    if j == 0:
        return grid[0, 0]
    if j > _CROSSING_GRID:
        return grid[0, _CROSSING_GRID]
    low, high = grid[0, j - 1], grid[0, j]
    time_s = low + (target_m - grid[1, j - 1]) / max(grid[1, j] - grid[1, j - 1], 1e-300) * (
        high - low
    )
    for _ in range(2):
        speed = _path_speed(t, x, v, time_s, motion)
        if not speed > 0.0:
            break
        time_s = min(max(time_s - (_path(t, x, v, time_s, motion) - target_m) / speed, low), high)
    return time_s


@numba.njit(cache=True, inline="always")
def _speed_at(x, v, target_m):
    """Speed [m/s] interpolated linearly in position at ``target_m`` [m], constant past the
    ends (as ``np.interp``)."""
    k = min(max(np.searchsorted(x, target_m, side="right"), 1), x.shape[0] - 1)
    span = x[k] - x[k - 1]
    if not span > 0.0:
        return v[k]
    fraction = min(max((target_m - x[k - 1]) / span, 0.0), 1.0)
    return v[k - 1] + fraction * (v[k] - v[k - 1])


def load_compiled_code() -> None:
    """Load every compiled function of the solver (from numba's cache, compiling it the first
    time): about 0.2 s of numba's own start-up in each process, paid here, e.g. once by a
    process that forks runs. Done on a quarter car and hump no run uses: the caches of the
    models and designs a run does use still start cold."""
    vehicle = get_vehicle("motorcycle", model="quarter-car")
    profile = make_profile("circular", 0.05, 2.0)
    constant_speed(profile, vehicle, [5.0])
    trace = SpeedTrace(np.array([0.0, 1.0, 2.0]), np.array([-4.0, 1.0, 6.0]), np.full(3, 5.0))
    speed_traces(profile, vehicle, [trace], motion="euler")
    trace_kinematics([trace], profile.length_m, motion="euler")


def rigid_peaks(profile: Profile, speed_ms: ArrayLike) -> tuple[np.ndarray, np.ndarray]:
    """Rigid follower (the body follows the road exactly at constant speed V [m/s]):
    peak |a| = max |z''| V^2 [m/s^2] and peak |jerk| = max |z'''| V^3 [m/s^3], over the
    hump's interior (slope jumps at C0 edges give impulses the follower cannot represent).

    Returns (peak_accel_ms2, peak_jerk_ms3) arrays over ``speed_ms``.
    """
    x = np.unique(np.concatenate([np.linspace(0, profile.length_m, 4001), profile.breakpoints_m]))
    _, _, d2z, d3z = profile.derivatives(x)
    v = np.asarray(speed_ms, dtype=float)
    return np.max(np.abs(d2z)) * v**2, np.max(np.abs(d3z)) * v**3
