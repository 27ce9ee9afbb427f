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

double Shape::bounding_radius() const {
  switch (type) {
    case ShapeType::Sphere:
      return radius;
    case ShapeType::Box:
      return size.norm() / 2.0;
    case ShapeType::Cylinder:
      return std::hypot(radius, length / 2.0);
    case ShapeType::Capsule:
      return radius + length / 2.0;
  }
  return radius;
}

double Shape::inscribed_radius() const {
  switch (type) {
    case ShapeType::Sphere:
      return radius;
    case ShapeType::Box:
      return size.minCoeff() / 2.0;
    case ShapeType::Cylinder:
      return std::min(radius, length / 2.0);
    case ShapeType::Capsule:
      return radius;
  }
  return radius;
}

Shape Shape::inflated(double margin) const {
  Shape s = *this;
  s.radius += margin;
  s.size = size.array() + 2.0 * margin;
  if (type == ShapeType::Cylinder) s.length += 2.0 * margin;
  return s;
}

Vehicle Vehicle::defaults(VehicleKind kind) {
  Vehicle v;
  v.kind = kind;
  v.name = std::string(to_string(kind));
  switch (kind) {
    case VehicleKind::Multirotor:
      v.shape = Shape{ShapeType::Sphere, 0.35, 0.0, Eigen::Vector3d::Zero(), false};
      v.max_speed = 3.0, v.climb_rate = 2.0, v.dive_rate = 1.5, v.min_turn_radius = 0.0;
      v.safety_margin = 0.15;
      break;
    case VehicleKind::Auv:
      v.shape = Shape{ShapeType::Capsule, 0.25, 1.2, Eigen::Vector3d::Zero(), false};
      v.max_speed = 1.5, v.climb_rate = 0.5, v.dive_rate = 0.5, v.min_turn_radius = 3.0;
      v.safety_margin = 0.2;
      break;
    case VehicleKind::FixedWing:
      v.shape = Shape{ShapeType::Box, 0.0, 0.0, Eigen::Vector3d(1.2, 2.4, 0.4), false};
      v.max_speed = 15.0, v.climb_rate = 3.0, v.dive_rate = 4.0, v.min_turn_radius = 25.0;
      v.safety_margin = 0.5;
      break;
    case VehicleKind::Ground:
      v.shape = Shape{ShapeType::Cylinder, 0.4, 0.6, Eigen::Vector3d::Zero(), true};
      v.max_speed = 1.5, v.climb_rate = 0.3, v.dive_rate = 0.3, v.min_turn_radius = 0.0;
      v.safety_margin = 0.1;
      break;
  }
  return v;
}

std::string_view to_string(VehicleKind kind) {
  switch (kind) {
    case VehicleKind::Multirotor:
      return "multirotor";
    case VehicleKind::Auv:
      return "auv";
    case VehicleKind::FixedWing:
      return "fixed-wing";
    case VehicleKind::Ground:
      return "ground";
  }
  return "multirotor";
}

std::string_view to_string(ShapeType type) {
  switch (type) {
    case ShapeType::Sphere:
      return "sphere";
    case ShapeType::Box:
      return "box";
    case ShapeType::Cylinder:
      return "cylinder";
    case ShapeType::Capsule:
      return "capsule";
  }
  return "sphere";
}

std::optional<VehicleKind> parse_vehicle_kind(std::string_view t) {
  if (t == "multirotor" || t == "drone") return VehicleKind::Multirotor;
  if (t == "auv" || t == "underwater") return VehicleKind::Auv;
  if (t == "fixed-wing" || t == "fixed_wing" || t == "plane") return VehicleKind::FixedWing;
  if (t == "ground" || t == "ugv") return VehicleKind::Ground;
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

[[noreturn]] void fail_at(const YAML::Node& node, std::string message) {
  throw Failure{node.Mark(), std::move(message)};
}

double number(const YAML::Node& node, const std::string& key, bool allow_zero) {
  if (!node.IsScalar()) fail_at(node, fmt::format("\"{}\" must be a number", key));
  double v = 0.0;
  if (!YAML::convert<double>::decode(node, v) || !std::isfinite(v))
    fail_at(node, fmt::format("\"{}\" must be a number, not \"{}\"", key, node.Scalar()));
  if (v < 0.0 || (!allow_zero && v == 0.0))
    fail_at(node, fmt::format("\"{}\" must be {}, not {}", key, allow_zero ? ">= 0" : "> 0", v));
  return v;
}

std::string text(const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) fail_at(node, fmt::format("\"{}\" must be a word", key));
  return node.Scalar();
}

void check_keys(const YAML::Node& map, const std::set<std::string>& allowed) {
  for (const auto& kv : map) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : "";
    if (!allowed.contains(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail_at(kv.first, fmt::format("unknown key \"{}\" (expected one of: {})", key, list));
    }
  }
}

Shape parse_shape(const YAML::Node& node, Shape shape) {
  if (!node.IsMap()) fail_at(node, "\"shape\" must be a mapping with a \"type\"");
  check_keys(node, {"type", "radius", "length", "size", "vertical"});
  if (!node["type"]) fail_at(node, "\"shape\" needs a \"type\" (sphere, box, cylinder or capsule)");
  const std::string type = text(node["type"], "type");
  if (type == "sphere")
    shape.type = ShapeType::Sphere;
  else if (type == "box")
    shape.type = ShapeType::Box;
  else if (type == "cylinder")
    shape.type = ShapeType::Cylinder;
  else if (type == "capsule")
    shape.type = ShapeType::Capsule;
  else
    fail_at(node["type"],
            fmt::format("unknown shape \"{}\" (sphere, box, cylinder, capsule)", type));
  const bool round = shape.type != ShapeType::Box;
  if (round) {
    if (!node["radius"]) fail_at(node, fmt::format("a {} needs a \"radius\"", type));
    shape.radius = number(node["radius"], "radius", false);
  }
  if (shape.type == ShapeType::Cylinder || shape.type == ShapeType::Capsule) {
    if (!node["length"]) fail_at(node, fmt::format("a {} needs a \"length\"", type));
    shape.length = number(node["length"], "length", shape.type == ShapeType::Capsule);
  }
  if (shape.type == ShapeType::Box) {
    const YAML::Node size = node["size"];
    if (!size) fail_at(node, "a box needs \"size: [x, y, z]\"");
    if (!size.IsSequence() || size.size() != 3) fail_at(size, "\"size\" must be [x, y, z]");
    for (std::size_t i = 0; i < 3; ++i)
      shape.size[static_cast<Eigen::Index>(i)] = number(size[i], "size", false);
  }
  for (const char* key : {"radius", "length", "size"}) {
    const bool used = (std::string(key) == "size") ? !round
                      : (std::string(key) == "radius")
                          ? round
                          : (shape.type == ShapeType::Cylinder || shape.type == ShapeType::Capsule);
    if (node[key] && !used) fail_at(node[key], fmt::format("a {} has no \"{}\"", type, key));
  }
  if (node["vertical"]) {
    bool v = false;
    if (!node["vertical"].IsScalar() || !YAML::convert<bool>::decode(node["vertical"], v))
      fail_at(node["vertical"], "\"vertical\" must be true or false");
    shape.vertical = v;
  }
  return shape;
}

Vehicle parse(const YAML::Node& root) {
  if (!root.IsMap())
    fail_at(root, "a vehicle file is a mapping of keys (kind, shape, max_speed, ...)");
  check_keys(root, {"name", "kind", "shape", "max_speed", "climb_rate", "dive_rate",
                    "min_turn_radius", "safety_margin", "unknown"});
  VehicleKind kind = VehicleKind::Multirotor;
  if (root["kind"]) {
    const std::string k = text(root["kind"], "kind");
    const auto parsed = parse_vehicle_kind(k);
    if (!parsed)
      fail_at(root["kind"],
              fmt::format("unknown kind \"{}\" (multirotor, auv, fixed-wing, ground)", k));
    kind = *parsed;
  }
  Vehicle v = Vehicle::defaults(kind);
  if (root["name"]) v.name = text(root["name"], "name");
  if (root["shape"]) v.shape = parse_shape(root["shape"], v.shape);
  if (root["max_speed"]) v.max_speed = number(root["max_speed"], "max_speed", false);
  if (root["climb_rate"]) v.climb_rate = number(root["climb_rate"], "climb_rate", true);
  if (root["dive_rate"]) v.dive_rate = number(root["dive_rate"], "dive_rate", true);
  if (root["min_turn_radius"])
    v.min_turn_radius = number(root["min_turn_radius"], "min_turn_radius", true);
  if (root["safety_margin"]) v.safety_margin = number(root["safety_margin"], "safety_margin", true);
  if (root["unknown"]) {
    const std::string u = text(root["unknown"], "unknown");
    if (u == "occupied")
      v.unknown = UnknownSpace::Occupied;
    else if (u == "free")
      v.unknown = UnknownSpace::Free;
    else
      fail_at(root["unknown"], fmt::format("\"unknown\" must be occupied or free, not \"{}\"", u));
  }
  return v;
}

}  // namespace

tl::expected<Vehicle, VehicleError> parse_vehicle(std::string_view source,
                                                  const std::string& name) {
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

tl::expected<Vehicle, VehicleError> load_vehicle(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(file, ec))
    return tl::unexpected(VehicleError{file.string(), 0, 0, "cannot open the vehicle file"});
  std::ostringstream text;
  text << in.rdbuf();
  return parse_vehicle(text.str(), file.string());
}

}  // namespace manobra::world
