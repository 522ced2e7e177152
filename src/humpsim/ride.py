"""Ride model: the rigid follower and the exact, batched quarter-car solver.

Quarter car (seed paper [1] section 4.2, equations restored in shared/reference/paper-notes.md),
state x = [ys, ys', yu, yu'] [m, m/s], road elevation z under the tyre [m]::

    ms ys'' = -ks (ys - yu) - cs (ys' - yu')
    mu yu'' =  ks (ys - yu) + cs (ys' - yu') - kt (yu - z)

Outputs per crossing: sprung acceleration a_s = ys'' [m/s^2] (what occupants feel), its jerk
j_s = d a_s / dt [m/s^3] taken from the state (j_s = -(ks (ys' - yu') + cs (a_s - a_u)) / ms, no
differencing), suspension travel ys - yu [m], dynamic tyre force kt (z - yu) [N], and a_s
weighted by ISO 2631-1 Wk [m/s^2] (the filter is cascaded to the quarter car, so the weighting
is applied to the continuous response, not to samples of it).

Solver. The road elevation is sampled every ``dt_s`` and taken as linear in between
(first-order hold). For that input the cascade quarter car + Wk is discretised exactly, once per
(vehicle, dt), with one matrix exponential of a block matrix (as python-control's
``forced_response``), and diagonalised: each mode is then a one-term complex recursion, and
the outputs are fixed combinations of the modes. One compiled pass per crossing (numba) runs the
recursion and takes every metric on the fly, so nothing of size crossings x samples is stored.
After the wheel has left the hump and its wheel-hop transient has died out (0.25 s), the road
is flat and the response is a free decay: the modes are then advanced 20 ms at a time, which is
just as exact at the samples and ten times cheaper. Peaks between samples are found by a
parabola through the three samples around the largest one.

Evaluation window: from the wheel's arrival at the hump's leading edge (t = 0, the system at
rest) until three time constants of the slowest mode of quarter car and Wk filter after the
wheel leaves the trailing edge (the response has decayed to 5 %): ``tail_s``. The ISO 2631
quantities (a_w, MTVV, VDV, crest factor) are taken over this window.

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
from dataclasses import dataclass, field, fields

import numba
import numpy as np
import pandas as pd
import scipy.linalg
from scipy.integrate import solve_ivp

from . import comfort
from .comfort import STANDARD_GRAVITY_MS2
from .profiles import Profile
from .vehicles import QuarterCar

DEFAULT_DT_S = 0.002
"""Sample interval [s] of the production solver: 500 Hz, 50 samples per wheel-hop period."""

OUTPUTS = ("accel_ms2", "jerk_ms3", "suspension_travel_m", "tire_force_n", "weighted_accel_ms2")
"""Time histories the solver returns, in this order."""

_SETTLED_TIME_CONSTANTS = 3.0  # e^-3 = 5 %: the window's tail after the trailing edge
_MAX_TAIL_S = 60.0  # a vehicle that rings longer is not a road vehicle (or a typo)
_MIN_SAMPLES_ON_HUMP = 4  # fewer do not resolve the hump at all; the solver refuses
_FREE_FINE_S = 0.25  # fine sampling past the trailing edge: wheel hop (~10 Hz) has decayed
_FREE_DT_S = 0.02  # sampling of the free decay after that: 50 per body period (~1 Hz)
_MTVV_TAU_S = 1.0  # ISO 2631-1 running r.m.s. integration time


def quarter_car_state_space(vehicle: QuarterCar):
    """Continuous state space (A [4x4], B [4x1]) of the quarter car, input z [m].

    State [ys, ys', yu, yu'] in m and m/s; equations in the module docstring.
    """
    ms, mu, ks, cs, kt = (vehicle.ms_kg, vehicle.mu_kg, vehicle.ks_n_m, vehicle.cs_ns_m,
                          vehicle.kt_n_m)
    A = np.array([[0.0, 1.0, 0.0, 0.0],
                  [-ks / ms, -cs / ms, ks / ms, cs / ms],
                  [0.0, 0.0, 0.0, 1.0],
                  [ks / mu, cs / mu, -(ks + kt) / mu, -cs / mu]])
    B = np.array([[0.0], [0.0], [0.0], [kt / mu]])
    return A, B


def ride_state_space(vehicle: QuarterCar):
    """Quarter car cascaded with the ISO 2631-1 Wk filter: (A, B, C, D), outputs ``OUTPUTS``.

    States: the four of :func:`quarter_car_state_space`, then the filter's. Input z [m].
    """
    A, B = quarter_car_state_space(vehicle)
    accel = A[1:2]  # a_s = row 2 of A times x; no direct term from z
    jerk, jerk_d = accel @ A, accel @ B
    travel = np.array([[1.0, 0.0, -1.0, 0.0]])
    tire, tire_d = np.array([[0.0, 0.0, -vehicle.kt_n_m, 0.0]]), np.array([[vehicle.kt_n_m]])
    Aw, Bw, Cw, Dw = comfort.weighting_state_space("Wk")
    n, m = A.shape[0], Aw.shape[0]
    A_full = np.block([[A, np.zeros((n, m))], [Bw @ accel, Aw]])
    B_full = np.vstack([B, np.zeros((m, 1))])
    pad = np.zeros((1, m))
    C_full = np.vstack([np.hstack([accel, pad]), np.hstack([jerk, pad]),
                        np.hstack([travel, pad]), np.hstack([tire, pad]),
                        np.hstack([Dw @ accel, Cw])])
    D_full = np.vstack([[0.0], jerk_d, [0.0], tire_d, [0.0]])
    return A_full, B_full, C_full, D_full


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
    input_gain: np.ndarray = field(repr=False)  # beta, complex [m]
    output_gain: np.ndarray = field(repr=False)  # gamma, complex [5, m]
    direct_gain: np.ndarray = field(repr=False)  # d, real [5]
    tail_s: float


@functools.lru_cache(maxsize=64)
def discretise(vehicle: QuarterCar, dt_s: float = DEFAULT_DT_S) -> DiscreteRideModel:
    """Discretise the ride model of ``vehicle`` exactly for a road input linear over each
    ``dt_s`` [s]; see the module docstring. Cached: one matrix exponential per (vehicle, dt)."""
    A, B, C, D = ride_state_space(vehicle)
    slowest_rate = -np.max(np.linalg.eigvals(A).real)  # [1/s]
    tail_s = _SETTLED_TIME_CONSTANTS / slowest_rate
    if not tail_s <= _MAX_TAIL_S:
        raise ValueError(f"vehicle {vehicle.name!r} is too lightly damped: its response "
                         f"takes {tail_s:.3g} s to settle (at most {_MAX_TAIL_S:g} s)")
    n = A.shape[0]
    # Franklin-Powell triangle hold: expm of [[A dt, B dt, 0], [0, 0, I], [0, 0, 0]].
    block = np.zeros((n + 2, n + 2))
    block[:n, :n] = A * dt_s
    block[:n, n] = B[:, 0] * dt_s
    block[n, n + 1] = 1.0
    E = scipy.linalg.expm(block)
    Phi, Gamma1, Gamma2 = E[:n, :n], E[:n, n], E[:n, n + 1]
    # x[k+1] = Phi x[k] + (Gamma1 - Gamma2) u[k] + Gamma2 u[k+1]; with xi = x - Gamma2 u this is
    # xi[k+1] = Phi xi[k] + b u[k], y = C xi + d u: strictly causal, no look-ahead.
    b = Phi @ Gamma2 + Gamma1 - Gamma2
    d = C @ Gamma2 + D[:, 0]
    eigenvalues, V = np.linalg.eig(Phi)
    keep = eigenvalues.imag >= -1e-12  # one mode of each conjugate pair, and the real ones
    beta = np.linalg.solve(V, b)[keep]
    gamma = (C @ V)[:, keep] * np.where(eigenvalues[keep].imag > 1e-12, 2.0, 1.0)
    return DiscreteRideModel(dt_s, eigenvalues[keep].astype(complex), beta.astype(complex),
                             gamma.astype(complex), d.astype(float), tail_s=tail_s)


@dataclass
class RideResult:
    """Per-crossing ride metrics (arrays of one value per crossing) and, if asked, histories.

    Attributes (units in the names): ``peak_accel_ms2``, ``peak_accel_g``, ``peak_jerk_ms3``,
    ``max_suspension_travel_m``, ``min_tire_load_n`` (static plus dynamic; below zero the wheel
    leaves the road: ``wheel_lift_off``), ``wk_rms_ms2``, ``mtvv_ms2``, ``vdv_ms175``,
    ``crest_factor``, ``comfort_band`` (ISO 2631-1 Annex C label of ``wk_rms_ms2``),
    ``window_s`` (the evaluation window, module docstring), ``crossing_time_s`` (leading to
    trailing edge). ``histories``: per crossing, time [s] and ``OUTPUTS`` arrays, when kept.
    """

    peak_accel_ms2: np.ndarray
    peak_accel_g: np.ndarray
    peak_jerk_ms3: np.ndarray
    max_suspension_travel_m: np.ndarray
    min_tire_load_n: np.ndarray
    wheel_lift_off: np.ndarray
    wk_rms_ms2: np.ndarray
    mtvv_ms2: np.ndarray
    vdv_ms175: np.ndarray
    crest_factor: np.ndarray
    comfort_band: np.ndarray
    window_s: np.ndarray
    crossing_time_s: np.ndarray
    histories: dict | None = field(default=None, repr=False)

    def to_pandas(self) -> pd.DataFrame:
        """One row per crossing, one column per metric."""
        return pd.DataFrame({f.name: getattr(self, f.name) for f in fields(self)
                             if f.name != "histories"})

    def records(self) -> list[dict]:
        """One plain dict per crossing (for JSON)."""
        return [{k: (v.item() if hasattr(v, "item") else v) for k, v in row.items()}
                for row in self.to_pandas().to_dict("records")]


def evaluate_road_input(vehicle: QuarterCar, road_z_m, n_exit, dt_s=DEFAULT_DT_S,
                        keep_histories=False) -> RideResult:
    """Ride metrics of crossings given as sampled road elevations.

    The response is sampled every ``dt_s`` until ``_FREE_FINE_S`` after the trailing edge (the
    wheel-hop transients), then every ``_FREE_DT_S`` in the free decay to the end of the
    window, each coarse sample at the middle of the interval it stands for (a midpoint rule
    for the ISO integrals). Both grids are exact at their samples: no input acts between them.
    The window is rounded up to the coarse grid; ``window_s`` is the one used.

    Parameters
    ----------
    vehicle : QuarterCar
    road_z_m : sequence of 1-D arrays (or an [n, N] array)
        Road elevation under the tyre [m] of each crossing, sampled every ``dt_s`` from the
        hump's leading edge to the trailing edge (samples past it are taken as z = 0).
    n_exit : array of int [n]
        Samples from the leading edge to the trailing edge of each crossing.
    dt_s : float
        Sample interval [s].
    keep_histories : bool
        Keep each crossing's time histories.
    """
    # Rows one after another (a queued vehicle's crossing can be far longer than the others).
    rows = [np.asarray(r, dtype=float) for r in road_z_m]
    row_lengths = np.array([len(r) for r in rows], dtype=np.int64)
    offsets = np.concatenate([[0], np.cumsum(row_lengths)[:-1]]).astype(np.int64)
    road = np.concatenate(rows) if rows else np.zeros(0)
    return _evaluate_flat_road(vehicle, road, offsets, row_lengths, n_exit, dt_s, keep_histories)


def _evaluate_flat_road(vehicle, road, offsets, row_lengths, n_exit, dt_s, keep_histories):
    """:func:`evaluate_road_input` of crossings laid one after another in one array: crossing i
    is ``road[offsets[i]:offsets[i] + row_lengths[i]]`` [m]."""
    model = discretise(vehicle, float(dt_s))
    n_exit = np.asarray(n_exit, dtype=np.int64)
    if np.any(n_exit < _MIN_SAMPLES_ON_HUMP):
        worst = int(np.argmin(n_exit))
        raise ValueError(f"dt_s = {dt_s:g} s is too coarse: a crossing of "
                         f"{n_exit[worst] * dt_s:.3g} s needs at least {_MIN_SAMPLES_ON_HUMP} "
                         f"samples on the hump")
    # An even stride puts each coarse sample exactly in the middle of its interval.
    stride = max(2 * int(round(_FREE_DT_S / (2 * dt_s))), 2)
    tail = int(np.ceil(model.tail_s / dt_s))
    fine_extra = min(int(np.ceil(_FREE_FINE_S / dt_s)), tail)
    n_fine = n_exit + 1 + fine_extra
    n_free = np.ceil((n_exit + tail - n_fine) / stride).astype(np.int64)
    length = n_fine + n_free
    histories = np.zeros((len(n_exit), int(length.max()) if keep_histories else 0, 6))
    metrics = np.empty((len(n_exit), 9))
    _ride_kernel(road, offsets, row_lengths, n_exit, n_fine, n_free, stride, dt_s,
                 model.eigenvalues,
                 model.input_gain, model.output_gain, model.direct_gain, _MTVV_TAU_S, metrics,
                 histories)
    (peak_accel, peak_jerk, travel, min_force, rms, mtvv, vdv, peak_aw, window) = metrics.T
    min_load = vehicle.static_tire_load_n + min_force
    kept = None
    if keep_histories:
        kept = {name: [histories[i, :length[i], j] for i in range(len(n_exit))]
                for j, name in enumerate(("time_s", *OUTPUTS))}
    return RideResult(
        peak_accel_ms2=peak_accel, peak_accel_g=peak_accel / STANDARD_GRAVITY_MS2,
        peak_jerk_ms3=peak_jerk, max_suspension_travel_m=travel, min_tire_load_n=min_load,
        wheel_lift_off=min_load < 0, wk_rms_ms2=rms, mtvv_ms2=mtvv, vdv_ms175=vdv,
        crest_factor=peak_aw / rms, comfort_band=np.atleast_1d(comfort.comfort_band(rms)),
        window_s=window, crossing_time_s=n_exit * dt_s, histories=kept)


@numba.njit(cache=True)
def _refined_peak(left, peak, right):
    """Vertex of the parabola through three equally spaced samples of |y| around its largest."""
    curvature = left - 2.0 * peak + right
    if left < 0.0 or right < 0.0 or curvature >= 0.0:
        return peak
    return peak - (right - left) ** 2 / (8.0 * curvature)


@numba.njit(cache=True)
def _ride_kernel(road, offsets, row_lengths, n_exit, n_fine, n_free, stride, dt, lam, beta,
                 gamma, direct, tau, metrics, histories):
    """The recursion, the five outputs and every metric in one pass per crossing.

    metrics[i] = peak |a_s|, peak |j_s|, max |travel|, min tyre force, a_w, MTVV, VDV,
    max |a_w|, window [s]. ISO integrals use each sample's duration (dt fine, stride dt
    coarse); MTVV from the cumulative energy, linear within a sample, 0 before t = 0.
    Peaks are refined by a parabola on the grid where they occur.
    """
    m = lam.shape[0]
    keep = histories.shape[1] > 0
    longest = 0
    for i in range(n_fine.shape[0]):
        longest = max(longest, n_fine[i] + n_free[i])
    ends = np.empty(longest + 1)
    energy = np.empty(longest + 1)
    lam_stride = lam ** stride
    lam_offset = lam ** (stride // 2)
    # lam^j for j = -stride..stride: the fine-grid response around a coarse sample, exactly.
    around = np.empty((2 * stride + 1, m), dtype=np.complex128)
    for j in range(-stride, stride + 1):
        around[j + stride] = lam ** j
    q_best = np.empty((3, m), dtype=np.complex128)
    q = np.empty(m, dtype=np.complex128)
    y = np.empty(5)
    for i in range(n_fine.shape[0]):
        q[:] = 0.0
        best = np.full(3, -1.0)  # per peak output: largest |y| on the current grid
        left = np.full(3, -1.0)
        right = np.full(3, -1.0)
        previous = np.full(3, -1.0)
        pending = np.zeros(3, dtype=np.bool_)
        refined = np.zeros(3)
        min_force = np.inf
        sum_sq = sum_quad = peak_aw = running = 0.0
        ends[0] = energy[0] = 0.0
        start = 0  # first sample boundary inside the current MTVV window
        total = n_fine[i] + n_free[i]
        for k in range(total):
            fine = k < n_fine[i]
            if k == n_fine[i]:  # switch to the coarse grid: close the fine-grid peaks
                for o in range(3):
                    refined[o] = max(refined[o], _refined_peak(left[o], best[o], right[o])
                                     if not pending[o] else best[o])
                    best[o] = left[o] = right[o] = previous[o] = -1.0
                    pending[o] = False
                for j in range(m):
                    q[j] *= lam_offset[j]
            u = road[offsets[i] + k] if fine and k <= n_exit[i] and k < row_lengths[i] \
                else 0.0
            for o in range(5):
                acc = direct[o] * u
                for j in range(m):
                    acc += gamma[o, j].real * q[j].real - gamma[o, j].imag * q[j].imag
                y[o] = acc
            for o in range(3):
                value = abs(y[o])
                if pending[o]:
                    right[o] = value
                    pending[o] = False
                if value > best[o]:
                    best[o] = value
                    left[o] = previous[o]
                    right[o] = -1.0
                    pending[o] = True
                    if not fine:
                        q_best[o] = q
                previous[o] = value
            min_force = min(min_force, y[3])
            duration = dt if fine else stride * dt
            aw2 = y[4] * y[4]
            sum_sq += aw2 * duration
            sum_quad += aw2 * aw2 * duration
            peak_aw = max(peak_aw, abs(y[4]))
            ends[k + 1] = ends[k] + duration
            energy[k + 1] = energy[k] + aw2 * duration
            begin = ends[k + 1] - tau
            while start < k and ends[start + 1] <= begin:
                start += 1
            if begin <= 0.0:
                before = 0.0
            else:
                fraction = (begin - ends[start]) / (ends[start + 1] - ends[start])
                before = energy[start] + min(max(fraction, 0.0), 1.0) * (
                    energy[start + 1] - energy[start])
            running = max(running, energy[k + 1] - before)
            if keep:
                histories[i, k, 0] = ends[k] + (0.0 if fine else (stride // 2) * dt)
                for o in range(5):
                    histories[i, k, o + 1] = y[o]
            if fine:
                for j in range(m):
                    q[j] = lam[j] * q[j] + beta[j] * u
            else:
                for j in range(m):
                    q[j] *= lam_stride[j]
        for o in range(3):
            if n_free[i] == 0:
                refined[o] = max(refined[o], _refined_peak(left[o], best[o], right[o])
                                 if not pending[o] else best[o])
            elif best[o] >= 0.0:
                # A coarse-grid peak: look at the fine grid around it, from its modal state.
                values = np.empty(2 * stride + 1)
                for j in range(2 * stride + 1):
                    acc = 0.0
                    for mode in range(m):
                        z = around[j, mode] * q_best[o, mode]
                        acc += gamma[o, mode].real * z.real - gamma[o, mode].imag * z.imag
                    values[j] = abs(acc)
                top = np.argmax(values)
                if 0 < top < 2 * stride:
                    fine_peak = _refined_peak(values[top - 1], values[top], values[top + 1])
                else:
                    fine_peak = values[top]
                refined[o] = max(refined[o], fine_peak)
        window = ends[total]
        metrics[i, 0] = refined[0]
        metrics[i, 1] = refined[1]
        metrics[i, 2] = refined[2]
        metrics[i, 3] = min_force
        metrics[i, 4] = np.sqrt(sum_sq / window)
        metrics[i, 5] = np.sqrt(running / tau)
        metrics[i, 6] = sum_quad ** 0.25
        metrics[i, 7] = peak_aw
        metrics[i, 8] = window


def constant_speed(profile: Profile, vehicle: QuarterCar, speed_ms, dt_s=DEFAULT_DT_S,
                   keep_histories=False) -> RideResult:
    """Crossings of ``profile`` at constant horizontal speeds ``speed_ms`` [m/s] (the paper's
    case), one per speed; metrics as in :class:`RideResult`."""
    speeds = np.atleast_1d(np.asarray(speed_ms, dtype=float))
    if np.any(~np.isfinite(speeds)) or np.any(speeds <= 0):
        raise ValueError(f"speeds must be positive, got {speeds.tolist()}")
    n_exit = np.ceil(profile.length_m / (speeds * dt_s)).astype(int)
    # One vectorised profile evaluation for all crossings, each to its own trailing edge.
    counts = n_exit + 1
    starts = np.cumsum(counts) - counts
    step = np.arange(counts.sum()) - np.repeat(starts, counts)
    road = profile.z(np.repeat(speeds * dt_s, counts) * step)
    return _evaluate_flat_road(vehicle, road, starts, counts, n_exit, dt_s, keep_histories)


@dataclass(frozen=True)
class SpeedTrace:
    """A wheel's passage: times [s], positions of the tyre contact relative to the hump's
    leading edge [m] (increasing in time, from before 0 to past the hump's length) and speeds
    [m/s] at those times, e.g. a SUMO vehicle's steps."""

    time_s: np.ndarray
    position_m: np.ndarray
    speed_ms: np.ndarray


def speed_traces(profile: Profile, vehicle: QuarterCar, traces, dt_s=DEFAULT_DT_S,
                 keep_histories=False) -> RideResult:
    """Crossings of ``profile`` along measured or simulated ``traces`` (:class:`SpeedTrace`,
    or anything with its three fields as arrays or lists), e.g. a vehicle that brakes on the
    hump. Between trace points the position follows the cubic
    Hermite curve of positions and speeds (exact for constant acceleration); samples at a time
    that does not increase are dropped and negative speeds are taken as 0. Each crossing is
    sampled every ``dt_s`` [s] from the path's arrival at the leading edge."""
    positions, starts, row_lengths, n_exit = _trace_positions(traces, profile.length_m, dt_s)
    return _evaluate_flat_road(vehicle, profile.z(positions), starts, row_lengths, n_exit, dt_s,
                               keep_histories)


def _trace_positions(traces, length_m, dt_s):
    """The wheel's positions [m] along each trace's Hermite path every ``dt_s`` [s] from its
    entry time (x = 0) to the first sample time at or after its exit time (x = ``length_m``
    [m]), all traces in one array. Returns (positions, starts, row_lengths, n_exit): trace
    i's ``row_lengths[i] = n_exit[i] + 1`` positions begin at ``starts[i]``."""
    samples, offsets, kept, kinematics = _prepare_traces(traces, length_m)
    n_exit = np.ceil((kinematics.exit_time_s - kinematics.entry_time_s) / dt_s).astype(np.int64)
    row_lengths = n_exit + 1
    starts = np.cumsum(row_lengths) - row_lengths
    positions = np.empty(int(row_lengths.sum()))
    _hermite_kernel(samples, offsets, kept, kinematics.entry_time_s, float(dt_s), starts,
                    row_lengths, positions)
    return positions, starts, row_lengths, n_exit


@dataclass(frozen=True)
class TraceKinematics:
    """Kinematics of speed traces over a hump of length L [m], arrays of one value per trace.

    ``entry_time_s``, ``exit_time_s`` [s]: when the path of :func:`speed_traces` (the cubic
    Hermite curve of the trace's positions and speeds) reaches x = 0 and x = L.
    ``min_speed_ms`` [m/s]: the lowest speed on the hump, of the speeds interpolated linearly in
    position at x = 0 and x = L and the trace's speeds at positions strictly inside (0, L).
    """

    entry_time_s: np.ndarray
    exit_time_s: np.ndarray
    min_speed_ms: np.ndarray


def trace_kinematics(traces, length_m) -> TraceKinematics:
    """Entry and exit times and minimum speed (:class:`TraceKinematics`) of ``traces``
    (:class:`SpeedTrace`) over a hump ``length_m`` [m] long, the traces prepared as in
    :func:`speed_traces`."""
    return _prepare_traces(traces, length_m)[3]


_CROSSING_GRID = 64  # intervals of a trace step searched for a crossing: see _crossing_time


def _prepare_traces(traces, length_m):
    """Check ``traces`` and prepare them, laid one after another, in one compiled pass.

    Returns ``samples`` [3, N] (times [s], positions [m], speeds [m/s]; trace i's prepared
    samples are columns ``offsets[i]`` to ``offsets[i] + kept[i]``), ``offsets``, ``kept`` and
    the :class:`TraceKinematics`.
    """
    length_m = float(length_m)
    traces = list(traces)
    columns = [[getattr(trace, name) for trace in traces]
               for name in ("time_s", "position_m", "speed_ms")]
    counts = np.array([[len(a) for a in column] for column in columns],
                      dtype=np.int64).reshape(3, -1)
    if np.any(counts != counts[0]) or np.any(counts[0] == 0):
        raise ValueError("a trace needs as many times as positions and speeds, at least one")
    t, x, v = (np.concatenate(column, dtype=float) if traces else np.zeros(0)
               for column in columns)
    counts = counts[0]
    offsets = np.cumsum(counts) - counts
    first, last = x[offsets], x[offsets + counts - 1]
    outside = ~((first <= 0) & (last >= length_m))
    if np.any(outside):
        i = int(np.argmax(outside))
        raise ValueError(f"a trace must run from before the hump (x <= 0) to past it "
                         f"(x >= {length_m} m); it spans {first[i]:.2f}..{last[i]:.2f} m")
    samples = np.empty((3, len(t)))
    kept = np.empty(len(traces), dtype=np.int64)
    kinematics = np.empty((3, len(traces)))
    _trace_kernel(t, x, v, offsets, counts, length_m, samples, kept, kinematics)
    if np.any(kept < 2):
        raise ValueError("a trace needs samples at two or more increasing times")
    return samples, offsets, kept, TraceKinematics(*kinematics)


@numba.njit(cache=True)
def _trace_kernel(t, x, v, offsets, counts, length_m, samples, kept, kinematics):
    """Per trace i (``counts[i]`` samples from ``offsets[i]`` of times ``t`` [s], positions
    ``x`` [m], speeds ``v`` [m/s]): the samples at increasing times, speeds clamped at 0, into
    ``samples`` from ``offsets[i]`` (``kept[i]`` of them), then ``kinematics[:, i]`` = entry
    time [s], exit time [s] and minimum speed [m/s] over a hump ``length_m`` [m] long
    (:class:`TraceKinematics`); NaN for a trace of fewer than two kept samples."""
    grid = np.empty((2, _CROSSING_GRID + 1))
    for i in range(offsets.shape[0]):
        start = offsets[i]
        n = 0
        for j in range(start, start + counts[i]):
            # A repeated time (a stop recorded twice, say) would make an empty Hermite
            # interval: the first sample at that time is kept.
            if n == 0 or t[j] > samples[0, start + n - 1]:
                samples[0, start + n] = t[j]
                samples[1, start + n] = x[j]
                samples[2, start + n] = max(v[j], 0.0)
                n += 1
        kept[i] = n
        if n < 2:
            kinematics[:, i] = np.nan
            continue
        tk, xk, vk = (samples[0, start:start + n], samples[1, start:start + n],
                      samples[2, start:start + n])
        kinematics[0, i] = _crossing_time(tk, xk, vk, 0.0, grid)
        kinematics[1, i] = _crossing_time(tk, xk, vk, length_m, grid)
        lowest = min(_speed_at(xk, vk, 0.0), _speed_at(xk, vk, length_m))
        for j in range(n):
            if 0.0 < xk[j] < length_m:
                lowest = min(lowest, vk[j])
        kinematics[2, i] = lowest


@numba.njit(cache=True)
def _hermite_kernel(samples, offsets, kept, entry_time, dt, starts, row_lengths, positions):
    """Positions [m] of the Hermite path of each prepared trace (:func:`_prepare_traces`) at
    ``entry_time[i] + dt k`` [s], k < ``row_lengths[i]``, into ``positions`` from
    ``starts[i]``; clipped at 0 (the grid's first sample may land a hair before the edge)."""
    for i in range(offsets.shape[0]):
        start, stop = offsets[i], offsets[i] + kept[i]
        t, x, v = samples[0, start:stop], samples[1, start:stop], samples[2, start:stop]
        for k in range(row_lengths[i]):
            positions[starts[i] + k] = max(_hermite(t, x, v, entry_time[i] + dt * k), 0.0)


@numba.njit(cache=True)
def _hermite(t, x, v, query):
    """Cubic Hermite interpolation [m] of positions ``x`` [m] with slopes ``v`` [m/s] at
    increasing times ``t`` [s], evaluated at ``query`` [s] (extrapolated by the end cubics)."""
    k = min(max(np.searchsorted(t, query, side="right") - 1, 0), t.shape[0] - 2)
    h = t[k + 1] - t[k]
    s = (query - t[k]) / h
    h00, h10 = (1 + 2 * s) * (1 - s) ** 2, s * (1 - s) ** 2
    h01, h11 = s**2 * (3 - 2 * s), s**2 * (s - 1)
    return h00 * x[k] + h10 * h * v[k] + h01 * x[k + 1] + h11 * h * v[k + 1]


@numba.njit(cache=True)
def _crossing_time(t, x, v, target_m, grid):
    """First time [s] the Hermite path reaches ``target_m`` [m]: inside the trace interval
    where it is crossed, on a grid of 1/64 of the interval, then linearly (the path is
    nearly straight over 1/64 of a SUMO step: the error is far below a microsecond).
    ``grid`` [2, 65] is scratch space."""
    k = min(max(np.searchsorted(x, target_m), 1), t.shape[0] - 1)
    step = (t[k] - t[k - 1]) / _CROSSING_GRID
    for j in range(_CROSSING_GRID + 1):
        grid[0, j] = t[k] if j == _CROSSING_GRID else j * step + t[k - 1]  # as np.linspace
        grid[1, j] = _hermite(t, x, v, grid[0, j])
    j = np.searchsorted(grid[1], target_m)
    if j == 0:
        return grid[0, 0]
    if j > _CROSSING_GRID:
        return grid[0, _CROSSING_GRID]
    return grid[0, j - 1] + (target_m - grid[1, j - 1]) / max(
        grid[1, j] - grid[1, j - 1], 1e-300) * (grid[0, j] - grid[0, j - 1])


@numba.njit(cache=True)
def _speed_at(x, v, target_m):
    """Speed [m/s] interpolated linearly in position at ``target_m`` [m], constant past the
    ends (as ``np.interp``)."""
    k = min(max(np.searchsorted(x, target_m, side="right"), 1), x.shape[0] - 1)
    span = x[k] - x[k - 1]
    if not span > 0.0:
        return v[k]
    fraction = min(max((target_m - x[k - 1]) / span, 0.0), 1.0)
    return v[k - 1] + fraction * (v[k] - v[k - 1])


def rigid_peaks(profile: Profile, speed_ms):
    """Rigid follower (the body follows the road exactly at constant speed V [m/s]):
    peak |a| = max |z''| V^2 [m/s^2] and peak |jerk| = max |z'''| V^3 [m/s^3], over the
    hump's interior (slope jumps at C0 edges give impulses the follower cannot represent).

    Returns (peak_accel_ms2, peak_jerk_ms3) arrays over ``speed_ms``.
    """
    x = np.unique(np.concatenate([np.linspace(0, profile.length_m, 4001),
                                  profile.breakpoints_m]))
    _, _, d2z, d3z = profile.derivatives(x)
    v = np.asarray(speed_ms, dtype=float)
    return np.max(np.abs(d2z)) * v**2, np.max(np.abs(d3z)) * v**3


def reference_response(profile: Profile, vehicle: QuarterCar, position_of_time, t_end_s,
                       breakpoints_s=(), rtol=1e-10, sample_dt_s=1e-5):
    """Independent reference for tests and benchmarks: the quarter-car equations integrated by
    scipy's adaptive DOP853 at tight tolerance, restarted at each profile breakpoint, input
    z(x(t)) evaluated exactly. Returns (peak |a_s| [m/s^2], peak |j_s| [m/s^3]) over
    [0, t_end_s], from the dense output sampled every ``sample_dt_s``.

    ``position_of_time(t)`` [m] is the wheel's position past the leading edge at time t [s].
    """
    A, B = quarter_car_state_space(vehicle)

    def rhs(t, x):
        return A @ x + B[:, 0] * profile.z(position_of_time(t))

    edges = np.unique(np.clip(np.concatenate([[0.0, t_end_s], breakpoints_s]), 0, t_end_s))
    state = np.zeros(4)
    peak_a = peak_j = 0.0
    for t0, t1 in zip(edges[:-1], edges[1:]):
        solution = solve_ivp(rhs, (t0, t1), state, method="DOP853", rtol=rtol, atol=1e-13,
                             dense_output=True)
        t = np.linspace(t0, t1, max(int((t1 - t0) / sample_dt_s), 2))
        x = solution.sol(t)
        z = profile.z(position_of_time(t))
        xdot = A @ x + np.outer(B[:, 0], z)
        accel = xdot[1]
        unsprung_accel = xdot[3]
        jerk = -(vehicle.ks_n_m * (x[1] - x[3]) + vehicle.cs_ns_m * (accel - unsprung_accel)) \
            / vehicle.ms_kg
        peak_a = max(peak_a, np.abs(accel).max())
        peak_j = max(peak_j, np.abs(jerk).max())
        state = solution.y[:, -1]
    return peak_a, peak_j
