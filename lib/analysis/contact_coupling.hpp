#pragma once
// ContactCoupling: the StepContact of an Interface, solved by
// contact::ContactProblem with a chosen LcpSolver.
//
// Event functions (continuous in time, positive exactly while the row is
// "active"), one block per pair:
//   normal, one per kink d_i of the law:   phi = d - d_i          [m]
//     (a broken pair: constant -1);
//   friction, one per polygon face k:      phi = [slipping on k] e_k^T (s - s_n)
//                                               - c (h f p - e_k^T q_T)        [m]
//     with c the stick compliance 1/k_T (rigid stick: 1 / the normal law's
//     largest slope), so that phi <= 0 while sticking (the force inside the
//     face), > 0 while slipping on the face (the slip increment), and 0 on an
//     open pair.
// Status: the pairs' contact::PairStatus (typed, compared as a whole by the step
// control), classified by contact/pair_classifier.hpp on every path (LCP,
// all-open, by components, initial state).
//
// Solving: the LCP solver given, with ContactProblem's fallback chain
// (contact/lcp_fallback_chain.hpp; the options' `fallback`); the result's
// lcp_rescues sums the LCPs a fallback solved, over the components too. A
// NotPMatrixError of a component names the pairs by their global id and name.
//
// Cost per step (the hot path of a transient analysis):
//  * all open: when no pair was in contact at the last commit and no unbroken
//    pair's free approach penetrates (z_hat_N - g <= 0 for all), the LCP would be
//    empty and r = 0, z = z_hat exactly (ContactProblem's screening, see
//    contact/contact_problem.hpp). That case is answered directly, without
//    assembling anything (O(pairs), no allocation).
//  * small interfaces (at most Options::component_columns columns): the whole
//    interface goes to one ContactProblem with the dense W, converted from the
//    sparse W only when W changes (once per cached factor, not every step).
//  * large interfaces (city blocks, thousands of pairs): W is never formed dense.
//    The candidate pairs (in contact at the last commit, or penetrating freely)
//    are split into the connected components of W's sparsity
//    (contact/component_partition.hpp; two pairs are
//    coupled iff they touch a common structure: W_ij = b_i^T K_hat^-1 b_j = 0
//    otherwise, K_hat being block diagonal). The LCP of the candidates is then
//    block diagonal and each component is an independent ContactProblem on a
//    sub-interface (clones of the pairs' laws, state kept in step with the real
//    laws) with its own small dense W block. Then the same exact inclusion test
//    as ContactProblem's screening: z = z_hat - W r from the nonzero columns of r
//    only, and excluded pairs that would penetrate join the candidates (and the
//    components are solved again). The result equals the full ContactProblem's
//    (same forces, status, trial states); cost O(pairs + sum over components of
//    their LCP cost).
//    Open pairs that stay open are not visited beyond the candidate scan (a few
//    contiguous arrays): their laws keep the state of the commit at which they
//    were last touched ("lagging"). That is exact because an open pair's state
//    follows from its kinematics alone: a normal law does not change at d <= 0
//    (materials/normal_law.hpp), and the slip of an open pair is z_T. When a
//    lagging pair becomes a candidate, its slip is set to the committed z_T
//    first. Their entries of trialDetail().pairs and committedDetail().pairs are
//    then not refreshed and may be several commits old (status, r and z are
//    current). The pairs' rows (b_N, b_T) must be the columns of the B that W is
//    formed with: the grouping through structures reads them. Without this, the per-pair visits of every law and result
//    object (scattered on the heap) made the time per step grow faster than the
//    number of pairs once they left the cache (docs/benchmarks.md, scaling).
#include <map>
#include <memory>
#include <vector>

#include "contact/component_partition.hpp"
#include "contact/contact_problem.hpp"
#include "contact/interface.hpp"
#include "contact/lcp_solver.hpp"
#include "lib/analysis/step_contact.hpp"

namespace abut::inline analysis {

class ContactCoupling final : public StepContact {
 public:
  struct Options {
    // Interfaces with more columns are solved by components (see above); <= 0:
    // always by components.
    int component_columns = 64;
    // Component mode: also give open pairs that stay open a trial state at every
    // step (no lagging, see above). The same numbers, slower; kept as the
    // reference the lagging is tested against.
    bool visit_open_pairs = false;
  };

  // interface and solver must outlive the coupling.
  ContactCoupling(contact::Interface& interface, const contact::LcpSolver& solver,
                  const contact::ContactProblem::Options& options = {});
  ContactCoupling(contact::Interface& interface, const contact::LcpSolver& solver,
                  const contact::ContactProblem::Options& options, const Options& coupling_options);
  ~ContactCoupling() override;

  const StepContactResult& Solve(const Vector& z_hat, const SparseMatrix& W, double t) override;
  // True when a pair's law has viscous contact damping (then the interface is
  // solved as one ContactProblem, not by components).
  bool needsRate() const override { return needs_rate_; }
  // Pre-compressed pairs carry p = law(z0_N - g) at t = 0 (no tangential force:
  // nothing has slipped yet).
  Vector InitialForces(const Vector& z0) override;
  void SetEventFunctionsWanted(bool wanted) override { event_functions_wanted_ = wanted; }
  // Component mode: pairs are grouped through the structures they touch (O(candidates)
  // per step) instead of W's sparsity (which reads W's columns), and the components'
  // W blocks are kept while the compliance id stays the same.
  void SetDofStructures(const std::vector<int>& structure_of_dof) override;
  // The id holds for the next Solve() only.
  void SetComplianceId(long id) override { compliance_id_ = id; }
  void SetRate(double a1, const Vector& zdot_offset) override {
    rate_.a1 = a1;
    rate_.zdot_offset = zdot_offset;
  }
  void Commit() override;
  void Revert() override;
  const contact::InterfaceStatus& committedStatus() const override { return committed_.status; }
  const Vector& committedEventFunctions() const override { return committed_.event_functions; }
  int columns() const override { return interface_.numColumns(); }

  // The detailed result of the last Solve() and of the last commit.
  const contact::ContactProblem::Result& trialDetail() const { return trial_detail_; }
  const contact::ContactProblem::Result& committedDetail() const { return committed_detail_; }
  const contact::Interface& interface() const { return interface_; }
  // True when the interface is solved by components (large interfaces).
  bool byComponents() const { return by_components_; }
  // Largest component LCP (pairs) seen so far in component mode.
  int largestComponent() const { return largest_component_; }

 private:
  struct Component;  // one sub-interface with its ContactProblem (contact_coupling.cpp)

  void EventFunctions(const contact::ContactProblem::Result& res, Vector& phi) const;
  bool allOpen(const Vector& z_hat) const;
  // The all-open answer (r = 0, z = z_hat) into trial_detail_; sets the laws' trial states.
  void SolveAllOpen(const Vector& z_hat, const SparseMatrix& W);
  void SolveByComponents(const Vector& z_hat, const SparseMatrix& W, double t);
  // Parts of SolveByComponents(), in order.
  void SelectCandidates(const Vector& z_hat);
  void SolveComponents(const Vector& z_hat, const SparseMatrix& W, double t);
  void SolveComponent(Component& comp, const Vector& z_hat, const SparseMatrix& W, double t);
  void AddComponentResult(const Component& comp);
  void ComponentKinematics(const Vector& z_hat, const SparseMatrix& W);  // z = z_hat - W r into trial_detail_
  bool IncludePenetrating();  // true: a pair joined the candidates
  void FinishComponents(const SparseMatrix& W);
  // Open-pair entries (r = 0 on the pair) of pair j with end-of-step kinematics z.
  void SetOpenPair(int j, const Vector& z, const SparseMatrix& W);
  void FinishTrial();
  bool eligible(int j) const;
  // A lagging pair gets the slip of the last commit (z_T then) before it joins an LCP.
  void CatchUp(int j);
  // Marks pair j a candidate of this step (catching its laws up first).
  void MakeCandidate(int j);

  contact::Interface& interface_;
  const contact::LcpSolver& solver_;
  contact::ContactProblem::Options problem_options_;
  contact::ContactProblem problem_;
  bool needs_rate_ = false;
  contact::ContactProblem::RateMap rate_;
  std::vector<int> kinks_per_pair_, faces_per_pair_, columns_;
  // Per pair, contiguous (the candidate scan reads only these, z_hat and the status).
  std::vector<double> gap_;
  std::vector<char> eligible_;  // unbroken with kinks (committed state; refreshed at commit)
  std::vector<char> lagging_;   // laws hold a commit older than the last (component mode)
  std::vector<char> stale_;     // not visited by the last Solve() (its PairResult is stale)
  std::vector<int> touched_;    // pairs whose laws got a trial state in the last Solve()
  // The structures each pair touches (pair j: pair_structures_[offsets[j] .. offsets[j+1])),
  // empty until SetDofStructures().
  std::vector<int> pair_structure_offsets_, pair_structures_;
  int num_structures_ = 0;
  long compliance_id_ = -1;  // -1: unknown (W blocks are refilled at every step)
  int num_functions_ = 0;
  bool by_components_ = false;
  bool lazy_open_pairs_ = false;  // component mode without visit_open_pairs
  StepContactResult trial_, committed_;
  contact::ContactProblem::Result trial_detail_, committed_detail_;
  contact::InterfaceStatus committed_status_;
  bool event_functions_wanted_ = true;
  bool trial_direct_ = false;  // the trial was answered here (all open / by components), not by problem_

  // Small interfaces: the dense W of the last sparse W seen.
  SparseMatrix W_seen_;
  Matrix W_dense_;

  // Large interfaces.
  std::vector<int> column_pair_;  // pair of each column
  std::map<std::vector<int>, std::unique_ptr<Component>> components_;  // by sorted pair list
  std::vector<Component*> trial_components_;  // solved by the last Solve()
  int largest_component_ = 0;
  long solve_stamp_ = 0;  // counts SolveByComponents() calls
  // Scratch of SolveByComponents (kept to avoid per-step allocations).
  std::vector<char> cand_;
  std::vector<int> local_;  // column -> column of its component (-1 between uses)
  std::vector<int> num_tangents_;
  contact::ComponentPartition partition_;
  Vector slip_scratch_;
};

}  // namespace abut::analysis
