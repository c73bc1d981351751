// The DXF corpus (tests/data/dxf, written by scripts/make_dxf_corpus.py) through
// import_plan: good drawings give the free area derived here by hand from what
// each drawing's comment says it holds; broken ones import or are an InputError.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "fpx/floorplan/import.hpp"
#include "fpx/geometry/input_error.hpp"
#include "fpx/geometry/validate.hpp"

namespace fpx::floorplan {
namespace {

constexpr double kPi = std::numbers::pi;

std::string corpus(const std::string& name) {
  return (std::filesystem::path(FPX_SOURCE_DIR) / "tests/data/dxf" / name).string();
}

struct CorpusCase {
  std::string file;
  double area_m2 = 0.0;                 // expected free area (all regions kept)
  double below_m2 = 0.0;                // allowed shortfall (chords inside arcs cut the area)
  double above_m2 = 0.0;                // allowed excess (chords inside hatched columns)
  std::vector<std::string> notes = {};  // substrings some note must contain
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const CorpusCase& c, std::ostream* os) { *os << c.file; }

class DxfCorpus : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(DxfCorpus, FreeAreaAsDrawn) {
  const CorpusCase& c = GetParam();
  const Plan plan = import_plan(corpus(c.file));
  EXPECT_FALSE(geometry::find_polygon_problem(plan.free));
  for (const auto& r : plan.other_regions) EXPECT_FALSE(geometry::find_polygon_problem(r));
  const double area = summarize(plan).free_area_m2;
  EXPECT_GE(area, c.area_m2 - c.below_m2 - 1e-6);
  EXPECT_LE(area, c.area_m2 + c.above_m2 + 1e-6);
  for (const std::string& what : c.notes) {
    bool found = false;
    for (const std::string& note : plan.source.notes) found |= note.find(what) != std::string::npos;
    EXPECT_TRUE(found) << "no note contains '" << what << "'";
  }
}

// One office storey (millimetres): the interior 29.6 x 14.6 m less two corridor
// walls 0.1 m thick and 26.9 m long (three 0.9 m doors each), four partitions
// 0.1 x 5.8 m and six columns 0.4 x 0.4 m.
constexpr double kStorey = 29.6 * 14.6 - 2 * 0.1 * 26.9 - 4 * 0.1 * 5.8 - 6 * 0.16;

// The partition in overshoot.dxf ends at the crossing computed in doubles, as the
// drawing was written; it is snapped onto the slanted wall and its dangling part
// removes 0.05 m x (3.5 + 0.025 - y).
double overshoot_area() {
  const double y0 = 0.9 + 0.01 * 1, y1 = 1.1 + 0.003 * 1, x = 3.0 + 0.1 * 1;
  const double y = y0 + (y1 - y0) * (x / 10.0);
  return 40.0 - 0.05 * (3.525 - y);
}

INSTANTIATE_TEST_SUITE_P(
    Good, DxfCorpus,
    ::testing::Values(
        CorpusCase{"aia_office.dxf",
                   kStorey,
                   0.0,
                   0.0,
                   {"wall layers by AIA/NCS: A-GLAZ, A-WALL, S-COLS (ignored: A-ANNO-DIMS (2), "
                    "A-ANNO-TEXT (6), A-DOOR (12), A-FLOR-PATT (1), A-FURN (24), S-GRID (4))",
                    "ignored: 3 MTEXT, 3 TEXT, 2 DIMENSION"}},
        CorpusCase{"office_tower.dxf", 3 * kStorey},
        // 8 x 5 room less six 0.3 x 0.3 and two 0.3 x 0.6 columns.
        CorpusCase{"nested_blocks.dxf", 40.0 - 6 * 0.09 - 2 * 0.18},
        // Rooms 5.5 x 7 and 5.3 x 7 less columns: circle r 0.25, ellipse 0.5 x 0.2,
        // half disc r 0.5, quarter disc r 1 (their inscribed chords leave a little more).
        CorpusCase{"hatch_walls.dxf", 5.5 * 7 + 5.3 * 7 - kPi*(0.0625 + 0.1 + 0.125 + 0.25), 0.0,
                   0.01 * (kPi * 0.5 + 2.4 + kPi * 0.5 + kPi / 2)},
        // 40 x 20 less the three hatches: normal style fills 100 - 36 + 4, outer 100 -
        // 36, ignore 100, out of 300.
        CorpusCase{"hatch_styles.dxf", 800.0 - 68 - 64 - 100},
        // Quarter disc r 5 (chords lose up to 0.01 x its arc) and a 4 x 3 room.
        CorpusCase{"splines.dxf", 25 * kPi / 4 + 12, 0.01 * 2.5 * kPi},
        CorpusCase{"duplicate_walls.dxf", 3 * 4 + 2.9 * 4, 1e-5},
        CorpusCase{
            "ignored_entities.dxf",
            25.0,
            0.0,
            0.0,
            {"ignored: 3 TEXT, 2 DIMENSION, 2 MTEXT, 1 3DFACE, 1 3DSOLID, 1 IMAGE, 1 LEADER, "
             "1 MLINE, 1 MULTILEADER, 1 POINT, 1 RAY, 1 REGION, 1 VIEWPORT, 1 WIPEOUT, 1 XLINE",
             "ignored: 3 INSERT of undefined blocks: LOGO, XREF_SITE (2)",
             "external reference block 'SITE_XREF' not loaded", "1 paper-space entities skipped"}},
        // 10 x 10 less a diamond pillar of 2 touching the wall, two rooms of 4 touching.
        CorpusCase{"pinched_faces.dxf", 100.0 - 2.0 + 4.0 + 4.0}),
    [](const auto& info) { return info.param.file.substr(0, info.param.file.size() - 4); });

INSTANTIATE_TEST_SUITE_P(
    Broken, DxfCorpus,
    ::testing::Values(
        CorpusCase{"overshoot.dxf", overshoot_area()},
        // A 5 x 5 room holding a self-intersecting hatch (outline only) and a bow tie
        // of two triangles of 1.
        CorpusCase{"self_intersecting.dxf", 25.0 + 2.0, 0.0, 0.0, {"self-intersecting"}},
        // 4 x 3: the stubs 1e-13 m long are rounding noise, no walls.
        CorpusCase{"zero_length.dxf", 12.0, 1e-9, 1e-9, {"9 degenerate curves skipped"}},
        CorpusCase{"tiny_faces.dxf", 100.0, 1e-6},
        CorpusCase{"huge_coordinates.dxf",
                   24.0,
                   0.0,
                   0.0,
                   {"3 curves skipped with a point farther than 1e+08 m"}},
        // 10 x 10 less the 2 x 2 column whose loop had a gap.
        CorpusCase{"unclosed_hatch.dxf",
                   96.0,
                   0.0,
                   0.0,
                   {"1 HATCH boundary loops closed across a gap",
                    "2 HATCH entities skipped: malformed boundary data"}},
        CorpusCase{"bad_splines.dxf", 25.0, 0.0, 0.0, {"4 SPLINE entities skipped"}},
        CorpusCase{"truncated_after_entity.dxf", 25.0}),
    [](const auto& info) { return info.param.file.substr(0, info.param.file.size() - 4); });

TEST(DxfCorpus, OfficeStartsInTheFirstOfficeAndDoorsStayOpen) {
  // The door leaves and swings (A-DOOR) would close every office off the corridor.
  const Plan plan = import_plan(corpus("aia_office.dxf"));
  ASSERT_TRUE(plan.start.has_value());
  EXPECT_NEAR(summarize(plan).reachable_area_m2, kStorey, 1e-6);
}

struct ErrorCase {
  std::string file;
  std::string what;
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const ErrorCase& c, std::ostream* os) { *os << c.file; }

class DxfCorpusErrors : public ::testing::TestWithParam<ErrorCase> {};

TEST_P(DxfCorpusErrors, AreInputErrorsNamingTheFile) {
  const std::string path = corpus(GetParam().file);
  try {
    import_plan(path);
    ADD_FAILURE() << "imported";
  } catch (const geometry::InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(std::string(e.what()).find(GetParam().what), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Broken, DxfCorpusErrors,
                         ::testing::Values(ErrorCase{"block_cycle.dxf", "nesting deeper"},
                                           ErrorCase{"nan_values.dxf", "non-finite"},
                                           ErrorCase{"truncated_mid_group.dxf", "no value line"},
                                           ErrorCase{"no_room.dxf", "enclose no area"},
                                           ErrorCase{"no_walls.dxf", "no walls"},
                                           ErrorCase{"not_a_dxf.dxf", "not a DXF"},
                                           ErrorCase{"binary.dxf", "binary DXF"}),
                         [](const auto& info) {
                           return info.param.file.substr(0, info.param.file.size() - 4);
                         });

// Every file of the corpus, whatever it holds: a plan or an InputError.
TEST(DxfCorpus, EveryFileImportsOrIsAnInputError) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(
           std::filesystem::path(FPX_SOURCE_DIR) / "tests/data/dxf")) {
    ++files;
    try {
      const Plan plan = import_plan(entry.path().string());
      EXPECT_FALSE(geometry::find_polygon_problem(plan.free)) << entry.path();
    } catch (const geometry::InputError&) {
    }
  }
  EXPECT_GE(files, 24);
}

}  // namespace
}  // namespace fpx::floorplan
