"""The controller's visit scheduling bounds (the controller itself runs in test_run.py)."""

import math

import libsumo
import pytest
import sumolib

from humpsim.traffic.controller import earliest_arrival_s, earliest_braking_s
from test_run import CORRIDOR


def test_earliest_arrival_is_the_kinematic_bound():
    # Cruising at the top speed: distance / speed.
    assert earliest_arrival_s(100.0, 10.0, 10.0, 2.0) == pytest.approx(10.0)
    # From rest, never reaching the top speed: d = a t^2 / 2.
    assert earliest_arrival_s(25.0, 0.0, 50.0, 2.0) == pytest.approx(5.0)
    # From rest to 10 m/s in 5 s (25 m), then 75 m at 10 m/s.
    assert earliest_arrival_s(100.0, 0.0, 10.0, 2.0) == pytest.approx(12.5)
    # Faster than the top speed already (a faster road behind it): keeps its speed at most.
    assert earliest_arrival_s(30.0, 15.0, 10.0, 2.0) == pytest.approx(2.0)
    # Nothing to cover.
    assert earliest_arrival_s(-3.0, 5.0, 10.0, 2.0) == 0.0


def test_earliest_arrival_never_later_than_any_allowed_motion():
    # Any motion within the limits covers the distance no sooner: here, a vehicle that
    # accelerates at half the rate, sampled densely.
    speed, top, accel, distance = 4.0, 14.0, 1.5, 180.0
    bound = earliest_arrival_s(distance, speed, top, accel)
    t, x, v, dt = 0.0, 0.0, speed, 1e-3
    while x < distance:
        v = min(v + accel / 2 * dt, top)
        x += v * dt
        t += dt
    assert t >= bound
    assert math.isfinite(bound)


def _first_step_s(speed, top, accel, step, reached):
    """The time of the first step at which the fastest motion SUMO allows (its Euler update:
    full acceleration up to the top speed, each step moved at its new speed) has
    ``reached(x, v)`` (covered distance x [m], speed v [m/s]), by stepping it."""
    t, x, v = 0.0, 0.0, speed
    while not reached(x, v):
        v = min(v + accel * step, top)
        x += v * step
        t += step
    return t


def _first_step_at_s(distance, speed, top, accel, step):
    """The first step at which the fastest motion has covered ``distance``."""
    return _first_step_s(speed, top, accel, step, lambda x, v: x >= distance)


@pytest.mark.parametrize(
    "distance, speed, top, step",
    [
        (40.0, 0.0, 16.9, 1.0),  # from rest, 40 m short of a hump, at 1 s: 6 steps
        (40.0, 0.0, 16.9, 0.1),
        (300.0, 2.0, 14.0, 1.0),  # reaches the top speed first, then cruises
        (100.0, 13.0, 13.0, 1.0),  # cruising at the top speed
    ],
)
def test_earliest_arrival_in_euler_steps_is_the_stepped_motions(distance, speed, top, step):
    """With the step, the bound is that of SUMO's Euler steps: never after the first step
    that covers the distance, and within one step of it (the steps' times are the only
    times the bound must hold at)."""
    accel = 2.6
    first = _first_step_at_s(distance, speed, top, accel, step)
    bound = earliest_arrival_s(distance, speed, top, accel, step)
    assert first - step - 1e-9 <= bound <= first + 1e-9


def test_continuous_bound_is_late_for_euler_steps():
    """From rest at 0.1 s, 40 m are covered at the 55th step (5.5 s: 0.26 m/s more each
    step: 0.013 n (n + 1) >= 40 m); the continuous motion takes sqrt(2 40 / 2.6) = 5.547 s,
    later than that step, so a visit scheduled by it could come after the vehicle passed."""
    assert _first_step_at_s(40.0, 0.0, 16.9, 2.6, 0.1) == pytest.approx(5.5)
    assert earliest_arrival_s(40.0, 0.0, 16.9, 2.6) == pytest.approx(math.sqrt(80 / 2.6))
    assert earliest_arrival_s(40.0, 0.0, 16.9, 2.6, 0.1) <= 5.5


def _first_braking_step_s(distance, speed, target, top, accel, decel, step):
    """The first step at which the fastest motion meets the braking condition."""

    def braking(x, v):
        return (distance - x) - v * step <= (v**2 - target**2) / (2 * decel)

    return _first_step_s(speed, top, accel, step, braking)


@pytest.mark.parametrize(
    "distance, speed, top",
    [
        (150.0, 13.0, 13.0),  # cruising at the top speed: linear part only
        (150.0, 5.0, 14.0),  # accelerating all the way to the braking point
        (300.0, 2.0, 14.0),  # reaches the top speed first, then cruises
        (10.0, 14.0, 14.0),  # already past the braking point
    ],
)
def test_earliest_braking_is_never_after_the_fastest_motions_braking_step(distance, speed, top):
    target, accel, decel, step = 5.0, 2.0, 1.5, 0.1
    first = _first_braking_step_s(distance, speed, target, top, accel, decel, step)
    bound = earliest_braking_s(distance, speed, target, top, accel, decel, step)
    assert bound <= first + 1e-9
    # Tight: the continuous motion's root, less the Euler steps' extra distance, is within
    # two steps of the stepped motion's first braking step.
    assert bound > first - 2 * step


def test_a_release_order_holds_the_vehicle_on_its_ramp():
    """The controller bounds a released vehicle's motion by its release order's ramp: SUMO's
    slowDown to a higher speed raises the speed linearly over its duration and no faster (a
    car at 5 m/s told to reach 14 m/s in 9 s: 1 m/s more each 1 s step, though its vType
    could gain 2.6), then hands the vehicle back to its own car following."""
    libsumo.start([sumolib.checkBinary("sumo"), "-n", str(CORRIDOR), "--step-length", "1"])
    try:
        libsumo.route.add("r", ["E0", "E1", "E2", "E3"])
        libsumo.vehicle.add("v", "r", departSpeed="0")
        libsumo.vehicle.slowDown("v", 5.0, 5.0)
        for _ in range(6):
            libsumo.simulationStep()
        assert libsumo.vehicle.getSpeed("v") == pytest.approx(5.0)
        libsumo.vehicle.slowDown("v", 14.0, 9.0)
        speeds = []
        for _ in range(9):
            libsumo.simulationStep()
            speeds.append(libsumo.vehicle.getSpeed("v"))
        assert speeds == pytest.approx([6.0 + i for i in range(9)])
    finally:
        libsumo.close()
