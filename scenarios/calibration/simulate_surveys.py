"""How the example surveys of this folder were made: simulated by humpsim itself.

The example street is the corridor of ../corridor.toml (a 50 km/h street with 0.10 m x 3.7 m
sinusoidal humps every 120 m). Its drivers were given known parameters (below); a before
survey (no humps) and two after surveys were read off `humpsim run`'s outputs and written in
the formats a traffic engineer brings: a camera export of single vehicles with its own column
names, tube counts of free-flowing vehicles (headway over 4 s) in 5 km/h bins, and a report's
summary line of free-flowing vehicles. `humpsim calibrate site.toml`
should find the known values within its intervals. Run from the project root:

    python scenarios/calibration/simulate_surveys.py
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
import pandas as pd

HERE = Path(__file__).resolve().parent
KNOWN = {"tolerance_median_g": 0.34, "accel_median_ms2": 0.55}
"""The driver parameters the surveys were simulated with (the field model otherwise)."""
SPEED_FACTOR = "normc(1.05,0.12,0.2,2)"
"""The cars' free speeds: 5 % over the limit, a spread of 12 %."""

SCENARIO_DURATION_S = 10800

SCENARIO = f"""
name = "elm-street-simulated"
seed = 11
duration_s = {SCENARIO_DURATION_S}
step_length_s = 0.2
[sumo]
net = "{(HERE / "../../networks/corridor.net.xml").resolve()}"
[humps]
file = "{(HERE / "../corridor.humps.add.xml").resolve()}"
[[demand.flow]]
id = "east"
edges = ["E0", "E1", "E2", "E3"]
vehicles_per_hour = 130
[vtypes.car]
vClass = "passenger"
speedFactor = "{SPEED_FACTOR}"
[corridor]
edges = ["E0", "E1", "E2", "E3"]
[driver]
model = "field"
tolerance_median_g = {KNOWN["tolerance_median_g"]}
accel_median_ms2 = {KNOWN["accel_median_ms2"]}
[outputs]
emissions = false
noise = false
"""


def main():
    with tempfile.TemporaryDirectory() as tmp:
        scenario = Path(tmp) / "simulated.toml"
        scenario.write_text(SCENARIO)
        out = Path(tmp) / "out"
        humpsim = Path(sys.executable).with_name("humpsim")
        subprocess.run(
            [humpsim, "run", scenario, "--out", out, "--quiet", "--no-plots"],
            check=True,
            stdout=subprocess.DEVNULL,
        )
        spot = pd.read_csv(out / "spot_speeds_midway.csv")
        crossings = pd.read_csv(out / "crossings.csv")
    start = pd.Timestamp("2026-03-10 07:00:00")

    # before: a camera's export of single vehicles, midway between where h3 and h4 now are
    before = spot[(spot.run == "baseline") & (spot.after_hump == "h3")].sort_values("time_s")
    pd.DataFrame(
        {
            "Timestamp": (start + pd.to_timedelta(before.time_s, unit="s"))
            .dt.strftime("%Y-%m-%d %H:%M:%S.%f")
            .str[:-4],
            "Dir": "EB",
            "Speed (km/h)": before.speed_kmh.round(0).astype(int),
            "Class": "Car",
        }
    ).to_csv(HERE / "before-camera.csv", index=False)

    # after, at hump h4: pneumatic tubes, 5 km/h bins per 15-minute interval
    # (the counter's free-flowing vehicles: headway over 4 s, as the filters of site.toml)
    at_hump = crossings[(crossings.hump_id == "h4") & ~(crossings.headway_s <= 4.0)].copy()
    at_hump["interval"] = (at_hump.entry_time_s // 900).astype(int)
    at_hump["low"] = (at_hump.crossing_speed_mean_kmh // 5 * 5).astype(int)
    bins = at_hump.groupby(["interval", "low"]).size().reset_index(name="count")
    bins["speed_high_kmh"] = bins.low + 5
    bins.rename(columns={"low": "speed_low_kmh"})[
        ["interval", "speed_low_kmh", "speed_high_kmh", "count"]
    ].to_csv(HERE / "after-tubes-h4.csv", index=False)

    # after, midway between h5 and h6: a report's summary line
    midway = spot[(spot.run == "humps") & (spot.after_hump == "h5")].sort_values("time_s")
    midway = midway[~(midway.time_s.diff() <= 4.0)].speed_kmh  # free-flowing vehicles
    flow = 3600 * len(crossings[crossings.hump_id == "h4"]) / float(SCENARIO_DURATION_S)
    print(
        f"into site.toml: midway h5-h6 after: n = {len(midway)}, mean = {midway.mean():.1f}, "
        f"V85 = {np.percentile(midway, 85):.1f} km/h; flow {flow:.0f} veh/h"
    )


if __name__ == "__main__":
    main()
