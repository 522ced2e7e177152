"""Route choice on the residential grid: what each choice model moves, and what it costs.

Runs ``scenarios/residential.toml`` with its ``[routing]`` varied side by side (SUMO's
fastest route with hump-aware costs, and the logit at several dispersions and discomfort
weights) and prints one Markdown row per variant: Middle Street's vehicles without and with
humps, the share that left, South and North Street's gains, and the whole run's CPU seconds
(SUMO in the process, duarouter as its child) with duarouter's wall-clock seconds.
``python benchmarks/route_choice.py [--repeat N]``: the fastest of N interleaved repeats.
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
from pathlib import Path

import pandas as pd

from humpsim.traffic import scenario as scenario_files
from humpsim.traffic.run import run_scenario

SCENARIO = Path(__file__).resolve().parents[1] / "scenarios" / "residential.toml"

VARIANTS = {
    "fastest (SUMO's device), hump-aware": {"choice": "fastest", "hump_aware": True},
    "logit, theta 0.05/s": {"logit_theta_per_s": 0.05},
    "logit, theta 0.1/s (the scenario)": {},
    "logit, theta 0.2/s": {"logit_theta_per_s": 0.2},
    "logit, theta 0.1/s, no discomfort cost": {"discomfort_s_per_g": 0.0},
    "logit, theta 0.1/s, 3 alternatives": {"route_alternatives": 3},
    "logit, hump_aware = false": {"hump_aware": False},
}


def cpu_s() -> float:
    """CPU seconds of this process and its ended children (duarouter runs as one)."""
    spent = os.times()
    return spent.user + spent.system + spent.children_user + spent.children_system


def run_variant(changes: dict, out: Path) -> dict:
    start_s = cpu_s()
    raw = scenario_files.read_toml(SCENARIO)
    raw["routing"] = raw["routing"] | changes
    scenario = scenario_files.scenario_from_dict(raw, SCENARIO)
    result = run_scenario(scenario, out, progress=False, plots=False)
    spent_s = cpu_s() - start_s
    streets = pd.read_csv(out / "route_choice_streets.csv").set_index("street")
    routing = json.loads((out / "run.json").read_text())
    middle = streets.loc["Middle Street"]
    return {
        "middle_before": int(middle.baseline_vehicles),
        "middle_after": int(middle.humps_vehicles),
        "share_left": float(middle.share_left),
        "south_gain": int(streets.loc["South Street"].change_vehicles),
        "north_gain": int(streets.loc["North Street"].change_vehicles),
        "south_base": int(streets.loc["South Street"].baseline_vehicles),
        "north_base": int(streets.loc["North Street"].baseline_vehicles),
        "cpu_s": spent_s,
        "duarouter_s": float((routing["routing"].get("logit") or {}).get("duarouter_s", 0.0)),
        "crossings": int(result.metadata["crossings"]),
    }


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1)
    args = parser.parse_args(argv)
    rows = {}
    with tempfile.TemporaryDirectory() as tmp:
        for repeat in range(args.repeat):  # interleaved: the variants side by side
            for k, (name, changes) in enumerate(VARIANTS.items()):
                row = run_variant(changes, Path(tmp) / f"{k}-{repeat}")
                best = rows.get(name)
                if best is None or row["cpu_s"] < best["cpu_s"]:
                    rows[name] = row
    print(
        "| routing | Middle Street without / with humps | left | South Street gain "
        "| North Street gain | CPU s | of which duarouter (s) |"
    )
    print("|---|---:|---:|---:|---:|---:|---:|")
    for name, r in rows.items():
        print(
            f"| {name} | {r['middle_before']} / {r['middle_after']} | "
            f"{100 * r['share_left']:.1f} % | +{r['south_gain']} "
            f"({100 * r['south_gain'] / r['south_base']:.1f} %) | +{r['north_gain']} "
            f"({100 * r['north_gain'] / r['north_base']:.1f} %) | {r['cpu_s']:.2f} | "
            f"{r['duarouter_s']:.2f} |"
        )


if __name__ == "__main__":
    main()
