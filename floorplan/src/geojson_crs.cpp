#include "geojson_crs.hpp"

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>

namespace fpx::floorplan::geojson {
namespace {

// Geographic 2D/3D CRSs whose coordinates GeoJSON writers emit as lon, lat:
// WGS84, WGS84 3D, ETRS89, NAD83, GDA94, NAD83(CSRS), NAD83(2011), GDA2020.
const std::set<long> kGeographic{4326, 4979, 4258, 4269, 4283, 4617, 6318, 7844};
// Web Mercator and its unofficial aliases.
const std::set<long> kWebMercator{3857, 3785, 900913, 102100, 102113};

// The EPSG code at the end of "EPSG:4326", "urn:ogc:def:crs:EPSG::4326",
// "urn:ogc:def:crs:EPSG:6.6:4326" or "http://www.opengis.net/def/crs/EPSG/0/4326".
long epsg_code(const std::string& name) {
  std::string up(name);
  std::transform(up.begin(), up.end(), up.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  if (up.find("EPSG") == std::string::npos) return -1;
  std::size_t end = up.size();
  std::size_t begin = end;
  while (begin > 0 && std::isdigit(static_cast<unsigned char>(up[begin - 1]))) --begin;
  if (begin == end) return -1;
  return std::stol(up.substr(begin, std::min<std::size_t>(end - begin, 9)));
}

}  // namespace

CrsInfo interpret_crs(const nlohmann::json& root) {
  CrsInfo info;
  const auto it = root.find("crs");
  if (it == root.end() || it->is_null()) return info;
  const nlohmann::json& crs = *it;
  if (!crs.is_object()) throw std::runtime_error("crs: expected an object");
  const auto type = crs.find("type");
  if (type == crs.end() || !type->is_string())
    throw std::runtime_error("crs: missing \"type\" string");
  if (*type != "name")
    throw std::runtime_error("crs: type '" + type->get<std::string>() +
                             "' is not supported (only \"name\"); set coordinates: lonlat or "
                             "metric");
  const auto props = crs.find("properties");
  if (props == crs.end() || !props->is_object() || !props->contains("name") ||
      !(*props)["name"].is_string())
    throw std::runtime_error("crs: expected properties.name to be a string");
  info.name = (*props)["name"].get<std::string>();
  std::string up(info.name);
  std::transform(up.begin(), up.end(), up.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  if (up.find("CRS84") != std::string::npos || up.find("CRS:84") != std::string::npos ||
      up.find("CRS::84") != std::string::npos) {
    info.frame = Frame::lonlat;
    return info;
  }
  const long code = epsg_code(info.name);
  if (code < 0)
    throw std::runtime_error("crs: cannot interpret '" + info.name +
                             "'; set coordinates: lonlat or metric");
  if (kGeographic.count(code))
    info.frame = Frame::lonlat;
  else if (kWebMercator.count(code))
    info.frame = Frame::web_mercator;
  else
    info.frame = Frame::metric;
  return info;
}

}  // namespace fpx::floorplan::geojson
