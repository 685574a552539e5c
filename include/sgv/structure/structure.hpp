// A crystal structure read from a CIF: the asymmetric unit as listed, the identified space-group setting, the
// versor group in the file's own cell and setting, and the full contents of one cell.
#pragma once
#include <string>
#include <vector>

#include "sgv/ga/conformal.hpp"
#include "sgv/structure/periodic_table.hpp"
#include "sgv/symmetry/op.hpp"
#include "sgv/symmetry/space_group.hpp"

namespace sgv {

// One row of the CIF's atom-site loop.
struct AtomSite {
  std::string label;        // _atom_site_label, e.g. "O1"
  std::string type_symbol;  // _atom_site_type_symbol as written ("O2-", "Fe3+"), or the label when absent
  std::string element;      // "O", "Fe"
  int z = 0;                // atomic number
  ga::Vec3 fract{};         // fractional coordinates as in the file (standard uncertainties dropped)
  double occupancy = 1;     // _atom_site_occupancy (1 when absent)
  int line = 0;             // line of the row in the file (0 when unknown)
  // A mixed site written as one type symbol ("0.75Si + 0.25Al"): the components as written; `element` is
  // the majority one (the first of equals). Empty for a site of one element.
  std::vector<MixtureComponent> mixture;
  // Magnetic CIFs: the moment in Bohr magnetons along the unit vectors of a, b, c
  // (_atom_site_moment.crystalaxis_x/y/z).
  bool has_moment = false;
  ga::Vec3 moment{};
};

// One atom of the full cell.
struct Atom {
  std::string label;  // the site's label
  std::string element;
  int z = 0;
  ga::Vec3 fract{};  // in [0, 1)
  double occupancy = 1;
  int site = 0;       // index into Structure::sites
  int position = 0;   // distinct positions: sites sharing a position (mixed occupancy) share this index
  ga::Vec3 moment{};  // the site's moment carried by the operation (magnetic CIFs; zero otherwise)
};

// The file's setting relative to a listed one (coordinates, ITA 1.5.1.2): x_listed = P x_file + p, exact as
// an integer matrix and vector over one denominator: P = P_num / den, p = p_num / den (e.g. P = (0 1 1; 1 0
// 1; 1 1 0) / 2 for rock salt's primitive cell, p = (-3, -8, -5) / 24 with P_num = 24 I for a shifted
// origin). Identity when the file is exactly in the listed setting; P = I, p != 0 for a shifted origin.
struct SettingTransform {
  IMat3 P_num{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  IVec3 p_num{0, 0, 0};
  int den = 1;  // > 0
  bool is_identity() const;
  bool is_origin_shift() const;     // P = I, p != 0
  bool linear_is_identity() const;  // P = I
  ga::Mat3 P() const;               // P_num / den, for the Cartesian frames
  ga::Vec3 p() const;               // p_num / den
};
// (P_num, p_num, den) with the common factors removed; throws std::invalid_argument for den <= 0 or det P =
// 0.
SettingTransform setting_transform(const IMat3& P_num, const IVec3& p_num, int den);

// What a CIF says about the structure for a title (CIF core dictionary): its names, formula, Z and where it
// comes from. Empty strings and z = 0 when the file does not say.
struct StructureAbout {
  std::string mineral_name;     // _chemical_name_mineral
  std::string common_name;      // _chemical_name_common
  std::string systematic_name;  // _chemical_name_systematic
  std::string formula_sum;      // _chemical_formula_sum as written, e.g. "O2 Si"
  int z = 0;                    // _cell_formula_units_Z
  std::string database;         // database codes, e.g. "COD 1526860" (_cod_database_code, _database_code_*)
  std::string doi;              // _journal_paper_doi or _citation_doi
};

// Magnetic CIFs: the magnetic space-group type of the operations with their time reversal, matched against
// the 1651 BNS types (magnetic_group.hpp), and what the file declares. uni_number 0: not magnetic, or no
// type matched (a warning says so).
struct MagneticGroupId {
  int uni_number = 0;                 // 1..1651 (spglib's numbering)
  std::string bns_number, og_number;  // "62.448", "62.8.509"
  std::string bns_symbol, og_symbol;  // ISO-MAG spelling: "Pn'ma'"
  int type = 0;                       // 1..4 (Litvin), from the operations even when no type matched
  SettingTransform to_bns;            // x_BNS = P x_file + p: the file's cell to the type's BNS setting
  // _space_group_magn.number_BNS, .name_BNS, .number_OG as written ("" when absent)
  std::string declared_bns_number, declared_bns_symbol, declared_og_number;
};

struct Structure {
  std::string path;     // the file read
  std::string block;    // data block name (without "data_")
  std::string name;     // mineral or systematic name, else the formula, else the block name
  std::string formula;  // _chemical_formula_sum ("" when absent)
  Cell cell;

  // Space-group type and setting.
  int number = 0;              // 1..230
  int hall_number = 0;         // the listed setting (1..530) the file is in, or is related to by `transform`
  SettingTransform transform;  // identity: exactly that setting
  std::string symmetry_from;   // "operation loop", "Hall symbol", "H-M symbol" or "number"
  std::vector<Op> ops;  // the file's own operations (wrapped), or the setting's when the file has no loop
  // Magnetic CIFs: the time reversal (+1 or -1) of each entry of `ops`; empty for a non-magnetic file.
  std::vector<int> time_reversal;
  MagneticGroupId magnetic;  // uni_number 0 for a non-magnetic file
  bool is_magnetic() const { return !time_reversal.empty(); }

  // The versor group in the file's cell and setting (make_space_group, conjugated when the origin or basis
  // differs): the operations the cell is expanded with. Empty until the symmetry stage provides it.
  SpaceGroup group;

  std::vector<AtomSite> sites;        // the asymmetric unit, as listed
  std::vector<Atom> atoms;            // the full contents of one cell, special positions once
  std::vector<std::string> warnings;  // one line each, e.g. a name that contradicts the operation loop
  StructureAbout about;
};

// Reads a small-molecule CIF (gemmi), identifies the setting and expands the cell. `block`: the data block
// ("data_" optional); empty picks the first block with atom sites. Throws std::runtime_error (unreadable
// file, syntax error) or std::invalid_argument (missing or bad values), the message one line "FILE:LINE:
// reason".
Structure load_structure(const std::string& path, const std::string& block = "");
// The same from text in memory; `name` stands for the file in messages.
Structure read_structure(const std::string& cif_text, const std::string& name, const std::string& block = "");

// Dedup tolerance for special positions and boundary repeats, in fractional units (CIF decimals).
constexpr double kPositionTolerance = 1e-3;

// Periodic distance of two fractional points (max over axes of |d - round(d)|).
double fract_distance(const ga::Vec3& a, const ga::Vec3& b);

// Cartesian coordinates (angstrom) of a fractional point in the structure's cell.
ga::Vec3 cartesian(const Cell& cell, const ga::Vec3& fract);

// Sum of occupancies in one cell (the number of atoms a chemist counts: 56 for spinel MgAl2O4, Z = 8).
double occupancy_sum(const Structure& s);
// Number of distinct atom positions in one cell.
int position_count(const Structure& s);

// The structure's name for a title: the mineral name, else the common, else the systematic name, else the
// data block's name.
std::string display_name(const Structure& s);
// The cell's contents in Hill order (C, H, then the other elements alphabetically; without C, all
// alphabetically), as CIFs write _chemical_formula_sum ("O2 Si"), per formula unit: divided by Z (`z` when
// > 0, else the greatest common divisor of the element counts, which `z_found` then receives).
std::string hill_formula(const Structure& s, int z = 0, int* z_found = nullptr);
// _chemical_formula_sum and _cell_formula_units_Z when the file gives them (without Z: the cell's contents
// over the formula when that is one whole number, else 0), else the Hill formula computed from the cell and
// its Z.
std::string formula_of(const Structure& s, int* z);

}  // namespace sgv
