#pragma once
/// \file
/// Territory polygons for land-impact counts: the Natural Earth admin-0 polygons of
/// the plot tool's overflight report, written by tools/geo/extract_territories.py
/// (data/geo/territories_caribbean.txt; format in that script). A point lies in a
/// territory when it is inside an odd number of the territory's rings (crossing
/// number on longitude/latitude, the rings treated as planar in degrees).

#include <string>
#include <vector>

namespace ascendo {

class TerritoryMap {
 public:
  /// Reads a territory file. InputError(path, "line N", problem) for a malformed
  /// line (fewer than three points, an odd number of coordinates, a non-number).
  static TerritoryMap from_file(const std::string& path);
  /// The same from text; `source` names it in messages.
  static TerritoryMap from_text(const std::string& text, const std::string& source);

  /// Territory names, in order of first appearance.
  const std::vector<std::string>& names() const { return names_; }
  std::size_t ring_count() const { return rings_.size(); }
  /// Index into names() of the territory containing (latitude, longitude) in
  /// degrees (longitude taken modulo 360), -1 for the sea, or kOutsideMap where the
  /// file does not cover the point.
  int territory_at(double lat_deg, double lon_deg) const;
  static constexpr int kOutsideMap = -2;
  /// Whether the file covers the point: inside its "# bbox: LON_MIN LAT_MIN LON_MAX
  /// LAT_MAX" line (the extraction box), or anywhere when it has none.
  bool covers(double lat_deg, double lon_deg) const;

 private:
  struct Ring {
    int territory = 0;
    double lon_min, lon_max, lat_min, lat_max;
    std::vector<double> lon, lat;
  };
  double box_[4] = {-180.0, -90.0, 180.0, 90.0};  // lon_min, lat_min, lon_max, lat_max
  std::vector<std::string> names_;
  std::vector<Ring> rings_;
};

}  // namespace ascendo
