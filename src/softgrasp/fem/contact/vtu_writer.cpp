#include "softgrasp/fem/contact/vtu_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "softgrasp/core/error.hpp"

namespace softgrasp::fem {
namespace {

void write_grid(const std::string& path, const TetMesh& mesh, const ElasticMaterial* material,
                const PlaneContactResult* result, const MaterialField* field = nullptr) {
  const Eigen::Index n = mesh.num_nodes();
  if (result != nullptr &&
      (result->displacement.rows() != n || result->traction.size() != n ||
       result->gap.size() != n || static_cast<Eigen::Index>(result->in_contact.size()) != n)) {
    throw InvalidInput(fmt::format(
        "write_vtu: the contact result has {} nodes but the mesh has {}; pass the mesh that was "
        "solved",
        result->displacement.rows(), n));
  }
  std::ofstream out(path);
  if (!out) {
    throw InvalidInput(
        fmt::format("{}: cannot open the file for writing; check the directory", path));
  }
  out.precision(17);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
         "  <UnstructuredGrid>\n";
  out << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << mesh.num_tets() << "\">\n";
  out << "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" "
         "format=\"ascii\">\n";
  for (Eigen::Index i = 0; i < n; ++i) {
    out << "          " << mesh.nodes()(i, 0) << ' ' << mesh.nodes()(i, 1) << ' '
        << mesh.nodes()(i, 2) << '\n';
  }
  out << "        </DataArray>\n      </Points>\n      <Cells>\n";
  out << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) {
    out << "          " << mesh.tets()(t, 0) << ' ' << mesh.tets()(t, 1) << ' ' << mesh.tets()(t, 2)
        << ' ' << mesh.tets()(t, 3) << '\n';
  }
  out << "        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" "
         "format=\"ascii\">\n";
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) out << "          " << 4 * (t + 1) << '\n';
  out << "        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" "
         "format=\"ascii\">\n";
  for (Eigen::Index t = 0; t < mesh.num_tets(); ++t) out << "          10\n";
  out << "        </DataArray>\n      </Cells>\n";

  out << "      <PointData>\n";
  out << "        <DataArray type=\"Int32\" Name=\"fixed\" format=\"ascii\">\n";
  for (Eigen::Index i = 0; i < n; ++i) {
    out << "          " << (mesh.is_fixed(static_cast<int>(i)) ? 1 : 0) << '\n';
  }
  out << "        </DataArray>\n";
  if (result != nullptr) {
    std::vector<char> surface(static_cast<std::size_t>(n), 0);
    for (int i : mesh.boundary_nodes()) surface[static_cast<std::size_t>(i)] = 1;
    out << "        <DataArray type=\"Float64\" Name=\"displacement\" NumberOfComponents=\"3\" "
           "format=\"ascii\">\n";
    for (Eigen::Index i = 0; i < n; ++i) {
      out << "          " << result->displacement(i, 0) << ' ' << result->displacement(i, 1) << ' '
          << result->displacement(i, 2) << '\n';
    }
    out << "        </DataArray>\n        <DataArray type=\"Float64\" Name=\"traction\" "
           "format=\"ascii\">\n";
    for (Eigen::Index i = 0; i < n; ++i) out << "          " << result->traction(i) << '\n';
    out << "        </DataArray>\n        <DataArray type=\"Float64\" Name=\"gap\" "
           "format=\"ascii\">\n";
    for (Eigen::Index i = 0; i < n; ++i) {
      if (surface[static_cast<std::size_t>(i)]) {
        out << "          " << result->gap(i) << '\n';
      } else {
        out << "          NaN\n";
      }
    }
    out << "        </DataArray>\n        <DataArray type=\"Int32\" Name=\"contact\" "
           "format=\"ascii\">\n";
    for (Eigen::Index i = 0; i < n; ++i) {
      out << "          " << (result->in_contact[static_cast<std::size_t>(i)] ? 1 : 0) << '\n';
    }
    out << "        </DataArray>\n";
  }
  out << "      </PointData>\n";
  if (result != nullptr && material != nullptr) {
    Eigen::VectorXd vm = von_mises(tet_stresses(mesh, *material, result->displacement));
    if (field != nullptr) {
      // each tet with its own material (the stress of material k taken on the tets of k)
      for (std::size_t k = 1; k < field->materials.size(); ++k) {
        const Eigen::VectorXd vk =
            von_mises(tet_stresses(mesh, field->materials[k], result->displacement));
        for (Eigen::Index t = 0; t < vm.size(); ++t) {
          if (field->tet_material[static_cast<std::size_t>(t)] == static_cast<int>(k)) {
            vm(t) = vk(t);
          }
        }
      }
    }
    out << "      <CellData>\n        <DataArray type=\"Float64\" Name=\"von_mises\" "
           "format=\"ascii\">\n";
    for (Eigen::Index t = 0; t < vm.size(); ++t) out << "          " << vm(t) << '\n';
    out << "        </DataArray>\n";
    if (field != nullptr) {
      out << "        <DataArray type=\"Int32\" Name=\"material\" format=\"ascii\">\n";
      for (int k : field->tet_material) out << "          " << k << '\n';
      out << "        </DataArray>\n";
    }
    out << "      </CellData>\n";
  }
  out << "    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  out.flush();
  if (!out) {
    throw InvalidInput(fmt::format("{}: writing failed (disk full?)", path));
  }
}

}  // namespace

void write_vtu(const std::string& path, const TetMesh& mesh, const ElasticMaterial& material,
               const PlaneContactResult& result) {
  write_grid(path, mesh, &material, &result);
}

void write_vtu(const std::string& path, const TetMesh& mesh, const MaterialField& materials,
               const PlaneContactResult& result) {
  validate(materials, mesh, "write_vtu: materials");
  write_grid(path, mesh, &materials.materials.front(), &result, &materials);
}

void write_vtu(const std::string& path, const TetMesh& mesh) {
  write_grid(path, mesh, nullptr, nullptr);
}

std::string pvd_collection(const std::vector<std::pair<double, std::string>>& entries) {
  if (entries.empty()) throw InvalidInput("pvd_collection: no .vtu files");
  std::string text =
      "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
      "byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& [step, file] = entries[i];
    if (!std::isfinite(step)) {
      throw InvalidInput(fmt::format("pvd_collection: step {} is not finite ({})", i, step));
    }
    if (file.empty() || file.find_first_of("\"<>&") != std::string::npos) {
      throw InvalidInput(fmt::format("pvd_collection: file name {} is empty or has one of \"<>& "
                                     "(\"{}\")",
                                     i, file));
    }
    text += fmt::format("    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                        step, file);
  }
  text += "  </Collection>\n</VTKFile>\n";
  return text;
}

}  // namespace softgrasp::fem
