"""Vehicle models and their presets per ride class.

A vehicle model is a parameter dataclass with a ``kind`` and a ``state_space()`` method that
returns a :class:`linear.LinearVehicle` (a linear state-space model with one road input per
axle and named outputs); the ride solver takes any of them. Kinds (:data:`MODEL_KINDS`):

- ``half-car`` (:mod:`.half_car`): 4-DOF pitch-plane model with seated and standing
  occupants: what the occupants feel. The default.
- ``quarter-car`` (:mod:`.quarter_car`): the seed paper's 2-DOF quarter car: the body over
  one axle. Kept for the paper's tables and for comparison.

Presets (:data:`RIDE_CLASSES`): per ride class, one model of each kind it has, with a source
or stated assumption. ``humpsim vehicles`` lists them.

References
----------
.. [1] A. N. Mazumder, IJERT 15(03), 2026, doi:10.5281/zenodo.18910673 (passenger quarter car;
   the same set as MathWorks' "Robust Control of an Active Suspension" example).
.. [2] M. W. Sayers, T. D. Gillespie, C. A. V. Queiroz, "The International Road Roughness
   Experiment", World Bank Technical Paper 46, 1986; ASTM E1926 (IRI Golden Car).
.. [3] University of Michigan, Control Tutorials for MATLAB and Simulink (CTMS), "Suspension:
   System Modeling" (bus quarter model: masses and stiffnesses).
.. [4] D. Cebon, Handbook of Vehicle-Road Interaction, Swets & Zeitlinger, 1999 (truck body
   1.5-3 Hz on steel springs, 1-1.5 Hz on air springs; wheel hop 8-12 Hz).
.. [5] T. D. Gillespie, Fundamentals of Vehicle Dynamics, SAE, 1992, ch. 5 (ride frequencies
   1-1.5 Hz, front below rear, dynamic index about 1).
.. [6] S. D. Fairley, M. J. Griffin, "The apparent mass of the seated human body: vertical
   vibration", J. Biomechanics 22(2), 1989, 81-94 (a seated person as a 1-DOF oscillator
   of 5 Hz with damping ratio 0.475, fitted to 60 subjects).
.. [7] ISO 2631-1:1997, 5.2 (standing persons: measured at the floor under the feet).
"""

from __future__ import annotations

import functools
import math

from .half_car import HalfCar
from .linear import LinearVehicle, Occupant, flat_parameters, with_parameters
from .quarter_car import QuarterCar

MODEL_KINDS = {"half-car": HalfCar, "quarter-car": QuarterCar}

VehicleModel = HalfCar | QuarterCar
"""Any vehicle model of this package (each has ``kind``, ``name`` and ``state_space()``)."""
"""Model kind -> parameter class."""

_CAR_SEAT = {"seat_hz": 4.0, "seat_damping_ratio": 0.30}
# A car seat with its occupant: about 4 Hz, damping ratio 0.3 (assumption within the usual
# 4-5 Hz and 0.3-0.4 of seat transmissibility measurements; Griffin 1990, ch. 5).
_FIRM_SEAT = {"seat_hz": 5.0, "seat_damping_ratio": 0.475}
# A bus seat, firm and thinly padded: the seated body's own resonance, Fairley & Griffin [6].
_SUSPENDED_SEAT = {"seat_hz": 1.8, "seat_damping_ratio": 0.35}
# A suspension driver's seat of a truck cab (assumption: 1.5-2 Hz, the range of such seats
# in ISO 7096 class tests; the cab's own suspension is not modelled separately).

_HALF_CARS = {
    "passenger": HalfCar.from_frequencies(
        620,
        2.70,
        1.08,
        1.0,
        1.25,
        1.45,
        0.30,
        40,
        35,
        200_000,
        200_000,
        (Occupant("driver_seat", 1.30, **_CAR_SEAT),),
        rated=("driver_seat",),
        name="passenger",
        source="assumption: a compact/mid-size car, half of 1.24 t sprung, wheelbase 2.70 m, "
        "60/40 weight split, DI 1, front 1.25 Hz and rear 1.45 Hz (Olley's rules, "
        "Gillespie 1992), damping ratio 0.30, unsprung 40/35 kg, tyres 200 kN/m; "
        "driver's hip point 1.30 m behind the front axle; seat 4 Hz, 0.30",
    ),
    "suv": HalfCar.from_frequencies(
        850,
        2.85,
        1.20,
        1.0,
        1.20,
        1.40,
        0.30,
        55,
        50,
        220_000,
        220_000,
        (Occupant("driver_seat", 1.35, **_CAR_SEAT),),
        rated=("driver_seat",),
        name="suv",
        source="assumption: a 1.9 t SUV, wheelbase 2.85 m, 58/42 split, DI 1, front "
        "1.2 Hz, rear 1.4 Hz, damping ratio 0.30, unsprung 55/50 kg, tyres 220 kN/m; "
        "driver 1.35 m behind the front axle; seat 4 Hz, 0.30",
    ),
    "van": HalfCar.from_frequencies(
        1_400,
        3.66,
        1.60,
        1.0,
        1.30,
        1.60,
        0.30,
        70,
        90,
        300_000,
        300_000,
        (Occupant("driver_seat", 0.45, **_CAR_SEAT),),
        rated=("driver_seat",),
        name="van",
        source="assumption: a 3.5 t delivery van (a Sprinter-size wheelbase of 3.66 m), "
        "56/44 split laden, DI 1, front 1.3 Hz, rear 1.6 Hz (leaf springs), damping "
        "ratio 0.30, unsprung 70/90 kg, tyres 300 kN/m; driver 0.45 m behind the "
        "front axle (forward cab); seat 4 Hz, 0.30",
    ),
    "bus": HalfCar.from_frequencies(
        6_600,
        5.90,
        3.90,
        1.3,
        1.10,
        1.20,
        0.25,
        350,
        650,
        800_000,
        1_600_000,
        (
            Occupant("front_seat", 0.30, **_FIRM_SEAT),
            Occupant("middle_seat", 3.00, **_FIRM_SEAT),
            Occupant("rear_seat", 7.50, **_FIRM_SEAT),
            Occupant("standing_middle", 3.00),
        ),
        rated=("front_seat", "middle_seat", "rear_seat", "standing_middle"),
        name="bus",
        source="assumption: a laden 12 m city bus (15 t), half of 13.2 t sprung, wheelbase "
        "5.90 m, one third of the load on the front axle, DI 1.3 (mass in the "
        "overhangs), air suspension 1.1/1.2 Hz (Cebon 1999: 1-1.5 Hz), damping ratio "
        "0.25, unsprung 350/650 kg per side, tyres 800 kN/m single front, 1.6 MN/m "
        "twin rear; seated passengers over the front axle, mid-wheelbase and in the "
        "rear overhang 1.6 m behind the rear axle on firm seats (Fairley & Griffin "
        "1989: 5 Hz, 0.475), a standing passenger mid-wheelbase (ISO 2631-1: at the "
        "floor)",
    ),
    "heavy-truck": HalfCar.from_frequencies(
        6_500,
        4.50,
        2.40,
        1.0,
        1.80,
        2.20,
        0.15,
        450,
        900,
        900_000,
        1_800_000,
        (Occupant("driver_seat", -0.20, **_SUSPENDED_SEAT),),
        rated=("driver_seat",),
        name="heavy-truck",
        source="assumption from Cebon 1999: a laden 16 t two-axle rigid truck, half of 13 t "
        "sprung, wheelbase 4.5 m, steel leaf springs 1.8 Hz front and 2.2 Hz rear, "
        "damping ratio 0.15, unsprung 450/900 kg per side, tyres 0.9/1.8 MN/m; "
        "cab-over driver 0.2 m ahead of the front axle on a suspension seat "
        "(1.8 Hz, 0.35; the cab mounts are not modelled)",
    ),
    "fire-engine": HalfCar.from_frequencies(
        5_800,
        4.00,
        2.00,
        1.0,
        1.70,
        2.00,
        0.20,
        400,
        800,
        900_000,
        1_800_000,
        (
            Occupant("driver_seat", -0.20, **_SUSPENDED_SEAT),
            Occupant("crew_seat", 1.20, **_CAR_SEAT),
        ),
        rated=("driver_seat", "crew_seat"),
        name="fire-engine",
        source="assumption from Cebon 1999 truck ranges: a 14 t fire appliance, half of "
        "11.6 t sprung, wheelbase 4.0 m, steel springs 1.7/2.0 Hz, damping ratio 0.20, "
        "unsprung 400/800 kg per side, tyres 0.9/1.8 MN/m; driver 0.2 m ahead of the "
        "front axle on a suspension seat (1.8 Hz, 0.35), crew behind the cab "
        "partition 1.2 m behind it (4 Hz, 0.30)",
    ),
    "motorcycle": HalfCar.from_frequencies(
        230,
        1.45,
        0.75,
        1.0,
        1.80,
        2.00,
        0.30,
        15,
        20,
        150_000,
        180_000,
        (Occupant("rider_seat", 0.85, **_CAR_SEAT),),
        rated=("rider_seat",),
        name="motorcycle",
        source="assumption: a 250 kg motorcycle with rider (the whole bike: one front, one "
        "rear wheel), wheelbase 1.45 m, even split, DI 1, front 1.8 Hz, rear 2.0 Hz, "
        "damping ratio 0.30, unsprung 15/20 kg, tyres 150/180 kN/m; rider 0.85 m "
        "behind the front axle, saddle 4 Hz, 0.30",
    ),
}

_QUARTER_CARS = {
    "passenger": QuarterCar(
        300,
        60,
        16_000,
        1_000,
        190_000,
        name="passenger",
        source="seed paper [Mazumder 2026] = MathWorks active-suspension example",
    ),
    "golden-car": QuarterCar(
        250,
        0.15 * 250,
        63.3 * 250,
        6.0 * 250,
        653 * 250,
        name="golden-car",
        source="IRI Golden Car (Sayers et al. 1986, ASTM E1926), per unit sprung mass, "
        "scaled to ms = 250 kg",
    ),
    "suv": QuarterCar.from_frequencies(
        450,
        70,
        1.3,
        11.0,
        0.30,
        name="suv",
        source="assumption: 1.8 t SUV, body 1.3 Hz, wheel hop 11 Hz, damping ratio 0.30 "
        "(passenger-car ranges, Gillespie 1992)",
    ),
    "van": QuarterCar.from_frequencies(
        700,
        80,
        1.5,
        11.0,
        0.30,
        name="van",
        source="assumption: 3.5 t delivery van, body 1.5 Hz, wheel hop 11 Hz, damping ratio 0.30",
    ),
    "bus": QuarterCar(
        2_500,
        320,
        80_000,
        2 * 0.25 * math.sqrt(80_000 * 2_500),
        500_000,
        name="bus",
        source="U. Michigan CTMS bus quarter model (masses, stiffnesses); damping ratio "
        "0.25 assumed (CTMS's 350 N s/m is a control teaching value)",
    ),
    "heavy-truck": QuarterCar.from_frequencies(
        4_000,
        700,
        2.0,
        10.0,
        0.15,
        name="heavy-truck",
        source="assumption from Cebon 1999: steel leaf springs, body 2.0 Hz, wheel hop "
        "10 Hz, damping ratio 0.15; ms a quarter of a laden 16 t rigid truck",
    ),
    "fire-engine": QuarterCar.from_frequencies(
        3_500,
        600,
        1.8,
        9.0,
        0.20,
        name="fire-engine",
        source="assumption from Cebon 1999 truck ranges: 14 t fire appliance, steel "
        "springs, body 1.8 Hz, wheel hop 9 Hz, damping ratio 0.20",
    ),
    "motorcycle": QuarterCar.from_frequencies(
        125,
        20,
        1.8,
        12.0,
        0.30,
        name="motorcycle",
        source="assumption: half of a 250 kg bike with rider per wheel, body 1.8 Hz, "
        "wheel hop 12 Hz, damping ratio 0.30",
    ),
}

DEFAULT_MODEL = "half-car"
"""The model kind a ride class uses unless told otherwise (or unless it has only one)."""

RIDE_CLASSES: dict[str, dict] = {
    name: {
        kind: presets[name]
        for kind, presets in (("half-car", _HALF_CARS), ("quarter-car", _QUARTER_CARS))
        if name in presets
    }
    for name in dict.fromkeys([*_HALF_CARS, *_QUARTER_CARS])
}
"""Ride class -> {model kind: preset}."""

ASSUMED_CABS = {
    "heavy-truck": "a cab-over driver on a suspension seat of 1.8 Hz and damping ratio 0.35, "
    "a frame on steel leaf springs of 1.8 and 2.2 Hz with damping ratio 0.15, no cab mounts",
    "fire-engine": "a cab-over driver on a suspension seat of 1.8 Hz and damping ratio 0.35 "
    "and a crew seat, a frame on steel springs of 1.7 and 2.0 Hz with damping ratio 0.20, no "
    "cab mounts",
}
"""Ride classes whose rated occupants sit in an assumed cab: no published measurement of such a
cab and seat was found, so what their occupants feel (and their exceedance rates) is
indicative only: the stiff frame and light damping give their drivers' seats three to five times
a car's peak acceleration at the same speed."""


@functools.cache
def occupant_outputs() -> tuple[str, ...]:
    """Every occupant output name of the presets (a threshold or summary may name one)."""
    names = {
        o for p in RIDE_CLASSES.values() for v in p.values() for o in v.state_space().occupants
    }
    return tuple(sorted(names))


def get_vehicle(
    ride_class: str, model: str | None = None, overrides: dict | None = None
) -> VehicleModel:
    """The preset of ``ride_class`` of kind ``model`` (default :data:`DEFAULT_MODEL`, or the
    class's only kind), with ``overrides`` ({parameter: value}, keys of
    :func:`linear.flat_parameters`) applied. ValueError naming the known choices otherwise."""
    try:
        presets = RIDE_CLASSES[ride_class]
    except KeyError:
        raise ValueError(
            f"unknown ride class {ride_class!r}; known: {', '.join(RIDE_CLASSES)}"
        ) from None
    if model is None:
        model = DEFAULT_MODEL if DEFAULT_MODEL in presets else next(iter(presets))
    if model not in MODEL_KINDS:
        raise ValueError(f"unknown vehicle model {model!r}; known: {', '.join(MODEL_KINDS)}")
    if model not in presets:
        raise ValueError(
            f"ride class {ride_class!r} has no {model} preset; it has: {', '.join(presets)}"
        )
    return with_parameters(presets[model], overrides or {})


__all__ = [
    "ASSUMED_CABS",
    "DEFAULT_MODEL",
    "MODEL_KINDS",
    "RIDE_CLASSES",
    "HalfCar",
    "LinearVehicle",
    "Occupant",
    "VehicleModel",
    "QuarterCar",
    "flat_parameters",
    "get_vehicle",
    "occupant_outputs",
    "with_parameters",
]
