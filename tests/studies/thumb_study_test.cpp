// The human thumb experiment (studies/thumb_study.hpp) as a library call: the fit's data
// selection, the press at level 0, the profile point and the cross-section, and the skin-layer
// rejection; `softgrasp thumb` end to end is tests/cli/thumb_*_test.cpp.
#include "softgrasp/studies/thumb_study.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "softgrasp/core/error.hpp"
#include "softgrasp/studies/study_input_error.hpp"

namespace softgrasp::studies {
namespace {

io::HumanDataPoint point(double force, double area) {
  io::HumanDataPoint p;
  p.force = force;
  p.value = area;
  return p;
}

TEST(StudiesThumb, FitDataAreTheContactAreasInRange) {
  io::HumanFingerpadData d;
  d.contact_area = {point(0.1, 1e-5), point(0.25, 2e-5), point(2.0, 5e-5), point(5.0, 8e-5),
                    point(6.0, 9e-5)};
  d.force_displacement = {point(1.0, 1e-3)};
  const fem::ContactAreaData f = thumb_fit_data(d);
  EXPECT_EQ(f.forces, (std::vector<double>{0.25, 2.0, 5.0}));
  EXPECT_EQ(f.areas, (std::vector<double>{2e-5, 5e-5, 8e-5}));
}

TEST(StudiesThumb, PressAtLevelZeroWithoutData) {
  ThumbStudyOptions o;
  o.forces = {0.25, 0.5};
  std::ostringstream progress;
  const ThumbExperiment e = run_thumb_experiment(o, nullptr, &progress);
  ASSERT_EQ(e.press.points.size(), 2u);
  for (const auto& p : e.press.points) {
    EXPECT_EQ(p.status, fem::SolveStatus::kConverged);
    EXPECT_GT(p.contact_area, 0.0);
  }
  EXPECT_GT(e.press.points[1].contact_area, e.press.points[0].contact_area);
  EXPECT_FALSE(e.fit_attempted);
  EXPECT_FALSE(e.skin.has_value());
  EXPECT_EQ(e.options.material.youngs_modulus, 1e5);
  EXPECT_NE(progress.str().find("thumb: level 0:"), std::string::npos) << progress.str();
  // both forces are ≤ 5 N: the larger one's profile is shown
  EXPECT_EQ(thumb_profile_point(e.press), 1u);
  ASSERT_EQ(e.press.solutions.size(), 2u);
  const ThumbCrossSection c = thumb_cross_section(e, 1);
  EXPECT_FALSE(c.rest.empty());
  EXPECT_FALSE(c.deformed.empty());
  EXPECT_FALSE(c.bone.empty());
  // v grows inwards from the pad point (v = 0 at rest); the plane presses the pad in to
  // v = approach and the tissue stays behind it
  auto v_min = [](const std::vector<SectionSegment>& set) {
    double v = 1.0;
    for (const auto& g : set) v = std::min({v, g[1], g[3]});
    return v;
  };
  const double delta = e.press.points[1].approach;
  EXPECT_NEAR(v_min(c.rest), 0.0, 1e-3 * delta + 1e-9);
  EXPECT_GT(v_min(c.deformed), 0.5 * delta);
  EXPECT_GE(v_min(c.deformed), delta - 1e-3 * delta);
  EXPECT_THROW(thumb_cross_section(e, 2), InvalidInput);
}

TEST(StudiesThumb, NoDataPointInRangeIsANoteNotAFit) {
  io::HumanFingerpadData d;
  d.contact_area = {point(8.0, 1e-4)};
  ThumbStudyOptions o;
  o.forces = {0.25};
  o.keep_solutions = false;
  const ThumbExperiment e = run_thumb_experiment(o, &d);
  EXPECT_TRUE(e.fit_attempted);
  EXPECT_TRUE(e.fit_data.forces.empty());
  EXPECT_EQ(e.fit_note,
            "no fit: the data file has no contact-area point in [0.25, 5] N (1 points in all)");
  EXPECT_TRUE(e.press.solutions.empty());
}

TEST(StudiesThumb, ASkinWithNoTetIsRejectedNamingTheField) {
  ThumbStudyOptions o;
  o.forces = {0.25};
  o.skin = ThumbSkin{{1e6, 0.49}, 1e-6};
  try {
    run_thumb_experiment(o);
    ADD_FAILURE() << "no exception";
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()).rfind("skin.thickness: 1e-06 m puts no tet of the level-0", 0),
              0u)
        << e.what();
  }
}

// validate runs before any meshing, fit or press and names the field.
TEST(StudiesThumb, RejectsOptionsBeforeAnyWork) {
  struct Case {
    void (*edit)(ThumbStudyOptions&);
    const char* field;
    const char* detail;
  };
  const Case cases[] = {
      {[](ThumbStudyOptions& o) { o.level = 3; }, "level", "must be 0, 1 or 2, got 3"},
      {[](ThumbStudyOptions& o) { o.forces = {}; }, "forces",
       "must hold at least one force (N), got none"},
      {[](ThumbStudyOptions& o) { o.forces = {1.0, -1.0}; }, "forces",
       "must be finite and > 0 (N), got -1"},
      {[](ThumbStudyOptions& o) { o.youngs_modulus = 0.0; }, "youngs_modulus",
       "must be finite and > 0 (Pa), got 0"},
      {[](ThumbStudyOptions& o) { o.poissons_ratio = 0.5; }, "poissons_ratio",
       "must be in (-1, 0.5), got 0.5"},
      {[](ThumbStudyOptions& o) { o.skin = ThumbSkin{{1e6, 0.49}, -1e-3}; }, "skin.thickness",
       "must be finite and > 0 (m), got -0.001"},
      {[](ThumbStudyOptions& o) { o.skin = ThumbSkin{{-1.0, 0.49}, 1e-3}; }, "skin.material",
       "youngs_modulus"},
  };
  for (const Case& c : cases) {
    ThumbStudyOptions o;
    c.edit(o);
    try {
      run_thumb_experiment(o);
      ADD_FAILURE() << "accepted a bad " << c.field;
    } catch (const StudyInputError& e) {
      EXPECT_EQ(e.field(), c.field);
      EXPECT_EQ(e.detail().rfind(c.detail, 0), 0u) << e.what();
    }
  }
}

}  // namespace
}  // namespace softgrasp::studies
