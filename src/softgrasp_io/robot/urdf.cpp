#include "softgrasp/io/urdf.hpp"

#include <fmt/format.h>
#include <tinyxml2.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/io/mesh_file.hpp"

namespace softgrasp::io {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation() = Vec3(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

object::TriangleMesh box_mesh(const Vec3& size) {
  const Vec3 h = 0.5 * size;
  PointMatrix v(8, 3);
  for (int i = 0; i < 8; ++i) {
    v.row(i) << ((i & 1) ? h.x() : -h.x()), ((i & 2) ? h.y() : -h.y()), ((i & 4) ? h.z() : -h.z());
  }
  object::FaceMatrix f(12, 3);
  f << 0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1,
      3, 5, 3, 7, 5;
  return object::TriangleMesh(std::move(v), std::move(f));
}

// Closed cylinder, axis z, centred: two centre vertices and two rings of n.
object::TriangleMesh cylinder_mesh(double radius, double length, int n = 48) {
  PointMatrix v(2 * n + 2, 3);
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    v.row(i) << radius * std::cos(a), radius * std::sin(a), -0.5 * length;
    v.row(n + i) << radius * std::cos(a), radius * std::sin(a), 0.5 * length;
  }
  v.row(2 * n) << 0, 0, -0.5 * length;
  v.row(2 * n + 1) << 0, 0, 0.5 * length;
  object::FaceMatrix f(4 * n, 3);
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    f.row(4 * i) << i, j, n + j;
    f.row(4 * i + 1) << i, n + j, n + i;
    f.row(4 * i + 2) << 2 * n, j, i;
    f.row(4 * i + 3) << 2 * n + 1, n + i, n + j;
  }
  return object::TriangleMesh(std::move(v), std::move(f));
}

// UV sphere: poles plus (rings − 1) latitude rings of n vertices.
object::TriangleMesh sphere_mesh(double radius, int rings = 24, int n = 48) {
  const int num = 2 + (rings - 1) * n;
  PointMatrix v(num, 3);
  v.row(0) << 0, 0, -radius;
  v.row(num - 1) << 0, 0, radius;
  for (int r = 1; r < rings; ++r) {
    const double phi = -0.5 * kPi + kPi * r / rings;
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * kPi * i / n;
      v.row(1 + (r - 1) * n + i) << radius * std::cos(phi) * std::cos(a),
          radius * std::cos(phi) * std::sin(a), radius * std::sin(phi);
    }
  }
  std::vector<std::array<int, 3>> faces;
  auto ring = [&](int r, int i) { return 1 + (r - 1) * n + (i % n); };
  for (int i = 0; i < n; ++i) {
    faces.push_back({0, ring(1, i + 1), ring(1, i)});
    faces.push_back({num - 1, ring(rings - 1, i), ring(rings - 1, i + 1)});
    for (int r = 1; r + 1 < rings; ++r) {
      faces.push_back({ring(r, i), ring(r, i + 1), ring(r + 1, i + 1)});
      faces.push_back({ring(r, i), ring(r + 1, i + 1), ring(r + 1, i)});
    }
  }
  object::FaceMatrix f(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t k = 0; k < faces.size(); ++k) {
    f.row(static_cast<Eigen::Index>(k)) << faces[k][0], faces[k][1], faces[k][2];
  }
  return object::TriangleMesh(std::move(v), std::move(f));
}

std::optional<fs::path> find_package_dir(const std::string& package, const fs::path& urdf_dir) {
  std::error_code ec;
  for (fs::path dir = fs::absolute(urdf_dir, ec); !dir.empty(); dir = dir.parent_path()) {
    if (dir.filename() == package) return dir;
    if (fs::is_directory(dir / package, ec)) return dir / package;
    if (dir == dir.parent_path()) break;
  }
  if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
    std::stringstream entries(env);
    std::string entry;
    while (std::getline(entries, entry, ':')) {
      if (!entry.empty() && fs::is_directory(fs::path(entry) / package, ec)) {
        return fs::path(entry) / package;
      }
    }
  }
  return std::nullopt;
}

fs::path resolve_mesh(const std::string& filename, const fs::path& urdf_dir,
                      const std::string& where) {
  const std::string pkg = "package://", file = "file://";
  if (filename.rfind(pkg, 0) == 0) {
    const std::string rest = filename.substr(pkg.size());
    const auto slash = rest.find('/');
    const std::string package = rest.substr(0, slash);
    const auto dir = find_package_dir(package, urdf_dir);
    if (!dir) {
      throw InvalidInput(fmt::format(
          "{}: mesh file '{}': package '{}' not found (looked for a directory of that name among "
          "the URDF's ancestors and their children, and in ROS_PACKAGE_PATH)",
          where, filename, package));
    }
    return slash == std::string::npos ? *dir : *dir / rest.substr(slash + 1);
  }
  if (filename.rfind(file, 0) == 0) return fs::path(filename.substr(file.size()));
  const fs::path p(filename);
  return p.is_absolute() ? p : urdf_dir / p;
}

object::TriangleMesh geometry_mesh(const urdf::Geometry& geometry, const fs::path& urdf_dir,
                                   const std::string& where) {
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      const Vec3 size(box.dim.x, box.dim.y, box.dim.z);
      if (!size.allFinite() || (size.array() <= 0.0).any()) {
        throw InvalidInput(fmt::format("{}: box size must be > 0, got ({}, {}, {})", where,
                                       size.x(), size.y(), size.z()));
      }
      return box_mesh(size);
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(geometry);
      if (!(c.radius > 0.0) || !(c.length > 0.0) || !std::isfinite(c.radius + c.length)) {
        throw InvalidInput(fmt::format("{}: cylinder radius and length must be > 0, got {}, {}",
                                       where, c.radius, c.length));
      }
      return cylinder_mesh(c.radius, c.length);
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(geometry);
      if (!(s.radius > 0.0) || !std::isfinite(s.radius)) {
        throw InvalidInput(fmt::format("{}: sphere radius must be > 0, got {}", where, s.radius));
      }
      return sphere_mesh(s.radius);
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(geometry);
      const fs::path path = resolve_mesh(m.filename, urdf_dir, where);
      std::error_code ec;
      if (!fs::is_regular_file(path, ec)) {
        throw InvalidInput(
            fmt::format("{}: mesh file '{}' not found ({})", where, m.filename, path.string()));
      }
      const Vec3 scale(m.scale.x, m.scale.y, m.scale.z);
      if (!scale.allFinite() || (scale.array() <= 0.0).any()) {
        throw InvalidInput(fmt::format("{}: mesh scale must be > 0, got ({}, {}, {})", where,
                                       scale.x(), scale.y(), scale.z()));
      }
      const object::TriangleMesh mesh = read_mesh_file(path, 1.0);
      PointMatrix v = mesh.vertices();
      for (int k = 0; k < 3; ++k) v.col(k) *= scale(k);
      return object::TriangleMesh(std::move(v), mesh.faces());
    }
  }
  throw InvalidInput(fmt::format("{}: unknown geometry type", where));
}

bool is_movable(int type) {
  return type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS ||
         type == urdf::Joint::PRISMATIC;
}

}  // namespace

hand::Hand read_urdf(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::string where = fmt::format("urdf file {}", file);
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InvalidInput(where + ": no such file");
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  // XML well-formedness, element order and joint types first, for precise messages
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw InvalidInput(fmt::format("{}: malformed XML: {}", where, doc.ErrorStr()));
  }
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Name()) != "robot") {
    throw InvalidInput(fmt::format("{}: root element must be <robot>, got <{}>", where,
                                   robot ? robot->Name() : ""));
  }
  std::vector<std::string> link_names, joint_names;
  for (const auto* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    link_names.emplace_back(e->Attribute("name") ? e->Attribute("name") : "");
  }
  for (const auto* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
    const std::string name = e->Attribute("name") ? e->Attribute("name") : "";
    const std::string type = e->Attribute("type") ? e->Attribute("type") : "";
    if (type == "floating" || type == "planar") {
      throw InvalidInput(fmt::format(
          "{}: joint '{}' (line {}): type '{}' is not supported (supported: revolute, continuous, "
          "prismatic, fixed)",
          where, name, e->GetLineNum(), type));
    }
    if (type != "revolute" && type != "continuous" && type != "prismatic" && type != "fixed") {
      throw InvalidInput(fmt::format(
          "{}: joint '{}' (line {}): unknown joint type '{}' (supported: revolute, continuous, "
          "prismatic, fixed)",
          where, name, e->GetLineNum(), type));
    }
    joint_names.push_back(name);
  }

  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text);
  if (!model) {
    throw InvalidInput(where +
                       ": urdfdom rejected the model (its message is printed above; e.g. a missing "
                       "<limit> on a revolute or prismatic joint, or an unknown link name)");
  }
  const fs::path dir = path.parent_path();
  std::map<std::string, int> link_index;
  std::vector<hand::Link> links;
  for (const std::string& name : link_names) {
    const urdf::LinkConstSharedPtr link = model->getLink(name);
    if (!link) throw InvalidInput(fmt::format("{}: link '{}' missing from the model", where, name));
    hand::Link out;
    out.name = name;
    auto add = [&](const urdf::GeometrySharedPtr& geometry, const urdf::Pose& origin,
                   const char* kind) {
      if (!geometry) return;
      const std::string at = fmt::format("{}: link '{}' {}", where, name, kind);
      out.geometry.push_back(geometry_mesh(*geometry, dir, at).transformed(to_isometry(origin)));
    };
    if (!link->collision_array.empty()) {
      for (const auto& c : link->collision_array) {
        if (c) add(c->geometry, c->origin, "collision");
      }
    } else {
      for (const auto& v : link->visual_array) {
        if (v) add(v->geometry, v->origin, "visual");
      }
    }
    link_index[name] = static_cast<int>(links.size());
    links.push_back(std::move(out));
  }

  std::map<std::string, int> joint_index;
  std::vector<hand::Joint> joints;
  std::vector<urdf::JointConstSharedPtr> sources;
  for (const std::string& name : joint_names) {
    const urdf::JointConstSharedPtr j = model->getJoint(name);
    if (!j) throw InvalidInput(fmt::format("{}: joint '{}' missing from the model", where, name));
    hand::Joint out;
    out.name = name;
    out.parent_link = link_index.at(j->parent_link_name);
    out.child_link = link_index.at(j->child_link_name);
    out.origin = to_isometry(j->parent_to_joint_origin_transform);
    switch (j->type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        out.type = hand::JointType::kRevolute;
        break;
      case urdf::Joint::PRISMATIC:
        out.type = hand::JointType::kPrismatic;
        break;
      default:
        out.type = hand::JointType::kFixed;
        break;
    }
    if (out.type != hand::JointType::kFixed) {
      const Vec3 axis(j->axis.x, j->axis.y, j->axis.z);
      if (!axis.allFinite() || axis.norm() == 0.0) {
        throw InvalidInput(fmt::format("{}: joint '{}': axis must be non-zero, got ({}, {}, {})",
                                       where, name, axis.x(), axis.y(), axis.z()));
      }
      out.axis = axis.normalized();
      if (j->type == urdf::Joint::CONTINUOUS) {
        out.lower = -kPi;
        out.upper = kPi;
      } else if (j->limits) {
        out.lower = j->limits->lower;
        out.upper = j->limits->upper;
      } else {
        throw InvalidInput(fmt::format("{}: joint '{}': needs <limit lower upper>", where, name));
      }
    }
    joint_index[name] = static_cast<int>(joints.size());
    joints.push_back(out);
    sources.push_back(j);
  }

  // DOFs: one per movable joint that mimics nobody; mimics compose down to their root joint
  std::vector<hand::Dof> dofs;
  std::map<int, int> dof_of_joint;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    if (is_movable(sources[k]->type) && !sources[k]->mimic) {
      dof_of_joint[static_cast<int>(k)] = static_cast<int>(dofs.size());
      dofs.push_back(hand::Dof{joints[k].name,
                               joints[k].lower,
                               joints[k].upper,
                               {hand::DofCoupling{static_cast<int>(k), 1.0, 0.0}}});
    }
  }
  for (std::size_t k = 0; k < joints.size(); ++k) {
    if (!is_movable(sources[k]->type) || !sources[k]->mimic) continue;
    double ratio = 1.0, offset = 0.0;
    int current = static_cast<int>(k);
    for (std::size_t depth = 0; sources[static_cast<std::size_t>(current)]->mimic; ++depth) {
      const auto& mimic = *sources[static_cast<std::size_t>(current)]->mimic;
      const auto it = joint_index.find(mimic.joint_name);
      if (it == joint_index.end() ||
          !is_movable(sources[static_cast<std::size_t>(it->second)]->type)) {
        throw InvalidInput(fmt::format("{}: joint '{}': mimics '{}', which is no movable joint",
                                       where, joints[k].name, mimic.joint_name));
      }
      if (depth > joints.size()) {
        throw InvalidInput(
            fmt::format("{}: joint '{}': mimic joints form a cycle", where, joints[k].name));
      }
      offset = ratio * mimic.offset + offset;
      ratio *= mimic.multiplier;
      current = it->second;
    }
    hand::Dof& dof = dofs[static_cast<std::size_t>(dof_of_joint.at(current))];
    dof.joints.push_back(hand::DofCoupling{static_cast<int>(k), ratio, offset});
    if (sources[k]->type != urdf::Joint::CONTINUOUS && ratio != 0.0) {
      // the mimic's limits restrict its master's range
      double lo = (joints[k].lower - offset) / ratio, hi = (joints[k].upper - offset) / ratio;
      if (lo > hi) std::swap(lo, hi);
      dof.lower = std::max(dof.lower, lo);
      dof.upper = std::min(dof.upper, hi);
      if (dof.lower > dof.upper) {
        throw InvalidInput(
            fmt::format("{}: joint '{}': mimic limits [{}, {}] leave its master '{}' no range",
                        where, joints[k].name, joints[k].lower, joints[k].upper, dof.name));
      }
    }
  }
  try {
    return hand::Hand(model->getName(), std::move(links), std::move(joints), std::move(dofs));
  } catch (const InvalidInput& e) {
    throw InvalidInput(fmt::format("{}: {}", where, e.what()));
  }
}

}  // namespace softgrasp::io
