"""Errors as Python exceptions: InputError with the file, key and problem of the
library's error; solver failures as SolveError with the report."""
from __future__ import annotations

import ascendo
import pytest


def test_missing_case_file_names_it(tmp_path):
    path = tmp_path / "no_such_case.toml"
    with pytest.raises(ascendo.InputError) as info:
        ascendo.load_case(path)
    e = info.value
    assert isinstance(e, ValueError)
    assert e.file == str(path)
    assert str(path) in str(e)
    with pytest.raises(ascendo.InputError, match="no_such_case.toml"):
        ascendo.simulate(str(path))


def test_bad_value_names_file_key_and_value(repo):
    text = (repo / "data" / "cases" / "paper_guajira.toml").read_text()
    assert "azimuth_deg = 45" in text
    with pytest.raises(ascendo.InputError) as info:
        ascendo.parse_case(text.replace("azimuth_deg = 45", "azimuth_deg = 4500", 1), "edited.toml")
    e = info.value
    assert e.file == "edited.toml"
    assert e.key == "flight.azimuth_deg"
    assert "4500" in e.problem and e.value == "4500"


def test_unset_mission_field_is_refused_by_name():
    case = ascendo.default_case()
    m = case.mission.copy()
    m.site = ascendo.LaunchSite()  # NaN: unset
    with pytest.raises(ascendo.InputError) as info:
        ascendo.simulate(m)
    assert info.value.key == "site.latitude_deg"


def test_unknown_option_is_an_input_error():
    with pytest.raises(ascendo.InputError) as info:
        ascendo.simulate(rtool=1e-9)
    assert info.value.key == "rtool"
    with pytest.raises(ascendo.InputError) as info:
        ascendo.simulate(integrator="euler")
    assert info.value.key == "integrator" and "euler" in info.value.problem


def test_unknown_orbit_element():
    with pytest.raises(ascendo.InputError) as info:
        ascendo.optimize(target={"perigee_mi": 200})
    assert info.value.key == "target perigee_mi"


def test_solver_failure_is_its_own_type():
    # Two Ipopt iterations cannot converge from the gravity-turn guess.
    with pytest.raises(ascendo.SolveError) as info:
        ascendo.optimize(max_iterations=2)
    assert not isinstance(info.value, ascendo.InputError)
    rep = info.value.report
    assert not rep.converged and rep.status != "solved"
    assert rep.iterations == 2
    # Without the check the same report comes back.
    assert ascendo.optimize(max_iterations=2, check=False).status == rep.status
