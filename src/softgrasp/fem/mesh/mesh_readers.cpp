#include "softgrasp/fem/mesh/mesh_readers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "softgrasp/core/error.hpp"

namespace softgrasp::fem {
namespace {

// Reads a text file line by line, splitting each line into whitespace-separated tokens and
// remembering the line number for error messages.
class LineReader {
 public:
  LineReader(std::string path, char comment) : path_(std::move(path)), comment_(comment) {
    in_.open(path_);
    if (!in_) {
      throw InvalidInput(
          fmt::format("{}: cannot open the file for reading; check the path", path_));
    }
  }

  // Advances to the next line with at least one token; false at end of file.
  bool next() {
    std::string raw;
    while (std::getline(in_, raw)) {
      ++line_;
      if (comment_ != '\0') {
        const auto pos = raw.find(comment_);
        if (pos != std::string::npos) raw.erase(pos);
      }
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      tokens_.clear();
      std::istringstream split(raw);
      std::string tok;
      while (split >> tok) tokens_.push_back(tok);
      if (!tokens_.empty()) {
        text_ = raw;
        return true;
      }
    }
    tokens_.clear();
    return false;
  }

  // Advances and fails with `what` at end of file.
  void require_next(const std::string& what) {
    if (!next()) fail(fmt::format("unexpected end of file, expected {}", what), "");
  }

  [[noreturn]] void fail(const std::string& what, const std::string& hint) const {
    throw InvalidInput(
        fmt::format("{}:{}: {}{}", path_, line_, what, hint.empty() ? std::string() : "; " + hint));
  }

  std::size_t size() const { return tokens_.size(); }
  const std::string& token(std::size_t k) const { return tokens_[k]; }
  const std::string& text() const { return text_; }
  int line() const { return line_; }
  const std::string& path() const { return path_; }

  void require_tokens(std::size_t n, const std::string& what) const {
    if (tokens_.size() < n) {
      fail(fmt::format("expected {} ({} values, got {}: '{}')", what, n, tokens_.size(), text_),
           "");
    }
  }

  long to_long(std::size_t k, const std::string& what) const {
    if (k >= tokens_.size()) {
      fail(fmt::format("missing {} (line '{}')", what, text_), "");
    }
    const std::string& tok = tokens_[k];
    std::size_t used = 0;
    long value = 0;
    try {
      value = std::stol(tok, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != tok.size() || tok.empty()) {
      fail(fmt::format("{} must be an integer, got '{}'", what, tok), "");
    }
    return value;
  }

  double to_double(std::size_t k, const std::string& what) const {
    if (k >= tokens_.size()) {
      fail(fmt::format("missing {} (line '{}')", what, text_), "");
    }
    const std::string& tok = tokens_[k];
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(tok, &used);
    } catch (const std::out_of_range&) {
      fail(fmt::format("{} is out of the range of a double, got '{}'", what, tok), "");
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != tok.size() || tok.empty()) {
      fail(fmt::format("{} must be a number, got '{}'", what, tok), "");
    }
    if (!std::isfinite(value)) {
      fail(fmt::format("{} must be finite, got '{}'", what, tok), "check the mesh file");
    }
    return value;
  }

 private:
  std::string path_;
  char comment_;
  std::ifstream in_;
  int line_ = 0;
  std::vector<std::string> tokens_;
  std::string text_;
};

// One tetrahedron as read from a file, with the file position for messages.
struct RawTet {
  std::array<long, 4> nodes;  // file node tags
  long element_tag;
  int line;
  int tag;
};

long pack_physical(long dim, long tag) { return dim * (1L << 24) + tag; }

// Builds the TetMesh from file data: maps node tags to compact indices (dropping nodes used by
// no tet), checks orientation and volume with the file line, then lets TetMesh validate the rest.
TaggedTetMesh build_mesh(const std::string& path,
                         const std::vector<std::pair<long, Vec3>>& file_nodes,
                         const std::unordered_map<long, int>& node_line, std::vector<RawTet> tets,
                         const std::vector<long>& fixed_tags, bool reorient,
                         std::map<long, std::string> names) {
  if (tets.empty()) {
    throw InvalidInput(fmt::format(
        "{}: the file contains no 4-node tetrahedra ({} nodes); mesh the volume (Gmsh: -3) and "
        "save linear elements",
        path, file_nodes.size()));
  }
  std::unordered_map<long, std::size_t> position;  // tag -> position in file_nodes
  for (std::size_t k = 0; k < file_nodes.size(); ++k) position[file_nodes[k].first] = k;
  std::vector<int> index(file_nodes.size(), -1);
  for (const RawTet& t : tets) {
    for (long tag : t.nodes) {
      const auto it = position.find(tag);
      if (it == position.end()) {
        throw InvalidInput(fmt::format(
            "{}:{}: element {} refers to node {}, which is not defined in the node section; "
            "check the node numbering",
            path, t.line, t.element_tag, tag));
      }
      index[it->second] = 0;
    }
  }
  PointMatrix nodes;
  int count = 0;
  for (std::size_t k = 0; k < file_nodes.size(); ++k) {
    if (index[k] == 0) index[k] = count++;
  }
  nodes.resize(count, 3);
  for (std::size_t k = 0; k < file_nodes.size(); ++k) {
    if (index[k] >= 0) nodes.row(index[k]) = file_nodes[k].second.transpose();
  }
  TetMatrix tet_matrix(static_cast<Eigen::Index>(tets.size()), 4);
  std::vector<int> tags(tets.size());
  for (std::size_t e = 0; e < tets.size(); ++e) {
    RawTet& t = tets[e];
    std::array<int, 4> v{};
    for (std::size_t k = 0; k < 4; ++k) v[k] = index[position.at(t.nodes[k])];
    const double volume =
        signed_tet_volume(nodes.row(v[0]).transpose(), nodes.row(v[1]).transpose(),
                          nodes.row(v[2]).transpose(), nodes.row(v[3]).transpose());
    if (volume < 0.0 && reorient) std::swap(v[2], v[3]);
    if (volume < 0.0 && !reorient) {
      throw InvalidInput(fmt::format(
          "{}:{}: element {} ({} {} {} {}) is inverted (signed volume {:.6g} m^3); fix the mesh "
          "or read it with reorient = true if the file uses the opposite node order",
          path, t.line, t.element_tag, t.nodes[0], t.nodes[1], t.nodes[2], t.nodes[3], volume));
    }
    double longest = 0.0;
    for (std::size_t a = 0; a < 4; ++a) {
      for (std::size_t b = a + 1; b < 4; ++b) {
        longest = std::max(longest, (nodes.row(v[a]) - nodes.row(v[b])).norm());
      }
    }
    if (!(std::abs(volume) > 1e-12 * longest * longest * longest)) {
      throw InvalidInput(fmt::format(
          "{}:{}: element {} ({} {} {} {}) has zero volume ({:.6g} m^3, longest edge {:.6g} m); "
          "remove degenerate elements",
          path, t.line, t.element_tag, t.nodes[0], t.nodes[1], t.nodes[2], t.nodes[3], volume,
          longest));
    }
    for (std::size_t k = 0; k < 4; ++k)
      tet_matrix(static_cast<Eigen::Index>(e), static_cast<Eigen::Index>(k)) = v[k];
    tags[e] = t.tag;
  }
  std::vector<int> fixed;
  for (long tag : fixed_tags) {
    const auto it = position.find(tag);
    if (it != position.end() && index[it->second] >= 0) fixed.push_back(index[it->second]);
  }
  (void)node_line;
  try {
    return TaggedTetMesh{TetMesh(std::move(nodes), std::move(tet_matrix), std::move(fixed)),
                         std::move(tags), std::move(names)};
  } catch (const InvalidInput& e) {
    throw InvalidInput(fmt::format("{}: {}", path, e.what()));
  }
}

// Reads "$PhysicalNames" (the reader is on its header line).
std::map<long, std::string> read_physical_names(LineReader& in) {
  std::map<long, std::string> names;
  in.require_next("the number of physical names");
  const long n = in.to_long(0, "the number of physical names");
  for (long k = 0; k < n; ++k) {
    in.require_next("a physical name line 'dim tag \"name\"'");
    const long dim = in.to_long(0, "the physical group dimension");
    const long tag = in.to_long(1, "the physical group tag");
    const std::string& text = in.text();
    const auto open = text.find('"');
    const auto close = text.rfind('"');
    if (open == std::string::npos || close == open) {
      in.fail(fmt::format("physical name must be quoted, got '{}'", text), "");
    }
    names[pack_physical(dim, tag)] = text.substr(open + 1, close - open - 1);
  }
  in.require_next("$EndPhysicalNames");
  if (in.token(0) != "$EndPhysicalNames") {
    in.fail(fmt::format("expected $EndPhysicalNames, got '{}'", in.token(0)),
            "the number of physical names does not match the entries");
  }
  return names;
}

void skip_section(LineReader& in, const std::string& name) {
  const std::string end = "$End" + name.substr(1);
  while (true) {
    in.require_next(end);
    if (in.token(0) == end) return;
  }
}

void expect_end(LineReader& in, const std::string& end) {
  in.require_next(end);
  if (in.token(0) != end) {
    in.fail(fmt::format("expected {}, got '{}'", end, in.text()),
            "the section has more entries than its header announces");
  }
}

}  // namespace

TaggedTetMesh read_gmsh(const std::string& path, const GmshReadOptions& options) {
  LineReader in(path, '\0');
  std::map<long, std::string> names;
  // entity (dim, tag) -> physical tags (format 4.1)
  std::map<long, std::vector<long>> entity_physicals;
  std::vector<std::pair<long, Vec3>> nodes;
  std::unordered_map<long, int> node_line;
  std::vector<RawTet> tets;
  // every element: its node tags and physical tags (for the fixed group)
  std::vector<std::pair<std::vector<long>, std::vector<long>>> element_groups;
  int version = 0;  // 41 or 22
  bool have_nodes = false;
  bool have_elements = false;

  while (in.next()) {
    const std::string section = in.token(0);
    if (section == "$MeshFormat") {
      in.require_next("the mesh format line 'version file-type data-size'");
      const std::string v = in.token(0);
      if (v == "4.1") {
        version = 41;
      } else if (v == "2.2") {
        version = 22;
      } else {
        in.fail(fmt::format("unsupported Gmsh format version '{}'", v),
                "save as version 4.1 or 2.2 (Gmsh: -format msh41 or msh22)");
      }
      if (in.to_long(1, "the file type") != 0) {
        in.fail(fmt::format("binary Gmsh files are not supported (file type {})", in.token(1)),
                "save as ASCII (Gmsh: uncheck 'save binary')");
      }
      expect_end(in, "$EndMeshFormat");
    } else if (version == 0) {
      in.fail(fmt::format("expected $MeshFormat first, got '{}'", section),
              "is this a Gmsh .msh file?");
    } else if (section == "$PhysicalNames") {
      names = read_physical_names(in);
    } else if (section == "$Entities" && version == 41) {
      in.require_next("the entity counts");
      in.require_tokens(4, "the entity counts 'numPoints numCurves numSurfaces numVolumes'");
      std::array<long, 4> counts{};
      for (std::size_t d = 0; d < 4; ++d) counts[d] = in.to_long(d, "an entity count");
      for (long dim = 0; dim < 4; ++dim) {
        for (long k = 0; k < counts[static_cast<std::size_t>(dim)]; ++k) {
          in.require_next("an entity line");
          const long tag = in.to_long(0, "the entity tag");
          const std::size_t at = dim == 0 ? 4 : 7;  // after X Y Z or the bounding box
          const long np = in.to_long(at, "the number of physical tags");
          std::vector<long> phys;
          for (long p = 0; p < np; ++p) {
            phys.push_back(
                std::labs(in.to_long(at + 1 + static_cast<std::size_t>(p), "a physical tag")));
          }
          entity_physicals[pack_physical(dim, tag)] = phys;
        }
      }
      expect_end(in, "$EndEntities");
    } else if (section == "$Nodes") {
      have_nodes = true;
      in.require_next("the node section header");
      if (version == 41) {
        in.require_tokens(4, "'numEntityBlocks numNodes minNodeTag maxNodeTag'");
        const long blocks = in.to_long(0, "the number of node blocks");
        for (long b = 0; b < blocks; ++b) {
          in.require_next("a node block header");
          in.require_tokens(4, "'entityDim entityTag parametric numNodesInBlock'");
          const long dim = in.to_long(0, "the entity dimension");
          const long parametric = in.to_long(2, "the parametric flag");
          const long count = in.to_long(3, "the number of nodes in the block");
          std::vector<std::pair<long, int>> tags;
          for (long k = 0; k < count; ++k) {
            in.require_next("a node tag");
            tags.emplace_back(in.to_long(0, "the node tag"), in.line());
          }
          for (long k = 0; k < count; ++k) {
            in.require_next("node coordinates 'x y z'");
            const std::size_t expected = 3 + (parametric != 0 ? static_cast<std::size_t>(dim) : 0);
            in.require_tokens(expected, "node coordinates");
            const Vec3 x(in.to_double(0, "coordinate x"), in.to_double(1, "coordinate y"),
                         in.to_double(2, "coordinate z"));
            nodes.emplace_back(tags[static_cast<std::size_t>(k)].first, x);
            node_line[tags[static_cast<std::size_t>(k)].first] = in.line();
          }
        }
      } else {
        const long count = in.to_long(0, "the number of nodes");
        for (long k = 0; k < count; ++k) {
          in.require_next("a node line 'tag x y z'");
          in.require_tokens(4, "a node line 'tag x y z'");
          const long tag = in.to_long(0, "the node tag");
          nodes.emplace_back(tag,
                             Vec3(in.to_double(1, "coordinate x"), in.to_double(2, "coordinate y"),
                                  in.to_double(3, "coordinate z")));
          node_line[tag] = in.line();
        }
      }
      expect_end(in, "$EndNodes");
    } else if (section == "$Elements") {
      have_elements = true;
      in.require_next("the element section header");
      if (version == 41) {
        in.require_tokens(4, "'numEntityBlocks numElements minElementTag maxElementTag'");
        const long blocks = in.to_long(0, "the number of element blocks");
        for (long b = 0; b < blocks; ++b) {
          in.require_next("an element block header");
          in.require_tokens(4, "'entityDim entityTag elementType numElementsInBlock'");
          const long dim = in.to_long(0, "the entity dimension");
          const long entity = in.to_long(1, "the entity tag");
          const long type = in.to_long(2, "the element type");
          const long count = in.to_long(3, "the number of elements in the block");
          const auto found = entity_physicals.find(pack_physical(dim, entity));
          const std::vector<long> phys =
              found == entity_physicals.end() ? std::vector<long>{} : found->second;
          for (long k = 0; k < count; ++k) {
            in.require_next("an element line 'tag node...'");
            const long tag = in.to_long(0, "the element tag");
            std::vector<long> enodes;
            for (std::size_t j = 1; j < in.size(); ++j)
              enodes.push_back(in.to_long(j, "a node tag"));
            if (type == 4) {
              if (enodes.size() != 4) {
                in.fail(fmt::format("tetrahedron {} must have 4 nodes, got {}", tag, enodes.size()),
                        "");
              }
              tets.push_back(RawTet{{enodes[0], enodes[1], enodes[2], enodes[3]},
                                    tag,
                                    in.line(),
                                    phys.empty() ? 0 : static_cast<int>(phys.front())});
            }
            element_groups.emplace_back(std::move(enodes), phys);
          }
        }
      } else {
        const long count = in.to_long(0, "the number of elements");
        for (long k = 0; k < count; ++k) {
          in.require_next("an element line 'tag type ntags tags... nodes...'");
          in.require_tokens(3, "an element line 'tag type ntags ...'");
          const long tag = in.to_long(0, "the element tag");
          const long type = in.to_long(1, "the element type");
          const long ntags = in.to_long(2, "the number of element tags");
          const std::size_t first_node = 3 + static_cast<std::size_t>(std::max(0L, ntags));
          if (in.size() < first_node) {
            in.fail(fmt::format("element {} announces {} tags but the line has only {} values", tag,
                                ntags, in.size()),
                    "");
          }
          std::vector<long> phys;
          if (ntags >= 1) phys.push_back(std::labs(in.to_long(3, "the physical tag")));
          std::vector<long> enodes;
          for (std::size_t j = first_node; j < in.size(); ++j) {
            enodes.push_back(in.to_long(j, "a node tag"));
          }
          // physical tags in 2.2 are per element; dimension from the type
          if (type == 4) {
            if (enodes.size() != 4) {
              in.fail(fmt::format("tetrahedron {} must have 4 nodes, got {}", tag, enodes.size()),
                      "");
            }
            tets.push_back(RawTet{{enodes[0], enodes[1], enodes[2], enodes[3]},
                                  tag,
                                  in.line(),
                                  phys.empty() ? 0 : static_cast<int>(phys.front())});
          }
          element_groups.emplace_back(std::move(enodes), phys);
        }
      }
      expect_end(in, "$EndElements");
    } else if (section.size() > 1 && section[0] == '$') {
      skip_section(in, section);
    } else {
      in.fail(fmt::format("expected a section header '$Name', got '{}'", in.text()), "");
    }
  }
  if (version == 0) {
    throw InvalidInput(fmt::format("{}: no $MeshFormat section; is this a Gmsh .msh file?", path));
  }
  if (!have_nodes || !have_elements) {
    throw InvalidInput(fmt::format("{}: missing the {} section; save the mesh with Gmsh", path,
                                   have_nodes ? "$Elements" : "$Nodes"));
  }

  // fixed group: every physical tag (of any dimension) with the requested name
  std::vector<long> fixed_tags;
  if (!options.fixed_group.empty()) {
    std::vector<long> group_tags;
    std::string available;
    for (const auto& [key, name] : names) {
      if (name == options.fixed_group) group_tags.push_back(key % (1L << 24));
      available += (available.empty() ? "'" : ", '") + name + "'";
    }
    if (group_tags.empty() && options.require_fixed_group) {
      throw InvalidInput(fmt::format(
          "{}: no physical group named '{}' (groups: {}); tag the fixed core with Physical "
          "Surface(\"{}\") or Physical Volume(\"{}\")",
          path, options.fixed_group, available.empty() ? "none" : available, options.fixed_group,
          options.fixed_group));
    }
    for (const auto& [enodes, phys] : element_groups) {
      const bool in_group = std::any_of(phys.begin(), phys.end(), [&](long p) {
        return std::find(group_tags.begin(), group_tags.end(), p) != group_tags.end();
      });
      if (in_group) fixed_tags.insert(fixed_tags.end(), enodes.begin(), enodes.end());
    }
    if (!group_tags.empty() && fixed_tags.empty() && options.require_fixed_group) {
      throw InvalidInput(
          fmt::format("{}: the physical group '{}' has no elements; save all elements of the group",
                      path, options.fixed_group));
    }
  }
  return build_mesh(path, nodes, node_line, std::move(tets), fixed_tags, options.reorient,
                    std::move(names));
}

TaggedTetMesh read_tetgen(const std::string& node_path, const std::string& ele_path,
                          const TetgenReadOptions& options) {
  std::vector<std::pair<long, Vec3>> nodes;
  std::unordered_map<long, int> node_line;
  std::vector<long> fixed_tags;
  long base = 0;
  {
    LineReader in(node_path, '#');
    in.require_next("the header '<#points> <dimension> <#attributes> <#markers>'");
    const long count = in.to_long(0, "the number of points");
    const long dim = in.size() > 1 ? in.to_long(1, "the dimension") : 3;
    const long attributes = in.size() > 2 ? in.to_long(2, "the number of attributes") : 0;
    const long markers = in.size() > 3 ? in.to_long(3, "the boundary marker flag") : 0;
    if (count <= 0)
      in.fail(fmt::format("the number of points must be positive, got {}", count), "");
    if (dim != 3) in.fail(fmt::format("the dimension must be 3, got {}", dim), "");
    if (options.fixed_marker && markers == 0) {
      in.fail("the file has no boundary markers, but fixed nodes are selected by marker",
              "write the .node file with markers (TetGen keeps them by default)");
    }
    for (long k = 0; k < count; ++k) {
      in.require_next("a point line '<#> <x> <y> <z> ...'");
      const std::size_t expected =
          4 + static_cast<std::size_t>(std::max(0L, attributes)) + (markers != 0 ? 1U : 0U);
      in.require_tokens(expected, "a point line '<#> <x> <y> <z> [attributes] [marker]'");
      const long tag = in.to_long(0, "the point number");
      if (k == 0) base = tag;
      if (tag != base + k) {
        in.fail(fmt::format("point number {} out of sequence (expected {})", tag, base + k),
                "points must be numbered consecutively");
      }
      nodes.emplace_back(tag, Vec3(in.to_double(1, "coordinate x"), in.to_double(2, "coordinate y"),
                                   in.to_double(3, "coordinate z")));
      node_line[tag] = in.line();
      if (markers != 0 && options.fixed_marker) {
        const long marker = in.to_long(expected - 1, "the boundary marker");
        if (marker == *options.fixed_marker) fixed_tags.push_back(tag);
      }
    }
    if (options.fixed_marker && fixed_tags.empty()) {
      throw InvalidInput(
          fmt::format("{}: no node has the fixed boundary marker {}; mark the fixed core's facets",
                      node_path, *options.fixed_marker));
    }
  }
  std::vector<RawTet> tets;
  {
    LineReader in(ele_path, '#');
    in.require_next("the header '<#tetrahedra> <nodes per tet> <#attributes>'");
    const long count = in.to_long(0, "the number of tetrahedra");
    const long per = in.size() > 1 ? in.to_long(1, "the number of nodes per tetrahedron") : 4;
    const long attributes = in.size() > 2 ? in.to_long(2, "the number of attributes") : 0;
    if (count <= 0) {
      in.fail(fmt::format("the number of tetrahedra must be positive, got {}", count), "");
    }
    if (per != 4 && per != 10) {
      in.fail(fmt::format("nodes per tetrahedron must be 4 or 10, got {}", per), "");
    }
    for (long k = 0; k < count; ++k) {
      in.require_next("a tetrahedron line '<#> <n1> <n2> <n3> <n4> ...'");
      const std::size_t expected = 1 + static_cast<std::size_t>(per + std::max(0L, attributes));
      in.require_tokens(expected, "a tetrahedron line '<#> <nodes> [attributes]'");
      RawTet t{};
      t.element_tag = in.to_long(0, "the tetrahedron number");
      t.line = in.line();
      for (std::size_t j = 0; j < 4; ++j) {
        t.nodes[j] = in.to_long(1 + j, "a node index");
        if (t.nodes[j] < base || t.nodes[j] >= base + static_cast<long>(nodes.size())) {
          in.fail(
              fmt::format("tetrahedron {} refers to node {}, out of range [{}, {}]", t.element_tag,
                          t.nodes[j], base, base + static_cast<long>(nodes.size()) - 1),
              "check that .node and .ele belong together");
        }
      }
      t.tag = attributes > 0 ? static_cast<int>(in.to_double(static_cast<std::size_t>(1 + per),
                                                             "the region attribute"))
                             : 0;
      tets.push_back(t);
    }
  }
  return build_mesh(ele_path, nodes, node_line, std::move(tets), fixed_tags, options.reorient, {});
}

}  // namespace softgrasp::fem
