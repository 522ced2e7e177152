"""Tests of humpsim.comfort against ISO 8041-1 test values, ISO 2631-1's tabulated weightings,
an independent evaluation of the standard's defining parameters, and closed-form sine results."""

import numpy as np
import pytest
import scipy.signal

from humpsim import comfort

FS_HZ = 1000.0
DT_S = 1 / FS_HZ

# ISO 8041-1:2017 Annex B, |Wk| at f = 10^(n/10) Hz
ISO8041_WK = np.array(
    [
        (0.5012, 0.4188),
        (1.000, 0.4825),
        (1.995, 0.5308),
        (3.981, 0.9648),
        (6.310, 1.054),
        (7.943, 1.037),
        (15.85, 0.7743),
        (31.62, 0.4031),
        (79.43, 0.1339),
    ]
)

# ISO 2631-1:1997 Table 3, weighting factors x 1000 at the nominal one-third-octave
# frequencies [Hz], 0.1 to 80 Hz. Wd's 10 Hz entry is left out: public transcriptions of the
# table disagree there (212 and 201), and a value that cannot be checked is no test.
ISO2631_NOMINAL_HZ = np.array(
    [
        0.1,
        0.125,
        0.16,
        0.2,
        0.25,
        0.315,
        0.4,
        0.5,
        0.63,
        0.8,
        1.0,
        1.25,
        1.6,
        2.0,
        2.5,
        3.15,
        4.0,
        5.0,
        6.3,
        8.0,
        10.0,
        12.5,
        16.0,
        20.0,
        25.0,
        31.5,
        40.0,
        50.0,
        63.0,
        80.0,
    ]
)
ISO2631_TABLE3 = {
    "Wk": [
        31.2,
        48.6,
        79.0,
        121,
        182,
        263,
        352,
        418,
        459,
        477,
        482,
        484,
        494,
        531,
        631,
        804,
        967,
        1039,
        1054,
        1036,
        988,
        902,
        768,
        636,
        513,
        405,
        314,
        246,
        186,
        132,
    ],
    "Wd": [
        62.4,
        97.3,
        158,
        243,
        365,
        530,
        713,
        853,
        944,
        992,
        1011,
        1008,
        968,
        890,
        776,
        642,
        512,
        409,
        323,
        253,
        np.nan,
        161,
        125,
        100,
        80.0,
        63.2,
        49.4,
        38.8,
        29.5,
        21.1,
    ],
}

# The defining parameters as ISO 8041-1:2017 gives them (ISO 2631-1:1997 Annex A for Wk and
# Wd, ISO 2631-4:2001 Table A.1 for Wb): f1, f2, f3, f4 [Hz], Q4, f5 [Hz], Q5, f6 [Hz], Q6,
# K; Q1 = Q2 = 1/sqrt(2). Typed in here from the standard, not read from humpsim.comfort.
ISO8041_PARAMETERS = {
    "Wk": (0.4, 100.0, 12.5, 12.5, 0.63, 2.37, 0.91, 3.35, 0.91, 1.0),
    "Wd": (0.4, 100.0, 2.0, 2.0, 0.63, None, None, None, None, 1.0),
    "Wb": (0.4, 100.0, 16.0, 16.0, 0.55, 2.5, 0.9, 4.0, 0.95, 1.024),
}


def iso8041_magnitude(f_hz, name):
    """|W| from ISO 8041-1's factors, each a ratio of polynomials in s (highest power first)
    evaluated by scipy.signal.freqs: band-limiting high and low pass (Butterworth), a-v
    transition, upward step normalised to (f5/f6)^2 at DC, and the gain K."""
    f1, f2, f3, f4, q4, f5, q5, f6, q6, gain = ISO8041_PARAMETERS[name]
    w1, w2, w3, w4 = (2 * np.pi * f for f in (f1, f2, f3, f4))
    factors = [
        ([1, 0, 0], [1, np.sqrt(2) * w1, w1**2]),  # s^2 / (s^2 + sqrt2 w1 s + w1^2)
        ([w2**2], [1, np.sqrt(2) * w2, w2**2]),
        ([w4**2 / w3, w4**2], [1, w4 / q4, w4**2]),
    ]
    if f5 is not None:
        w5, w6 = 2 * np.pi * f5, 2 * np.pi * f6
        factors.append(([1, w5 / q5, w5**2], [1, w6 / q6, w6**2]))
    response = np.full(np.shape(f_hz), gain, dtype=complex)
    for numerator, denominator in factors:
        response *= scipy.signal.freqs(numerator, denominator, worN=2 * np.pi * f_hz)[1]
    return np.abs(response)


def steady_sine(f_hz, amplitude_ms2=1.5, duration_s=20.0):
    """Whole number of periods of a sine sampled at FS_HZ, and its weighted second half."""
    n = int(round(round(duration_s * f_hz) / f_hz * FS_HZ))
    accel = amplitude_ms2 * np.sin(2 * np.pi * f_hz * np.arange(n) * DT_S)
    # Second half: past the filter transient (slowest pole decays as e^-1.8t)
    return accel, comfort.weight_record(accel, FS_HZ)[n // 2 :]


def test_wk_against_iso8041_annex_b():
    f_hz, expected = ISO8041_WK.T
    # The table is rounded to 4 significant digits
    np.testing.assert_allclose(np.abs(comfort.weighting_response(f_hz)), expected, rtol=5e-3)


@pytest.mark.parametrize("name", ["Wk", "Wd", "Wb"])
def test_zpk_and_state_space_agree_with_response(name):
    f_hz = np.logspace(-1, 2.7, 60)
    expected = comfort.weighting_response(f_hz, name)
    _, from_zpk = scipy.signal.freqs_zpk(*comfort.weighting_zpk(name), worN=2 * np.pi * f_hz)
    a, b, c, d = comfort.weighting_state_space(name)
    eye = np.eye(a.shape[0])
    from_ss = np.array(
        [(c @ np.linalg.solve(2j * np.pi * f * eye - a, b) + d).item() for f in f_hz]
    )
    # Same rational function in three algebraic forms: only rounding differs
    np.testing.assert_allclose(from_zpk, expected, rtol=1e-9)
    np.testing.assert_allclose(from_ss, expected, rtol=1e-9)


@pytest.mark.parametrize("name", ["Wk", "Wd"])
def test_wk_and_wd_against_iso2631_table_3(name):
    expected = np.array(ISO2631_TABLE3[name]) / 1000
    listed = np.isfinite(expected)
    computed = np.abs(comfort.weighting_response(ISO2631_NOMINAL_HZ[listed], name))
    # The table gives 3 significant digits (4 above 1000): at most 0.5 % rounding (at 100)
    np.testing.assert_allclose(computed, expected[listed], rtol=5e-3)


def test_independent_evaluation_reproduces_the_tables():
    """The independent evaluation used for Wb below reproduces the tabulated Wk and Wd."""
    f_hz, expected = ISO8041_WK.T
    np.testing.assert_allclose(iso8041_magnitude(f_hz, "Wk"), expected, rtol=5e-3)
    table = np.array(ISO2631_TABLE3["Wd"]) / 1000
    listed = np.isfinite(table)
    np.testing.assert_allclose(
        iso8041_magnitude(ISO2631_NOMINAL_HZ[listed], "Wd"), table[listed], rtol=5e-3
    )


@pytest.mark.parametrize("name", ["Wk", "Wd", "Wb"])
def test_weighting_at_the_iso8041_test_frequencies(name):
    """At ISO 8041-1's test frequencies 10^(n/10) Hz, n = -10..19 (0.1 to 79 Hz), |W| is the
    standard's analog weighting; for Wb, which neither table here lists, this is the check."""
    f_hz = 10 ** (np.arange(-10, 20) / 10)
    # Two evaluations of one rational function: only rounding differs
    np.testing.assert_allclose(
        np.abs(comfort.weighting_response(f_hz, name)), iso8041_magnitude(f_hz, name), rtol=1e-9
    )


def test_wd_has_no_step_factor():
    zeros, poles, _ = comfort.weighting_zpk("Wd")
    assert (len(zeros), len(poles)) == (3, 6)


@pytest.mark.parametrize("f_hz", [1.0, 2.5, 5.0, 12.5, 20.0])
def test_steady_sine_rms_vdv_mtvv(f_hz):
    amplitude_ms2 = 1.5
    _, aw = steady_sine(f_hz, amplitude_ms2)
    peak_ms2 = np.abs(comfort.weighting_response(f_hz)) * amplitude_ms2
    rms_ms2 = peak_ms2 / np.sqrt(2)
    duration_s = aw.size * DT_S
    # Tolerance 0.5 % as briefed; exact weighting and whole periods leave only rounding
    assert comfort.weighted_rms(aw, DT_S) == pytest.approx(rms_ms2, rel=5e-3)
    # int sin^4 over whole periods = 3T/8, so VDV = B (3T/8)^(1/4); same tolerance reason
    assert comfort.vdv(aw, DT_S) == pytest.approx(peak_ms2 * (3 * duration_s / 8) ** 0.25, rel=5e-3)
    # A 1 s window holds whole half-periods of sin^2 here, so MTVV = rms; 1 % as briefed
    assert comfort.mtvv(aw, DT_S) == pytest.approx(rms_ms2, rel=1e-2)


def test_weighting_exact_at_80_hz_where_bilinear_is_low():
    accel, aw = steady_sine(80.0)
    expected_ms2 = np.abs(comfort.weighting_response(80.0)) * np.sqrt(np.mean(accel**2))
    # 1 %: the accuracy the brief requires at 80 Hz, fs = 1 kHz
    assert comfort.weighted_rms(aw, DT_S) == pytest.approx(expected_ms2, rel=1e-2)
    # The same tolerance rejects a plain bilinear transform, which is about 3 % low here
    sos = scipy.signal.zpk2sos(*scipy.signal.bilinear_zpk(*comfort.weighting_zpk(), FS_HZ))
    bilinear = scipy.signal.sosfilt(sos, accel)[accel.size // 2 :]
    assert comfort.weighted_rms(bilinear, DT_S) < 0.98 * expected_ms2


def test_weight_record_against_state_space_simulation():
    # Hump-like C1 pulse late in a record that ends while the response still rings: a
    # wrapped-around FFT tail would show at the start, where a filter at rest gives 0
    t_s = np.arange(3000) * DT_S
    phase = np.clip((t_s - 2.5) / 0.4, 0.0, 1.0)
    accel = 2.5 * (1 - np.cos(2 * np.pi * phase))
    _, expected, _ = scipy.signal.lsim(comfort.weighting_state_space(), accel, t_s)
    # lsim's first-order hold and the FFT's band-limited reading of the samples differ by
    # O(dt^2) on a smooth input (2e-5 of the peak measured at 1 kHz)
    np.testing.assert_allclose(
        comfort.weight_record(accel, FS_HZ), expected, rtol=0, atol=1e-4 * np.max(np.abs(expected))
    )


def test_batch_with_n_valid_matches_each_record_alone():
    rng = np.random.default_rng(2631)
    lengths = [3000, 4500, 1200]
    records = [rng.normal(0.0, 1.0, n) * np.hanning(n) for n in lengths]
    batch = np.zeros((len(lengths), max(lengths)))
    for row, record in zip(batch, records):
        row[: record.size] = record
    weighted = comfort.weight_record(batch, FS_HZ)
    singles = [comfort.weight_record(record, FS_HZ) for record in records]
    for row, aw in zip(weighted, singles):
        # White noise excites the small acausal ringing of the Nyquist brick wall
        # (|Wk(fs/2)| = 1e-3), which different FFT lengths wrap differently
        np.testing.assert_allclose(row[: aw.size], aw, rtol=0, atol=1e-6 * np.max(np.abs(aw)))
    # Garbage past n_valid must not count
    padded = np.full_like(batch, 100.0)
    for row, aw in zip(padded, singles):
        row[: aw.size] = aw
    metrics = comfort.iso2631_metrics(padded, DT_S, n_valid=lengths)
    for i, aw in enumerate(singles):
        for key, value in comfort.iso2631_metrics(aw, DT_S).items():
            assert isinstance(value, float)
            # Same sums over the same samples, up to rounding
            assert metrics[key][i] == pytest.approx(value, rel=1e-12), key


@pytest.mark.parametrize(
    "aw_rms_ms2, label",
    [
        (0.2, "not uncomfortable"),
        (0.315, "a little uncomfortable"),
        (0.55, "a little uncomfortable / fairly uncomfortable"),
        (0.9, "fairly uncomfortable / uncomfortable"),
        (1.7, "very uncomfortable"),
        (3.0, "extremely uncomfortable"),
    ],
)
def test_comfort_band(aw_rms_ms2, label):
    assert comfort.comfort_band(aw_rms_ms2) == label


def test_comfort_band_vectorised():
    labels = comfort.comfort_band(np.array([0.1, 2.2]))
    assert isinstance(labels, np.ndarray)
    assert labels.tolist() == ["not uncomfortable", "very uncomfortable / extremely uncomfortable"]


def test_thresholds_are_sourced_data_with_a_measurement_position():
    from humpsim import ride

    for name, threshold in comfort.THRESHOLDS.items():
        assert threshold.name == name
        assert threshold.source and threshold.measured_on
        assert threshold.column.startswith("rated_")  # compared at the rated occupants
        assert threshold.column.removeprefix("rated_") in ride.OCCUPANT_METRICS
    brrc = comfort.THRESHOLDS["brrc_0.5g"]
    assert (brrc.column, brrc.limit) == ("rated_peak_accel_g", 0.5)
    # No limit without a defined measurement: the paper's RSS, ISO bands over one crossing.
    assert not any(k.startswith(("paper_", "iso_")) for k in comfort.THRESHOLDS)
