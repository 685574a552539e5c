// The group options shared by `sgv info` and `sgv export` (commands.hpp).
#include "commands.hpp"
#include "sgv/structure/poscar.hpp"

namespace sgv::cli {

void add_group_options(CLI::App& sub, GroupArgs& a) {
  a.group_option = sub.add_option("group", a.group,
                                  "space group: 227, 227:1, 146:R, Fd-3m, 'F d -3 m', a Hall symbol (-F 4vw "
                                  "2vw 3) or a geometric symbol");
  a.hall_option = sub.add_option("--hall", a.hall, "space-group setting by Hall number 1-530");
  a.point_option = sub.add_option("--point-group", a.point_group,
                                  "a crystallographic point group: m-3m, 4/mmm, -42m, 43 (geometric), ...");
  a.plane_option = sub.add_option("--plane-group", a.plane_group, "a plane group: 1-17, p2mg, p6mm, ...");
  a.magnetic_option = sub.add_option("--magnetic", a.magnetic,
                                     "a magnetic space group: UNI number 1-1651, BNS number (62.448), OG "
                                     "number (62.8.509) or BNS symbol (Pn'ma')");
  add_subperiodic_options(sub, a);
}

std::optional<GroupSpec> group_spec_of(const GroupArgs& a, bool cif_given) {
  const int given = int(a.group_option->count() > 0) + int(a.hall_option->count() > 0) +
                    int(a.point_option->count() > 0) + int(a.plane_option->count() > 0) +
                    int(a.magnetic_option->count() > 0) + subperiodic_given(a);
  if (given + int(cif_given) > 1)
    throw UserError(
        "give only one of GROUP, --hall N, --point-group HM, --plane-group N, --layer-group N, --rod-group "
        "N, --frieze-group N, --magnetic U, --cif FILE");
  if (given + int(cif_given) == 0)
    throw UserError(
        "give a GROUP, --hall N, --point-group HM, --plane-group N, --layer-group N, --rod-group N, "
        "--frieze-group N, --magnetic U or --cif FILE");
  if (cif_given) return std::nullopt;
  if (a.hall_option->count()) return space_group_spec(a.hall);
  if (a.point_option->count()) return parse_group_spec(a.point_group, GroupKind::Point);
  if (a.plane_option->count()) return parse_group_spec(a.plane_group, GroupKind::Plane);
  if (a.magnetic_option->count()) return parse_group_spec(a.magnetic, GroupKind::Magnetic);
  if (subperiodic_given(a)) return subperiodic_spec(a);
  return parse_group_spec(a.group, GroupKind::Space);
}

void take_mcif(std::string& cif, const std::string& mcif) {
  if (mcif.empty()) return;
  if (!cif.empty()) throw UserError("--cif and --mcif both name a file: give one");
  cif = mcif;
}

void take_poscar(std::string& cif, const std::string& poscar_file, bool& poscar) {
  if (poscar_file.empty()) return;
  if (!cif.empty()) throw UserError("--poscar and --cif (or --mcif) both name a file: give one");
  cif = poscar_file;
  poscar = true;
}

Structure load_input(const std::string& path, const std::string& block, bool poscar) {
  if (!poscar && !is_poscar_name(path)) return load_structure(path, block);
  if (!block.empty()) throw UserError("--block is for CIF files: '" + path + "' is read as a POSCAR");
  return load_poscar(path);
}

void require_magnetic(const std::string& path, bool has_magnetic_operations) {
  if (!has_magnetic_operations)
    throw UserError(
        path + ": not a magnetic CIF (no _space_group_symop_magn_operation.xyz loop); read it with --cif");
}

}  // namespace sgv::cli
