"""ascendo.plot on results in memory: the figure tool's Run built from a flight holds the
columns and events that the tool reads from `ascendo simulate --csv` files."""
from __future__ import annotations

import numpy as np
import pytest

import ascendo

pytest.importorskip("matplotlib")
pytest.importorskip("shapely")

from conftest import cli_json  # noqa: E402


def test_run_equals_the_tool_reading_cli_files(cli, tmp_path):
    from ascendo import _figures
    flight = ascendo.simulate()
    mem = ascendo.plot.run(flight)
    summary = cli_json(cli, "simulate", "--json", "--csv", str(tmp_path))
    disk = _figures.load_run(tmp_path, "", 45.0, summary)
    assert list(mem.bodies) == list(disk.bodies) == ["vehicle", "stage_1", "stage_2"]
    assert mem.names == disk.names
    assert mem.is_paper and disk.is_paper
    for stem in disk.bodies:
        for column, values in disk.bodies[stem].items():
            if values.dtype == object:
                assert list(mem.bodies[stem][column]) == list(values)
            else:
                np.testing.assert_allclose(mem.bodies[stem][column], values, rtol=0, atol=5e-4, err_msg=column)
    for column, values in disk.events.items():
        if values.dtype == object:
            assert list(mem.events[column]) == list(values), column
        else:
            np.testing.assert_allclose(mem.events[column], values, rtol=0, atol=5e-4, err_msg=column)
    assert mem.event("vehicle", "max_q")["t_s"] == pytest.approx(disk.event("vehicle", "max_q")["t_s"], abs=1e-6)


def test_figures_written(tmp_path):
    flight = ascendo.simulate()
    paths = ascendo.plot.flight_angle(flight, tmp_path, formats=("png", "svg"))
    assert {p.suffix for p in paths} == {".png", ".svg", ".csv"}
    rows = (tmp_path / "fig10_flight_angle.csv").read_text().splitlines()
    # The data drawn is the flight's: the relative flight angle series has every sample.
    assert sum(r.startswith("vehicle relative,") for r in rows) == flight.trajectory().samples
