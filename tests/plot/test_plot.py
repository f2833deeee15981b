"""Tests of tools/plot/ascendo_plot.py: the figures render headless at the expected size,
the plotted series are ascendo's own outputs, and the overflight lookups use the
shipped Natural Earth polygons correctly.

The ascendo executable is taken from $ASCENDO (set by the ctest entry), else found as
ascendo_plot.find_ascendo does."""
from __future__ import annotations

import json
import os
import struct
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools" / "plot"))
import ascendo_plot as ap  # noqa: E402

BINARY = ap.find_ascendo(os.environ.get("ASCENDO"))
SCAN_STEP = 5.0  # overflight scan step for the test run (the default is 1 degree)


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", f"{path} is not a PNG"
    return struct.unpack(">II", data[16:24])


@pytest.fixture(scope="module")
def out(tmp_path_factory) -> Path:
    d = tmp_path_factory.mktemp("figures")
    assert ap.main(["--out", str(d), "--ascendo", str(BINARY), "--overflight-step", str(SCAN_STEP)]) == 0
    return d


@pytest.fixture(scope="module")
def own_runs(tmp_path_factory) -> dict[float, Path]:
    """Independent `ascendo simulate` runs (not through the plot tool) at 0, 45 and 90."""
    dirs = {}
    for az in (0.0, 45.0, 90.0):
        d = tmp_path_factory.mktemp(f"sim{az:g}")
        subprocess.run([str(BINARY), "simulate", "--azimuth", f"{az:g}", "--csv", str(d)], check=True,
                       capture_output=True)
        dirs[az] = d
    return dirs


@pytest.fixture(scope="module")
def index() -> ap.MapIndex:
    return ap.MapIndex(ap.load_territories())


# ---------------------------------------------------------------------------------------
# Rendering


def test_every_figure_is_written_at_its_size(out):
    expected = [n for n in ap.FIGURES if n != "fig11_pitch_program"]
    if (out / "fig11_pitch_program.png").exists():
        expected.append("fig11_pitch_program")
    for name in expected:
        png = out / f"{name}.png"
        assert png.stat().st_size > 10_000, f"{png} is (nearly) empty"
        w, h = ap.FIGURES[name]
        assert png_size(png) == (round(w * ap.DPI), round(h * ap.DPI)), name
        svg = out / f"{name}.svg"
        root = ET.parse(svg).getroot()
        assert root.tag.endswith("svg") and len(list(root.iter())) > 100, name
        assert (out / f"{name}.csv").stat().st_size > 100, name


def test_map_figures_draw_land(out):
    # The Caribbean map must contain land-coloured and sea-coloured pixels.
    import matplotlib.image as mpimg

    img = mpimg.imread(out / "fig07_ground_tracks_stage2.png")[..., :3]
    land = np.all(np.abs(img - np.array([0xEF, 0xE6, 0xD2]) / 255.0) < 0.02, axis=-1).mean()
    sea = np.all(np.abs(img - np.array([0xDB, 0xE9, 0xF6]) / 255.0) < 0.02, axis=-1).mean()
    assert land > 0.02 and sea > 0.2, (land, sea)


# ---------------------------------------------------------------------------------------
# The plotted data are ascendo's outputs


def test_density_figure_is_ascendo_models_table(out, tmp_path):
    table = tmp_path / "atm.csv"
    subprocess.run([str(BINARY), "models", "--table", "atmosphere", "--csv", str(table)], check=True)
    ref = ap.read_csv(table)
    fig = ap.read_figure_csv(out / "fig01_density.csv")
    for series, col in (("ARDC 1959", "ardc1959_density_kgpm3"), ("US 1976", "us1976_density_kgpm3")):
        x, y = fig[series]
        np.testing.assert_array_equal(x, ref["altitude_km"])
        np.testing.assert_allclose(y, ref[col], rtol=1e-12)
    # Published check value (paper README, ARDC 1959): rho(10 km) = 0.41351 kg/m^3.
    x, y = fig["ARDC 1959"]
    assert abs(y[x == 10.0][0] - 0.41351) < 5e-4


def test_cd_figure_nodes_are_the_case_table(out):
    fig = ap.read_figure_csv(out / "fig04_cd_mach.csv")
    table = ap.read_csv(ROOT / "data" / "aero" / "cd_paper.csv")
    x, y = fig["table points"]
    np.testing.assert_allclose(x, table["mach"], atol=1e-9)
    np.testing.assert_allclose(y, table["cd"], atol=1e-9)
    if (ROOT / "data" / "fits" / "cd_paper.json").exists():
        xs, ys = fig["smooth fit (C2 B-spline)"]
        xm, ym = fig["table (PCHIP, as simulated)"]
        np.testing.assert_array_equal(xs, xm)
        assert np.max(np.abs(ys - ym)) < 0.02  # the fit follows the table


def test_time_history_figures_are_the_simulated_trajectories(out, own_runs):
    v45 = ap.read_csv(own_runs[45.0] / "vehicle.csv")
    fig5 = ap.read_figure_csv(out / "fig05_dynamic_pressure.csv")
    x, y = fig5["vehicle q"]
    np.testing.assert_array_equal(x, v45["t_s"])
    np.testing.assert_allclose(y, v45["q_pa"] / 1e3, rtol=1e-12)
    # The q_max mark is the simulator's max_q event, and it is the largest sample.
    ev = ap.read_csv(own_runs[45.0] / "events.csv")
    k = list(ev["event"]).index("max_q")
    (tq,), (qq,) = fig5["q_max"]
    assert tq == ev["t_s"][k] and abs(qq - ev["q_pa"][k] / 1e3) < 1e-9
    assert qq >= np.max(y) - 1e-6

    fig8 = ap.read_figure_csv(out / "fig08_speed.csv")
    for az in (0.0, 45.0, 90.0):
        v = ap.read_csv(own_runs[az] / "vehicle.csv")
        x, y = fig8[f"az{az:g} inertial"]
        np.testing.assert_array_equal(x, v["t_s"])
        np.testing.assert_allclose(y, v["inertial_speed_mps"] / 1e3, rtol=1e-12)
        _, y = fig8[f"az{az:g} relative"]
        np.testing.assert_allclose(y, v["speed_mps"] / 1e3, rtol=1e-12)

    fig9 = ap.read_figure_csv(out / "fig09_altitude_stages.csv")
    for body in ("vehicle", "stage_1", "stage_2"):
        d = ap.read_csv(own_runs[45.0] / f"{body}.csv")
        x, y = fig9[body]
        np.testing.assert_array_equal(x, d["t_s"])
        np.testing.assert_allclose(y, d["altitude_km"], rtol=1e-12)

    fig10 = ap.read_figure_csv(out / "fig10_flight_angle.csv")
    _, y = fig10["vehicle relative"]
    np.testing.assert_allclose(y, v45["flight_angle_deg"], rtol=1e-12)


def test_ground_tracks_are_the_simulated_tracks(out, own_runs):
    for stage, name in ((1, "fig06_ground_tracks_stage1"), (2, "fig07_ground_tracks_stage2")):
        fig = ap.read_figure_csv(out / f"{name}.csv")
        for az in (0.0, 45.0, 90.0):
            s = ap.read_csv(own_runs[az] / f"stage_{stage}.csv")
            x, y = fig[f"az{az:g} stage_{stage}"]
            np.testing.assert_allclose(x, s["longitude_deg"], rtol=1e-12)
            np.testing.assert_allclose(y, s["latitude_deg"], rtol=1e-12)
            ev = ap.read_csv(own_runs[az] / "events.csv")
            k = [i for i in range(len(ev["event"])) if ev["event"][i] == "impact" and ev["stage"][i] == stage][0]
            (xi,), (yi,) = fig[f"az{az:g} stage {stage} impact"]
            assert (xi, yi) == (ev["longitude_deg"][k], ev["latitude_deg"][k])
            # The paper's convention: longitude negative to the west (the site is at 72 W).
            assert np.all(x < 0)


def test_figure_csv_is_what_the_artists_hold(tmp_path, own_runs):
    run = ap.load_run(own_runs[45.0], "", 45.0)
    fig, ax = ap.new_figure("fig10_flight_angle")
    ap.plot_series(ax, run.bodies["vehicle"]["t_s"], run.bodies["vehicle"]["flight_angle_deg"], "s")
    drawn = ap.figure_series(fig)
    ap.save_figure(fig, tmp_path, "fig10_flight_angle", "t", "y", ["png"])
    back = ap.read_figure_csv(tmp_path / "fig10_flight_angle.csv")
    np.testing.assert_array_equal(back["s"][0], drawn[0][1])
    np.testing.assert_array_equal(back["s"][1], drawn[0][2])


# ---------------------------------------------------------------------------------------
# Map lookups and the overflight report


@pytest.mark.parametrize("lon,lat,name", [
    (-66.07, 18.40, "Puerto Rico"),        # San Juan
    (-72.34, 18.54, "Haiti"),              # Port-au-Prince
    (-69.93, 18.47, "Dominican Republic"),  # Santo Domingo
    (-61.07, 14.62, "Martinique"),         # Fort-de-France (part of France's polygon)
    (-61.53, 16.24, "Guadeloupe"),         # Pointe-a-Pitre
    (-59.60, 13.10, "Barbados"),           # Bridgetown
    (-62.20, 16.72, "Montserrat"),
    (-72.16, 12.06, "Colombia"),           # the launch site, La Guajira
])
def test_point_lookup_finds_the_territory(index, lon, lat, name):
    t = index.territory_at(lon, lat)
    assert t is not None and t.name == name


def test_sea_points_are_water(index):
    assert index.water_body(-70.0, 15.0) == "Caribbean Sea"
    assert index.water_body(-50.0, 25.0) == "Atlantic Ocean"
    assert index.water_body(-66.07, 18.40) == "land"
    near, d = index.nearest(-66.0, 17.5)  # ~50 km south of Puerto Rico's south coast
    assert near.name == "Puerto Rico" and 25.0 < d < 60.0


def test_track_crossing_times_between_samples(index):
    # Two samples only, 2 degrees of latitude apart along 66.5 W: the crossing of Puerto
    # Rico (coasts near 17.95 N and 18.47 N there) is found inside the segment, at the
    # times of a uniform motion.
    hits = index.crossings(np.array([0.0, 200.0]), np.array([-66.5, -66.5]), np.array([17.0, 19.0]))
    pr = [h for h in hits if h["territory"] == "Puerto Rico"]
    assert len(pr) == 1
    t_south = (17.95 - 17.0) / 2.0 * 200.0
    t_north = (18.47 - 17.0) / 2.0 * 200.0
    assert abs(pr[0]["first_t_s"] - t_south) < 6.0 and abs(pr[0]["last_t_s"] - t_north) < 6.0
    # The times map back to the coast: water just before entry and after exit, land just inside.
    lat_at = lambda t: 17.0 + 2.0 * t / 200.0  # noqa: E731
    t0, t1 = pr[0]["first_t_s"], pr[0]["last_t_s"]
    assert index.territory_at(-66.5, lat_at(t0 - 0.5)) is None
    assert index.territory_at(-66.5, lat_at(t0 + 0.5)).name == "Puerto Rico"
    assert index.territory_at(-66.5, lat_at(t1 - 0.5)).name == "Puerto Rico"
    assert index.territory_at(-66.5, lat_at(t1 + 0.5)) is None
    # A track over open water crosses nothing.
    assert index.crossings(np.array([0.0, 100.0]), np.array([-50.0, -45.0]), np.array([25.0, 26.0])) == []


def test_overflight_report_uses_the_simulated_impacts(out, own_runs, index):
    report = json.loads((out / "overflight.json").read_text())
    az = [e["azimuth_deg"] for e in report["azimuths"]]
    assert az == [k * SCAN_STEP for k in range(int(90 / SCAN_STEP) + 1)]
    by_az = {e["azimuth_deg"]: e for e in report["azimuths"]}
    for a in (0.0, 45.0, 90.0):
        ev = ap.read_csv(own_runs[a] / "events.csv")
        for stage in (1, 2):
            k = [i for i in range(len(ev["event"])) if ev["event"][i] == "impact" and ev["stage"][i] == stage][0]
            imp = by_az[a]["impacts"][f"stage_{stage}"]
            assert imp["longitude_deg"] == ev["longitude_deg"][k] and imp["latitude_deg"] == ev["latitude_deg"][k]
            terr = index.territory_at(imp["longitude_deg"], imp["latitude_deg"])
            assert imp["on_land"] == (terr is not None)
    # Each reported vehicle crossing is over land at its mid-time on the simulated track.
    v = ap.read_csv(own_runs[0.0] / "vehicle.csv")
    for h in by_az[0.0]["tracks"]["vehicle"]:
        for t_in, t_out in h["passes"]:
            tm = 0.5 * (t_in + t_out)
            lon, lat = np.interp(tm, v["t_s"], v["longitude_deg"]), np.interp(tm, v["t_s"], v["latitude_deg"])
            t = index.territory_at(lon, lat)
            assert t is not None and t.name == h["territory"]
    assert (out / "overflight.md").read_text().startswith("# Overflight report")


def test_overflight_matches_the_papers_qualitative_statements(out):
    report = json.loads((out / "overflight.json").read_text())
    by_az = {e["azimuth_deg"]: e for e in report["azimuths"]}
    # Paper: azimuths 0-40 overfly Haiti, the Dominican Republic, Puerto Rico.
    for a in (0.0, 5.0, 10.0, 15.0):
        assert "Hispaniola and Puerto Rico" in by_az[a]["groups_overflown"], a
    # ... and 45-60 (the paper's best range) do not.
    for a in (45.0, 50.0, 55.0, 60.0):
        assert "Hispaniola and Puerto Rico" not in by_az[a]["groups_overflown"], a
    # Stage-2 impacts at sea; stage-1 impacts of 0-60 deg in the Caribbean Sea.
    for a, e in by_az.items():
        assert not e["impacts"]["stage_2"]["on_land"], a
        if a <= 60.0:
            assert e["impacts"]["stage_1"]["water_body"] == "Caribbean Sea", a


def test_pitch_program_figure_is_the_optimiser_output(out, tmp_path, own_runs):
    if not ap.has_subcommand(BINARY, "optimize"):
        assert not (out / "fig11_pitch_program.png").exists()
        pytest.skip("this ascendo has no optimize command")
    subprocess.run([str(BINARY), "optimize", "--fits", str(ROOT / "data" / "fits"), "--csv", str(tmp_path)],
                   check=True, capture_output=True)
    pitch = ap.read_csv(tmp_path / "pitch_program.csv")
    fig = ap.read_figure_csv(out / "fig11_pitch_program.csv")
    for b in sorted(set(pitch["burn"].astype(int))):
        sel = pitch["burn"].astype(int) == b
        x, y = fig[f"optimised burn {b}"]
        np.testing.assert_allclose(x, pitch["t_s"][sel], rtol=1e-12)
        np.testing.assert_allclose(y, pitch["pitch_deg"][sel], rtol=1e-9, atol=1e-9)
    v = ap.read_csv(own_runs[45.0] / "vehicle.csv")
    _, y = fig["gravity turn"]
    np.testing.assert_allclose(y, v["flight_angle_deg"], rtol=1e-12)


# ---------------------------------------------------------------------------------------
# Map windows and the 180° meridian (pure functions)


def largest_step(x: np.ndarray) -> float:
    x = x[np.isfinite(x)]
    return float(np.max(np.abs(np.diff(x)))) if len(x) > 1 else 0.0


@pytest.mark.parametrize("direction", [1.0, -1.0])
def test_split_track_cuts_a_track_across_180(direction):
    # A great-circle-like track over 20 degrees of longitude through 180°, latitude
    # rising linearly with longitude; in the usual [-180, 180) window it wraps once.
    true_lon = 170.0 + np.arange(0.0, 20.5, 0.7)
    if direction < 0:
        true_lon = true_lon[::-1]
    lat = -40.0 + 0.5 * (true_lon - 170.0)
    t = np.arange(len(true_lon)) * 10.0
    lon = np.where(true_lon >= 180.0, true_lon - 360.0, true_lon)
    pieces = ap.split_track(lon, lat, t)
    assert len(pieces) == 2
    for x, y, tt in pieces:
        assert largest_step(x) <= 180.0
        assert np.all((x >= -180.0) & (x <= 180.0))
    (x1, y1, t1), (x2, y2, t2) = pieces
    # The cut: the first piece ends on one edge, the second starts on the other, at the
    # latitude of the straight track at 180° and at the interpolated time.
    assert {x1[-1], x2[0]} == {180.0, -180.0}
    assert y1[-1] == y2[0] and abs(y1[-1] - (-40.0 + 0.5 * 10.0)) < 1e-12
    k = int(np.argmin(np.abs(true_lon - 180.0)))
    assert t1[-1] == t2[0] and min(t[k - 1], t[k]) <= t1[-1] <= max(t[k], t[k + 1])
    # Every sample is kept, once, in order.
    np.testing.assert_array_equal(np.concatenate([t1[:-1], t2[1:]]), t)
    # The joined polyline breaks between the pieces (NaN) and never jumps.
    x, y = ap.joined_track(pieces)
    assert np.isnan(x).sum() == 1
    steps = np.abs(np.diff(x))
    assert np.all(steps[np.isfinite(steps)] <= 180.0)


def test_split_track_in_a_window_across_180_is_one_piece():
    lon = np.array([175.0, 178.0, -179.0, -176.0])
    pieces = ap.split_track(lon, np.zeros(4), lo=170.0)
    assert len(pieces) == 1
    np.testing.assert_allclose(pieces[0][0], [175.0, 178.0, 181.0, 184.0])
    # A track that does not reach the window's edge is not cut.
    assert len(ap.split_track(np.array([-75.0, -70.0, -65.0]), np.zeros(3))) == 1


def test_map_extent_holds_every_point_with_its_margins():
    rng = np.random.default_rng(7)
    lon = rng.uniform(-80.0, -55.0, 200)
    lat = rng.uniform(5.0, 25.0, 200)
    lon0, lon1, lat0, lat1 = ap.map_extent(lon, lat, margin_lon=3.0, margin_lat=2.5)
    assert lon0 == pytest.approx(lon.min() - 3.0) and lon1 == pytest.approx(lon.max() + 3.0)
    assert lat0 == pytest.approx(lat.min() - 2.5) and lat1 == pytest.approx(lat.max() + 2.5)
    # A single point gets the minimum span about it.
    lon0, lon1, lat0, lat1 = ap.map_extent([16.0], [69.0], min_span_deg=8.0)
    assert (lon0, lon1) == pytest.approx((12.0, 20.0)) and (lat0, lat1) == pytest.approx((65.0, 73.0))
    # Latitudes stay on the globe.
    assert ap.map_extent([0.0, 10.0], [80.0, 89.0])[3] == 90.0


def test_map_extent_wraps_across_the_date_line():
    lon = np.array([176.0, 178.5, 179.9, -179.5, -172.0])
    lat = np.array([-39.0, -38.0, -37.0, -36.0, -33.0])
    lon0, lon1, lat0, lat1 = ap.map_extent(lon, lat, margin_lon=3.0, margin_lat=2.5)
    assert (lon0, lon1) == pytest.approx((173.0, 191.0))
    x = ap.wrap_lon(lon, lon0)
    assert np.all((x >= lon0 + 3.0 - 1e-9) & (x <= lon1 - 3.0 + 1e-9))
    # Tracks all round the globe: the whole world.
    assert ap.map_extent(np.arange(-180.0, 180.0, 5.0), np.zeros(72))[:2] == (-180.0, 180.0)
    # A margin that reaches over the date line starts the window east of it (lon0 in [-180, 180)).
    lon0, lon1, _, _ = ap.map_extent([-179.0, -170.0], [0.0, 1.0])
    assert lon0 == pytest.approx(-182.0 + 360.0) and lon1 == pytest.approx(-167.0 + 360.0)


# ---------------------------------------------------------------------------------------
# Any case: strap-on boosters from Andøya, a two-stage vehicle from Mahia across 180°

OTHER_CASES = {
    "boosters": ROOT / "data" / "cases" / "boosters_andoya.toml",
    "two_stage": ROOT / "tests" / "data" / "two_stage_calibrate.toml",
    "mahia": ROOT / "data" / "cases" / "mahia_two_stage.toml",  # the documented example
}
OTHER_AZIMUTHS = (0.0, 45.0, 90.0)


@pytest.fixture(scope="module", params=sorted(OTHER_CASES))
def other_case(request, tmp_path_factory):
    """(name, figure directory, own `ascendo simulate` CSV directories by azimuth)."""
    name = request.param
    case = str(OTHER_CASES[name])
    d = tmp_path_factory.mktemp(f"figures_{name}")
    assert ap.main([case, "--out", str(d), "--ascendo", str(BINARY), "--azimuths", "0,45,90",
                    "--speed-azimuths", "0,90", "--overflight-step", "45", "--no-optimize",
                    "--formats", "png"]) == 0
    own = {}
    for az in OTHER_AZIMUTHS:
        o = tmp_path_factory.mktemp(f"sim_{name}_{az:g}")
        subprocess.run([str(BINARY), "simulate", case, "--azimuth", f"{az:g}", "--csv", str(o)], check=True,
                       capture_output=True)
        own[az] = o
    return name, d, own


def spent_stems(directory: Path) -> list[str]:
    return sorted((p.stem for p in directory.glob("*.csv") if p.stem not in ("vehicle", "events")),
                  key=ap.body_order)


def test_other_cases_draw_a_map_per_spent_body(other_case):
    name, out, own = other_case
    stems = spent_stems(own[0.0])
    if name == "boosters":  # three stages, two booster groups
        assert stems == ["stage_1", "stage_2", "booster_1", "booster_2"]
        maps = ["fig06_ground_tracks_stage1", "fig07_ground_tracks_stage2", "ground_tracks_booster1",
                "ground_tracks_booster2"]
    else:  # two stages: only stage 1 falls back
        assert stems == ["stage_1"]
        maps = ["fig06_ground_tracks_stage1"]
        assert not (out / "fig07_ground_tracks_stage2.png").exists()
    for fig in ["fig01_density", "fig04_cd_mach", "fig05_dynamic_pressure", "fig08_speed",
                "fig09_altitude_stages", "fig10_flight_angle"] + maps:
        png = out / f"{fig}.png"
        assert png.stat().st_size > 10_000, png
        w, h = ap.figure_size(fig)
        assert png_size(png) == (round(w * ap.DPI), round(h * ap.DPI)), fig
        assert (out / f"{fig}.csv").stat().st_size > 100, fig
    assert not (out / "fig11_pitch_program.png").exists()
    # The paper's reference marks belong to the paper's case only.
    for fig in ("fig05_dynamic_pressure", "fig09_altitude_stages", "fig10_flight_angle"):
        assert not any(s.startswith("paper") for s in ap.read_figure_csv(out / f"{fig}.csv")), fig
    # Every body's altitude history is in Fig. 9, as simulated.
    fig9 = ap.read_figure_csv(out / "fig09_altitude_stages.csv")
    case_azimuth = {"boosters": 0.0, "two_stage": 90.0, "mahia": 90.0}[name]  # [flight] azimuth_deg of each file
    for stem in ["vehicle"] + stems:
        d = ap.read_csv(own[case_azimuth] / f"{stem}.csv")
        x, y = fig9[stem]
        np.testing.assert_array_equal(x, d["t_s"])
        np.testing.assert_allclose(y, d["altitude_km"], rtol=1e-12)
    report = json.loads((out / "overflight.json").read_text())
    assert [e["azimuth_deg"] for e in report["azimuths"]] == [0.0, 45.0, 90.0]
    for e in report["azimuths"]:
        assert set(e["impacts"]) == set(stems), e["azimuth_deg"]


def test_other_cases_tracks_are_the_simulated_tracks_on_a_fitted_map(other_case):
    name, out, own = other_case
    for stem in spent_stems(own[0.0]):
        fig_name, _ = ap.ground_track_figure(stem)
        fig = ap.read_figure_csv(out / f"{fig_name}.csv")
        for az in OTHER_AZIMUTHS:
            s = ap.read_csv(own[az] / f"{stem}.csv")
            x, y = fig[f"az{az:g} {stem}"]
            keep = np.isfinite(x)
            # No drawn segment jumps across the map (a cut leaves a NaN break instead).
            steps = np.abs(np.diff(x))
            assert np.all(steps[np.isfinite(steps)] <= 180.0), (stem, az)
            # The drawn points are the simulated ones, longitudes modulo 360, plus the
            # edge points of any cut.
            xs, ys = x[keep], y[keep]
            for lon, lat in zip(s["longitude_deg"], s["latitude_deg"]):
                d = np.abs((xs - lon + 180.0) % 360.0 - 180.0) + np.abs(ys - lat)
                assert d.min() < 1e-9, (stem, az, lon, lat)
            ev = ap.read_csv(own[az] / "events.csv")
            name_of = ap.csv_comment_name(own[az] / f"{stem}.csv")
            k = [i for i in range(len(ev["event"])) if ev["event"][i] == "impact" and ev["body"][i] == name_of][0]
            (xi,), (yi,) = fig[f"az{az:g} {name_of} impact"]
            assert yi == ev["latitude_deg"][k] and abs((xi - ev["longitude_deg"][k]) % 360.0) < 1e-9


def test_two_stage_map_crosses_the_date_line_without_a_cut(other_case):
    name, out, own = other_case
    if name != "two_stage":
        pytest.skip("the Mahia case only")
    fig = ap.read_figure_csv(out / "fig06_ground_tracks_stage1.csv")
    v = ap.read_csv(own[90.0] / "vehicle.csv")
    # Due east from 177.86 E the vehicle crosses 180° on its way to injection: the map
    # window spans the date line, and that track is drawn in one piece beyond 180°.
    assert v["longitude_deg"].min() < -170.0 and v["longitude_deg"].max() > 177.0
    x, _ = fig["az90 vehicle after separation"]
    assert np.all(np.isfinite(x)) and x.max() > 180.0
    assert np.max(np.abs(np.diff(x))) < 5.0
    # New Zealand is on the map: land-coloured pixels as well as sea.
    import matplotlib.image as mpimg
    img = mpimg.imread(out / "fig06_ground_tracks_stage1.png")[..., :3]
    land = np.all(np.abs(img - np.array([0xEF, 0xE6, 0xD2]) / 255.0) < 0.02, axis=-1).mean()
    sea = np.all(np.abs(img - np.array([0xDB, 0xE9, 0xF6]) / 255.0) < 0.02, axis=-1).mean()
    assert land > 0.005 and sea > 0.2, (land, sea)
