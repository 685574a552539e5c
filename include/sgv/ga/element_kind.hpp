// The kind of geometric item a Euclidean isometry acts through (ITA 2016 1.2.3): the one vocabulary of the
// improper decomposition here, of the symmetry elements (sgv/symmetry/elements.hpp) and of the scene's
// motions. The order is the order in which elements are listed.
#pragma once
#include <string>

namespace sgv::ga {

// Mirror: reflection plane without glide; Glide: with one; Rotation: axis without screw part (the identity
// too); Screw: with one (a pure translation is a screw by angle 0); Inversion: a point; Rotoinversion: an
// axis with its inversion point.
enum class ElementKind { Mirror, Glide, Rotation, Screw, Inversion, Rotoinversion };

// "mirror", "glide", "rotation", "screw", "inversion", "rotoinversion" (the `kind` of the JSON output).
inline std::string to_string(ElementKind k) {
  switch (k) {
    case ElementKind::Mirror:
      return "mirror";
    case ElementKind::Glide:
      return "glide";
    case ElementKind::Rotation:
      return "rotation";
    case ElementKind::Screw:
      return "screw";
    case ElementKind::Inversion:
      return "inversion";
    case ElementKind::Rotoinversion:
      return "rotoinversion";
  }
  return "?";
}

// Rotations and screws (translations and the identity included): det W = +1.
constexpr bool is_proper(ElementKind k) {
  return k == ElementKind::Rotation || k == ElementKind::Screw;
}

}  // namespace sgv::ga
