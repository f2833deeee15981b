// The numerical studies behind docs/reproduction.md, printed as Markdown tables:
//   1. integrator tolerance study (CVODE Adams, BDF, IDA);
//   2. the paper's "small nonzero V and theta" start: sensitivity of the outcome;
//   3. second unknowns that could bring the injection flight angle to Table 3's
//      90.94 deg, each with the kick angle recalibrated to Table 3's radius;
//   4. the azimuth sweep, Earth-relative and inertial speeds side by side.
//   5. the tables against the smooth Ceres fits, flown by the same simulator.
// Usage: reproduction_studies [tolerance|start|second|sweep|fits|all]
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "ascendo/core/angles.hpp"
#include "ascendo/io/case_file.hpp"
#include "ascendo/sim/calibration.hpp"
#include "ascendo/sim/simulator.hpp"

using namespace ascendo;

namespace {

constexpr double kTable3Radius_m = 6649.7e3;

void tolerance_study(const CaseFile& base) {
  std::printf("### Tolerance study (paper case, azimuth 45 deg; atol scaled with rtol)\n\n");
  std::printf("| integrator | rtol | r_inj [km] | V [m/s] | flight angle [deg] | steps | f evals | |dr| vs rtol 1e-13 [m] |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (int k = 0; k < 3; ++k) {
    CaseFile c = base;
    c.sim.propagate_stages = false;
    c.sim.output_step_s = 0.0;
    c.sim.integrator = static_cast<IntegratorKind>(k);
    auto set = [&](double rtol) {
      c.sim.rtol = rtol;
      c.sim.atol_position_m = rtol * 1e6;
      c.sim.atol_velocity_mps = rtol * 1e3;
      c.sim.atol_mass_kg = rtol * 1e4;
    };
    set(1e-13);
    const FlightPoint ref = *simulate(c.mission, c.sim).injection;
    for (double rtol : {1e-6, 1e-8, 1e-9, 1e-10, 1e-12}) {
      set(rtol);
      const SimulationResult r = simulate(c.mission, c.sim);
      std::printf("| %s | %.0e | %.6f | %.6f | %.8f | %ld | %ld | %.3g |\n", to_string(c.sim.integrator), rtol,
                  r.injection->r_m / 1e3, r.injection->speed_mps, r.injection->flight_angle_deg, r.stats.steps,
                  r.stats.rhs_evaluations, (r.injection->x_eci.head<3>() - ref.x_eci.head<3>()).norm());
    }
  }
  std::printf("\n");
}

void start_study(const CaseFile& base) {
  std::printf("### The paper's start: small nonzero initial V and flight angle, no kick\n\n");
  std::printf("| V0 [m/s] | theta0 [deg] | outcome |\n|---|---|---|\n");
  CaseFile c = base;
  c.sim.propagate_stages = false;
  c.sim.output_step_s = 0.0;
  c.mission.pitch.rise_duration_s = 0.0;
  c.mission.pitch.kick_duration_s = 0.0;
  for (double V0 : {1.0, 10.0, 30.0}) {
    for (double th0 : {0.01, 0.1, 0.15, 0.2, 0.22, 0.24, 0.3, 1.0}) {
      c.mission.pitch.initial_speed_mps = V0;
      c.mission.pitch.initial_flight_angle_deg = th0;
      const SimulationResult r = simulate(c.mission, c.sim);
      if (r.injection) {
        std::printf("| %.0f | %.2f | burnout at r = %.1f km, V_I = %.0f m/s, perigee %.0f km |\n", V0, th0,
                    r.injection->r_m / 1e3, r.injection->inertial_speed_mps,
                    (r.orbit->perigee_radius_m() - c.mission.earth.radius_m) / 1e3);
      } else {
        std::printf("| %.0f | %.2f | %s |\n", V0, th0, r.termination.c_str());
      }
    }
  }
  std::printf("\n");
}

void second_unknown_study(const CaseFile& base) {
  std::printf("### Second unknowns: kick recalibrated to r_inj = 6649.7 km for each variant\n\n");
  std::printf("| variant | kick [deg] | inertial flight angle [deg] | relative flight angle [deg] | V_I [m/s] | t_inj [s] | stage-3 apogee |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  auto run = [&](const char* label, Mission m) {
    try {
      const KickCalibration cal = calibrate_kick_angle(m, base.sim, kTable3Radius_m, 0.05, 20.0);
      m.pitch.kick_angle_deg = cal.kick_angle_deg;
      SimOptions o = base.sim;
      o.propagate_stages = false;
      const SimulationResult r = simulate(m, o);
      const FlightEvent* ap = r.find(EventKind::kApogee, 0, static_cast<int>(m.vehicle.stages.size()));
      char apo[64] = "none (climbing at injection)";
      if (ap) std::snprintf(apo, sizeof apo, "%.1f km at %.0f s", ap->at.altitude_m / 1e3, ap->at.t_s);
      std::printf("| %s | %.6f | %.3f | %.3f | %.1f | %.1f | %s |\n", label, cal.kick_angle_deg,
                  r.injection->inertial_flight_angle_deg, r.injection->flight_angle_deg,
                  r.injection->inertial_speed_mps, r.injection->t_s, apo);
    } catch (const std::exception& e) {
      std::printf("| %s | - | - | - | - | - | %s |\n", label, e.what());
    }
  };
  char lab[96];
  for (double rise : {0.0, 2.0, 5.0, 10.0, 20.0}) {
    Mission m = base.mission;
    m.pitch.rise_duration_s = rise;
    std::snprintf(lab, sizeof lab, "vertical rise %.0f s", rise);
    run(lab, m);
  }
  for (double kd : {5.0, 20.0, 40.0}) {
    Mission m = base.mission;
    m.pitch.kick_duration_s = kd;
    std::snprintf(lab, sizeof lab, "kick duration %.0f s", kd);
    run(lab, m);
  }
  for (double off : {-5.0, 5.0, 10.0, 20.0, 30.0}) {
    Mission m = base.mission;
    m.staging.separation_offset_s = off;
    std::snprintf(lab, sizeof lab, "separation offset %+.0f s", off);
    run(lab, m);
  }
  for (double sc : {0.5, 2.0}) {
    Mission m = base.mission;
    const CdTable& t = std::get<CdTable>(m.vehicle.aero.cd_model);
    std::vector<double> cd = t.cd();
    for (std::size_t i = 0; i < cd.size(); ++i) {
      if (t.mach()[i] < 0.9) cd[i] *= sc;
    }
    m.vehicle.aero.cd_model = CdTable(t.mach(), cd);
    std::snprintf(lab, sizeof lab, "subsonic Cd (M < 0.9) x %.1f", sc);
    run(lab, m);
  }
  {
    Mission m = base.mission;
    m.atmosphere = atmosphere_from_name("us1976");
    run("US 1976 atmosphere", m);
  }
  std::printf("\n");
}

void sweep(const CaseFile& base) {
  std::printf("### Azimuth sweep (kick fixed at the 45 deg calibration)\n\n");
  std::printf("| azimuth | V1 rel / inertial | V2 rel / inertial | V_inj rel / inertial | r_inj [km] | i true / paper formula [deg] | stage-1 impact | stage-2 impact |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (int k = 0; k <= 6; ++k) {
    Mission m = base.mission;
    m.azimuth_deg = 15.0 * k;
    const SimulationResult r = simulate(m, base.sim);
    const FlightEvent* b1 = r.find(EventKind::kBurnout, 0, 1);
    const FlightEvent* b2 = r.find(EventKind::kBurnout, 0, 2);
    const FlightEvent* i1 = r.find(EventKind::kImpact, r.stage_body(1));
    const FlightEvent* i2 = r.find(EventKind::kImpact, r.stage_body(2));
    std::printf("| %.0f | %.0f / %.0f | %.0f / %.0f | %.0f / %.0f | %.1f | %.2f / %.2f | %.2f N %.2f E, t %.0f s | %.2f N %.2f E, t %.0f s |\n",
                m.azimuth_deg, b1->at.speed_mps, b1->at.inertial_speed_mps, b2->at.speed_mps,
                b2->at.inertial_speed_mps, r.injection->speed_mps, r.injection->inertial_speed_mps,
                r.injection->r_m / 1e3, r.orbit->i_rad * kDegPerRad,
                rad_to_deg(inclination_from_azimuth_rad(deg_to_rad(m.azimuth_deg), deg_to_rad(m.site.latitude_deg))),
                i1->at.latitude_deg, i1->at.longitude_deg, i1->at.t_s, i2->at.latitude_deg, i2->at.longitude_deg,
                i2->at.t_s);
  }
  std::printf("\n");
}

void fits_study(const CaseFile& base) {
  std::printf("### Tables against the smooth fits in the simulator (azimuth 45 deg, same kick)\n\n");
  const std::string dir = std::string(ASCENDO_SOURCE_DIR) + "/data/fits/";
  struct Variant {
    const char* label;
    bool smooth_atm, smooth_cd;
  };
  const Variant variants[] = {{"tables (ARDC 1959, PCHIP Cd)", false, false},
                              {"fitted Cd only", false, true},
                              {"fitted atmosphere only", true, false},
                              {"both fits", true, true}};
  std::printf("| models | r_inj [km] | V_I [m/s] | inertial flight angle [deg] | q_max [Pa] | stage-1 impact | stage-2 impact |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  FlightPoint ref{};
  for (const Variant& v : variants) {
    Mission m = base.mission;
    if (v.smooth_atm) m.atmosphere = SmoothAtmosphere::from_json(dir + "atmosphere_ardc1959.json");
    if (v.smooth_cd) m.vehicle.aero.cd_model = SmoothCd::from_json(dir + "cd_paper.json");
    const SimulationResult r = simulate(m, base.sim);
    if (!v.smooth_atm && !v.smooth_cd) ref = *r.injection;
    const FlightEvent* i1 = r.find(EventKind::kImpact, r.stage_body(1));
    const FlightEvent* i2 = r.find(EventKind::kImpact, r.stage_body(2));
    std::printf("| %s | %.4f (%+.2f m) | %.4f (%+.4f) | %.5f (%+.5f) | %.0f | %.4f N %.4f E | %.4f N %.4f E |\n", v.label,
                r.injection->r_m / 1e3, r.injection->r_m - ref.r_m, r.injection->inertial_speed_mps,
                r.injection->inertial_speed_mps - ref.inertial_speed_mps, r.injection->inertial_flight_angle_deg,
                r.injection->inertial_flight_angle_deg - ref.inertial_flight_angle_deg,
                r.max_q()->at.dynamic_pressure_pa, i1->at.latitude_deg, i1->at.longitude_deg, i2->at.latitude_deg,
                i2->at.longitude_deg);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "all";
  const CaseFile c = load_default_case();
  if (what == "tolerance" || what == "all") tolerance_study(c);
  if (what == "start" || what == "all") start_study(c);
  if (what == "second" || what == "all") second_unknown_study(c);
  if (what == "sweep" || what == "all") sweep(c);
  if (what == "fits" || what == "all") fits_study(c);
  return 0;
}
