"""The checked-in SUMO networks: geometry, a real libsumo run, and reproducibility."""

import importlib.util
from pathlib import Path

import pytest
import sumo  # noqa: F401  before sumolib/libsumo, so SUMO_HOME is the wheel's full tree
import sumolib

NETWORKS_DIR = Path(__file__).resolve().parents[1] / "networks"
CORRIDOR = NETWORKS_DIR / "corridor.net.xml"
GRID = NETWORKS_DIR / "grid.net.xml"

SPEED_50_KMH_MS = 50 / 3.6
# networks store speeds with 2 decimals (13.89 m/s)
SPEED_TOL_MS = 0.01
# lengths are stored with 2 decimals; a sum over a handful of them stays within 0.1 m
LENGTH_TOL_M = 0.1

EASTBOUND = ["E0", "E1", "E2", "E3"]
WESTBOUND = ["-E3", "-E2", "-E1", "-E0"]


def _load_builder():
    spec = importlib.util.spec_from_file_location(
        "build_networks", NETWORKS_DIR / "build_networks.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _opposite(edge):
    # a net read withInternal=True lists internal edges among a node's outgoing edges
    return [
        e
        for e in edge.getToNode().getOutgoing()
        if e.getToNode() is edge.getFromNode() and not e.isSpecial()
    ]


def _route_length_m(net, edge_ids):
    """Length along a route [m]: its edges plus the internal lanes joining them."""
    edges = [net.getEdge(e) for e in edge_ids]
    length = sum(e.getLength() for e in edges)
    for a, b in zip(edges, edges[1:]):
        via = a.getConnections(b)[0].getViaLaneID()
        length += net.getLane(via).getLength()
    return length


def _edge_table(net_file):
    net = sumolib.net.readNet(str(net_file))
    return {
        e.getID(): (
            e.getFromNode().getID(),
            e.getToNode().getID(),
            e.getLaneNumber(),
            e.getSpeed(),
            e.getLength(),
            e.getPriority(),
        )
        for e in net.getEdges()
    }


@pytest.fixture(scope="module")
def corridor():
    return sumolib.net.readNet(str(CORRIDOR), withInternal=True)


@pytest.fixture(scope="module")
def grid():
    return sumolib.net.readNet(str(GRID))


def test_corridor_is_1km_each_way_along_x(corridor):
    for route in (EASTBOUND, WESTBOUND):
        assert _route_length_m(corridor, route) == pytest.approx(1000.0, abs=LENGTH_TOL_M)
        edges = [corridor.getEdge(e) for e in route]
        for a, b in zip(edges, edges[1:]):
            assert a.getToNode() is b.getFromNode()
        for e in edges:
            (x0, y0), (x1, y1) = e.getFromNode().getCoord(), e.getToNode().getCoord()
            assert y0 == y1 == 0.0
            assert (x1 > x0) == (e.getID() in EASTBOUND)
            assert 200.0 <= abs(x1 - x0) <= 300.0


def test_corridor_is_two_way_single_lane_50kmh(corridor):
    for east, west in zip(EASTBOUND, reversed(WESTBOUND)):
        e = corridor.getEdge(east)
        assert [o.getID() for o in _opposite(e)] == [west]
        for edge in (e, corridor.getEdge(west)):
            assert edge.getLaneNumber() == 1
            assert edge.getSpeed() == pytest.approx(SPEED_50_KMH_MS, abs=SPEED_TOL_MS)


def test_corridor_has_side_streets_yielding_to_it(corridor):
    for k in (1, 2, 3):
        junction = corridor.getNode(f"J{k}")
        assert junction.getType() == "priority"
        incoming = {e.getID() for e in junction.getIncoming() if not e.isSpecial()}
        assert incoming == {f"E{k - 1}", f"-E{k}", f"N{k}", f"S{k}"}
        for side in ("N", "S"):
            street = corridor.getEdge(f"{side}{k}")
            assert [o.getID() for o in _opposite(street)] == [f"-{side}{k}"]
            assert street.getSpeed() == pytest.approx(SPEED_50_KMH_MS, abs=SPEED_TOL_MS)
        through = corridor.getEdge(f"E{k - 1}").getConnections(corridor.getEdge(f"E{k}"))[0]
        crossing = corridor.getEdge(f"N{k}").getConnections(corridor.getEdge(f"-S{k}"))[0]
        assert through.getState() == "M"  # major link: corridor traffic has right of way
        assert crossing.getState() == "m"


def test_grid_is_4x4_two_way_150m_blocks(grid):
    nodes = grid.getNodes()
    assert len(nodes) == 16
    assert sorted({n.getCoord() for n in nodes}) == sorted(
        (150.0 * i, 150.0 * j) for i in range(4) for j in range(4)
    )
    edges = grid.getEdges()
    assert len(edges) == 2 * 2 * 4 * 3
    for e in edges:
        a, b = e.getFromNode().getID(), e.getToNode().getID()
        assert e.getID() == a + b
        assert [o.getID() for o in _opposite(e)] == [b + a]
        assert e.getLaneNumber() == 1
        assert e.getSpeed() == pytest.approx(SPEED_50_KMH_MS, abs=SPEED_TOL_MS)
        along_x = e.getFromNode().getCoord()[1] == e.getToNode().getCoord()[1]
        assert e.getPriority() == (2 if along_x else 1)


def test_corridor_simulation_delivers_every_vehicle(tmp_path):
    import libsumo

    routes = tmp_path / "corridor.rou.xml"
    routes.write_text(f"""<routes>
    <route id="east" edges="{" ".join(EASTBOUND)}"/>
    <route id="west" edges="{" ".join(WESTBOUND)}"/>
    <route id="cross" edges="N2 -S2"/>
    <flow id="east" route="east" begin="0" end="60" number="6" departSpeed="max"/>
    <flow id="west" route="west" begin="0" end="60" number="6" departSpeed="max"/>
    <flow id="cross" route="cross" begin="0" end="60" number="4"/>
</routes>
""")
    depart, travel_time_s = {}, {}
    libsumo.start(
        [
            sumolib.checkBinary("sumo"),
            "-n",
            str(CORRIDOR),
            "-r",
            str(routes),
            "--no-step-log",
            "--seed",
            "42",
            "--end",
            "600",
        ]
    )
    try:
        while libsumo.simulation.getMinExpectedNumber() > 0:
            libsumo.simulationStep()
            now = libsumo.simulation.getTime()
            depart.update((v, now) for v in libsumo.simulation.getDepartedIDList())
            arrived = libsumo.simulation.getArrivedIDList()
            travel_time_s.update((v, now - depart[v]) for v in arrived)
        teleports = libsumo.simulation.getStartingTeleportNumber()
    finally:
        libsumo.close()
    assert len(travel_time_s) == 16
    assert teleports == 0
    free_flow_s = 1000.0 / SPEED_50_KMH_MS
    for vehicle, seconds in travel_time_s.items():
        if not vehicle.startswith("cross"):
            # passenger cars drive at up to about 1.2 x the limit (speedFactor N(1, 0.1));
            # yielding side traffic may add a little delay, never a doubling
            assert free_flow_s / 1.3 < seconds < 2 * free_flow_s


@pytest.mark.parametrize("name", ["corridor", "grid", "bypass", "residential"])
def test_rebuild_matches_checked_in_network(tmp_path, name):
    builder = getattr(_load_builder(), f"build_{name}")
    rebuilt = builder(tmp_path)
    for plain in (f"{name}.nod.xml", f"{name}.edg.xml"):
        assert (tmp_path / plain).read_bytes() == (NETWORKS_DIR / plain).read_bytes()
    assert _edge_table(rebuilt) == _edge_table(NETWORKS_DIR / f"{name}.net.xml")


def test_residential_streets_are_named_and_the_detours_are_as_built():
    # The per-street outputs rest on SUMO's edge names; the docs quote the detours.
    net = sumolib.net.readNet(str(NETWORKS_DIR / "residential.net.xml"))
    names = {e.getID(): e.getName() for e in net.getEdges()}
    assert names["A1B1"] == names["B1A1"] == "Middle Street"
    assert names["W1A1"] == "Middle Street west approach"
    assert names["A0A1"] == "Avenue A"
    y = {n.getID(): n.getCoord()[1] for n in net.getNodes()}
    # around Middle Street by South Street: down and back up an avenue, 2 x 110 m; by
    # North Street 2 x 130 m
    assert 2 * (y["A1"] - y["A0"]) == pytest.approx(220.0)
    assert 2 * (y["A2"] - y["A1"]) == pytest.approx(260.0)
