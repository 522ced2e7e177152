"""tables.write_csv writes what pandas' own CSV writer writes with float_format="%.6g";
tables.natural_key orders labels by their numbers."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from humpsim.tables import natural_key, write_csv


def awkward_table() -> pd.DataFrame:
    """Every kind of column a run writes, with what is hard to write: NaN, infinities,
    negative zero, the extremes of float64, text needing quotes, missing values of each kind."""
    return pd.DataFrame(
        {
            "speed_kmh": [1.0, np.nan, np.inf, -np.inf, -0.0, 5e-324, 1.7976931348623157e308],
            "ratio": [1 / 3, 2 / 3, 123456789.0, 1e-7, 0.1 + 0.2, 100000.0, 999999.5],
            "vehicle_id": ["car.0", None, "a,b", 'say "hi"', "", "é ü", "line\nbreak"],
            "emergency": [True, False, True, False, True, False, True],
            "lift_off": pd.array([True, None, False, True, None, False, True], dtype="boolean"),
            "count": [0, 1, -2, 3, 4, 5, 2**40],
            "mixed": pd.Series([1.5, np.nan, "z", None, 3, True, 0.1], dtype=object),
        }
    )


@pytest.mark.parametrize(
    "table",
    [awkward_table(), awkward_table().iloc[:0], awkward_table()[["speed_kmh"]]],
    ids=["awkward", "empty", "one-column"],
)
def test_write_csv_is_pandas_to_csv_byte_for_byte(table, tmp_path):
    """The reference is pandas writing the same table: the format every result file had."""
    table.to_csv(tmp_path / "pandas.csv", index=False, float_format="%.6g")
    write_csv(table, tmp_path / "ours.csv")
    assert (tmp_path / "ours.csv").read_bytes() == (tmp_path / "pandas.csv").read_bytes()


def test_write_csv_significant_digits(tmp_path):
    """printf %.3g by hand: 3.14159 -> 3.14, 31415.9 -> 3.14e+04, NaN -> an empty field."""
    frame = pd.DataFrame({"x": [3.14159, 31415.9, np.nan], "n": [1, 2, 3]})
    write_csv(frame, tmp_path / "t.csv", 3)
    assert (tmp_path / "t.csv").read_text() == "x,n\n3.14,1\n3.14e+04,2\n,3\n"


def test_write_csv_refuses_columns_it_cannot_write_as_pandas_does(tmp_path):
    frame = pd.DataFrame({"when": pd.to_datetime(["2026-12-15"])})
    with pytest.raises(TypeError, match="when"):
        write_csv(frame, tmp_path / "t.csv")


def test_labels_sort_by_their_numbers():
    ids = ["bologna-10", "bologna-2", "bologna-1@reverse", "bologna-1", "bus-1"]
    assert sorted(ids, key=natural_key) == [
        "bologna-1",
        "bologna-1@reverse",
        "bologna-2",
        "bologna-10",
        "bus-1",
    ]
    spacings = ["spacing 120 m", "spacing 80 m", "spacing 200 m"]
    assert sorted(spacings, key=natural_key) == ["spacing 80 m", "spacing 120 m", "spacing 200 m"]
