"""Result directories: --overwrite replaces only what humpsim wrote, a killed run's leftovers
are cleaned by the next run, and a kill while a result is being replaced loses nothing."""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

from cli_helpers import run
from humpsim.result_dirs import MARKER

ROOT = Path(__file__).resolve().parents[1]
CORRIDOR = ROOT / "networks" / "corridor.net.xml"
HUMPS = ROOT / "scenarios" / "corridor.humps.add.xml"


def scenario_toml(tmp_path, duration_s=60):
    path = tmp_path / "short.toml"
    path.write_text(f"""
name = "short"
seed = 3
duration_s = {duration_s}
[sumo]
net = "{CORRIDOR}"
[humps]
file = "{HUMPS}"
[[demand.flow]]
id = "east"
edges = ["E0", "E1", "E2", "E3"]
vehicles_per_hour = 600
""")
    return path


def leftovers(tmp_path, name="out"):
    return sorted(p.name for p in tmp_path.glob(f".{name}.*"))


def test_overwrite_refuses_a_directory_humpsim_did_not_write(tmp_path, capsys):
    out = tmp_path / "out"
    out.mkdir()
    (out / "thesis.tex").write_text("years of work\n")
    code, _, err = run(
        ["run", str(scenario_toml(tmp_path)), "--out", str(out), "--quiet", "--overwrite"], capsys
    )
    assert code == 2
    assert err.strip() == (
        f"humpsim run: error: {out}: not a humpsim result directory (no "
        f"{MARKER} in it); --overwrite replaces only those: choose another "
        "--out"
    )
    assert [p.name for p in out.iterdir()] == ["thesis.tex"]
    assert (out / "thesis.tex").read_text() == "years of work\n"


def test_result_has_a_marker_and_overwrite_replaces_it(tmp_path, capsys):
    scenario, out = scenario_toml(tmp_path), tmp_path / "out"
    assert run(["run", str(scenario), "--out", str(out), "--quiet"], capsys)[0] == 0
    owner = json.loads((out / MARKER).read_text())
    assert owner["pid"] == os.getpid() and owner["host"] == socket.gethostname()
    (out / "crossings.csv").write_text("stale\n")
    assert run(["run", str(scenario), "--out", str(out), "--quiet", "--overwrite"], capsys)[0] == 0
    assert (out / "crossings.csv").read_text().startswith("vehicle_id,")
    assert leftovers(tmp_path) == []


def test_killed_run_leaves_nothing_for_the_next_run(tmp_path, capsys):
    """SIGKILL a run mid-simulation: its hidden partial directory stays, and the next run into
    the same --out removes it; another live process's partial directory and a partial
    directory without a marker (not demonstrably humpsim's) are left alone."""
    scenario, out = scenario_toml(tmp_path, duration_s=3000), tmp_path / "out"
    process = subprocess.Popen(
        [sys.executable, "-m", "humpsim.cli", "run", str(scenario), "--out", str(out), "--quiet"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    deadline = time.monotonic() + 120
    while (
        not list(tmp_path.glob(".out.partial-*/sumo/demand.rou.xml"))
        and time.monotonic() < deadline
    ):
        time.sleep(0.1)
    process.send_signal(signal.SIGKILL)
    process.wait()
    killed = leftovers(tmp_path)
    assert len(killed) == 1 and killed[0].startswith(".out.partial-")
    alive = tmp_path / ".out.partial-alive"
    alive.mkdir()
    (alive / MARKER).write_text(json.dumps({"pid": os.getpid(), "host": socket.gethostname()}))
    unmarked = tmp_path / ".out.partial-unmarked"
    unmarked.mkdir()
    code, _, err = run(["run", str(scenario_toml(tmp_path)), "--out", str(out), "--quiet"], capsys)
    assert code == 0, err
    assert leftovers(tmp_path) == [".out.partial-alive", ".out.partial-unmarked"]


CRASH_BETWEEN_RENAMES = """
import os, sys
from pathlib import Path
from humpsim import result_dirs
from humpsim.traffic import run

rename = Path.rename


def rename_then_die(self, target):
    moved = rename(self, target)
    if Path(target).name == result_dirs.PREVIOUS:  # the old result moved aside, the new not yet in
        os._exit(137)
    return moved


Path.rename = rename_then_die
run.run_scenario(sys.argv[1], sys.argv[2], progress=False, overwrite=True)
"""


def test_kill_between_the_renames_of_a_replacement_loses_nothing(tmp_path, capsys):
    scenario, out = scenario_toml(tmp_path), tmp_path / "out"
    assert run(["run", str(scenario), "--out", str(out), "--quiet"], capsys)[0] == 0
    before = {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()}
    crashed = subprocess.run(
        [sys.executable, "-c", CRASH_BETWEEN_RENAMES, str(scenario), str(out)], capture_output=True
    )
    assert crashed.returncode == 137, crashed.stderr
    assert not out.exists()  # the crash came in between
    # The next run puts the old result back before anything else (here it then refuses
    # to replace it without --overwrite).
    code, _, err = run(["run", str(scenario), "--out", str(out), "--quiet"], capsys)
    assert code == 2 and "exists and is not empty" in err
    assert {p.name: p.read_bytes() for p in out.iterdir() if p.is_file()} == before
    assert leftovers(tmp_path) == []
