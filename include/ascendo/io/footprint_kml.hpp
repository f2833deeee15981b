#pragma once
/// \file
/// KML 2.2 of the impact footprints of a dispersion run: for each dropped
/// body its sampled impact points, the nominal and mean impacts, and the 1σ/2σ/3σ
/// ellipses of statistics.json (docs/dispersions-cluster.md) as polygons on the ground.
/// An ellipse is given on the tangent plane at the mean impact (semi-axes in km, the
/// major axis's orientation from north towards east); its outline is carried to the
/// sphere of the mission's Earth by the azimuthal equidistant projection at the mean:
/// each vertex lies at the great-circle distance and the bearing from the mean that it
/// has on the plane. For ellipses of tens of km the other tangent-plane projections
/// (gnomonic, orthographic) differ from it by parts in 10^5 of the radius. Polygons that
/// cross the 180° meridian are cut along it into one polygon on each side.
///
/// Styles, folders and coordinates follow the flight's KML (kml.hpp): `lon,lat,alt`,
/// here on the ground (altitudeMode clampToGround), geocentric latitude on the model's
/// sphere.

#include <cstddef>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace ascendo {

/// A point on the ground: geocentric latitude and longitude, degrees.
struct GroundPoint {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

/// One dispersion ellipse of an impact footprint (statistics.json `ellipses`).
struct FootprintEllipse {
  double sigma = 1.0;           ///< the ellipse of k σ
  double semi_major_km = 0.0;   ///< >= semi_minor_km >= 0
  double semi_minor_km = 0.0;
  double orientation_deg = 0.0; ///< the major axis, from north towards east
  double fraction_inside = -1;  ///< of the samples; < 0 when not known
};

/// The impacts of one dropped body over the samples of a dispersion run.
struct ImpactFootprint {
  std::string body;
  std::size_t count = 0;             ///< samples in which the body impacts
  bool has_nominal = false;
  GroundPoint nominal;               ///< the nominal flight's impact (has_nominal)
  GroundPoint mean;                  ///< centre of the ellipses (count > 0)
  std::vector<FootprintEllipse> ellipses;
  std::vector<GroundPoint> impacts;  ///< the sampled impact points, when known
};

/// The outline of `e` centred at `centre` on a sphere of radius_m (as above):
/// `vertices` points at equal steps of the ellipse's parametric angle, from the end of
/// the major axis at the orientation's bearing, and the first point again to close it.
/// Longitudes are continuous from the centre's (they may pass ±180°).
/// std::invalid_argument for vertices < 3, a radius <= 0 or an ellipse that is not one.
std::vector<GroundPoint> ellipse_outline(const GroundPoint& centre, const FootprintEllipse& e, double radius_m,
                                         int vertices = 72);

/// A closed ring with continuous longitudes cut along the ±180° meridian: one ring per
/// side, longitudes in [-180, 180], each closed. A ring that winds around a pole has no
/// such cut: std::invalid_argument.
std::vector<std::vector<GroundPoint>> split_ring_at_antimeridian(const std::vector<GroundPoint>& ring);

/// The `impacts` entries of a statistics.json document (docs/dispersions-cluster.md),
/// without sampled points. InputError naming `file` and the key (impacts[k].ellipses[j].
/// semi_major_km, ...) for a missing or wrong entry.
std::vector<ImpactFootprint> impact_footprints(const nlohmann::json& statistics, const std::string& file);

/// The sampled impact points of every footprint's body from the text of a samples.csv
/// (columns BODY_impact_lat_deg, BODY_impact_lon_deg; an empty field: no impact in that
/// sample). InputError naming `file`, the line and the column for a missing column or a
/// field that is not a latitude or longitude.
void add_sample_impacts(const std::string& csv_text, const std::string& file, std::vector<ImpactFootprint>& footprints);

/// The KML document of `footprints` on the sphere of radius earth_radius_m: a folder per
/// body with its nominal and mean impacts, its sampled impacts (one MultiGeometry of
/// points) and its ellipses (one polygon placemark each, cut at the 180° meridian).
/// std::invalid_argument naming the body and the ellipse for one around a pole.
std::string footprint_kml_text(const std::string& title, double earth_radius_m,
                               const std::vector<ImpactFootprint>& footprints, int vertices = 72);

}  // namespace ascendo
