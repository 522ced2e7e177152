"""Plots of one run: speed along the corridor, crossing speeds per class, exceedances per hump."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

import matplotlib

matplotlib.use("Agg")  # files only; no display on servers and CI
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..tables import natural_key  # noqa: E402

if TYPE_CHECKING:  # annotations only
    import pandas as pd

    from .scenario import Scenario


def write_run_plots(
    out_dir: str | Path, crossings: pd.DataFrame, corridor: dict | None, scenario: Scenario
) -> list[Path]:
    """Write speed_along_corridor.png (given the ``corridor`` tables; None: a scenario
    without one), crossing_speeds_by_class.png and exceedance_by_hump.png into ``out_dir``;
    returns the paths written."""
    out_dir = Path(out_dir)
    along = (
        []
        if corridor is None
        else [_speed_along_corridor(out_dir / "speed_along_corridor.png", corridor, scenario)]
    )
    return along + [
        _crossing_speeds(out_dir / "crossing_speeds_by_class.png", crossings, scenario),
        _exceedance(out_dir / "exceedance_by_hump.png", crossings, scenario),
    ]


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110, bbox_inches="tight")  # a long title or tick label not cut off
    plt.close(fig)
    return path


def _speed_along_corridor(path, corridor, scenario):
    fig, ax = plt.subplots(figsize=(9, 4))
    profile = corridor["profile"]
    styles = {"baseline": ("tab:grey", "without humps"), "humps": ("tab:red", "with humps")}
    for run, (color, label) in styles.items():
        rows = profile[profile.run == run]
        if rows.empty:
            continue
        ax.fill_between(rows.distance_m, rows.p15_kmh, rows.p85_kmh, color=color, alpha=0.2, lw=0)
        ax.plot(rows.distance_m, rows.p50_kmh, color=color, label=f"{label}: median, 15-85 %")
    for distance in corridor["hump_distances_m"].values():
        ax.axvline(distance, color="k", lw=0.6, ls=":")
    ax.set_xlabel(f"distance along {' '.join(scenario.corridor_edges)} [m] (dotted: humps)")
    ax.set_ylabel("speed [km/h]")
    ax.set_title(f"{scenario.name}: speed along the corridor")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    if not profile.empty:
        ax.legend(loc="lower right")
    return _save(fig, path)


def _crossing_speeds(path, crossings, scenario):
    fig, ax = plt.subplots(figsize=(7, 4))
    classes = sorted(crossings.ride_class.unique()) if not crossings.empty else []
    data = [
        crossings.loc[crossings.ride_class == c, "crossing_speed_mean_kmh"].to_numpy()
        for c in classes
    ]
    if classes:
        ax.boxplot(data, whis=(5, 95), showfliers=False)
        ax.set_xticks(
            np.arange(1, len(classes) + 1), [f"{c}\n(n={len(d)})" for c, d in zip(classes, data)]
        )
    ax.set_ylabel("crossing speed over the hump [km/h]")
    ax.set_title(f"{scenario.name}: crossing speed per ride class (box 25-75 %, whiskers 5-95 %)")
    ax.grid(alpha=0.3, axis="y")
    return _save(fig, path)


def _exceedance(path, crossings, scenario):
    """Bars per hump in the order of their ids' numbers (bologna-2 before bologna-10), the
    figure widened with the number of humps so that every id stays legible."""
    humps = sorted(crossings.hump_id.unique(), key=natural_key) if not crossings.empty else []
    fig, ax = plt.subplots(figsize=(min(max(9.0, 0.22 * len(humps) + 2.0), 40.0), 4))
    if humps:
        names = [t.name for t in scenario.thresholds]
        flags = crossings[[f"exceeds_{name}" for name in names]].astype(float)
        rates = flags.groupby(crossings.hump_id).mean().loc[humps]
        width = 0.8 / max(len(names), 1)
        x = np.arange(len(rates))
        for i, threshold in enumerate(scenario.thresholds):
            label = f"{threshold.name} ({threshold.metric} > {threshold.value:g} {threshold.unit})"
            ax.bar(x + i * width, 100 * rates[f"exceeds_{threshold.name}"], width, label=label)
        ax.set_xticks(
            x + width * (len(scenario.thresholds) - 1) / 2, rates.index, rotation=60, ha="right"
        )
        ax.tick_params(axis="x", labelsize=8)
        ax.set_xlim(-0.6, len(rates) - 0.4 + width * (len(scenario.thresholds) - 1))
        ax.legend()
    ax.set_xlabel("hump (id; the maps show where)")
    ax.set_ylabel("crossings exceeding [%]")
    ax.set_title(f"{scenario.name}: comfort exceedances per hump")
    ax.grid(alpha=0.3, axis="y")
    return _save(fig, path)
