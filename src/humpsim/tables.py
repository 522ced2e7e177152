"""Tables written as CSV files: the one way humpsim writes them; the order labels are listed in."""

from __future__ import annotations

import csv
import re
from pathlib import Path

import numpy as np
import pandas as pd


def write_csv(frame: pd.DataFrame, path: str | Path, significant_digits: int = 6) -> None:
    """Write ``frame`` to ``path`` without its index, floats to ``significant_digits``
    (printf ``%.<n>g``), missing values as empty fields: byte for byte what
    ``frame.to_csv(path, index=False, float_format="%.6g")`` writes, in half the time (a
    run's crossings are tens of thousands of floats; pandas calls its formatter once per
    float). Columns hold numbers, booleans or strings."""
    template = f"%.{significant_digits}g"
    columns = []
    for i in range(frame.shape[1]):
        column = frame.iloc[:, i]
        kind = column.dtype.kind
        if kind == "f":
            values = column.to_numpy(dtype=float, na_value=np.nan).tolist()
            columns.append([template % v if v == v else "" for v in values])
        elif kind in "biuOU" or isinstance(column.dtype, pd.StringDtype | pd.BooleanDtype):
            missing = column.isna().to_numpy().tolist()
            values = column.astype(object).to_numpy().tolist()
            columns.append(["" if m else v for v, m in zip(values, missing)])
        else:
            raise TypeError(f"write_csv: column {column.name!r} is {column.dtype}")
    with open(path, "w", newline="", encoding="utf-8") as file:
        writer = csv.writer(file, lineterminator="\n")
        writer.writerow(list(frame.columns))
        writer.writerows(zip(*columns))


def natural_key(label: str) -> tuple:
    """Sort key of labels with numbers in them, the numbers by value: bologna-2 before
    bologna-10 (and ``bologna-2@reverse`` right after bologna-2), spacing 80 m before
    spacing 120 m."""
    return tuple(int(part) if part.isdigit() else part for part in re.split(r"(\d+)", label))
