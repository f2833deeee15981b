"""Trajectories as NumPy columns: shapes, units, and the same samples as the CSV files
of `ascendo simulate --csv` (an independent writer, read here with the csv module)."""
from __future__ import annotations

import csv

import ascendo
import numpy as np
import pytest

from conftest import run_cli


@pytest.fixture(scope="module")
def flight():
    return ascendo.simulate()


def test_shapes_and_units(flight):
    assert flight.bodies == ["vehicle", "stage 1", "stage 2"]
    for i, name in enumerate(flight.bodies):
        tr = flight.trajectory(i)
        n = flight.body_info(i)["samples"]
        assert tr.name == name and tr.samples == n > 10
        for column, values in tr.items():
            assert values.shape == (n,), column
            assert values.dtype == (object if column == "event" else np.float64), column
        assert tr.units["t_s"] == "s" and tr.units["altitude_km"] == "km" and tr.units["q_pa"] == "Pa"
        assert tr.units["speed_mps"] == "m/s" and tr.units["latitude_deg"] == "deg" and tr.units["mach"] == "1"
        assert tr.units["x_eci_m"] == "m" and tr.units["mass_kg"] == "kg"
        assert np.all(np.diff(tr["t_s"]) >= 0.0)
        # r_km is the norm of the ECI position in metres, / 1e3.
        r = np.sqrt(tr["x_eci_m"] ** 2 + tr["y_eci_m"] ** 2 + tr["z_eci_m"] ** 2)
        np.testing.assert_allclose(r / 1e3, tr["r_km"], rtol=1e-14)
        s = tr.structured()
        assert s.shape == (n,) and s["t_s"][-1] == tr["t_s"][-1]
    assert flight.trajectory("stage 1")["t_s"][0] == flight.trajectory("stage_1")["t_s"][0]
    with pytest.raises(KeyError):
        flight.trajectory("stage 7")


def test_events_sit_on_the_trajectory(flight):
    v = flight.trajectory("vehicle")
    inj = flight.injection
    k = list(v["event"]).index("injection")
    assert v["t_s"][k] == inj.t_s and v["mass_kg"][k] == inj.mass_kg
    for e in flight.impacts:
        tr = flight.trajectory(e.body)
        assert tr["t_s"][-1] == e.t_s and tr["event"][-1] == "impact"
        assert abs(tr["altitude_km"][-1]) < 1e-3  # the impact event: altitude 0 to within 1 m


def test_columns_equal_the_cli_csv(cli, tmp_path, flight):
    run_cli(cli, "simulate", "--csv", str(tmp_path))
    for stem, body in (("vehicle", "vehicle"), ("stage_1", "stage 1"), ("stage_2", "stage 2")):
        with open(tmp_path / f"{stem}.csv", newline="") as f:
            rows = list(csv.DictReader(line for line in f if not line.startswith("#")))
        tr = flight.trajectory(body)
        assert len(rows) == tr.samples
        for column in tr.columns:
            if column == "event":
                assert [r["event"] for r in rows] == list(tr["event"])
                continue
            printed = np.array([float(r[column]) for r in rows])
            # The CSV prints 3 to 9 decimals: the half of its last digit bounds the difference.
            decimals = len(rows[0][column].partition(".")[2])
            np.testing.assert_allclose(tr[column], printed, rtol=0, atol=0.5001 * 10.0 ** -decimals,
                                       err_msg=f"{stem}.{column}")
