// `sgv export --cif`: the structure stage lays the atoms out in the drawn cells and finds the bonds; the file
// shows them. Expected counts come from the crystal structures, not from sgv's output.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;

nlohmann::json export_cif(const std::string& cif, const std::string& extra = "") {
  fs::path out = fs::temp_directory_path() / ("sgv_export_cif_" + std::to_string(::getpid()) + ".glb");
  const std::string args =
      "export --cif " + std::string(SGV_TEST_DATA) + "/cifs/" + cif + " " + extra + " -o " + out.string();
  const sgv::cli_test::SgvRun r = sgv::cli_test::run_sgv(args);
  EXPECT_EQ(r.status, 0) << args << ": " << r.err;
  std::ifstream f(out, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(f)), {});
  fs::remove(out);
  if (bytes.size() < 20) return {};
  uint32_t n;
  std::memcpy(&n, bytes.data() + 12, 4);
  return nlohmann::json::parse(bytes.substr(20, n));
}

// Drawn atoms per element: instance nodes named "<label> [i,j,k]" below the "atoms <element>" nodes.
std::map<std::string, int> atoms_per_element(const nlohmann::json& doc) {
  std::map<std::string, int> count;
  for (const auto& node : doc["nodes"]) {
    std::string name = node.value("name", "");
    if (name.rfind("atoms ", 0) != 0 || !node.contains("children")) continue;
    std::string element = name.substr(6, name.find(' ', 6) - 6);
    count[element] += static_cast<int>(node["children"].size());
  }
  return count;
}

// Drawn bonds: the instances (children) of the nodes below the "bonds" layer.
int bonds(const nlohmann::json& doc) {
  for (const auto& node : doc["nodes"]) {
    if (node.value("name", "") != "bonds") continue;
    int n = 0;
    for (int child : node.value("children", std::vector<int>{}))
      n += static_cast<int>(doc["nodes"][child].value("children", std::vector<int>{}).size());
    return n;
  }
  return -1;
}

TEST(ExportCif, RockSaltCellDrawnAsCrystallographersDrawIt) {
  auto doc = export_cif("NaCl_halite_COD1000041.cif");
  // The closed cell of rock salt holds a 3x3x3 grid of ions: Na on the 8 corners and 6 face centres (14),
  // Cl on the 12 edge centres and the body centre (13); Na-Cl bonds join grid neighbours a/2 apart:
  // 3 directions x (2 x 3 x 3) = 54.
  auto n = atoms_per_element(doc);
  EXPECT_EQ(n["Na"], 14);
  EXPECT_EQ(n["Cl"], 13);
  EXPECT_EQ(bonds(doc), 54);
}

TEST(ExportCif, DiamondBondsAndNoBonds) {
  auto doc = export_cif("diamond_COD9008564.cif");
  // 8 corners + 6 face centres + 4 interior atoms; each interior atom bonds to 4 atoms of the closed cell.
  EXPECT_EQ(atoms_per_element(doc)["C"], 18);
  EXPECT_EQ(bonds(doc), 16);
  auto bare = export_cif("diamond_COD9008564.cif", "--no-bonds");
  EXPECT_EQ(bonds(bare), 0);
}

TEST(ExportCif, PartialOccupancyIsTranslucent) {
  // Fe2P: the P site 4h is half occupied (the file's occupancy 0.5).
  auto doc = export_cif("barringerite_Fe2P_COD1011335.cif");
  bool found = false;
  for (const auto& m : doc["materials"]) {
    if (m.value("name", "") != "atom P occupancy 0.5") continue;
    found = true;
    EXPECT_EQ(m.value("alphaMode", ""), "BLEND");
    EXPECT_NEAR(m["pbrMetallicRoughness"]["baseColorFactor"][3].get<double>(), 0.5, 1e-6);
  }
  EXPECT_TRUE(found);
}

}  // namespace
