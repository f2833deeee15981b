#pragma once
// The longer --help texts of the commands, kept apart from the option parsing.

namespace ascendo::cli {

/// `ascendo optimize --help`: the targets, objectives, start, free durations, limits,
/// outputs and the re-flight check.
inline constexpr const char* kOptimizeHelp =
    "Target (one of):\n"
    "  default         the case's [target] injection state at the end of the last burn: radius, speed and\n"
    "                  flight angle (inertial or Earth-relative; the embedded paper case holds its Table 3)\n"
    "  --target K=V    orbit elements at the end of the last burn, any consistent set (perigee at least 80 km);\n"
    "                  the plane (inclination_deg, raan_deg) follows from the launch azimuth unless --allow-yaw\n"
    "                  lets the thrust leave the vertical plane (needed for an inclination below the latitude)\n"
    "Objective: minimum steering, the integral of the squared angle between thrust and velocity (default);\n"
    "  --maximize payload frees the payload mass (re-solved from the simulated start until it moves by less\n"
    "  than 0.01 kg); --maximize final-mass maximises the mass at the end of the last burn.\n"
    "Start: --steer-from kick steers after the case's vertical rise and pitch kick; liftoff steers from the pad.\n"
    "Free durations: --coast-max S inserts a coast of free length before the last stage; --cutoff STAGE=S\n"
    "  and --cutoff-min S let a stage (liquid) cut off early, after at least S seconds of burn.\n"
    "Path limits: --max-q-kpa in every burn and coast; --max-q-alpha, --max-aoa-deg (--aoa-stages N: stages 1..N\n"
    "only) and --max-pitch-rate-dps in every burn. The maxima are measured on the collocation points and on the\n"
    "  CVODE re-flight; a flight beyond the usual values of a launcher (opt::UsualPathValues, docs/optimizer.md),\n"
    "  limited or not, is warned on stderr and in the JSON's \"warnings\".\n"
    "Mesh: --segments N per burn (uniform); --mesh-tol TOL splits the segments whose error exceeds TOL and\n"
    "  solves again from the interpolated solution and its multipliers (at most --mesh-max-passes times;\n"
    "  --mesh-cold: the solution alone); --guess DIR starts from a previous --csv DIR.\n"
    "Transcription: Hermite–Simpson segments (default; --transcription compressed eliminates their midpoint\n"
    "  states), or --collocation radau: Legendre–Gauss–Radau segments of --radau-points K points (default 3).\n"
    "Guess: --guess-from auto (default) flies the case's gravity turn and, where it falls back or hits the ground\n"
    "  before the end of the last burn or ends far from the target (altitude off by more than the target's, speed by a tenth),\n"
    "  interpolates the flight towards the target instead; gravity-turn and\n"
    "  interpolate force one (the JSON's guess.generator says which made it); --guess-kick-deg and --guess-rise-s\n"
    "  fly the guess's gravity turn with another kick or rise.\n"
    "Output: a summary (default) or --json on stdout; --csv DIR writes the pitch program and trajectories\n"
    "  (a verified answer only); --export-guess FILE writes the one-solve problem and its guess and stops.\n"
    "Every answer is re-flown by CVODE with the case's own models and judged against the target\n"
    "  (--reflight-tol). The smooth models come from --fits DIR (`ascendo fit`). See docs/optimizer.md.";

/// `ascendo payload-map --help`: what a point is, the warm starts and the outputs.
inline constexpr const char* kPayloadMapHelp =
    "Each point is `ascendo optimize --target circular_km=H [--target inclination_deg=I --allow-yaw] --maximize\n"
    "  payload` on the same case and options, re-flown by CVODE and judged as optimize judges it: a point that\n"
    "  does not verify keeps its status and has no payload (exit 3 after the output). Points are solved\n"
    "  inclination by inclination, altitudes increasing, each from its neighbour's primal-dual solution and\n"
    "  extrapolated payload; --cold solves each from the simulated guess instead (docs/performance.md compares).\n"
    "Output: a table (default) or --json {\"points\": [{\"altitude_km\", \"inclination_deg\", \"payload_kg\",\n"
    "  \"status\", \"iterations\", \"solve_s\", ...}]}; --csv DIR writes payload_map.csv (atomically).\n"
    "  `tools/plot/ascendo_plot.py payload-map DIR` draws payload against altitude, one curve per inclination.\n"
    "See docs/optimizer.md, \"Payload maps\".";

/// `ascendo sweep --help`: what one row is and where the files go.
inline constexpr const char* kSweepHelp =
    "One flight per azimuth, the case otherwise unchanged: a table row each, whatever its outcome, or with "
    "--json a list of simulate's documents; --csv DIR gets each flight's files prefixed by its azimuth "
    "(az045.0_...).";

/// `ascendo disperse --help`: what a sample is and what is written.
inline constexpr const char* kDisperseHelp =
    "Each sample flies the case with its [[dispersions.parameters]] drawn from a counter-based generator keyed by\n"
    "  (--seed, sample index): the results do not depend on --threads. A sample that the simulator refuses (say a\n"
    "  thrust-to-weight ratio below 1) is counted as invalid_sample. Statistics: mean, sigma and percentiles of the\n"
    "  injection elements, the probability of orbit (perigee >= --min-perigee-km), and for each dropped body the\n"
    "  impact mean, east/north covariance and 1/2/3-sigma ellipses (Mahalanobis radius k: 39.3/86.5/98.9 % of a\n"
    "  2-D normal) with the fraction inside, and the fraction on land per territory (--territories).\n"
    "--out DIR: samples.csv (one row per sample, written as they come) and statistics.json, each under a\n"
    "  temporary name until the run ends. --kml FILE: every body's sampled impacts, nominal and mean impact and\n"
    "  1/2/3-sigma ellipses as KML polygons, cut at 180 degrees. See docs/dispersions.md.";

}  // namespace ascendo::cli
