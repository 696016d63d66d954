// The gap study (lib/studies/gap_sweep.hpp) on scenes with pairs at intermediate
// floors (scenes/row-of-three.json: most pairs are below a roof) and on the shipped
// two oscillators (structure-level damping, top-level "none"): the uncoupled
// displacement at each pair's own point against the rigid-slab kinematics of that
// floor, the exact requirement against coupled runs just below and above it, and
// the damping ratios of the dominant modes.
#include "lib/studies/gap_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/io/scene_file.hpp"

namespace abut {
namespace gap_sweep_test {

const std::string kScenes = std::string(ABUT_SOURCE_DIR) + "/scenes/";

// Peak |ux| at a slab point (x, y) of the floor slab whose master is at (xc, yc, z),
// from the slab's master motion: ux = Ux - (y - yc) Rz (elements/rigid_slab.hpp).
class SlabPointRecorder final : public Recorder {
 public:
  SlabPointRecorder(const ReducedModel& model, const Domain& domain, const Vec3& master, double y) {
    for (int k = 0; k < domain.numSlabs(); ++k)
      if ((domain.slab(SlabId(k)).masterPoint() - master).norm() < 1e-9) {
        const NodeId m = domain.slab(SlabId(k)).masterNode();
        const SparseRowMatrix rows = model.nodeRowsSparse(m);
        ux_ = SparseVector(rows.row(dofIndex(domain.node(m).ndof, Dof::kUx)).transpose());
        rz_ = SparseVector(rows.row(dofIndex(domain.node(m).ndof, Dof::kRz)).transpose());
        arm_ = y - master.y();
      }
  }
  void Record(const StepSample& s) override {
    peak_ = std::max(peak_, std::abs(ux_.dot(*s.u) - arm_ * rz_.dot(*s.u)));
  }
  double peak() const { return peak_; }
  bool found() const { return ux_.size() > 0; }

 private:
  SparseVector ux_, rz_;
  double arm_ = 0.0, peak_ = 0.0;
};

TEST(GapSweep, PairsAtIntermediateFloorsUseTheirOwnPoints) {
  Scene scene = ReadSceneFile(kScenes + "row-of-three.json",
                              {{"/analysis/duration", 3.0}, {"/analysis/dt", 0.002}});
  const PreparedScene prepared(scene);
  const std::vector<PairSeparation> sep = UncoupledSeparation(prepared);
  ASSERT_EQ(sep.size(), 8u);
  // Pair "B2|B3 f1 y=3": floor 1 of B2 (3 storeys) and of B3 (5 storeys), neither a roof.
  const PairSeparation& p = sep[2];
  ASSERT_EQ(p.pair, "B2|B3 f1 y=3");
  SlabPointRecorder a(prepared.model(), scene.domain, Vec3(12, 6, 3.2), 3.0);
  SlabPointRecorder b(prepared.model(), scene.domain, Vec3(20, 6, 3.2), 3.0);
  ASSERT_TRUE(a.found() && b.found());
  RecorderList both;
  both.Add(&a);
  both.Add(&b);
  (void)prepared.Run(false, &both);
  EXPECT_NEAR(p.u_a, a.peak(), 1e-12 * a.peak());
  EXPECT_NEAR(p.u_b, b.peak(), 1e-12 * b.peak());
  EXPECT_EQ(p.zeta_a, 0.05);
  EXPECT_EQ(p.zeta_b, 0.05);
}

// No contact iff gap >= max_t approach: coupled runs just below and just above the
// governing exact requirement.
TEST(GapSweep, TheExactRequirementSeparatesContactFromNone) {
  Scene scene = ReadSceneFile(kScenes + "row-of-three.json",
                              {{"/analysis/duration", 3.0}, {"/analysis/dt", 0.002}});
  const GapSweepResult probe = RunGapSweep(scene, {0.0});
  ASSERT_GT(probe.exact, 0.0);
  const GapSweepResult r = RunGapSweep(scene, {0.98 * probe.exact, 1.02 * probe.exact});
  EXPECT_TRUE(r.points[0].contact());
  EXPECT_FALSE(r.points[1].contact());
  ASSERT_TRUE(r.smallest_gap_without_contact.has_value());
  EXPECT_EQ(*r.smallest_gap_without_contact, 1.02 * probe.exact);
  EXPECT_GE(r.abs, r.exact);  // ABS is an upper bound
}

// The shipped oscillators: damping per structure (Rayleigh alpha = 2 zeta omega with
// zeta = 5 %), "none" at the top level, which used to be read as zeta = 0.
TEST(GapSweep, TwoOscillatorsTakeEachStructuresOwnDamping) {
  Scene scene = ReadSceneFile(kScenes + "two-oscillators.json", {{"/analysis/duration", 1.0}});
  const GapSweepResult r = RunGapSweep(scene, {0.005});
  ASSERT_EQ(r.separation.size(), 1u);
  EXPECT_NEAR(r.separation[0].zeta_a, 0.05, 1e-12);
  EXPECT_NEAR(r.separation[0].zeta_b, 0.05, 1e-12);
  EXPECT_NEAR(r.separation[0].T_a, 2 * M_PI * std::sqrt(100.0 / 40000.0), 1e-12);
}

}  // namespace gap_sweep_test
}  // namespace abut
