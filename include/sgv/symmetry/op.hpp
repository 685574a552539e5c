// An exact crystallographic symmetry operation (W, w): x -> W x + w in the basis of the conventional cell.
// W is an integer matrix, w is stored in units of 1/24 (kDen), so composition, reduction modulo the lattice,
// equality and hashing need no tolerance (as gemmi's Op does).
#pragma once
#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

namespace sgv {

constexpr int kDen = 24;  // translations in 1/24: every ITA translation is a multiple of 1/24

using IMat3 = std::array<std::array<int, 3>, 3>;  // row-major
using IVec3 = std::array<int, 3>;

struct Op {
  IMat3 rot{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  IVec3 tran{0, 0, 0};  // in 1/kDen

  static Op identity() { return Op{}; }
  static Op translation(const IVec3& t24) {
    Op o;
    o.tran = t24;
    return o;
  }

  int det() const;
  int trace() const;
  bool is_proper() const { return det() > 0; }

  // (this * other)(x) = this(other(x)): apply `other` first. Inline: the closure composes exact ops.
  Op operator*(const Op& other) const {
    Op r;
    for (int i = 0; i < 3; ++i) {
      int t = tran[i];
      for (int j = 0; j < 3; ++j) {
        r.rot[i][j] = rot[i][0] * other.rot[0][j] + rot[i][1] * other.rot[1][j] + rot[i][2] * other.rot[2][j];
        t += rot[i][j] * other.tran[j];
      }
      r.tran[i] = t;
    }
    return r;
  }
  Op inverse() const;
  // Translation reduced to [0, 1): components in [0, kDen).
  Op wrapped() const;
  // Order k of the linear part (W^k = I).
  int rotation_order() const;

#if __cplusplus >= 202002L
  bool operator==(const Op&) const = default;
  auto operator<=>(const Op&) const = default;
#else  // the CIF reader's translation unit is C++17 under clang (see CMakeLists.txt: gemmi 0.5.7 and clang
       // 14)
  bool operator==(const Op& o) const {
    return rot == o.rot && tran == o.tran;
  }
  bool operator!=(const Op& o) const {
    return !(*this == o);
  }
  bool operator<(const Op& o) const {
    return rot != o.rot ? rot < o.rot : tran < o.tran;
  }
#endif

  // "-y+1/4,x+1/4,z+1/4": the ITA coordinate triplet, translations as reduced fractions (not wrapped).
  std::string triplet(char style = 'x') const;  // style 'x' -> x,y,z ; 'a' -> a,b,c (basis changes)
};

// Parses "x,y,z", "-y+1/4,x+1/4,z+1/4", "x-y,x,z+1/2", "1/2+x,y,-z", "X, Y, Z" and the like.
// Throws std::invalid_argument naming the offending text.
Op parse_triplet(std::string_view text);
// The same grammar for a change of basis x' = Q x + q (ITA 1.5.1.2), whose linear part may have any non-zero
// determinant ("-y+z,x+z,-x+y+z", det 3: rhombohedral from hexagonal axes).
Op parse_change_of_basis(std::string_view text);

// Translations: fraction formatting helpers in units of 1/kDen.
std::string fraction24(int n);  // 6 -> "1/4", -12 -> "-1/2", 0 -> "0", 30 -> "5/4"
int modulo24(int n);            // into [0, kDen)

struct OpHash {
  std::size_t operator()(const Op& op) const noexcept;
};

}  // namespace sgv
