"""The libsumo loop: each driver's response to the humps, and the capture of every crossing.

Cost scales with the crossings, not with the vehicles or the steps. When a vehicle departs,
the humps on its route and the odometer readings at their leading edges
(``vehicle.getDrivingDistance``, through junctions) are noted once. From then on the vehicle
is only looked at ("visited") when something can happen: each visit reads its odometer and
speed, acts, and schedules the next visit at the earliest time the next event can come, from
the distance to it (:func:`earliest_arrival_s`: no faster than the route's top speed limit
times the vehicle's speed factor, no harder acceleration than its own, in SUMO's Euler steps;
while a release order's ramp lasts, no faster than the ramp). A point the vehicle must be seen
short of (the approach point, the leading edge) is visited on the step before the first step
it could reach it, so that a vehicle that speeds up between visits is never past it, whatever
the step length. At SUMO steps of 0.5 s or more (its default is 1 s) a vehicle whose next
visit is due within a few steps is watched instead: subscribed to its odometer and speed, and
visited on the first step one of its events can come, judged from where it is (its
acceleration bounds the next step's travel) rather than from a bound on when it can get
there; the steps' samples give the approach speed. Each order then falls on the first step
it is due, where a visit timed by bounds may give a hold a step later (a vehicle already
slower than its crossing speed, whose zone grows as it speeds up); a coarse step otherwise
asks for a visit nearly every step near a hump. Per (vehicle, hump) pair the events are:

- the approach point (``approach_m`` ahead of the leading edge): two visits one step apart
  straddle it, and the approach speed is interpolated between them (hump run only);
- the trace: from the visit before the front can reach the leading edge until the front has
  passed the trailing edge, every SUMO step: (time, x, speed) with x = odometer - odometer at
  the leading edge (valid across edges, junctions and lane changes), read from a variable
  subscription while it lasts;
- with control on, the driver's speed envelope (decelerate at the driver's rate to the
  crossing speed at the leading edge, hold it until the rear has cleared the hump) as three
  speed orders: one ``vehicle.slowDown`` to the crossing speed at the braking point, one
  ``vehicle.setSpeed`` holding it from where that ends, and one ``vehicle.slowDown`` back to
  the desired speed at the driver's rate once the rear is clear, after which SUMO takes the
  vehicle back. All keep SUMO's safe-speed checks (speed mode default), so queues, leaders and
  junctions still bound the speed. A vehicle held up by a leader brakes later, from its own
  speed; one that falls well below the envelope before reaching the hump is let go and brakes
  again when it catches up with the envelope. Humps are taken one at a time in route order: a
  hump closer behind another than its braking distance is braked for, harder, once the rear
  has cleared the first.

Where the leading edge is on the odometer is an estimate until the vehicle is on the hump's
own edge. SUMO's route distance counts each junction with one of its internal lanes (the
first lane of the internal edge), while the vehicle drives the one from its own lane, which on
multi-lane junctions differs by metres (13 m on one junction of the Bologna scenario). So the
estimate may be off by up to the sum of the junctions' spreads of internal-lane lengths
between the vehicle and the hump (``drift_m``, from ``lane.getLinks``); the trace is looked
for that much earlier, and the distance is measured again on each visit within ``radius_m``
of the hump (every estimate behind it moves with it), until the vehicle is on the hump's edge,
where the distance is the difference of lane positions: exact ("anchored"). A trace started
before the hump's edge (a hump within a few metres of its edge's start) is anchored when its
first sample on the edge comes, and its earlier samples are moved with it.

A hump spans the carriageway of its edge (the lanes passenger cars may use,
:func:`humpsim.traffic.humps.carriageway_lanes`), not a bus lane, bike lane or sidewalk beside
it. A vehicle that cannot use any lane the hump spans never crosses it; one that can use both
(a bus on a street with a bus lane) crosses it if it is on a spanned lane at the leading edge,
and does not brake for it while on the hump's edge in a lane beside it. Pairs that pass beside
their hump are counted (``off_carriageway``), not captured.

Teleported vehicles lose their open traces (counted) and are planned anew where they reappear;
vehicles still short of a hump's trailing edge at the end are counted, as are vehicles that
arrive before it. A rerouted vehicle is checked again before its trace starts.
"""

from __future__ import annotations

import heapq
import math
import zlib
from collections import Counter
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from ..drivers import Drivers, braking_rate_ms2
from ..formats import NO_RIDE_CLASS
from .humps import carriageway_lanes

# A trace starts this far [m] (plus two steps of travel) ahead of the leading edge, so that
# its first sample is ahead of the hump even if the vehicle speeds up.
_TRACE_LEAD_M = 1.0
# A vehicle that has braked early (held up by a leader) and is more than this much [m/s]
# below its envelope when the braking order ends is let go rather than held.
_BELOW_ENVELOPE_MS = 1.0

# A vehicle whose next visit is due within _POLL_STEPS steps is watched instead ("polled"):
# subscribed to its odometer and speed, and visited on the first step one of its events can
# come (a few comparisons a step, against a visit's bounds and bookkeeping). Dense humps at a
# 1 s step otherwise ask for a visit nearly every step near a hump. Only at SUMO steps of at
# least _POLL_FROM_STEP_S [s] (its default is 1 s): at finer steps the visits' bounds are
# tight enough that watching each step costs more than it saves (measured on the city at
# 0.1 s: a fifth more controller time; on Bologna at 1 s, a fifth less).
_POLL_STEPS = 8
_POLL_FROM_STEP_S = 0.5

_FREE, _BRAKE, _HOLD = "free", "brake", "hold"
_AHEAD, _RECORDING, _RECORDED, _DROPPED = "ahead", "recording", "recorded", "dropped"


def braking_steps(
    distance_m: float, speed_ms: float, target_ms: float, step_s: float, motion: str = "euler"
) -> int:
    """The most steps of ``step_s`` [s] a speed order ``vehicle.slowDown(target_ms, n
    step_s)`` from ``speed_ms`` [m/s] may take so that the vehicle, ``distance_m`` [m] short of
    the leading edge, crosses it at ``target_ms`` (at least 1).

    SUMO's slowDown lowers the speed linearly over its duration: the i-th of n steps has
    speed v_i = v0 - (v0 - vt) i / n. With SUMO's default Euler update (the speed of a step
    held over it), the first n - 1 steps cover (n - 1) (v0 + vt) / 2 step_s, which must fall
    short of the edge so that the step that reaches it has speed vt; with the ballistic
    update (speed linear within a step) all n steps cover n (v0 + vt) / 2 step_s, which must
    not pass it (SUMO documentation, Simulation/Basic Definition, "Defining the Integration
    Method"). At a 0.1 s step either ends within a step of the edge; at 1 s a whole-step
    rounding the other way would reach the crossing speed several metres early.
    """
    steps = 2 * distance_m / ((speed_ms + target_ms) * step_s)  # n of an exact fit
    fit = math.ceil(steps - 1e-9) if motion == "euler" else math.floor(steps + 1e-9)
    return max(1, fit)


def earliest_arrival_s(
    distance_m: float,
    speed_ms: float,
    top_speed_ms: float,
    accel_ms2: float,
    step_s: float = 0.0,
) -> float:
    """The shortest time [s] in which a vehicle at ``speed_ms`` [m/s] can cover
    ``distance_m`` [m] (0 if not positive), accelerating at no more than ``accel_ms2``
    [m/s^2] up to no more than ``top_speed_ms`` [m/s], moving in SUMO's Euler steps of
    ``step_s`` [s] (0: continuously): :func:`arrival_bound`'s."""
    return arrival_bound(speed_ms, top_speed_ms, accel_ms2, step_s)(distance_m)


def arrival_bound(
    speed_ms: float, top_speed_ms: float, accel_ms2: float, step_s: float = 0.0
) -> Callable[[float], float]:
    """The shortest time [s] in which a vehicle at ``speed_ms`` [m/s] can cover a distance
    [m] (0 if not positive), accelerating at no more than ``accel_ms2`` [m/s^2] up to no more
    than ``top_speed_ms`` [m/s], moving in SUMO's Euler steps of ``step_s`` [s] (0:
    continuously), as a function of the distance (a visit asks it for several).

    An Euler step moves at the step's new speed: after n steps at full acceleration the
    vehicle has covered v0 t + a t^2 / 2 + a t step / 2 (t = n step), the continuous motion
    from a speed higher by a step / 2; once at the top speed, it keeps the lead it has. The
    bound holds at the steps' times (SUMO documentation, Simulation/Basic Definition,
    "Defining the Integration Method"); SUMO's ballistic update covers less.
    """
    top = max(speed_ms, top_speed_ms)
    accelerating_s = (top - speed_ms) / accel_ms2
    start_ms = speed_ms + accel_ms2 * step_s / 2  # the Euler steps' lead, as a speed
    accelerating_m = (start_ms + accel_ms2 * accelerating_s / 2) * accelerating_s
    start_squared, twice_accel, cruise_ms = start_ms**2, 2 * accel_ms2, max(top, 1e-9)

    def time_s(distance_m: float) -> float:
        if distance_m <= 0:
            return 0.0
        if distance_m <= accelerating_m:
            return (math.sqrt(start_squared + twice_accel * distance_m) - start_ms) / accel_ms2
        return accelerating_s + (distance_m - accelerating_m) / cruise_ms

    return time_s


def earliest_braking_s(
    distance_m: float,
    speed_ms: float,
    target_ms: float,
    top_speed_ms: float,
    accel_ms2: float,
    decel_ms2: float,
    step_s: float,
) -> float:
    """The shortest time [s] before a vehicle at ``speed_ms`` [m/s], ``distance_m`` [m] short
    of a hump, can reach its braking point for ``target_ms`` [m/s] at ``decel_ms2`` [m/s^2],
    accelerating at no more than ``accel_ms2`` [m/s^2] up to no more than ``top_speed_ms``
    [m/s] (0 if it is there already).

    The braking point is where the distance left after the next step's travel is the braking
    distance: g = d - v step - (v^2 - target^2) / (2 decel) <= 0. Along the fastest allowed
    motion g falls fastest, as a quadratic in time while the vehicle accelerates and linearly
    once it is at the top speed; the first root is the bound (less the extra distance SUMO's
    Euler steps can cover over the continuous motion).
    """
    v0, a, b = speed_ms, accel_ms2, decel_ms2
    top = max(v0, top_speed_ms)
    # SUMO's Euler update moves each step at the step's new speed: over time t at full
    # acceleration a vehicle covers up to a t step / 2 <= (top - v0) step / 2 more than the
    # continuous motion does.
    g0 = distance_m - v0 * step_s - (v0**2 - target_ms**2) / (2 * b) - (top - v0) * step_s / 2
    if g0 <= 0:
        return 0.0
    # g(t) = g0 - B t - A t^2 while accelerating, until t1.
    quadratic = a / 2 + a * a / (2 * b)
    linear = v0 + a * step_s + a * v0 / b
    t1 = (top - v0) / a
    t = (math.sqrt(linear**2 + 4 * quadratic * g0) - linear) / (2 * quadratic)
    if t <= t1:
        return t
    g1 = g0 - linear * t1 - quadratic * t1**2
    return t1 + g1 / max(top, 1e-9)


@dataclass
class CrossingTrace:
    """One vehicle's passage over one hump: ``time_s``, ``position_m`` (front of the vehicle
    relative to the hump's leading edge), ``speed_ms``, from just ahead of the hump until its
    last axle (``end_m`` past the leading edge: the hump's length plus the ride model's
    wheelbase) has passed the trailing edge; the approach speed ``approach_m`` upstream (NaN
    where the vehicle was first seen closer); plus who and what."""

    vehicle_id: str
    vtype: str
    vclass: str
    ride_class: str
    hump_id: str
    emergency: bool
    target_speed_ms: float
    desired_speed_ms: float
    length_m: float
    end_m: float
    approach_speed_ms: float = math.nan
    time_s: list = field(default_factory=list)
    position_m: list = field(default_factory=list)
    speed_ms: list = field(default_factory=list)


@dataclass
class CaptureCounts:
    """What was left out, by reason (each a count of vehicle-hump pairs)."""

    teleported: int = 0
    unfinished_at_end: int = 0
    arrived_before_exit: int = 0
    off_route: int = 0  # the hump no longer on its route when its trace was due: rerouted
    seen_too_late: int = 0  # already past the leading edge when its trace was due
    off_carriageway: int = 0  # passed beside the hump, on a lane it does not span


class _EdgeSpeeds(dict):
    """Edge id -> its speed limit [m/s] (the fastest lane), read from the network on first use.
    Internal (junction) edges, absent from sumolib's network, count as 0: netconvert gives
    their lanes the mean speed of the lanes they join, or less on turns."""

    def __init__(self, net):
        super().__init__()
        self._net = net

    def __missing__(self, edge_id):
        speed = self._net.getEdge(edge_id).getSpeed() if self._net.hasEdge(edge_id) else 0.0
        self[edge_id] = speed
        return speed


@dataclass
class _Driver:
    drawn: Drivers | None  # the driver model's draw of this one driver (None: baseline)
    decel_ms2: float
    accel_ms2: float
    speed_factor: float
    max_speed_ms: float
    max_accel_ms2: float  # the faster of the driver's rate and the vType's
    length_m: float
    vtype: str
    vclass: str
    ride_class: str
    emergency: bool
    crossing_speed_ms: dict = field(default_factory=dict)  # per design: its max speed


@dataclass(frozen=True)
class _Route:
    """What the controller needs of one route (shared by every vehicle that drives it): the
    humps on it with the index of their edge, the top speed limit along it [m/s], and per
    route index the summed spread [m] of the junctions before it (:meth:`drift_m`)."""

    humps: tuple  # (hump, route index of its edge), first occurrence of each edge
    top_speed_ms: float
    spread_before_m: tuple

    def drift_m(self, from_index, to_index):
        """How far [m] SUMO's route distance from route edge ``from_index`` to ``to_index`` can
        differ from the distance the vehicle drives."""
        return self.spread_before_m[to_index] - self.spread_before_m[min(from_index, to_index)]


@dataclass(eq=False)
class _Pair:
    """A hump on a vehicle's route: where its leading edge is on the vehicle's odometer [m]
    (exact once ``anchored``, else within ``drift_m``), the driver's desired and crossing speeds
    there [m/s], whether the vehicle may pass beside it (``lane_check``: it may use a lane of
    the hump's edge that the hump does not span), the trace, and how far it has got."""

    hump: object
    entry_m: float
    desired_ms: float
    target_ms: float
    trace: CrossingTrace
    drift_m: float = 0.0
    decel_ms2: float = math.nan  # the driver's braking rate for this hump
    anchored: bool = False
    lane_check: bool = False
    state: str = _AHEAD
    approach_done: bool = False
    before_approach: tuple | None = None  # (x [m], speed [m/s]) one step ahead of it

    @property
    def slows(self):
        return self.target_ms < self.desired_ms

    @property
    def margin_m(self):
        """How much closer [m] its leading edge may be than ``entry_m`` says."""
        return 0.0 if self.anchored else self.drift_m


class _Ramp(NamedTuple):
    """A release order (``vehicle.slowDown`` to a higher speed): SUMO raises the commanded
    speed linearly to ``speed_ms`` [m/s] at ``end_s`` [s] at ``accel_ms2`` [m/s^2] and keeps
    the vehicle at or below it, held up or not."""

    end_s: float
    speed_ms: float
    accel_ms2: float


@dataclass(eq=False, slots=True)
class _Watch:
    """When a polled vehicle is due for a visit, in odometer readings [m] and time [s]: on
    the first step it is at or past ``at_m``, or ``before_m`` is within one step's reach
    (the most the next step can cover: an event the vehicle must be seen short of), or
    ``trace_m`` within two (a trace's start), or ``braking`` (a pair) says brake, or at
    ``at_s``, or once off route edge ``route_index`` (a junction passed: measured again).
    Meanwhile the steps themselves give ``approach``'s (a pair) approach speed."""

    at_m: float = math.inf
    before_m: float = math.inf
    trace_m: float = math.inf
    at_s: float = math.inf
    braking: _Pair | None = None
    approach: _Pair | None = None
    route_index: int | None = None  # while a hump ahead is placed within its drift only


@dataclass(eq=False)
class _Vehicle:
    driver: _Driver
    pairs: list
    mode: str = _FREE
    mode_pair: _Pair | None = None
    brake_until_s: float = 0.0
    # No faster than this on its route [m/s]: SUMO keeps a vehicle within its lane's speed
    # limit times its speed factor, and the speed orders never ask for more.
    top_speed_ms: float = 0.0
    due_s: float = -math.inf  # the time of its one valid entry in the visit queue
    ramp: _Ramp | None = None  # the release order's, while it lasts
    watch: _Watch | None = None  # while polled: when to visit it


class _Bounds:
    """The soonest [s from now] a vehicle, read on a visit at ``now_s`` [s] (odometer [m],
    speed [m/s]), can get somewhere, driving no faster than ``top_ms`` [m/s] and
    accelerating at no more than ``accel_ms2`` [m/s^2] in SUMO steps of ``step_s`` [s]; while
    a release order's ``ramp`` lasts, also no faster than the ramp (from the ramp's speed now,
    at its rate: the tighter bound for a vehicle on the ramp; one held up below it is bounded
    tighter by its own speed). Each point asked about is noted in ``watch`` too."""

    __slots__ = (
        "_general",
        "_on_ramp",
        "_ramp_left_s",
        "_braking",
        "_odometer",
        "_reach",
        "_step",
        "_watch",
    )

    def __init__(self, odometer_m, speed_ms, top_ms, accel_ms2, step_s, now_s, ramp, watch):
        self._general = arrival_bound(speed_ms, top_ms, accel_ms2, step_s)
        self._braking = [(speed_ms, top_ms, accel_ms2)]
        self._on_ramp = None
        if ramp is not None:
            self._ramp_left_s = ramp.end_s - now_s
            ramp_speed = max(speed_ms, ramp.speed_ms - ramp.accel_ms2 * self._ramp_left_s)
            self._on_ramp = arrival_bound(ramp_speed, ramp.speed_ms, ramp.accel_ms2, step_s)
            self._braking.append((ramp_speed, ramp.speed_ms, ramp.accel_ms2))
        self._odometer, self._step, self._watch = odometer_m, step_s, watch
        self._reach = (speed_ms + accel_ms2 * step_s) * step_s  # the next step's most [m]

    def _tighter(self, general_s, on_ramp_s):  # the later of two, the ramp's while it lasts
        return max(general_s, on_ramp_s) if on_ramp_s <= self._ramp_left_s else general_s

    def earliest(self, distance_m):
        """At a distance [m] ahead (:func:`arrival_bound`)."""
        general_s = self._general(distance_m)
        if self._on_ramp is None:
            return general_s
        return self._tighter(general_s, self._on_ramp(distance_m))

    def earliest_braking(self, distance_m, target_ms, decel_ms2):
        """At the braking point for a hump ``distance_m`` ahead (:func:`earliest_braking_s`)."""
        times = [
            earliest_braking_s(distance_m, v, target_ms, top, a, decel_ms2, self._step)
            for v, top, a in self._braking
        ]
        return times[0] if len(times) == 1 else self._tighter(*times)

    def within(self, distance_m, reaches, lead_m=0.0, watched=True):
        """When to visit for a point ``distance_m`` ahead that the vehicle must be seen less
        than a zone short of, the zone ``reaches`` (1 or 2) times one step's reach plus
        ``lead_m``: the first step it can be in the zone, or the step before the first it
        can reach the point, whichever is sooner (one that speeds up may cross a short zone
        in one step). ``watched``: noted in the watch."""
        zone_m = reaches * self._reach + lead_m
        if watched:  # a polled vehicle's own reach, each step: the zone exactly
            point_m = self._odometer + distance_m - lead_m
            watch = self._watch
            if reaches == 1:
                watch.before_m = min(watch.before_m, point_m)
            else:
                watch.trace_m = min(watch.trace_m, point_m)
        return min(self.earliest(distance_m - zone_m), self.earliest(distance_m) - self._step)


class HumpController:
    """Runs inside a started libsumo (or traci) simulation; call :meth:`step` after every
    ``simulationStep`` and :meth:`finish` at the end.

    Parameters
    ----------
    sumo : module
        ``libsumo`` or ``traci``.
    humps : list of humps.Hump
    ride_class_of : callable (vtype, vclass) -> ride class name
    vehicle_of : callable (ride class name) -> a model of :mod:`humpsim.vehicles`
    model : humpsim.drivers.DriverModel
    seed : int
        Drivers are drawn from (seed, vehicle id): the same vehicle is the same driver in the
        baseline and the hump run, whatever the order of events.
    control : bool
        False for the no-hump baseline: traces are recorded, nobody is slowed.
    net : sumolib.net.Net
        The network, for the speed limits at the humps and along the routes and the lanes
        each hump spans.
    approach_m : float
        Where the approach speed is read, ahead of the leading edge [m] (hump run only).
    radius_m : float
        Drivers see a hump from at most this far along the road [m]: nobody starts braking
        earlier.
    motion : str
        How SUMO advances positions within a step ("euler" or "ballistic",
        :func:`humpsim.traffic.simulate.sumo_motion`): braking orders are timed for it.
    """

    def __init__(
        self,
        sumo,
        humps,
        ride_class_of,
        vehicle_of,
        model,
        seed,
        control,
        net,
        approach_m=50.0,
        radius_m=200.0,
        motion="euler",
    ):
        self.sumo = sumo
        self.ride_class_of = ride_class_of
        self.vehicle_of = vehicle_of
        self.model = model
        self.seed = int(seed)
        self.control = control
        self.approach_m = float(approach_m)
        self.radius_m = float(radius_m)
        self.motion = motion
        self.counts = CaptureCounts()
        # Vehicle-hump pairs of vehicles without a ride model (ride class "none": bicycles,
        # pedestrians, trams, ...), per vClass: SUMO drives them as it would.
        self.no_ride_model: Counter[str] = Counter()
        self.finished: list[CrossingTrace] = []
        self._net = net
        self._humps_on_edge: dict[str, list] = {}
        for hump in humps:
            self._humps_on_edge.setdefault(hump.edge_id, []).append(hump)
        self._lane_speed = {h.id: net.getLane(h.lane_id).getSpeed() for h in humps}
        self._design = {h.id: h.design for h in humps}  # a property, worked out each time
        # The lane indices each humped edge's humps span: its carriageway.
        self._spanned = {
            edge_id: frozenset(lane.getIndex() for lane in carriageway_lanes(net.getEdge(edge_id)))
            for edge_id in self._humps_on_edge
        }
        self._edge_speed = _EdgeSpeeds(net)
        self._routes: dict[tuple, _Route] = {}
        self._spreads: dict[tuple, float] = {}
        self._lane_use: dict[tuple, tuple] = {}
        self._vehicles: dict[str, _Vehicle] = {}
        self._visits: list[tuple[float, str]] = []
        self._teleporting: dict[str, list] = {}  # vehicle -> pairs ahead, re-planned on return
        self._held: set[str] = set()  # teleporting under a speed order, released on return
        self._anticipation_m = (
            math.inf if model.anticipation_m is None else float(model.anticipation_m)
        )
        self._wheelbases = {}
        self._step_s = sumo.simulation.getDeltaT()
        # Vehicles with a trace being recorded, subscribed to their odometer and speed (and,
        # for a trace not yet anchored, their lane and lane position): one call per step gives
        # every sample (cheaper than a visit per vehicle and step).
        self._recording: dict[str, bool] = {}  # vehicle -> subscribed with its lane too
        self._polled: set[str] = set()  # vehicles watched (_Watch), subscribed like those
        self._poll_steps = _POLL_STEPS if self._step_s >= _POLL_FROM_STEP_S else 0
        constants = sumo.constants
        # The route index too: a watched vehicle whose humps ahead are not yet exactly placed
        # is looked at (and measured) again when it has passed a junction.
        self._sampled = (constants.VAR_DISTANCE, constants.VAR_SPEED, constants.VAR_ROUTE_INDEX)
        self._lane_vars = (constants.VAR_LANE_ID, constants.VAR_LANEPOSITION)

    # -- per step ------------------------------------------------------------------------

    def step(self):
        sumo = self.sumo
        now = sumo.simulation.getTime()
        for vehicle_id in sumo.simulation.getStartingTeleportIDList():
            self._teleport_starts(vehicle_id)
        for vehicle_id in sumo.simulation.getEndingTeleportIDList():
            pending = self._teleporting.pop(vehicle_id, None)
            if vehicle_id in self._held:
                self._held.discard(vehicle_id)
                sumo.vehicle.setSpeed(vehicle_id, -1.0)  # its hump is behind it now
            if pending:
                self._plan(vehicle_id, now, pending)
        for vehicle_id in sumo.simulation.getArrivedIDList():
            self._arrived(vehicle_id)
        for vehicle_id in sumo.simulation.getDepartedIDList():
            self._plan(vehicle_id, now, None)
        if self._recording or self._polled:
            self._sample(now)
        visits = self._visits
        due = now + 1e-6
        vehicles = self._vehicles
        while visits and visits[0][0] <= due:
            time_s, vehicle_id = heapq.heappop(visits)
            vehicle = vehicles.get(vehicle_id)
            if vehicle is not None and vehicle.due_s == time_s:  # else superseded
                self._visit(vehicle_id, vehicle, now)

    def _sample(self, now):
        """This step's sample of every trace being recorded, and a visit now for each
        polled vehicle that is due and each vehicle whose traces are all complete (no longer
        sampled) or dropped."""
        distance_id, speed_id, route_index_id = self._sampled
        lane_id, lane_pos_id = self._lane_vars
        step = self._step_s
        for vehicle_id, values in self.sumo.vehicle.getAllSubscriptionResults().items():
            vehicle = self._vehicles.get(vehicle_id)  # subscribed while it records or is polled
            if vehicle is None:
                # Its teleport started this step: unsubscribed (and counted) after SUMO had
                # gathered the step's results.
                continue
            odometer, speed = values[distance_id], values[speed_id]
            watch = vehicle.watch
            if watch is not None:
                reach = (speed + vehicle.driver.max_accel_ms2 * step) * step
                braking = watch.braking
                if (
                    odometer >= watch.at_m
                    or odometer + reach >= watch.before_m
                    or odometer + 2 * reach >= watch.trace_m
                    or now + 1e-6 >= watch.at_s
                    or (
                        braking is not None
                        and self._braking_due(
                            braking, braking.entry_m - odometer - braking.margin_m, speed, reach
                        )
                    )
                    or (
                        watch.route_index is not None
                        and values[route_index_id] != watch.route_index
                    )
                ):
                    vehicle.watch, vehicle.due_s = None, now  # still subscribed: visit decides
                    heapq.heappush(self._visits, (now, vehicle_id))
                elif watch.approach is not None:
                    pair = watch.approach
                    self._approach_sample(pair, odometer - pair.entry_m, speed)
                    if pair.approach_done:
                        watch.approach = None
            if vehicle_id not in self._recording:
                continue
            recording = dropped = held_recorded = False
            held = vehicle.mode_pair
            for pair in vehicle.pairs:
                if pair.state != _RECORDING:
                    continue
                if not pair.anchored and lane_id in values:
                    self._anchor_trace(pair, values[lane_id], values[lane_pos_id], odometer)
                    if pair.state != _RECORDING:
                        dropped = True
                        continue
                self._record(pair, now, odometer - pair.entry_m, speed)
                recording = recording or pair.state == _RECORDING
                held_recorded = held_recorded or (pair is held and pair.state == _RECORDED)
            if dropped:  # its speed order may have been for it: visit it now
                vehicle.pairs = [p for p in vehicle.pairs if p.state != _DROPPED]
            if not recording:
                self._stop_sampling(vehicle_id)
            # A visit now when traces are dropped or all complete, or when the held hump's is
            # (its release is due once the rear has cleared it, another trace recording or
            # not); a polled vehicle's watch takes the release instead.
            if not (dropped or not recording or held_recorded) or vehicle.due_s == now:
                continue
            watch = vehicle.watch
            if not dropped and watch is not None and held is not None:
                if held.state == _RECORDED:
                    watch.at_m = min(watch.at_m, held.entry_m + self._rear_clear_m(held))
                if odometer < watch.at_m:
                    continue  # polled: the watch has its events
            vehicle.watch, vehicle.due_s = None, now
            heapq.heappush(self._visits, (now, vehicle_id))

    def _braking_due(self, pair, to_go, speed, reach):
        """Whether a vehicle at ``speed`` [m/s], ``to_go`` [m] short of the pair's leading edge
        and able to cover ``reach`` [m] in the next step, is to start its speed order for the
        hump now: within the step's reach of it, or at its braking point within the drivers'
        sight (the distance left after the next step's travel is the braking distance)."""
        target = pair.target_ms
        return to_go <= reach or (
            speed > target
            and to_go - speed * self._step_s <= (speed**2 - target**2) / (2 * pair.decel_ms2)
            and to_go <= self.radius_m
        )

    def _anchor_trace(self, pair, lane, lane_pos_m, odometer):
        """A trace started before its hump's edge: on the edge, anchor it on the lane
        position and move its samples so far with it; drop it if the vehicle is beside the
        hump (counted) or was on it already at its first sample (seen too late)."""
        edge_id, _, index = lane.rpartition("_")
        hump = pair.hump
        if edge_id != hump.edge_id:
            return
        entry_m = odometer - (lane_pos_m - hump.pos_m)
        shift = pair.entry_m - entry_m
        trace = pair.trace
        trace.position_m = [x + shift for x in trace.position_m]
        pair.entry_m, pair.anchored = entry_m, True
        if pair.lane_check and int(index) not in self._spanned[edge_id]:
            pair.state = _DROPPED
            self.counts.off_carriageway += 1
        elif trace.position_m[0] > 0:
            pair.state = _DROPPED  # its first sample was on the hump already
            self.counts.seen_too_late += 1

    def _stop_sampling(self, vehicle_id):
        """No more trace samples of the vehicle: unsubscribed unless polled."""
        self._recording.pop(vehicle_id, None)
        if vehicle_id not in self._polled:
            self.sumo.vehicle.unsubscribe(vehicle_id)

    def finish(self):
        """Count the pairs not yet past their hump's trailing edge at the end (excluded)."""
        for vehicle in self._vehicles.values():
            self.counts.unfinished_at_end += sum(p.state != _RECORDED for p in vehicle.pairs)
        self.counts.unfinished_at_end += sum(len(p) for p in self._teleporting.values())
        self._vehicles.clear()

    # -- planning ------------------------------------------------------------------------

    def _plan(self, vehicle_id, now, pending):
        """Note the humps ahead on the vehicle's route (or re-measure ``pending`` ones after a
        teleport) and visit it now."""
        sumo = self.sumo
        route_edges = sumo.vehicle.getRoute(vehicle_id)
        route = self._route(route_edges)
        if pending is None and not route.humps:
            return  # most departures in a city: no SUMO call beyond the route
        vtype = sumo.vehicle.getTypeID(vehicle_id)
        vclass = sumo.vehicle.getVehicleClass(vehicle_id)
        if pending is None:
            if self.ride_class_of(vtype, vclass) == NO_RIDE_CLASS:
                self.no_ride_model[vclass] += len(route.humps)  # neither slowed nor evaluated
                return
            here = 0
            candidates = route.humps
        else:
            here = sumo.vehicle.getRouteIndex(vehicle_id)
            on_route = {hump.id: index for hump, index in route.humps}
            candidates = [(p.hump, on_route.get(p.hump.id, here)) for p in pending]
        odometer = sumo.vehicle.getDistance(vehicle_id)
        driver = self._driver(vehicle_id, vtype, vclass)
        pairs = []
        for hump, index in candidates:
            can_cross, lane_check = self._lane_use_of(hump.edge_id, driver.vclass)
            if not can_cross:
                self.counts.off_carriageway += 1  # on its own lane beside the carriageway
                continue
            distance = sumo.vehicle.getDrivingDistance(vehicle_id, hump.edge_id, hump.pos_m)
            if distance < 0:  # libsumo's INVALID_DOUBLE_VALUE (-2^30): not ahead on the route
                if pending is not None:
                    self.counts.teleported += 1  # jumped over while teleported
                continue
            desired = min(self._lane_speed[hump.id] * driver.speed_factor, driver.max_speed_ms)
            target = self._target_speed(driver, hump, desired)
            trace = CrossingTrace(
                vehicle_id,
                driver.vtype,
                driver.vclass,
                driver.ride_class,
                hump.id,
                driver.emergency,
                target,
                desired,
                driver.length_m,
                hump.profile.length_m + self._wheelbase_m(driver),
            )
            drift = route.drift_m(here, max(index, here))
            pair = _Pair(hump, odometer + distance, desired, target, trace, drift)
            if self.control:  # within the driver's anticipation distance, harder if need be
                pair.decel_ms2 = float(
                    braking_rate_ms2(
                        desired * 3.6, target * 3.6, driver.decel_ms2, self._anticipation_m
                    )
                )
            pair.anchored = distance <= hump.pos_m  # already on the hump's edge
            pair.lane_check = lane_check
            pairs.append(pair)
        if pairs:
            pairs.sort(key=lambda p: p.entry_m)
            top = min(route.top_speed_ms * driver.speed_factor, driver.max_speed_ms)
            self._vehicles[vehicle_id] = _Vehicle(driver, pairs, due_s=now, top_speed_ms=top)
            heapq.heappush(self._visits, (now, vehicle_id))

    def _route(self, edges):
        """The :class:`_Route` of a route (a tuple of edge ids), built on first use."""
        route = self._routes.get(edges)
        if route is None:
            humps = [
                (hump, index)
                for index, edge in enumerate(edges)
                if edges.index(edge) == index
                for hump in self._humps_on_edge.get(edge, ())
            ]
            spread_before = [0.0]
            for here, following in zip(edges, edges[1:]):
                spread_before.append(spread_before[-1] + self._junction_spread_m(here, following))
            top = max(self._edge_speed[edge] for edge in edges)
            route = _Route(tuple(humps), top, tuple(spread_before))
            self._routes[edges] = route
        return route

    def _junction_spread_m(self, from_edge, to_edge):
        """The difference [m] between the longest and the shortest way through the junction
        from ``from_edge`` to ``to_edge`` (SUMO's link lengths: its internal lanes, from each
        lane of ``from_edge`` that leads there): how far SUMO's route distance, which takes
        one of them, can be off for a vehicle that takes another."""
        key = (from_edge, to_edge)
        if key not in self._spreads:
            lengths = [
                link[7]
                for lane in self._net.getEdge(from_edge).getLanes()
                for link in self.sumo.lane.getLinks(lane.getID())
                if link[0].rpartition("_")[0] == to_edge
            ]
            self._spreads[key] = max(lengths) - min(lengths) if lengths else 0.0
        return self._spreads[key]

    def _lane_use_of(self, edge_id, vclass):
        """(whether a vehicle of ``vclass`` may use a lane the humps of ``edge_id`` span,
        whether it may use one they do not span)."""
        key = (edge_id, vclass)
        if key not in self._lane_use:
            spanned = self._spanned[edge_id]
            allowed = [
                lane.getIndex() in spanned
                for lane in self._net.getEdge(edge_id).getLanes()
                if lane.allows(vclass)
            ]
            self._lane_use[key] = (any(allowed), not all(allowed))
        return self._lane_use[key]

    def _driver(self, vehicle_id, vtype, vclass):
        sumo = self.sumo
        ride_class = self.ride_class_of(vtype, vclass)
        emergency = vclass == "emergency"
        # SUMO accelerates a vehicle at most at its vType's rate, the driver's speed orders at
        # the driver's: the baseline's drivers give none, and need no draw.
        max_accel = sumo.vehicle.getAccel(vehicle_id)
        drawn, decel, accel = None, math.nan, math.nan
        if self.control:
            rng = np.random.default_rng([self.seed, zlib.crc32(vehicle_id.encode())])
            drawn = self.model.draw(rng, 1, ride_class=ride_class, emergency=emergency)
            decel, accel = float(drawn.decel_ms2[0]), float(drawn.accel_ms2[0])
            max_accel = max(accel, max_accel)
        return _Driver(
            drawn,
            decel,
            accel,
            sumo.vehicle.getSpeedFactor(vehicle_id),
            sumo.vehicle.getMaxSpeed(vehicle_id),
            max_accel,
            sumo.vehicle.getLength(vehicle_id),
            vtype,
            vclass,
            ride_class,
            emergency,
        )

    def _wheelbase_m(self, driver):
        """Distance from the front to the last axle of the driver's ride model [m]."""
        if driver.ride_class not in self._wheelbases:
            self._wheelbases[driver.ride_class] = float(
                self.vehicle_of(driver.ride_class).state_space().axle_offsets_m.max()
            )
        return self._wheelbases[driver.ride_class]

    def _target_speed(self, driver, hump, desired):
        """The driver's crossing speed [m/s]; the desired speed in the baseline."""
        if not self.control:
            return desired
        key = (self._design[hump.id], driver.ride_class)  # one design: one crossing speed
        if key not in driver.crossing_speed_ms:
            # Non-compliant drivers are in the draw already: a much higher tolerance.
            driver.crossing_speed_ms[key] = (
                float(
                    self.model.crossing_speed_kmh(
                        hump.profile, self.vehicle_of(driver.ride_class), driver.drawn
                    )[0]
                )
                / 3.6
            )
        return min(desired, driver.crossing_speed_ms[key])

    # -- visits --------------------------------------------------------------------------

    def _visit(self, vehicle_id, vehicle, now):
        """Look at one vehicle: re-measure, start traces, act on its speed, schedule the next
        visit."""
        getters = self.sumo.vehicle
        odometer = getters.getDistance(vehicle_id)
        speed = getters.getSpeed(vehicle_id)
        driver = vehicle.driver
        step = self._step_s
        accel = driver.max_accel_ms2
        reach = (speed + accel * step) * step  # the most the next step can cover [m]
        trigger = 2 * reach + _TRACE_LEAD_M  # a trace starts within this of the leading edge
        ramp = vehicle.ramp
        if ramp is not None and now + 1e-6 >= ramp.end_s:
            ramp = vehicle.ramp = None
        # The same events as conditions on where the vehicle is, should it be polled.
        watch = _Watch()
        bounds = _Bounds(odometer, speed, vehicle.top_speed_ms, accel, step, now, ramp, watch)

        # No event of a pair comes before its approach point or its trace's start, whichever
        # is further upstream: pairs beyond the next visit's horizon are left alone (they are
        # in route order, so all the rest are too).
        lead_m = max(self.approach_m, trigger)
        next_visit = math.inf
        gone, measured = [], False
        for pair in vehicle.pairs:
            state = pair.state
            if state == _RECORDING:
                continue  # sampled every step by _sample
            if state == _AHEAD:
                to_go = pair.entry_m - odometer
                margin = pair.margin_m
                # Measured when its trace may be due, and on every visit near it while the
                # junctions ahead may put it elsewhere than estimated.
                if not pair.anchored and to_go - margin <= (
                    trigger if measured or not pair.drift_m else self.radius_m
                ):
                    measured = True
                    to_go = self._measure(vehicle_id, vehicle, pair, odometer, to_go)
                    if to_go is None:
                        gone.append(pair)
                        continue
                    margin = pair.margin_m
                if bounds.earliest(to_go - lead_m - margin) - step > next_visit - now:
                    entry_m = odometer + to_go - margin  # its first events, for the watch
                    watch.before_m = min(watch.before_m, entry_m - self.approach_m)
                    watch.trace_m = min(watch.trace_m, entry_m - _TRACE_LEAD_M)
                    break
                if not pair.approach_done:
                    # The first pair's approach is read by the steps while polled.
                    watched = watch.approach is not None
                    if not watched:
                        watch.approach = pair
                    approach_visit = self._approach(
                        pair, now, -to_go, speed, reach, bounds, watched
                    )
                    if pair.approach_done and watch.approach is pair:
                        watch.approach = None
                    elif watch.approach is not pair and approach_visit <= now + step + 1e-9:
                        watch.at_s = min(watch.at_s, approach_visit)  # straddled by visits
                    next_visit = min(next_visit, approach_visit)
                if to_go > trigger:
                    next_visit = min(
                        next_visit, now + bounds.within(to_go - margin, 2, _TRACE_LEAD_M)
                    )
                elif not self._start_trace(vehicle_id, pair, now, to_go, speed):
                    gone.append(pair)
                    continue
            if pair.state == _RECORDED:
                # Kept only while the driver holds its crossing speed for it.
                x = odometer - pair.entry_m
                rear_clear = self._rear_clear_m(pair) - x
                if rear_clear <= 0 or vehicle.mode_pair is not pair:
                    gone.append(pair)
                else:
                    next_visit = min(next_visit, now + rear_clear / max(speed, pair.target_ms, 0.5))
                    watch.at_m = min(watch.at_m, odometer + rear_clear)
        if gone:
            vehicle.pairs = [p for p in vehicle.pairs if p not in gone]
        if measured:  # a reroute can move a hump further along: keep route order
            vehicle.pairs.sort(key=lambda p: p.entry_m)
        if self.control:
            next_visit = min(
                next_visit,
                self._control(
                    vehicle_id,
                    vehicle,
                    now,
                    odometer,
                    speed,
                    reach,
                    bounds,
                    watch,
                ),
            )
            if ramp is not None and vehicle.ramp is not ramp:
                # A new speed order replaced the ramp this visit's times were bounded by (a
                # hold above the ramp's speed may accelerate faster): look again next step (a
                # watch, on where the vehicle is, holds: it bounds by acceleration alone).
                next_visit = now + step
        if not vehicle.pairs and vehicle.mode == _FREE:
            self._end_polling(vehicle_id)
            del self._vehicles[vehicle_id]
            return
        vehicle.due_s = max(next_visit, now + step)
        if vehicle.due_s <= now + self._poll_steps * step + 1e-6:
            # Due soon: watched each step, visited when an event can come.
            if any(p.state == _AHEAD and p.drift_m and not p.anchored for p in vehicle.pairs):
                watch.route_index = getters.getRouteIndex(vehicle_id)
            vehicle.watch, vehicle.due_s = watch, math.inf
            if vehicle_id not in self._polled:
                self._polled.add(vehicle_id)
                if vehicle_id not in self._recording:  # else subscribed already
                    self.sumo.vehicle.subscribe(vehicle_id, self._sampled)
            return
        self._end_polling(vehicle_id)
        if vehicle.due_s < math.inf:  # else woken by _sample or _control's own events
            heapq.heappush(self._visits, (vehicle.due_s, vehicle_id))

    def _end_polling(self, vehicle_id):
        if vehicle_id in self._polled:
            self._polled.discard(vehicle_id)
            if vehicle_id not in self._recording:
                self.sumo.vehicle.unsubscribe(vehicle_id)

    def _rear_clear_m(self, pair):
        """How far past the leading edge [m] the vehicle's front is when its rear has cleared
        the pair's hump (SUMO's vehicle length)."""
        return pair.hump.profile.length_m + pair.trace.length_m

    def _measure(self, vehicle_id, vehicle, pair, odometer, expected_m):
        """The distance [m] to the pair's leading edge now, along the route; the estimates of
        every pair ahead move with it (the junctions passed are behind them all). None if the
        hump is no longer ahead on the route (counted: rerouted away, or passed unseen)."""
        sumo = self.sumo
        hump = pair.hump
        distance = sumo.vehicle.getDrivingDistance(vehicle_id, hump.edge_id, hump.pos_m)
        if distance < 0:  # not ahead on the route (any more)
            route = sumo.vehicle.getRoute(vehicle_id)
            if hump.edge_id in route[sumo.vehicle.getRouteIndex(vehicle_id) :]:
                self.counts.seen_too_late += 1  # on its edge, past it
            else:
                self.counts.off_route += 1
            return None
        shift = odometer + distance - pair.entry_m
        if shift:
            for other in vehicle.pairs:
                if other.state == _AHEAD and not other.anchored:
                    other.entry_m += shift
        pair.anchored = distance <= hump.pos_m  # on the hump's edge: lane positions, exact
        return distance

    def _approach(self, pair, now, x, speed, reach, bounds, watched):
        """Read the approach speed where the vehicle passes ``approach_m`` ahead of the hump:
        interpolated between the steps before and after, from the visits then (``reach``,
        ``bounds``: :meth:`_visit`) or, while polled, the steps' samples
        (:meth:`_approach_sample`; ``watched``: the watch notes the point). Returns the next
        visit."""
        if not self.control:  # the baseline's approach speed is not used
            pair.approach_done = True
            return math.inf
        to_go = -self.approach_m - x
        if to_go <= reach:
            self._approach_sample(pair, x, speed)
            return math.inf if pair.approach_done else now + self._step_s
        return now + bounds.within(to_go, 1, watched=watched)

    def _approach_sample(self, pair, x, speed):
        """One step's position ``x`` [m] from the leading edge and speed [m/s] for the pair's
        approach speed: kept while short of the approach point, interpolated with the last
        one kept once past it (NaN if first seen past it)."""
        if x < -self.approach_m:
            pair.before_approach = (x, speed)
            return
        if pair.before_approach is not None:
            x0, v0 = pair.before_approach
            pair.trace.approach_speed_ms = v0 + (speed - v0) * (-self.approach_m - x0) / (x - x0)
        pair.approach_done = True

    def _start_trace(self, vehicle_id, pair, now, to_go, speed):
        """Take the trace's first sample, ``to_go`` [m] (just measured) short of the leading
        edge, and subscribe to the samples. False if the vehicle is on its hump's edge in a
        lane beside the hump, or past its leading edge already (faster than the network's
        speed limits allow: a variable speed sign raised them): the pair is to be dropped
        (counted)."""
        if pair.anchored and pair.lane_check and self._beside(vehicle_id, pair):
            self.counts.off_carriageway += 1
            return False
        if pair.anchored and to_go < 0:
            self.counts.seen_too_late += 1
            return False
        pair.state = _RECORDING
        self._record(pair, now, -to_go, speed)
        with_lane = self._recording.get(vehicle_id)
        if with_lane is None or (not with_lane and not pair.anchored):
            sampled = self._sampled if pair.anchored else self._sampled + self._lane_vars
            self.sumo.vehicle.subscribe(vehicle_id, sampled)
            self._recording[vehicle_id] = not pair.anchored
        return True

    def _beside(self, vehicle_id, pair):
        """Whether the vehicle is in a lane beside the pair's hump: on the hump's edge, its
        lane; before it, the lane its own lane leads into there without a lane change (SUMO's
        best lanes; a vehicle that has to change lanes first counts as crossing)."""
        getters = self.sumo.vehicle
        edge_id = pair.hump.edge_id
        if pair.anchored:
            return getters.getLaneIndex(vehicle_id) not in self._spanned[edge_id]
        lane = getters.getLaneID(vehicle_id)
        for best in getters.getBestLanes(vehicle_id):
            if best[0] == lane:
                for following in best[5]:
                    edge, _, index = following.rpartition("_")
                    if edge == edge_id:
                        return int(index) not in self._spanned[edge_id]
        return False

    def _record(self, pair, now, x, speed):
        trace = pair.trace
        trace.time_s.append(now)
        trace.position_m.append(x)
        trace.speed_ms.append(speed)
        if x >= trace.end_m:  # the last axle has left the hump
            self.finished.append(trace)
            pair.state = _RECORDED

    # -- control -------------------------------------------------------------------------

    def _control(self, vehicle_id, vehicle, now, odometer, speed, reach, bounds, watch):
        """The driver's speed orders for the hump it is dealing with (``reach`` and
        ``bounds``, the visit's :class:`_Bounds`: :meth:`_visit`). Returns the next visit the
        control needs, and notes it in ``watch``."""
        step = self._step_s
        pair = vehicle.mode_pair
        if vehicle.mode == _BRAKE and pair not in vehicle.pairs:
            self._release(vehicle_id, vehicle, pair, speed, now)  # past it before braking ended
        elif vehicle.mode == _BRAKE:
            if now + 1e-6 < vehicle.brake_until_s:
                watch.at_s = min(watch.at_s, vehicle.brake_until_s)
                return vehicle.brake_until_s
            x = odometer - pair.entry_m
            envelope = math.sqrt(pair.target_ms**2 + 2 * pair.decel_ms2 * max(-x, 0.0))
            if -x > 2 * reach and speed < envelope - _BELOW_ENVELOPE_MS:
                self.sumo.vehicle.setSpeed(vehicle_id, -1.0)  # held up: catch up, brake again
                vehicle.mode, vehicle.mode_pair = _FREE, None
            else:
                self.sumo.vehicle.setSpeed(vehicle_id, pair.target_ms)
                vehicle.mode = _HOLD
                return math.inf
        elif vehicle.mode == _HOLD:
            if pair in vehicle.pairs:
                return math.inf  # the rear-clear visit is scheduled with the pair
            self._release(vehicle_id, vehicle, pair, speed, now)
        # Free: the next hump that slows the driver.
        ahead = next((p for p in vehicle.pairs if p.slows and p.state != _RECORDED), None)
        if ahead is None:
            return math.inf
        to_go = ahead.entry_m - odometer
        target, decel = ahead.target_ms, ahead.decel_ms2
        braking = self._braking_due(ahead, to_go, speed, reach)
        if braking and ahead.lane_check and self._beside(vehicle_id, ahead):
            return math.inf  # passing beside it: no braking; the trace's visit decides
        if to_go <= reach:  # on the hump within a step, already slow enough: hold
            self.sumo.vehicle.setSpeed(vehicle_id, target)
            vehicle.mode, vehicle.mode_pair, vehicle.ramp = _HOLD, ahead, None
            return math.inf
        if braking:
            # The braking point is at most one step's travel ahead (the last visit found it
            # beyond): brake now, at about the driver's rate.
            duration = braking_steps(to_go, speed, target, step, self.motion) * step
            self.sumo.vehicle.slowDown(vehicle_id, target, duration)
            vehicle.mode, vehicle.mode_pair, vehicle.ramp = _BRAKE, ahead, None
            vehicle.brake_until_s = now + duration
            watch.at_s = min(watch.at_s, vehicle.brake_until_s)
            return vehicle.brake_until_s
        # Not yet: the earliest time the vehicle can reach its braking point within the
        # drivers' sight, so that braking starts at the first step its condition holds.
        at_braking_point = bounds.earliest_braking(to_go, target, decel)
        braking = max(at_braking_point, bounds.earliest(to_go - self.radius_m))
        watch.braking = ahead
        return now + min(braking, bounds.within(to_go, 1))

    def _release(self, vehicle_id, vehicle, pair, speed, now):
        """Hand the vehicle back: re-accelerate at the driver's rate to its desired speed
        (SUMO takes it back after that), or at once if it is nearly there."""
        vehicle.mode, vehicle.mode_pair, vehicle.ramp = _FREE, None, None
        accel = vehicle.driver.accel_ms2
        if pair.desired_ms > speed + accel * self._step_s:
            duration = (pair.desired_ms - speed) / accel
            self.sumo.vehicle.slowDown(vehicle_id, pair.desired_ms, duration)
            vehicle.ramp = _Ramp(now + duration, pair.desired_ms, accel)
        else:
            self.sumo.vehicle.setSpeed(vehicle_id, -1.0)

    # -- teleports and arrivals ----------------------------------------------------------

    def _teleport_starts(self, vehicle_id):
        vehicle = self._vehicles.pop(vehicle_id, None)
        if vehicle is None:
            return
        self.counts.teleported += sum(p.state == _RECORDING for p in vehicle.pairs)
        self._end_polling(vehicle_id)
        if vehicle_id in self._recording:
            self._stop_sampling(vehicle_id)
        self._teleporting[vehicle_id] = [p for p in vehicle.pairs if p.state == _AHEAD]
        if vehicle.mode != _FREE:
            self._held.add(vehicle_id)  # SUMO keeps its speed order through the jump

    def _arrived(self, vehicle_id):
        vehicle = self._vehicles.pop(vehicle_id, None)
        if vehicle is not None:
            self.counts.arrived_before_exit += sum(p.state == _RECORDING for p in vehicle.pairs)
        # Arriving while teleported (jumped past the end of its route): its humps are lost.
        self.counts.teleported += len(self._teleporting.pop(vehicle_id, ()))
        self._held.discard(vehicle_id)
        self._recording.pop(vehicle_id, None)  # SUMO has dropped its subscription
        self._polled.discard(vehicle_id)
