#include "lib/analysis/contact_coupling.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <string>

#include "contact/pair_classifier.hpp"
#include "lib/core/errors.hpp"

namespace abut::inline analysis {

namespace {

bool sameMatrix(const SparseMatrix& a, const SparseMatrix& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.nonZeros() != b.nonZeros()) return false;
  if (!a.isCompressed() || !b.isCompressed()) return false;
  const auto nnz = static_cast<std::size_t>(a.nonZeros());
  return std::memcmp(a.valuePtr(), b.valuePtr(), nnz * sizeof(double)) == 0 &&
         std::memcmp(a.innerIndexPtr(), b.innerIndexPtr(), nnz * sizeof(SparseMatrix::StorageIndex)) == 0 &&
         std::memcmp(a.outerIndexPtr(), b.outerIndexPtr(),
                     static_cast<std::size_t>(a.cols() + 1) * sizeof(SparseMatrix::StorageIndex)) == 0;
}

}  // namespace

// One connected component of candidate pairs: a sub-interface holding clones of
// the pairs' laws (committed state equal to the real laws'), solved with the
// component's dense W block. Kept across steps while it stays in use, so that its
// ContactProblem keeps its warm start and P-matrix cache.
struct ContactCoupling::Component {
  std::vector<int> pairs;    // global pair ids, ascending
  std::vector<int> columns;  // global column of each sub-interface column
  contact::Interface iface;
  std::unique_ptr<contact::ContactProblem> problem;
  Matrix W;
  Vector z_hat;
  contact::ContactProblem::Result result;
  long stamp = -1;  // the SolveByComponents() call that last solved it
  long w_id = -1;   // compliance id W was filled from (-1: none)
  bool keep = false;  // in the trial being committed (Commit() drops the others)

  Component(const contact::Interface& full, std::vector<int> ids, const contact::ContactProblem::Options& options)
      : pairs(std::move(ids)), iface(full.name(), 1) {
    // The sub-interface only ever sees W and z_hat in column space: its DOF space
    // is a dummy of size 1.
    for (int j : pairs) {
      const auto& pair = full.pair(PairId(j));
      const int nt = pair.numTangents();
      const int c = full.column(PairId(j));
      for (int t = 0; t <= nt; ++t) columns.push_back(c + t);
      if (nt > 0)
        iface.AddPair(pair.name(), Vector::Ones(1), Matrix::Zero(1, nt), pair.gap(), pair.normalLaw().clone(),
                      pair.tangentialLaw()->clone());
      else
        iface.AddPair(pair.name(), Vector::Ones(1), pair.gap(), pair.normalLaw().clone());
    }
    auto sub = options;
    sub.screen_pairs = false;  // the coupling chose the candidates (and screens them itself)
    problem = std::make_unique<contact::ContactProblem>(iface, sub);
    W.resize(static_cast<int>(columns.size()), static_cast<int>(columns.size()));
    z_hat.resize(static_cast<int>(columns.size()));
  }
};

ContactCoupling::ContactCoupling(contact::Interface& interface, const contact::LcpSolver& solver,
                                 const contact::ContactProblem::Options& options)
    : ContactCoupling(interface, solver, options, Options{}) {}

ContactCoupling::ContactCoupling(contact::Interface& interface, const contact::LcpSolver& solver,
                                 const contact::ContactProblem::Options& options, const Options& coupling_options)
    : interface_(interface), solver_(solver), problem_options_(options), problem_(interface, options) {
  const int np = interface_.numPairs();
  for (int j = 0; j < np; ++j) {
    const auto& pair = interface_.pair(PairId(j));
    kinks_per_pair_.push_back(pair.normalLaw().piecewise().numKinks());
    const auto* t = pair.tangentialLaw();
    faces_per_pair_.push_back(t ? static_cast<int>(t->directions().cols()) : 0);
    num_functions_ += kinks_per_pair_.back() + faces_per_pair_.back();
    columns_.push_back(interface_.column(PairId(j)));
    gap_.push_back(pair.gap());
    for (int k = 0; k <= pair.numTangents(); ++k) column_pair_.push_back(j);
    needs_rate_ = needs_rate_ || pair.normalLaw().hasDamping();  // (c_n may be 0 at the start)
  }
  // Damped interfaces are solved whole: the rate map is global (a simplification
  // that costs nothing for the few-pair scenes damping is used in).
  by_components_ = !needs_rate_ && interface_.numColumns() > coupling_options.component_columns;
  lazy_open_pairs_ = by_components_ && !coupling_options.visit_open_pairs;
  eligible_.resize(static_cast<std::size_t>(np));
  for (int j = 0; j < np; ++j) eligible_[static_cast<std::size_t>(j)] = eligible(j) ? 1 : 0;
  lagging_.assign(static_cast<std::size_t>(np), 0);
  stale_.assign(static_cast<std::size_t>(np), 0);
  cand_.assign(static_cast<std::size_t>(np), 0);
  for (int j = 0; j < np; ++j) num_tangents_.push_back(interface_.pair(PairId(j)).numTangents());
  local_.assign(static_cast<std::size_t>(interface_.numColumns()), -1);
  committed_status_ = problem_.committedStatus();
  committed_.r = Vector::Zero(interface_.numColumns());
  committed_.event_functions = -Vector::Ones(num_functions_);
  committed_.status = committed_status_;
  // The trial detail keeps its shape from step to step (the all-open answer fills it in place).
  trial_detail_.r = Vector::Zero(interface_.numColumns());
  trial_detail_.z = Vector::Zero(interface_.numColumns());
  trial_detail_.pairs.resize(static_cast<std::size_t>(np));
  trial_detail_.status.resize(static_cast<std::size_t>(np));
  for (int j = 0; j < np; ++j) {
    const int nt = interface_.pair(PairId(j)).numTangents();
    auto& pr = trial_detail_.pairs[static_cast<std::size_t>(j)];
    pr.q_t = Vector::Zero(nt);
    pr.z_t = Vector::Zero(nt);
    pr.slip = Vector::Zero(nt);
  }
  // Commit() swaps the two: both keep the full shape (all-open status, zero forces).
  committed_detail_ = trial_detail_;
}

ContactCoupling::~ContactCoupling() = default;

Vector ContactCoupling::InitialForces(const Vector& z0) {
  Vector r = Vector::Zero(interface_.numColumns());
  if (z0.size() != r.size()) return r;
  contact::ContactProblem::Result initial = committed_detail_;
  initial.r = r;
  initial.z = z0;
  initial.pairs.assign(static_cast<std::size_t>(interface_.numPairs()), {});
  initial.status.assign(static_cast<std::size_t>(interface_.numPairs()), {});
  for (int j = 0; j < interface_.numPairs(); ++j) {
    const auto& pair = interface_.pair(PairId(j));
    const int c = interface_.column(PairId(j));
    auto& pr = initial.pairs[static_cast<std::size_t>(j)];
    pr.penetration = z0[c] - pair.gap();
    pr.q_t = Vector::Zero(pair.numTangents());
    pr.z_t = z0.segment(c + 1, pair.numTangents());
    pr.slip = pair.tangentialLaw() ? pair.tangentialLaw()->slip() : Vector();
    const double p = pair.normalLaw().broken() ? 0.0 : pair.normalLaw().force(pr.penetration);
    pr.p = p;
    r[c] = p;
    // Nothing has slipped yet: s = s_n (stick when frictional and loaded).
    pr.status = contact::classifyPair(pair, pr.penetration, p, pr.slip, problem_options_.status_tolerance);
    initial.status[static_cast<std::size_t>(j)] = pr.status;
  }
  committed_detail_ = initial;
  committed_.r = r;
  committed_.status = initial.status;
  EventFunctions(initial, committed_.event_functions);
  return r;
}

bool ContactCoupling::eligible(int j) const {
  const auto& law = interface_.pair(PairId(j)).normalLaw();
  return !law.broken() && law.piecewise().numKinks() > 0;
}

void ContactCoupling::EventFunctions(const contact::ContactProblem::Result& res, Vector& phi) const {
  phi.resize(num_functions_);
  int row = 0;
  for (int j = 0; j < interface_.numPairs(); ++j) {
    const auto& pair = interface_.pair(PairId(j));
    const auto& form = pair.normalLaw().piecewise();
    if (&res == &trial_detail_ && stale_[static_cast<std::size_t>(j)]) {
      // Open and not visited (its PairResult is stale): phi from z; friction 0 (open).
      const double pen = res.z[columns_[static_cast<std::size_t>(j)]] - gap_[static_cast<std::size_t>(j)];
      for (int i = 0; i < kinks_per_pair_[static_cast<std::size_t>(j)]; ++i, ++row)
        phi(row) = i >= form.numKinks() ? -1.0 : pen - form.kinks[static_cast<std::size_t>(i)];
      for (int k = 0; k < faces_per_pair_[static_cast<std::size_t>(j)]; ++k, ++row) phi(row) = 0.0;
      continue;
    }
    const auto& pr = res.pairs[static_cast<std::size_t>(j)];
    const bool broken = pr.status.normal == contact::NormalState::kBroken;
    for (int i = 0; i < kinks_per_pair_[static_cast<std::size_t>(j)]; ++i, ++row)
      phi(row) = (broken || i >= form.numKinks()) ? -1.0 : pr.penetration - form.kinks[static_cast<std::size_t>(i)];
    if (const auto* law = pair.tangentialLaw()) {
      const Matrix& e = law->directions();
      const double c = law->stickCompliance() > 0.0
                           ? law->stickCompliance()
                           : 1.0 / std::max(pair.normalLaw().piecewise().maxAbsSlope(), 1.0);
      for (int k = 0; k < faces_per_pair_[static_cast<std::size_t>(j)]; ++k, ++row) {
        const bool slipping = pr.status.tangential == contact::TangentialState::kSlip && pr.status.slip_face == k;
        const double margin = law->boundFactor() * law->coefficient() * pr.p - e.col(k).dot(pr.q_t);
        phi(row) = (slipping ? e.col(k).dot(pr.slip - law->slip()) : 0.0) - c * margin;
        if (pr.status.tangential == contact::TangentialState::kNone) phi(row) = 0.0;
      }
    }
  }
}

bool ContactCoupling::allOpen(const Vector& z_hat) const {
  if (!problem_options_.screen_pairs) return false;
  for (int j = 0; j < interface_.numPairs(); ++j) {
    if (committed_status_[static_cast<std::size_t>(j)].normal == contact::NormalState::kContact) return false;
    if (z_hat[columns_[static_cast<std::size_t>(j)]] - gap_[static_cast<std::size_t>(j)] > 0.0 &&
        eligible_[static_cast<std::size_t>(j)])
      return false;
  }
  return true;
}

// Exactly what ContactProblem::Solve() does for a pair outside the LCP (r = 0 on
// it): the slip follows z_T, the law records the penetration.
void ContactCoupling::SetOpenPair(int j, const Vector& z, const SparseMatrix& W) {
  auto& pair = interface_.pair(PairId(j));
  auto& pr = trial_detail_.pairs[static_cast<std::size_t>(j)];
  const int c = columns_[static_cast<std::size_t>(j)];
  const int nt = pair.numTangents();
  pr.p = 0.0;
  pr.q_t.setZero(nt);
  pr.penetration = z[c] - pair.gap();
  pr.z_t = z.segment(c + 1, nt);
  pr.slip = pr.z_t;
  pr.in_lcp = false;
  pr.damped = false;
  // Only a softening law has a margin below 1: look up W_cc (a search in W's
  // column) only then.
  const auto& form = pair.normalLaw().piecewise();
  pr.stability_margin = contact::stabilityMargin(form, 1.0) < 1.0 ? contact::stabilityMargin(form, W.coeff(c, c)) : 1.0;
  contact::SetPairTrialState(pair, pr.penetration, pr.slip);
  // p = 0: no tangential state; contact only for a law without kinks (zero force).
  const contact::PairStatus st = contact::classifyPair(pair, pr.penetration, 0.0, pr.slip, problem_options_.status_tolerance);
  pr.status = st;
  trial_detail_.status[static_cast<std::size_t>(j)] = st;
}

void ContactCoupling::SolveAllOpen(const Vector& z_hat, const SparseMatrix& W) {
  auto& d = trial_detail_;
  d.r.setZero(interface_.numColumns());
  d.z = z_hat;
  d.pairs.resize(static_cast<std::size_t>(interface_.numPairs()));
  d.status.resize(static_cast<std::size_t>(interface_.numPairs()));
  touched_.clear();
  for (int j = 0; j < interface_.numPairs(); ++j) {
    if (lazy_open_pairs_ && eligible_[static_cast<std::size_t>(j)]) {
      stale_[static_cast<std::size_t>(j)] = 1;  // open and staying open: nothing to set
      d.status[static_cast<std::size_t>(j)] = contact::PairStatus{};
    } else {
      SetOpenPair(j, d.z, W);
      touched_.push_back(j);
      stale_[static_cast<std::size_t>(j)] = 0;
    }
  }
  d.lcp_size = 0;
  d.lcp_solves = 0;
  d.pairs_in_lcp = 0;
  d.solver_status = contact::LcpStatus::kSolved;
  d.iterations = 0;
  d.residual = 0.0;
  d.p_matrix = contact::PMatrixCheck::kNotChecked;
  d.critical_pair.reset();
  d.rescues = {};
}

void ContactCoupling::SolveByComponents(const Vector& z_hat, const SparseMatrix& W, double t) {
  const int nc = interface_.numColumns();
  if (z_hat.size() != nc || W.rows() != nc || W.cols() != nc)
    throw InputError("<api> ContactCoupling", "z_hat / W", fmt::format("{} / {}x{}", z_hat.size(), W.rows(), W.cols()),
                     fmt::format("size {} (numColumns)", nc));
  if (!z_hat.allFinite()) throw InputError("<api> ContactCoupling", "z_hat", "non-finite entries", "finite kinematics [m]");
  ++solve_stamp_;
  touched_.clear();
  SelectCandidates(z_hat);
  for (;;) {
    // Connected components of the candidates: through the structures they touch,
    // or else through W's sparsity.
    if (num_structures_ > 0)
      partition_.ByStructures(cand_, pair_structure_offsets_, pair_structures_, num_structures_);
    else
      partition_.ByCoupling(cand_, W, columns_, num_tangents_, column_pair_);
    SolveComponents(z_hat, W, t);
    ComponentKinematics(z_hat, W);
    if (!IncludePenetrating()) break;
  }
  FinishComponents(W);
}

// The same first candidates as ContactProblem's screening.
void ContactCoupling::SelectCandidates(const Vector& z_hat) {
  std::fill(cand_.begin(), cand_.end(), 0);
  for (int j = 0; j < interface_.numPairs(); ++j) {
    const auto uj = static_cast<std::size_t>(j);
    const bool was_contact = committed_status_[uj].normal == contact::NormalState::kContact;
    if ((!problem_options_.screen_pairs || was_contact || z_hat[columns_[uj]] - gap_[uj] > 0.0) && eligible_[uj])
      MakeCandidate(j);
  }
}

void ContactCoupling::SolveComponents(const Vector& z_hat, const SparseMatrix& W, double t) {
  auto& d = trial_detail_;
  d.r.setZero(interface_.numColumns());
  trial_components_.clear();
  d.lcp_size = d.lcp_solves = d.pairs_in_lcp = d.iterations = 0;
  d.residual = 0.0;
  d.solver_status = contact::LcpStatus::kSolved;
  d.p_matrix = contact::PMatrixCheck::kNotChecked;
  d.critical_pair.reset();
  d.rescues = {};
  for (int root : partition_.roots()) {
    const std::vector<int>& ids = partition_.members(root);
    auto& slot = components_[ids];
    if (!slot) slot = std::make_unique<Component>(interface_, ids, problem_options_);
    Component& comp = *slot;
    // A component already solved in an earlier inclusion round of this step has
    // the same z_hat and W block: its answer stands (only the components that
    // grew are solved again, so the rounds cost O(what changed), not O(all)).
    if (comp.stamp != solve_stamp_) SolveComponent(comp, z_hat, W, t);
    trial_components_.push_back(&comp);
    AddComponentResult(comp);
  }
}

void ContactCoupling::SolveComponent(Component& comp, const Vector& z_hat, const SparseMatrix& W, double t) {
  const int m = static_cast<int>(comp.columns.size());
  for (int a = 0; a < m; ++a) comp.z_hat[a] = z_hat[comp.columns[static_cast<std::size_t>(a)]];
  if (compliance_id_ < 0 || comp.w_id != compliance_id_) {  // the block of this W
    for (int a = 0; a < m; ++a) local_[static_cast<std::size_t>(comp.columns[static_cast<std::size_t>(a)])] = a;
    comp.W.setZero();
    for (int a = 0; a < m; ++a)
      for (SparseMatrix::InnerIterator it(W, comp.columns[static_cast<std::size_t>(a)]); it; ++it) {
        const int b = local_[static_cast<std::size_t>(it.row())];
        if (b >= 0) comp.W(b, a) = it.value();
      }
    for (int a = 0; a < m; ++a) local_[static_cast<std::size_t>(comp.columns[static_cast<std::size_t>(a)])] = -1;
    comp.w_id = compliance_id_;
  }
  try {
    comp.result = comp.problem->Solve(t, comp.z_hat, comp.W, solver_);
  } catch (const NotPMatrixError& e) {
    // The component's pair ids are local: name the interface's (the names are the same).
    NotPMatrixInfo info = e.info();
    info.pair = comp.pairs[static_cast<std::size_t>(info.pair)];
    for (int& p : info.pairs) p = comp.pairs[static_cast<std::size_t>(p)];
    throw NotPMatrixError(e.time(), std::move(info));
  } catch (const LcpNotSolvedError& e) {
    throw LcpNotSolvedError(e.time(),
                            fmt::format("{} [a component of {} of the interface's {} pairs]", e.detail(),
                                        comp.pairs.size(), interface_.numPairs()),
                            e.order());
  }
  comp.stamp = solve_stamp_;
}

void ContactCoupling::AddComponentResult(const Component& comp) {
  auto& d = trial_detail_;
  largest_component_ = std::max(largest_component_, static_cast<int>(comp.pairs.size()));
  for (std::size_t a = 0; a < comp.columns.size(); ++a) d.r[comp.columns[a]] = comp.result.r[static_cast<Eigen::Index>(a)];
  const auto& res = comp.result;
  d.lcp_size += res.lcp_size;
  d.lcp_solves += res.lcp_solves;
  d.pairs_in_lcp += res.pairs_in_lcp;
  d.iterations += res.iterations;
  d.residual = std::max(d.residual, res.residual);
  d.rescues += res.rescues;
  if (contact::severity(res.p_matrix) > contact::severity(d.p_matrix)) {
    d.p_matrix = res.p_matrix;
    if (res.critical_pair) d.critical_pair = comp.pairs[static_cast<std::size_t>(*res.critical_pair)];
  }
}

// z = z_hat - W r from the nonzero forces only (W is symmetric: column c is row c).
void ContactCoupling::ComponentKinematics(const Vector& z_hat, const SparseMatrix& W) {
  auto& d = trial_detail_;
  d.z = z_hat;
  for (const Component* comp : trial_components_)
    for (int c : comp->columns) {
      const double rc = d.r[c];
      if (rc == 0.0) continue;
      for (SparseMatrix::InnerIterator it(W, c); it; ++it) d.z[it.row()] -= it.value() * rc;
    }
}

// Exact inclusion: an excluded pair that would penetrate joins the candidates.
bool ContactCoupling::IncludePenetrating() {
  const auto& d = trial_detail_;
  bool added = false;
  for (int j = 0; j < interface_.numPairs(); ++j) {
    const auto uj = static_cast<std::size_t>(j);
    if (cand_[uj] || !eligible_[uj] || d.z[columns_[uj]] - gap_[uj] <= 0.0) continue;
    MakeCandidate(j);
    added = true;
  }
  return added;
}

// Per pair: the component's answer (and the same trial state on the real laws), else open.
void ContactCoupling::FinishComponents(const SparseMatrix& W) {
  auto& d = trial_detail_;
  for (Component* comp : trial_components_) {
    for (std::size_t a = 0; a < comp->pairs.size(); ++a) {
      const int j = comp->pairs[a];
      auto& pr = d.pairs[static_cast<std::size_t>(j)];
      pr = comp->result.pairs[a];
      contact::SetPairTrialState(interface_.pair(PairId(j)), pr.penetration, pr.slip);
      d.status[static_cast<std::size_t>(j)] = pr.status;
      touched_.push_back(j);
      stale_[static_cast<std::size_t>(j)] = 0;
    }
  }
  // The others are open: eligible ones lag (nothing to set), the rest (broken, or
  // laws without kinks) are set as before.
  for (int j = 0; j < interface_.numPairs(); ++j) {
    const auto uj = static_cast<std::size_t>(j);
    if (cand_[uj]) continue;
    if (lazy_open_pairs_ && eligible_[uj]) {
      stale_[uj] = 1;
      d.status[uj] = contact::PairStatus{};
    } else {
      SetOpenPair(j, d.z, W);
      touched_.push_back(j);
      stale_[uj] = 0;
    }
  }
}

void ContactCoupling::SetDofStructures(const std::vector<int>& structure_of_dof) {
  const int np = interface_.numPairs();
  pair_structure_offsets_.assign(1, 0);
  pair_structures_.clear();
  num_structures_ = 0;
  std::vector<int> mine;
  for (int j = 0; j < np; ++j) {
    const auto& pair = interface_.pair(PairId(j));
    mine.clear();
    const auto add = [&](Eigen::Index dof) {
      if (dof < 0 || dof >= static_cast<Eigen::Index>(structure_of_dof.size()))
        throw InputError("<api> ContactCoupling", "structure_of_dof", std::to_string(structure_of_dof.size()),
                         fmt::format("a structure for DOF {} of pair {}", dof, pair.name()));
      const int s = structure_of_dof[static_cast<std::size_t>(dof)];
      if (s < 0) throw InputError("<api> ContactCoupling", "structure_of_dof", std::to_string(s), "a structure >= 0");
      if (std::find(mine.begin(), mine.end(), s) == mine.end()) mine.push_back(s);
      num_structures_ = std::max(num_structures_, s + 1);
    };
    for (SparseVector::InnerIterator it(pair.bN()); it; ++it) add(it.index());
    for (int k = 0; k < pair.bT().outerSize(); ++k)
      for (SparseMatrix::InnerIterator it(pair.bT(), k); it; ++it) add(it.row());
    pair_structures_.insert(pair_structures_.end(), mine.begin(), mine.end());
    pair_structure_offsets_.push_back(static_cast<int>(pair_structures_.size()));
  }
}

void ContactCoupling::CatchUp(int j) {
  const auto uj = static_cast<std::size_t>(j);
  if (!lagging_[uj]) return;  // its laws hold the last commit's state already
  lagging_[uj] = 0;
  // The normal law did not change while open (d <= 0); the slip followed z_T.
  if (auto* tl = interface_.pair(PairId(j)).tangentialLaw()) {
    const int nt = interface_.pair(PairId(j)).numTangents();
    slip_scratch_ = committed_detail_.z.segment(columns_[uj] + 1, nt);
    tl->SetTrialSlip(slip_scratch_);
    tl->Commit();
  }
}

void ContactCoupling::MakeCandidate(int j) {
  CatchUp(j);
  cand_[static_cast<std::size_t>(j)] = 1;
}

void ContactCoupling::FinishTrial() {
  trial_.r = trial_detail_.r;
  trial_.status = trial_detail_.status;
  if (event_functions_wanted_) EventFunctions(trial_detail_, trial_.event_functions);
  trial_.lcp_size = trial_detail_.lcp_size;
  trial_.lcp_iterations = trial_detail_.iterations;
  trial_.lcp_rescues = trial_detail_.rescues;
}

const StepContactResult& ContactCoupling::Solve(const Vector& z_hat, const SparseMatrix& W, double t) {
  if (z_hat.size() == interface_.numColumns() && allOpen(z_hat)) {
    SolveAllOpen(z_hat, W);
    trial_components_.clear();
    trial_direct_ = true;
  } else if (by_components_) {
    SolveByComponents(z_hat, W, t);
    trial_direct_ = true;
  } else {
    if (!sameMatrix(W, W_seen_)) {
      W_dense_ = Matrix(W);
      W_seen_ = W;
      W_seen_.makeCompressed();
    }
    trial_detail_ = problem_.Solve(t, z_hat, W_dense_, solver_, needs_rate_ ? &rate_ : nullptr);
    trial_direct_ = false;
  }
  FinishTrial();
  compliance_id_ = -1;  // a later Solve() without an id must not reuse W blocks
  return trial_;
}

void ContactCoupling::Commit() {
  if (trial_direct_) {
    // The laws' trial states were set here (all open / components) for the
    // touched pairs: accept them (lagging pairs have nothing to accept).
    for (int j : touched_) {
      auto& pair = interface_.pair(PairId(j));
      pair.normalLaw().Commit();
      if (auto* tl = pair.tangentialLaw()) tl->Commit();
      eligible_[static_cast<std::size_t>(j)] = eligible(j) ? 1 : 0;
    }
  } else {
    problem_.Commit();
    for (int j = 0; j < interface_.numPairs(); ++j) eligible_[static_cast<std::size_t>(j)] = eligible(j) ? 1 : 0;
  }
  if (by_components_) {
    // Components solved by the committed trial stay in step with the real laws;
    // the others are stale now.
    for (Component* comp : trial_components_) {
      comp->problem->Commit();
      comp->keep = true;
    }
    for (auto it = components_.begin(); it != components_.end();) {
      const bool used = it->second->keep;
      it->second->keep = false;
      it = used ? std::next(it) : components_.erase(it);
    }
  }
  // Pairs the committed trial did not visit now lag; the visited ones are current.
  // (Set here, not in Solve(): an uncommitted trial that skipped a pair must not
  // make a later trial of the same step overwrite its committed state.)
  if (lazy_open_pairs_) lagging_ = stale_;
  committed_status_ = trial_detail_.status;
  committed_ = trial_;
  // The next Solve() rewrites every field of the trial detail: a swap saves a copy.
  std::swap(committed_detail_, trial_detail_);
}

void ContactCoupling::Revert() {
  if (trial_direct_ && lazy_open_pairs_) {
    // Only the pairs the trial visited hold a trial state (the others' trial
    // states equal their committed ones since their last commit or catch-up).
    for (int j : touched_) {
      auto& pair = interface_.pair(PairId(j));
      pair.normalLaw().Revert();
      if (auto* tl = pair.tangentialLaw()) tl->Revert();
    }
  } else {
    problem_.Revert();  // reverts every law of the interface
  }
  for (Component* comp : trial_components_) comp->problem->Revert();
  trial_components_.clear();
}

}  // namespace abut::analysis
