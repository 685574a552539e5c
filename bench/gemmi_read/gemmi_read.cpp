// The peer of `sgv batch` in bench/batch.sh: gemmi's own read of the same CIFs in one process, each file
// parsed (gemmi::cif::read_file) and its first block with atom sites made a small structure
// (gemmi::make_small_structure_from_block), the sites expanded to the cell (get_all_unit_cell_sites).
//   sgv-gemmi-read FILE...   or   sgv-gemmi-read @LIST
// Prints "files N ok N failed N seconds S files_per_s R".
#include <chrono>
#include <cstdio>
#include <fstream>
#include <gemmi/cif.hpp>
#include <gemmi/smcif.hpp>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a.size() > 1 && a[0] == '@') {
      std::ifstream in(a.substr(1));
      for (std::string line; std::getline(in, line);)
        if (!line.empty()) files.push_back(line);
    } else {
      files.push_back(a);
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  long ok = 0, failed = 0, atoms = 0;
  for (const auto& f : files) {
    try {
      gemmi::cif::Document doc = gemmi::cif::read_file(f);
      bool found = false;
      for (const gemmi::cif::Block& b : doc.blocks) {
        if (!b.has_tag("_atom_site_fract_x")) continue;
        gemmi::SmallStructure s = gemmi::make_small_structure_from_block(b);
        atoms += long(s.get_all_unit_cell_sites().size());
        found = true;
        break;
      }
      found ? ++ok : ++failed;
    } catch (const std::exception&) {
      ++failed;
    }
  }
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("files %zu ok %ld failed %ld atoms %ld seconds %.3f files_per_s %.1f\n", files.size(), ok,
              failed, atoms, sec, sec > 0 ? double(files.size()) / sec : 0.0);
  return failed ? 1 : 0;
}
