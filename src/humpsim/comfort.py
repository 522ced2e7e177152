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

THRESHOLDS = {
    "brrc_0.5g": {
        "metric": "peak_accel_g",
        "value": 0.5,
        "unit": "g",
        "measured_on": "the driver: peak |vertical acceleration| at the rated "
        "occupant outputs (a car's driver's seat; a bus's "
        "passengers), unweighted",
        "source": "Belgian Road Research Centre (BRRC/CRR), 'The comfort and "
        "effectiveness of road humps': the vertical acceleration felt by "
        "the driver, about 0.5 g at the reference hump's V85 (30 km/h); "
        "its sensor, sign and filter are not stated",
    },
}
"""Comfort thresholds a crossing is counted against, each with what it is measured on: the
metric of :mod:`humpsim.ride` (taken as ``rated_<metric>``, the worst rated occupant output)
and its source. Only limits with a defined measurement position are kept: the seed paper's
0.17 g (an RSS of vertical and lateral acceleration whose source cannot be traced) and the ISO
2631-1 Annex C bands (for an a_w over a defined exposure, not over one crossing's window,
:func:`comfort_band`) are not thresholds of a crossing."""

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
