#pragma once
/// \file
/// KML 2.2 (Google Earth) of a simulated flight: the ground track of every body
/// with its altitude, the flight events and the impact points.
///
/// Coordinates are the simulator's Earth-fixed ones, the same numbers as the CSV
/// files: geocentric latitude and longitude (degrees) and the altitude above the
/// model Earth's sphere (metres), written as `lon,lat,alt` with altitudeMode
/// `absolute`. A viewer reads them on the WGS 84 ellipsoid with geodetic latitude:
/// on the paper's spherical Earth that shifts a point by up to 0.19° of latitude
/// (21 km at 45°) and its height by up to 21 km, both from the shape of the Earth
/// the simulator does not model. No epoch is needed.
///
/// Each body is one Placemark with its own line style; its track is split where it
/// crosses the 180° meridian (a point interpolated on the meridian ends one
/// LineString and starts the next), so that no viewer draws a line across the whole
/// map. Events (lift-off, ignitions, burnouts, separations, maximum dynamic
/// pressure, apogees, injection, end of a coast) are point Placemarks in one folder,
/// impacts in another.

#include <string>

#include "ascendo/sim/mission.hpp"
#include "ascendo/sim/simulator.hpp"

namespace ascendo {

/// The KML document of `result` (bodies, events and impacts as above).
std::string kml_text(const Mission& mission, const SimulationResult& result);

}  // namespace ascendo
