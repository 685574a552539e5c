// The 17 plane (wallpaper) groups p1 ... p6m generated from versors: two characteristic vectors in the plane
// (seed Table 1), translators for glides, and the lattice (with c-centring for cm, c2mm). Operations are the
// 2D ones embedded as x,y,z with z fixed.
#pragma once
#include <string>
#include <vector>

#include "sgv/symmetry/space_group.hpp"

namespace sgv {

struct PlaneGroup {
  int number = 1;  // 1..17 (ITA Table 2.1.3.1... order: p1, p2, pm, pg, cm, p2mm, ...)
  std::string hm;  // short symbol: "p1", "p2", "pm", "pg", "cm", "p2mm", "p2mg", "p2gg", "c2mm", "p4",
                   // "p4mm", "p4gm", "p3", "p3m1", "p31m", "p6", "p6mm"
  std::string
      geometric_symbol;      // lattice letter + plane point group + translators, docs/geometric-symbols.md
  std::string point_group;   // "2mm", ...
  int space_group_hall = 1;  // the space-group setting whose operations are exactly these (all keep z)
  Cell cell;                 // c = 1 and alpha = beta = 90: the plane is z = 0
  ga::Mat3 basis{};
  std::array<ga::Vec3, 2> characteristic_vectors{};
  ga::Vec3 invariant_point{};  // fractional
  std::vector<Generator> generators;
  std::vector<Op> centring;
  std::vector<Operation> operations;  // the general position of the conventional cell (centring included)
};

PlaneGroup make_plane_group(int number);        // 1..17, throws std::invalid_argument
int find_plane_group(const std::string& name);  // "p2mg", "p2gg", "p4m" (= p4mm), "p6m", "cmm", "17", ...

}  // namespace sgv
