#include "msa/engine/stiffness.hpp"

#include "msa/errors.hpp"

namespace msa::engine {

std::string to_string(Solver solver) {
  return solver == Solver::dense ? "dense" : "fast";
}

Matrix6d cartesian_stiffness(const Model& model, Data& data, Solver solver) {
  return solver == Solver::dense ? cartesian_stiffness_dense(model, data)
                                 : cartesian_stiffness_fast(model);
}

Matrix6d parallel_stiffness(const std::vector<Model>& chains, std::vector<Data>& data,
                            Solver solver) {
  if (chains.empty() || data.size() != chains.size()) {
    throw InvalidInput(
        "parallel chains", "at least one chain and one Data per chain",
        std::to_string(chains.size()) + " chains, " + std::to_string(data.size()) + " Data");
  }
  const Vector3d& platform_point = chains.front().position(chains.front().output_node());
  Matrix6d K = Matrix6d::Zero();
  for (std::size_t i = 0; i < chains.size(); ++i) {
    const Vector3d& p = chains[i].position(chains[i].output_node());
    if ((p - platform_point).norm() > 1e-12) {
      throw InvalidInput("output node of chain " + std::to_string(i + 1),
                         "the common platform point of chain 1", "a different point");
    }
    K += cartesian_stiffness(chains[i], data[i], solver);  // eq. (10)
  }
  return K;
}

}  // namespace msa::engine
