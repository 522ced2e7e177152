"""Hump files on the checked-in networks: placement, round trip, validation, loading in SUMO.

Expected positions come from the network geometry (README: lane lengths, junction lanes of
14.4 m, eastbound lanes along x from x = 0), read back through the lane shapes, not from the
placement code's own arithmetic.
"""

import subprocess
from pathlib import Path

import pytest
import sumo  # noqa: F401  before sumolib/libsumo, so SUMO_HOME is the wheel's full tree
import sumolib
from sumolib.geomhelper import positionAtShapeOffset

from humpsim.profiles import make_profile
from humpsim.traffic.humps import (
    DEFAULT_CLEARANCE_M,
    REVERSE_SUFFIX,
    Hump,
    HumpFileError,
    check_command,
    check_humps,
    load_net,
    place_command,
    place_humps,
    read_humps,
    write_humps,
)

NETWORKS_DIR = Path(__file__).resolve().parents[1] / "networks"
CORRIDOR = NETWORKS_DIR / "corridor.net.xml"
EASTBOUND = ["E0", "E1", "E2", "E3"]
HUMP = make_profile("sinusoidal", 0.10, 3.7)
# lane lengths and node coordinates are stored with 2 decimals
GEOMETRY_TOL_M = 0.01
HEADER = (
    '<additional xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
    'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/additional_file.xsd">\n'
)


@pytest.fixture(scope="module")
def net():
    return load_net(CORRIDOR)


def _x_at(net, lane_id, pos_m):
    """Ground x [m] of a lane position, from the lane's shape."""
    return positionAtShapeOffset(net.getLane(lane_id).getShape(), pos_m)[0]


def _poi(hump_id, lane, pos, params=None):
    params = {"profile": "sinusoidal", "height_m": "0.10", "length_m": "3.7", **(params or {})}
    lines = "".join(
        f'        <param key="{k}" value="{v}"/>\n' for k, v in params.items() if v is not None
    )
    where = "".join(f' {k}="{v}"' for k, v in (("lane", lane), ("pos", pos)) if v is not None)
    return f'    <poi id="{hump_id}" type="speed_hump"{where} color="yellow">\n{lines}    </poi>\n'


def _write(tmp_path, *pois, name="humps.add.xml"):
    path = tmp_path / name
    path.write_text(HEADER + "".join(pois) + "</additional>\n")
    return path


def test_placement_along_the_corridor_keeps_spacing_and_clears_junctions(net):
    report = place_humps(net, EASTBOUND, 100.0, HUMP)
    assert [h.id for h in report.humps] == [f"h{i}" for i in range(1, 11)]
    assert report.skipped == ()
    # eastbound lanes run along x from x = 0, so a hump's ground x is its chain distance
    x_m = {h.id: _x_at(net, h.lane_id, h.pos_m) for h in report.humps}
    for hump in report.humps:
        lane_m = net.getLane(hump.lane_id).getLength()
        assert hump.pos_m >= DEFAULT_CLEARANCE_M - GEOMETRY_TOL_M
        assert hump.end_m <= lane_m - DEFAULT_CLEARANCE_M + GEOMETRY_TOL_M
        if hump.id not in report.moved:
            nominal_m = 50.0 + 100.0 * (int(hump.id[1:]) - 1)
            assert x_m[hump.id] == pytest.approx(nominal_m, abs=GEOMETRY_TOL_M)
    # 250 m is 12.8 m into E1 (which starts at x = 237.2 m): moved to its 20 m clearance;
    # 750 m is 252.8 m into E2 (255.6 m long): moved back to 255.6 - 20 - 3.7 = 231.9 m
    assert report.moved == ("h3", "h8")
    assert (report.humps[2].edge_id, report.humps[2].pos_m) == ("E1", pytest.approx(20.0))
    assert (report.humps[7].edge_id, report.humps[7].pos_m) == ("E2", pytest.approx(231.9))
    assert len(report.notes) == 2 and "h3" in report.notes[0] and "J1" in report.notes[0]
    assert report.chain_length_m == pytest.approx(1000.0, abs=0.1)


def test_placement_skips_a_position_inside_a_junction(net):
    # 230 m is inside J1 (E0 ends at x = 222.8 m, E1 starts at x = 237.2 m)
    report = place_humps(net, EASTBOUND, 100.0, HUMP, offset_m=230.0)
    assert report.skipped == (230.0,)
    assert "J1" in report.notes[0]
    assert report.humps[0].id == "h1" and report.humps[0].edge_id == "E1"


def test_placement_rejects_a_broken_chain(net):
    with pytest.raises(ValueError, match="'E0' ends at 'J1' but 'E2' starts at 'J2'"):
        place_humps(net, ["E0", "E2"], 100.0, HUMP)
    with pytest.raises(ValueError, match="no connection from 'E1' to '-E1'"):
        place_humps(net, ["E1", "-E1"], 100.0, HUMP)  # the corridor has no U-turns
    with pytest.raises(ValueError, match="'E9' is not in the network"):
        place_humps(net, ["E0", "E9"], 100.0, HUMP)


def test_write_read_round_trip(net, tmp_path):
    table = make_profile("flat-top", 0.08, 5.5, plateau_m=2.0, ramp_shape="sinusoidal")
    humps = list(place_humps(net, EASTBOUND, 100.0, HUMP, both_directions=True).humps)
    humps.append(Hump("t1", "E3", "E3_0", 200.123, table))
    path = tmp_path / "humps.add.xml"
    write_humps(humps, path)
    back = read_humps(path, net)
    assert back == humps
    assert all(h.source == path for h in back)
    assert back[-1].design == "flat-top h=0.08 L=5.5 plateau_m=2.0 ramp_shape=sinusoidal"
    assert not list(tmp_path.glob(".*.tmp"))  # the atomic write left no temporary file


def test_measured_profile_round_trips_with_its_csv(net, tmp_path):
    (tmp_path / "data").mkdir()
    csv = tmp_path / "data" / "survey.csv"
    csv.write_text("x_m,z_m\n0,0\n0.5,0.03\n1,0.07\n1.5,0.09\n2,0.07\n2.5,0.03\n3,0\n")
    path = _write(
        tmp_path,
        '    <poi id="m1" type="speed_hump" lane="E0_0" pos="50">\n'
        '        <param key="profile" value="measured"/>\n'
        '        <param key="points_csv" value="data/survey.csv"/>\n'
        "    </poi>\n",
    )
    (hump,) = read_humps(path, net)
    assert hump.profile.length_m == 3.0 and hump.profile.height_m == 0.09
    out = tmp_path / "out" / "again.add.xml"
    out.parent.mkdir()
    write_humps([hump], out)
    assert 'value="../data/survey.csv"' in out.read_text()
    assert read_humps(out, net) == [hump]


def test_both_directions_mirrors_onto_the_opposite_edge(net, tmp_path):
    path = _write(tmp_path, _poi("h1", "E1_0", "100", {"both_directions": "true"}))
    hump, reverse = read_humps(path, net)
    assert reverse.id == "h1" + REVERSE_SUFFIX and reverse.reverse_of == "h1"
    assert (reverse.edge_id, reverse.lane_id) == ("-E1", "-E1_0")
    # -E1 is 245.6 m long: 245.6 - 100 - 3.7
    assert reverse.pos_m == pytest.approx(141.9, abs=1e-9)
    # the same stretch of road: E1's leading edge is -E1's trailing edge and vice versa
    assert _x_at(net, "-E1_0", reverse.pos_m) == pytest.approx(
        _x_at(net, "E1_0", hump.end_m), abs=GEOMETRY_TOL_M
    )
    assert _x_at(net, "-E1_0", reverse.end_m) == pytest.approx(
        _x_at(net, "E1_0", hump.pos_m), abs=GEOMETRY_TOL_M
    )
    assert _x_at(net, "E1_0", hump.pos_m) == pytest.approx(337.2, abs=GEOMETRY_TOL_M)


@pytest.mark.parametrize(
    "pois, hump_id, field",
    [
        ([_poi("h1", "E9_0", "100")], "h1", "lane 'E9_0'"),
        ([_poi("h1", "E0_3", "100")], "h1", "lane 'E0_3'"),
        ([_poi("h1", ":J1_10_0", "5")], "h1", "lane ':J1_10_0'"),
        ([_poi("h1", "E0_0", "300")], "h1", "pos 300.000"),
        ([_poi("h1", "E0_0", "-1")], "h1", "pos -1.000"),
        ([_poi("h1", "E0_0", "abc")], "h1", "attribute 'pos' is not a number: 'abc'"),
        ([_poi("h1", "E0_0", "221")], "h1", "length_m 3.7"),  # 221 + 3.7 > 222.8
        ([_poi("h1", "E1_0", "100"), _poi("h2", "E1_0", "102")], "h2", "overlaps hump 'h1'"),
        (
            [_poi("h1", "E1_0", "100", {"both_directions": "true"}), _poi("h2", "-E1_0", "143")],
            "h2",
            "overlaps hump 'h1@reverse'",
        ),
        ([_poi("h1", "E0_0", "100", {"profile": "bumpy"})], "h1", "unknown profile 'bumpy'"),
        ([_poi("h1", "E0_0", "100", {"height_m": "-0.1"})], "h1", "height_m"),
        ([_poi("h1", "E0_0", "100", {"height_m": "tall"})], "h1", "height_m"),
        ([_poi("h1", "E0_0", "100", {"profile": None})], "h1", "param 'profile' is missing"),
        ([_poi("h1", "E0_0", "100", {"length_m": None})], "h1", "length_m"),
        ([_poi("h1", "E0_0", "100", {"fillet_m": "0.5"})], "h1", "option 'fillet_m'"),
        (
            [
                _poi(
                    "h1",
                    "E0_0",
                    "100",
                    {"profile": "flat-top", "length_m": "6", "plateau_m": "wide"},
                )
            ],
            "h1",
            "param 'plateau_m'",
        ),
        ([_poi("h1", "E0_0", "100", {"both_directions": "maybe"})], "h1", "both_directions"),
        ([_poi("h1", "E0_0", None)], "h1", "attribute 'pos'"),
        ([_poi("h1", None, "5")], "h1", "attribute 'lane'"),
        ([_poi("h1", "E0_0", "50"), _poi("h1", "E2_0", "50")], "h1", "id 'h1'"),
    ],
)
def test_each_problem_names_file_hump_and_field(net, tmp_path, pois, hump_id, field):
    path = _write(tmp_path, *pois)
    with pytest.raises(HumpFileError) as caught:
        read_humps(path, net, net_name="corridor.net.xml")
    (line,) = caught.value.problems
    assert line.startswith(f"{path}: hump {hump_id!r}: ")
    assert field in line


def test_all_problems_are_reported_together(net, tmp_path):
    path = _write(
        tmp_path,
        _poi("h1", "E9_0", "100"),
        _poi("ok", "E0_0", "50"),
        _poi("h3", "E0_0", "100", {"height_m": "-0.1"}),
        '    <poi id="other" type="tree" lane="E9_0" pos="x"/>\n',
    )
    with pytest.raises(HumpFileError) as caught:
        read_humps(path, net, net_name="corridor.net.xml")
    message = str(caught.value)
    assert message.splitlines() == list(caught.value.problems)
    assert len(caught.value.problems) == 2  # the tree POI is not a hump and is ignored
    assert f"{path}: hump 'h1': lane 'E9_0' is not in corridor.net.xml" in message
    assert "hump 'h3'" in message


def test_malformed_xml_names_file_and_line(net, tmp_path):
    path = tmp_path / "broken.add.xml"
    path.write_text(
        HEADER + '    <poi id="h1" type="speed_hump" lane="E0_0" pos="5">\n</additional>\n'
    )
    with pytest.raises(HumpFileError, match=rf"{path}: line 3, column \d+: malformed XML"):
        read_humps(path, net)


def test_missing_files_are_named(tmp_path):
    with pytest.raises(HumpFileError, match="nowhere.net.xml: network file not found"):
        load_net(tmp_path / "nowhere.net.xml")
    not_a_net = _write(tmp_path, name="plain.xml")
    with pytest.raises(HumpFileError, match="plain.xml: holds no edges"):
        load_net(not_a_net)
    with pytest.raises(HumpFileError, match="nowhere.add.xml: hump file not found"):
        check_humps(tmp_path / "nowhere.add.xml", CORRIDOR)


def test_place_and_check_commands(tmp_path):
    out = tmp_path / "humps.add.xml"
    report = place_command(
        CORRIDOR,
        EASTBOUND,
        100.0,
        "flat-top",
        0.08,
        6.0,
        {"plateau_m": "2.5", "ramp_shape": "sinusoidal"},
        None,
        True,
        out,
    )
    rows = check_command(CORRIDOR, out)
    assert [r["id"] for r in rows] == [h.id for h in report.humps]
    assert len(rows) == 20 and rows[1]["id"] == "h1@reverse" and rows[1]["edge"] == "-E0"
    assert rows[0] == {
        "id": "h1",
        "edge": "E0",
        "lane": "E0_0",
        "pos_m": 50.0,
        "end_m": 56.0,
        "design": "flat-top h=0.08 L=6.0 plateau_m=2.5 ramp_shape=sinusoidal",
    }
    with pytest.raises(ValueError, match="plateau_m"):
        place_command(
            CORRIDOR,
            EASTBOUND,
            100.0,
            "flat-top",
            0.08,
            6.0,
            {"plateau_m": "wide"},
            None,
            False,
            out,
        )


def test_hump_file_loads_in_sumo(net, tmp_path):
    path = tmp_path / "humps.add.xml"
    write_humps(place_humps(net, EASTBOUND, 100.0, HUMP, both_directions=True).humps, path)
    sumo_binary = sumolib.checkBinary("sumo")
    run = subprocess.run(
        [sumo_binary, "-n", str(CORRIDOR), "-a", str(path), "--end", "1", "--no-step-log"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert run.returncode == 0, run.stderr
    assert "error" not in run.stderr.lower()

    import libsumo

    libsumo.start(
        [sumo_binary, "-n", str(CORRIDOR), "-a", str(path), "--end", "1", "--no-step-log"]
    )
    try:
        ids = libsumo.poi.getIDList()
        types = {libsumo.poi.getType(i) for i in ids}
        profile = libsumo.poi.getParameter("h1", "profile")
    finally:
        libsumo.close()
    # one POI per physical hump: the reverse copies are derived, not declared
    assert sorted(ids) == sorted(f"h{i}" for i in range(1, 11))
    assert types == {"speed_hump"} and profile == "sinusoidal"
