// Bad input never crashes or corrupts. Every row runs the command line (sgv::cli::run in process,
// tests/cli/cli_support.hpp; process_test.cpp checks that the binary behaves the same) twice: once with no
// file at the destination (none may appear, nor any other file in the directory) and once with a file of
// known content there (it must stay byte for byte the same). Each run must fail with a short one-line reason
// on stderr: no stack dump, no "terminate called", no CLI11 help text.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace {

namespace fs = std::filesystem;

using sgv::cli_test::run_sgv;
using sgv::cli_test::Scratch;
using sgv::cli_test::SgvRun;
using sgv::cli_test::slurp;
using sgv::cli_test::spit;

std::set<std::string> listing(const fs::path& d) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(d)) names.insert(e.path().filename().string());
  return names;
}

void expect_short_reason(const SgvRun& r, const std::string& what) {
  EXPECT_TRUE(r.exited) << what << ": killed by a signal\n" << r.err;
  EXPECT_NE(r.status, 0) << what;
  EXPECT_NE(r.status, 134) << what << ": abort";
  ASSERT_FALSE(r.err.empty()) << what << ": no reason on stderr";
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << what << ": not one line:\n" << r.err;
  EXPECT_LT(r.err.size(), 600u) << what << ": reason too long:\n" << r.err.substr(0, 600);
  EXPECT_EQ(r.err.rfind("sgv: ", 0), 0u) << what << ": " << r.err;
  for (const char* bad : {"terminate called", "what():", "Sanitizer", "runtime error", "Stack", "#0 ",
                          "Options:", "Usage:", "Segmentation", "Aborted"})
    EXPECT_EQ(r.err.find(bad), std::string::npos) << what << ": '" << bad << "' in\n" << r.err;
}

// One bad input: `args` with {out} replaced by the destination (DIR/out.glb unless `out` is given).
struct Case {
  std::string what;
  std::string args;
  std::string out = "out.glb";  // relative to the scratch dir
  std::string needle = "";      // must appear in the reason (e.g. the offending text or the limit)
};

void check_case(const Case& c, const fs::path& dir) {
  fs::path out = dir / c.out;
  std::string args = c.args;
  for (size_t p; (p = args.find("{out}")) != std::string::npos;) args.replace(p, 5, "'" + out.string() + "'");
  for (size_t p; (p = args.find("{dir}")) != std::string::npos;) args.replace(p, 5, dir.string());

  // 1. Nothing at the destination: nothing appears anywhere in the directory.
  std::set<std::string> before = listing(dir);
  SgvRun r = run_sgv(args);
  expect_short_reason(r, c.what);
  if (!c.needle.empty()) {
    EXPECT_NE(r.err.find(c.needle), std::string::npos) << c.what << ": " << r.err;
  }
  EXPECT_FALSE(fs::exists(out)) << c.what << ": output file written";
  EXPECT_EQ(listing(dir), before) << c.what << ": files left behind";

  // 2. A file of known content at the destination stays byte for byte the same.
  if (!fs::is_directory(out.parent_path())) return;  // the missing-directory rows
  const std::string precious = "precious bytes\n\x01\x02 must survive";
  spit(out, precious);
  before = listing(dir);
  r = run_sgv(args);
  expect_short_reason(r, c.what + " (existing file)");
  EXPECT_EQ(slurp(out), precious) << c.what << ": existing file changed";
  EXPECT_EQ(listing(dir), before) << c.what << ": files left behind";
  fs::remove(out);
}

TEST(BadInput, GroupsSymbolsAndOptions) {
  Scratch s("sgv-badinput");
  spit(s.dir / "a-file", "not a directory");
  const std::vector<Case> cases = {
      {"group number 0", "export 0 -o {out}", "out.glb", "0"},
      {"group number 231", "export 231 -o {out}", "out.glb", "231"},
      {"group number -5", "export -o {out} -- -5", "out.glb", "-5"},
      {"unknown HM symbol", "export 'Q m -3 m' -o {out}", "out.glb", "Q m -3 m"},
      {"malformed HM symbol", "export 'P 21/c 1 1 1 1 1' -o {out}"},
      {"HM symbol of a wrong axis", "export 'P 7 2 2' -o {out}"},
      {"unknown setting suffix", "export 227:9 -o {out}"},
      {"malformed Hall symbol", "export -o {out} '-P 2ac 2ab 9x'", "out.glb", "-P 2ac 2ab 9x"},
      {"unknown geometric symbol", "export 'P4_7/nnmzz' -o {out}"},
      {"garbage group", "export '@@!!' -o {out}"},
      {"Hall number 531", "export --hall 531 -o {out}", "out.glb", "531"},
      {"Hall number 0", "export --hall 0 -o {out}"},
      {"Hall number not a number", "export --hall abc -o {out}"},
      {"unknown point group", "export --point-group m-5m -o {out}", "out.glb", "m-5m"},
      {"plane group 18", "export --plane-group 18 -o {out}", "out.glb", "18"},
      {"info of group 231", "info 231", "out.glb", "231"},
      {"info of Hall number 531", "info --hall 531", "out.glb", "531"},
      {"info of a bad point group", "info --point-group 5/mmm"},
      {"magnetic group 0", "info --magnetic 0", "out.glb", "0"},
      {"magnetic group 1652", "export --magnetic 1652 -o {out}", "out.glb", "1652"},
      {"unknown BNS number", "export --magnetic 62.999 -o {out}", "out.glb", "62.999"},
      {"unknown OG number", "info --magnetic 62.8.9999", "out.glb", "62.8.9999"},
      {"unknown BNS symbol", "info --magnetic \"Pq'ma'\"", "out.glb", "Pq'ma'"},
      {"magnetic and space group", "info 62 --magnetic 546"},
      {"unknown output extension", "export 227 -o {out}", "out.xyz", ".xyz"},
      {"no output extension", "export 227 -o {out}", "out"},
      {"missing directory", "export 227 -o {out}", "nope/deeper/out.glb", "nope"},
      {"directory is a file", "export 227 -o {out}", "a-file/out.glb", "a-file"},
      {"unwritable destination (/proc)", "export 227 -o /proc/sgv-badinput.glb"},
      {"cells 0", "export 227 --cells 0 -o {out}", "out.glb", "0"},
      {"cells negative", "export 227 --cells -2 -o {out}"},
      {"cells far too large", "export 227 --cells 1000000 -o {out}", "out.glb", "at most 250"},
      {"cells overflowing", "export 227 --cells 99999999999999999999999 -o {out}"},
      {"cells too large in total", "export 227 --cells 100,100,100 -o {out}"},
      // a web supercell's atoms are float offsets, not nodes: 8 x 251^3 (126 M) atoms before the layout
      {"supercell too many atoms",
       "export --cif " + std::string(SGV_TEST_DATA) +
           "/cifs/NaCl_halite_COD1000041.cif --cells 250 --layers atoms --profile web -o {out}",
       "out.glb", "the limit is 25000000"},
      {"supercell as USD atoms too many nodes",
       "export --cif " + std::string(SGV_TEST_DATA) +
           "/cifs/NaCl_halite_COD1000041.cif --cells 108 --layers atoms --profile web -o {out}",
       "out.usda", "the limit is 2000000"},
      {"cells malformed", "export 227 --cells 2,x,2 -o {out}"},
      {"cells two counts", "export 227 --cells 2,2 -o {out}"},
      {"cells empty counts", "export 227 --cells ,, -o {out}"},
      {"unknown layer", "export 227 --layers cell,unicorns -o {out}", "out.glb", "unicorns"},
      {"unknown option", "export 227 --frobnicate -o {out}"},
      {"unknown subcommand", "frobnicate 227"},
      {"no subcommand", ""},
      {"two groups", "export 227 --hall 1 -o {out}"},
      {"seconds NaN", "export 227 --seconds nan -o {out}"},
      {"seconds infinite", "export 227 --seconds inf -o {out}"},
      {"unknown profile", "export 227 --profile fast -o {out}", "out.glb", "fast"},
  };
  for (const auto& c : cases) check_case(c, s.dir);
}

// A small valid CIF (rock salt in P m -3 m, with a primitive cell) whose fields the bad rows replace.
std::string cif(const std::string& a = "5.64", const std::string& atoms_loop = "",
                const std::string& extra = "", bool with_cell = true, bool with_atoms = true) {
  std::string s = "data_test\n";
  if (with_cell)
    s += "_cell_length_a " + a +
         "\n_cell_length_b 5.64\n_cell_length_c 5.64\n"
         "_cell_angle_alpha 90\n_cell_angle_beta 90\n_cell_angle_gamma 90\n";
  s += "_symmetry_space_group_name_H-M 'P m -3 m'\n" + extra;
  if (with_atoms)
    s += "loop_\n_atom_site_label\n_atom_site_type_symbol\n_atom_site_fract_x\n_atom_site_fract_y\n"
         "_atom_site_fract_z\n" +
         (atoms_loop.empty() ? std::string("Na1 Na 0 0 0\nCl1 Cl 0.5 0.5 0.5\n") : atoms_loop);
  return s;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = 0; (p = s.find(from, p)) != std::string::npos; p += to.size())
    s.replace(p, from.size(), to);
  return s;
}

TEST(BadInput, TheValidTemplateCifExports) {
  // The rows below are bad only by what they change.
  Scratch s("sgv-badinput");
  spit(s.dir / "good.cif", cif());
  SgvRun r = run_sgv("export --cif '" + (s.dir / "good.cif").string() + "' -o '" +
                     (s.dir / "good.glb").string() + "'");
  EXPECT_TRUE(r.exited);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(s.dir / "good.glb").substr(0, 4), "glTF");
}

TEST(BadInput, Cifs) {
  Scratch s("sgv-badinput");
  fs::path cifs = s.dir / "cifs";
  fs::path outdir = s.dir / "out";
  fs::create_directories(cifs);
  fs::create_directories(outdir);
  std::string real = slurp(std::string(SGV_TEST_DATA) + "/cifs/NaCl_halite_COD1000041.cif");
  ASSERT_GT(real.size(), 1000u);
  std::mt19937 rng(9);
  std::string random_bytes(4096, '\0');
  for (auto& ch : random_bytes) ch = char(rng() & 0xff);
  std::string long_line = "data_x\n_cell_length_a " + std::string(10 * 1024 * 1024, '7') + "\n";

  struct Bad {
    std::string name, text, needle;
  };
  const std::vector<Bad> bad = {
      {"empty", "", ""},
      {"only whitespace", "\n\n   \n", ""},
      {"truncated", real.substr(0, real.size() / 2), ""},
      {"truncated in a quoted string", real.substr(0, real.find("'Abrahams") + 5), ""},
      {"random bytes", random_bytes, ""},
      {"10 MB single line", long_line, ""},
      {"10 MB single line without newline", std::string(10 * 1024 * 1024, 'x'), ""},
      {"missing cell", cif("5.64", "", "", false), "cell"},
      {"missing atoms", cif("5.64", "", "", true, false), ""},
      {"negative cell length", cif("-5.64"), "-5.64"},
      {"zero cell length", cif("0"), ""},
      {"NaN cell length", cif("nan"), ""},
      {"infinite cell length", cif("inf"), ""},
      {"huge cell length", cif("1e308"), "100000"},
      {"tiny cell length", cif("1e-300"), "100000"},
      {"NaN coordinate", cif("5.64", "Na1 Na nan 0 0\n"), ""},
      {"infinite coordinate", cif("5.64", "Na1 Na inf 0 0\n"), ""},
      {"unknown element", cif("5.64", "Xq1 Xq 0 0 0\n"), "Xq"},
      {"angle 180", replace_all(cif(), "_cell_angle_alpha 90", "_cell_angle_alpha 180"), "180"},
      {"angles that give no cell",
       replace_all(replace_all(replace_all(cif(), "alpha 90", "alpha 120"), "beta 90", "beta 120"),
                   "gamma 90", "gamma 120"),
       "no cell"},
      // a duplicated tag is read (the last value, with a warning: cif_wild_test); a duplicated block is not
      {"duplicate block name", cif() + cif(), "duplicate block name"},
      {"missing coordinate column",
       "data_t\n_cell_length_a 5\n_cell_length_b 5\n_cell_length_c 5\n"
       "_cell_angle_alpha 90\n_cell_angle_beta 90\n_cell_angle_gamma 90\n"
       "_symmetry_space_group_name_H-M 'P 1'\nloop_\n_atom_site_label\n"
       "_atom_site_fract_x\n_atom_site_fract_y\nNa1 0 0\n",
       ""},
      {"no data block", "_cell_length_a 5\n", ""},
      {"unknown symmetry", replace_all(cif(), "P m -3 m", "Q q q q"), ""},
      {"bad operation", cif("5.64", "", "loop_\n_symmetry_equiv_pos_as_xyz\nx,y,z\nx+y+q,1/0,z\n"), ""},
      // contradictory symmetry (a name that contradicts the loop is only a warning: see below)
      {"contradictory symmetry: operations that are no group",
       cif("5.64", "", "loop_\n_symmetry_equiv_pos_as_xyz\nx,y,z\n-y,x,z\n"), "do not form a group"},
      {"contradictory symmetry: a cubic group in a tetragonal cell",
       replace_all(cif(), "_cell_length_c 5.64", "_cell_length_c 7.2"), "contradict"},
      {"contradictory symmetry: a hexagonal loop in a cubic cell",
       cif("5.64", "", "loop_\n_symmetry_equiv_pos_as_xyz\nx,y,z\n-y,x-y,z\n-x+y,-x,z\n"), "contradict"},
  };
  for (size_t i = 0; i < bad.size(); ++i) {
    fs::path f = cifs / ("bad" + std::to_string(i) + ".cif");
    spit(f, bad[i].text);
    check_case({"CIF " + bad[i].name, "export --cif '" + f.string() + "' -o {out}", "out.glb", bad[i].needle},
               outdir);
    if (bad[i].text.size() < 100000)  // (the 10 MB rows take seconds each)
      check_case({"info of CIF " + bad[i].name, "info --cif '" + f.string() + "'", "out.glb", bad[i].needle},
                 outdir);
  }
  check_case({"CIF that does not exist", "export --cif '" + (cifs / "absent.cif").string() + "' -o {out}",
              "out.glb", "absent.cif"},
             outdir);
  check_case({"CIF that is a directory", "export --cif '" + cifs.string() + "' -o {out}"}, outdir);
}

// A name that contradicts the operation loop is not fatal: a warning, and the loop wins (the file is
// written).
TEST(BadInput, ContradictorySymmetryWarnsAndTheLoopWins) {
  Scratch s("sgv-badinput");
  fs::path f = s.dir / "contradiction.cif";
  spit(f, cif("5.64", "Na1 Na 0.1 0.2 0.3\n", "loop_\n_symmetry_equiv_pos_as_xyz\nx,y,z\n-x,-y,-z\n"));
  fs::path out = s.dir / "out.glb";
  SgvRun r = run_sgv("export --cif '" + f.string() + "' -o '" + out.string() + "'");
  EXPECT_TRUE(r.exited);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(out).substr(0, 4), "glTF");
  // info: the loop's group (P -1, number 2) is reported, not the name's.
  SgvRun info = run_sgv("info --cif '" + f.string() + "' --json");
  EXPECT_EQ(info.status, 0) << info.err;
  const std::string& j = info.out;
  EXPECT_NE(j.find("\"number\": 2"), std::string::npos) << j.substr(0, 400);
}

}  // namespace
