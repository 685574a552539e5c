// Cells: the Cartesian basis of (a,b,c,alpha,beta,gamma) and display defaults per crystal system.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "tables.hpp"

namespace sgv {

namespace {
std::string cell_text(const Cell& c) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%g %g %g %g %g %g", c.a, c.b, c.c, c.alpha, c.beta, c.gamma);
  return buf;
}
// cos and sin of an angle in degrees, exact for the angles of most cells (90, 120, 60): no rounding residue
// such as cos(pi/2) = 6e-17, and no libm call.
double cos_deg(double x) {
  if (x == 90) return 0;
  if (x == 120) return -0.5;
  if (x == 60) return 0.5;
  return std::cos(x * (M_PI / 180));
}
double sin_deg(double x) {
  if (x == 90) return 1;
  if (x == 120 || x == 60) return 0.86602540378443864676;  // sqrt(3)/2
  return std::sin(x * (M_PI / 180));
}
}  // namespace

ga::Mat3 cell_basis(const Cell& cell) {
  if (!(cell.a > 0) || !(cell.b > 0) || !(cell.c > 0) || !std::isfinite(cell.a + cell.b + cell.c))
    throw std::invalid_argument("cell '" + cell_text(cell) +
                                "': lengths a, b, c must be positive (expected a b c alpha beta gamma)");
  for (double ang : {cell.alpha, cell.beta, cell.gamma})
    if (!(ang > 0 && ang < 180))
      throw std::invalid_argument("cell '" + cell_text(cell) +
                                  "': angles must lie strictly between 0 and 180 degrees");
  const double ca = cos_deg(cell.alpha), cb = cos_deg(cell.beta), cg = cos_deg(cell.gamma);
  const double sg = sin_deg(cell.gamma);
  const double v2 = 1 - ca * ca - cb * cb - cg * cg + 2 * ca * cb * cg;  // (V / abc)^2
  if (!(v2 > 1e-10))
    throw std::invalid_argument(
        "cell '" + cell_text(cell) +
        "': these angles give no cell (each angle must be less than the sum of the other two, "
        "and their sum less than 360)");
  // a along x, b in the xy plane (the usual convention, e.g. ITA 1.1.3)
  const double cx = cell.c * cb, cy = cell.c * (ca - cb * cg) / sg, cz = cell.c * std::sqrt(v2) / sg;
  return {{{cell.a, cell.b * cg, cx}, {0, cell.b * sg, cy}, {0, 0, cz}}};
}

CrystalSystem crystal_system_of(int number) {
  if (number <= 2) return CrystalSystem::Triclinic;
  if (number <= 15) return CrystalSystem::Monoclinic;
  if (number <= 74) return CrystalSystem::Orthorhombic;
  if (number <= 142) return CrystalSystem::Tetragonal;
  if (number <= 167) return CrystalSystem::Trigonal;
  if (number <= 194) return CrystalSystem::Hexagonal;
  return CrystalSystem::Cubic;
}

std::string to_string(CrystalSystem s) {
  switch (s) {
    case CrystalSystem::Triclinic:
      return "triclinic";
    case CrystalSystem::Monoclinic:
      return "monoclinic";
    case CrystalSystem::Orthorhombic:
      return "orthorhombic";
    case CrystalSystem::Tetragonal:
      return "tetragonal";
    case CrystalSystem::Trigonal:
      return "trigonal";
    case CrystalSystem::Hexagonal:
      return "hexagonal";
    case CrystalSystem::Cubic:
      return "cubic";
  }
  return "unknown";
}

// Display cell of the reference setting (unique axis b, hexagonal axes): lengths and angles chosen so that no
// cell looks more symmetric than its system (tetragonal c/a != 1, orthorhombic a != b != c, beta != 90, ...).
Cell reference_cell(CrystalSystem s) {
  switch (s) {
    case CrystalSystem::Triclinic:
      return {5.0, 5.8, 6.6, 78, 84, 73};
    case CrystalSystem::Monoclinic:
      return {5.0, 5.8, 6.6, 90, 104, 90};
    case CrystalSystem::Orthorhombic:
      return {4.6, 5.4, 6.2, 90, 90, 90};
    case CrystalSystem::Tetragonal:
      return {5.0, 5.0, 6.4, 90, 90, 90};
    case CrystalSystem::Trigonal:
    case CrystalSystem::Hexagonal:
      return {5.0, 5.0, 6.8, 90, 90, 120};
    case CrystalSystem::Cubic:
      return {5.0, 5.0, 5.0, 90, 90, 90};
  }
  return {};
}

Cell cell_of_basis(const ga::Mat3& b) {
  auto col = [&](int j) { return ga::Vec3{b[0][j], b[1][j], b[2][j]}; };
  const ga::Vec3 a = col(0), bb = col(1), c = col(2);
  auto len = [](const ga::Vec3& v) { return ga::norm(v); };
  auto ang = [&](const ga::Vec3& u, const ga::Vec3& v) {
    return std::acos(ga::dot(u, v) / (len(u) * len(v))) * 180 / M_PI;
  };
  auto tidy = [](double x) { return std::round(x * 1e9) / 1e9; };
  return {tidy(len(a)), tidy(len(bb)), tidy(len(c)), tidy(ang(bb, c)), tidy(ang(a, c)), tidy(ang(a, bb))};
}

Cell default_cell(int hall_number) {
  if (hall_number < 1 || hall_number > 530)
    throw std::invalid_argument("Hall number " + std::to_string(hall_number) + " is not in 1-530");
  const detail::SettingRow& s = detail::setting_rows()[hall_number - 1];
  const Op q = detail::change_of_basis(s);  // x_set = Q x_ref + q, so B_set = B_ref Q^-1
  const ga::Mat3 b_ref = cell_basis(reference_cell(crystal_system_of(s.number)));
  return cell_of_basis(ga::mul(b_ref, ga::inverse(detail::to_mat3(q.rot))));
}

}  // namespace sgv
