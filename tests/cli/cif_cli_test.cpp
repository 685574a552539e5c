// `sgv info --cif`: JSON atoms for every shared CIF, and bad input (in process; non-zero exit, one line
// on stderr).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

namespace fs = std::filesystem;

namespace {

using sgv::cli_test::run_sgv;
using sgv::cli_test::SgvRun;
using sgv::cli_test::shell_quote;
using sgv::cli_test::slurp;

class CifCli : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/sgv-cifcli-XXXXXX";
    ASSERT_NE(mkdtemp(tmpl), nullptr);
    dir = tmpl;
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) {
    std::string p = dir + "/" + name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  std::string dir;
};

std::string cif(const std::string& f) {
  return std::string(SGV_TEST_DATA) + "/cifs/" + f;
}

int lines(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

// Atoms per cell: the ITA Wyckoff multiplicities of each file's sites (see
// tests/structure/cif_files_test.cpp).
TEST_F(CifCli, JsonAtomsForEverySharedFile) {
  const std::vector<std::tuple<const char*, int, size_t>> files = {
      {"NaCl_halite_COD1000041.cif", 225, 8},
      {"diamond_COD9008564.cif", 227, 8},
      {"alpha-quartz_P3121_COD1526860.cif", 152, 9},
      {"barite_COD1000037.cif", 62, 24},
      {"barringerite_Fe2P_COD1011335.cif", 189, 11},
      {"corundum_COD9000779.cif", 167, 30},
      {"graphite-2H_COD1200017.cif", 186, 4},
      {"moissanite-3C_SiC_COD1011031.cif", 216, 8},
      {"spinel_MgAl2O4_origin2_COD9002741.cif", 227, 80}};
  for (const auto& [f, number, atoms] : files) {
    SgvRun r = run_sgv("info --cif " + shell_quote(cif(f)) + " --json");
    ASSERT_EQ(r.status, 0) << f << ": " << r.err;
    EXPECT_EQ(r.err, "") << f;
    nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["number"], number) << f;
    ASSERT_EQ(j["atoms"].size(), atoms) << f;
    for (const auto& a : j["atoms"]) {
      EXPECT_TRUE(a["label"].is_string());
      EXPECT_TRUE(a["element"].is_string());
      ASSERT_EQ(a["fract"].size(), 3u);
    }
  }
  SgvRun t = run_sgv("info --cif " + shell_quote(cif("diamond_COD9008564.cif")));
  EXPECT_EQ(t.status, 0);
  EXPECT_NE(t.out.find("227"), std::string::npos) << t.out;
}

TEST_F(CifCli, BadInputFailsWithOneLine) {
  std::string nacl = slurp(cif("NaCl_halite_COD1000041.cif"));
  std::string bytes(3000, '\0');
  for (size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>((i * 7919 + 13) & 0xff);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {write("empty.cif", ""), "no data block"},
      {write("random.cif", bytes), "random.cif"},
      {write("trunc.cif", nacl.substr(0, nacl.size() / 2)), "no atoms"},
      {write("noatoms.cif", nacl.substr(0, nacl.find("loop_\n_atom_site_label"))), "no atoms"},
      {write("neg.cif", std::string(nacl).replace(nacl.find("5.62"), 4, "-1")), "is not positive"},
      {write("unknown.cif", std::string(nacl).replace(nacl.find("Cl1 Cl1-"), 8, "Qq1 Qq1-")),
       "unknown element"},
      {dir + "/missing.cif", "cannot open"},
  };
  for (const auto& [path, part] : bad) {
    SgvRun r = run_sgv("info --cif " + shell_quote(path) + " --json");
    EXPECT_NE(r.status, 0) << path;
    EXPECT_EQ(r.out, "") << path;
    EXPECT_EQ(lines(r.err), 1) << path << ": " << r.err;
    EXPECT_EQ(r.err.rfind("sgv: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  }
}

TEST_F(CifCli, ContradictingNameWarnsOnceAndTheLoopWins) {
  std::string t = slurp(cif("barite_COD1000037.cif"));
  t.replace(t.find("'P n m a'"), 9, "'P 21 21 21'");
  SgvRun r = run_sgv("info --cif " + shell_quote(write("contra.cif", t)) + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("sgv: warning: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("contradicts the operation loop"), std::string::npos) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["number"], 62);
  EXPECT_EQ(j["atoms"].size(), 24u);
}

TEST_F(CifCli, BlockOption) {
  std::string text = slurp(cif("diamond_COD9008564.cif")) + slurp(cif("NaCl_halite_COD1000041.cif"));
  std::string p = write("two.cif", text);
  EXPECT_EQ(nlohmann::json::parse(run_sgv("info --cif " + shell_quote(p) + " --json").out)["number"], 227);
  EXPECT_EQ(nlohmann::json::parse(
                run_sgv("info --cif " + shell_quote(p) + " --block 1000041 --json").out)["number"],
            225);
  SgvRun r = run_sgv("info --cif " + shell_quote(p) + " --block nope");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(lines(r.err), 1) << r.err;
}

// `--block` in any case (ICSD's data_56291-ICSD), and a duplicated tag read with one warning line.
TEST_F(CifCli, BlockInAnyCaseAndDuplicatedTag) {
  std::string t = slurp(cif("NaCl_halite_COD1000041.cif"));
  t.replace(t.find("data_1000041"), 12, "data_56291-ICSD\n_chemical_formula_sum ''");
  SgvRun r = run_sgv("info --cif " + shell_quote(write("icsd.cif", t)) + " --block 56291-icsd --json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("sgv: warning: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("duplicate tag _chemical_formula_sum"), std::string::npos) << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["number"], 225);
  EXPECT_EQ(j["atoms"].size(), 8u);
}

}  // namespace
