"""What a user meets first: `humpsim --version` and `--help`, and what an interrupted `run`
says it left (the corridor, networks/README.md)."""

from __future__ import annotations

import signal
import subprocess
import sys
import time
from pathlib import Path

from cli_helpers import run
from humpsim import __version__

ROOT = Path(__file__).resolve().parents[1]
CORRIDOR = ROOT / "networks" / "corridor.net.xml"
HUMPS = ROOT / "scenarios" / "corridor.humps.add.xml"


def test_version_is_the_package_version(capsys):
    code, out, err = run(["--version"], capsys)
    assert code == 0 and err == ""
    assert out == f"humpsim {__version__}\n"
    assert __version__ != "0+unknown"  # installed: the version comes from the package


def test_help_opens_with_what_the_tool_does(capsys):
    code, out, _ = run(["--help"], capsys)
    assert code == 0
    description = out.split("\n\n")[1].replace("\n", " ")
    assert description.startswith("Speed humps in SUMO traffic simulations: place humps")
    assert "argument parsing" not in out and "--version" in out


def _default_sigint():
    """Ctrl-C's default action in the child, whatever the test runner inherited."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def test_an_interrupted_run_says_what_it_left_and_nothing_of_studies(tmp_path):
    """Ctrl-C during a run: exit 130, one line saying --out was not written (and no word of
    resuming a study), no result directory and no partial one left."""
    scenario = tmp_path / "long.toml"
    scenario.write_text(f"""
name = "long"
duration_s = 3000
[sumo]
net = "{CORRIDOR}"
[humps]
file = "{HUMPS}"
[[demand.flow]]
edges = ["E0", "E1", "E2", "E3"]
vehicles_per_hour = 600
""")
    out = tmp_path / "out"
    process = subprocess.Popen(
        [sys.executable, "-m", "humpsim.cli", "run", str(scenario), "--out", str(out), "--quiet"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=_default_sigint,
    )
    deadline = time.monotonic() + 120
    while (
        not list(tmp_path.glob(".out.partial-*/sumo/demand.rou.xml"))
        and time.monotonic() < deadline
    ):
        time.sleep(0.1)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=120)
    assert process.returncode == 130
    assert stderr.splitlines() == [
        "humpsim run: interrupted; nothing was written to --out "
        "(a result already there is kept as it was)"
    ]
    assert not out.exists() and not list(tmp_path.glob(".out.*"))


def test_a_run_in_which_nobody_reaches_a_hump_reports_every_hump(tmp_path, capsys):
    """A run too short for any vehicle to reach a hump (1 s) is a result, not a crash: every
    hump of the file has a row with 0 crossings."""
    import pandas as pd

    scenario = tmp_path / "short.toml"
    scenario.write_text(
        f'duration_s = 1\n[sumo]\nnet = "{CORRIDOR}"\n[humps]\nfile = "{HUMPS}"\n'
        '[[demand.flow]]\nedges = ["E0", "E1", "E2", "E3"]\nvehicles_per_hour = 600\n'
        '[corridor]\nedges = ["E0", "E1", "E2", "E3"]\n'
    )
    code, _, err = run(["run", str(scenario), "--out", str(tmp_path / "out"), "--quiet"], capsys)
    assert code == 0, err
    by_hump = pd.read_csv(tmp_path / "out" / "summary_by_hump.csv")
    assert len(by_hump) == 16 and (by_hump.crossings == 0).all()
