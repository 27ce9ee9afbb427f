// Vehicle defaults per kind and the YAML vehicle file.
#include "manobra/world/vehicle.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace manobra::world {

double Shape::boundingRadius() const {
  switch (type) {
    case ShapeType::sphere:
      return radius;
    case ShapeType::box:
      return size.norm() / 2.0;
    case ShapeType::cylinder:
      return std::hypot(radius, length / 2.0);
    case ShapeType::capsule:
      return radius + length / 2.0;
  }
  return radius;
}

double Shape::inscribedRadius() const {
  switch (type) {
    case ShapeType::sphere:
      return radius;
    case ShapeType::box:
      return size.minCoeff() / 2.0;
    case ShapeType::cylinder:
      return std::min(radius, length / 2.0);
    case ShapeType::capsule:
      return radius;
  }
  return radius;
}

Shape Shape::inflated(double margin) const {
  Shape s = *this;
  s.radius += margin;
  s.size = size.array() + 2.0 * margin;
  if (type == ShapeType::cylinder) s.length += 2.0 * margin;
  return s;
}

Vehicle Vehicle::defaults(VehicleKind kind) {
  Vehicle v;
  v.kind = kind;
  v.name = std::string(toString(kind));
  switch (kind) {
    case VehicleKind::multirotor:
      v.shape = Shape{ShapeType::sphere, 0.35, 0.0, Eigen::Vector3d::Zero(), false};
      v.maxSpeed = 3.0, v.climbRate = 2.0, v.diveRate = 1.5, v.minTurnRadius = 0.0;
      v.safetyMargin = 0.15;
      break;
    case VehicleKind::auv:
      v.shape = Shape{ShapeType::capsule, 0.25, 1.2, Eigen::Vector3d::Zero(), false};
      v.maxSpeed = 1.5, v.climbRate = 0.5, v.diveRate = 0.5, v.minTurnRadius = 3.0;
      v.safetyMargin = 0.2;
      break;
    case VehicleKind::fixed_wing:
      v.shape = Shape{ShapeType::box, 0.0, 0.0, Eigen::Vector3d(1.2, 2.4, 0.4), false};
      v.maxSpeed = 15.0, v.climbRate = 3.0, v.diveRate = 4.0, v.minTurnRadius = 25.0;
      v.safetyMargin = 0.5;
      break;
    case VehicleKind::ground:
      v.shape = Shape{ShapeType::cylinder, 0.4, 0.6, Eigen::Vector3d::Zero(), true};
      v.maxSpeed = 1.5, v.climbRate = 0.3, v.diveRate = 0.3, v.minTurnRadius = 0.0;
      v.safetyMargin = 0.1;
      break;
  }
  return v;
}

std::string_view toString(VehicleKind kind) {
  switch (kind) {
    case VehicleKind::multirotor:
      return "multirotor";
    case VehicleKind::auv:
      return "auv";
    case VehicleKind::fixed_wing:
      return "fixed-wing";
    case VehicleKind::ground:
      return "ground";
  }
  return "multirotor";
}

std::string_view toString(ShapeType type) {
  switch (type) {
    case ShapeType::sphere:
      return "sphere";
    case ShapeType::box:
      return "box";
    case ShapeType::cylinder:
      return "cylinder";
    case ShapeType::capsule:
      return "capsule";
  }
  return "sphere";
}

std::optional<VehicleKind> parseVehicleKind(std::string_view t) {
  if (t == "multirotor" || t == "drone") return VehicleKind::multirotor;
  if (t == "auv" || t == "underwater") return VehicleKind::auv;
  if (t == "fixed-wing" || t == "fixed_wing" || t == "plane") return VehicleKind::fixed_wing;
  if (t == "ground" || t == "ugv") return VehicleKind::ground;
  return std::nullopt;
}

std::string VehicleError::text() const {
  if (line > 0) return fmt::format("{}:{}:{}: {}", file, line, column, message);
  return fmt::format("{}: {}", file, message);
}

namespace {

struct Failure {
  YAML::Mark mark;
  std::string message;
};

[[noreturn]] void failAt(const YAML::Node& node, std::string message) {
  throw Failure{node.Mark(), std::move(message)};
}

double number(const YAML::Node& node, const std::string& key, bool allowZero) {
  if (!node.IsScalar()) failAt(node, fmt::format("\"{}\" must be a number", key));
  double v = 0.0;
  if (!YAML::convert<double>::decode(node, v) || !std::isfinite(v))
    failAt(node, fmt::format("\"{}\" must be a number, not \"{}\"", key, node.Scalar()));
  if (v < 0.0 || (!allowZero && v == 0.0))
    failAt(node, fmt::format("\"{}\" must be {}, not {}", key, allowZero ? ">= 0" : "> 0", v));
  return v;
}

std::string text(const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) failAt(node, fmt::format("\"{}\" must be a word", key));
  return node.Scalar();
}

void checkKeys(const YAML::Node& map, const std::set<std::string>& allowed) {
  for (const auto& kv : map) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
    if (!allowed.contains(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      failAt(kv.first, fmt::format("unknown key \"{}\" (expected one of: {})", key, list));
    }
  }
}

Shape parseShape(const YAML::Node& node, Shape shape) {
  if (!node.IsMap()) failAt(node, "\"shape\" must be a mapping with a \"type\"");
  checkKeys(node, {"type", "radius", "length", "size", "vertical"});
  if (!node["type"]) failAt(node, "\"shape\" needs a \"type\" (sphere, box, cylinder or capsule)");
  const std::string type = text(node["type"], "type");
  if (type == "sphere")
    shape.type = ShapeType::sphere;
  else if (type == "box")
    shape.type = ShapeType::box;
  else if (type == "cylinder")
    shape.type = ShapeType::cylinder;
  else if (type == "capsule")
    shape.type = ShapeType::capsule;
  else
    failAt(node["type"],
           fmt::format("unknown shape \"{}\" (sphere, box, cylinder, capsule)", type));
  const bool round = shape.type != ShapeType::box;
  if (round) {
    if (!node["radius"]) failAt(node, fmt::format("a {} needs a \"radius\"", type));
    shape.radius = number(node["radius"], "radius", false);
  }
  if (shape.type == ShapeType::cylinder || shape.type == ShapeType::capsule) {
    if (!node["length"]) failAt(node, fmt::format("a {} needs a \"length\"", type));
    shape.length = number(node["length"], "length", shape.type == ShapeType::capsule);
  }
  if (shape.type == ShapeType::box) {
    const YAML::Node size = node["size"];
    if (!size) failAt(node, "a box needs \"size: [x, y, z]\"");
    if (!size.IsSequence() || size.size() != 3) failAt(size, "\"size\" must be [x, y, z]");
    for (std::size_t i = 0; i < 3; ++i)
      shape.size[static_cast<Eigen::Index>(i)] = number(size[i], "size", false);
  }
  for (const char* key : {"radius", "length", "size"}) {
    const bool used = (std::string(key) == "size") ? !round
                      : (std::string(key) == "radius")
                          ? round
                          : (shape.type == ShapeType::cylinder || shape.type == ShapeType::capsule);
    if (node[key] && !used) failAt(node[key], fmt::format("a {} has no \"{}\"", type, key));
  }
  if (node["vertical"]) {
    bool v = false;
    if (!node["vertical"].IsScalar() || !YAML::convert<bool>::decode(node["vertical"], v))
      failAt(node["vertical"], "\"vertical\" must be true or false");
    shape.vertical = v;
  }
  return shape;
}

Vehicle parse(const YAML::Node& root) {
  if (!root.IsMap())
    failAt(root, "a vehicle file is a mapping of keys (kind, shape, max_speed, ...)");
  checkKeys(root, {"name", "kind", "shape", "max_speed", "climb_rate", "dive_rate",
                   "min_turn_radius", "safety_margin", "unknown"});
  VehicleKind kind = VehicleKind::multirotor;
  if (root["kind"]) {
    const std::string k = text(root["kind"], "kind");
    const auto parsed = parseVehicleKind(k);
    if (!parsed)
      failAt(root["kind"],
             fmt::format("unknown kind \"{}\" (multirotor, auv, fixed-wing, ground)", k));
    kind = *parsed;
  }
  Vehicle v = Vehicle::defaults(kind);
  if (root["name"]) v.name = text(root["name"], "name");
  if (root["shape"]) v.shape = parseShape(root["shape"], v.shape);
  if (root["max_speed"]) v.maxSpeed = number(root["max_speed"], "max_speed", false);
  if (root["climb_rate"]) v.climbRate = number(root["climb_rate"], "climb_rate", true);
  if (root["dive_rate"]) v.diveRate = number(root["dive_rate"], "dive_rate", true);
  if (root["min_turn_radius"])
    v.minTurnRadius = number(root["min_turn_radius"], "min_turn_radius", true);
  if (root["safety_margin"]) v.safetyMargin = number(root["safety_margin"], "safety_margin", true);
  if (root["unknown"]) {
    const std::string u = text(root["unknown"], "unknown");
    if (u == "occupied")
      v.unknown = UnknownSpace::occupied;
    else if (u == "free")
      v.unknown = UnknownSpace::free;
    else
      failAt(root["unknown"], fmt::format("\"unknown\" must be occupied or free, not \"{}\"", u));
  }
  return v;
}

}  // namespace

tl::expected<Vehicle, VehicleError> parseVehicle(std::string_view source, const std::string& name) {
  try {
    const YAML::Node root = YAML::Load(std::string(source));
    if (!root || root.IsNull())
      return tl::unexpected(VehicleError{name, 1, 1, "empty vehicle file"});
    return parse(root);
  } catch (const Failure& f) {
    return tl::unexpected(VehicleError{name, f.mark.line + 1, f.mark.column + 1, f.message});
  } catch (const YAML::Exception& e) {
    return tl::unexpected(VehicleError{name, e.mark.line + 1, e.mark.column + 1, e.msg});
  }
}

tl::expected<Vehicle, VehicleError> loadVehicle(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(file, ec))
    return tl::unexpected(VehicleError{file.string(), 0, 0, "cannot open the vehicle file"});
  std::ostringstream text;
  text << in.rdbuf();
  return parseVehicle(text.str(), file.string());
}

}  // namespace manobra::world
