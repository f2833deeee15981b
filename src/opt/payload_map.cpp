// Payload capability over a grid of circular orbits (opt/payload_map.hpp).
#include "ascendo/opt/payload_map.hpp"

#include <chrono>
#include <cmath>
#include <memory>
#include <utility>

#include "ascendo/core/error.hpp"

namespace ascendo::opt {
namespace {

constexpr const char* kFile = "payload map";

OptimizeRequest point_request(const PayloadMapRequest& rq, double altitude_km, const std::optional<double>& incl_deg) {
  OptimizeRequest p = rq.base;
  p.injection.reset();
  p.orbit = OrbitTarget{};
  p.orbit.circular_altitude_m = altitude_km * 1e3;
  if (incl_deg) {
    p.orbit.inclination_deg = *incl_deg;
    p.program.allow_yaw = true;  // a plane other than the azimuth's needs the thrust out of it
  }
  p.objective = AscentObjective::kMaximumPayload;
  p.warm_start.reset();
  return p;
}

// The payload to simulate the start with: the last two verified answers of this curve
// extrapolated linearly, the last one alone, else the mission's.
double predicted_payload(const std::vector<std::pair<double, double>>& curve, double altitude_km, double fallback) {
  if (curve.empty()) return fallback;
  if (curve.size() == 1) return curve.back().second;
  const auto& [h0, m0] = curve[curve.size() - 2];
  const auto& [h1, m1] = curve.back();
  const double m = h1 != h0 ? m1 + (m1 - m0) * (altitude_km - h1) / (h1 - h0) : m1;
  return m > 0.0 ? m : m1;
}

}  // namespace

std::vector<double> altitude_range(double first, double last, double step, const std::string& file,
                                   const std::string& key) {
  if (!std::isfinite(first) || !std::isfinite(last) || !std::isfinite(step))
    throw InputError(file, key, "A, B and STEP must be finite numbers");
  if (!(step > 0.0)) throw InputError(file, key, "STEP must be positive");
  if (first > last) throw InputError(file, key, "the first altitude A exceeds the last B");
  const double n = std::floor((last - first) / step + 1e-9);
  if (n + 1.0 > static_cast<double>(PayloadMapRequest::kMaxPoints))
    throw InputError(file, key, "more than " + std::to_string(PayloadMapRequest::kMaxPoints) + " altitudes");
  std::vector<double> h;
  for (int k = 0; k <= static_cast<int>(n); ++k) h.push_back(first + k * step);
  return h;
}

void PayloadMapRequest::validate(const Mission& mission) const {
  if (altitudes_km.empty()) throw InputError(kFile, "altitudes_km", "no altitude");
  for (double h : altitudes_km)
    if (!std::isfinite(h)) throw InputError(kFile, "altitudes_km", "must be finite numbers");
  for (double i : inclinations_deg)
    if (!std::isfinite(i)) throw InputError(kFile, "inclinations_deg", "must be finite numbers");
  const std::size_t curves = inclinations_deg.empty() ? 1 : inclinations_deg.size();
  if (altitudes_km.size() * curves > kMaxPoints)
    throw InputError(kFile, "points", std::to_string(altitudes_km.size() * curves) + " points, more than " +
                                          std::to_string(kMaxPoints));
  // Every target as the pipeline would judge it, before anything is solved.
  for (std::size_t c = 0; c < curves; ++c)
    for (double h : altitudes_km)
      point_request(*this, h, inclinations_deg.empty() ? std::nullopt : std::optional<double>(inclinations_deg[c]))
          .validate(mission);
}

PayloadMap payload_map(const Mission& mission, const PayloadMapRequest& request,
                       const std::function<void(const PayloadMapPoint&)>& on_point) {
  using Clock = std::chrono::steady_clock;
  const auto wall0 = Clock::now();
  request.validate(mission);
  PayloadMapRequest rq = request;
  if (!rq.base.models) {
    if (rq.base.fits_dir.empty())
      throw InputError(mission.source, "fits", "no smooth models given and no fits directory to find them in");
    rq.base.models = load_optimiser_models(mission, rq.base.fits_dir);
  }
  std::vector<std::optional<double>> inclinations;
  if (rq.inclinations_deg.empty()) inclinations.push_back(std::nullopt);
  for (double i : rq.inclinations_deg) inclinations.emplace_back(i);

  // One Ipopt application for the whole map: every solve of the map's layout after the
  // first re-optimises it (SolverSession) instead of setting Ipopt and MUMPS up again.
  if (rq.warm_start && !rq.base.solver.session) rq.base.solver.session = std::make_shared<SolverSession>();
  const std::shared_ptr<SolverSession> session = rq.base.solver.session;

  PayloadMap map;
  std::optional<WarmStart> first_of_previous;  // the previous curve's first verified point
  for (const std::optional<double>& incl : inclinations) {
    std::optional<WarmStart> neighbour = first_of_previous;
    std::optional<WarmStart> first_here;
    std::vector<std::pair<double, double>> curve;  // (altitude km, payload kg), verified points
    std::optional<WarmStart> older;  // the solution of the verified point before `neighbour` on this curve
    for (double h : rq.altitudes_km) {
      const auto t0 = Clock::now();
      const int reused0 = session ? session->reused_solves() : 0;
      OptimizeRequest p = point_request(rq, h, incl);
      Mission m = mission;
      if (rq.warm_start) {
        // From the third verified point of a curve on: the secant through the last two.
        p.warm_start = neighbour;
        const std::size_t n = curve.size();
        if (rq.secant_predictor && n >= 2)
          p.warm_start = WarmStart::extrapolated(*older, curve[n - 2].first, *neighbour, curve[n - 1].first, h);
        p.dual_warm_start = true;
        m.vehicle.payload_kg = predicted_payload(curve, h, mission.vehicle.payload_kg);
      }
      PayloadMapPoint pt;
      pt.altitude_km = h;
      pt.inclination_deg = incl;
      // Every target passed validate(): what fails here is this point's own start (its
      // guess flight), which leaves the rest of the map to solve.
      OptimizeReport rep;
      try {
        rep = optimize(m, p);
      } catch (const InputError& e) {
        pt.status = "not_started";
        pt.message = e.what();
        pt.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
        map.points.push_back(pt);
        if (on_point) on_point(map.points.back());
        continue;
      }
      pt.status = rep.status;
      if (rep.status == "solved" && rep.verified()) pt.payload_kg = rep.solution.payload_kg;
      if (rep.resimulated) pt.reflown_orbit = rep.resimulated->orbit;
      pt.solves = rep.solves;
      pt.iterations = rep.iterations_total;
      pt.warm_started = rep.first_solve_warm_started;
      pt.solve_s = rep.solve_wall_s;
      pt.reused_solves = session ? session->reused_solves() - reused0 : 0;
      pt.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
      if (pt.payload_kg) {
        if (!curve.empty()) older = std::move(neighbour);  // this curve's previous solution
        curve.emplace_back(h, *pt.payload_kg);
        neighbour = WarmStart::from(rep.result);
        if (!first_here) first_here = neighbour;
      }
      map.points.push_back(pt);
      if (on_point) on_point(map.points.back());
    }
    if (first_here) first_of_previous = std::move(first_here);
  }
  map.total_wall_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  return map;
}

}  // namespace ascendo::opt
