"""ascendo.disperse against `ascendo disperse`: the same case, dispersions, seed and
sample count give the statistics document to the last character and every sample's
record, whatever the number of threads; bad input raises InputError naming the file."""
from __future__ import annotations

import csv
import math

import ascendo
import pytest

from conftest import run_cli


@pytest.fixture(scope="module")
def dispersions(repo):
    return repo / "data" / "dispersions" / "paper_guajira.toml"


def test_statistics_and_samples_equal_the_command_line(cli, dispersions, tmp_path):
    n, seed = 24, 5
    r = ascendo.disperse(dispersions=dispersions, samples=n, seed=seed, threads=2)
    out = tmp_path / "cli"
    text = run_cli(cli, "disperse", "--dispersions", str(dispersions), "--samples", str(n), "--seed", str(seed),
                   "--threads", "1", "--json", "--out", str(out), "--no-progress").stdout
    assert r.json().strip() == text.strip()
    assert r.statistics["samples"] == n and 0.0 <= r.orbit_probability <= 1.0
    assert [i["body"] for i in r.impacts] == ["stage1", "stage2"]
    with open(out / "samples.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == n and list(r.samples["sample"]) == list(range(n))
    assert list(r.samples["outcome"]) == [row["outcome"] for row in rows]
    for name in rows[0]:
        if name in ("sample", "outcome"):
            continue
        col = r.samples[name]
        assert col.shape == (n,), name
        for k, row in enumerate(rows):
            if row[name] == "":
                assert math.isnan(col[k]), (name, k)
            else:
                assert math.isclose(col[k], float(row[name]), rel_tol=1e-12, abs_tol=1e-12), (name, k)


def test_threads_do_not_change_the_answer(dispersions):
    a = ascendo.disperse(dispersions=dispersions, samples=12, seed=9, threads=1)
    b = ascendo.disperse(dispersions=dispersions, samples=12, seed=9, threads=2)
    assert a.json() == b.json()


def test_bad_input_names_the_file(tmp_path):
    missing = tmp_path / "nowhere.toml"
    with pytest.raises(ascendo.InputError) as e:
        ascendo.disperse(dispersions=missing, samples=4)
    assert str(missing) in str(e.value)
    with pytest.raises(ascendo.InputError) as e:
        ascendo.disperse(samples=4)
    assert e.value.key == "dispersions.parameters"
    with pytest.raises(ascendo.InputError) as e:
        ascendo.disperse(samples=0)
    assert e.value.key == "samples"


def test_data_file_finds_the_shipped_dispersions(dispersions):
    assert ascendo.data_file("dispersions/paper_guajira.toml").read_bytes() == dispersions.read_bytes()
    with pytest.raises(ascendo.InputError) as e:
        ascendo.data_file("dispersions/no_such_file.toml")
    assert e.value.file == "dispersions/no_such_file.toml"
