#!/usr/bin/env python3
"""Independent reference simulation of an ascendo case file.

What it implements, and from which documents
--------------------------------------------
A second implementation of ``ascendo simulate``: the 3-DOF point-mass ascent of a
multistage solid rocket with strap-on booster groups over a rotating spherical Earth
with J2 gravity, the ARDC 1959 atmosphere and a Cd(Mach) table, followed by the fall
of every spent stage and dropped booster group to impact, and of the vehicle itself
when its last burnout is on a bound path whose perigee lies below the surface
(outcome "suborbital"; "orbit" above it, "escape" for e >= 1). It is written from the
model documentation only:

- docs/model.md: constants, J2 gravity (Cartesian form), drag D = q Cd(M) A along
  -v_rel and lift L = q CL A normal to v_rel in the vertical plane, v_rel = v - w x r,
  T = ve mdot, the ECI frame equal to the Earth-fixed one at t = 0, the pitch
  program, the event definitions (max q: dq/dt = 0 falling; apogee: r-dot = 0
  falling; impact: altitude = -1 cm falling), orbital elements from h, n and e;
- docs/model-atmosphere.md: the ARDC 1959 layers in geopotential altitude with
  R = 287.04, g0 = 9.80665, gamma = 1.4, and the continuation above 105 km' by the
  US 1976 profile scaled for continuity at the join; the US 1976 profile above 86 km
  as cubic Hermite interpolation of ln P and ln rho on the knots of
  data/atmosphere/us1976_upper.csv (values and slopes);
- docs/model-staging.md: burn phases from the stages' and booster groups' timelines,
  constant mass flow per element, groups dropped at their burnout, one body per
  group with the mass of one empty case;
- /work/shared/paper/equations.md (the paper's Eq. 5-7 for gravity, the relative to
  inertial velocity relation, the orbit formulas);
- the case files (data/cases/*.toml) and the case reader's key list
  (src/io/case_file.cpp) for what each input means, and data/aero/cd_paper.csv.

It shares no code with the simulator: the force model, the atmosphere, the Cd
interpolation (SciPy's PCHIP coefficients, evaluated here), the timeline and the
events are written anew, and the integration is SciPy's DOP853 (an explicit
Runge-Kutta of order 8 with dense output of order 7) at rtol ~1e-13, restarted at
every discontinuity of thrust, mass or steering and at every kink of the force model
(the atmosphere's layer bases, where d rho/dz jumps, and the Mach numbers of the Cd
knots); the state at a kink is flown to with the integrator's own steps, not taken
from the dense output, whose larger error the restart would carry on. Events are
located by SciPy's root finder on the dense output; a maximum of
q that sits on a layer base (the paper's does, at the tropopause) is found from the
one-sided values of dq/dt there.

Points the documents left open, and how they were settled
---------------------------------------------------------
1. Direction of the lift (docs/model.md said "normal to v_rel in the vertical plane",
   not on which side, nor what happens when v_rel is vertical). The simulator's
   velocity frame (include/ascendo/dynamics/cartesian.hpp, ``velocity_frame``) was
   read for this one point: the normal is the part of the local vertical r/|r|
   perpendicular to v_rel, normalised (up for CL > 0, the paper's decreasing
   flight angle at zero bank); only when v_rel is vertical to 1e-12 is a horizontal
   fallback used, which never happens in flight (the Coriolis drift of the vertical
   rise tilts v_rel by ~0.2 degrees). docs/model.md now says so.
2. Aerodynamics of the spent stages with CL != 0 (docs said "the same curve and
   area", silent on lift). The simulator's ``fly_spent_stage`` (src/sim/simulator.cpp)
   flies them with the vehicle's aerodynamic data, lift included; docs/model.md now
   says so, and this reference does the same.
3. The frame of the pitch kick ("from the vertical towards the azimuth"): the local
   up/east/north axes at the vehicle's current position (the simulator's
   ``thrust_direction``, read for this point), not the pad's. docs/model.md now says so.
The Cd interpolant was checked black-box against ``ascendo models --table cd``
(SciPy's PchipInterpolator, Fritsch-Butland slopes with the three-point end
formula, agrees to the 9 printed digits).

Scope: atmosphere "ardc1959" only, separation offset 0, no coasts before ignition,
zero initial speed; anything else raises NotImplementedError.

Command line: ``python3 ascent_reference.py CASE.toml [--json]`` prints a summary
(or one JSON document shaped like ``ascendo simulate --json``).
"""

import bisect
import json
import math
import os
import sys
import time
import tomllib

import numpy as np
from scipy.integrate import solve_ivp
from scipy.interpolate import PchipInterpolator

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))

G0 = 9.80665            # standard gravity (Isp -> ve; ARDC hydrostatics)
GAMMA = 1.4             # ratio of specific heats of air
R_ARDC = 287.04         # J/(kg K), docs/model-atmosphere.md ("287.04, not 8314.36/28.966")
R0_GEOPOT = 6356766.0   # m, radius of the geopotential altitude scale
P0 = 101325.0
IMPACT_DEPTH_M = 0.01   # impact is declared 1 cm below the sphere


# ---------------------------------------------------------------- atmosphere

class Ardc1959:
    """ARDC 1959 layers to 105 km', then the US 1976 shape scaled for continuity."""

    BASES_KM = [0.0, 11.0, 25.0, 47.0, 53.0, 79.0, 90.0]
    GRAD_K_PER_KM = [-6.5, 0.0, 3.0, 0.0, -4.5, 0.0, 4.0]
    TOP_KM = 105.0
    TOP_GEOMETRIC_M = 700e3

    def __init__(self, us76_csv):
        self.hb = [1000.0 * h for h in self.BASES_KM]
        self.lapse = [g / 1000.0 for g in self.GRAD_K_PER_KM]
        self.tb = [288.16]
        self.pb = [P0]
        tops = self.hb[1:] + [1000.0 * self.TOP_KM]
        for k in range(len(self.hb)):
            t_top, p_top = self._layer(k, tops[k])
            self.tb.append(t_top)
            self.pb.append(p_top)
        # Geometric altitude of the 105 km' join.
        h = 1000.0 * self.TOP_KM
        self.z_join = R0_GEOPOT * h / (R0_GEOPOT - h)
        self.t_join, self.p_join = self.tb[-1], self.pb[-1]
        self.rho_join = self.p_join / (R_ARDC * self.t_join)
        # US 1976 above 86 km: knots z, ln P, ln rho and their slopes.
        z, lp, lr, dlp, dlr = [], [], [], [], []
        with open(us76_csv) as f:
            for line in f:
                if not line[0].isdigit():
                    continue
                c = [float(s) for s in line.split(",")]
                z.append(c[0]); lp.append(math.log(c[1])); lr.append(math.log(c[2]))
                dlp.append(c[3]); dlr.append(c[4])
        self.uz, self.ulp, self.ulr, self.udlp, self.udlr = z, lp, lr, dlp, dlr
        lp_j, _, lr_j, _ = self._us76_log(self.z_join)
        self.ln_fp = math.log(self.p_join) - lp_j
        self.ln_frho = math.log(self.rho_join) - lr_j
        # Held above the top: temperature and speed of sound of 700 km.
        p_top, rho_top, _, _ = self._upper(self.TOP_GEOMETRIC_M)
        self.a_top = math.sqrt(GAMMA * p_top / rho_top)

    def kinks_m(self):
        """Geometric altitudes where d rho/dz jumps: the layer bases and the join."""
        return [R0_GEOPOT * h / (R0_GEOPOT - h) for h in self.hb[1:]] + [self.z_join]

    def _layer(self, k, h):
        """Molecular-scale temperature and pressure at geopotential h in layer k."""
        tb, pb, lk, dh = self.tb[k], self.pb[k], self.lapse[k], h - self.hb[k]
        if lk == 0.0:
            return tb, pb * math.exp(-G0 * dh / (R_ARDC * tb))
        t = tb + lk * dh
        return t, pb * (tb / t) ** (G0 / (R_ARDC * lk))

    def _us76_log(self, z):
        """ln P, d ln P/dz, ln rho, d ln rho/dz of the US 1976 knots (cubic Hermite)."""
        zs = self.uz
        k = bisect.bisect_right(zs, z) - 1
        k = max(0, min(k, len(zs) - 2))
        while zs[k + 1] == zs[k]:  # the doubled knot at 100 km: take the interval above it
            k += 1
        h = zs[k + 1] - zs[k]
        s = (z - zs[k]) / h
        h00 = (1 + 2 * s) * (1 - s) ** 2
        h10 = s * (1 - s) ** 2
        h01 = s * s * (3 - 2 * s)
        h11 = s * s * (s - 1)
        d00 = 6 * s * s - 6 * s
        d10 = 3 * s * s - 4 * s + 1
        d01 = -d00
        d11 = 3 * s * s - 2 * s

        def herm(y, dy):
            v = h00 * y[k] + h10 * h * dy[k] + h01 * y[k + 1] + h11 * h * dy[k + 1]
            dv = (d00 * y[k] + d10 * h * dy[k] + d01 * y[k + 1] + d11 * h * dy[k + 1]) / h
            return v, dv

        lp, dlp = herm(self.ulp, self.udlp)
        lr, dlr = herm(self.ulr, self.udlr)
        return lp, dlp, lr, dlr

    def _upper(self, z):
        lp, dlp, lr, dlr = self._us76_log(z)
        p = math.exp(lp + self.ln_fp)
        rho = math.exp(lr + self.ln_frho)
        return p, rho, rho * dlr, dlp

    def density_sound(self, z):
        """(rho, d rho/dz, speed of sound) at geometric altitude z [m]."""
        if z < 0.0:
            z, below = 0.0, True
        else:
            below = False
        if z > self.TOP_GEOMETRIC_M:
            return 0.0, 0.0, self.a_top
        if z >= self.z_join:
            p, rho, drho, _ = self._upper(z)
            return rho, (0.0 if below else drho), math.sqrt(GAMMA * p / rho)
        h = R0_GEOPOT * z / (R0_GEOPOT + z)
        dh_dz = (R0_GEOPOT / (R0_GEOPOT + z)) ** 2
        k = bisect.bisect_right(self.hb, h) - 1
        t, p = self._layer(k, h)
        rho = p / (R_ARDC * t)
        # d ln rho/dh = d ln P/dh - d ln T/dh = -g0/(R T) - L/T
        dlnrho_dh = -G0 / (R_ARDC * t) - self.lapse[k] / t
        drho = 0.0 if below else rho * dlnrho_dh * dh_dz
        return rho, drho, math.sqrt(GAMMA * R_ARDC * t)

    def state(self, z):
        """(T_M, P, rho, a) for the black-box comparison with `ascendo models`."""
        zz = max(z, 0.0)
        if zz > self.TOP_GEOMETRIC_M:
            return float("nan"), 0.0, 0.0, self.a_top
        if zz >= self.z_join:
            p, rho, _, _ = self._upper(zz)
            return p / (rho * R_ARDC), p, rho, math.sqrt(GAMMA * p / rho)
        h = R0_GEOPOT * zz / (R0_GEOPOT + zz)
        k = bisect.bisect_right(self.hb, h) - 1
        t, p = self._layer(k, h)
        return t, p, p / (R_ARDC * t), math.sqrt(GAMMA * R_ARDC * t)


# ---------------------------------------------------------------- drag table

class CdCurve:
    """PCHIP through the table, held at the end values outside it."""

    def __init__(self, mach, cd):
        pp = PchipInterpolator(np.asarray(mach, float), np.asarray(cd, float))
        self.x = [float(v) for v in pp.x]
        self.c = [[float(pp.c[j, k]) for j in range(4)] for k in range(len(self.x) - 1)]
        self.lo, self.hi = float(cd[0]), float(cd[-1])

    def __call__(self, m):
        if m <= self.x[0]:
            return self.lo
        if m >= self.x[-1]:
            return self.hi
        k = bisect.bisect_right(self.x, m) - 1
        a, b, c, d = self.c[k]
        s = m - self.x[k]
        return ((a * s + b) * s + c) * s + d


def read_cd_csv(path):
    mach, cd = [], []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line or line[0] == "#" or not (line[0].isdigit() or line[0] in "-."):
                continue
            a, b = line.split(",")[:2]
            mach.append(float(a)); cd.append(float(b))
    return mach, cd


# ---------------------------------------------------------------- the case

class Element:
    """One burning element: a core stage or a group of identical boosters."""

    def __init__(self, name, count, prop, struct, ve, burn, stage, booster, t_on):
        self.name, self.count = name, count
        self.prop, self.struct, self.ve, self.burn = prop, struct, ve, burn
        self.stage, self.booster = stage, booster     # 1-based; booster 0 for a core stage
        self.t_on, self.t_off = t_on, t_on + burn
        self.mdot = count * prop / burn               # all motors of the element
        self.thrust = ve * self.mdot


class Case:
    def __init__(self, path):
        with open(path, "rb") as f:
            doc = tomllib.load(f)
        self.path = path
        base = os.path.dirname(os.path.abspath(path))
        self.name = doc.get("case", {}).get("name", "")
        e = doc.get("earth", {})
        self.re = e.get("radius_m", 6378140.0)
        self.mu = e.get("mu_m3ps2", 3.986004418e14)
        self.j2 = e.get("j2", 1.08263e-3)
        self.omega = e.get("omega_radps", 7.292115e-5)
        self.lat0 = math.radians(doc["site"]["latitude_deg"])
        self.lon0 = math.radians(doc["site"]["longitude_deg"])
        self.az = math.radians(doc["flight"]["azimuth_deg"])
        pp = doc.get("pitch_program", {})
        self.t_rise = pp.get("rise_duration_s", 5.0)
        self.kick = math.radians(pp.get("kick_angle_deg", 1.0))
        self.t_kick = pp.get("kick_duration_s", 10.0)
        if pp.get("initial_speed_mps", 0.0) != 0.0 or pp.get("initial_flight_angle_deg", 0.0) != 0.0:
            raise NotImplementedError("initial speed or flight angle")
        st = doc.get("staging", {})
        if st.get("separation_offset_s", 0.0) != 0.0 or any(st.get("coast_before_s", [])):
            raise NotImplementedError("separation offset or coasts")
        if doc.get("models", {}).get("atmosphere", "ardc1959") != "ardc1959" or \
                "atmosphere_fit" in doc.get("models", {}):
            raise NotImplementedError("atmosphere other than ardc1959")
        v = doc["vehicle"]
        self.payload = v["payload_kg"]
        if "diameter_m" in v:
            self.area = math.pi * v["diameter_m"] ** 2 / 4.0
        else:
            self.area = v["reference_area_m2"]
        self.cl = v.get("cl", 0.0)
        if "cd_table" in v:
            self.cd = CdCurve(*read_cd_csv(os.path.join(base, v["cd_table"])))
        elif "cd_constant" in v:
            self.cd = CdCurve([0.0, 1.0], [v["cd_constant"]] * 2)
        else:
            raise NotImplementedError("cd_fit")

        def motor(s):
            ve = s["exhaust_velocity_mps"] if "exhaust_velocity_mps" in s else s["isp_s"] * G0
            return s["propellant_kg"], s["structure_kg"], ve, s["burn_time_s"]

        self.stages = []
        t = 0.0
        for i, s in enumerate(v["stages"]):
            prop, struct, ve, burn = motor(s)
            self.stages.append(Element(s.get("name", str(i + 1)), 1, prop, struct, ve, burn, i + 1, 0, t))
            t += burn
        self.boosters = []
        for i, b in enumerate(v.get("boosters", [])):
            prop, struct, ve, burn = motor(b)
            host = self.stages[b.get("stage", 1) - 1]
            self.boosters.append(Element(b.get("name", str(i + 1)), b.get("count", 1), prop, struct, ve,
                                         burn, host.stage, i + 1, host.t_on + b.get("ignition_delay_s", 0.0)))
        self.liftoff_mass = self.payload + sum(s.prop + s.struct for s in self.stages) + \
            sum(b.count * (b.prop + b.struct) for b in self.boosters)
        sim = doc.get("simulation", {})
        self.max_coast = sim.get("max_coast_s", 20000.0)
        self.propagate = sim.get("propagate_stages", True)
        self.step = doc.get("output", {}).get("step_s", 1.0)
        self.atm = Ardc1959(os.path.join(ROOT, "data", "atmosphere", "us1976_upper.csv"))
        # Kinks of the force model, where the integration restarts: layer bases of the
        # atmosphere (geometric altitude) and interior knots of the Cd table (Mach).
        self.kinks = [("z", z) for z in self.atm.kinks_m()] + [("M", m) for m in self.cd.x[1:-1]]


def merge_times(times, tol=1e-6):
    out = []
    for t in sorted(times):
        if not out or t - out[-1] > tol:
            out.append(t)
    return out


# ---------------------------------------------------------------- dynamics

class Forces:
    """dx/dt of the ECI state (x, y, z, vx, vy, vz, m) for one flight segment."""

    def __init__(self, case, steering, thrust, mdot):
        self.c = case
        self.steering = steering  # "vertical", "kick", "turn" or None
        self.thrust, self.mdot = thrust, mdot
        self.nfev = 0

    def aero(self, x, y, z, vx, vy, vz, dz=0.0):
        c = self.c
        w = c.omega
        ux, uy, uz = vx + w * y, vy - w * x, vz   # v - w x r, w along +z
        r = math.sqrt(x * x + y * y + z * z)
        vr = math.sqrt(ux * ux + uy * uy + uz * uz)
        rho, drho, a = c.atm.density_sound(r - c.re + dz)
        return r, ux, uy, uz, vr, rho, drho, a

    def mach(self, s):
        a = self.aero(*s[:6])
        return a[4] / a[7]

    def __call__(self, t, s):
        self.nfev += 1
        c = self.c
        x, y, z, vx, vy, vz, m = s
        r, ux, uy, uz, vr, rho, _, a = self.aero(x, y, z, vx, vy, vz)
        # J2 gravity, Cartesian form (docs/model.md)
        r2 = r * r
        k = c.mu / (r2 * r)
        f = 1.5 * c.j2 * c.re * c.re / r2
        zz = z * z / r2
        gxy = -k * (1.0 + f * (1.0 - 5.0 * zz))
        gz = -k * (1.0 + f * (3.0 - 5.0 * zz))
        ax, ay, az = gxy * x, gxy * y, gz * z
        fx = fy = fz = 0.0
        # Thrust
        if self.thrust > 0.0:
            if self.steering == "vertical" or (self.steering == "turn" and vr == 0.0):
                dx, dy, dz = x / r, y / r, z / r
            elif self.steering == "kick":
                ex, ey, ez = self.local_axes(x, y, z, r)
                ck, sk = math.cos(c.kick), math.sin(c.kick)
                sa, ca = math.sin(c.az), math.cos(c.az)
                dx = ck * ez[0] + sk * (sa * ex[0] + ca * ey[0])
                dy = ck * ez[1] + sk * (sa * ex[1] + ca * ey[1])
                dz = ck * ez[2] + sk * (sa * ex[2] + ca * ey[2])
            else:
                dx, dy, dz = ux / vr, uy / vr, uz / vr
            fx, fy, fz = self.thrust * dx, self.thrust * dy, self.thrust * dz
        # Aerodynamics
        q = 0.5 * rho * vr * vr
        if vr > 0.0 and q > 0.0:
            qa = q * c.area
            d = qa * c.cd(vr / a) / vr
            fx -= d * ux; fy -= d * uy; fz -= d * uz
            if c.cl != 0.0:
                upx, upy, upz = x / r, y / r, z / r
                cosg = (upx * ux + upy * uy + upz * uz) / vr
                nx, ny, nz = upx - cosg * ux / vr, upy - cosg * uy / vr, upz - cosg * uz / vr
                nn = math.sqrt(nx * nx + ny * ny + nz * nz)
                if nn < 1e-12:
                    raise RuntimeError("lift direction undefined (vertical relative velocity)")
                lift = qa * c.cl / nn
                fx += lift * nx; fy += lift * ny; fz += lift * nz
        return [vx, vy, vz, ax + fx / m, ay + fy / m, az + fz / m, -self.mdot]

    @staticmethod
    def local_axes(x, y, z, r):
        """East, north, up unit vectors at the position (x, y, z)."""
        rh = math.hypot(x, y)
        east = (-y / rh, x / rh, 0.0)
        up = (x / r, y / r, z / r)
        north = (up[1] * east[2] - up[2] * east[1], up[2] * east[0] - up[0] * east[2],
                 up[0] * east[1] - up[1] * east[0])
        return east, north, up

    def dq_dt(self, t, s, dz=0.0):
        """d/dt of q = rho |v_rel|^2 / 2 along the flight (the atmosphere taken
        dz above the state: one side of a layer base)."""
        x, y, z, vx, vy, vz, m = s
        r, ux, uy, uz, vr, rho, drho, _ = self.aero(x, y, z, vx, vy, vz, dz)
        d = self(t, s)
        w = self.c.omega
        # d v_rel/dt = a - w x v
        arx, ary, arz = d[3] + w * vy, d[4] - w * vx, d[5]
        rdot = (x * vx + y * vy + z * vz) / r
        return 0.5 * drho * rdot * vr * vr + rho * (ux * arx + uy * ary + uz * arz)


# ---------------------------------------------------------------- description of a state

def describe(case, t, s):
    x, y, z, vx, vy, vz, m = [float(v) for v in s]
    c = case
    w = c.omega
    r = math.sqrt(x * x + y * y + z * z)
    lat = math.asin(z / r)
    lon = math.atan2(y, x) - w * t
    lon = math.atan2(math.sin(lon), math.cos(lon))
    ux, uy, uz = vx + w * y, vy - w * x, vz
    vr = math.sqrt(ux * ux + uy * uy + uz * uz)
    east, north, up = Forces.local_axes(x, y, z, r)
    vu = ux * up[0] + uy * up[1] + uz * up[2]
    ve = ux * east[0] + uy * east[1]
    vn = ux * north[0] + uy * north[1] + uz * north[2]
    vi = math.sqrt(vx * vx + vy * vy + vz * vz)
    rho, _, a = c.atm.density_sound(r - c.re)
    # great-circle angle from the pad
    dlon = lon - c.lon0
    num = math.hypot(math.cos(lat) * math.sin(dlon),
                     math.cos(c.lat0) * math.sin(lat) - math.sin(c.lat0) * math.cos(lat) * math.cos(dlon))
    den = math.sin(c.lat0) * math.sin(lat) + math.cos(c.lat0) * math.cos(lat) * math.cos(dlon)
    return {
        "t_s": t, "x_eci": [x, y, z, vx, vy, vz, m],
        "r_km": r / 1e3, "altitude_km": (r - c.re) / 1e3,
        "latitude_deg": math.degrees(lat), "longitude_deg": math.degrees(lon),
        "speed_mps": vr,
        "flight_angle_deg": math.degrees(math.atan2(math.hypot(ve, vn), vu)) if vr > 0 else 0.0,
        "azimuth_deg": math.degrees(math.atan2(ve, vn)) % 360.0 if vr > 0 else 0.0,
        "inertial_speed_mps": vi,
        "inertial_flight_angle_deg": math.degrees(math.acos(max(-1.0, min(1.0, (x * vx + y * vy + z * vz) / (r * vi))))),
        "q_pa": 0.5 * rho * vr * vr, "mach": vr / a, "mass_kg": m,
        "downrange_km": c.re / 1e3 * math.atan2(num, den),
    }


def orbit_elements(mu, re, s):
    r = np.array(s[0:3], float)
    v = np.array(s[3:6], float)
    rn, vn = np.linalg.norm(r), np.linalg.norm(v)
    h = np.cross(r, v)
    hn = np.linalg.norm(h)
    n = np.cross([0.0, 0.0, 1.0], h)
    nn = np.linalg.norm(n)
    ev = np.cross(v, h) / mu - r / rn
    e = np.linalg.norm(ev)
    a = 1.0 / (2.0 / rn - vn * vn / mu)
    inc = math.acos(h[2] / hn)
    raan = math.atan2(n[1], n[0]) % (2 * math.pi)
    argp = math.acos(max(-1.0, min(1.0, np.dot(n, ev) / (nn * e))))
    if ev[2] < 0:
        argp = 2 * math.pi - argp
    nu = math.acos(max(-1.0, min(1.0, np.dot(ev, r) / (e * rn))))
    if np.dot(r, v) < 0:
        nu = 2 * math.pi - nu
    return {"a_km": a / 1e3, "e": e, "perigee_alt_km": (a * (1 - e) - re) / 1e3,
            "apogee_alt_km": (a * (1 + e) - re) / 1e3,
            "period_min": 2 * math.pi * math.sqrt(a ** 3 / mu) / 60.0,
            "inclination_deg": math.degrees(inc), "raan_deg": math.degrees(raan),
            "arg_perigee_deg": math.degrees(argp), "true_anomaly_deg": math.degrees(nu)}


# ---------------------------------------------------------------- the flight

class Body:
    def __init__(self, name, stage=0, booster=0):
        self.name, self.stage, self.booster = name, stage, booster
        self.pieces = []   # (t0, t1, dense output)

    def state(self, t):
        """State at t from the last segment that covers it (after any drop at t)."""
        for t0, t1, sol in reversed(self.pieces):
            if t0 - 1e-9 <= t <= t1 + 1e-9:
                return sol(min(max(t, t0), t1))
        raise ValueError(f"{self.name}: t = {t} outside the flight")


class Reference:
    def __init__(self, case, rtol=1e-13, atol=None):
        self.c = case
        self.rtol = rtol
        # absolute tolerances: 1e-7 m, 1e-10 m/s, 1e-9 kg (far below rtol * |x|)
        self.atol = atol if atol is not None else [1e-7] * 3 + [1e-10] * 3 + [1e-9]
        self.bodies = [Body("vehicle")]
        self.events = []   # dicts: body, kind, stage, booster, point
        self.nfev = 0
        self.nsteps = 0

    def event(self, body, kind, t, s, stage=0, booster=0):
        self.events.append({"body": body, "kind": kind, "stage": stage, "booster": booster,
                            "at": describe(self.c, t, s)})

    def segment(self, body, forces, t0, t1, s0, stage, watch_max_q=False):
        """Flies one segment of constant thrust and steering from t0 to t1 (or to
        impact). The integration is also restarted wherever the force model has a
        kink: at the atmosphere's layer bases (d rho/dz jumps) and where the Mach
        number crosses a knot of the Cd table (d2 Cd/dM2 jumps). An explicit
        Runge-Kutta step across a kink loses its order, and its error estimate
        does not see it. Returns (t, state, hit_ground)."""
        c = self.c

        def apogee(t, s):
            return s[0] * s[3] + s[1] * s[4] + s[2] * s[5]
        apogee.direction = -1

        def impact(t, s):
            return math.sqrt(s[0] ** 2 + s[1] ** 2 + s[2] ** 2) - c.re + IMPACT_DEPTH_M
        impact.direction = -1
        impact.terminal = True

        def max_q(t, s):
            return forces.dq_dt(t, s)
        max_q.direction = -1

        def kink_event(kind, value, direction):
            if kind == "z":
                def g(t, s):
                    return math.sqrt(s[0] ** 2 + s[1] ** 2 + s[2] ** 2) - c.re - value
            else:
                def g(t, s):
                    return forces.mach(s) - value
            g.terminal = True
            g.direction = direction
            return g

        named = [("apogee", apogee), ("impact", impact)] + ([("max_q", max_q)] if watch_max_q else [])
        directions = {}  # kink -> direction of its next crossing, after a restart on it
        t, s = t0, list(s0)
        while True:
            kinks = [kink_event(kind, value, directions.get((kind, value), 0)) for kind, value in c.kinks]
            evs = [f for _, f in named] + kinks
            sol = solve_ivp(forces, (t, t1), s, method="DOP853", rtol=self.rtol, atol=self.atol,
                            dense_output=True, events=evs)
            if sol.status < 0:
                raise RuntimeError(f"{self.bodies[body].name}: {sol.message}")
            self.nfev += sol.nfev
            self.nsteps += len(sol.t) - 1
            t_start, t, s = t, float(sol.t[-1]), [float(v) for v in sol.y[:, -1]]
            kink_hit = sol.status == 1 and len(sol.t_events[1]) == 0
            if kink_hit and len(sol.t) > 2:
                # The state at a kink comes from the dense output, whose error is larger
                # than a step's; it would be carried on by the restart. Fly the last
                # step again, landing on the kink with steps of the integrator.
                t_prev, y_prev = float(sol.t[-2]), sol.y[:, -2]
                self.bodies[body].pieces.append((t_start, t_prev, sol.sol))
                last = solve_ivp(forces, (t_prev, t), y_prev, method="DOP853", rtol=self.rtol,
                                 atol=self.atol, dense_output=True)
                self.nfev += last.nfev
                self.nsteps += len(last.t) - 1
                s = [float(v) for v in last.y[:, -1]]
                self.bodies[body].pieces.append((t_prev, t, last.sol))
            else:
                self.bodies[body].pieces.append((t_start, t, sol.sol))
            found = []
            for (name, _), ts, ys in zip(named, sol.t_events, sol.y_events):
                for te, y in zip(ts, ys):
                    if name == "impact" or te > t_start:  # roots exactly at a restart are not new
                        found.append((float(te), name, y))
            for te, name, y in sorted(found, key=lambda e: e[0]):
                if name == "max_q" and self.near_max_q(body, te):
                    continue  # the same jump of dq/dt on a layer base, seen from its other side
                self.event(body, name, te, y, stage=stage)
            if sol.status == 0:
                return t, s, False
            if len(sol.t_events[1]) > 0:
                return t, s, True
            j = next(i for i in range(len(kinks)) if len(sol.t_events[len(named) + i]) > 0)
            kind, value = c.kinks[j]
            g = kinks[j]
            crossing = g.direction if g.direction != 0 else (-1 if g(t_start, sol.y[:, 0]) > 0 else 1)
            directions = {(kind, value): -crossing}
            if watch_max_q and kind == "z":
                # dq/dt jumps with d rho/dz: a maximum of q can sit on a layer base
                before = forces.dq_dt(t, s, dz=-crossing * 1e-6)
                after = forces.dq_dt(t, s, dz=crossing * 1e-6)
                if before > 0.0 > after:
                    self.events = [e for e in self.events if not (
                        e["kind"] == "max_q" and e["body"] == body and abs(e["at"]["t_s"] - t) < 1e-6)]
                    self.event(body, "max_q", t, s, stage=stage)

    def near_max_q(self, body, t):
        return any(e["kind"] == "max_q" and e["body"] == body and abs(e["at"]["t_s"] - t) < 1e-6
                   for e in self.events)

    def liftoff_state(self):
        c = self.c
        cl, sl = math.cos(c.lat0), math.sin(c.lat0)
        x, y, z = c.re * cl * math.cos(c.lon0), c.re * cl * math.sin(c.lon0), c.re * sl
        return [x, y, z, -c.omega * y, c.omega * x, 0.0, c.liftoff_mass]

    def run(self):
        c = self.c
        elements = c.stages + c.boosters
        last = c.stages[-1]
        t_end = last.t_off
        cuts = [0.0, c.t_rise, c.t_rise + c.t_kick, t_end]
        for e in elements:
            cuts += [e.t_on, e.t_off]
        cuts = [t for t in merge_times(cuts) if 0.0 <= t <= t_end + 1e-6]
        same = lambda a, b: abs(a - b) <= 1e-6

        s = self.liftoff_state()
        self.event(0, "liftoff", 0.0, s, stage=1)
        pending = []   # spent bodies: (name, stage, booster, t, state)
        for i in range(len(cuts) - 1):
            t0, t1 = cuts[i], cuts[i + 1]
            tm = 0.5 * (t0 + t1)
            burning = [e for e in elements if e.t_on < tm < e.t_off]
            thrust = sum(e.thrust for e in burning)
            mdot = sum(e.mdot for e in burning)
            stage = max(e.stage for e in burning)
            if t1 <= c.t_rise + 1e-9:
                steering = "vertical"
            elif t1 <= c.t_rise + c.t_kick + 1e-9:
                steering = "kick"
            else:
                steering = "turn"
            t, s, _ = self.segment(0, Forces(c, steering, thrust, mdot), t0, t1, s, stage, watch_max_q=True)
            s = list(map(float, s))
            if same(t1, c.t_rise) and c.t_rise > 0:
                self.event(0, "end_of_vertical_rise", t1, s, stage=stage)
            if same(t1, c.t_rise + c.t_kick) and c.t_kick > 0:
                self.event(0, "end_of_pitch_kick", t1, s, stage=stage)
            # booster groups burning out: dropped as one body of one empty case
            for b in c.boosters:
                if same(b.t_off, t1):
                    self.event(0, "burnout", t1, s, stage=b.stage, booster=b.booster)
                    self.event(0, "separation", t1, s, stage=b.stage, booster=b.booster)
                    pending.append(("booster " + b.name, 0, b.booster, t1, s[:6] + [b.struct]))
                    s[6] -= b.count * b.struct
            for st in c.stages:
                if same(st.t_off, t1):
                    self.event(0, "burnout", t1, s, stage=st.stage)
                    if st is last:
                        self.event(0, "injection", t1, s, stage=st.stage)
                    else:
                        self.event(0, "separation", t1, s, stage=st.stage)
                        pending.append(("stage " + str(st.stage), st.stage, 0, t1, s[:6] + [st.struct]))
                        s[6] -= st.struct
                        self.event(0, "ignition", t1, s, stage=st.stage + 1)
            for b in c.boosters:
                if same(b.t_on, t1) and b.t_on > 1e-6 and t1 < t_end - 1e-6:
                    self.event(0, "ignition", t1, s, stage=b.stage, booster=b.booster)
        self.injection = describe(c, t_end, s)
        self.orbit = orbit_elements(c.mu, c.re, s)
        if self.orbit["e"] >= 1.0:
            self.outcome = "escape"
        elif self.orbit["perigee_alt_km"] > 0.0:
            self.outcome = "orbit"
        else:
            # the payload falls back with the last stage, coasting to impact
            _, _, down = self.segment(0, Forces(c, None, 0.0, 0.0), t_end, t_end + c.max_coast, s, last.stage)
            self.outcome = "suborbital" if down else "max_coast"
        if c.propagate:
            for name, stage, booster, t0, s0 in pending:
                body = len(self.bodies)
                self.bodies.append(Body(name, stage, booster))
                self.segment(body, Forces(c, None, 0.0, 0.0), t0, t0 + c.max_coast, s0, stage)
        return self

    # -- results shaped like `ascendo simulate --json`
    def find(self, kind, body=0, stage=0, booster=0):
        for e in self.events:
            if e["kind"] == kind and e["body"] == body and (stage == 0 or e["stage"] == stage) \
                    and e["booster"] == booster:
                return e
        return None

    def body_of(self, stage=0, booster=0):
        for i, b in enumerate(self.bodies):
            if i > 0 and b.stage == stage and b.booster == booster:
                return i
        return -1

    def max_q_event(self):
        """The vehicle's max-q event of the largest q (None without one)."""
        qs = [e for e in self.events if e["kind"] == "max_q" and e["body"] == 0]
        return max(qs, key=lambda e: e["at"]["q_pa"]) if qs else None

    def summary(self):
        c = self.c

        def burnout(e):
            if not e:
                return None
            a = e["at"]
            return {k: a[k] for k in ("t_s", "altitude_km", "speed_mps", "inertial_speed_mps")}

        def apogee(e):
            return {k: e["at"][k] for k in ("t_s", "altitude_km")} if e else None

        def impact(e):
            return {k: e["at"][k] for k in ("t_s", "latitude_deg", "longitude_deg", "downrange_km")} if e else None

        q = self.max_q_event()
        stages = []
        for st in c.stages:
            body = self.body_of(stage=st.stage)
            ap = self.find("apogee", body, st.stage) if body > 0 else self.find("apogee", 0, st.stage)
            stages.append({"stage": st.stage, "burnout": burnout(self.find("burnout", 0, st.stage)),
                           "apogee": apogee(ap),
                           "impact": impact(self.find("impact", body) if body > 0
                                            else self.find("impact", 0, st.stage))})
        boosters = []
        for b in c.boosters:
            body = self.body_of(booster=b.booster)
            ig = b.t_on
            boosters.append({"booster": b.booster, "name": b.name, "count": b.count, "stage": b.stage,
                             "ignition_t_s": ig,
                             "burnout": burnout(self.find("burnout", 0, 0, b.booster)),
                             "apogee": apogee(self.find("apogee", body)) if body > 0 else None,
                             "impact": impact(self.find("impact", body)) if body > 0 else None})
        inj = {k: self.injection[k] for k in ("t_s", "r_km", "altitude_km", "speed_mps", "inertial_speed_mps",
                                               "flight_angle_deg", "inertial_flight_angle_deg",
                                               "latitude_deg", "longitude_deg", "mass_kg")}
        return {"case": c.name, "outcome": self.outcome, "injection": inj,
                "orbit": self.orbit if self.outcome == "orbit" else None,
                "impact": impact(self.find("impact", 0)),
                "max_q": {"t_s": q["at"]["t_s"], "q_pa": q["at"]["q_pa"], "altitude_km": q["at"]["altitude_km"],
                          "speed_mps": q["at"]["speed_mps"], "mach": q["at"]["mach"]} if q else None,
                "stages": stages, "boosters": boosters,
                "integrator": {"steps": self.nsteps, "rhs_evaluations": self.nfev}}


def simulate(path, rtol=1e-13):
    return Reference(Case(path), rtol=rtol).run()


def main(argv):
    import argparse
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("case")
    p.add_argument("--json", action="store_true")
    p.add_argument("--rtol", type=float, default=1e-13)
    a = p.parse_args(argv)
    t0 = time.perf_counter()
    ref = simulate(a.case, a.rtol)
    dt = time.perf_counter() - t0
    out = ref.summary()
    out["run_time_s"] = dt
    if a.json:
        print(json.dumps(out, indent=2))
    else:
        for e in ref.events:
            at = e["at"]
            print(f"{ref.bodies[e['body']].name:18s} {e['kind']:22s} {e['stage']} {e['booster']} "
                  f"t={at['t_s']:11.6f} h={at['altitude_km']:11.6f} V={at['speed_mps']:12.6f} "
                  f"lat={at['latitude_deg']:.7f} lon={at['longitude_deg']:.7f}")
        print(json.dumps({"injection": out["injection"], "orbit": out["orbit"]}, indent=1))
        print(f"{ref.nsteps} steps, {ref.nfev} evaluations, {dt:.2f} s")


if __name__ == "__main__":
    main(sys.argv[1:])
