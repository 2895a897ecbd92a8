#include "softgrasp/io/graspit.hpp"

#include <fmt/format.h>
#include <tinyxml2.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "softgrasp/core/error.hpp"
#include "softgrasp/io/inventor.hpp"
#include "softgrasp/io/mesh_file.hpp"

namespace softgrasp::io {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLElement;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMm = 1e-3;

std::string trim(const char* text) {
  std::string s = text ? text : "";
  const auto b = s.find_first_not_of(" \t\r\n");
  const auto e = s.find_last_not_of(" \t\r\n");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

std::vector<double> numbers(const std::string& text, const std::string& where) {
  std::vector<double> out;
  std::string cleaned = text;
  for (char& ch : cleaned) {
    if (ch == '(' || ch == ')' || ch == '[' || ch == ']' || ch == ',') ch = ' ';
  }
  std::istringstream in(cleaned);
  std::string token;
  while (in >> token) {
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0' || !std::isfinite(v)) {
      throw InvalidInput(fmt::format("{}: expected numbers, got '{}'", where, text));
    }
    out.push_back(v);
  }
  return out;
}

struct XmlFile {
  tinyxml2::XMLDocument doc;
  const XMLElement* root = nullptr;
};

void load_xml(XmlFile& file, const fs::path& path, const std::string& where) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw InvalidInput(where + ": no such file");
  if (file.doc.LoadFile(path.string().c_str()) != tinyxml2::XML_SUCCESS) {
    throw InvalidInput(fmt::format("{}: malformed XML: {}", where, file.doc.ErrorStr()));
  }
  file.root = file.doc.RootElement();
  if (file.root == nullptr) throw InvalidInput(where + ": empty document");
}

std::string child_text(const XMLElement* e, const char* name) {
  const XMLElement* c = e->FirstChildElement(name);
  return c ? trim(c->GetText()) : std::string();
}

double child_number(const XMLElement* e, const char* name, const std::string& where) {
  const XMLElement* c = e->FirstChildElement(name);
  if (c == nullptr) {
    throw InvalidInput(fmt::format("{} (line {}): missing <{}>", where, e->GetLineNum(), name));
  }
  const auto v =
      numbers(trim(c->GetText()), fmt::format("{} <{}> (line {})", where, name, c->GetLineNum()));
  if (v.size() != 1) {
    throw InvalidInput(fmt::format("{} <{}> (line {}): expected one number, got '{}'", where, name,
                                   c->GetLineNum(), trim(c->GetText())));
  }
  return v[0];
}

// <transform>: children composed left to right (GraspIt! applies the later ones first).
Eigen::Isometry3d parse_transform(const XMLElement* e, const std::string& where) {
  Eigen::Isometry3d total = Eigen::Isometry3d::Identity();
  if (e == nullptr) return total;
  for (const XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string tag = c->Name(), text = trim(c->GetText());
    const std::string at = fmt::format("{} <{}> (line {})", where, tag, c->GetLineNum());
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    if (tag == "translation") {
      const auto v = numbers(text, at);
      if (v.size() != 3) throw InvalidInput(at + ": expected 3 numbers (mm), got '" + text + "'");
      t.translation() = kMm * Vec3(v[0], v[1], v[2]);
    } else if (tag == "rotation") {
      std::istringstream in(text);
      double angle = 0.0;
      std::string axis;
      if (!(in >> angle >> axis) || (axis != "x" && axis != "y" && axis != "z")) {
        throw InvalidInput(at + ": expected '<degrees> x|y|z', got '" + text + "'");
      }
      const Vec3 unit = axis == "x" ? Vec3::UnitX() : axis == "y" ? Vec3::UnitY() : Vec3::UnitZ();
      t.linear() = Eigen::AngleAxisd(angle * kDeg, unit).matrix();
    } else if (tag == "rotationMatrix") {
      const auto v = numbers(text, at);
      if (v.size() != 9) throw InvalidInput(at + ": expected 9 numbers, got '" + text + "'");
      // GraspIt! copies the numbers into its column-major mat3, transposes it and reads it as a
      // row-vector (v·M) matrix: the column-vector rotation has the numbers column by column
      Eigen::Matrix3d r;
      r << v[0], v[3], v[6], v[1], v[4], v[7], v[2], v[5], v[8];
      // orthonormalise the rounded file values
      const Eigen::JacobiSVD<Eigen::Matrix3d> svd(r, Eigen::ComputeFullU | Eigen::ComputeFullV);
      t.linear() = svd.matrixU() * svd.matrixV().transpose();
      if (t.linear().determinant() < 0.0 || (t.linear() - r).norm() > 1e-2) {
        throw InvalidInput(at + ": not a rotation matrix: '" + text + "'");
      }
    } else if (tag == "fullTransform") {
      const auto v = numbers(text, at);
      if (v.size() != 7) {
        throw InvalidInput(at + ": expected '(w x y z)[x y z]', got '" + text + "'");
      }
      const Eigen::Quaterniond q(v[0], v[1], v[2], v[3]);
      if (q.norm() < 1e-6) throw InvalidInput(at + ": zero quaternion");
      t.linear() = q.normalized().toRotationMatrix();
      t.translation() = kMm * Vec3(v[4], v[5], v[6]);
    } else {
      throw InvalidInput(at + ": unknown transform element");
    }
    total = total * t;
  }
  return total;
}

// A DH entry: a number, or "d<k>[*ratio][+|-offset]".
struct DhEntry {
  int dof = -1;
  double ratio = 1.0;
  double value = 0.0;  // the number, or the offset
};

DhEntry parse_dh_entry(const std::string& text, const std::string& where) {
  DhEntry out;
  if (text.empty()) throw InvalidInput(where + ": empty");
  if (text[0] != 'd') {
    const auto v = numbers(text, where);
    if (v.size() != 1) throw InvalidInput(where + ": expected a number, got '" + text + "'");
    out.value = v[0];
    return out;
  }
  std::size_t pos = 1;
  while (pos < text.size() && std::isdigit(static_cast<unsigned char>(text[pos]))) ++pos;
  if (pos == 1)
    throw InvalidInput(where + ": expected d<dof>[*ratio][+offset], got '" + text + "'");
  // from_chars, not stoi: "d99999999999" is bad input (exit 2), not std::out_of_range (exit 1)
  const auto [end, error] = std::from_chars(text.data() + 1, text.data() + pos, out.dof);
  if (error != std::errc() || end != text.data() + pos) {
    throw InvalidInput(where + ": DOF index out of range in '" + text + "'");
  }
  const std::string rest = text.substr(pos);
  std::size_t plus = std::string::npos;
  for (std::size_t i = 1; i < rest.size(); ++i) {  // a sign after the ratio starts the offset
    if ((rest[i] == '+' || rest[i] == '-') && rest[i - 1] != '*' && rest[i - 1] != 'e' &&
        rest[i - 1] != 'E') {
      plus = i;
      break;
    }
  }
  if (!rest.empty() && rest[0] == '+') plus = 0;
  if (!rest.empty() && rest[0] == '-') plus = 0;
  const std::string ratio_part = rest.substr(0, plus == std::string::npos ? rest.size() : plus);
  if (!ratio_part.empty()) {
    if (ratio_part[0] != '*') {
      throw InvalidInput(where + ": expected d<dof>[*ratio][+offset], got '" + text + "'");
    }
    const auto v = numbers(ratio_part.substr(1), where);
    if (v.size() != 1) throw InvalidInput(where + ": bad coupling ratio in '" + text + "'");
    out.ratio = v[0];
  }
  if (plus != std::string::npos) {
    const auto v = numbers(rest.substr(plus), where);
    if (v.size() != 1) throw InvalidInput(where + ": bad offset in '" + text + "'");
    out.value = v[0];
  }
  return out;
}

Eigen::Isometry3d rot_z(double a) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(a, Vec3::UnitZ()).matrix();
  return t;
}
Eigen::Isometry3d rot_x(double a) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(a, Vec3::UnitX()).matrix();
  return t;
}
Eigen::Isometry3d trans(const Vec3& v) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = v;
  return t;
}

object::TriangleMesh read_geometry(const fs::path& file, double scale, const std::string& where) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) {
    throw InvalidInput(fmt::format("{}: geometry file {} not found", where, file.string()));
  }
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
  if (ext == ".iv" || ext == ".wrl") return read_inventor_file(file, scale, "graspit geometry");
  return read_mesh_file(file, scale, "graspit geometry");
}

struct Body {
  object::TriangleMesh mesh;
  std::string material;
};

Body read_body(const fs::path& path, const std::string& what) {
  const std::string where = fmt::format("{} {}", what, path.string());
  XmlFile xml;
  load_xml(xml, path, where);
  const XMLElement* geometry = xml.root->FirstChildElement("geometryFile");
  if (geometry == nullptr) throw InvalidInput(where + ": missing <geometryFile>");
  double scale = kMm;
  if (xml.root->FirstChildElement("geometryScaling")) {
    scale *= child_number(xml.root, "geometryScaling", where);
    if (!(scale > 0.0)) throw InvalidInput(where + ": <geometryScaling> must be > 0");
  }
  const fs::path file = path.parent_path() / trim(geometry->GetText());
  return Body{read_geometry(file, scale, where), child_text(xml.root, "material")};
}

int joints_consumed(const std::string& type, const std::string& where) {
  if (type == "Revolute" || type == "Prismatic" || type.empty()) return 1;
  if (type == "Universal") return 2;
  if (type == "Ball") return 3;
  throw InvalidInput(fmt::format("{}: unknown dynamicJointType '{}'", where, type));
}

// Where GraspIt! keeps link files: the robot's iv/ folder, else beside the XML.
fs::path link_file(const fs::path& robot_dir, const std::string& name) {
  std::error_code ec;
  const fs::path iv = robot_dir / "iv" / name;
  return fs::is_regular_file(iv, ec) ? iv : robot_dir / name;
}

}  // namespace

hand::Hand read_graspit_robot(const std::filesystem::path& path) {
  const std::string where = fmt::format("graspit robot {}", path.string());
  XmlFile xml;
  load_xml(xml, path, where);
  const XMLElement* robot = xml.root;
  if (std::string(robot->Name()) != "robot") {
    throw InvalidInput(
        fmt::format("{}: root element must be <robot>, got <{}>", where, robot->Name()));
  }
  const fs::path dir = path.parent_path();
  std::vector<hand::Link> links;
  std::vector<hand::Joint> joints;
  const std::string palm = child_text(robot, "palm");
  if (palm.empty()) throw InvalidInput(where + ": missing <palm>");
  links.push_back(hand::Link{"palm", {read_body(link_file(dir, palm), "graspit link").mesh}, {}});

  int num_dofs = 0;
  for (const XMLElement* d = robot->FirstChildElement("dof"); d; d = d->NextSiblingElement("dof")) {
    ++num_dofs;
  }
  struct Coupling {
    int joint;
    double ratio;
  };
  std::vector<std::vector<Coupling>> couplings(static_cast<std::size_t>(num_dofs));

  int c = 0;
  for (const XMLElement* chain = robot->FirstChildElement("chain"); chain;
       chain = chain->NextSiblingElement("chain"), ++c) {
    const std::string at = fmt::format("{}: chain {}", where, c);
    const Eigen::Isometry3d base = parse_transform(chain->FirstChildElement("transform"), at);
    // which link follows which joint
    std::vector<const XMLElement*> chain_links;
    for (const XMLElement* l = chain->FirstChildElement("link"); l;
         l = l->NextSiblingElement("link")) {
      chain_links.push_back(l);
    }
    std::vector<const XMLElement*> chain_joints;
    for (const XMLElement* j = chain->FirstChildElement("joint"); j;
         j = j->NextSiblingElement("joint")) {
      chain_joints.push_back(j);
    }
    std::vector<int> link_after(chain_joints.size(), -1);
    std::size_t consumed = 0;
    for (std::size_t l = 0; l < chain_links.size(); ++l) {
      consumed += static_cast<std::size_t>(
          joints_consumed(trim(chain_links[l]->Attribute("dynamicJointType")),
                          fmt::format("{} <link> (line {})", at, chain_links[l]->GetLineNum())));
      if (consumed > chain_joints.size()) {
        throw InvalidInput(fmt::format("{}: its links consume {} joints, but it has {}", at,
                                       consumed, chain_joints.size()));
      }
      link_after[consumed - 1] = static_cast<int>(l);
    }
    Eigen::Isometry3d origin = base;
    int parent = 0;
    for (std::size_t k = 0; k < chain_joints.size(); ++k) {
      const XMLElement* j = chain_joints[k];
      const std::string jat = fmt::format("{} joint {} (line {})", at, k, j->GetLineNum());
      const std::string type = trim(j->Attribute("type"));
      if (type != "Revolute" && type != "Prismatic") {
        throw InvalidInput(
            fmt::format("{}: unknown joint type '{}' (Revolute, Prismatic)", jat, type));
      }
      const bool revolute = type == "Revolute";
      const DhEntry theta = parse_dh_entry(child_text(j, "theta"), jat + " <theta>");
      const DhEntry d = parse_dh_entry(child_text(j, "d"), jat + " <d>");
      const double a = child_number(j, "a", jat) * kMm;
      const double alpha = child_number(j, "alpha", jat) * kDeg;
      const DhEntry& moving = revolute ? theta : d;
      const DhEntry& fixed_entry = revolute ? d : theta;
      if (moving.dof < 0 || moving.dof >= num_dofs || fixed_entry.dof >= 0) {
        throw InvalidInput(
            fmt::format("{}: the {} entry must name a DOF d0..d{} and the {} entry be a number",
                        jat, revolute ? "theta" : "d", num_dofs - 1, revolute ? "d" : "theta"));
      }
      const double unit = revolute ? kDeg : kMm;
      // F = Rz(θ0) Tz(d0) Tx(a) Rx(α), the offset in θ0 (revolute) or d0 (prismatic)
      // θ and d hold the fixed value (or, for the moving entry, the offset): deg and mm
      const double theta0 = theta.value * kDeg;
      const double d0 = d.value * kMm;
      const Eigen::Isometry3d fixed =
          rot_z(theta0) * trans(Vec3(0, 0, d0)) * trans(Vec3(a, 0, 0)) * rot_x(alpha);
      hand::Joint joint;
      joint.name = fmt::format("chain{}_j{}", c, k);
      joint.type = revolute ? hand::JointType::kRevolute : hand::JointType::kPrismatic;
      joint.parent_link = parent;
      joint.origin = origin;
      joint.axis = Vec3::UnitZ();
      joint.lower = child_number(j, "minValue", jat) * unit;
      joint.upper = child_number(j, "maxValue", jat) * unit;
      hand::Link link;
      if (link_after[k] >= 0) {
        const XMLElement* le = chain_links[static_cast<std::size_t>(link_after[k])];
        const std::string file = trim(le->GetText());
        link.name = fmt::format("chain{}_{}", c, fs::path(file).stem().string());
        link.geometry.push_back(
            read_body(link_file(dir, file), "graspit link").mesh.transformed(fixed));
      } else {
        link.name = fmt::format("chain{}_j{}", c, k);
      }
      joint.child_link = static_cast<int>(links.size());
      couplings[static_cast<std::size_t>(moving.dof)].push_back(
          Coupling{static_cast<int>(joints.size()), moving.ratio});
      parent = joint.child_link;
      origin = fixed;
      links.push_back(std::move(link));
      joints.push_back(joint);
    }
  }

  std::vector<hand::Dof> dofs;
  for (int k = 0; k < num_dofs; ++k) {
    hand::Dof dof{fmt::format("d{}", k),
                  -std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity(),
                  {}};
    for (const Coupling& cp : couplings[static_cast<std::size_t>(k)]) {
      const hand::Joint& joint = joints[static_cast<std::size_t>(cp.joint)];
      if (cp.ratio == 0.0)
        throw InvalidInput(fmt::format("{}: joint {}: coupling ratio 0", where, joint.name));
      double lo = joint.lower / cp.ratio, hi = joint.upper / cp.ratio;
      if (lo > hi) std::swap(lo, hi);
      dof.lower = std::max(dof.lower, lo);
      dof.upper = std::min(dof.upper, hi);
      dof.joints.push_back(hand::DofCoupling{cp.joint, cp.ratio, 0.0});
    }
    if (dof.joints.empty()) {
      throw InvalidInput(fmt::format("{}: dof {} drives no joint", where, k));
    }
    if (dof.lower > dof.upper) {
      // rounding in the files (e.g. 100·1.047619 vs 104.7619048): keep the tighter end
      if (dof.lower - dof.upper < 1e-6) {
        dof.upper = dof.lower;
      } else {
        throw InvalidInput(fmt::format("{}: dof {}: its joints' limits leave no range", where, k));
      }
    }
    dofs.push_back(std::move(dof));
  }
  const char* db_name = robot->Attribute("DBName");
  try {
    return hand::Hand(db_name ? db_name : path.stem().string(), std::move(links), std::move(joints),
                      std::move(dofs));
  } catch (const InvalidInput& e) {
    throw InvalidInput(fmt::format("{}: {}", where, e.what()));
  }
}

object::Object read_graspit_object(const std::filesystem::path& xml) {
  Body body = read_body(xml, "graspit body");
  return object::Object(xml.stem().string(), std::move(body.mesh),
                        body.material.empty() ? "plastic" : body.material);
}

GraspitWorld read_graspit_world(const std::filesystem::path& path,
                                const GraspitWorldOptions& options) {
  const std::string where = fmt::format("graspit world {}", path.string());
  XmlFile xml;
  load_xml(xml, path, where);
  if (std::string(xml.root->Name()) != "world") {
    throw InvalidInput(
        fmt::format("{}: root element must be <world>, got <{}>", where, xml.root->Name()));
  }
  std::vector<fs::path> roots{path.parent_path(), path.parent_path().parent_path()};
  if (const char* env = std::getenv("GRASPIT")) roots.emplace_back(env);
  auto resolve = [&](const XMLElement* e, const std::string& at) -> std::optional<fs::path> {
    const std::string name = child_text(e, "filename");
    if (name.empty()) throw InvalidInput(at + ": missing <filename>");
    std::error_code ec;
    std::string searched;
    for (const fs::path& root : roots) {
      const fs::path candidate = fs::path(name).is_absolute() ? fs::path(name) : root / name;
      if (fs::is_regular_file(candidate, ec)) return candidate;
      searched += (searched.empty() ? "" : ", ") + candidate.string();
    }
    if (!options.skip_missing) {
      throw InvalidInput(
          fmt::format("{}: file '{}' not found (looked for {})", at, name, searched));
    }
    return std::nullopt;
  };
  GraspitWorld world;
  for (const XMLElement* e = xml.root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    const std::string at = fmt::format("{} <{}> (line {})", where, tag, e->GetLineNum());
    if (tag == "graspableBody" || tag == "obstacle") {
      const auto file = resolve(e, at);
      if (!file) {
        world.missing_files.push_back(child_text(e, "filename"));
        continue;
      }
      world.bodies.push_back(GraspitWorld::Body{
          *file, read_graspit_object(*file), parse_transform(e->FirstChildElement("transform"), at),
          tag == "graspableBody"});
    } else if (tag == "robot") {
      const auto file = resolve(e, at);
      if (!file) {
        world.missing_files.push_back(child_text(e, "filename"));
        continue;
      }
      hand::Hand robot = read_graspit_robot(*file);
      Eigen::VectorXd values = Eigen::VectorXd::Zero(robot.num_dofs());
      if (e->FirstChildElement("dofValues")) {
        const auto v = numbers(child_text(e, "dofValues"), at + " <dofValues>");
        if (static_cast<Eigen::Index>(v.size()) != robot.num_dofs()) {
          throw InvalidInput(fmt::format("{}: <dofValues> has {} values, the robot {} DOFs", at,
                                         v.size(), robot.num_dofs()));
        }
        // GraspIt! stores rad for revolute DOFs and mm for prismatic ones
        for (Eigen::Index k = 0; k < values.size(); ++k) {
          const auto& joint = robot.joints()[static_cast<std::size_t>(
              robot.dofs()[static_cast<std::size_t>(k)].joints.front().joint)];
          values(k) = v[static_cast<std::size_t>(k)] *
                      (joint.type == hand::JointType::kPrismatic ? kMm : 1.0);
        }
      }
      values = robot.clamp_to_limits(values);
      const Eigen::Isometry3d pose = parse_transform(e->FirstChildElement("transform"), at);
      world.robots.push_back(GraspitWorld::Robot{*file, std::move(robot), pose, values});
    }
  }
  return world;
}

}  // namespace softgrasp::io
