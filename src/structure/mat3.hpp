// The structure stage's 3x3 helpers: the shared linear algebra (sgv/ga/linalg.hpp), one inverse and one
// singularity rule for every stage.
#pragma once
#include "sgv/ga/conformal.hpp"  // (includes sgv/ga/linalg.hpp)

namespace sgv::mat3 {

using ga::inverse;
using ga::mul;

}  // namespace sgv::mat3
