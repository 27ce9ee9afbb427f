// Vehicle defaults per kind and the YAML vehicle file.
#include "manobra/world/vehicle.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "manobra/support/files.h"
#include "manobra/support/reader.h"
#include "manobra/support/text.h"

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

namespace {

using support::Node;
using support::Reader;

/// A number >= 0 (or > 0 unless `allow_zero`), or an error at the node.
std::optional<double> number(Reader& r, const Node& node, const std::string& key, bool allow_zero) {
  if (!node.is_scalar()) {
    r.error(node, fmt::format("\"{}\" must be a number", key));
    return std::nullopt;
  }
  const auto v = support::decode_number(node.scalar());
  if (!v || !std::isfinite(*v)) {
    r.error(node, fmt::format("\"{}\" must be a number, not \"{}\"", key, node.scalar()));
    return std::nullopt;
  }
  if (*v < 0.0 || (!allow_zero && *v == 0.0)) {
    r.error(node, fmt::format("\"{}\" must be {}, not {}", key, allow_zero ? ">= 0" : "> 0", *v));
    return std::nullopt;
  }
  return v;
}

std::optional<std::string> word(Reader& r, const Node& node, const std::string& key) {
  if (!node.is_scalar()) {
    r.error(node, fmt::format("\"{}\" must be a word", key));
    return std::nullopt;
  }
  return node.scalar();
}

void check_keys(Reader& r, const Node& map, const std::set<std::string>& allowed) {
  for (const auto& kv : map.entries()) {
    const std::string key = kv.key.is_scalar() ? kv.key.scalar() : "";
    if (!allowed.contains(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      r.error(kv.key, fmt::format("unknown key \"{}\" (expected one of: {})", key, list));
    }
  }
}

void set_if(std::optional<double> v, double& out) {
  if (v) out = *v;
}

std::optional<ShapeType> shape_type(Reader& r, const Node& node) {
  const auto type = word(r, node, "type");
  if (!type) return std::nullopt;
  if (*type == "sphere") return ShapeType::Sphere;
  if (*type == "box") return ShapeType::Box;
  if (*type == "cylinder") return ShapeType::Cylinder;
  if (*type == "capsule") return ShapeType::Capsule;
  r.error(node, fmt::format("unknown shape \"{}\" (sphere, box, cylinder, capsule)", *type));
  return std::nullopt;
}

Shape parse_shape(Reader& r, const Node& node, Shape shape) {
  if (!node.is_map()) {
    r.error(node, "\"shape\" must be a mapping with a \"type\"");
    return shape;
  }
  check_keys(r, node, {"type", "radius", "length", "size", "vertical"});
  if (!node["type"]) {
    r.error(node, "\"shape\" needs a \"type\" (sphere, box, cylinder or capsule)");
    return shape;
  }
  const auto type = shape_type(r, node["type"]);
  if (!type) return shape;
  shape.type = *type;
  const std::string name(to_string(shape.type));
  const bool round = shape.type != ShapeType::Box;
  const bool long_shape = shape.type == ShapeType::Cylinder || shape.type == ShapeType::Capsule;
  if (round) {
    if (!node["radius"])
      r.error(node, fmt::format("a {} needs a \"radius\"", name));
    else
      set_if(number(r, node["radius"], "radius", false), shape.radius);
  }
  if (long_shape) {
    if (!node["length"])
      r.error(node, fmt::format("a {} needs a \"length\"", name));
    else
      set_if(number(r, node["length"], "length", shape.type == ShapeType::Capsule), shape.length);
  }
  if (!round) {
    const Node& size = node["size"];
    if (!size) {
      r.error(node, "a box needs \"size: [x, y, z]\"");
    } else if (!size.is_sequence() || size.size() != 3) {
      r.error(size, "\"size\" must be [x, y, z]");
    } else {
      for (std::size_t i = 0; i < 3; ++i)
        set_if(number(r, size[i], "size", false), shape.size[static_cast<Eigen::Index>(i)]);
    }
  }
  for (const auto& [key, used] :
       {std::pair{"radius", round}, std::pair{"length", long_shape}, std::pair{"size", !round}}) {
    if (node[key] && !used) r.error(node[key], fmt::format("a {} has no \"{}\"", name, key));
  }
  if (const Node& vertical = node["vertical"]) {
    const auto v = vertical.is_scalar() ? support::decode_boolean(vertical.scalar()) : std::nullopt;
    if (!v)
      r.error(vertical, "\"vertical\" must be true or false");
    else
      shape.vertical = *v;
  }
  return shape;
}

Vehicle parse(Reader& r, const Node& root) {
  check_keys(r, root,
             {"name", "kind", "shape", "max_speed", "climb_rate", "dive_rate", "min_turn_radius",
              "safety_margin", "unknown"});
  VehicleKind kind = VehicleKind::Multirotor;
  if (const Node& k = root["kind"]) {
    if (const auto text = word(r, k, "kind")) {
      if (const auto parsed = parse_vehicle_kind(*text))
        kind = *parsed;
      else
        r.error(k, fmt::format("unknown kind \"{}\" (multirotor, auv, fixed-wing, ground)", *text));
    }
  }
  Vehicle v = Vehicle::defaults(kind);
  if (root["name"])
    if (const auto name = word(r, root["name"], "name")) v.name = *name;
  if (root["shape"]) v.shape = parse_shape(r, root["shape"], v.shape);
  // Rates are positive: to the path follower a rate of 0 is no limit at all, the opposite of
  // what a vehicle file writing 0 would mean.
  const std::pair<const char*, double*> positive[] = {
      {"max_speed", &v.max_speed}, {"climb_rate", &v.climb_rate}, {"dive_rate", &v.dive_rate}};
  for (const auto& [key, out] : positive)
    if (root[key]) set_if(number(r, root[key], key, false), *out);
  const std::pair<const char*, double*> non_negative[] = {{"min_turn_radius", &v.min_turn_radius},
                                                          {"safety_margin", &v.safety_margin}};
  for (const auto& [key, out] : non_negative)
    if (root[key]) set_if(number(r, root[key], key, true), *out);
  if (const Node& u = root["unknown"]) {
    if (const auto text = word(r, u, "unknown")) {
      if (*text == "occupied")
        v.unknown = UnknownSpace::Occupied;
      else if (*text == "free")
        v.unknown = UnknownSpace::Free;
      else
        r.error(u, fmt::format("\"unknown\" must be occupied or free, not \"{}\"", *text));
    }
  }
  return v;
}

}  // namespace

tl::expected<Vehicle, support::LocatedErrors> parse_vehicle(std::string_view source,
                                                            const std::string& name) {
  auto tree = support::parse_tree(source, name);
  if (!tree) return tl::unexpected(tree.error());
  Reader r(name);
  if (!tree->defined() || tree->is_null()) {
    r.error(support::Mark{1, 1}, "empty vehicle file");
    return tl::unexpected(r.take_errors());
  }
  if (!tree->is_map()) {
    r.error(support::Mark{1, 1},
            "a vehicle file is a mapping of keys (kind, shape, max_speed, ...)");
    return tl::unexpected(r.take_errors());
  }
  Vehicle v = parse(r, *tree);
  if (!r.ok()) return tl::unexpected(r.take_errors());
  return v;
}

tl::expected<Vehicle, support::LocatedErrors> load_vehicle(const std::filesystem::path& file) {
  auto text = support::read_file(file);
  if (!text)
    return tl::unexpected(support::LocatedErrors{
        {file.string(), 0, 0, "cannot open the vehicle file: " + text.error().message}});
  return parse_vehicle(*text, file.string());
}

tl::expected<Vehicle, support::LocatedErrors> kind_or_file(std::string_view text) {
  if (const auto kind = parse_vehicle_kind(text)) return Vehicle::defaults(*kind);
  // A bare word that names no file is a kind misspelt, not a file missing: say which kinds exist.
  const std::filesystem::path file{std::string(text)};
  if (std::error_code ec; !std::filesystem::exists(file, ec) &&
                          text.find('/') == std::string_view::npos && !text.ends_with(".yaml"))
    return tl::unexpected(support::LocatedErrors{
        {support::escape_non_utf8(text), 0, 0,
         "neither a vehicle kind (multirotor, auv, fixed-wing, ground) nor a vehicle file"}});
  return load_vehicle(file);
}

}  // namespace manobra::world
