#!/usr/bin/env python3
"""`ascendo disperse` under MPI: two processes (mpiexec -n 2) write statistics.json and
samples.csv byte-identical to one process with one thread and the same seed, print the
same --json document on rank 0 alone, and stop together (non-zero status, no output
file, no hang) when the first process cannot write the output directory.

    disperse_mpi_check.py MPIEXEC ASCENDO DISPERSIONS_TOML WORKDIR
"""
import shutil
import subprocess
import sys
from pathlib import Path


def run(*args, timeout=240):
    return subprocess.run([str(a) for a in args], capture_output=True, text=True, timeout=timeout)


def main() -> int:
    mpiexec, ascendo, dispersions, work = sys.argv[1], sys.argv[2], sys.argv[3], Path(sys.argv[4])
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    common = ["disperse", "--dispersions", dispersions, "--samples", 30, "--seed", 11, "--no-progress"]
    one, two = work / "one", work / "two"
    r = run(ascendo, *common, "--threads", 1, "--out", one)
    assert r.returncode == 0, r.stderr
    r = run(mpiexec, "-n", 2, ascendo, *common, "--threads", 1, "--out", two)
    assert r.returncode == 0, r.stdout + r.stderr
    for name in ("statistics.json", "samples.csv"):
        a, b = (one / name).read_bytes(), (two / name).read_bytes()
        assert a == b, f"{name}: two MPI processes differ from one process"
    assert not list(two.glob("*.partial")), "a temporary file was left behind"
    r = run(mpiexec, "-n", 2, ascendo, *common, "--threads", 2, "--json")
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == (one / "statistics.json").read_text().strip(), "--json under MPI differs"
    # The output "directory" is a file: rank 0 cannot write it, both ranks stop.
    blocked = work / "blocked"
    blocked.write_text("not a directory\n")
    r = run(mpiexec, "-n", 2, ascendo, *common, "--out", blocked / "sub", timeout=120)
    assert r.returncode != 0, (r.returncode, r.stderr)
    assert str(blocked / "sub") in r.stderr, r.stderr
    print("disperse: 2 MPI processes identical to 1 process; an unwritable output stops every rank")
    return 0


if __name__ == "__main__":
    sys.exit(main())
