// The subperiodic group options of `sgv info` and `sgv export` (commands.hpp): --layer-group, --rod-group,
// --frieze-group, by ITE number or short symbol.
#include "commands.hpp"

namespace sgv::cli {

namespace {
const GroupKind kKinds[3] = {GroupKind::Layer, GroupKind::Rod, GroupKind::Frieze};
}

void add_subperiodic_options(CLI::App& sub, GroupArgs& a) {
  a.subperiodic_option[0] =
      sub.add_option("--layer-group", a.subperiodic[0], "a layer group (ITE): 1-80, 'p 4/m m m', p-6m2, ...");
  a.subperiodic_option[1] =
      sub.add_option("--rod-group", a.subperiodic[1], "a rod group (ITE): 1-75, 'p 6_3 m c', p41, ...");
  a.subperiodic_option[2] =
      sub.add_option("--frieze-group", a.subperiodic[2], "a frieze group (ITE): 1-7, 'p 1 m 1', p2mg, ...");
}

int subperiodic_given(const GroupArgs& a) {
  int n = 0;
  for (const CLI::Option* o : a.subperiodic_option) n += o && o->count() > 0;
  return n;
}

GroupSpec subperiodic_spec(const GroupArgs& a) {
  for (int i = 0; i < 3; ++i)
    if (a.subperiodic_option[i] && a.subperiodic_option[i]->count())
      return parse_group_spec(a.subperiodic[i], kKinds[i]);
  throw UserError("no subperiodic group given");
}

}  // namespace sgv::cli
