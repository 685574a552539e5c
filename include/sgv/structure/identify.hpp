// Identification of a space-group setting from a set of operations: exact matching against the 530 settings
// (spglib's database, ITA Vol. A), then with an origin shift, then with a general basis change (spglib).
#pragma once
#include <string>
#include <vector>

#include "sgv/structure/structure.hpp"

namespace sgv {

// The operations of a listed setting (1..530) from spglib's database, translations wrapped to [0, 1).
std::vector<Op> setting_ops(int hall_number);

// Wrapped, sorted, duplicates removed: the operations as a set modulo lattice translations.
std::vector<Op> op_set(const std::vector<Op>& ops);

// Throws std::invalid_argument (starting with `where`) unless the operations, taken modulo lattice
// translations, contain the identity and are closed under composition.
void check_group(const std::vector<Op>& ops, const std::string& where);

// The conjugated operations (P, p)^-1 (W, w) (P, p) for x' = P x + p: the operations of a listed setting
// expressed in coordinates x of another setting, wrapped and as a set. Throws std::invalid_argument when an
// operation does not become integral (P does not relate the lattices).
// When the file's cell is larger than the listed one (det P < 1: "C -1", "F 1" against P -1, P 1), the
// listed lattice's translations are centrings of the file's cell: transform_ops includes them.
Op transform_op(const Op& listed_op, const SettingTransform& t);  // one operation, not wrapped
std::vector<Op> transform_ops(const std::vector<Op>& listed_ops, const SettingTransform& t);
// The listed setting's lattice translations in the file's coordinates, modulo the file's lattice: the
// identity alone unless the file's cell is larger than the listed one.
std::vector<Op> lattice_translations(const SettingTransform& t);

struct SettingMatch {
  int number = 0;
  int hall_number = 0;
  SettingTransform transform;  // x_listed = P x + p; identity for an exact match
  bool exact = false;          // the set equals the listed setting's
};

// The setting of a group given by its operations (a closed set, see check_group) in a cell. Throws
// std::invalid_argument when nothing matches.
SettingMatch identify_setting(const std::vector<Op>& ops, const Cell& cell);
// The cell with its metric averaged over the operations' linear parts, G' = sum W^T G W / |G|: the nearest
// cell with the point group's symmetry.
Cell symmetrised_cell(const std::vector<Op>& ops, const Cell& cell);
// The default setting of the group's type (spglib's choice: the first listed setting of the type) and the
// transform into it, by spglib's standardisation of a general orbit in the cell with its metric averaged over
// the operations; the same listed setting for every group of one type whatever the file's setting. Throws
// std::invalid_argument when nothing matches.
SettingMatch standard_setting(const std::vector<Op>& ops, const Cell& cell);

// The magnetic space-group type of operations with their time reversal (+1 or -1 each, as a magnetic CIF
// lists them, centrings included, lattice translations implied): the type I-IV and the number of the family
// group (types I-III) or of the unprimed subgroup (type IV) select the candidates among the 1651 BNS types;
// each is related to the operations by the default settings of the spatial groups (standard_setting) and an
// element of the normaliser of that setting (linear parts with entries -1, 0, 1; origins in 1/8, 1/24 for the
// hexagonal family). uni_number 0 when none matches. Throws std::invalid_argument when the signs do not
// multiply as the operations do.
MagneticGroupId identify_magnetic_group(const std::vector<Op>& ops, const std::vector<int>& time_reversal,
                                        const Cell& cell);

}  // namespace sgv
