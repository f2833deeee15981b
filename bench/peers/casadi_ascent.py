#!/usr/bin/env python3
"""An ascendo ascent problem (the paper's injection state, or any exported one)
written independently in CasADi.

Same transcription as ascendo's optimiser (docs/optimizer.md): Cartesian ECI state
(r, v, m), thrust direction u with |u|^2 = 1, no-yaw (unless yaw is allowed) and
downrange-thrust path constraints at every node and midpoint, Hermite-Simpson
collocation in separated form on a uniform mesh per burn phase, fixed burn durations
linked with the mass dropped between phases (stages and strap-on boosters), the start
after the kick or on the pad (the lift-off reference speed), the injection radius /
inertial speed / inertial flight angle or the rows of the requested orbital elements
(opt/orbit_target.hpp), cost  w ∫ eps^2 dt  by the Simpson rule minus 0.01 per kg of a
free payload, canonical scaling of variables, constraint rows and objective, and the
same Ipopt options.

The smooth models are the clamped cubic B-splines of data/fits/*.json on the same
clamped knot vectors with the same coefficients, so the model is identical, with the
tangent-line continuation of ascendo::CubicBSpline outside the fitted range. Three
forms of the same expressions (--graph, --expand, --codegen): CasADi's own B-spline
node (casadi.Function.bspline) in an MX graph; the splines in local power form inside
SX functions of one point, mapped over the points in an MX graph; that graph expanded
into one SX graph; and any of the SX forms as generated, compiled C code.

Input: the JSON written by `ascendo optimize --export-guess FILE` (spec in SI units
and the simulated guess samples). Output: one JSON document on stdout with build and
solve times, iterations, objective and the injection state.
"""

import argparse
import hashlib
import json
import math
import os
import subprocess
import sys
import time

import casadi as ca
import numpy as np


# ---------------------------------------------------------------- smooth models

def load_spline(node):
    """(breakpoints, coefficients) of one spline of an ascendo-fit/1 file."""
    b = [float(v) for v in node["breakpoints"]]
    c = [float(v) for v in node["coefficients"]]
    if node.get("degree", 3) != 3 or len(c) != len(b) + 2:
        raise ValueError("expected a clamped cubic B-spline with breakpoints + 2 coefficients")
    return b, c


class Spline:
    """Clamped cubic B-spline s(x) with tangent-line continuation outside [b0, bm]."""

    def __init__(self, name, breaks, coef):
        knots = [breaks[0]] * 3 + list(breaks) + [breaks[-1]] * 3
        self.f = ca.Function.bspline(name, [knots], coef, [3], 1, {})
        self.lo, self.hi = breaks[0], breaks[-1]
        self.c0, self.cn = coef[0], coef[-1]
        self.slope_lo = 3.0 * (coef[1] - coef[0]) / (breaks[1] - breaks[0])
        self.slope_hi = 3.0 * (coef[-1] - coef[-2]) / (breaks[-1] - breaks[-2])

    def __call__(self, x):
        inside = self.f(ca.fmin(ca.fmax(x, self.lo), self.hi))
        below = self.c0 + self.slope_lo * (x - self.lo)
        above = self.cn + self.slope_hi * (x - self.hi)
        return ca.if_else(x < self.lo, below, ca.if_else(x > self.hi, above, inside))


class PowerFormSpline:
    """The same spline as an SX expression: the span's cubic in local power form
    a0 + a1 t + a2 t^2 + a3 t^3, t = x - b_k (ascendo::CubicBSpline::in_span), the span
    chosen by step functions of x (their derivatives are zero, so the AD sees only the
    local cubic), tangent lines outside [b0, bm].

    CasADi's B-spline node has no SX form; this is the SX equivalent. The selection
    costs O(number of spans) operations per evaluation, shared by splines on the same
    breakpoints (`steps`)."""

    def __init__(self, name, breaks, coef):
        ref = Spline(name, breaks, coef)
        self.b = np.asarray(breaks)
        self.lo, self.hi = ref.lo, ref.hi
        self.c0, self.cn, self.slope_lo, self.slope_hi = ref.c0, ref.cn, ref.slope_lo, ref.slope_hi
        # Power form of each span from four samples of CasADi's B-spline (exact for a cubic).
        m = len(breaks) - 1
        self.a = np.zeros((m, 4))
        s = np.array([0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0])
        Vinv = np.linalg.inv(np.vander(s, 4, increasing=True))
        for k in range(m):
            h = breaks[k + 1] - breaks[k]
            y = np.array([float(ref.f(breaks[k] + si * h)) for si in s])
            self.a[k] = (Vinv @ y) / np.array([1.0, h, h * h, h ** 3])

    def steps(self, x):
        return [x >= bk for bk in self.b[1:-1]]

    def __call__(self, x, steps=None):
        ge = self.steps(x) if steps is None else steps
        sel = lambda v: v[0] + sum(g * (v[k + 1] - v[k]) for k, g in enumerate(ge))
        a = [sel(self.a[:, j]) for j in range(4)]
        t = x - sel(self.b[:-1])
        inside = ((a[3] * t + a[2]) * t + a[1]) * t + a[0]
        below = self.c0 + self.slope_lo * (x - self.lo)
        above = self.cn + self.slope_hi * (x - self.hi)
        return ca.if_else(x < self.lo, below, ca.if_else(x > self.hi, above, inside))


def load_models(fits_dir, atmosphere_file, cd_file, graph="mx"):
    def path(p):
        return p if os.path.isabs(p) or os.path.exists(p) else os.path.join(fits_dir, os.path.basename(p))

    atm = json.load(open(path(atmosphere_file)))["model"]
    cd = json.load(open(path(cd_file)))["model"]["cd"]
    S = Spline if graph == "mx" else PowerFormSpline
    out = {
        "graph": graph,
        "log_density": S("log_density", *load_spline(atm["log_density"])),
        "speed_of_sound": S("speed_of_sound", *load_spline(atm["speed_of_sound"])),
        "cd": S("cd", *load_spline(cd)),
    }
    if graph == "sx" and not np.array_equal(out["log_density"].b, out["speed_of_sound"].b):
        raise ValueError("the atmosphere splines do not share their breakpoints")
    return out


# ---------------------------------------------------------------- physics

def relative_velocity(w, r, v):
    return ca.vertcat(v[0] + w * r[1], v[1] - w * r[0], v[2])


def gravity(e, r):
    r2 = ca.dot(r, r)
    rn = ca.sqrt(r2)
    mu_r3 = e["mu_m3ps2"] / (r2 * rn)
    z2_r2 = r[2] * r[2] / r2
    k = 1.5 * e["j2"] * e["radius_m"] ** 2 / r2
    fxy = -mu_r3 * (1.0 + k * (1.0 - 5.0 * z2_r2))
    fz = -mu_r3 * (1.0 + k * (3.0 - 5.0 * z2_r2))
    return ca.vertcat(fxy * r[0], fxy * r[1], fz * r[2])


def angle_squared(u, w):
    """eps^2, eps the angle between u and w; the series of atan(t)^2 for small t^2."""
    s = ca.sumsqr(ca.cross(u, w))
    c = ca.dot(u, w)
    t2 = s / (c * c)
    series = t2 * (1.0 + t2 * (-2.0 / 3.0 + t2 * (23.0 / 45.0)))
    e = ca.atan2(ca.sqrt(s), c)
    return ca.if_else(ca.logic_and(c > 0.0, t2 < 1e-6), series, e * e)


def dynamics_function(e, models, area, thrust, mdot, name):
    Sym = ca.MX if models["graph"] == "mx" else ca.SX
    x = Sym.sym("x", 7)
    u = Sym.sym("u", 3)
    r, v, m = x[0:3], x[3:6], x[6]
    vrel = relative_velocity(e["omega_radps"], r, v)
    # aero_state: speed 0 on the pad (v_rel = 0) without differentiating sqrt there;
    # the drag, 0.5 rho |v_rel| cd A v_rel, and its derivatives are 0 at rest.
    v2 = ca.dot(vrel, vrel)
    moving = v2 > 0.0
    speed = ca.if_else(moving, ca.sqrt(ca.if_else(moving, v2, 1.0)), 0.0)
    alt = ca.sqrt(ca.dot(r, r)) - e["radius_m"]
    if models["graph"] == "mx":
        rho = ca.exp(models["log_density"](alt))
        mach = speed / models["speed_of_sound"](alt)
    else:
        steps = models["log_density"].steps(alt)  # one span search for both
        rho = ca.exp(models["log_density"](alt, steps))
        mach = speed / models["speed_of_sound"](alt, steps)
    k_drag = 0.5 * rho * speed * models["cd"](mach) * area
    force = (thrust / ca.sqrt(ca.dot(u, u))) * u - k_drag * vrel
    dx = ca.vertcat(v, gravity(e, r) + force / m, -mdot)
    return ca.Function(name, [x, u], [dx])


def path_function(e, az, v_ref, allow_yaw):
    """(|u|^2 - 1, [no-yaw,] downrange, eps^2) at one point. From lift-off (v_ref > 0)
    eps is measured from v_rel + v_ref r_hat and the no-yaw plane is that of r and
    v_rel + v_ref h_A (docs/optimizer.md, "Steering from lift-off")."""
    x = ca.SX.sym("x", 7)
    u = ca.SX.sym("u", 3)
    r, v = x[0:3], x[3:6]
    vrel = relative_velocity(e["omega_radps"], r, v)
    # h_A, the launch azimuth's horizontal direction (east = z x r, north = r x east).
    east = ca.vertcat(-r[1], r[0], 0.0)
    north = ca.cross(r, east)
    hA = math.sin(az) * east / ca.norm_2(east) + math.cos(az) * north / ca.norm_2(north)
    rows = [ca.dot(u, u) - 1.0]
    if not allow_yaw:
        n = ca.cross(r, vrel + v_ref * hA)
        rows.append(ca.dot(u, n) / ca.sqrt(ca.dot(n, n)))
    rows.append(ca.dot(u, hA))
    w = vrel + (v_ref / ca.norm_2(r)) * r if v_ref != 0.0 else vrel
    rows.append(angle_squared(u, w))
    return ca.Function("path", [x, u], [ca.vertcat(*rows)])


def orbit_rows(e, elements, rf, vf):
    """OrbitTargetFunctions (opt/orbit_target.hpp): the rows of the requested elements,
    written without atan2/acos, each as (expression, lower, upper, scale)."""
    mu, Re = e["mu_m3ps2"], e["radius_m"]
    V = math.sqrt(mu / Re)
    rn = ca.norm_2(rf)
    v2 = ca.dot(vf, vf)
    h = ca.cross(rf, vf)
    h2 = ca.dot(h, h)
    hn = ca.sqrt(h2)
    ev = ca.cross(vf, h) / mu - rf / rn
    energy = 0.5 * v2 - mu / rn
    out = []
    el = elements
    if "circular_altitude_m" in el:
        rc = Re + el["circular_altitude_m"]
        out += [(rn - rc, 0.0, 0.0, Re), (ca.dot(rf, vf) / rn, 0.0, 0.0, V), (v2 * rn / mu - 1.0, 0.0, 0.0, 1.0)]
    if "semi_major_axis_m" in el:
        out.append((energy + mu / (2.0 * el["semi_major_axis_m"]), 0.0, 0.0, V * V))
    if "eccentricity" in el:
        out.append((ca.dot(ev, ev) - el["eccentricity"] ** 2, 0.0, 0.0, 1.0))
    p = h2 / mu
    if "perigee_altitude_m" in el and "apogee_altitude_m" in el:
        rp, ra = Re + el["perigee_altitude_m"], Re + el["apogee_altitude_m"]
        out += [(energy + mu / (rp + ra), 0.0, 0.0, V * V), (p - 2.0 * rp * ra / (rp + ra), 0.0, 0.0, Re)]
    elif "perigee_altitude_m" in el or "apogee_altitude_m" in el:
        ecc = ca.sqrt(ca.dot(ev, ev) + 1e-16)
        if "perigee_altitude_m" in el:
            rp = Re + el["perigee_altitude_m"]
            out += [(p - rp * (1.0 + ecc), 0.0, 0.0, Re), (p - rp, 0.0, ca.inf, Re)]
        else:
            ra = Re + el["apogee_altitude_m"]
            out += [(p - ra * (1.0 - ecc), 0.0, 0.0, Re), (ra - p, 0.0, ca.inf, Re)]
    if "inclination_deg" in el:
        out.append((h[2] / hn - math.cos(math.radians(el["inclination_deg"])), 0.0, 0.0, 1.0))
    n = ca.vertcat(-h[1] / hn, h[0] / hn, 0.0)
    if "raan_deg" in el:
        O = math.radians(el["raan_deg"])
        out += [(n[0] * math.sin(O) - n[1] * math.cos(O), 0.0, 0.0, 1.0),
                (n[0] * math.cos(O) + n[1] * math.sin(O), 0.0, ca.inf, 1.0)]
    if "arg_perigee_deg" in el:
        w = math.radians(el["arg_perigee_deg"])
        q = ca.cross(h / hn, n)
        en, eq = ca.dot(ev, n), ca.dot(ev, q)
        out += [(eq * math.cos(w) - en * math.sin(w), 0.0, 0.0, 1.0),
                (en * math.cos(w) + eq * math.sin(w), 0.0, ca.inf, 1.0)]
    return out


# ---------------------------------------------------------------- transcription

def interpolate_guess(g, t0, D, points):
    """Problem::set_phase_guess: linear interpolation of the samples onto the mesh."""
    ts = np.asarray(g["time_s"])
    X = np.asarray(g["state"])
    U = np.asarray(g["control"])
    out = []
    k = 0
    n = len(ts)
    for j in range(points):
        t = t0 + (j / (points - 1)) * D
        while k + 1 < n and ts[k + 1] < t:
            k += 1
        if n == 1 or t <= ts[0]:
            x, u = X[0], U[0]
        elif k + 1 >= n:
            x, u = X[-1], U[-1]
        else:
            span = ts[k + 1] - ts[k]
            a = min(max((t - ts[k]) / span, 0.0), 1.0) if span > 0 else 0.0
            x, u = (1 - a) * X[k] + a * X[k + 1], (1 - a) * U[k] + a * U[k + 1]
        out.append(np.concatenate([x, u]))
    return out


def build(problem, models):
    e = problem["earth"]
    L = e["radius_m"]
    V = math.sqrt(e["mu_m3ps2"] / L)
    Tu = L / V
    start = problem["start_state"]
    M = start[6]
    payload = problem["payload_kg"]
    burns = problem["burns"]
    az = math.radians(problem["launch_azimuth_deg"])
    allow_yaw = bool(problem["allow_yaw"])
    path = path_function(e, az, problem["liftoff_reference_speed_mps"], allow_yaw)

    lbz, ubz, sz, z0 = [], [], [], []

    def add(lo, hi, s, g):
        i = len(lbz)
        lbz.extend(lo), ubz.extend(hi), sz.extend(s), z0.extend(g)
        return i

    obj = problem["objective"]
    i_payload = add([obj["payload_lower_kg"]], [obj["payload_upper_kg"]], [max(payload, 1.0)], [payload])
    xs = [L, L, L, V, V, V, M]
    phases = []
    t0 = problem["start_time_s"]
    for k, b in enumerate(burns):
        N = b["segments"]
        P = 2 * N + 1
        D = b["duration_s"]
        i_t = add([t0, D], [t0, D], [Tu, Tu], [t0, D])
        lo = [-2 * L] * 3 + [-2 * V] * 3 + [1.0] + [-1.5] * 3
        hi = [2 * L] * 3 + [2 * V] * 3 + [2 * M] + [1.5] * 3
        gpts = interpolate_guess(problem["guess"][k], t0, D, P)
        i_p = add(lo * P, hi * P, (xs + [1.0] * 3) * P, list(np.concatenate(gpts)))
        phases.append({"N": N, "P": P, "t": i_t, "p": i_p, "D": D})
        t0 += D
    # Fixed initial position and velocity.
    first = phases[0]["p"]
    for i in range(6):
        lbz[first + i] = ubz[first + i] = z0[first + i] = start[i]

    n = len(lbz)
    sz = np.asarray(sz)
    zbar = ca.MX.sym("z", n)
    z = zbar * ca.DM(sz)

    g, lbg, ubg, sg = [], [], [], []

    def con(expr, lo, hi, s):
        g.append(expr / ca.DM(s))
        lbg.extend(lo), ubg.extend(hi), sg.extend(s)

    cost = 0
    for k, ph in enumerate(phases):
        b = burns[k]
        f = dynamics_function(e, models, problem["reference_area_m2"], b["thrust_N"], b["mass_flow_kgps"],
                              "f%d" % k)
        N, P = ph["N"], ph["P"]
        D = z[ph["t"] + 1]
        W = ca.reshape(z[ph["p"]:ph["p"] + 10 * P], 10, P)  # column j: (x_j, u_j)
        X, U = W[0:7, :], W[7:10, :]
        F = D * f.map(P)(X, U)
        xk, xm, x1 = X[:, 0:2 * N:2], X[:, 1:2 * N:2], X[:, 2:2 * N + 1:2]
        Fk, Fm, F1 = F[:, 0:2 * N:2], F[:, 1:2 * N:2], F[:, 2:2 * N + 1:2]
        herm = xm - (xk + x1) / 2 - (Fk - F1) / (8.0 * N)
        simp = x1 - xk - (Fk + 4 * Fm + F1) / (6.0 * N)
        con(ca.vec(ca.vertcat(herm, simp)), [0.0] * 14 * N, [0.0] * 14 * N, xs * 2 * N)
        G = path.map(P)(X, U)
        con(G[0, :].T, [0.0] * P, [0.0] * P, [1.0] * P)
        if not allow_yaw:
            con(G[1, :].T, [0.0] * P, [0.0] * P, [1.0] * P)
        con(G[-2, :].T, [0.0] * P, [ca.inf] * P, [1.0] * P)
        w = np.array([2.0 if j % 2 == 0 else 4.0 for j in range(P)]) / (6.0 * N)
        w[0] = w[-1] = 1.0 / (6.0 * N)
        cost = cost + obj["steering_weight"] * D * ca.mtimes(G[-1, :], ca.DM(w))
        if k > 0:
            a = phases[k - 1]
            xa = z[a["p"] + 10 * (a["P"] - 1):a["p"] + 10 * (a["P"] - 1) + 7]
            xb = z[ph["p"]:ph["p"] + 7]
            jump = ca.DM([0.0] * 6 + [-burns[k - 1]["dropped_kg"]])
            link = ca.vertcat(xb - xa - jump, z[ph["t"]] - z[a["t"]] - z[a["t"] + 1])
            con(link, [0.0] * 8, [0.0] * 8, xs + [Tu])
    con(z[first + 6] - z[i_payload] - (M - payload), [0.0], [0.0], [M])
    last = phases[-1]
    xf = z[last["p"] + 10 * (last["P"] - 1):last["p"] + 10 * (last["P"] - 1) + 6]
    tg = problem["target"]
    rf, vf = xf[0:3], xf[3:6]
    if tg["kind"] == "injection":
        if tg["frame"] != "inertial":
            raise ValueError("only the inertial injection frame is implemented")
        inj = ca.vertcat(ca.norm_2(rf) - tg["radius_m"], ca.norm_2(vf) - tg["speed_mps"],
                         ca.atan2(ca.norm_2(ca.cross(rf, vf)), ca.dot(rf, vf)) -
                         math.radians(tg["flight_angle_deg"]))
        con(inj, [0.0] * 3, [0.0] * 3, [L, V, 1.0])
    elif tg["kind"] == "orbit":
        rows = orbit_rows(e, tg["elements"], rf, vf)
        con(ca.vertcat(*[r[0] for r in rows]), [r[1] for r in rows], [r[2] for r in rows], [r[3] for r in rows])
    else:
        raise ValueError("unknown target kind '%s'" % tg["kind"])
    # A maximum payload: minus mass_cost_per_kg per kilogram of the free payload.
    cost = cost - obj["mass_cost_per_kg"] * z[i_payload]
    obj_scale = Tu * 1e-3
    nlp = {"x": zbar, "f": cost / obj_scale, "g": ca.vertcat(*g)}
    return {
        "nlp": nlp, "lbx": np.asarray(lbz) / sz, "ubx": np.asarray(ubz) / sz,
        "x0": np.asarray(z0) / sz, "lbg": lbg, "ubg": ubg, "scale": sz,
        "obj_scale": obj_scale, "phases": phases, "n": n, "m": len(lbg), "i_payload": i_payload,
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("problem", help="JSON from `ascendo optimize --export-guess FILE`")
    ap.add_argument("--fits", default="data/fits", help="directory of the fit files")
    ap.add_argument("--timing", action="store_true", help="Ipopt print_timing_statistics")
    ap.add_argument("--print-level", type=int, default=0)
    ap.add_argument("--graph", choices=["mx", "sx"], default="mx",
                    help="mx: CasADi's B-spline node in an MX graph (default); sx: the same "
                         "splines in power form inside SX point functions (the NLP stays MX)")
    ap.add_argument("--jit", action="store_true",
                    help="generate C code for the NLP functions and compile it (gcc -O2) "
                         "before solving (counted in the build time)")
    ap.add_argument("--codegen", metavar="DIR",
                    help="generate C code for the NLP functions, compile it once (gcc -O2) "
                         "into DIR and solve with the compiled library; a library for the same "
                         "problem and form is reused (the compile time is reported when it "
                         "happens, not as build time)")
    ap.add_argument("--expand", action="store_true",
                    help="nlpsol expand: the whole NLP as one SX graph (only with --graph sx)")
    args = ap.parse_args()
    problem = json.load(open(args.problem))
    if problem.get("format") != "ascendo-ascent-problem/2":
        raise SystemExit("%s: expected format ascendo-ascent-problem/2 (ascendo optimize --export-guess), got %r"
                         % (args.problem, problem.get("format")))
    so = problem["solver"]

    t_build0 = time.perf_counter()
    c_build0 = time.process_time()
    models = load_models(args.fits, problem["models"]["atmosphere"], problem["models"]["cd"],
                         args.graph)
    b = build(problem, models)
    ipopt = {
        "tol": so["tol"], "constr_viol_tol": so["constr_viol_tol"], "max_iter": so["max_iter"],
        "max_cpu_time": so["max_cpu_time"], "linear_solver": so["linear_solver"],
        "mu_strategy": so["mu_strategy"], "print_level": args.print_level, "sb": "yes",
    }
    if so["hessian"] == "lbfgs":
        ipopt["hessian_approximation"] = "limited-memory"
        ipopt["limited_memory_max_history"] = so["limited_memory_max_history"]
    if args.timing:
        ipopt["print_timing_statistics"] = "yes"
    if args.expand and args.graph != "sx":
        raise SystemExit("--expand needs --graph sx (CasADi's B-spline node has no SX form)")
    opts = {"ipopt": ipopt, "print_time": False, "expand": args.expand}
    compile_wall = None
    if args.jit:
        opts.update({"jit": True, "compiler": "shell",
                     "jit_options": {"flags": ["-O2"], "verbose": False}})
    if args.codegen:
        key = hashlib.sha1((open(args.problem).read() + args.graph + str(args.expand) +
                            ca.__version__).encode()).hexdigest()[:12]
        os.makedirs(args.codegen, exist_ok=True)
        name = "ascent_nlp_%s" % key
        lib = os.path.abspath(os.path.join(args.codegen, name + ".so"))
        if not os.path.exists(lib):
            c0w = time.perf_counter()
            gen = ca.nlpsol("ascent", "ipopt", b["nlp"], opts)
            here = os.getcwd()
            os.chdir(args.codegen)
            try:
                gen.generate_dependencies(name + ".c")
                subprocess.run(["gcc", "-O2", "-fPIC", "-shared", name + ".c", "-o", name + ".tmp.so"],
                               check=True)
                os.replace(name + ".tmp.so", name + ".so")
            finally:
                os.chdir(here)
            compile_wall = time.perf_counter() - c0w
            t_build0 = time.perf_counter()
            c_build0 = time.process_time()
        del opts["expand"]
        solver = ca.nlpsol("ascent", "ipopt", lib, opts)
    else:
        solver = ca.nlpsol("ascent", "ipopt", b["nlp"], opts)
    build_wall = time.perf_counter() - t_build0
    build_cpu = time.process_time() - c_build0

    t0 = time.perf_counter()
    c0 = time.process_time()
    sol = solver(x0=b["x0"], lbx=b["lbx"], ubx=b["ubx"], lbg=b["lbg"], ubg=b["ubg"])
    solve_wall = time.perf_counter() - t0
    solve_cpu = time.process_time() - c0
    st = solver.stats()

    zbar = np.asarray(sol["x"]).ravel()
    z = zbar * b["scale"]
    g = np.asarray(sol["g"]).ravel()
    viol = float(np.max(np.maximum(np.asarray(b["lbg"]) - g, g - np.asarray(b["ubg"]))))
    last = b["phases"][-1]
    xf = z[last["p"] + 10 * (last["P"] - 1):last["p"] + 10 * (last["P"] - 1) + 7]
    r, v = xf[0:3], xf[3:6]
    callbacks = {k[len("t_wall_"):]: st[k] for k in st
                 if k.startswith("t_wall_nlp_") and st["n_call_" + k[len("t_wall_"):]] > 0}
    out = {
        "solver": "casadi " + ca.__version__ + " + bundled ipopt",
        "status": st["return_status"],
        "success": bool(st["success"]),
        "iterations": int(st["iter_count"]),
        "objective": float(sol["f"]) * b["obj_scale"],
        "max_constraint_violation": viol,
        "payload_kg": float(z[b["i_payload"]]),
        "variables": b["n"], "constraints": b["m"],
        "build_wall_s": build_wall, "build_cpu_s": build_cpu,
        "solve_wall_s": solve_wall, "solve_cpu_s": solve_cpu,
        "graph": args.graph + ("+expand" if args.expand else "") + ("+jit" if args.jit else "") +
                 ("+codegen" if args.codegen else ""),
        "codegen_compile_wall_s": compile_wall,
        "callback_wall_s": callbacks,
        "injection": {
            "r_km": float(np.linalg.norm(r)) / 1e3,
            "inertial_speed_mps": float(np.linalg.norm(v)),
            "inertial_flight_angle_deg": math.degrees(
                math.atan2(np.linalg.norm(np.cross(r, v)), float(np.dot(r, v)))),
            "mass_kg": float(xf[6]),
        },
    }
    json.dump(out, sys.stdout, indent=2)
    sys.stdout.write("\n")
    return 0 if out["success"] else 1


if __name__ == "__main__":
    sys.exit(main())
