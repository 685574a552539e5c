// `sgv list [--json]`: the 530 settings with number, Hall number, Hermann-Mauguin, Hall and geometric
// symbols.
#include <algorithm>
#include <array>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "sgv/symmetry/magnetic_json.hpp"
#include "sgv/symmetry/space_group.hpp"
#include "sgv/symmetry/subperiodic_json.hpp"

namespace sgv::cli {

namespace {
std::string list_text(bool json) {
  std::string out;
  if (json) {
    nlohmann::ordered_json a = nlohmann::ordered_json::array();  // keys in the documented order
    for (const Setting& s : all_settings())
      a.push_back({{"number", s.number},
                   {"hall_number", s.hall_number},
                   {"hm", s.hm},
                   {"hall", s.hall},
                   {"geometric_symbol", geometric_symbol(s.hall_number)}});
    out = a.dump(2) + "\n";
  } else {
    std::size_t whm = 2, whall = 4;
    for (const Setting& s : all_settings())
      whm = std::max(whm, s.hm.size()), whall = std::max(whall, s.hall.size());
    auto row = [&](const std::string& n, const std::string& h, const std::string& hm, const std::string& hall,
                   const std::string& geo) {
      char buf[256];
      std::snprintf(buf, sizeof buf, "%6s %4s  %-*s  %-*s  %s\n", n.c_str(), h.c_str(), int(whm), hm.c_str(),
                    int(whall), hall.c_str(), geo.c_str());
      out += buf;
    };
    row("number", "hall", "hm", "hall", "geometric_symbol");
    for (const Setting& s : all_settings())
      row(std::to_string(s.number), std::to_string(s.hall_number), s.hm, s.hall,
          geometric_symbol(s.hall_number));
  }
  return out;
}
}  // namespace

void add_list_command(CLI::App& app, Streams io, bool execute) {
  auto* sub = app.add_subcommand("list", "list all 530 space-group settings (ITA / spglib Hall numbers)");
  auto json = std::make_shared<bool>(false), magnetic = std::make_shared<bool>(false);
  sub->add_flag("--json", *json, "print a JSON array of {number, hall_number, hm, hall, geometric_symbol}");
  sub->add_flag("--magnetic", *magnetic, "list the 1651 magnetic space-group types (UNI, BNS, OG) instead");
  auto kinds = std::make_shared<std::array<bool, 3>>();  // --layer, --rod, --frieze
  auto* layer = sub->add_flag("--layer", (*kinds)[0], "list the 80 layer groups (ITE) instead");
  auto* rod = sub->add_flag("--rod", (*kinds)[1], "list the 75 rod groups (ITE) instead")->excludes(layer);
  sub->add_flag("--frieze", (*kinds)[2], "list the 7 frieze groups (ITE) instead")
      ->excludes(layer)
      ->excludes(rod);
  sub->callback([json, magnetic, kinds, io, execute] {
    if (!execute) return;
    if (*magnetic) {
      *io.out << magnetic_list(*json);
      return;
    }
    const SubperiodicKind k[3] = {SubperiodicKind::Layer, SubperiodicKind::Rod, SubperiodicKind::Frieze};
    for (int i = 0; i < 3; ++i)
      if ((*kinds)[i]) {
        *io.out << (*json ? subperiodic_list_json(k[i]).dump(2) + "\n" : subperiodic_list_text(k[i]));
        return;
      }
    *io.out << list_text(*json);
  });
}

}  // namespace sgv::cli
