"""The ride model: closed forms, the exact solver against an independent ODE solver, physics sanity.

The reference is ``ride.reference_response``: scipy's DOP853 at rtol 1e-10 on the continuous
quarter-car equations with the exact road input, restarted at every profile breakpoint. It
shares only ``quarter_car_state_space`` (the equations) with the production solver.
"""

import numpy as np
import pytest

from humpsim import comfort, ride
from humpsim.profiles import PROFILES, make_profile
from humpsim.vehicles import VEHICLE_PRESETS, QuarterCar, get_vehicle

PASSENGER = VEHICLE_PRESETS["passenger"]
KMH = 1 / 3.6  # [m/s per km/h]

# Peak |a_s| and |j_s| of the exact solver against the reference: 0.5 %, the accuracy the
# project promises at the default dt (measured worst on these cases: 0.13 % on a, 0.19 % on jerk)
REFERENCE_RTOL = 5e-3


def reference_peaks(profile, vehicle, speed_ms):
    """Reference peaks for a constant-speed crossing over the solver's evaluation window."""
    t_end_s = profile.length_m / speed_ms + ride.discretise(vehicle).tail_s
    return ride.reference_response(profile, vehicle, lambda t: speed_ms * t, t_end_s,
                                   breakpoints_s=np.asarray(profile.breakpoints_m) / speed_ms)


def random_cases(n=30, seed=2631):
    """Random crossings over every analytic family, every preset and overridden presets."""
    rng = np.random.default_rng(seed)
    families = [name for name in PROFILES if name != "measured"]  # default options if new
    presets = list(VEHICLE_PRESETS)
    cases = []
    for i in range(n):
        name = families[i % len(families)]
        h, L = rng.uniform(0.03, 0.15), rng.uniform(2.0, 8.0)
        options = {}
        if name == "flat-top":
            options = {"plateau_m": rng.uniform(0.0, 0.6) * L,
                       "ramp_shape": ["straight", "sinusoidal"][rng.integers(2)]}
        elif name == "parabolic-filleted":
            options = {"fillet_m": rng.uniform(0.1, 0.45) * L}
        vehicle = VEHICLE_PRESETS[presets[i % len(presets)]]
        if i >= len(presets):  # the first round is the presets as published
            vehicle = vehicle.with_overrides(**{
                key: getattr(vehicle, key) * rng.uniform(0.6, 1.6)
                for key in ("ms_kg", "mu_kg", "ks_n_m", "cs_ns_m", "kt_n_m")})
        speed_kmh = rng.uniform(10.0, 60.0)
        cases.append(pytest.param(make_profile(name, h, L, **options), vehicle, speed_kmh,
                                  id=f"{i}-{name}-{vehicle.name.split()[0]}-{speed_kmh:.0f}kmh"))
    return cases


@pytest.mark.parametrize("profile, vehicle, speed_kmh", random_cases())
def test_exact_solver_matches_reference_ode_solver(profile, vehicle, speed_kmh):
    result = ride.constant_speed(profile, vehicle, speed_kmh * KMH)
    accel, jerk = reference_peaks(profile, vehicle, speed_kmh * KMH)
    assert result.peak_accel_ms2[0] == pytest.approx(accel, rel=REFERENCE_RTOL)
    assert result.peak_jerk_ms3[0] == pytest.approx(jerk, rel=REFERENCE_RTOL)


@pytest.mark.parametrize("name, options, vehicle, v0_kmh, decel_ms2", [
    ("parabolic", {}, "passenger", 35.0, 3.0),
    ("sinusoidal", {}, "suv", 30.0, 2.0),
    ("c2-polynomial", {}, "bus", 25.0, 1.5),
    ("flat-top", {"plateau_m": 2.0, "ramp_shape": "sinusoidal"}, "van", 40.0, 4.0),
    ("parabolic-filleted", {"fillet_m": 0.8}, "passenger", 20.0, -1.5),  # accelerating away
])
def test_speed_trace_with_constant_deceleration_matches_reference(name, options, vehicle,
                                                                  v0_kmh, decel_ms2):
    profile = make_profile(name, 0.10, 5.0, **options)
    car = VEHICLE_PRESETS[vehicle]
    x0_m, v0_ms, b = -3.0, v0_kmh * KMH, decel_ms2

    def position_m(t):
        return x0_m + v0_ms * t - b * np.asarray(t) ** 2 / 2

    def time_at(x_m):  # the earlier root of x0 + v0 t - b t^2 / 2 = x
        return 2 * (x_m - x0_m) / (v0_ms + np.sqrt(v0_ms**2 - 2 * b * (x_m - x0_m)))

    t_s = np.arange(0.0, time_at(profile.length_m + 1.0), 0.1)  # SUMO-like 0.1 s steps
    trace = ride.SpeedTrace(t_s, position_m(t_s), v0_ms - b * t_s)
    assert trace.speed_ms.min() > 0 and trace.position_m[-1] > profile.length_m
    result = ride.speed_traces(profile, car, [trace])

    t_exit_s = time_at(profile.length_m)
    accel, jerk = ride.reference_response(
        profile, car, position_m, t_exit_s + ride.discretise(car).tail_s,
        breakpoints_s=[time_at(x) for x in profile.breakpoints_m])
    assert result.crossing_time_s[0] == pytest.approx(t_exit_s - time_at(0.0), abs=0.002)  # dt
    assert result.peak_accel_ms2[0] == pytest.approx(accel, rel=REFERENCE_RTOL)
    assert result.peak_jerk_ms3[0] == pytest.approx(jerk, rel=REFERENCE_RTOL)


def test_constant_speed_trace_equals_constant_speed():
    profile = make_profile("sinusoidal", 0.08, 3.5)
    v_ms = 27 * KMH
    t_s = np.linspace(-1.0, 2.0, 31)
    trace = ride.SpeedTrace(t_s, v_ms * t_s, np.full_like(t_s, v_ms))
    by_trace = ride.speed_traces(profile, PASSENGER, [trace])
    direct = ride.constant_speed(profile, PASSENGER, v_ms)
    for key in ("peak_accel_ms2", "peak_jerk_ms3", "wk_rms_ms2", "vdv_ms175"):
        # Same samples up to the bisection's 1e-15 s entry time: only rounding differs
        assert getattr(by_trace, key)[0] == pytest.approx(getattr(direct, key)[0], rel=1e-9), key


def test_rigid_closed_forms():
    v_ms = np.array([20.0, 30.0, 40.0]) * KMH
    h, L = 0.10, 4.0
    rtol = 1e-9  # exact: the maxima sit at the sampled ends or centre, rounding only
    accel, jerk = ride.rigid_peaks(make_profile("parabolic", h, L), v_ms)
    np.testing.assert_allclose(accel, 8 * h * v_ms**2 / L**2, rtol=rtol)
    assert np.all(jerk == 0.0)
    accel, jerk = ride.rigid_peaks(make_profile("sinusoidal", h, L), v_ms)
    np.testing.assert_allclose(accel, 2 * np.pi**2 * h * v_ms**2 / L**2, rtol=rtol)
    np.testing.assert_allclose(jerk, 4 * np.pi**3 * h * v_ms**3 / L**3, rtol=rtol)
    # 64 s^3 (1-s)^3: |z''| peaks at the crest, 24 h / L^2
    accel, _ = ride.rigid_peaks(make_profile("c2-polynomial", h, L), v_ms)
    np.testing.assert_allclose(accel, 24 * h * v_ms**2 / L**2, rtol=rtol)
    circle = make_profile("circular", h, L)
    accel, _ = ride.rigid_peaks(circle, v_ms)  # |z''| = R^2 / (R - h)^3 at the ends
    np.testing.assert_allclose(accel, circle.radius_m**2 / (circle.radius_m - h) ** 3 * v_ms**2,
                               rtol=rtol)


def test_quasi_static_crossing_follows_the_rigid_body():
    # A C2 hump crossed at walking pace: the body follows the road, a_s -> z'' V^2.
    profile = make_profile("c2-polynomial", 0.10, 8.0)
    v_ms = 2 * KMH
    result = ride.constant_speed(profile, PASSENGER, v_ms)
    rigid_accel, _ = ride.rigid_peaks(profile, v_ms)
    # Quasi-static error ~ (input frequency / body frequency)^2: 0.5 % here
    assert result.peak_accel_ms2[0] == pytest.approx(float(rigid_accel), rel=1e-2)


def test_response_is_linear_in_height():
    speeds_ms = np.array([15.0, 25.0, 40.0]) * KMH
    for name in ("parabolic", "flat-top", "c2-polynomial"):
        once = ride.constant_speed(make_profile(name, 0.06, 4.0), PASSENGER, speeds_ms)
        twice = ride.constant_speed(make_profile(name, 0.12, 4.0), PASSENGER, speeds_ms)
        for key in ("peak_accel_ms2", "peak_accel_g", "peak_jerk_ms3", "max_suspension_travel_m",
                    "wk_rms_ms2", "mtvv_ms2", "vdv_ms175"):
            # A linear system fed 2z: every step scales exactly by 2; only rounding differs
            np.testing.assert_allclose(getattr(twice, key), 2 * getattr(once, key), rtol=1e-9,
                                       err_msg=f"{name} {key}")
        np.testing.assert_allclose(twice.crest_factor, once.crest_factor, rtol=1e-9)
        # The dynamic tyre force doubles; the static load does not
        static_n = PASSENGER.static_tire_load_n
        np.testing.assert_allclose(twice.min_tire_load_n - static_n,
                                   2 * (once.min_tire_load_n - static_n), rtol=1e-9)


def test_passenger_quarter_car_modes():
    (body_hz, body_zeta), (hop_hz, hop_zeta) = PASSENGER.modes()
    # Coupled, damped modes (eigenvalues of the state matrix, f = |lambda| / 2 pi): 1.124 Hz
    # and 9.264 Hz; 0.5 % is rounding room for these four-digit values
    assert body_hz == pytest.approx(1.124, rel=5e-3)
    assert hop_hz == pytest.approx(9.264, rel=5e-3)
    assert body_zeta == pytest.approx(0.203, rel=5e-3)
    assert hop_zeta == pytest.approx(0.147, rel=5e-3)
    # paper-notes.md's 1.16 Hz / 9.3 Hz are the decoupled frequencies sqrt(ks/ms) / 2 pi and
    # sqrt((ks + kt)/mu) / 2 pi, printed to 2-3 digits (hence 0.5 %)
    ms, mu, ks, kt = PASSENGER.ms_kg, PASSENGER.mu_kg, PASSENGER.ks_n_m, PASSENGER.kt_n_m
    assert np.sqrt(ks / ms) / (2 * np.pi) == pytest.approx(1.16, rel=5e-3)
    assert np.sqrt((ks + kt) / mu) / (2 * np.pi) == pytest.approx(9.3, rel=5e-3)
    # Neither is the paper's "~12 Hz"
    assert hop_hz < 10.0


def test_from_frequencies_presets_have_their_stated_decoupled_frequencies():
    car = QuarterCar.from_frequencies(450, 70, 1.3, 11.0, 0.30)
    assert np.sqrt(car.ks_n_m / car.ms_kg) / (2 * np.pi) == pytest.approx(1.3, rel=1e-12)
    assert np.sqrt((car.ks_n_m + car.kt_n_m) / car.mu_kg) / (2 * np.pi) == pytest.approx(
        11.0, rel=1e-12)
    assert car.damping_ratio == pytest.approx(0.30, rel=1e-12)  # algebra, rounding only


@pytest.mark.parametrize("name", ["parabolic", "sinusoidal", "c2-polynomial", "flat-top"])
def test_jerk_from_the_state_is_the_derivative_of_acceleration(name):
    profile = make_profile(name, 0.10, 4.0)
    dt_s = 0.001
    speeds_ms = np.array([20.0, 40.0]) * KMH
    result = ride.constant_speed(profile, PASSENGER, speeds_ms, dt_s=dt_s, keep_histories=True)
    for i, v_ms in enumerate(speeds_ms):
        # The fine grid only: the free decay after it is sampled coarsely (ride docstring).
        t = result.histories["time_s"][i]
        fine = np.argmax(~np.isclose(np.diff(t), dt_s)) + 1
        assert t[fine - 1] >= result.crossing_time_s[i]
        accel = result.histories["accel_ms2"][i][:fine]
        jerk = result.histories["jerk_ms3"][i][:fine]
        central = np.gradient(accel, dt_s)[1:-1]
        error = np.abs(central - jerk[1:-1]) / np.max(np.abs(jerk))
        # At a slope step (C0 edge) the jerk has a corner (its slope jumps by cs kt dz' V /
        # (ms mu)), which central differences round off by ~dt/4 times that: 1.3 % at 1 ms
        assert error.max() < 2e-2
        # Away from the breakpoints central differences are O(dt^2): below 0.1 %
        k = np.arange(1, len(accel) - 1)
        corners = np.asarray(profile.breakpoints_m) / (v_ms * dt_s)
        away = np.min(np.abs(k[:, None] - corners[None, :]), axis=1) > 3
        assert error[away].max() < 1e-3


def test_results_do_not_depend_on_the_time_step():
    speeds_ms = np.array([15.0, 20.0, 30.0, 40.0, 50.0]) * KMH
    keys = ("peak_accel_ms2", "peak_jerk_ms3", "max_suspension_travel_m", "wk_rms_ms2",
            "mtvv_ms2", "vdv_ms175")
    for name, options in (("parabolic", {}), ("sinusoidal", {}), ("c2-polynomial", {}),
                          ("flat-top", {"ramp_shape": "straight"}),
                          ("flat-top", {"ramp_shape": "sinusoidal"}),
                          ("parabolic-filleted", {})):
        profile = make_profile(name, 0.10, 4.0, **options)
        fine = ride.constant_speed(profile, PASSENGER, speeds_ms, dt_s=0.001)
        for dt_s, rtol in ((0.002, 3e-3), (0.005, 1e-2)):
            coarse = ride.constant_speed(profile, PASSENGER, speeds_ms, dt_s=dt_s)
            for key in keys:
                # 2 ms (the default) vs 1 ms: 0.3 %, the step-independence promise (measured
                # <= 0.08 %). 5 ms: 1 %; measured up to 0.67 % (jerk: the road is linear between
                # samples, an O(dt^2) error the tyre passes straight to the jerk; peak a: 0.47 %
                # at 50 km/h, 6 ms behind a C0 edge), so 5 ms misses the 0.3 % promise
                np.testing.assert_allclose(getattr(coarse, key), getattr(fine, key), rtol=rtol,
                                           err_msg=f"{profile.describe()} dt={dt_s} {key}")


def test_batch_equals_one_at_a_time():
    profile = make_profile("flat-top", 0.10, 6.0, plateau_m=2.0, ramp_shape="sinusoidal")
    speeds_ms = np.array([12.0, 45.0, 25.0, 33.0, 18.0]) * KMH  # unsorted: different windows
    batch = ride.constant_speed(profile, PASSENGER, speeds_ms)
    frame = batch.to_pandas()
    for i, v_ms in enumerate(speeds_ms):
        single = ride.constant_speed(profile, PASSENGER, v_ms).to_pandas().iloc[0]
        for key, value in single.items():
            if isinstance(value, str) or isinstance(value, (bool, np.bool_)):
                assert frame[key].iloc[i] == value, key
            else:
                # Same recursion on the same samples; padding never enters: rounding only
                assert frame[key].iloc[i] == pytest.approx(value, rel=1e-12), key


def test_wheel_lift_off_flag():
    harsh = ride.constant_speed(make_profile("parabolic", 0.15, 3.0), PASSENGER, 50 * KMH)
    assert harsh.wheel_lift_off[0] and harsh.min_tire_load_n[0] < 0
    gentle = ride.constant_speed(make_profile("parabolic", 0.10, 4.0), PASSENGER, 20 * KMH)
    assert not gentle.wheel_lift_off[0]
    assert 0 < gentle.min_tire_load_n[0] < PASSENGER.static_tire_load_n


def test_weighted_output_is_wk_of_the_acceleration():
    # The Wk filter is cascaded to the quarter car; weighting the sampled a_s afterwards
    # (comfort.weight_record, exact in the frequency domain) must give the same a_w(t) on the
    # fine grid (the free decay after it is sampled coarsely).
    dt_s = ride.DEFAULT_DT_S
    result = ride.constant_speed(make_profile("parabolic", 0.10, 4.0), PASSENGER, 25 * KMH,
                                 keep_histories=True)
    t = result.histories["time_s"][0]
    fine = np.argmax(~np.isclose(np.diff(t), dt_s)) + 1
    cascade = result.histories["weighted_accel_ms2"][0]
    afterwards = comfort.weight_record(result.histories["accel_ms2"][0][:fine], 1 / dt_s)
    # The two read the samples differently (linear between them vs band-limited): an O(dt^2)
    # difference, 3e-5 of the peak measured at 2 ms; the last 0.1 s is left out because the
    # frequency-domain weighting is not strictly causal at the record's cut.
    keep = fine - 50
    np.testing.assert_allclose(afterwards[:keep], cascade[:keep], rtol=0,
                               atol=2e-4 * np.max(np.abs(cascade)))


def test_streaming_metrics_equal_comfort_on_the_histories():
    """The compiled pass takes the ISO 2631 quantities on the fly; comfort.iso2631_metrics on
    the kept histories, with each sample's duration, must give the same numbers."""
    result = ride.constant_speed(make_profile("sinusoidal", 0.10, 3.7), get_vehicle("bus"),
                                 np.array([15.0, 30.0, 45.0]) * KMH, keep_histories=True)
    for i in range(3):
        t = result.histories["time_s"][i]
        weighted = result.histories["weighted_accel_ms2"][i]
        fine = np.argmax(~np.isclose(np.diff(t), ride.DEFAULT_DT_S)) + 1
        durations = np.where(np.arange(len(t)) < fine, ride.DEFAULT_DT_S, ride._FREE_DT_S)
        iso = comfort.iso2631_metrics(weighted, durations)
        for key in ("wk_rms_ms2", "mtvv_ms2", "vdv_ms175", "crest_factor"):
            # the same sums in another order: round-off only
            assert iso[key] == pytest.approx(getattr(result, key)[i], rel=1e-9), key
        assert durations.sum() == pytest.approx(result.window_s[i], rel=1e-12)


def test_evaluation_window():
    model = ride.discretise(PASSENGER)
    A, _, _, _ = ride.ride_state_space(PASSENGER)
    # Three time constants of the slowest mode: here the body mode (zeta omega = 1.43 /s),
    # slower than Wk's 0.4 Hz high-pass (1.78 /s)
    assert model.tail_s == pytest.approx(3 / -np.max(np.linalg.eigvals(A).real), rel=1e-12)
    assert model.tail_s == pytest.approx(3 / (0.2028 * 2 * np.pi * 1.1237), rel=1e-3)
    result = ride.constant_speed(make_profile("parabolic", 0.10, 4.0), PASSENGER, 30 * KMH)
    assert result.crossing_time_s[0] == pytest.approx(0.48, abs=ride.DEFAULT_DT_S)
    # The window is rounded up to the coarse grid of the free decay (ride docstring).
    tail = result.window_s[0] - result.crossing_time_s[0]
    assert model.tail_s - ride.DEFAULT_DT_S <= tail <= model.tail_s + ride._FREE_DT_S


def test_trace_kinematics_of_constant_deceleration_are_the_closed_form():
    # The Hermite path is exact for constant acceleration; what is left is the linear step
    # inside 1/64 of a 0.1 s interval: far below 1 microsecond.
    length_m, x0_m, v0_ms, b = 4.0, -3.0, 30 * KMH, 2.0

    def time_at(x_m):  # the earlier root of x0 + v0 t - b t^2 / 2 = x
        return 2 * (x_m - x0_m) / (v0_ms + np.sqrt(v0_ms**2 - 2 * b * (x_m - x0_m)))

    t_s = np.arange(0.0, time_at(length_m + 1.0), 0.1)
    accelerating = ride.SpeedTrace(t_s, x0_m + v0_ms * t_s + t_s**2 / 2, v0_ms + t_s)
    braking = ride.SpeedTrace(t_s, x0_m + v0_ms * t_s - b * t_s**2 / 2, v0_ms - b * t_s)
    kinematics = ride.trace_kinematics([braking, accelerating], length_m)
    assert kinematics.entry_time_s[0] == pytest.approx(time_at(0.0), abs=1e-6)
    assert kinematics.exit_time_s[0] == pytest.approx(time_at(length_m), abs=1e-6)
    # Lowest at the trailing edge, braking; at the leading edge, accelerating. Speeds at the
    # edges are interpolated linearly in position between samples: exact to the curvature
    # of v(x) over one 0.1 s step (about 2 mm/s here).
    assert kinematics.min_speed_ms[0] == pytest.approx(
        np.sqrt(v0_ms**2 - 2 * b * (length_m - x0_m)), abs=5e-3)
    assert kinematics.min_speed_ms[1] == pytest.approx(np.sqrt(v0_ms**2 + 2 * -x0_m),
                                                       abs=5e-3)


def test_trace_kinematics_of_a_vehicle_stopped_on_the_hump():
    # Queued on the hump: positions repeat while stopped; a time recorded twice is dropped.
    t_s = np.array([0.0, 1.0, 1.0, 2.0, 3.0, 4.0, 5.0])
    x_m = np.array([-2.0, 0.5, 0.5, 1.0, 1.0, 3.0, 5.0])
    v_ms = np.array([2.5, 1.0, 1.0, 0.0, 0.0, 2.0, 2.0])
    kinematics = ride.trace_kinematics([ride.SpeedTrace(t_s, x_m, v_ms)], 4.0)
    assert 0.0 < kinematics.entry_time_s[0] < 1.0
    assert 4.0 < kinematics.exit_time_s[0] < 5.0
    assert kinematics.min_speed_ms[0] == 0.0
    result = ride.speed_traces(make_profile("sinusoidal", 0.08, 4.0), PASSENGER,
                               [ride.SpeedTrace(t_s, x_m, v_ms)])
    assert result.crossing_time_s[0] == pytest.approx(
        kinematics.exit_time_s[0] - kinematics.entry_time_s[0], abs=ride.DEFAULT_DT_S)


def test_a_trace_that_does_not_span_the_hump_is_refused():
    t_s = np.linspace(0.0, 1.0, 11)
    with pytest.raises(ValueError, match="must run from before the hump"):
        ride.trace_kinematics([ride.SpeedTrace(t_s, 1.0 + t_s, np.ones(11))], 4.0)
