// The magnetic-CIF corpus (tests/data/mcifs, MAGNDATA-derived and hand-written files from other projects'
// test suites, SOURCES.md): every file is read by sgv and checked against data sgv does not produce:
//   - atoms and moments: an expansion written here, with gemmi's CIF parser and triplet parser and the file's
//     own operations and centrings, positions merged within 1e-3, each moment carried as an axial vector in
//     Cartesian coordinates (m' = theta det(R) R m, R the Cartesian rotation), gives the same atoms at the
//     same places with the same moments;
//   - the magnetic group: sgv's BNS number equals the file's declared one (when it declares one), and sgv's
//     UNI number equals spglib's identification of the file's operations with their time reversal
//     (spg_get_magnetic_spacegroup_type_from_symmetry) and of sgv's expanded cell with its moments
//     (spg_get_magnetic_dataset), except where the moments have more symmetry than the file declares (listed
//     below with the reason).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <gemmi/cif.hpp>
#include <gemmi/numb.hpp>
#include <gemmi/symmetry.hpp>
#include <gemmi/unitcell.hpp>
#include <map>
#include <sstream>

extern "C" {
#include <spglib.h>
}

#include "cif_text.hpp"
#include "sgv/structure/structure.hpp"
#include "sgv/structure/structure_json.hpp"

namespace {

namespace cif = gemmi::cif;

struct MagOp {
  gemmi::Op op;
  int theta = 1;
};

// The loop of the first tag present: "x,y,z,+1" split into gemmi's triplet and the sign.
std::vector<MagOp> magnetic_loop(cif::Block& b, std::initializer_list<const char*> tags) {
  std::vector<MagOp> out;
  for (const char* t : tags) {
    cif::Column col = b.find_values(t);
    if (!col.item()) continue;
    for (const std::string& raw : col) {
      std::string v = cif::as_string(raw);
      auto comma = v.rfind(',');
      MagOp m;
      m.op = gemmi::parse_triplet(v.substr(0, comma));
      m.theta = std::stoi(v.substr(comma + 1));
      out.push_back(m);
    }
    break;
  }
  return out;
}

struct RefAtom {
  std::string label;
  gemmi::Fractional fract;
  gemmi::Vec3 moment;  // Cartesian, Bohr magnetons
};

struct Reference {
  std::vector<MagOp> ops;  // centrings times operations
  std::vector<RefAtom> atoms;
  std::string declared_bns;
  gemmi::UnitCell cell;
};

double wrap(double x) {
  x -= std::floor(x);
  return x > 1 - 1e-9 ? 0 : x;
}

double fract_distance(const gemmi::Fractional& a, const gemmi::Fractional& b) {
  double m = 0;
  for (double d : {a.x - b.x, a.y - b.y, a.z - b.z}) m = std::max(m, std::abs(d - std::round(d)));
  return m;
}

Reference reference(const std::string& path) {
  Reference r;
  cif::Document doc = cif::read_string(sgv_test::read(path));
  cif::Block* first = nullptr;  // the first block with atoms (TbTe's file starts with global_)
  for (cif::Block& blk : doc.blocks)
    if (!first && blk.find_value("_atom_site_fract_x") == nullptr &&
        blk.find_values("_atom_site_fract_x").item())
      first = &blk;
  if (!first) {
    ADD_FAILURE() << "no block with atom sites";
    return r;
  }
  cif::Block& b = *first;
  auto num = [&](const std::string& name) {  // _cell_length_a or _cell.length_a
    for (const std::string& tag : {"_cell_" + name, "_cell." + name})
      if (const std::string* v = b.find_value(tag)) return cif::as_number(*v);
    ADD_FAILURE() << "no _cell_" << name;
    return double(NAN);
  };
  r.cell.set(num("length_a"), num("length_b"), num("length_c"), num("angle_alpha"), num("angle_beta"),
             num("angle_gamma"));
  std::vector<MagOp> ops =
      magnetic_loop(b, {"_space_group_symop_magn_operation.xyz", "_space_group_symop.magn_operation_xyz",
                        "_space_group_symop_magn_operation_xyz"});
  std::vector<MagOp> centrings =
      magnetic_loop(b, {"_space_group_symop_magn_centering.xyz", "_space_group_symop.magn_centering_xyz",
                        "_space_group_symop_magn_centering_xyz"});
  if (centrings.empty()) centrings.push_back({gemmi::Op::identity(), 1});
  for (const MagOp& c : centrings)
    for (const MagOp& o : ops) r.ops.push_back({c.op * o.op, c.theta * o.theta});
  for (const char* tag : {"_space_group_magn.number_BNS", "_space_group.magn_number_BNS"})
    if (const std::string* v = b.find_value(tag); v && !cif::is_null(*v)) r.declared_bns = cif::as_string(*v);
  // moments along the unit vectors of a, b, c, in Cartesian coordinates
  std::map<std::string, gemmi::Vec3> moments;
  const gemmi::Mat33& orth = r.cell.orth.mat;
  for (const char* prefix : {"_atom_site_moment.", "_atom_site_moment_"}) {
    cif::Table t = b.find(prefix, {"label", "crystalaxis_x", "crystalaxis_y", "crystalaxis_z"});
    if (!t.ok()) continue;
    for (auto row : t) {
      const double m[3] = {cif::as_number(row[1]), cif::as_number(row[2]), cif::as_number(row[3])};
      const double len[3] = {r.cell.a, r.cell.b, r.cell.c};
      gemmi::Vec3 v;
      for (int j = 0; j < 3; ++j) {
        v.x += orth[0][j] / len[j] * m[j];
        v.y += orth[1][j] / len[j] * m[j];
        v.z += orth[2][j] / len[j] * m[j];
      }
      moments[row.str(0)] = v;
    }
    break;
  }
  cif::Table sites = b.find("_atom_site_", {"label", "fract_x", "fract_y", "fract_z"});
  const gemmi::Mat33& frac = r.cell.frac.mat;
  for (auto row : sites) {
    const std::string label = row.str(0);
    gemmi::Fractional x0(cif::as_number(row[1]), cif::as_number(row[2]), cif::as_number(row[3]));
    const gemmi::Vec3 m = moments.count(label) ? moments[label] : gemmi::Vec3();
    std::vector<RefAtom> images;
    for (const MagOp& o : r.ops) {
      std::array<double, 3> y = o.op.apply_to_xyz({x0.x, x0.y, x0.z});
      gemmi::Fractional f(wrap(y[0]), wrap(y[1]), wrap(y[2]));
      if (std::any_of(images.begin(), images.end(),
                      [&](const RefAtom& a) { return fract_distance(a.fract, f) < 1e-3; }))
        continue;
      // the Cartesian rotation R = orth W frac; an axial vector: m' = theta det(R) R m
      gemmi::Mat33 W;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) W[i][j] = o.op.rot[i][j] / double(gemmi::Op::DEN);
      const gemmi::Mat33 R = orth.multiply(W).multiply(frac);
      const gemmi::Vec3 mm = R.multiply(m) * (o.theta * R.determinant());
      images.push_back({label, f, mm});
    }
    r.atoms.insert(r.atoms.end(), images.begin(), images.end());
  }
  return r;
}

// spglib's lattice (columns a, b, c) in sgv's Cartesian frame (cell_basis: a along x, b in the xy plane).
void lattice_of(const sgv::Structure& s, double lattice[3][3]) {
  for (int j = 0; j < 3; ++j) {
    sgv::ga::Vec3 e{};
    e[j] = 1;
    const sgv::ga::Vec3 c = sgv::cartesian(s.cell, e);
    for (int i = 0; i < 3; ++i) lattice[i][j] = c[i];
  }
}

// spglib on the file's operations (gemmi's reading) with their time reversal.
int spglib_uni_of_operations(const Reference& r, const sgv::Structure& s) {
  std::vector<std::array<std::array<int, 3>, 3>> rot;
  std::vector<std::array<double, 3>> tr;
  std::vector<int> theta;
  for (const MagOp& o : r.ops) {
    std::array<std::array<int, 3>, 3> w;
    std::array<double, 3> t;
    for (int i = 0; i < 3; ++i) {
      t[i] = o.op.tran[i] / double(gemmi::Op::DEN);
      for (int j = 0; j < 3; ++j) w[i][j] = o.op.rot[i][j] / gemmi::Op::DEN;
    }
    rot.push_back(w);
    tr.push_back(t);
    theta.push_back(o.theta > 0 ? 0 : 1);  // spglib: 1 for time reversal
  }
  double lattice[3][3];
  lattice_of(s, lattice);
  SpglibMagneticSpacegroupType t = spg_get_magnetic_spacegroup_type_from_symmetry(
      reinterpret_cast<int(*)[3][3]>(rot.data()), reinterpret_cast<double(*)[3]>(tr.data()), theta.data(),
      static_cast<int>(rot.size()), lattice, 1e-3);
  return t.uni_number;
}

// spglib's magnetic dataset of sgv's expanded cell: one type per distinct position content, the moments of
// the atoms at one position summed (Cartesian).
int spglib_uni_of_cell(const sgv::Structure& s) {
  const nlohmann::json j = sgv::structure_json(s);
  std::map<int, std::vector<std::pair<int, int>>> content;
  std::map<int, std::array<double, 3>> moment, where;
  for (size_t k = 0; k < s.atoms.size(); ++k) {
    const auto& a = s.atoms[k];
    content[a.position].push_back({a.z, int(std::lround(a.occupancy * 1000))});
    where[a.position] = {a.fract[0], a.fract[1], a.fract[2]};
    auto& m = moment[a.position];
    if (j["atoms"][k].contains("moment_cartesian"))
      for (int i = 0; i < 3; ++i) m[i] += j["atoms"][k]["moment_cartesian"][i].get<double>();
  }
  std::map<std::vector<std::pair<int, int>>, int> type_of;
  std::vector<std::array<double, 3>> pos;
  std::vector<double> tensors;
  std::vector<int> types;
  for (auto& [p, v] : content) {
    std::sort(v.begin(), v.end());
    types.push_back(type_of.emplace(v, int(type_of.size()) + 1).first->second);
    pos.push_back(where[p]);
    for (int i = 0; i < 3; ++i) tensors.push_back(moment[p][i]);
  }
  double lattice[3][3];
  lattice_of(s, lattice);
  SpglibMagneticDataset* ds =
      spg_get_magnetic_dataset(lattice, reinterpret_cast<double(*)[3]>(pos.data()), types.data(),
                               tensors.data(), 1, static_cast<int>(pos.size()), 1, 1e-3);
  if (!ds) return 0;
  const int uni = ds->uni_number;
  spg_free_magnetic_dataset(ds);
  return uni;
}

std::vector<std::string> corpus() {
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::recursive_directory_iterator(std::string(SGV_TEST_DATA) + "/mcifs"))
    if (e.is_regular_file() && e.path().extension() == ".mcif") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

// Files sgv refuses, with the reason (a substring of the one-line message).
const std::map<std::string, std::string> kRefused = {
    {"magnetic.incommensurate.example.Cr.mcif", "incommensurate magnetic structure"},
};

// Files whose moments have more symmetry than their operations: spglib's dataset of the cell finds another
// type (the file's operations are still identified as declared).
const std::map<std::string, std::string> kMoreSymmetricMoments = {
    {"FeMn_full1.mcif",
     "FullProf output listing only x,y,z,+1 (P 1): spglib finds BNS 227.129 of the moments"},
    {"FeMn_full2.mcif",
     "FullProf output listing only x,y,z,+1 (P 1): spglib finds BNS 141.552 of the moments"},
};

TEST(McifCorpus, ExpansionMomentsAndGroupAgreeWithIndependentReadings) {
  const std::vector<std::string> files = corpus();
  ASSERT_GE(files.size(), 14u);
  int expanded = 0, declared = 0, by_operations = 0, by_cell = 0, refused = 0;
  for (const std::string& path : files) {
    const std::string name = std::filesystem::path(path).filename().string();
    SCOPED_TRACE(name);
    if (kRefused.count(name)) {
      try {
        sgv::load_structure(path);
        ADD_FAILURE() << "read, but should be refused";
      } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find(kRefused.at(name)), std::string::npos) << e.what();
        EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
        ++refused;
      }
      continue;
    }
    sgv::Structure s;
    try {
      s = sgv::load_structure(path);
    } catch (const std::exception& e) {
      ADD_FAILURE() << "refused: " << e.what();
      continue;
    }
    ASSERT_TRUE(s.is_magnetic());
    const Reference r = reference(path);
    // atoms and moments
    const nlohmann::json j = sgv::structure_json(s);
    bool same = s.atoms.size() == r.atoms.size();
    EXPECT_EQ(s.atoms.size(), r.atoms.size());
    for (size_t k = 0; k < s.atoms.size() && same; ++k) {
      const auto& a = s.atoms[k];
      const gemmi::Fractional f(a.fract[0], a.fract[1], a.fract[2]);
      auto it = std::find_if(r.atoms.begin(), r.atoms.end(), [&](const RefAtom& ra) {
        return ra.label == a.label && fract_distance(ra.fract, f) < 1e-3;
      });
      if (it == r.atoms.end()) {
        ADD_FAILURE() << a.label << " at " << f.x << " " << f.y << " " << f.z << " not in the reference";
        same = false;
        break;
      }
      sgv::ga::Vec3 m{};
      if (j["atoms"][k].contains("moment_cartesian"))
        for (int i = 0; i < 3; ++i) m[i] = j["atoms"][k]["moment_cartesian"][i].get<double>();
      const double d = std::max(
          {std::abs(m[0] - it->moment.x), std::abs(m[1] - it->moment.y), std::abs(m[2] - it->moment.z)});
      if (d > 1e-6) {
        ADD_FAILURE() << a.label << " at " << f.x << " " << f.y << " " << f.z << ": moment " << m[0] << " "
                      << m[1] << " " << m[2] << ", reference " << it->moment.x << " " << it->moment.y << " "
                      << it->moment.z;
        same = false;
      }
    }
    expanded += same;
    // the group
    EXPECT_NE(s.magnetic.uni_number, 0) << "no BNS type identified";
    if (!r.declared_bns.empty()) {
      EXPECT_EQ(s.magnetic.bns_number, r.declared_bns);
      declared += s.magnetic.bns_number == r.declared_bns;
    }
    const int uni_ops = spglib_uni_of_operations(r, s);
    EXPECT_EQ(s.magnetic.uni_number, uni_ops)
        << "spglib: BNS " << spg_get_magnetic_spacegroup_type(uni_ops).bns_number;
    by_operations += s.magnetic.uni_number == uni_ops;
    const int uni_cell = spglib_uni_of_cell(s);
    if (kMoreSymmetricMoments.count(name)) {
      EXPECT_NE(uni_cell, s.magnetic.uni_number) << "listed as more symmetric, but spglib agrees";
    } else {
      EXPECT_EQ(s.magnetic.uni_number, uni_cell)
          << "spglib's dataset: BNS "
          << (uni_cell ? spg_get_magnetic_spacegroup_type(uni_cell).bns_number : "none");
      by_cell += s.magnetic.uni_number == uni_cell;
    }
  }
  std::printf(
      "mcif corpus: %zu files, %d refused as listed; %d expanded as the reference, %d equal their "
      "declared BNS number, %d equal spglib on the operations, %d equal spglib's dataset of the cell\n",
      files.size(), refused, expanded, declared, by_operations, by_cell);
}

}  // namespace
