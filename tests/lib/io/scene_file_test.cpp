// Scene files (lib/io/scene_file.hpp, lib/io/scene_file_reader.hpp): what a file
// builds equals what the C++ API builds, and every kind of bad input names the
// file, the JSON pointer of the field and the offending value.
#include "lib/io/scene_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <limits>

#include "contact/lcp_solver_registry.hpp"
#include "elements/frame_element.hpp"
#include "elements/frame_transformation.hpp"
#include "integrators/integrator_registry.hpp"
#include "integrators/newmark.hpp"
#include "lib/io/ground_motion_io.hpp"
#include "lib/io/scene_file_reader.hpp"
#include "lib/model/assembly.hpp"
#include "lib/scene/scene_runner.hpp"
#include "materials/elastic_section.hpp"
#include "materials/normal_law_linear_elastic.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut {
namespace scene_file_test {

namespace fs = std::filesystem;
using nlohmann::json;
using abut::testing::TempFolder;

// Two one-DOF oscillators (the shape of scenes/two-oscillators.json) with a
// frictionless pair: the document every bad-input test breaks in one place.
json oscillatorsDocument() {
  auto building = [](const std::string& name, double x, double m, double k, double alpha) {
    return json{{"name", name},
                {"nodes",
                 {{{"id", name + "-base"}, {"xyz", {x, 0, 0}}, {"ndof", 3}, {"fix", "all"}},
                  {{"id", name + "-roof"}, {"xyz", {x, 0, 0}}, {"ndof", 3}, {"fix", {"uy", "rz"}}, {"mass", {m, 0, 0}}}}},
                {"springs", {{{"id", name + "-storey"}, {"nodes", {name + "-base", name + "-roof"}}, {"k", {k, 0, 0}}}}},
                {"damping", {{"type", "rayleigh"}, {"alpha", alpha}}}};
  };
  return json{
      {"format", "abut-scene-1"},
      {"units", {{"force", "kN"}, {"length", "m"}, {"time", "s"}, {"mass", "t"}}},
      {"structures", {building("A", 0.0, 100.0, 40000.0, 2.0), building("B", 1.0, 300.0, 60000.0, 1.4142135623730951)}},
      {"pdelta", false},
      {"damping", {{"type", "none"}}},
      {"interfaces",
       {{{"name", "AB"},
         {"pairs",
          {{{"name", "AB"},
            {"a", {{"node", "A-roof"}}},
            {"b", {{"node", "B-roof"}}},
            {"normal", {1, 0, 0}},
            {"gap", 0.005},
            {"normal_law", {{"type", "linear"}, {"kc", 1.0e6}}}}}}}}},
      {"ground_motions", {{{"type", "decaying_sine"}, {"direction", "x"}}}},
      {"analysis", {{"integrator", "houbolt"}, {"dt", 0.001}, {"duration", 0.5}}}};
}

fs::path Write(const fs::path& dir, const std::string& name, const std::string& text) {
  const fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// Reads the document from a file and expects an InputError that names the file,
// the pointer `field` exactly and a value containing `value`.
void ExpectBadInput(const json& document, const std::string& field, const std::string& value) {
  TempFolder dir("abut-scene-file-test");
  const fs::path file = Write(dir.path(), "scene-under-test.json", document.dump(2));
  try {
    (void)ReadSceneFile(file.string());
    ADD_FAILURE() << "no InputError for " << field;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("scene-under-test.json"), std::string::npos) << what;
    EXPECT_EQ(e.field(), field) << what;
    EXPECT_NE(what.find(field), std::string::npos) << what;
    EXPECT_NE(e.value().find(value), std::string::npos) << "value '" << e.value() << "' in: " << what;
  }
}

// ---------------------------------------------------------------- good input

TEST(SceneFile, OscillatorsDocumentBuildsTheApiScene) {
  TempFolder dir("abut-scene-file-test");
  const fs::path file = Write(dir.path(), "oscillators.json", oscillatorsDocument().dump());
  const Scene s = ReadSceneFile(file.string());
  EXPECT_EQ(s.name, "oscillators");  // default: the file's stem
  ASSERT_EQ(s.domain.numStructures(), 2);
  ASSERT_EQ(s.domain.numNodes(), 4);
  EXPECT_EQ(s.domain.node(NodeId(1)).ndof, 3);
  EXPECT_TRUE(s.domain.node(NodeId(1)).isFixed(1));
  EXPECT_FALSE(s.domain.node(NodeId(1)).isFixed(0));
  EXPECT_EQ(s.domain.element(ElementId(0)).name(), "A-storey");
  EXPECT_FALSE(s.pdelta);
  ASSERT_EQ(s.structure_damping.size(), 2u);
  EXPECT_EQ(std::get<RayleighDamping>(s.structure_damping.at("B")).alpha, 1.4142135623730951);
  ASSERT_EQ(s.interfaces.size(), 1u);
  const PairSpec& p = s.interfaces[0].pairs[0];
  EXPECT_EQ(p.gap, 0.005);
  EXPECT_EQ(p.normal_law->name(), "linear");
  EXPECT_EQ(dynamic_cast<const materials::LinearElasticLaw&>(*p.normal_law).stiffness(), 1.0e6);
  EXPECT_EQ(p.tangential_law, nullptr);
  EXPECT_EQ(s.analysis.transient.dt, 0.001);
  EXPECT_EQ(s.analysis.transient.step_control, StepControl::kAccept);  // default

  const PreparedScene prepared(s);
  const Matrix K(prepared.model().K), M(prepared.model().M), C(prepared.model().C);
  ASSERT_EQ(K.rows(), 2);  // one DOF per building after the massless/fixed DOFs go
  EXPECT_EQ(K(0, 0), 40000.0);
  EXPECT_EQ(M(1, 1), 300.0);
  EXPECT_EQ(C(0, 0), 200.0);
  EXPECT_EQ(C(1, 1), 1.4142135623730951 * 300.0);
}

// A 3D portal (two columns, one beam, a rigid slab) in a file and through the
// API: the assembled K, G and M are the same numbers.
TEST(SceneFile, FramesSectionsSlabsAndAxialForcesMatchTheApi) {
  const double E = 3.0e7, G = 1.25e7;
  json doc = oscillatorsDocument();
  doc["sections"] = {{"col", {{"type", "rectangular"}, {"dy", 0.6}, {"dz", 0.4}, {"E", E}, {"G", G}}},
                     {"beam", {{"type", "elastic"}, {"E", E}, {"G", G}, {"A", 0.24}, {"Iy", 0.0128}, {"Iz", 0.0018},
                               {"J", 0.0055}}}};
  doc["structures"] = {
      {{"name", "P"},
       {"nodes",
        {{{"id", "1b"}, {"xyz", {0, 0, 0}}, {"fix", "all"}},
         {{"id", "1t"}, {"xyz", {0, 0, 4}}},
         {{"id", "2b"}, {"xyz", {6, 0, 0}}, {"fix", {"ux", "uy", "uz", "rx", "ry", "rz"}}},
         {{"id", "2t"}, {"xyz", {6, 0, 4}}, {"mass", {0, 0, 0, 0, 0, 0}}}}},
       {"frames",
        {{{"id", "c1"}, {"nodes", {"1b", "1t"}}, {"section", "col"}, {"vy", {1, 0, 0}}, {"axial_force", -300.0}},
         {{"id", "c2"}, {"nodes", {"2b", "2t"}}, {"section", "col"}, {"vy", {0, 1, 0}}, {"axial_force", -500.0},
          {"geometric", "string"}},
         {{"id", "b"}, {"nodes", {"1t", "2t"}}, {"section", "beam"}, {"mass_per_length", 0.0}}}},
       {"slabs", {{{"id", "roof"}, {"master", "centroid"}, {"slaves", {"1t", "2t"}}, {"mass", 50.0},
                   {"polar_inertia", 400.0}}}}}};
  doc.erase("interfaces");
  doc["pdelta"] = true;
  doc["damping"] = {{"type", "modal"}, {"ratios", 0.05}};
  TempFolder dir("abut-scene-file-test");
  const Scene s = ReadSceneFile(Write(dir.path(), "portal.json", doc.dump()).string());

  Domain d;
  const StructureId p = d.AddStructure("P");
  const NodeId b1 = d.AddNode(p, {0, 0, 0}), t1 = d.AddNode(p, {0, 0, 4});
  const NodeId b2 = d.AddNode(p, {6, 0, 0}), t2 = d.AddNode(p, {6, 0, 4});
  d.FixAll(b1);
  d.FixAll(b2);
  const auto col = materials::rectangularSection(0.6, 0.4, E, G);
  const materials::ElasticSection beam{E, G, 0.24, 0.0128, 0.0018, 0.0055};
  const ElementId c1 = d.Emplace<elements::FrameElement>(b1, t1, col, Vec3::UnitX());
  const ElementId c2 = d.Emplace<elements::FrameElement>(b2, t2, col, Vec3::UnitY());
  d.Emplace<elements::FrameElement>(t1, t2, beam,
                                    elements::FrameTransformation::defaultVy(Vec3(0, 0, 4), Vec3(6, 0, 4)));
  d.AddRigidSlab(p, {3, 0, 4}, {t1, t2}, 50.0, 400.0);
  d.SetAxialForce(c1, -300.0);
  d.SetAxialForce(c2, -500.0);
  const ReducedModel api = assemble(d, {});
  const PreparedScene file(s);
  ASSERT_EQ(file.model().size(), api.size());
  // Same doubles, same order of operations: identical to round-off (4 ulps of the norm).
  const double eps = 4.0 * std::numeric_limits<double>::epsilon();
  EXPECT_LE((Matrix(file.model().K) - Matrix(api.K)).norm(), eps * Matrix(api.K).norm());
  EXPECT_LE((Matrix(file.model().G) - Matrix(api.G)).norm(), eps * Matrix(api.G).norm());
  EXPECT_LE((Matrix(file.model().M) - Matrix(api.M)).norm(), eps * Matrix(api.M).norm());
  EXPECT_GT(Matrix(api.G).norm(), 0.0);
  EXPECT_EQ(s.domain.slab(SlabId(0)).masterPoint(), Vec3(3, 0, 4));
}

TEST(SceneFile, GroundMotionFilesResolveAgainstTheScenesFolder) {
  TempFolder dir("abut-scene-file-test");
  fs::create_directories(dir.path() / "records");
  fs::copy_file(fs::path(ABUT_SHARED_DIR) / "ground-motions" / "elCentro.AT2", dir.path() / "records" / "elCentro.AT2");
  Write(dir.path() / "records", "steps.txt", "# t a\n0 0\n0.1 1.0\n0.2 -2.0\n");
  json doc = oscillatorsDocument();
  doc["ground_motions"] = {
      {{"type", "at2"}, {"file", "records/elCentro.AT2"}, {"scale", 0.5}, {"direction", "x"}},
      {{"type", "plain"}, {"file", "records/steps.txt"}, {"direction", {0, 1, 0}}},
      {{"type", "table"}, {"dt", 0.5}, {"values", {0, 2, 4}}, {"scale", 2.0}, {"direction", "xy"}},
      {{"type", "decaying_sine"}, {"u0", 0.02}, {"decay", 1.0}, {"omega", 10.0}, {"direction", {1, 0, 0}}}};
  const fs::path file = Write(dir.path(), "scene.json", doc.dump());
  // Read from another working directory: relative names follow the scene file.
  const fs::path cwd = fs::current_path();
  fs::current_path(fs::temp_directory_path());
  const Scene s = ReadSceneFile(file.string());
  fs::current_path(cwd);
  ASSERT_EQ(s.ground.size(), 4u);
  AccelerationFileOptions o;
  o.scale = 0.5;
  const auto direct = ReadAt2((dir.path() / "records" / "elCentro.AT2").string(), o);
  for (double t : {0.0, 0.37, 2.02, 10.0}) EXPECT_EQ(s.ground[0].motion->acceleration(t), direct->acceleration(t));
  EXPECT_EQ(s.ground[0].direction, Vec3::UnitX());
  // Plain two-column file in m/s^2, linear between samples (to the round-off
  // of the interpolation weights: a few ulps of the sample magnitude 2).
  EXPECT_NEAR(s.ground[1].motion->acceleration(0.15), -0.5, 4.0 * std::numeric_limits<double>::epsilon() * 2.0);
  EXPECT_EQ(s.ground[1].direction, Vec3::UnitY());
  EXPECT_DOUBLE_EQ(s.ground[2].motion->acceleration(0.75), 2.0 * 3.0);
  EXPECT_EQ(s.ground[2].direction, Vec3(1, 1, 0));
  // u0 exp(-b t) ((b^2 - w^2) sin wt - 2 b w cos wt) at t = 0: -2 b w u0.
  EXPECT_DOUBLE_EQ(s.ground[3].motion->acceleration(0.0), -2.0 * 1.0 * 10.0 * 0.02);
}

TEST(SceneFile, AnalysisOutputAndDampingOptions) {
  json doc = oscillatorsDocument();
  doc["analysis"] = {{"integrator", "newmark"},
                     {"integrator_options", {{"beta", 1.0 / 6.0}, {"gamma", 0.6}}},
                     {"dt", 0.002},
                     {"duration", 1.0},
                     {"step_control", "locate"},
                     {"event_tolerance", 1e-10},
                     {"lcp_solver", "murty"},
                     {"lcp_solver_options", {{"tolerance", 1e-12}, {"max_pivots", 50}}},
                     {"contact", {{"continue_on_non_p", true}, {"p_exact_max", 4}}}};
  doc["output"] = {{"history", false}, {"history_interval", 0.01}, {"peaks", "sampled"}};
  doc["structures"][0]["damping"] = {
      {"type", "rayleigh"}, {"targets", {{{"omega", 10.0}, {"zeta", 0.05}}, {{"omega", 30.0}, {"zeta", 0.05}}}}};
  doc["damping"] = {{"type", "modal"}, {"ratios", {0.02}}};
  TempFolder dir("abut-scene-file-test");
  const Scene s = ReadSceneFile(Write(dir.path(), "s.json", doc.dump()).string());
  EXPECT_EQ(s.analysis.integrator, "newmark");
  const auto integrator = integrators::makeIntegrator(s.analysis.integrator, s.analysis.integrator_options);
  const auto& newmark = dynamic_cast<const integrators::Newmark&>(*integrator);
  EXPECT_EQ(newmark.options().beta, 1.0 / 6.0);
  EXPECT_EQ(newmark.options().gamma, 0.6);
  EXPECT_EQ(s.analysis.transient.step_control, StepControl::kLocate);
  EXPECT_EQ(s.analysis.transient.event_tolerance, 1e-10);
  EXPECT_EQ(s.analysis.lcp_solver, "murty");
  const auto solver = contact::makeLcpSolver(s.analysis.lcp_solver, s.analysis.lcp_solver_options);
  EXPECT_EQ(dynamic_cast<const contact::MurtyPivotingSolver&>(*solver).options().max_pivots, 50);
  EXPECT_EQ(solver->tolerance(), 1e-12);
  EXPECT_TRUE(s.analysis.contact.continue_on_non_p);
  EXPECT_EQ(s.analysis.contact.p_exact_max, 4);
  EXPECT_FALSE(s.output.record_history);
  EXPECT_EQ(s.output.history_interval, 0.01);
  EXPECT_EQ(s.output.peaks, PeakEstimate::kSampled);
  EXPECT_EQ(ReadSceneFile(Write(dir.path(), "d.json", oscillatorsDocument().dump()).string()).output.peaks,
            PeakEstimate::kInterpolated);
  const RayleighDamping r = std::get<RayleighDamping>(s.structure_damping.at("A"));
  const RayleighDamping expected = RayleighDamping::fromRatios(10.0, 0.05, 30.0, 0.05);
  EXPECT_EQ(r.alpha, expected.alpha);
  EXPECT_EQ(r.beta, expected.beta);
  EXPECT_EQ(std::get<ModalDamping>(s.damping).ratios, std::vector<double>{0.02});
}

TEST(SceneFile, OverridesChangeTheDocumentBeforeItIsRead) {
  TempFolder dir("abut-scene-file-test");
  const fs::path file = Write(dir.path(), "s.json", oscillatorsDocument().dump());
  const Scene s = ReadSceneFile(file.string(), {{"/coupled", false},
                                                {"/interfaces/0/pairs/0/gap", 0.02},
                                                {"/analysis/step_control", "locate"}});
  EXPECT_FALSE(s.coupled);
  EXPECT_EQ(s.interfaces[0].pairs[0].gap, 0.02);
  EXPECT_EQ(s.analysis.transient.step_control, StepControl::kLocate);
  // A pointer whose parent is missing / an array item that does not exist.
  for (const std::string ptr : {"/nothing/here", "/interfaces/3/gap"}) {
    try {
      (void)ReadSceneFile(file.string(), {{ptr, 1.0}});
      ADD_FAILURE() << ptr;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), ptr);
      EXPECT_NE(std::string(e.what()).find("s.json"), std::string::npos);
    }
  }
}

// ---------------------------------------------------------------- bad input

TEST(SceneFileBadInput, MissingField) {
  json doc = oscillatorsDocument();
  doc["analysis"].erase("dt");
  ExpectBadInput(doc, "/analysis/dt", "(missing)");
}

TEST(SceneFileBadInput, WrongType) {
  json doc = oscillatorsDocument();
  doc["structures"][0]["nodes"][1]["mass"] = "heavy";
  ExpectBadInput(doc, "/structures/0/nodes/1/mass", "\"heavy\"");
  doc = oscillatorsDocument();
  doc["interfaces"][0]["pairs"][0]["gap"] = "5 mm";
  ExpectBadInput(doc, "/interfaces/0/pairs/0/gap", "\"5 mm\"");
}

TEST(SceneFileBadInput, UnknownFieldIsRejected) {
  json doc = oscillatorsDocument();
  doc["structures"][1]["springs"][0]["stiffness"] = 5;
  ExpectBadInput(doc, "/structures/1/springs/0/stiffness", "5");
  doc = oscillatorsDocument();
  doc["analysis"]["time_step"] = 0.01;  // a typo of "dt"
  ExpectBadInput(doc, "/analysis/time_step", "0.01");
  doc = oscillatorsDocument();
  doc["analysis"]["integrator_options"] = {{"beta", 0.25}};  // houbolt has no options
  ExpectBadInput(doc, "/analysis/integrator_options/beta", "0.25");
  doc["analysis"]["integrator"] = "newmark";
  doc["analysis"]["integrator_options"] = {{"beta", 0.7}};  // out of (0, 0.5]
  ExpectBadInput(doc, "/analysis/integrator_options/beta", "0.7");
  doc = oscillatorsDocument();
  doc["analysis"]["lcp_solver_options"] = {{"max_pivots", 2.5}};  // lemke's limit is an integer
  ExpectBadInput(doc, "/analysis/lcp_solver_options/max_pivots", "2.5");
  doc["analysis"]["lcp_solver_options"] = {{"max_sweeps", 10}};  // a pgs option, not lemke's
  ExpectBadInput(doc, "/analysis/lcp_solver_options/max_sweeps", "10");
}

TEST(SceneFileBadInput, BadLawParameter) {
  json doc = oscillatorsDocument();
  doc["interfaces"][0]["pairs"][0]["normal_law"] = {{"type", "piecewise_linear"},
                                                    {"points", {{0.001, 0}, {0.002, 500}}}};
  ExpectBadInput(doc, "/interfaces/0/pairs/0/normal_law/points", "0.001");
  doc["interfaces"][0]["pairs"][0]["normal_law"] = {{"type", "linear"}, {"kc", 1e6}, {"k_c", 2e6}};
  ExpectBadInput(doc, "/interfaces/0/pairs/0/normal_law/k_c", "2000000");
}

TEST(SceneFileBadInput, UnknownLawName) {
  json doc = oscillatorsDocument();
  doc["interfaces"][0]["pairs"][0]["normal_law"]["type"] = "elasto-plastic";
  ExpectBadInput(doc, "/interfaces/0/pairs/0/normal_law/type", "elasto-plastic");
}

TEST(SceneFileBadInput, MissingGroundMotionFile) {
  json doc = oscillatorsDocument();
  doc["ground_motions"][0] = {{"type", "at2"}, {"file", "records/missing.AT2"}, {"direction", "x"}};
  ExpectBadInput(doc, "/ground_motions/0/file", "records/missing.AT2");
}

TEST(SceneFileBadInput, MalformedGroundMotionFileNamesTheSceneField) {
  TempFolder dir("abut-scene-file-test");
  Write(dir.path(), "broken.AT2", "header\nno npts line here\n0.1 0.2\n");
  json doc = oscillatorsDocument();
  doc["ground_motions"][0] = {{"type", "at2"}, {"file", "broken.AT2"}, {"direction", "x"}};
  const fs::path file = Write(dir.path(), "scene.json", doc.dump());
  try {
    (void)ReadSceneFile(file.string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "/ground_motions/0/file");
    EXPECT_NE(std::string(e.what()).find("NPTS"), std::string::npos) << e.what();  // the reader's reason
  }
}

TEST(SceneFileBadInput, ReferencesAndGeometry) {
  json doc = oscillatorsDocument();
  doc["interfaces"][0]["pairs"][0]["b"] = {{"node", "C-roof"}};
  ExpectBadInput(doc, "/interfaces/0/pairs/0/b/node", "C-roof");
  doc = oscillatorsDocument();
  doc["structures"][1]["springs"][0]["nodes"][0] = "A-base";  // a node of another structure
  ExpectBadInput(doc, "/structures/1/springs/0/nodes/0", "A-base");
  doc = oscillatorsDocument();
  doc["interfaces"][0]["pairs"][0]["normal"] = {1, 1, 0};
  ExpectBadInput(doc, "/interfaces/0/pairs/0/normal", "[1,1,0]");
  doc = oscillatorsDocument();
  doc["interfaces"][0]["pairs"][0]["tangential_law"] = {{"type", "coulomb"}, {"f", 0.4}, {"kt", 1e6}};
  ExpectBadInput(doc, "/interfaces/0/pairs/0/tangential_law", "coulomb");
  // Friction with a normal law allowing tension: a pulling force has no Coulomb cone.
  doc = oscillatorsDocument();
  auto& pair = doc["interfaces"][0]["pairs"][0];
  pair["normal_law"] = {{"type", "kelvin_voigt"}, {"k", 1e6}, {"c", 100.0}, {"tension", true}};
  pair["tangents"] = {{0, 1, 0}};
  pair["tangential_law"] = {{"type", "coulomb"}, {"f", 0.4}, {"kt", 1e6}};
  ExpectBadInput(doc, "/interfaces/0/pairs/0/tangential_law", "coulomb");
  doc = oscillatorsDocument();
  doc["structures"][0]["nodes"][1]["fix"] = {"uz"};  // a 3-DOF node has no uz
  ExpectBadInput(doc, "/structures/0/nodes/1/fix/0", "uz");
  doc = oscillatorsDocument();
  doc["structures"][1]["nodes"][0]["id"] = "A-base";  // ids are unique in the scene
  ExpectBadInput(doc, "/structures/1/nodes/0/id", "A-base");
}

TEST(SceneFileBadInput, UnitsFormatAndNames) {
  json doc = oscillatorsDocument();
  doc["units"]["force"] = "kip";
  ExpectBadInput(doc, "/units/force", "kip");
  doc = oscillatorsDocument();
  doc["format"] = "abut-scene-0";
  ExpectBadInput(doc, "/format", "abut-scene-0");
  doc = oscillatorsDocument();
  doc["analysis"]["integrator"] = "runge-kutta";
  ExpectBadInput(doc, "/analysis/integrator", "runge-kutta");
  doc = oscillatorsDocument();
  doc["analysis"]["lcp_solver"] = "gurobi";
  ExpectBadInput(doc, "/analysis/lcp_solver", "gurobi");
  doc = oscillatorsDocument();
  doc["analysis"]["dt"] = -0.001;
  ExpectBadInput(doc, "/analysis/dt", "-0.001");
}

TEST(SceneFileBadInput, SyntaxErrorsAndRepeatedKeys) {
  TempFolder dir("abut-scene-file-test");
  const fs::path bad = Write(dir.path(), "broken.json", "{\n  \"format\": \"abut-scene-1\",\n  \"units\": {,}\n}\n");
  try {
    (void)ReadSceneFile(bad.string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("broken.json"), std::string::npos);
    EXPECT_NE(what.find("line 3"), std::string::npos) << what;
  }
  const fs::path twice =
      Write(dir.path(), "twice.json", R"({"format": "abut-scene-1", "structures": [{"name": "A", "name": "B"}]})");
  try {
    (void)ReadSceneFile(twice.string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "/structures/0/name") << e.what();
    EXPECT_NE(std::string(e.what()).find("twice.json"), std::string::npos);
  }
  try {
    (void)ReadSceneFile((dir.path() / "absent.json").string());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("absent.json"), std::string::npos);
  }
}

// ---------------------------------------------------------------- robustness (issue 11, section 2)

// Reads text as a scene file and returns the InputError (a failure if there is none).
InputError BadText(const std::string& text, const std::string& name = "robust.json") {
  TempFolder dir("abut-scene-file-test");
  const fs::path file = Write(dir.path(), name, text);
  try {
    (void)ReadSceneFile(file.string());
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", "", "", "");
}

TEST(SceneFileBadInput, DeepNestingIsRefusedWhereItGoesTooDeep) {
  // 100000 levels crashed the reader (recursive dump, copy); refused past 64 levels,
  // at the pointer where the 65th opens, wherever it is.
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::string doc = oscillatorsDocument().dump();
  std::string at64;
  for (int i = 0; i < 64; ++i) at64 += "/0";
  for (const auto& [text, field] :
       std::vector<std::pair<std::string, std::string>>{
           {deep, at64},
           {"{\"description\": " + deep + ", " + doc.substr(1), "/description" + at64.substr(2)},
           {"{\"zz\": " + deep + ", " + doc.substr(1), "/zz" + at64.substr(2)}}) {
    const InputError e = BadText(text);
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_NE(std::string(e.what()).find("robust.json"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("at most 64 levels"), std::string::npos) << e.what();
  }
  // 64 levels are read (and then rejected as the wrong type, not as too deep).
  const InputError ok = BadText("{\"description\": " + std::string(63, '[') + std::string(63, ']') + ", " + doc.substr(1));
  EXPECT_EQ(ok.field(), "/description") << ok.what();
}

TEST(SceneFileBadInput, ANumberBeyondADoubleNamesTheFileAndField) {
  // 1e400 was nlohmann's out_of_range: exit 1 and no file or field.
  std::string text = oscillatorsDocument().dump();
  const std::string dt = "\"dt\":0.001";
  ASSERT_NE(text.find(dt), std::string::npos);
  text.replace(text.find(dt), dt.size(), "\"dt\":1e400");
  const InputError e = BadText(text);
  EXPECT_EQ(e.field(), "/analysis/dt") << e.what();
  EXPECT_EQ(e.value(), "1e400") << e.what();
  EXPECT_NE(std::string(e.what()).find("robust.json"), std::string::npos);
  // A syntax error inside an array names the item.
  EXPECT_EQ(BadText(R"({"format": "abut-scene-1", "structures": [1, 2, }]})").field(), "/structures/2");
}

TEST(SceneFileBadInput, IdsAreUniqueAcrossKinds) {
  json doc = oscillatorsDocument();
  doc["structures"][0]["springs"][0]["id"] = "A-base";  // a spring named like a node
  ExpectBadInput(doc, "/structures/0/springs/0/id", "A-base");
  doc = oscillatorsDocument();
  doc["interfaces"][0]["pairs"][0]["name"] = "B-storey";  // a pair named like an element
  ExpectBadInput(doc, "/interfaces/0/pairs/0/name", "B-storey");
}

TEST(SceneFileBadInput, CoordinatesAreBounded) {
  // 1e308 gave an infinite Mz (null in summary.json) and exit 0.
  json doc = oscillatorsDocument();
  doc["structures"][0]["nodes"][1]["xyz"] = {1e308, 0, 0};
  ExpectBadInput(doc, "/structures/0/nodes/1/xyz/0", "1e+308");
  doc = oscillatorsDocument();
  doc["structures"][1]["reference_point"] = {0, -2e6, 0};
  ExpectBadInput(doc, "/structures/1/reference_point/1", "-2000000");
  doc = oscillatorsDocument();
  doc["structures"][0]["nodes"][1]["xyz"] = {1e6, 0, 0};  // the limit itself is accepted
  EXPECT_NO_THROW((void)ParseScene(doc, "s.json", "."));
}

TEST(SceneFileBadInput, RunsBeyondTheStepLimitAreRefused) {
  // dt 1e-300 and duration 1e19 ran 0 steps (exit 0, all peaks 0); 1e-9 and 5e9 ran for ever.
  json doc = oscillatorsDocument();
  doc["analysis"]["dt"] = 1e-300;
  ExpectBadInput(doc, "/analysis/dt", "1e-300");
  doc["analysis"]["dt"] = 1e-9;
  ExpectBadInput(doc, "/analysis/dt", "1e-09");
  doc = oscillatorsDocument();
  doc["analysis"]["duration"] = 5e9;
  ExpectBadInput(doc, "/analysis/duration", "5000000000");
  doc["analysis"]["duration"] = 1e19;
  ExpectBadInput(doc, "/analysis/duration", "1e+19");
  // The limit is a field: 0.5 s / 1 ms = 500 steps.
  doc = oscillatorsDocument();
  doc["analysis"]["max_steps"] = 499;
  try {
    (void)ParseScene(doc, "s.json", ".");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "/analysis/dt");
    EXPECT_NE(std::string(e.what()).find("at most 499 steps"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--max-steps"), std::string::npos) << e.what();
  }
  doc["analysis"]["max_steps"] = 500;
  EXPECT_EQ(ParseScene(doc, "s.json", ".").analysis.transient.max_steps, 500);
}

TEST(SceneFileBadInput, PeakEstimateIsOneOfTheNamedOnes) {
  json doc = oscillatorsDocument();
  doc["output"] = {{"peaks", "nearest"}};
  ExpectBadInput(doc, "/output/peaks", "nearest");
}

TEST(SceneFileBadInput, HistoryIntervalIsAMultipleOfDt) {
  // 2.5 ms at dt = 1 ms gave rows 3 ms and 2 ms apart by turns.
  json doc = oscillatorsDocument();
  doc["output"] = {{"history", true}, {"history_interval", 0.0025}};
  ExpectBadInput(doc, "/output/history_interval", "0.0025");
  for (double ok : {0.0, 0.0005, 0.001, 0.003, 0.1}) {
    doc["output"] = {{"history", true}, {"history_interval", ok}};
    EXPECT_NO_THROW((void)ParseScene(doc, "s.json", ".")) << ok;
  }
  doc["output"] = {{"history_interval", 0.0025}, {"history", false}};  // no history: nothing to space
  EXPECT_NO_THROW((void)ParseScene(doc, "s.json", "."));
  doc["output"] = {{"history_interval", 0.0025}};  // history is off unless asked for
  EXPECT_NO_THROW((void)ParseScene(doc, "s.json", "."));
}

TEST(SceneFileBadInput, HistoryBeyondItsLimitIsRefused) {
  // 0.5 s every 2 ms: 251 rows x (t, ag, 6 x 2 structures, 3 x 1 pair) = 251 x 17 = 4267 values.
  json doc = oscillatorsDocument();
  doc["output"] = {{"history", true}, {"max_history_values", 4266}};
  try {
    (void)ParseScene(doc, "s.json", ".");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "/output/history_interval");
    EXPECT_NE(std::string(e.what()).find("251 rows x 17 columns"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--max-history-values"), std::string::npos) << e.what();
  }
  doc["output"] = {{"max_history_values", 4267}};
  EXPECT_NO_THROW((void)ParseScene(doc, "s.json", "."));
}

TEST(SceneFileBadInput, NormalLawsBeyondTheSegmentLimitAreRefused) {
  // A 100000-point crushing curve took 2.4 GB (one LCP unknown per segment).
  json doc = oscillatorsDocument();
  doc["interfaces"][0]["pairs"][0]["normal_law"] = {{"type", "piecewise_linear"},
                                                    {"points", {{0, 0}, {0.001, 100}, {0.002, 50}, {0.003, 80}}}};
  // Four segments: three between the points and the one held beyond the last.
  doc["analysis"]["max_law_segments"] = 3;
  try {
    (void)ParseScene(doc, "s.json", ".");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "/interfaces/0/pairs/0/normal_law");
    EXPECT_NE(std::string(e.what()).find("at most 3 segments (this one has 4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--max-law-segments"), std::string::npos) << e.what();
  }
  doc["analysis"]["max_law_segments"] = 4;
  EXPECT_NO_THROW((void)ParseScene(doc, "s.json", "."));
}

TEST(SceneFileBadInput, RecordSamplingStepsAreBounded) {
  json doc = oscillatorsDocument();
  doc["ground_motions"][0] = {{"type", "table"}, {"dt", 1e-300}, {"values", {0, 1, 0}}, {"direction", "x"}};
  ExpectBadInput(doc, "/ground_motions/0/dt", "1e-300");
  doc["ground_motions"][0] = {{"type", "table"}, {"times", {0, 1e300}}, {"values", {0, 1}}, {"direction", "x"}};
  ExpectBadInput(doc, "/ground_motions/0/times/1", "1e+300");
}

// A scene of the oscillators under a record file written beside it; the InputError.
InputError RecordError(const std::string& record_name, const std::string& record, const json& motion) {
  TempFolder dir("abut-scene-file-test");
  Write(dir.path(), record_name, record);
  json doc = oscillatorsDocument();
  doc["ground_motions"][0] = motion;
  const fs::path file = Write(dir.path(), "scene.json", doc.dump());
  try {
    (void)ReadSceneFile(file.string());
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "/ground_motions/0/file") << e.what();
    EXPECT_EQ(std::string(e.what()).find("<api>"), std::string::npos) << e.what();
    return e;
  }
  ADD_FAILURE() << "no InputError for " << record_name;
  return InputError("", "", "", "");
}

TEST(SceneFileBadInput, MalformedRecordHeadersAndColumns) {
  const auto at2 = [](const std::string& header) {
    return "PEER record\nline 2\nline 3\n" + header + "\n0.1 0.2 0.3\n0.4 0.5\n";
  };
  const json motion = {{"type", "at2"}, {"file", "r.AT2"}, {"direction", "x"}};
  // DT 1e-300 squeezed the record into nothing, 1e300 stretched its first value (exit 0, nonsense).
  for (const char* dt : {"1e-300", "1e300"}) {
    const InputError e = RecordError("r.AT2", at2(fmt::format("NPTS=    5, DT= {} SEC", dt)), motion);
    EXPECT_NE(std::string(e.what()).find("sampling step in [1e-06, 10] s"), std::string::npos) << e.what();
  }
  // NPTS 1e14 threw std::bad_alloc (exit 1): now the record is merely truncated.
  const InputError npts = RecordError("r.AT2", at2("NPTS= 100000000000000, DT= .01 SEC"), motion);
  EXPECT_NE(std::string(npts.what()).find("truncated: 5 values read"), std::string::npos) << npts.what();
  // Two columns "t a" with a dt: the times were read as accelerations.
  std::string two;
  for (int i = 0; i < 10; ++i) two += fmt::format("{} {}\n", 0.01 * i, 0.5 * (i % 3));
  const InputError cols =
      RecordError("r.txt", two, {{"type", "plain"}, {"file", "r.txt"}, {"dt", 0.01}, {"direction", "x"}});
  EXPECT_NE(std::string(cols.what()).find("no \"dt\" for a two-column"), std::string::npos) << cols.what();
  // ... but several values a line with a dt remain a one-column record read in order.
  TempFolder dir("abut-scene-file-test");
  Write(dir.path(), "r.txt", "0.1 0.2 0.3\n0.4 0.5 0.6\n0.7 0.8\n");
  json doc = oscillatorsDocument();
  doc["ground_motions"][0] = {{"type", "plain"}, {"file", "r.txt"}, {"dt", 0.01}, {"direction", "x"}};
  EXPECT_NO_THROW((void)ReadSceneFile(Write(dir.path(), "scene.json", doc.dump()).string()));
}

// ---------------------------------------------------------------- ObjectReader

TEST(ObjectReader, PointersEscapeAndUnknownKeysAreReported) {
  EXPECT_EQ(childPointer("/a", "b/c~d"), "/a/b~1c~0d");
  EXPECT_EQ(childPointer("/a", 3), "/a/3");
  const json j = {{"x", 1.5}, {"typo", true}};
  ObjectReader r(j, "f.json", "/obj");
  EXPECT_EQ(r.number("x"), 1.5);
  EXPECT_EQ(r.number("y", 2.0), 2.0);
  try {
    r.Finish();
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "/obj/typo");
    EXPECT_EQ(e.value(), "true");
  }
}

}  // namespace scene_file_test
}  // namespace abut
