"""Numbers out of range: one line on stderr naming the option or field and the value, exit
code 2, before any work is done; never a segfault, a MemoryError or a hang. Each case is one
a user can type (issue 10's list)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from cli_helpers import run

ROOT = Path(__file__).resolve().parents[1]
CORRIDOR = ROOT / "networks" / "corridor.net.xml"
RIDE = ["ride", "--profile", "sinusoidal", "--height-m", "0.1"]


def refused(argv, capsys, *expected):
    """Run ``humpsim argv``: exit 2, one line on stderr holding each of ``expected``."""
    code, out, err = run(argv, capsys)
    assert code == 2, (code, out, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in err, err
    for text in expected:
        assert text in lines[0], lines[0]
    return lines[0]


@pytest.mark.parametrize(
    "argv, expected",
    [
        # The profile refuses a hump no road has (and whose crossing would not fit in memory).
        (["--length-m", "1e12", "--speed-kmh", "30"], ("length_m", "1e+12")),
        # Sample counts: 6.7 m of hump and wheelbase at 1e-6 km/h is 1.2e10 steps of 2 ms, at
        # 30 km/h every 1e-9 s 8e8.
        (["--length-m", "4", "--speed-kmh", "1e-6"], ("samples", "2.78e-07 m/s")),
        (["--length-m", "4", "--speed-kmh", "30", "--dt-s", "1e-9"], ("samples", "1e-09 s")),
        (["--length-m", "4", "--speed-kmh", "inf"], ("--speed-kmh", "inf")),
    ],
)
def test_ride_out_of_range(argv, expected, capsys):
    refused(RIDE + argv, capsys, *expected)


@pytest.fixture
def record(tmp_path):
    """A 20 s record at 100 Hz: a 1 Hz sine of 1 m/s^2."""
    path = tmp_path / "record.csv"
    t = np.arange(2000) / 100.0
    path.write_text("accel_ms2\n" + "".join(f"{v:.6f}\n" for v in np.sin(2 * np.pi * t)))
    return path


@pytest.mark.parametrize("fs", ["1e7", "1e300"])
def test_comfort_sampling_rate_too_high(record, fs, capsys):
    # 30 s of zero padding at 1e7 Hz alone is 3e8 samples (2.4 GB a copy)
    refused(["comfort", str(record), "--fs", fs], capsys, "--fs", "samples")


@pytest.mark.parametrize("bad", ["nan", "inf", "-inf", ""])
def test_comfort_non_finite_sample_names_the_row(tmp_path, bad, capsys):
    path = tmp_path / "record.csv"
    rows = ["0.1"] * 50
    rows[36] = bad
    path.write_text("accel_ms2\n" + "\n".join(rows) + "\n")
    line = refused(["comfort", str(path), "--fs", "100"], capsys, str(path), "data row 37")
    assert "accel_ms2" in line


def test_place_spacing_too_small(tmp_path, capsys):
    out = tmp_path / "humps.add.xml"
    refused(
        [
            "place",
            "--net",
            str(CORRIDOR),
            "--edges",
            "E0",
            "E1",
            "--spacing-m",
            "1e-9",
            "--profile",
            "sinusoidal",
            "--height-m",
            "0.1",
            "--length-m",
            "3.7",
            "-o",
            str(out),
        ],
        capsys,
        "--spacing-m",
        "1e-09",
        "closer than the 20 m UK guidance",
    )
    assert not out.exists()


def test_check_refuses_a_hump_of_1e300_m(tmp_path, capsys):
    humps = tmp_path / "humps.add.xml"
    code, _, _ = run(
        [
            "place",
            "--net",
            str(CORRIDOR),
            "--edges",
            "E0",
            "E1",
            "--spacing-m",
            "100",
            "--profile",
            "sinusoidal",
            "--height-m",
            "0.1",
            "--length-m",
            "3.7",
            "-o",
            str(humps),
        ],
        capsys,
    )
    assert code == 0
    text = humps.read_text()
    assert text.count('key="height_m" value="0.1"') > 1
    humps.write_text(text.replace('key="height_m" value="0.1"', 'key="height_m" value="1e300"', 1))
    refused(
        ["check", "--net", str(CORRIDOR), str(humps)],
        capsys,
        str(humps),
        "'h1'",
        "height_m",
        "1e+300",
    )


def test_points_csv_with_ten_million_rows(tmp_path, capsys):
    path = tmp_path / "survey.csv"
    path.write_bytes(b"x_m,z_m\n" + b"0,0\n" * 10_000_000)  # 40 MB
    refused(
        ["ride", "--profile", "measured", "--points-csv", str(path), "--speed-kmh", "30"],
        capsys,
        str(path),
        "points",
    )
