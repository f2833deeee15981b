"""Figures of flights in memory, drawn by the figure tool's own functions.

The figure tool (tools/plot/ascendo_plot.py, installed in the package as
ascendo._figures) reads the CSV files of `ascendo simulate --csv`; `run(result)` gives
it the same columns from a SimulationResult instead, so every figure of the tool can
be drawn from Python without files:

    flight = ascendo.simulate()
    ascendo.plot.altitude(flight, "figures/")        # fig09_altitude_stages.png/.svg/.csv

Each function writes <name>.<format> for each format and <name>.csv (the data drawn)
into the directory, and returns the paths written. Needs matplotlib, shapely and pyshp
(tools/plot/requirements.txt).
"""
from __future__ import annotations

import os
from pathlib import Path
from typing import Iterable, Mapping, Union

import numpy as np

from . import SimulationResult, _figures

PathLike = Union[str, os.PathLike]

_EVENT_COLUMNS = ("t_s", "altitude_km", "speed_mps", "inertial_speed_mps", "flight_angle_deg", "latitude_deg",
                  "longitude_deg", "downrange_km", "q_pa", "mach", "mass_kg")


def run(result: SimulationResult) -> "_figures.Run":
    """The figure tool's Run of a flight: each body's columns by file stem (vehicle,
    stage_<k>, booster_<g>), the event list as events.csv holds it, and the summary
    (the `ascendo simulate --json` document)."""
    bodies, names = {}, {}
    for i, name in enumerate(result.bodies):
        stem = result.body_stem(i)
        cols = dict(result.trajectory(i))
        bodies[stem] = cols
        names[stem] = name
    order = sorted(bodies, key=_figures.body_order)
    events: dict[str, list] = {k: [] for k in ("body", "stage", "event", *_EVENT_COLUMNS, "booster")}
    for e in result.events:
        p = e.at
        events["body"].append(e.body)
        events["stage"].append(e.stage)
        events["event"].append(e.kind)
        events["booster"].append(e.booster)
        for column, value in zip(_EVENT_COLUMNS, (p.t_s, p.altitude_km, p.speed_mps, p.inertial_speed_mps,
                                                  p.flight_angle_deg, p.latitude_deg, p.longitude_deg,
                                                  p.downrange_km, p.dynamic_pressure_pa, p.mach, p.mass_kg)):
            events[column].append(value)
    event_arrays = {k: np.array(v, dtype=object if k in ("body", "event") else float) for k, v in events.items()}
    summary = result.json()
    return _figures.Run(float(summary["azimuth_deg"]), {s: bodies[s] for s in order}, event_arrays, summary,
                        {s: names[s] for s in order})


def _out(directory: PathLike) -> Path:
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    return d


def dynamic_pressure(result: SimulationResult, directory: PathLike, formats: Iterable[str] = ("png",)) -> list[Path]:
    """q against time with q_max marked (the paper's Fig. 5)."""
    return _figures.fig_dynamic_pressure(run(result), _out(directory), list(formats))


def altitude(result: SimulationResult, directory: PathLike, formats: Iterable[str] = ("png",)) -> list[Path]:
    """Altitude of the vehicle and of every spent body, events marked (Fig. 9)."""
    return _figures.fig_altitude(run(result), _out(directory), list(formats))


def flight_angle(result: SimulationResult, directory: PathLike, formats: Iterable[str] = ("png",)) -> list[Path]:
    """Earth-relative and inertial flight-path angle against time (Fig. 10)."""
    return _figures.fig_flight_angle(run(result), _out(directory), list(formats))


def speed(results: Mapping[float, SimulationResult], directory: PathLike,
          formats: Iterable[str] = ("png",)) -> list[Path]:
    """Inertial and Earth-relative speed for several flights, keyed by azimuth (Fig. 8)."""
    runs = {float(a): run(r) for a, r in results.items()}
    return _figures.fig_speed(runs, list(runs), _out(directory), list(formats))
