#include <gtest/gtest.h>

#include <string>

#include "sgv/structure/structure.hpp"

namespace {
std::string cif(const std::string& f) { return std::string(SGV_SHARED_DIR) + "/data/cifs/" + f; }
}  // namespace

TEST(CifFiles, Smoke) {
  for (const char* f : {"NaCl_halite_COD1000041.cif", "alpha-quartz_P3121_COD1526860.cif", "barite_COD1000037.cif",
                        "barringerite_Fe2P_COD1011335.cif", "corundum_COD9000779.cif", "diamond_COD9008564.cif",
                        "graphite-2H_COD1200017.cif", "moissanite-3C_SiC_COD1011031.cif",
                        "spinel_MgAl2O4_origin2_COD9002741.cif"}) {
    sgv::Structure s = sgv::load_structure(cif(f));
    std::printf("%s: %d hall %d shift %g %g %g ops %zu atoms %zu pos %d occ %g\n", f, s.number, s.hall_number,
                s.transform.p[0], s.transform.p[1], s.transform.p[2], s.ops.size(), s.atoms.size(),
                sgv::position_count(s), sgv::occupancy_sum(s));
    for (auto& w : s.warnings) std::printf("  warning: %s\n", w.c_str());
  }
}
