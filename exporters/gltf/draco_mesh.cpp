#include "gltf/draco_mesh.hpp"

#include <draco/compression/decode.h>
#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>

#include <limits>
#include <stdexcept>

namespace sgv::exporters {

namespace {

int add_float3(draco::Mesh& m, draco::GeometryAttribute::Type type, const std::vector<scene::Vec3f>& values) {
  draco::GeometryAttribute a;
  a.Init(type, nullptr, 3, draco::DT_FLOAT32, false, sizeof(float) * 3, 0);
  int id = m.AddAttribute(a, true, static_cast<std::uint32_t>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i)
    m.attribute(id)->SetAttributeValue(draco::AttributeValueIndex(static_cast<std::uint32_t>(i)),
                                       values[i].data());
  return id;
}

}  // namespace

DracoMesh draco_encode(const scene::Mesh& mesh, int position_bits, int normal_bits, int speed) {
  draco::Mesh m;
  m.set_num_points(static_cast<std::uint32_t>(mesh.positions.size()));
  int pos = add_float3(m, draco::GeometryAttribute::POSITION, mesh.positions);
  int nor = mesh.normals.empty() ? -1 : add_float3(m, draco::GeometryAttribute::NORMAL, mesh.normals);
  for (std::size_t f = 0; f + 2 < mesh.indices.size(); f += 3)
    m.AddFace({draco::PointIndex(mesh.indices[f]), draco::PointIndex(mesh.indices[f + 1]),
               draco::PointIndex(mesh.indices[f + 2])});

  draco::Encoder enc;
  enc.SetAttributeQuantization(draco::GeometryAttribute::POSITION, position_bits);
  enc.SetAttributeQuantization(draco::GeometryAttribute::NORMAL, normal_bits);
  enc.SetSpeedOptions(speed, speed);
  enc.SetEncodingMethod(draco::MESH_EDGEBREAKER_ENCODING);
  draco::EncoderBuffer buf;
  draco::Status st = enc.EncodeMeshToBuffer(m, &buf);
  if (!st.ok())
    throw std::runtime_error("Draco could not compress mesh '" + mesh.name + "': " + st.error_msg_string());

  DracoMesh out;
  out.bytes.assign(buf.data(), buf.data() + buf.size());
  out.position_id = static_cast<int>(m.attribute(pos)->unique_id());
  out.normal_id = nor < 0 ? -1 : static_cast<int>(m.attribute(nor)->unique_id());

  draco::DecoderBuffer in;
  in.Init(buf.data(), buf.size());
  draco::Decoder dec;
  auto decoded = dec.DecodeMeshFromBuffer(&in);
  if (!decoded.ok())
    throw std::runtime_error("Draco could not decode mesh '" + mesh.name +
                             "': " + decoded.status().error_msg_string());
  const draco::Mesh& d = *decoded.value();
  out.vertex_count = d.num_points();
  out.index_count = static_cast<std::size_t>(d.num_faces()) * 3;
  const draco::PointAttribute* p = d.GetAttributeByUniqueId(static_cast<std::uint32_t>(out.position_id));
  if (!p) throw std::runtime_error("Draco lost the positions of mesh '" + mesh.name + "'");
  out.min.fill(std::numeric_limits<double>::infinity());
  out.max.fill(-std::numeric_limits<double>::infinity());
  for (draco::PointIndex i(0); i < d.num_points(); ++i) {
    std::array<float, 3> v{};
    p->GetMappedValue(i, v.data());
    for (int k = 0; k < 3; ++k) {
      out.min[k] = std::min(out.min[k], double(v[k]));
      out.max[k] = std::max(out.max[k], double(v[k]));
    }
  }
  return out;
}

}  // namespace sgv::exporters
