"""The payload-map figure of tools/plot/ascendo_plot.py (--payload-map DIR) on a
payload_map.csv written here: one curve per inclination, each holding exactly the
verified points of that inclination in altitude order (read back from the figure's CSV),
a point without an answer left out, and a broken file refused with exit status 2."""
from __future__ import annotations

import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools" / "plot"))
import ascendo_plot as ap  # noqa: E402

HEADER = ("altitude_km,inclination_deg,payload_kg,status,iterations,solves,warm_started,solve_s,wall_s,"
          "reflown_perigee_alt_km,reflown_apogee_alt_km,reflown_inclination_deg\n")
# (altitude, inclination, payload or None): written out of altitude order on purpose.
POINTS = [(400.0, 40.0, 195.46), (300.0, 40.0, 214.5), (500.0, 40.0, None),
          (300.0, 60.0, 180.25), (400.0, 60.0, 163.0), (500.0, 60.0, 147.75)]


def write_map(directory: Path, points=POINTS) -> None:
    directory.mkdir(parents=True, exist_ok=True)
    rows = [HEADER]
    for h, i, m in points:
        status = "solved" if m is not None else "infeasible"
        rows.append(f"{h},{i},{'' if m is None else m},{status},12,2,1,0.5,0.9,{h},{h},{i}\n")
    (directory / "payload_map.csv").write_text("".join(rows))


def test_one_curve_per_inclination_with_the_verified_points(tmp_path):
    write_map(tmp_path / "map")
    assert ap.main(["--payload-map", str(tmp_path / "map"), "--out", str(tmp_path / "fig"), "--formats", "png"]) == 0
    assert (tmp_path / "fig" / "payload_map.png").stat().st_size > 0
    series = ap.read_figure_csv(tmp_path / "fig" / "payload_map.csv")
    assert set(series) == {"i=40 deg", "i=60 deg"}
    for incl, name in ((40.0, "i=40 deg"), (60.0, "i=60 deg")):
        want = sorted((h, m) for h, i, m in POINTS if i == incl and m is not None)
        x, y = series[name]
        assert list(x) == [h for h, _ in want]
        assert list(y) == [m for _, m in want]


def test_a_broken_file_is_refused(tmp_path, capsys):
    write_map(tmp_path / "map")
    text = (tmp_path / "map" / "payload_map.csv").read_text().replace("195.46", "heavy")
    (tmp_path / "map" / "payload_map.csv").write_text(text)
    assert ap.main(["--payload-map", str(tmp_path / "map"), "--out", str(tmp_path / "fig")]) == 2
    assert "line 2: a value is not a number" in capsys.readouterr().err
    assert ap.main(["--payload-map", str(tmp_path / "none"), "--out", str(tmp_path / "fig")]) == 2
