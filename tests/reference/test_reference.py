"""ascendo simulate against the independent reference simulation (ascent_reference.py).

Run by ctest (tests/reference/tests.cmake) with ASCENDO set to the ascendo executable
and ASCENDO_REFERENCE_WORKDIR to a scratch directory in the build tree. The bounds
and the measured figures are in docs/testing.md, "Independent reference simulation".
"""

import os
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, HERE)
import ascent_reference as ref  # noqa: E402
import compare_with_ascendo as cmp  # noqa: E402

ASCENDO = os.environ.get("ASCENDO", os.path.join(ROOT, "build", "bin", "ascendo"))
WORKDIR = os.environ.get("ASCENDO_REFERENCE_WORKDIR", "/tmp/ascendo-reference")

CASES = {
    "paper": os.path.join(ROOT, "data", "cases", "paper_guajira.toml"),
    "boosters": os.path.join(ROOT, "data", "cases", "boosters_andoya.toml"),
    "lift": os.path.join(HERE, "cases", "lift_guajira.toml"),
    # 500 kg on the paper's vehicle: the payload falls back with the last stage
    "suborbital": os.path.join(ROOT, "tests", "data", "cases", "suborbital_payload.toml"),
}

# Both converged (ascendo at cmp.TIGHT, the reference at rtol 1e-13): the issue's
# requirement, 1e-8 relative, in every group of every case.
TIGHT_BOUND = 1e-8

# ascendo at the case's own (default) tolerances, rtol 1e-9 with atol 1 mm, 1 um/s,
# 10 mg, against the converged reference: the default tolerance's error, measured in
# the four cases (docs/testing.md) and bounded here at about twice the worst case.
DEFAULT_BOUNDS = {
    "injection": 2e-6,
    "orbit": 3e-5,
    "max_q": 1e-6,
    "staging events": 2e-5,
    "spent-body events": 1e-5,
    "samples": 2e-4,
    "outcome": 1e-5,
}


def groups(name):
    """The groups compared in a case: no orbit where the flight has none."""
    return set(DEFAULT_BOUNDS) - ({"orbit"} if name == "suborbital" else set())

_references = {}


def reference(name):
    if name not in _references:
        _references[name] = ref.Reference(ref.Case(CASES[name]), rtol=cmp.REFERENCE_RTOL).run()
    return _references[name]


def report(d):
    return "\n".join(f"  {g}: {v:.3e} at {what} (ascendo {a!r}, reference {b!r})"
                     for g, (v, what, a, b) in d.worst.items())


@pytest.mark.parametrize("name", list(CASES))
def test_converged_runs_agree_to_1e_8(name):
    result, csvdir, _ = cmp.run_ascendo(ASCENDO, CASES[name], WORKDIR, tight=True)
    d = cmp.compare(result, csvdir, reference(name))
    assert set(d.worst) == groups(name), report(d)
    assert d.max() <= TIGHT_BOUND, f"{name} at tight tolerances:\n{report(d)}"


@pytest.mark.parametrize("name", list(CASES))
def test_default_tolerance_within_its_documented_error(name):
    result, csvdir, _ = cmp.run_ascendo(ASCENDO, CASES[name], WORKDIR, tight=False)
    d = cmp.compare(result, csvdir, reference(name))
    failed = {g: v for g, (v, *_) in d.worst.items() if not v <= DEFAULT_BOUNDS[g]}
    assert not failed, f"{name} at the default tolerance:\n{report(d)}"


def test_a_1e_4_change_of_j2_is_seen():
    """The comparison's power: J2 off by one part in 10^4 (0.01 %) moves the flight
    by far more than the tight bound."""
    case = ref.Case(CASES["paper"])
    case.j2 *= 1.0 + 1e-4
    wrong = ref.Reference(case, rtol=cmp.REFERENCE_RTOL).run()
    result, csvdir, _ = cmp.run_ascendo(ASCENDO, CASES["paper"], WORKDIR, tight=True)
    d = cmp.compare(result, csvdir, wrong)
    assert d.max() > 10 * TIGHT_BOUND, report(d)
