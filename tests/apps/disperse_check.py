#!/usr/bin/env python3
"""`ascendo disperse` end to end: --threads 1 and --threads 2 write byte-identical
statistics.json and samples.csv (one row per sample, the documented columns), --json
prints the same document, and bad input exits with status 2, names the file and the
key, and leaves no output file.

    disperse_check.py ASCENDO DISPERSIONS_TOML WORKDIR
"""
import json
import shutil
import xml.etree.ElementTree as ET
import subprocess
import sys
from pathlib import Path


def run(*args):
    return subprocess.run([str(a) for a in args], capture_output=True, text=True)


def main() -> int:
    ascendo, dispersions, work = sys.argv[1], sys.argv[2], Path(sys.argv[3])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    n = 40
    outs = {}
    for t in (1, 2):
        out = work / f"t{t}"
        r = run(ascendo, "disperse", "--dispersions", dispersions, "--samples", n, "--seed", 3,
                "--threads", t, "--out", out, "--no-progress")
        assert r.returncode == 0, r.stderr
        outs[t] = out
    for name in ("statistics.json", "samples.csv"):
        a, b = (outs[1] / name).read_bytes(), (outs[2] / name).read_bytes()
        assert a == b, f"{name} differs between --threads 1 and --threads 2"
    assert not list(outs[1].glob("*.partial")), "a temporary file was left behind"
    rows = (outs[1] / "samples.csv").read_text().splitlines()
    assert len(rows) == n + 1, len(rows)
    header = rows[0].split(",")
    assert header[:10] == ["sample", "outcome", "perigee_alt_km", "apogee_alt_km", "inclination_deg", "raan_deg",
                           "injection_alt_km", "injection_speed_mps", "injection_flight_angle_deg", "max_q_kpa"], header
    assert header[10:13] == ["stage1_impact_lat_deg", "stage1_impact_lon_deg", "stage1_impact_t_s"], header
    assert [int(r.split(",")[0]) for r in rows[1:]] == list(range(n))
    stats = json.loads((outs[1] / "statistics.json").read_text())
    assert stats["samples"] == n and stats["seed"] == 3, stats
    assert [i["body"] for i in stats["impacts"]] == ["stage1", "stage2"], stats["impacts"]
    orbits = sum(1 for r in rows[1:] if r.split(",")[1] == "orbit" and float(r.split(",")[2]) >= 150.0)
    assert abs(stats["orbit_probability"] - orbits / n) < 1e-15, (stats["orbit_probability"], orbits)
    r = run(ascendo, "disperse", "--dispersions", dispersions, "--samples", n, "--seed", 3, "--threads", 2, "--json")
    assert r.returncode == 0 and json.loads(r.stdout) == stats, r.stderr

    # --kml: per body the sampled impacts of samples.csv (every point, same coordinates)
    # and three ellipse polygons around the mean of statistics.json.
    kml = work / "footprints.kml"
    r = run(ascendo, "disperse", "--dispersions", dispersions, "--samples", n, "--seed", 3, "--threads", 2,
            "--kml", kml, "--no-progress")
    assert r.returncode == 0 and kml.is_file() and not kml.with_name(kml.name + ".partial").exists(), r.stderr
    ns = {"k": "http://www.opengis.net/kml/2.2"}
    folders = {f.find("k:name", ns).text.split()[0]: f for f in ET.parse(kml).getroot().iter(f"{{{ns['k']}}}Folder")}
    for imp in stats["impacts"]:
        body = imp["body"]
        f = folders[body]
        lat_c, lon_c = header.index(f"{body}_impact_lat_deg"), header.index(f"{body}_impact_lon_deg")
        want = [(float(x.split(",")[lon_c]), float(x.split(",")[lat_c])) for x in rows[1:] if x.split(",")[lat_c]]
        assert len(want) == imp["count"], (body, len(want), imp["count"])
        marks = {p.find("k:name", ns).text: p for p in f.findall("k:Placemark", ns)}
        sampled = next(p for name, p in marks.items() if "sampled" in name)
        got = [tuple(float(v) for v in c.text.split(",")[:2]) for c in sampled.iter(f"{{{ns['k']}}}coordinates")]
        assert len(got) == len(want), (body, len(got), len(want))
        for (a_lon, a_lat), (b_lon, b_lat) in zip(got, want):
            assert abs(a_lon - b_lon) < 2e-6 and abs(a_lat - b_lat) < 2e-6, (body, a_lon, b_lon, a_lat, b_lat)
        ellipses = [name for name in marks if "sigma ellipse" in name]
        assert len(ellipses) == 3, (body, ellipses)
    # An output the first process cannot write: refused before any flight, nothing written.
    r = run(ascendo, "disperse", "--dispersions", dispersions, "--samples", n, "--kml", work / "no" / "dir" / "f.kml")
    assert r.returncode == 2 and "f.kml" in r.stderr and not (work / "no").exists(), (r.returncode, r.stderr)

    # Bad input: a sigma out of range in a dispersions file.
    bad = work / "bad.toml"
    bad.write_text('[[dispersions.parameters]]\nquantity = "thrust"\nstage = 1\nsigma = 0.5\n')
    out = work / "bad_out"
    r = run(ascendo, "disperse", "--dispersions", bad, "--samples", 5, "--out", out)
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert f"{bad}: dispersions.parameters[0].sigma" in r.stderr, r.stderr
    assert not out.exists(), "bad input created the output directory"
    # A stage the vehicle does not have, and a case without dispersions.
    bad.write_text('[[dispersions.parameters]]\nquantity = "structure_mass"\nstage = 4\nsigma = 0.01\n')
    r = run(ascendo, "disperse", "--dispersions", bad, "--samples", 5, "--out", out)
    assert r.returncode == 2 and "dispersions.parameters[0].stage" in r.stderr and not out.exists(), r.stderr
    r = run(ascendo, "disperse", "--samples", 5, "--out", out)
    assert r.returncode == 2 and "dispersions.parameters" in r.stderr and not out.exists(), r.stderr
    print("disperse: threads 1 and 2 identical; KML footprints of the samples; bad input refused with status 2")
    return 0


if __name__ == "__main__":
    sys.exit(main())
