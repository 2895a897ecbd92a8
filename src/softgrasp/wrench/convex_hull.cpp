// The only file that includes Qhull.
#include "softgrasp/wrench/convex_hull.hpp"

#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <sstream>

#include <Eigen/SVD>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace softgrasp {
namespace {

// Qhull writes its messages to a FILE*; an in-memory stream keeps them ours.
class MemoryStream {
 public:
  MemoryStream() : file_(open_memstream(&buffer_, &size_)) {}
  ~MemoryStream() {
    if (file_ != nullptr) std::fclose(file_);
    std::free(buffer_);
  }
  MemoryStream(const MemoryStream&) = delete;
  MemoryStream& operator=(const MemoryStream&) = delete;
  FILE* file() const { return file_; }
  std::string text() {
    std::fflush(file_);
    return buffer_ != nullptr ? std::string(buffer_, size_) : std::string();
  }

 private:
  char* buffer_ = nullptr;
  size_t size_ = 0;
  FILE* file_;
};

std::string first_error_line(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.find("QH") != std::string::npos) return line;
  }
  return text.substr(0, text.find('\n'));
}

}  // namespace

ConvexHull compute_convex_hull(const RowMatrixXd& points) {
  ConvexHull hull;
  const auto dim = static_cast<int>(points.cols());
  const auto count = static_cast<int>(points.rows());
  if (dim < 2 || count < dim + 1) {
    hull.message = "convex hull needs at least d+1 points in d >= 2 dimensions";
    return hull;
  }
  std::vector<coordT> coords(points.data(), points.data() + points.size());
  MemoryStream out;
  MemoryStream err;
  qhT qh_storage;
  qhT* qh = &qh_storage;
  qh_zero(qh, err.file());
  char options[] = "qhull Qt FA";
  const int exitcode =
      qh_new_qhull(qh, dim, count, coords.data(), False, options, out.file(), err.file());
  if (exitcode == qh_ERRnone) {
    hull.ok = true;
    hull.volume = qh->totvol;
    std::vector<std::pair<std::vector<double>, double>> planes;
    facetT* facet;
    FORALLfacets {
      std::vector<double> normal(facet->normal, facet->normal + dim);
      planes.emplace_back(std::move(normal), -facet->offset);
    }
    hull.normals.resize(static_cast<Eigen::Index>(planes.size()), dim);
    hull.offsets.resize(static_cast<Eigen::Index>(planes.size()));
    for (size_t f = 0; f < planes.size(); ++f) {
      for (int k = 0; k < dim; ++k) hull.normals(static_cast<Eigen::Index>(f), k) = planes[f].first[k];
      hull.offsets[static_cast<Eigen::Index>(f)] = planes[f].second;
    }
    vertexT* vertex;
    FORALLvertices { hull.vertices.push_back(qh_pointid(qh, vertex->point)); }
    std::sort(hull.vertices.begin(), hull.vertices.end());
  } else {
    hull.message = "Qhull: " + first_error_line(err.text());
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0;
  int totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return hull;
}

AffineSpan compute_affine_span(const RowMatrixXd& points) {
  AffineSpan span;
  const Eigen::Index d = points.cols();
  span.origin = points.row(0).transpose();
  if (points.rows() < 2) {
    span.basis.resize(0, d);
    return span;
  }
  const RowMatrixXd centered = points.rowwise() - points.row(0);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(centered, Eigen::ComputeThinV);
  const Eigen::VectorXd& s = svd.singularValues();
  const double threshold = 1e-9 * std::max(s.size() > 0 ? s[0] : 0.0, 1e-300);
  Eigen::Index rank = 0;
  while (rank < s.size() && s[rank] > threshold) ++rank;
  span.basis = svd.matrixV().leftCols(rank).transpose();
  return span;
}

}  // namespace softgrasp
