// USD export of the format-neutral scene (include/sgv/scene/scene.hpp), written without Pixar's library
// (OpenUSD is not packaged in Debian 12): a text layer (.usda) and a package of it (.usdz).
//
// What the layer holds (../shared/reference/viewers.md, USD section):
// - stage metadata: upAxis "Y" (the scene model is Y-up), metersPerUnit (default 0.01, so that 1 unit = 1
// angstrom
//   is drawn as 1 cm: a 5-20 angstrom cell is 5-20 cm in three.js, usdview or AR Quick Look; 1e-10 would make
//   three's loader draw it invisibly small), defaultPrim, start/endTimeCode, timeCodesPerSecond,
//   customLayerData with the scene extras, the group and the operation list;
// - one Xform per node (layers are the children of the default prim), named after the node (made a valid,
//   sibling-unique prim identifier; the original name is kept as displayName); meshes as Mesh, lines as
//   linear BasisCurves, node instances as a PointInstancer; materials as UsdPreviewSurface bound with
//   MaterialBindingAPI. A mesh shown by several nodes is written once, under the abstract `class Scope
//   "Prototypes"` of the default prim, and each prim that shows it keeps its name and type and gets its
//   content through an internal reference
//   (`prepend references = </Root/Prototypes/name>`), the way USD shares geometry within one layer.
// - animation: a stage has one timeline, so the animations play one after another; see UsdTimeline.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "sgv/scene/scene.hpp"

namespace sgv::exporters {

struct UsdOptions {
  double meters_per_unit = 0.01;          // 1 angstrom drawn as 1 cm
  double time_codes_per_second = 24;      // also framesPerSecond
  std::string layer_name = "scene.usda";  // name of the default layer inside a .usdz
};

// Animation k plays on time codes [start, end] with end - start = its duration (largest key time) times
// time_codes_per_second, start(0) = 0 and start(k+1) = end(k): with equal durations T, operation k plays on
// [k*T, (k+1)*T]. At end(k) every node it moves holds its final key; a node then jumps back to its rest pose
// kHoldGap time codes later (never visible at whole frames), and animation k+1's own first key is placed
// there too, so that interpolation never leaks from one operation into the next.
struct UsdRange {
  double start = 0, end = 0;  // time codes
};
constexpr double kUsdHoldGap = 1e-3;  // time codes
std::vector<UsdRange> usd_timeline(const scene::Scene& scene, const UsdOptions& options);

// Makes `name` a USD prim identifier ([A-Za-z_][A-Za-z0-9_]*): other characters become '_' (runs collapsed),
// a leading digit gets a '_' prefix, an empty result becomes "_".
std::string usd_identifier(const std::string& name);

// Throws std::invalid_argument naming the offending node, mesh, channel or value.
std::string to_usda(const scene::Scene& scene, const UsdOptions& options = {});
std::vector<std::uint8_t> to_usdz(const scene::Scene& scene, const UsdOptions& options = {});

// The USDZ package of the given files (name, bytes), the first being the default layer: a stored
// (uncompressed), unencrypted zip in which every file's data starts on a 64-byte boundary (padding in the
// local header's extra field), with fixed timestamps so that equal input gives equal bytes.
std::vector<std::uint8_t> usdz_package(const std::vector<std::pair<std::string, std::string>>& files);

// CRC-32 (ISO 3309 / zip, polynomial 0xEDB88320).
std::uint32_t crc32(const std::uint8_t* data, std::size_t size);

// .usda or .usdz by the path's extension; written atomically (no partial file, an existing file untouched on
// failure). Throws std::invalid_argument for another extension, std::runtime_error when writing fails.
void write_usd(const scene::Scene& scene, const std::string& path, const UsdOptions& options = {});

}  // namespace sgv::exporters
