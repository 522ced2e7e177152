"""Placement on real networks: edge ids as networks name them, streets chosen the way engineers
choose them, the carriageway (not the sidewalk), bus routes and stops, id prefixes, spacing
from a V85 target, safe XML, streaming check.

Networks: the corridor (networks/README.md: lane lengths, 14.4 m junction lanes), the same
corridor with street names, types and one speed limit added by netconvert (fixture
``named_net``), and the Bologna "Pasubio" cut (tests/data/bologna/README.md: a sidewalk on
lane 0 of every street, bus lanes, bus stops, bus routes). Expected positions come from the
lane lengths of the network files, not from the placement code.
"""

import json
import subprocess
import tracemalloc
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import sumo  # noqa: F401  before sumolib/libsumo, so SUMO_HOME is the wheel's full tree
import sumolib

from cli_helpers import run
from humpsim import drivers
from humpsim.profiles import make_profile
from humpsim.traffic.humps import (
    Hump,
    HumpFileError,
    check_humps,
    load_net,
    read_humps,
    write_humps,
)
from humpsim.traffic.streets import (
    MIN_SPACING_M,
    PRACTICAL_SPACING_M,
    spacing_for_v85_m,
    v85_between_humps_kmh,
)

ROOT = Path(__file__).resolve().parents[1]
CORRIDOR = ROOT / "networks" / "corridor.net.xml"
BOLOGNA = ROOT / "tests" / "data" / "bologna"
PASUBIO = BOLOGNA / "pasubio_cut.net.xml"
STOPS = BOLOGNA / "pasubio_bus_stops.add.xml"
BUS_ROUTES = BOLOGNA / "pasubio_bus_routes.rou.xml"
DESIGN = ["--profile", "sinusoidal", "--height-m", "0.1", "--length-m", "3.7"]
TOL_M = 0.01  # lane lengths are stored to 1 cm


@pytest.fixture(scope="module")
def named_net(tmp_path_factory):
    """The corridor with street names and road types, as an OpenStreetMap import has them:
    Via Roma (E0..E3 and back, tertiary), Via Nord (N1, -N1, residential, 30 km/h), Via Sud
    (S1, -S1, residential, 50 km/h)."""
    folder = tmp_path_factory.mktemp("named")
    roma = "".join(
        f'<edge id="{d}E{i}" name="Via Roma" type="highway.tertiary"/>'
        for i in range(4)
        for d in ("", "-")
    )
    side = "".join(
        f'<edge id="{d}{s}1" name="{name}" type="highway.residential"{speed}/>'
        for s, name, speed in (("N", "Via Nord", ' speed="8.33"'), ("S", "Via Sud", ""))
        for d in ("", "-")
    )
    (folder / "names.edg.xml").write_text(f"<edges>{roma}{side}</edges>")
    (folder / "types.typ.xml").write_text(
        '<types><type id="highway.tertiary" priority="2" numLanes="1" speed="13.89"/>'
        '<type id="highway.residential" priority="1" numLanes="1" speed="13.89"/></types>'
    )
    out = folder / "named.net.xml"
    subprocess.run(
        [
            sumolib.checkBinary("netconvert"),
            "-s",
            str(CORRIDOR),
            "-e",
            str(folder / "names.edg.xml"),
            "-t",
            str(folder / "types.typ.xml"),
            "--output.street-names",
            "-o",
            str(out),
        ],
        check=True,
        capture_output=True,
    )
    return out


def _place(capsys, tmp_path, *argv, name="humps.add.xml"):
    out = tmp_path / name
    code, stdout, err = run(["place", *argv, *DESIGN, "-o", str(out), "--json"], capsys)
    assert code == 0, err
    return json.loads(stdout), err, out


def _declared(payload):
    return [(h["edge"], h["pos_m"]) for h in payload["humps"] if "@" not in h["id"]]


# --- 1. edge ids as the network names them ---------------------------------------------


def test_edge_ids_with_a_leading_minus_are_taken_after_edges(tmp_path, capsys):
    # westbound -E3 (232.8 m), junction J3 (14.4 m), -E2: nominal 50, 150 on -E3; 250 is
    # 2.8 m into -E2 and moves to the 20 m clearance
    payload, _, _ = _place(
        capsys, tmp_path, "--net", str(CORRIDOR), "--edges", "-E3", "-E2", "--spacing-m", "100"
    )
    assert _declared(payload)[:3] == [("-E3", 50.0), ("-E3", 150.0), ("-E2", 20.0)]
    same, _, _ = _place(
        capsys, tmp_path, "--net", str(CORRIDOR), "--edges=-E3", "--edges=-E2", "--spacing-m", "100"
    )
    assert same["humps"] == payload["humps"]


def test_edges_file_plain_list_and_netedit_selection(tmp_path, capsys):
    selection = tmp_path / "selection.txt"
    selection.write_text("junction:J1\nedge:-E1\nlane:E0_0\nedge:-E0\n")
    payload, err, _ = _place(
        capsys,
        tmp_path,
        "--net",
        str(CORRIDOR),
        "--edges-file",
        str(selection),
        "--spacing-m",
        "100",
    )
    # one chain -E1 (245.6 m), J1 (14.4 m), -E0 (222.8 m): 50, 150 on -E1; 250 falls in J1;
    # 350 and 450 are 90 and 190 m into -E0
    assert _declared(payload) == [("-E1", 50.0), ("-E1", 150.0), ("-E0", 90.0), ("-E0", 190.0)]
    assert "1 junction line(s) ignored" in err and "1 lane line(s) ignored" in err
    plain = tmp_path / "edges.txt"
    plain.write_text("# westbound\n-E1\n-E0\n")
    again, _, _ = _place(
        capsys, tmp_path, "--net", str(CORRIDOR), "--edges-file", str(plain), "--spacing-m", "100"
    )
    assert again["humps"] == payload["humps"]


# --- 2. streets, types, limits, zones ----------------------------------------------------


def test_a_street_by_name_gives_both_directions_and_a_summary(named_net, tmp_path, capsys):
    payload, _, out = _place(
        capsys, tmp_path, "--net", str(named_net), "--street", "Via Roma", "--spacing-m", "100"
    )
    # eastbound chain E0..E3, 1000 m with the junction lanes (networks/README.md): nominal
    # 50 ... 950; 250 (E1 at 12.8 m) moves to E1 at 20, 750 (E2 at 252.8 m) back to
    # 255.6 - 20 - 3.7 = 231.9; the rest stay
    expected = [
        ("E0", 50.0),
        ("E0", 150.0),
        ("E1", 20.0),
        ("E1", 112.8),
        ("E1", 212.8),
        ("E2", 52.8),
        ("E2", 152.8),
        ("E2", 231.9),
        ("E3", 82.8),
        ("E3", 182.8),
    ]
    got = _declared(payload)
    assert [e for e, _ in got] == [e for e, _ in expected]
    assert all(abs(p - q) < TOL_M for (_, p), (_, q) in zip(got, expected))
    rows = {r["direction"]: r for r in payload["streets"]}
    assert set(rows) == {"J0 -> J4", "J4 -> J0"}
    for direction, edges in (
        ("J0 -> J4", ["E0", "E1", "E2", "E3"]),
        ("J4 -> J0", ["-E3", "-E2", "-E1", "-E0"]),
    ):
        row = rows[direction]
        assert row["street"] == "Via Roma" and row["edges"] == edges and row["humps"] == 10
        assert abs(row["length_m"] - 1000.0) < 0.1
        # first and last humps are not moved: (950 - 50) / 9 apart on average, both ways
        assert abs(row["mean_spacing_m"] - 100.0) < 0.05
    # one POI per physical hump; the reverse copies cover the westbound edges
    humps = read_humps(out, load_net(named_net))
    assert {h.edge_id for h in humps if h.reverse_of} == {"-E0", "-E1", "-E2", "-E3"}


def test_road_type_speed_and_lane_filters(named_net, tmp_path, capsys):
    residential, _, _ = _place(
        capsys,
        tmp_path,
        "--net",
        str(named_net),
        "--road-type",
        "highway.residential",
        "--spacing-m",
        "40",
    )
    assert {r["street"] for r in residential["streets"]} == {"Via Nord", "Via Sud"}
    slow, _, _ = _place(
        capsys, tmp_path, "--net", str(named_net), "--max-speed-kmh", "30", "--spacing-m", "40"
    )
    assert {r["street"] for r in slow["streets"]} == {"Via Nord"}
    assert {h["edge"] for h in slow["humps"]} == {"N1", "-N1"}
    # Bologna: edge 14 has a sidewalk and one car lane, 101 a sidewalk and two car lanes
    one_lane, _, _ = _place(
        capsys, tmp_path, "--net", str(PASUBIO), "--max-lanes", "1", "--spacing-m", "80"
    )
    selected = {e for r in one_lane["streets"] for e in r["edges"]}
    assert "14" in selected and "101" not in selected


def test_a_limit_stored_rounded_to_0_01_m_s_matches_its_km_h(tmp_path, capsys):
    """netconvert stores 50 km/h as 13.89 m/s (= 50.004 km/h): --max-speed-kmh 50 selects it.
    A selection that matches nothing says what the network has, in one line."""
    net = sumolib.net.readNet(str(PASUBIO))
    limits = {round(e.getSpeed(), 2) for e in net.getEdges() if not e.isSpecial()}
    assert limits == {13.89}  # every street of the cut (the file holds speed="13.89")
    fifty, _, _ = _place(
        capsys, tmp_path, "--net", str(PASUBIO), "--max-speed-kmh", "50", "--spacing-m", "80"
    )
    assert fifty["humps"]
    code, _, err = run(
        [
            "place",
            "--net",
            str(PASUBIO),
            "--max-speed-kmh",
            "49.9",
            "--max-lanes",
            "1",
            "--spacing-m",
            "80",
            *DESIGN,
            "-o",
            str(tmp_path / "none.add.xml"),
        ],
        capsys,
    )
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "--max-speed-kmh 49.9: 0 of" in err and "limits 50-50 km/h" in err
    assert "--max-lanes 1:" in err and "carriageway lanes 0-" in err  # footways: 0
    assert not (tmp_path / "none.add.xml").exists()


def test_zone_by_box_and_by_polygon(tmp_path, capsys):
    # the box holds E0, E1 and their opposites (y = -1.6 and +1.6), not the side streets
    box, _, _ = _place(
        capsys, tmp_path, "--net", str(CORRIDOR), "--bbox", "0,-5,500,5", "--spacing-m", "100"
    )
    assert sorted(tuple(r["edges"]) for r in box["streets"]) == [("-E1", "-E0"), ("E0", "E1")]
    # the corridor's edges have no names: its street is named by the junctions it runs
    # between (as in network_streets.csv), in both directions
    assert [r["street"] for r in box["streets"]] == ["(unnamed) J0 - J2"] * 2
    polys = tmp_path / "zones.add.xml"
    polys.write_text(
        '<additional><poly id="west" shape="0,-5 500,-5 500,5 0,5"/>'
        '<poly id="all" shape="-10,-200 1010,-200 1010,200 -10,200"/>'
        "</additional>"
    )
    west, _, _ = _place(
        capsys,
        tmp_path,
        "--net",
        str(CORRIDOR),
        "--zone-poly",
        f"{polys}:west",
        "--spacing-m",
        "100",
    )
    assert west["humps"] == box["humps"]
    code, _, err = run(
        [
            "place",
            "--net",
            str(CORRIDOR),
            "--zone-poly",
            str(polys),
            "--spacing-m",
            "100",
            *DESIGN,
            "-o",
            str(tmp_path / "x.add.xml"),
        ],
        capsys,
    )
    assert code == 2 and "holds 2 polygons (west, all)" in err and len(err.splitlines()) == 1


def test_junctions_and_crossings_are_kept_clear_of_but_not_geometry_nodes(tmp_path, capsys):
    net = sumolib.net.readNet(str(PASUBIO), withInternal=True)
    # 26 -> 26.-170 runs straight on through node 26.-170: no other edge, no crossing there
    node = net.getNode("26.-170")
    assert not [e for e in node.getIncoming() + node.getOutgoing() if e.getFunction() == "crossing"]
    length_m = net.getEdge("26").getLength()  # 127.49 m in the file
    for selection in (["--edges", "26", "26.-170"], ["--edges-file", str(tmp_path / "e.txt")]):
        (tmp_path / "e.txt").write_text("26\n26.-170\n")
        payload, _, _ = _place(
            capsys,
            tmp_path,
            "--net",
            str(PASUBIO),
            *selection,
            "--spacing-m",
            "1000",
            "--offset-m",
            str(length_m - 10),
        )
        # 10 m before the geometry node, inside the 20 m clearance a junction would need
        assert _declared(payload) == [("26", pytest.approx(length_m - 10, abs=TOL_M))]
    # everywhere else, 20 m from every end of an edge at a node with a pedestrian crossing
    payload, _, _ = _place(
        capsys, tmp_path, "--net", str(PASUBIO), "--bbox", "0,0,2000,2000", "--spacing-m", "50"
    )
    crossing_nodes = {
        e.getID()[1:].rpartition("_c")[0] for e in net.getEdges() if e.getFunction() == "crossing"
    }
    checked = 0
    for hump in payload["humps"]:
        edge = net.getEdge(hump["edge"])
        if edge.getFromNode().getID() in crossing_nodes:
            assert hump["pos_m"] >= 20.0 - TOL_M
            checked += 1
        if edge.getToNode().getID() in crossing_nodes:
            assert hump["pos_m"] + 3.7 <= edge.getLength() - 20.0 + TOL_M
            checked += 1
    assert checked > 20


# --- 4. the carriageway, not the sidewalk -------------------------------------------------


def test_humps_sit_on_the_carriageway_not_on_the_sidewalk(tmp_path, capsys):
    net = sumolib.net.readNet(str(PASUBIO))
    assert net.getLane("14_0").getPermissions() == {"pedestrian"}  # the file: allow="pedestrian"
    payload, _, out = _place(
        capsys, tmp_path, "--net", str(PASUBIO), "--edges", "14", "--spacing-m", "100"
    )
    assert {h["lane"] for h in payload["humps"]} == {"14_1"}
    assert net.getLane("14_1").allows("passenger")
    # a bus-only edge (sidewalk and bus lane) gets no hump, with a note
    code, _, err = run(
        [
            "place",
            "--net",
            str(PASUBIO),
            "--edges",
            "27",
            "--spacing-m",
            "100",
            *DESIGN,
            "-o",
            str(tmp_path / "bus.add.xml"),
        ],
        capsys,
    )
    assert code == 0 and "no lane of edge '27' allows passenger cars" in err
    # a file with a hump on the sidewalk is refused, naming the carriageway lane to use
    text = out.read_text().replace('lane="14_1"', 'lane="14_0"', 1)
    out.write_text(text)
    with pytest.raises(
        HumpFileError,
        match=r"lane '14_0' does not allow passenger cars.*"
        r"use '14_1'",
    ):
        read_humps(out, load_net(PASUBIO))


# --- 2. bus routes and stops ---------------------------------------------------------------


def _bus_stops():
    stops = []
    for stop in ET.parse(STOPS).getroot().iter("busStop"):
        stops.append(
            (
                stop.get("lane").rpartition("_")[0],
                float(stop.get("startPos")),
                float(stop.get("endPos")),
                stop.get("id"),
            )
        )
    return stops


def test_avoid_bus_routes_leaves_out_every_edge_buses_use(tmp_path, capsys):
    net = sumolib.net.readNet(str(PASUBIO))
    route_edges = {
        e for r in ET.parse(BUS_ROUTES).getroot().iter("route") for e in r.get("edges").split()
    }
    bus_lane_edges = {
        e.getID()
        for e in net.getEdges()
        for lane in e.getLanes()
        if "bus" in lane.getPermissions() and "passenger" not in lane.getPermissions()
    }
    used = route_edges | bus_lane_edges | {s[0] for s in _bus_stops()}
    everywhere, _, _ = _place(
        capsys, tmp_path, "--net", str(PASUBIO), "--bbox", "0,0,2000,2000", "--spacing-m", "80"
    )
    assert {h["edge"] for h in everywhere["humps"]} & used  # buses do meet humps otherwise
    avoided, err, _ = _place(
        capsys,
        tmp_path,
        "--net",
        str(PASUBIO),
        "--bbox",
        "0,0,2000,2000",
        "--spacing-m",
        "80",
        "--avoid-bus-routes",
        "--bus-routes",
        str(BUS_ROUTES),
        "--bus-stops",
        str(STOPS),
    )
    assert avoided["humps"] and not {h["edge"] for h in avoided["humps"]} & used
    assert "edge(s) buses use" in err


def test_humps_keep_clear_of_bus_stops(tmp_path, capsys):
    clearance_m = 20.0
    payload, err, out = _place(
        capsys,
        tmp_path,
        "--net",
        str(PASUBIO),
        "--bbox",
        "0,0,2000,2000",
        "--spacing-m",
        "60",
        "--bus-stops",
        str(STOPS),
        "--clearance-m",
        str(clearance_m),
    )
    humps = read_humps(out, load_net(PASUBIO))
    checked = 0
    for edge_id, start_m, end_m, _ in _bus_stops():
        for hump in (h for h in humps if h.edge_id == edge_id):
            checked += 1
            assert (
                hump.end_m <= start_m - clearance_m + TOL_M
                or hump.pos_m >= end_m + clearance_m - TOL_M
            ), (hump, edge_id)
    assert checked >= 5 and "clear of bus stop" in err


# --- 3. id prefixes -------------------------------------------------------------------------


def test_id_prefixes_let_several_files_load_together(named_net, tmp_path, capsys):
    files = {}
    for street, prefix in (("Via Roma", "roma-"), ("Via Nord", "nord-")):
        _, _, files[street] = _place(
            capsys,
            tmp_path,
            "--net",
            str(named_net),
            "--street",
            street,
            "--spacing-m",
            "40",
            "--id-prefix",
            prefix,
            name=f"{prefix}add.xml",
        )
    rows = check_humps(list(files.values()), named_net)
    assert {r.id.split("-")[0] for r in rows} == {"roma", "nord"}
    sumo_binary = sumolib.checkBinary("sumo")
    both = ",".join(str(p) for p in files.values())
    loaded = subprocess.run(
        [sumo_binary, "-n", str(named_net), "-a", both, "--end", "1", "--no-step-log"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert loaded.returncode == 0, loaded.stderr
    # the same two files with the default prefix clash, and check says where
    for street, name in (("Via Roma", "a.add.xml"), ("Via Nord", "b.add.xml")):
        _place(
            capsys,
            tmp_path,
            "--net",
            str(named_net),
            "--street",
            street,
            "--spacing-m",
            "40",
            name=name,
        )
    with pytest.raises(
        HumpFileError,
        match=r"b.add.xml: hump 'h1': id 'h1' is used by more "
        r"than one hump \(also in .*a.add.xml\)",
    ):
        check_humps([tmp_path / "a.add.xml", tmp_path / "b.add.xml"], named_net)
    code, _, err = run(
        [
            "place",
            "--net",
            str(CORRIDOR),
            "--edges",
            "E0",
            "--spacing-m",
            "100",
            "--id-prefix",
            "a1",
            *DESIGN,
            "-o",
            str(tmp_path / "c.add.xml"),
        ],
        capsys,
    )
    assert code == 2 and "ends in a digit" in err and len(err.splitlines()) == 1


# --- 5. spacing from a V85 target --------------------------------------------------------


def test_spacing_from_a_v85_target(tmp_path, capsys):
    target_kmh, profile = 50.0, make_profile("sinusoidal", 0.1, 3.7)
    payload, _, _ = _place(
        capsys,
        tmp_path,
        "--net",
        str(CORRIDOR),
        "--edges",
        "E0",
        "E1",
        "E2",
        "E3",
        "--target-v85-kmh",
        str(target_kmh),
    )
    row = payload["streets"][0]
    # invert v^2 = v_cross^2 + 2 S a b / (a + b) by hand, S the clear distance between humps
    model = drivers.default_model()
    v_cross = (
        drivers.crossing_speed_percentile_kmh(profile, speed_limit_kmh=50.0, speed_factor_sd=0.1)
        / 3.6
    )
    a, b = model.accel_median_ms2, model.decel_median_ms2
    clear_m = ((target_kmh / 3.6) ** 2 - v_cross**2) * (a + b) / (2 * a * b)
    assert abs(row["spacing_m"] - (clear_m + 3.7)) < 0.1  # printed to 0.1 m
    assert row["v85_between_kmh"] == pytest.approx(target_kmh, abs=0.1)
    code, _, err = run(
        [
            "place",
            "--net",
            str(CORRIDOR),
            "--edges",
            "E0",
            "--target-v85-kmh",
            "5",
            *DESIGN,
            "-o",
            str(tmp_path / "x.add.xml"),
        ],
        capsys,
    )
    assert code == 2 and "even humps back to back" in err and len(err.splitlines()) == 1


def test_a_street_already_at_the_v85_target_is_skipped_and_the_others_placed(
    named_net, tmp_path, capsys
):
    """--target-v85-kmh 40 on the residential streets: Via Nord (30 km/h) is below it without
    humps and gets none, with a note and a row of 0 humps per direction; Via Sud (50 km/h)
    gets its humps at the spacing for 40 km/h."""
    payload, err, out = _place(
        capsys,
        tmp_path,
        "--net",
        str(named_net),
        "--road-type",
        "highway.residential",
        "--target-v85-kmh",
        "40",
    )
    rows = {(r["street"], r["direction"]): r for r in payload["streets"]}
    nord = [r for (street, _), r in rows.items() if street == "Via Nord"]
    sud = [r for (street, _), r in rows.items() if street == "Via Sud"]
    assert len(nord) == 2 and len(sud) == 2
    assert all(r["humps"] == 0 and r["spacing_m"] is None for r in nord)
    assert all(r["humps"] >= 1 and r["v85_between_kmh"] == pytest.approx(40, abs=0.1) for r in sud)
    skipped = [n for n in payload["notes"] if n.startswith("Via Nord") and "not humped" in n]
    free_v85 = v85_between_humps_kmh(make_profile("sinusoidal", 0.1, 3.7), 2000.0, 30.0)
    assert free_v85 < 40
    assert skipped == [
        "Via Nord, J1N -> J1: not humped: drivers stay below 40 km/h without humps on a 30 km/h "
        f"street at any spacing up to 2000 m (V85 {free_v85:.1f} km/h); no humps needed for it"
    ]  # one note for the two-way street
    assert {h.edge_id for h in read_humps(out, load_net(named_net))} == {"S1", "-S1"}
    # nothing to hump at all: refused in one line, no file written
    code, _, err = run(
        [
            "place",
            "--net",
            str(named_net),
            "--street",
            "Via Nord",
            "--target-v85-kmh",
            "40",
            *DESIGN,
            "-o",
            str(tmp_path / "none.add.xml"),
        ],
        capsys,
    )
    assert code == 2 and len(err.splitlines()) == 1 and "no street of the selection" in err
    assert not (tmp_path / "none.add.xml").exists()


def test_spacings_below_the_guidelines_are_refused_or_warned(named_net, tmp_path, capsys):
    """Below MIN_SPACING_M (20 m, UK guidance) humpsim places none: an explicit --spacing-m is
    refused, a street whose V85 target needs it is skipped with a note; below
    PRACTICAL_SPACING_M (61 m, US practice) they are placed with a warning."""
    assert (MIN_SPACING_M, PRACTICAL_SPACING_M) == (20.0, 61.0)
    chain = ["--net", str(CORRIDOR), "--edges", "E0", "E1"]
    code, _, err = run(["place", *chain, "--spacing-m", "15", *DESIGN, "-o", "x.xml"], capsys)
    assert code == 2 and len(err.splitlines()) == 1
    assert "--spacing-m 15: humps 15.0 m apart are closer than the 20 m UK guidance" in err
    payload, err, _ = _place(capsys, tmp_path, *chain, "--spacing-m", "40")
    assert len(payload["humps"]) > 0
    assert any(
        "40.0 m apart: closer than the 61 m (200 ft) US practice" in n for n in payload["notes"]
    )
    assert "note: --spacing-m 40: humps 40.0 m apart" in err
    # A V85 of 23 km/h needs the 0.1 x 3.7 m hump about 13 m apart on a 50 km/h street.
    profile = make_profile("sinusoidal", 0.1, 3.7)
    assert spacing_for_v85_m(profile, 23.0, 50.0) < MIN_SPACING_M
    code, _, err = run(["place", *chain, "--target-v85-kmh", "23", *DESIGN, "-o", "x.xml"], capsys)
    assert code == 2 and len(err.splitlines()) == 1 and "closer than the 20 m UK guidance" in err
    area = ["--net", str(named_net), "--road-type", "highway.residential"]
    code, _, err = run(["place", *area, "--target-v85-kmh", "23", *DESIGN, "-o", "y.xml"], capsys)
    # Via Nord (30 km/h) needs humps even closer; Via Sud as the corridor: none humped
    assert code == 2 and "no street of the selection was humped" in err
    near, err, _ = _place(capsys, tmp_path, *chain, "--target-v85-kmh", "27")
    assert near["streets"][0]["spacing_m"] < PRACTICAL_SPACING_M and len(near["humps"]) > 0
    assert "US practice" in err


# --- 6. XML written safely ----------------------------------------------------------------


def test_hump_file_values_cannot_inject_xml(tmp_path):
    net = load_net(CORRIDOR)
    tricky = 'h" pos="1" x=\'<&>\n'
    path = tmp_path / "tricky.add.xml"
    write_humps([Hump(tricky, "E0", "E0_0", 50.0, make_profile("sinusoidal", 0.1, 3.7))], path)
    pois = ET.parse(path).getroot().findall("poi")
    assert len(pois) == 1 and pois[0].get("id") == tricky and pois[0].get("pos") == "50.000"
    assert [h.id for h in read_humps(path, net)] == [tricky]


# --- 7. check streams the file --------------------------------------------------------------


def test_check_memory_does_not_grow_with_other_pois(tmp_path):
    path = tmp_path / "many.add.xml"
    with path.open("w") as out:
        out.write("<additional>\n")
        out.write(
            '<poi id="h1" type="speed_hump" lane="E0_0" pos="50">'
            '<param key="profile" value="sinusoidal"/><param key="height_m" value="0.1"/>'
            '<param key="length_m" value="3.7"/></poi>\n'
        )
        for i in range(100_000):
            out.write(
                f'<poi id="tree{i}" type="tree" x="{i}" y="5"><param key="k" value="v"/></poi>\n'
            )
        out.write("</additional>\n")
    net = load_net(CORRIDOR)
    tracemalloc.start()
    try:
        humps = read_humps(path, net)
        peak = tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()
    assert [h.id for h in humps] == ["h1"]
    # 100,000 POI objects would take hundreds of MB; a streamed read holds one at a time
    assert peak < 20e6, peak
