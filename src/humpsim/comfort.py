"""ISO 2631-1 whole-body vibration: frequency weighting, evaluation quantities, comfort.

Integrals over time are rectangle-rule sums (``sum * dt``) throughout, so every metric of one
record uses the same discretisation.

References
----------
.. [1] ISO 2631-1:1997, Mechanical vibration and shock -- Evaluation of human exposure to
   whole-body vibration -- Part 1: General requirements.
.. [2] ISO 8041-1:2017, Human response to vibration -- Measuring instrumentation -- Part 1:
   General purpose vibration meters (Annex B: weighting test values).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg
from numpy.typing import ArrayLike

Metric = float | np.ndarray  # one value, or one per row of a batch

STANDARD_GRAVITY_MS2 = 9.80665  # [m/s^2], 3rd CGPM (1901)

# Analog weighting parameters (f [Hz], Q [-], K [-]) from ISO 2631-1:1997 Annex A and
# ISO 8041-1:2017 (ISO 2631-4:2001 Table A.1 for Wb). There is no
# Q3: the a-v transition's numerator is first order. Wd has f5 = f6 = inf, i.e. no step Hs.
_Q_BUTTERWORTH = 1 / np.sqrt(2)
WEIGHTING_PARAMETERS = {
    "Wk": dict(
        f1=0.4,
        f2=100.0,
        Q1=_Q_BUTTERWORTH,
        Q2=_Q_BUTTERWORTH,
        f3=12.5,
        f4=12.5,
        Q4=0.63,
        f5=2.37,
        Q5=0.91,
        f6=3.35,
        Q6=0.91,
        K=1.0,
    ),
    "Wd": dict(
        f1=0.4,
        f2=100.0,
        Q1=_Q_BUTTERWORTH,
        Q2=_Q_BUTTERWORTH,
        f3=2.0,
        f4=2.0,
        Q4=0.63,
        f5=np.inf,
        Q5=None,
        f6=np.inf,
        Q6=None,
        K=1.0,
    ),
    "Wb": dict(
        f1=0.4,
        f2=100.0,
        Q1=_Q_BUTTERWORTH,
        Q2=_Q_BUTTERWORTH,
        f3=16.0,
        f4=16.0,
        Q4=0.55,
        f5=2.5,
        Q5=0.9,
        f6=4.0,
        Q6=0.95,
        K=1.024,
    ),
}

# ISO 2631-1:1997 Annex C reaction scale on a_w [m/s^2]: (label, lower, upper), lower edge
# inclusive. The bands overlap on purpose; a value in an overlap carries both labels.
COMFORT_BANDS = (
    ("not uncomfortable", 0.0, 0.315),
    ("a little uncomfortable", 0.315, 0.63),
    ("fairly uncomfortable", 0.5, 1.0),
    ("uncomfortable", 0.8, 1.6),
    ("very uncomfortable", 1.25, 2.5),
    ("extremely uncomfortable", 2.0, np.inf),
)

THRESHOLD_UNITS = {
    "g": ("acceleration", STANDARD_GRAVITY_MS2),
    "m/s^2": ("acceleration", 1.0),
    "m/s^3": ("jerk", 1.0),
    "m/s^1.75": ("dose", 1.0),
}
"""Units a threshold's value may be given in: unit -> (dimension, size in SI)."""

THRESHOLD_METRICS: dict[str, dict] = {
    "peak_accel": {
        "columns": {"g": "peak_accel_g", "m/s^2": "peak_accel_ms2"},
        "means": "peak absolute vertical acceleration (unweighted)",
    },
    "peak_upward_accel": {
        "columns": {"g": "peak_upward_accel_g"},
        "means": "largest upward vertical acceleration (unweighted)",
    },
    "peak_weighted_accel": {
        "columns": {"g": "peak_weighted_accel_g"},
        "means": "peak absolute Wk-weighted vertical acceleration (ISO 2631-1)",
    },
    "peak_jerk": {"columns": {"m/s^3": "peak_jerk_ms3"}, "means": "peak absolute vertical jerk"},
    "wk_rms": {
        "columns": {"m/s^2": "wk_rms_ms2"},
        "means": "Wk-weighted r.m.s. a_w over the crossing's window (ISO 2631-1)",
    },
    "mtvv": {
        "columns": {"m/s^2": "mtvv_ms2"},
        "means": "MTVV (ISO 2631-1: the largest 1 s running r.m.s. of the Wk-weighted "
        "acceleration)",
    },
    "vdv": {
        "columns": {"m/s^1.75": "vdv_ms175"},
        "means": "VDV (ISO 2631-1: the fourth-power vibration dose of the Wk-weighted "
        "acceleration over the crossing's window)",
    },
}
"""Metrics a threshold may limit: the occupant metrics of :data:`humpsim.ride.OCCUPANT_METRICS`
a comfort limit can be put on (the crest factor is left out: it says whether the r.m.s.
method is adequate, not how uncomfortable a crossing is), each with its ride columns by unit
(``<occupant>_<column>``) and its meaning."""

RATED = "rated"
"""A threshold measured on the worst of a ride class's rated occupants (``rated_<metric>``)."""


@dataclass(frozen=True)
class Threshold:
    """A comfort limit one crossing is counted against: ``metric`` (a key of
    :data:`THRESHOLD_METRICS`) above ``value`` [``unit``, a key of :data:`THRESHOLD_UNITS`]
    at occupant output ``on`` (:data:`RATED`: the worst of the class's rated occupants, a car's
    driver's seat, a bus's passengers; or one occupant output such as ``driver_seat``, which
    classes without that output do not have). Raises ValueError with a one-line reason for an
    unknown metric or unit, a unit of another dimension than the metric's, or a value that is
    negative or not finite."""

    name: str
    metric: str
    value: float
    unit: str
    on: str = RATED
    source: str = "user-defined"

    def __post_init__(self):
        if self.metric not in THRESHOLD_METRICS:
            raise ValueError(
                f"unknown metric {self.metric!r} (known: {', '.join(THRESHOLD_METRICS)})"
            )
        if self.unit not in THRESHOLD_UNITS:
            raise ValueError(f"unknown unit {self.unit!r} (known: {', '.join(THRESHOLD_UNITS)})")
        if self.unit not in self.units():
            raise ValueError(
                f"unit {self.unit!r} is not a unit of {self.metric} "
                f"(give {' or '.join(self.units())})"
            )
        if not (np.isfinite(self.value) and self.value >= 0):
            raise ValueError(f"value must be finite and >= 0, got {self.value!r}")

    def units(self) -> list[str]:
        """The units this threshold's metric may be given in."""
        columns = THRESHOLD_METRICS[self.metric]["columns"]
        dimension = THRESHOLD_UNITS[next(iter(columns))][0]
        return [u for u, (d, _) in THRESHOLD_UNITS.items() if d == dimension]

    @property
    def column(self) -> str:
        """The crossings column compared: ``<on>_<metric column>``, in this threshold's unit
        where the ride gives that unit, else in its first."""
        columns = THRESHOLD_METRICS[self.metric]["columns"]
        return f"{self.on}_{columns.get(self.unit, next(iter(columns.values())))}"

    @property
    def limit(self) -> float:
        """``value`` in the unit of :attr:`column` (the same number where the units agree)."""
        columns = THRESHOLD_METRICS[self.metric]["columns"]
        if self.unit in columns:
            return float(self.value)
        column_unit = next(iter(columns))
        return float(self.value) * THRESHOLD_UNITS[self.unit][1] / THRESHOLD_UNITS[column_unit][1]

    @property
    def measured_on(self) -> str:
        """What is compared, in words: the metric and the occupant output."""
        return f"{THRESHOLD_METRICS[self.metric]['means']} at {self._where}"

    @property
    def _where(self) -> str:
        if self.on == RATED:
            return (
                "the rated occupants (the worst of them: a car's driver's seat, a bus's passengers)"
            )
        return f"the {self.on} output (crossings of classes without one are not counted)"

    def describe(self) -> str:
        """One line: the name, the limit and what it is measured on."""
        means = THRESHOLD_METRICS[self.metric]["means"]
        return f"{self.name}: {means} above {self.value:g} {self.unit} at {self._where}"

    @classmethod
    def from_record(cls, record: dict) -> Threshold:
        """The threshold of a :meth:`record` (read back from run.json or study.json)."""
        return cls(*(record[k] for k in ("name", "metric", "value", "unit", "on", "source")))

    def record(self) -> dict:
        """Every field, ``column`` and ``measured_on``, as plain values (run.json)."""
        return {
            "name": self.name,
            "metric": self.metric,
            "value": self.value,
            "unit": self.unit,
            "on": self.on,
            "column": self.column,
            "measured_on": self.measured_on,
            "source": self.source,
        }


BRRC_REFERENCE_HUMP = {"name": "sinusoidal", "height_m": 0.12, "length_m": 4.8}
"""The BRRC reference round-top hump (Belgian royal decrees of 9 Oct 1998 and 3 May 2002:
sinusoidal, 12 cm, 4.80 m), crossed at 30 km/h by 85 % of cars; the calibration anchor C1 of
the driver model."""

THRESHOLDS = {
    "brrc_0.5g": Threshold(
        "brrc_0.5g",
        "peak_accel",
        0.5,
        "g",
        RATED,
        source="Belgian Road Research Centre (BRRC/CRR), 'The comfort and effectiveness of "
        "road humps': the vertical acceleration felt by the driver, about 0.5 g at the "
        "reference hump's V85 (30 km/h); its sensor, sign and filter are not stated (this "
        "model gives 0.44 g at a car's driver's seat on that hump at 30 km/h)",
    ),
}
"""Built-in comfort thresholds, by name, each with what it is measured on and its source;
a scenario may define its own (:class:`Threshold`). Only limits with a defined measurement
position are kept: the seed paper's 0.17 g (an RSS of vertical and lateral acceleration whose
source cannot be traced) and the ISO 2631-1 Annex C bands (for an a_w over a defined exposure,
not over one crossing's window, :func:`comfort_band`) are not thresholds of a crossing."""

_PAD_S = 30.0  # [s] the slowest Wk/Wd/Wb pole (0.4 Hz, Q 0.71) decays by e^-53 in 30 s

MAX_WEIGHTING_SAMPLES = 10_000_000
"""The most samples (record plus padding) :func:`weight_record` transforms at once: about
0.7 GB at the peak (3e7 samples, 30 s of padding at 1 MHz, took 2 GB); rates up to about
300 kHz, far above any vibration record's."""


def weighting_samples(n_samples: int, fs_hz: float) -> float:
    """How many samples [-] :func:`weight_record` transforms for a record of ``n_samples``
    at ``fs_hz`` [Hz]: the record and its 30 s of zero padding (a float: it may be huge)."""
    return float(n_samples) + _PAD_S * float(fs_hz)


def _angular(name):
    p = WEIGHTING_PARAMETERS[name]
    return p, {i: 2 * np.pi * p[f"f{i}"] for i in range(1, 7)}


def _quadratic_roots(w, q):
    return np.roots([1.0, w / q, w**2])  # of s^2 + (w/q) s + w^2


def weighting_zpk(name: str = "Wk") -> tuple[np.ndarray, np.ndarray, float]:
    """Zeros, poles and gain of the analog ISO 2631-1 weighting W = Hh Hl Ht Hs.

    Parameters
    ----------
    name : {"Wk", "Wd", "Wb"}
        Key of `WEIGHTING_PARAMETERS`.

    Returns
    -------
    zeros, poles : ndarray
        In the s-plane [rad/s].
    gain : float
        Such that W(s) = gain * prod(s - zeros) / prod(s - poles) [-].
    """
    p, w = _angular(name)
    zeros = [0.0, 0.0, -w[3]]  # Hh's double zero at DC and Ht's real zero
    poles = [
        *_quadratic_roots(w[1], p["Q1"]),
        *_quadratic_roots(w[2], p["Q2"]),
        *_quadratic_roots(w[4], p["Q4"]),
    ]
    gain = w[2] ** 2 * p["K"] * w[4] ** 2 / w[3]
    if np.isfinite(w[5]):  # Hs's (w5/w6)^2 cancels the normalisation of its two quadratics
        zeros += list(_quadratic_roots(w[5], p["Q5"]))
        poles += list(_quadratic_roots(w[6], p["Q6"]))
    return np.array(zeros, dtype=complex), np.array(poles), float(gain)


def weighting_state_space(
    name: str = "Wk",
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Continuous state-space form of the analog weighting, from `weighting_zpk`.

    Parameters
    ----------
    name : {"Wk", "Wd", "Wb"}
        Key of `WEIGHTING_PARAMETERS`.

    Returns
    -------
    A, B, C, D : ndarray
        x' = A x + B a, a_w = C x + D a, with a and a_w in [m/s^2] and t in [s]; balanced
        (``scipy.linalg.matrix_balance``): the controller canonical form has entries from
        1e-7 to 1e13, which makes its eigenvectors useless to a modal solver.
    """
    zeros, poles, gain = weighting_zpk(name)
    # The controller canonical form of gain prod(s - zeros) / prod(s - poles), as
    # scipy.signal.zpk2ss builds it, written out: importing scipy.signal costs every run about
    # 0.5 s of CPU. W is strictly proper (Hl's two poles), so D = 0.
    numerator = gain * np.poly(zeros)
    denominator = np.poly(poles)  # monic: its leading coefficient is 1
    n = denominator.size - 1
    A = np.vstack([-denominator[1:], np.eye(n - 1, n)])
    B = np.eye(n, 1)
    C = np.zeros((1, n))
    C[0, n - numerator.size :] = numerator
    D = np.zeros((1, 1))
    _, (scale, _) = scipy.linalg.matrix_balance(A, permute=False, separate=True)
    return A * (1 / scale)[:, None] * scale[None, :], B / scale[:, None], C * scale[None, :], D


def weighting_response(f_hz: ArrayLike, name: str = "Wk") -> np.ndarray:
    """Complex frequency response W(j 2 pi f), evaluated from the standard's factors [1]_.

    Parameters
    ----------
    f_hz : array_like
        Frequencies [Hz], f >= 0.
    name : {"Wk", "Wd", "Wb"}
        Key of `WEIGHTING_PARAMETERS`.

    Returns
    -------
    ndarray of complex
        W [-], same shape as `f_hz`; exactly 0 at DC.
    """
    p, w = _angular(name)
    s = 2j * np.pi * np.asarray(f_hz, dtype=float)
    # Hh written over s^2 (not the standard's w1/s form) so that it is finite, 0, at DC
    h = s**2 / (s**2 + w[1] / p["Q1"] * s + w[1] ** 2)
    h = h / (1 + s / (p["Q2"] * w[2]) + (s / w[2]) ** 2)
    h = h * p["K"] * (1 + s / w[3]) / (1 + s / (p["Q4"] * w[4]) + (s / w[4]) ** 2)
    if np.isfinite(w[5]):
        h = h * (
            (1 + s / (p["Q5"] * w[5]) + (s / w[5]) ** 2)
            / (1 + s / (p["Q6"] * w[6]) + (s / w[6]) ** 2)
            * (w[5] / w[6]) ** 2
        )
    return h


def weight_record(accel_ms2: ArrayLike, fs_hz: float, name: str = "Wk") -> np.ndarray:
    """Frequency-weight a sampled acceleration record, exactly, in the frequency domain.

    The filter starts at rest at the first sample. The record is not periodic, so it is
    zero padded by 30 s before the FFT: the response to the record's end, wrapped around by
    the FFT, has decayed to nothing before it reaches the first sample. Unlike a bilinear
    transform this keeps |W| exact up to the Nyquist frequency (3 % matters at 80 Hz, 1 kHz).
    The samples are read as a band-limited signal, so a jump in the record is placed half a
    sample early. Remove any static offset (gravity) first: the filter at rest sees it as a
    step, and Wk's step response peaks at 0.82 times the step.

    Parameters
    ----------
    accel_ms2 : array_like
        Acceleration [m/s^2], time along the last axis (1-D, or 2-D with one record a row).
    fs_hz : float
        Sampling frequency [Hz].
    name : {"Wk", "Wd", "Wb"}
        Key of `WEIGHTING_PARAMETERS`.

    Returns
    -------
    ndarray
        Weighted acceleration a_w [m/s^2], same shape as `accel_ms2`.

    Raises
    ------
    ValueError
        If the record and its padding exceed :data:`MAX_WEIGHTING_SAMPLES`.
    """
    import scipy.fft  # here, not at the top: only a measured record needs it, not a run

    a = np.asarray(accel_ms2, dtype=float)
    n = a.shape[-1]
    if not weighting_samples(n, fs_hz) <= MAX_WEIGHTING_SAMPLES:
        raise ValueError(
            f"weighting {n} samples at {fs_hz:g} Hz needs "
            f"{weighting_samples(n, fs_hz):.3g} samples with its {_PAD_S:g} s of "
            f"padding, more than {MAX_WEIGHTING_SAMPLES:.0e}: is the rate in Hz?"
        )
    n_fft = scipy.fft.next_fast_len(n + int(np.ceil(_PAD_S * fs_hz)), real=True)
    spectrum = scipy.fft.rfft(a, n_fft, axis=-1)
    spectrum *= weighting_response(scipy.fft.rfftfreq(n_fft, 1 / fs_hz), name)
    return scipy.fft.irfft(spectrum, n_fft, axis=-1)[..., :n]


def _masked(aw, n_valid):
    """Weighted signal with samples past each row's n_valid set to 0, and n_valid as array."""
    aw = np.asarray(aw, dtype=float)
    n = aw.shape[-1]
    n_valid = np.full(aw.shape[:-1], n) if n_valid is None else np.asarray(n_valid)
    return np.where(np.arange(n) < n_valid[..., None], aw, 0.0), n_valid


def _durations(dt_s, n):
    """Duration [s] of each of ``n`` samples: a scalar interval, or one value per sample (a
    non-uniform grid, e.g. a fine grid over a hump and a coarser one in the decay after it)."""
    return np.broadcast_to(np.asarray(dt_s, dtype=float), (n,))


def weighted_rms(aw: ArrayLike, dt_s: ArrayLike, n_valid: ArrayLike | None = None) -> Metric:
    """Weighted r.m.s. a_w = [(1/T) int aw^2 dt]^(1/2), T the duration of the valid samples [1]_.

    Parameters
    ----------
    aw : array_like
        Weighted acceleration [m/s^2], time along the last axis (1-D or 2-D, rows = records).
    dt_s : float or array_like
        Sampling interval [s], or each sample's duration [s] (one per sample, shared by rows).
    n_valid : array_like of int, optional
        Valid samples per row [-]; later samples are padding. Default: all.

    Returns
    -------
    float or ndarray
        a_w [m/s^2], one per row.
    """
    masked, valid = _masked(aw, n_valid)
    durations = _durations(dt_s, masked.shape[-1])
    elapsed = np.concatenate([[0.0], np.cumsum(durations)])[valid]
    return np.sqrt(np.sum(masked**2 * durations, axis=-1) / elapsed)


def _peak(aw, n_valid):
    return np.max(np.abs(_masked(aw, n_valid)[0]), axis=-1)  # [m/s^2], one per row


def mtvv(
    aw: ArrayLike, dt_s: ArrayLike, n_valid: ArrayLike | None = None, tau_s: float = 1.0
) -> Metric:
    """Maximum transient vibration value: the maximum linear running r.m.s. [1]_.

    The running r.m.s. at t is [(1/tau) int_{t-tau}^{t} aw^2 dt]^(1/2) with the record taken
    as 0 before t = 0, from the cumulative energy (rectangle rule, linear within a sample).

    Parameters
    ----------
    aw : array_like
        Weighted acceleration [m/s^2], time along the last axis (1-D or 2-D, rows = records).
    dt_s : float or array_like
        Sampling interval [s], or each sample's duration [s] (one per sample, shared by rows).
    n_valid : array_like of int, optional
        Valid samples per row [-]; later samples are padding. Default: all.
    tau_s : float
        Integration time [s]; ISO 2631-1 recommends 1 s.

    Returns
    -------
    float or ndarray
        MTVV [m/s^2], one per row.
    """
    masked, _ = _masked(aw, n_valid)
    durations = _durations(dt_s, masked.shape[-1])
    ends = np.concatenate([[0.0], np.cumsum(durations)])  # sample boundaries [s]
    energy = np.concatenate(
        [np.zeros(masked.shape[:-1] + (1,)), np.cumsum(masked**2 * durations, axis=-1)], axis=-1
    )
    # Energy at t - tau for every sample end t, interpolated between boundaries (0 before 0).
    start = ends[1:] - tau_s
    index = np.clip(np.searchsorted(ends, start, side="right") - 1, 0, len(durations) - 1)
    fraction = np.clip((start - ends[index]) / durations[index], 0.0, 1.0)
    before = energy[..., index] + fraction * (energy[..., index + 1] - energy[..., index])
    # Padding is 0, so windows ending past n_valid hold less energy: no mask needed on the max.
    return np.sqrt(np.max(energy[..., 1:] - before, axis=-1) / tau_s)


def vdv(aw: ArrayLike, dt_s: ArrayLike, n_valid: ArrayLike | None = None) -> Metric:
    """Fourth-power vibration dose value [int aw^4 dt]^(1/4) [1]_; not divided by T.

    Parameters
    ----------
    aw : array_like
        Weighted acceleration [m/s^2], time along the last axis (1-D or 2-D, rows = records).
    dt_s : float or array_like
        Sampling interval [s], or each sample's duration [s] (one per sample, shared by rows).
    n_valid : array_like of int, optional
        Valid samples per row [-]; later samples are padding. Default: all.

    Returns
    -------
    float or ndarray
        VDV [m/s^1.75], one per row.
    """
    masked, _ = _masked(aw, n_valid)
    squared = masked**2
    return np.sum(squared * squared * _durations(dt_s, masked.shape[-1]), axis=-1) ** 0.25


def crest_factor(aw: ArrayLike, dt_s: ArrayLike, n_valid: ArrayLike | None = None) -> Metric:
    """Crest factor max|aw| / a_w [-] [1]_; the r.m.s. method is adequate up to 9.

    Parameters
    ----------
    aw : array_like
        Weighted acceleration [m/s^2], time along the last axis (1-D or 2-D, rows = records).
    dt_s : float or array_like
        Sampling interval [s], or each sample's duration [s] (one per sample, shared by rows).
    n_valid : array_like of int, optional
        Valid samples per row [-]; later samples are padding. Default: all.

    Returns
    -------
    float or ndarray
        Crest factor [-], one per row.
    """
    return _peak(aw, n_valid) / weighted_rms(aw, dt_s, n_valid)


def iso2631_metrics(
    aw: ArrayLike, dt_s: ArrayLike, n_valid: ArrayLike | None = None
) -> dict[str, Metric]:
    """All ISO 2631-1 evaluation quantities of a weighted signal.

    A hump crossing is a transient (crest factor well above 9), so a_w is never reported
    alone.

    Parameters
    ----------
    aw : array_like
        Weighted acceleration [m/s^2], time along the last axis (1-D or 2-D, rows = records).
    dt_s : float or array_like
        Sampling interval [s], or each sample's duration [s] (one per sample, shared by rows).
    n_valid : array_like of int, optional
        Valid samples per row [-]; later samples are padding. Default: all.

    Returns
    -------
    dict
        ``wk_rms_ms2`` [m/s^2], ``mtvv_ms2`` [m/s^2] (tau = 1 s), ``vdv_ms175`` [m/s^1.75],
        ``crest_factor`` [-], ``peak_weighted_accel_ms2`` [m/s^2]; floats for 1-D `aw`,
        arrays (one per row) for 2-D.
    """
    rms = weighted_rms(aw, dt_s, n_valid)
    peak = _peak(aw, n_valid)
    return {
        "wk_rms_ms2": rms,
        "mtvv_ms2": mtvv(aw, dt_s, n_valid),
        "vdv_ms175": vdv(aw, dt_s, n_valid),
        "crest_factor": peak / rms,
        "peak_weighted_accel_ms2": peak,
    }


# Between consecutive band edges the set of labels is constant: one label per interval
_BAND_EDGES = np.unique([edge for _, lower, upper in COMFORT_BANDS for edge in (lower, upper)])
_BAND_LABELS = np.array(
    [
        " / ".join(label for label, lower, upper in COMFORT_BANDS if lower <= edge < upper)
        for edge in _BAND_EDGES[:-1]
    ]
)


def comfort_band(aw_rms_ms2: ArrayLike) -> str | np.ndarray:
    """ISO 2631-1 Annex C comfort reaction to a weighted r.m.s. [1]_.

    Parameters
    ----------
    aw_rms_ms2 : float or array_like
        Weighted r.m.s. a_w [m/s^2], finite and >= 0.

    Returns
    -------
    str or ndarray of str
        E.g. "a little uncomfortable", or "fairly uncomfortable / uncomfortable" where the
        bands overlap.
    """
    a = np.asarray(aw_rms_ms2, dtype=float)
    if not np.all((a >= 0) & np.isfinite(a)):
        raise ValueError("a_w must be finite and >= 0")
    labels = _BAND_LABELS[np.searchsorted(_BAND_EDGES, a, side="right") - 1]
    return str(labels) if labels.ndim == 0 else labels
