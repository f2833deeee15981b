"""Tests of the dispersion figures of tools/plot/ascendo_plot.py (--dispersion DIR) on a
synthetic run written here: impacts drawn from a known 2-D normal on the tangent plane
(placed on the sphere by rotating the centre's unit vector, not by the tool's formulas),
the statistics.json ellipses from the covariance's eigen-decomposition. The figure CSVs
are read back: ellipse vertices at the polar radius for their bearing (haversine), the
share of plotted samples inside each plotted ellipse that of a 2-D normal, the points and
histograms those of samples.csv."""
from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest
from matplotlib.path import Path as MplPath

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools" / "plot"))
import ascendo_plot as ap  # noqa: E402

R_KM = 6378.14
N = 3000
COV = np.array([[400.0, 150.0], [150.0, 100.0]])  # east/north km^2
BODIES = {"stage1": (18.8, -70.5), "stage2": (-15.0, 179.95)}  # mean impact (lat, lon); stage2 on the 180° meridian


def unit(lat, lon):
    f, l = np.radians(lat), np.radians(lon)
    return np.array([np.cos(f) * np.cos(l), np.cos(f) * np.sin(l), np.sin(f)])


def place(lat0, lon0, east_km, north_km):
    """Tangent-plane offsets to the sphere: the point at great-circle distance |(e, n)| in
    the direction (e, n) from the centre, by rotating the centre's unit vector."""
    c = unit(lat0, lon0)
    e_hat = np.array([-math.sin(math.radians(lon0)), math.cos(math.radians(lon0)), 0.0])
    n_hat = np.cross(c, e_hat)
    d = np.hypot(east_km, north_km) / R_KM
    with np.errstate(invalid="ignore", divide="ignore"):
        dirn = (np.outer(east_km, e_hat) + np.outer(north_km, n_hat)) / np.where(d > 0, d * R_KM, 1.0)[:, None]
    p = np.cos(d)[:, None] * c + np.sin(d)[:, None] * dirn
    return np.degrees(np.arcsin(p[:, 2])), np.degrees(np.arctan2(p[:, 1], p[:, 0]))


def haversine_km(lat1, lon1, lat2, lon2):
    f1, f2, dl = np.radians(lat1), np.radians(lat2), np.radians(lon2 - lon1)
    h = np.sin((f2 - f1) / 2) ** 2 + np.cos(f1) * np.cos(f2) * np.sin(dl / 2) ** 2
    return 2 * R_KM * np.arcsin(np.sqrt(h))


def bearing(lat1, lon1, lat2, lon2):
    f1, f2, dl = np.radians(lat1), np.radians(lat2), np.radians(lon2 - lon1)
    return np.arctan2(np.sin(dl) * np.cos(f2), np.cos(f1) * np.sin(f2) - np.sin(f1) * np.cos(f2) * np.cos(dl))


def ellipses():
    w, v = np.linalg.eigh(COV)
    major = v[:, 1]
    orient = math.degrees(math.atan2(major[0], major[1])) % 180.0
    return [{"sigma": k, "semi_major_km": k * math.sqrt(w[1]), "semi_minor_km": k * math.sqrt(w[0]),
             "orientation_deg": orient} for k in (1, 2, 3)]


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    d = tmp_path_factory.mktemp("dispersion")
    rng = np.random.default_rng(20261223)
    cols = ["sample", "outcome", "perigee_alt_km", "apogee_alt_km", "inclination_deg", "raan_deg",
            "injection_alt_km", "injection_speed_mps", "injection_flight_angle_deg", "max_q_kpa"]
    data = {"perigee_alt_km": rng.normal(270.0, 4.0, N), "apogee_alt_km": rng.normal(300.0, 9.0, N),
            "inclination_deg": rng.normal(51.6, 0.05, N), "raan_deg": rng.normal(120.0, 0.1, N),
            "injection_alt_km": rng.normal(271.0, 3.0, N), "injection_speed_mps": rng.normal(7740.0, 6.0, N),
            "injection_flight_angle_deg": rng.normal(90.9, 0.1, N), "max_q_kpa": rng.normal(36.0, 1.5, N)}
    fails = np.zeros(N, bool)
    fails[::97] = True  # no orbit, no injection elements
    impacts = {}
    for b, (lat0, lon0) in BODIES.items():
        en = rng.multivariate_normal([0.0, 0.0], COV, N)
        lat, lon = place(lat0, lon0, en[:, 0], en[:, 1])
        lat[5::211] = np.nan  # no impact in these samples
        impacts[b] = (lat, lon, 150.0 + rng.normal(0, 2, N))
        cols += [f"{b}_impact_lat_deg", f"{b}_impact_lon_deg", f"{b}_impact_t_s"]
    with open(d / "samples.csv", "w") as f:
        f.write(",".join(cols) + "\n")
        for i in range(N):
            row = [str(i), "suborbital" if fails[i] else "orbit"]
            row += ["" if fails[i] else repr(float(data[c][i])) for c in cols[2:10]]
            for b in BODIES:
                lat, lon, t = impacts[b]
                row += ["", "", ""] if np.isnan(lat[i]) else [repr(float(lat[i])), repr(float(lon[i])),
                                                              repr(float(t[i]))]
            f.write(",".join(row) + "\n")
    stats = {"case": "synthetic", "samples": N, "seed": 1, "min_perigee_km": 150.0,
             "orbit_probability": float(1 - fails.mean()),
             "injection": {c: {"mean": float(np.mean(data[c][~fails])), "sigma": float(np.std(data[c][~fails])),
                               "p05": float(np.percentile(data[c][~fails], 5)),
                               "p95": float(np.percentile(data[c][~fails], 95))} for c in data},
             "impacts": [{"body": b, "count": int(np.isfinite(impacts[b][0]).sum()), "nominal_lat_deg": lat0,
                          "nominal_lon_deg": lon0, "mean_lat_deg": lat0, "mean_lon_deg": lon0,
                          "covariance_km2": COV.tolist(), "ellipses": ellipses(),
                          "land": {"fraction": 0.5, "territories": {"Dominican Republic": 0.5}}}
                         for b, (lat0, lon0) in BODIES.items()]}
    (d / "statistics.json").write_text(json.dumps(stats))
    out = d / "figures"
    assert ap.main(["--dispersion", str(d), "--out", str(out), "--formats", "png", "--earth-radius-km", str(R_KM)]) == 0
    return d, out, ap.read_samples_csv(d / "samples.csv"), stats


def test_ellipse_vertices_lie_on_the_ellipse(run):
    _, out, _, _ = run
    for b, (lat0, lon0) in BODIES.items():
        fig = ap.read_figure_csv(out / f"dispersion_impacts_{b}.csv")
        for e in ellipses():
            x, y = fig[f"{b} {e['sigma']:g} sigma ellipse"]
            ok = np.isfinite(x)
            x, y = x[ok], y[ok]
            psi = bearing(lat0, lon0, y, x) - math.radians(e["orientation_deg"])
            a, c = e["semi_major_km"], e["semi_minor_km"]
            np.testing.assert_allclose(haversine_km(lat0, lon0, y, x), a * c / np.hypot(c * np.cos(psi), a * np.sin(psi)),
                                       atol=1e-6)
    # stage2's ellipses straddle the 180° meridian: drawn in one window past 180°, unbroken.
    x, _ = ap.read_figure_csv(out / "dispersion_impacts_stage2.csv")["stage2 3 sigma ellipse"]
    assert x.max() > 180.0 and x.min() < 180.0 and np.isfinite(x).all()


def test_samples_inside_each_ellipse_as_a_2d_normal(run):
    _, out, _, _ = run
    for b in BODIES:
        fig = ap.read_figure_csv(out / f"dispersion_impacts_{b}.csv")
        px, py = fig[f"{b} impacts"]
        n = len(px)
        for e in ellipses():
            x, y = fig[f"{b} {e['sigma']:g} sigma ellipse"]
            inside = MplPath(np.column_stack([x, y])).contains_points(np.column_stack([px, py])).mean()
            p = 1.0 - math.exp(-0.5 * e["sigma"] ** 2)  # 39.3, 86.5, 98.9 %
            assert abs(inside - p) < 4.0 * math.sqrt(p * (1 - p) / n), (b, e["sigma"], inside, p)


def test_plotted_points_are_the_samples(run):
    _, out, samples, stats = run
    for b, (lat0, lon0) in BODIES.items():
        fig = ap.read_figure_csv(out / f"dispersion_impacts_{b}.csv")
        px, py = fig[f"{b} impacts"]
        lat, lon = samples[f"{b}_impact_lat_deg"], samples[f"{b}_impact_lon_deg"]
        ok = np.isfinite(lat)
        assert len(px) == ok.sum() == stats["impacts"][0]["count"]
        np.testing.assert_array_equal(py, lat[ok])
        np.testing.assert_allclose(np.radians(px - lon[ok]) % (2 * np.pi), 0.0, atol=1e-12)  # the same meridians
        mx, my = fig[f"{b} mean impact"]
        assert my[0] == lat0 and (mx[0] - lon0) % 360.0 == 0.0


def test_injection_histograms(run):
    _, out, samples, stats = run
    fig = ap.read_figure_csv(out / "dispersion_injection.csv")
    for col, _ in ap.INJECTION_COLUMNS:
        v = samples[col][np.isfinite(samples[col])]
        x, counts = fig[f"{col} histogram"]
        assert len(x) == ap.HISTOGRAM_BINS and counts.sum() == len(v)
        width = x[1] - x[0]
        assert abs(np.sum(x * counts) / counts.sum() - v.mean()) <= 0.5 * width
        mx, _ = fig[f"{col} mean"]
        assert mx[0] == stats["injection"][col]["mean"]
        p5, _ = fig[f"{col} p05"]
        assert abs(np.mean(v < p5[0]) - 0.05) < 0.002


def test_map_draws_land_and_sea(run):
    import matplotlib.image as mpimg

    _, out, _, _ = run
    img = mpimg.imread(out / "dispersion_impacts_stage1.png")[..., :3]
    land = np.all(np.abs(img - np.array([0xEF, 0xE6, 0xD2]) / 255.0) < 0.02, axis=-1).mean()
    sea = np.all(np.abs(img - np.array([0xDB, 0xE9, 0xF6]) / 255.0) < 0.02, axis=-1).mean()
    assert land > 0.02 and sea > 0.02, (land, sea)


def test_bad_input_names_the_file_and_the_key(run, tmp_path, capsys):
    d, _, _, stats = run
    (tmp_path / "samples.csv").write_text((d / "samples.csv").read_text())
    broken = json.loads(json.dumps(stats))
    broken["impacts"][1]["ellipses"][2]["semi_minor_km"] = 1e3
    (tmp_path / "statistics.json").write_text(json.dumps(broken))
    assert ap.main(["--dispersion", str(tmp_path), "--out", str(tmp_path / "f"), "--formats", "png"]) == 2
    err = capsys.readouterr().err
    assert f"{tmp_path / 'statistics.json'}: impacts[1].ellipses[2].semi_major_km: must be >= semi_minor_km" in err
    assert not (tmp_path / "f").exists()
    (tmp_path / "statistics.json").unlink()
    assert ap.main(["--dispersion", str(tmp_path), "--out", str(tmp_path / "f"), "--formats", "png"]) == 2
    assert "statistics.json: file: not found" in capsys.readouterr().err
