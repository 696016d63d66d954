// fragility_data (lib/batch/fragility_data.hpp): counting exceedances per stripe,
// IDA limit intensities by interpolation from the origin, filters, failed runs, and
// the axes a fit must not mix.
#include "lib/batch/fragility_data.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "lib/core/errors.hpp"
#include "tests/support/temp_folder.hpp"

namespace abut::batch {
namespace fragility_data_test {

using Kind = StudyColumn::Kind;

class FragilityDataTest : public ::testing::Test {
 protected:
  abut::testing::TempFolder folder_{"abut-fragility-data-test"};

  // record (text) x sa x gap, status, message, drift: drift = factor(record) * sa,
  // failed where `fails(record, sa)`.
  StudyDatabase MakeStudy(bool with_failures) {
    StudyIdentity id;
    id.study_file = "ida.json";
    id.study_text = "{}";
    id.study_hash = "aa";
    id.scene_hash = "bb";
    id.abut_version = "test";
    const std::vector<std::string> records = {"/data/elCentro.AT2", "/data/kobe.AT2", "/data/north.AT2"};
    const std::vector<double> factors = {0.01, 0.02, 0.004};
    const std::vector<double> sas = {0.5, 1.0, 1.5, 2.0};
    const std::vector<double> gaps = {0.0, 0.02};
    id.task_count = static_cast<long long>(records.size() * sas.size() * gaps.size());
    const std::vector<StudyColumn> columns = {{"record", Kind::kText},  {"sa", Kind::kReal},
                                              {"gap", Kind::kReal},     {"status", Kind::kText},
                                              {"message", Kind::kText}, {"A.storey1.drift_x", Kind::kReal}};
    StudyDatabase db = StudyDatabase::Open(folder_.path() / "study.sqlite", id, columns);
    std::vector<StudyRow> rows;
    long long task = 0;
    for (std::size_t r = 0; r < records.size(); ++r)
      for (const double sa : sas)
        for (const double gap : gaps) {
          const bool failed = with_failures && r == 1 && sa == 1.5;
          StudyRow row{task++,
                       {records[r], sa, gap, std::string(failed ? "failed" : "ok"), std::string(""),
                        failed ? StudyValue{} : StudyValue{factors[r] * sa * (gap > 0 ? 0.5 : 1.0)}}};
          rows.push_back(row);
        }
    db.InsertMany(rows);
    return db;
  }
  static FragilityQuery Query(const std::string& record = "record") {
    FragilityQuery q;
    q.measure = "A.storey1.drift_x";
    q.limit = 0.015;
    q.intensity = "sa";
    q.record = record;
    q.where = {{"gap", "0"}};
    return q;
  }
};

TEST_F(FragilityDataTest, StripesCountTheRunsAtOrAboveTheLimit) {
  const StudyDatabase db = MakeStudy(false);
  const StripeData d = fragilityStripes(db, Query());
  // drift = 0.01 sa, 0.02 sa, 0.004 sa (gap 0): >= 0.015 for sa >= 1.5, >= 0.75, never.
  ASSERT_EQ(d.stripes.size(), 4u);
  const int expected[] = {0, 1, 2, 2};
  for (std::size_t j = 0; j < 4; ++j) {
    EXPECT_EQ(d.stripes[j].runs, 3);
    EXPECT_EQ(d.stripes[j].exceeded, expected[j]) << "sa " << d.stripes[j].intensity;
  }
  EXPECT_EQ(d.runs_used, 12);
}

TEST_F(FragilityDataTest, IdaLimitIntensitiesInterpolateFromTheOrigin) {
  const StudyDatabase db = MakeStudy(false);
  const IdaData d = idaCurves(db, Query());
  ASSERT_EQ(d.curves.size(), 3u);
  // Linear curves drift = f sa cross 0.015 at sa = 0.015 / f exactly (the first one
  // between 1.0 and 1.5, the second between the origin and 0.5); the third never does.
  EXPECT_NEAR(d.curves[0].limit.intensity, 1.5, 1e-12);
  EXPECT_TRUE(d.curves[0].limit.reached);
  EXPECT_NEAR(d.curves[1].limit.intensity, 0.75, 1e-12);
  EXPECT_FALSE(d.curves[2].limit.reached);
  EXPECT_EQ(d.curves[2].limit.intensity, 2.0);  // censored at its largest intensity
  // A filter by file name selects the same rows as the full path.
  FragilityQuery by_name = Query();
  by_name.where.emplace_back("record", "kobe.AT2");
  const IdaData one = idaCurves(db, by_name);
  ASSERT_EQ(one.curves.size(), 1u);
  EXPECT_EQ(one.curves[0].record, "/data/kobe.AT2");
}

TEST_F(FragilityDataTest, FailedRunsAreLeftOutOrCountedAsExceeding) {
  const StudyDatabase db = MakeStudy(true);  // kobe fails at sa = 1.5
  FragilityQuery q = Query();
  const StripeData left_out = fragilityStripes(db, q);
  EXPECT_EQ(left_out.failed_excluded, 1);
  EXPECT_EQ(left_out.stripes[2].runs, 2);
  q.failed = FailedRuns::kExceed;
  const StripeData exceeding = fragilityStripes(db, q);
  EXPECT_EQ(exceeding.failed_exceeding, 1);
  EXPECT_EQ(exceeding.stripes[2].runs, 3);
  EXPECT_EQ(exceeding.stripes[2].exceeded, 2);
  // IDA: kobe crosses at 0.75 before it fails, either way; a failure before the crossing
  // sets the limit intensity to the failed run's intensity.
  EXPECT_NEAR(idaCurves(db, q).curves[1].limit.intensity, 0.75, 1e-12);
  const std::vector<std::pair<double, double>> failing = {{0.5, 0.005}, {1.0, std::nan("")}, {1.5, 0.02}};
  EXPECT_EQ(idaLimitIntensity(failing, 0.015, FailedRuns::kExceed).intensity, 1.0);
  // Left out, the curve goes from (0.5, 0.005) straight to (1.5, 0.02): 0.5 + 1 * 2/3.
  EXPECT_NEAR(idaLimitIntensity(failing, 0.015, FailedRuns::kExclude).intensity, 0.5 + 2.0 / 3.0, 1e-12);
}

TEST_F(FragilityDataTest, AnEmptyStudyIsAnError) {
  StudyIdentity id;
  id.study_file = "empty.json", id.study_text = "{}", id.study_hash = "aa", id.scene_hash = "bb", id.task_count = 4;
  const StudyDatabase db = StudyDatabase::Open(folder_.path() / "empty.sqlite", id,
                                               {{"sa", Kind::kReal}, {"status", Kind::kText}, {"A.Ux", Kind::kReal}});
  FragilityQuery q;
  q.measure = "A.Ux", q.limit = 0.01, q.intensity = "sa";
  try {
    (void)fragilityStripes(db, q);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("a study with runs that match"), std::string::npos) << e.what();
  }
}

TEST_F(FragilityDataTest, AnAxisLeftVaryingOrAMissingColumnIsNamed) {
  const StudyDatabase db = MakeStudy(false);
  const auto message = [&](FragilityQuery q, bool ida) {
    try {
      if (ida)
        (void)idaCurves(db, q);
      else
        (void)fragilityStripes(db, q);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  FragilityQuery q = Query();
  q.where.clear();
  EXPECT_NE(message(q, false).find("field 'gap' has value '0, 0.02'"), std::string::npos) << message(q, false);
  q = Query("");
  EXPECT_NE(message(q, false).find("--where record=VALUE (or name it --record)"), std::string::npos);
  q = Query();
  q.measure = "A.storey9.drift_x";
  EXPECT_NE(message(q, false).find("--measure"), std::string::npos);
  q = Query();
  q.intensity = "record";
  EXPECT_NE(message(q, false).find("a numeric axis"), std::string::npos);
  q = Query();
  q.where = {{"gap", "0.5"}};
  EXPECT_NE(message(q, true).find("runs that match"), std::string::npos);
  q = Query();
  q.measure = "status";
  EXPECT_NE(message(q, false).find("a peak column"), std::string::npos);
}

}  // namespace fragility_data_test
}  // namespace abut::batch
