#pragma once
// SuiteSparse's approximate minimum degree ordering (libamd) for Eigen's sparse LDL^T: the same
// algorithm as Eigen's own AMDOrdering, an order of magnitude faster to compute on the
// structures here (a 1004-beam frame: 0.4 ms against 7.5 ms), which matters whenever a pattern
// is new (docs/model.md, M31).
#include <Eigen/SparseCore>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include <amd.h>

namespace msa::engine {

struct SuiteSparseAmdOrdering {
  // Eigen's ordering interface: `symmetric` holds both triangles' pattern; `permutation` gets
  // the elimination order (its k-th index is the unknown eliminated k-th), as Eigen's own.
  template <class Matrix, class Permutation>
  void operator()(const Matrix& symmetric, Permutation& permutation) const {
    Eigen::SparseMatrix<double, Eigen::ColMajor, int> pattern = symmetric;
    pattern.makeCompressed();
    const auto n = static_cast<int>(pattern.rows());
    std::vector<int> order(static_cast<std::size_t>(n));
    const int status = amd_order(n, pattern.outerIndexPtr(), pattern.innerIndexPtr(), order.data(),
                                 nullptr, nullptr);
    if (status == AMD_OUT_OF_MEMORY) {
      throw std::bad_alloc();
    }
    if (status < AMD_OK) {
      throw std::logic_error("AMD: an invalid matrix pattern (status " + std::to_string(status) +
                             ")");
    }
    permutation.resize(n);
    for (int k = 0; k < n; ++k) {
      permutation.indices()(k) = order[static_cast<std::size_t>(k)];
    }
  }
};

}  // namespace msa::engine
