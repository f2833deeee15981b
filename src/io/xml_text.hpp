#pragma once
// Text for XML character data and attribute values, shared by the KML writers
// (src/io/kml.cpp, src/io/footprint_kml.cpp).
#include <string>

namespace ascendo::detail {

// The five special characters escaped, control characters (not allowed in XML 1.0)
// dropped.
inline std::string xml_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        if (static_cast<unsigned char>(c) >= 0x20 || c == '\t' || c == '\n') out += c;
    }
  }
  return out;
}

}  // namespace ascendo::detail
