#include "lib/model/damping.hpp"

#include <fmt/format.h>

#include <cmath>
#include <utility>
#include <vector>

#include "lib/core/errors.hpp"
#include "lib/model/modal_analysis.hpp"

namespace abut::inline model {

RayleighDamping RayleighDamping::fromRatios(double w1, double z1, double w2, double z2) {
  auto check = [](const char* f, double v, bool ok, const char* expected) {
    if (!ok) throw InputError("<api>", fmt::format("RayleighDamping.{}", f), fmt::format("{}", v), expected);
  };
  check("omega1", w1, std::isfinite(w1) && w1 > 0, "a circular frequency > 0 [rad/s]");
  check("omega2", w2, std::isfinite(w2) && w2 > 0 && w2 != w1, "a circular frequency > 0 [rad/s] != omega1");
  check("zeta1", z1, std::isfinite(z1) && z1 >= 0, "a damping ratio >= 0");
  check("zeta2", z2, std::isfinite(z2) && z2 >= 0, "a damping ratio >= 0");
  RayleighDamping r;
  const double d = w2 * w2 - w1 * w1;
  r.alpha = 2.0 * w1 * w2 * (z1 * w2 - z2 * w1) / d;
  r.beta = 2.0 * (z2 * w2 - z1 * w1) / d;
  if (r.alpha < 0 || r.beta < 0)
    throw InputError("<api>", "RayleighDamping.fromRatios",
                     fmt::format("alpha = {:.6g}, beta = {:.6g} from ({}, {}), ({}, {})", r.alpha, r.beta, w1, z1, w2, z2),
                     "targets giving alpha >= 0 and beta >= 0 (negative damping elsewhere in the spectrum)");
  return r;
}

Matrix rayleighDampingMatrix(const Matrix& K, const Matrix& M, const RayleighDamping& r) {
  if (!(std::isfinite(r.alpha) && r.alpha >= 0 && std::isfinite(r.beta) && r.beta >= 0))
    throw InputError("<api>", "RayleighDamping", fmt::format("alpha = {}, beta = {}", r.alpha, r.beta),
                     "finite alpha >= 0 and beta >= 0");
  return r.alpha * M + r.beta * K;
}

Matrix modalDampingMatrix(const Matrix& K, const Matrix& M, const ModalDamping& modal) {
  const Eigen::Index n = K.rows();
  const auto nr = static_cast<Eigen::Index>(modal.ratios.size());
  if (nr != 1 && nr != n)
    throw InputError("<api>", "ModalDamping.ratios", fmt::format("{} ratios", nr),
                     fmt::format("1 ratio (all modes) or {} (one per mode)", n));
  for (Eigen::Index i = 0; i < nr; ++i) {
    const double z = modal.ratios[static_cast<std::size_t>(i)];
    if (!(std::isfinite(z) && z >= 0 && z < 1))
      throw InputError("<api>", fmt::format("ModalDamping.ratios[{}]", i), fmt::format("{}", z), "a ratio in [0, 1)");
  }
  const ModalResult modes = ModalAnalysis(K, M, Matrix());
  Vector c(n);
  for (Eigen::Index i = 0; i < n; ++i) c(i) = 2.0 * modal.ratios[static_cast<std::size_t>(nr == 1 ? 0 : i)] * modes.omega(i);
  const Matrix MPhi = M * modes.shapes;
  Matrix C = MPhi * c.asDiagonal() * MPhi.transpose();
  return 0.5 * (C + C.transpose());
}

namespace {

// The damping block of one structure from the blocks of K_eff and M (dense, O(block)).
Matrix structureDamping(const ReducedModel& model, const SparseMatrix& K_eff, StructureId structure,
                        const DampingModel& damping) {
  const Matrix K = model.block(K_eff, structure);
  const Matrix M = model.block(model.M, structure);
  return std::holds_alternative<RayleighDamping>(damping)
             ? rayleighDampingMatrix(K, M, std::get<RayleighDamping>(damping))
             : modalDampingMatrix(K, M, std::get<ModalDamping>(damping));
}

// Replaces the diagonal blocks of model.C on the given ranges, in one pass over C.
void ReplaceBlocks(ReducedModel& model, const std::vector<std::pair<DofRange, Matrix>>& blocks) {
  std::vector<int> block_of(static_cast<std::size_t>(model.size()), -1);
  for (std::size_t b = 0; b < blocks.size(); ++b)
    for (int k = 0; k < blocks[b].first.count; ++k)
      block_of[static_cast<std::size_t>(blocks[b].first.offset + k)] = static_cast<int>(b);
  std::vector<Triplet> t;
  for (int c = 0; c < model.C.outerSize(); ++c)
    for (SparseMatrix::InnerIterator it(model.C, c); it; ++it) {
      const int b = block_of[static_cast<std::size_t>(it.row())];
      const bool inside = b >= 0 && b == block_of[static_cast<std::size_t>(it.col())];
      if (!inside) t.emplace_back(it.row(), it.col(), it.value());
    }
  for (const auto& [r, Cs] : blocks)
    for (int j = 0; j < r.count; ++j)
      for (int i = 0; i < r.count; ++i)
        if (Cs(i, j) != 0.0) t.emplace_back(r.offset + i, r.offset + j, Cs(i, j));
  SparseMatrix C(model.size(), model.size());
  C.setFromTriplets(t.begin(), t.end());
  model.C = C;
}

}  // namespace

void SetDamping(ReducedModel& model, StructureId structure, const DampingModel& damping) {
  const DofRange r = model.range(structure);
  ReplaceBlocks(model, {{r, structureDamping(model, model.effectiveStiffness(), structure, damping)}});
}

void SetDamping(ReducedModel& model, const DampingModel& damping) {
  // One K + G and one pass over C for all structures (O(total DOFs), not O(structures x DOFs)).
  const SparseMatrix K_eff = model.effectiveStiffness();
  std::vector<std::pair<DofRange, Matrix>> blocks;
  for (const ReducedStructure& s : model.structures)
    if (s.range.count > 0) blocks.emplace_back(s.range, structureDamping(model, K_eff, s.id, damping));
  ReplaceBlocks(model, blocks);
}

}  // namespace abut::model
