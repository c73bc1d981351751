// Which layers hold walls: the AIA/NCS layer guidelines, name heuristics,
// explicit layers and the layer policy.

#include <gtest/gtest.h>

#include <cctype>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "dxf_test_util.hpp"
#include "fpx/floorplan/dxf_reader.hpp"

namespace fpx::floorplan {
namespace {

using namespace dxf_test;

std::set<std::string> wall_layers(const VectorInput& in) {
  std::set<std::string> layers;
  for (const Polyline& w : in.walls) layers.insert(w.layer);
  return layers;
}

// One unit line on each layer, at different places.
std::string one_line_per_layer(const std::vector<std::string>& layers) {
  Pairs entities;
  for (std::size_t i = 0; i < layers.size(); ++i)
    entities = entities + line(layers[i], 0, static_cast<double>(i), 1, static_cast<double>(i));
  return drawing(entities);
}

TEST(DxfLayers, AiaNcsKeepsWallsGlazingAndColumns) {
  const Pairs text = {{0, "TEXT"}, {8, "A-ANNO-TEXT"}, {10, "0"}, {20, "0"}, {1, "Lobby"}};
  const std::string dxf = drawing(
      line("A-WALL", 0, 0, 1, 0) + line("A-WALL-FULL", 0, 1, 1, 1) + line("A-GLAZ", 0, 2, 1, 2) +
      line("S-COLS", 0, 3, 1, 3) + line("I-WALL", 0, 4, 1, 4) + line("A-DOOR", 0, 5, 1, 5) +
      line("A-FURN", 0, 6, 1, 6) + line("A-WALL-IDEN", 0, 7, 1, 7) + line("AD-WALL", 0, 8, 1, 8) +
      line("A-WALL-DEMO", 0, 9, 1, 9) + line("S-GRID", 0, 10, 1, 10) + line("0", 0, 11, 1, 11) +
      text + text);
  const VectorInput in = read(dxf);
  EXPECT_EQ(wall_layers(in),
            (std::set<std::string>{"A-WALL", "A-WALL-FULL", "A-GLAZ", "S-COLS", "I-WALL"}));
  EXPECT_EQ(in.warnings.at(0),
            "wall layers by AIA/NCS: A-GLAZ, A-WALL, A-WALL-FULL, I-WALL, S-COLS (ignored: 0 (1), "
            "A-ANNO-TEXT (2), A-DOOR (1), A-FURN (1), A-WALL-DEMO (1), A-WALL-IDEN (1), AD-WALL "
            "(1), S-GRID (1))");
}

struct NameCase {
  std::string layer;
  bool wall_like;
};

// Readable in gtest's failure messages (instead of a byte dump).
void PrintTo(const NameCase& c, std::ostream* os) { *os << c.layer; }

class DxfLayerNames : public ::testing::TestWithParam<NameCase> {};

TEST_P(DxfLayerNames, WallWordsWithoutAnnotationWords) {
  // The named layer and a layer "Layer1": when the name is wall-like only it is
  // kept, else nothing is recognized and every layer is kept.
  const VectorInput in = read(one_line_per_layer({GetParam().layer, "Layer1"}));
  if (GetParam().wall_like) {
    EXPECT_EQ(wall_layers(in), std::set<std::string>{GetParam().layer});
    EXPECT_EQ(in.warnings.at(0).rfind("wall layers by name: " + GetParam().layer, 0), 0u)
        << in.warnings.at(0);
  } else {
    EXPECT_EQ(wall_layers(in).size(), 2u);
    EXPECT_NE(in.warnings.at(0).find("every layer is kept"), std::string::npos);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Names, DxfLayerNames,
    ::testing::Values(
        NameCase{"Walls", true}, NameCase{"WAENDE", true}, NameCase{"Wand_tragend", true},
        NameCase{"MAUERWERK", true}, NameCase{"murs", true}, NameCase{"Glas-Fassade", true},
        NameCase{"WINDOWS", true}, NameCase{"Fenster", true}, NameCase{"Stuetzen", true},
        NameCase{"COLUMNS", true}, NameCase{"wall_text", false}, NameCase{"WALL-DIMENSIONS", false},
        NameCase{"Moebel", false}, NameCase{"DOORS_AND_WINDOWS", false},
        NameCase{"FURNITURE", false}, NameCase{"Wall grid", false},
        NameCase{"Mauer-Abbruch", false}, NameCase{"Defpoints", false}, NameCase{"Layer2", false}),
    [](const auto& info) {
      std::string name = info.param.layer;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

TEST(DxfLayers, ExplicitLayersWin) {
  DxfConfig config;
  config.layers = {"a-door", "Layer1"};
  const VectorInput in = read(one_line_per_layer({"A-WALL", "A-DOOR", "Layer1"}), config);
  EXPECT_EQ(wall_layers(in), (std::set<std::string>{"A-DOOR", "Layer1"}));
  EXPECT_EQ(in.warnings.at(0), "wall layers as given: A-DOOR, Layer1 (ignored: A-WALL (1))");
}

TEST(DxfLayers, PolicyAllKeepsEveryLayer) {
  DxfConfig config;
  config.layer_policy = DxfLayerPolicy::kAll;
  const VectorInput in = read(one_line_per_layer({"A-WALL", "A-DOOR", "A-ANNO-TEXT"}), config);
  EXPECT_EQ(wall_layers(in).size(), 3u);
  EXPECT_EQ(in.warnings.at(0), "wall layers: every layer (layer policy 'all')");
}

TEST(DxfLayers, StandardBeatsNames) {
  // A standard wall layer is present: a non-standard "WALLS_OLD" is ignored.
  const VectorInput in = read(one_line_per_layer({"A-WALL", "WALLS_OLD"}));
  EXPECT_EQ(wall_layers(in), std::set<std::string>{"A-WALL"});
}

TEST(DxfLayers, AnnotationOnlyWallLayerDoesNotCount) {
  // A-WALL-IDEN holds wall tags (text), no geometry: names decide instead.
  const Pairs text = {{0, "TEXT"}, {8, "A-WALL-IDEN"}, {10, "0"}, {20, "0"}, {1, "W1"}};
  const VectorInput in =
      read(drawing(text + line("Mauer", 0, 0, 1, 0) + line("Layer1", 0, 1, 1, 1)));
  EXPECT_EQ(wall_layers(in), std::set<std::string>{"Mauer"});
}

TEST(DxfLayers, NoWallsOnTheWallLayersNamesWhatThereIs) {
  DxfConfig config;
  config.layers = {"WALLS"};
  const std::string what = read_error(one_line_per_layer({"A-DOOR", "A-FURN"}), config);
  EXPECT_NE(what.find("no walls"), std::string::npos) << what;
  EXPECT_NE(what.find("on layers [WALLS]"), std::string::npos) << what;
  EXPECT_NE(what.find("A-DOOR (1), A-FURN (1)"), std::string::npos) << what;
}

}  // namespace
}  // namespace fpx::floorplan
