// The .usda layer of a synthetic scene, read back with the tests' own USDA reader (usd_reader.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <set>

#include "usd/usd.hpp"
#include "usd_reader.hpp"
#include "usd_synthetic.hpp"

using sgv::exporters::to_usda;
using sgv::exporters::usd_identifier;
using usd_test::Value;

namespace {

struct Fixture {
  sgv::scene::Scene scene = usd_test::synthetic_scene();
  std::string text = to_usda(scene);
  usd_test::Layer layer = usd_test::parse_usda(text);
  const usd_test::Prim& prim(const std::string& path) const {
    auto it = layer.prims.find(path);
    if (it == layer.prims.end()) throw std::runtime_error("no prim " + path);
    return it->second;
  }
};

std::vector<double> floats_of(const Value& list) {
  std::vector<double> out;
  for (const auto& t : list.items)
    for (const auto& x : t.items) out.push_back(x.number());
  return out;
}

}  // namespace

TEST(UsdIdentifier, MakesValidIdentifiers) {
  EXPECT_EQ(usd_identifier("glide d x,3/8,z"), "glide_d_x_3_8_z");
  EXPECT_EQ(usd_identifier("2 0,y,0"), "_2_0_y_0");
  EXPECT_EQ(usd_identifier(""), "_");
  EXPECT_EQ(usd_identifier("---"), "_");
  EXPECT_EQ(usd_identifier("a__b"), "a__b");  // underscores the user wrote are kept
  EXPECT_EQ(usd_identifier("Å-atoms"), "_atoms");
  const std::regex ident("[A-Za-z_][A-Za-z0-9_]*");
  for (const char* s : {"x", "1", "-1", "m [0,0,1]", "\xff\xfe", "  ", "a.b:c"})
    EXPECT_TRUE(std::regex_match(usd_identifier(s), ident)) << s;
}

TEST(UsdaLayer, StageMetadata) {
  Fixture f;
  const Value& m = f.layer.meta;
  EXPECT_EQ(f.text.rfind("#usda 1.0\n", 0), 0u);
  EXPECT_EQ(m.at("upAxis").text, "Y");
  EXPECT_DOUBLE_EQ(m.at("metersPerUnit").number(), 0.01);
  EXPECT_DOUBLE_EQ(m.at("timeCodesPerSecond").number(), 24);
  EXPECT_DOUBLE_EQ(m.at("startTimeCode").number(), 0);
  EXPECT_DOUBLE_EQ(m.at("endTimeCode").number(), (2 + 2 + 1.5) * 24);  // durations of the three animations
  const std::string root = m.at("defaultPrim").text;
  ASSERT_EQ(f.layer.roots, std::vector<std::string>{"/" + root});
  EXPECT_EQ(root, "synthetic_test");
}

TEST(UsdaLayer, CustomLayerDataHasGroupUnitsAndExtras) {
  Fixture f;
  const Value& d = f.layer.meta.at("customLayerData");
  EXPECT_NE(d.at("units").text.find("1 unit = 1 angstrom"), std::string::npos);
  const Value& g = d.at("group");
  EXPECT_EQ(g.at("number").text, "3");
  EXPECT_EQ(g.at("HM").text, "P 1 2 1");
  EXPECT_EQ(g.at("hall_number").text, "3");
  EXPECT_EQ(g.at("geometric_symbol").text, "2");
  // The scene extras, converted generically.
  const Value& sgv = d.at("sgv");
  EXPECT_EQ(floats_of(sgv.at("basis")), (std::vector<double>{4, 0, 0, 0, 5, 0, 0, 0, 6}));
  const Value& misc = d.at("misc");
  EXPECT_EQ(misc.at("list").numbers(), (std::vector<double>{1, 2.5}));
  EXPECT_EQ(misc.at("objects").at("1").at("b").text, "x\"y");
  EXPECT_EQ(misc.find("nothing"), nullptr);
  EXPECT_EQ(misc.at("big").text, "1000000000000");
  EXPECT_EQ(misc.at("key with spaces").text, "v");
  for (size_t i = 0; i < misc.entries.size(); ++i) {
    if (misc.entries[i].first == "big") {
      EXPECT_EQ(misc.types[i], "int64");
    }
  }
}

TEST(UsdaLayer, OperationsListedWithQuotedXyzItaAndRanges) {
  Fixture f;
  const Value& ops = f.layer.meta.at("customLayerData").at("operations");
  ASSERT_EQ(ops.entries.size(), 3u);
  EXPECT_EQ(ops.entries[0].first, "op1");
  EXPECT_EQ(ops.at("op1").at("xyz").text, "\"-x,y,-z\"");
  EXPECT_EQ(ops.at("op1").at("ita").text, "2 0,y,0");
  EXPECT_EQ(ops.at("op2").at("xyz").text, "\"x,y,-z\"");
  EXPECT_EQ(ops.at("op3").at("ita").text, "late 4 rotation");  // no extras: the animation's name
  const double r[3][2] = {{0, 48}, {48, 96}, {96, 132}};
  for (int k = 0; k < 3; ++k) {
    const Value& op = ops.at("op" + std::to_string(k + 1));
    EXPECT_DOUBLE_EQ(op.at("startTimeCode").number(), r[k][0]);
    EXPECT_DOUBLE_EQ(op.at("endTimeCode").number(), r[k][1]);
    EXPECT_DOUBLE_EQ(op.at("endSeconds").number(), r[k][1] / 24);
  }
  ASSERT_EQ(ops.at("op1").at("moving_prims").items.size(), 1u);
  const std::string moving = ops.at("op1").at("moving_prims").items[0].text;
  EXPECT_EQ(moving, "/synthetic_test/motif/pivot_2_0_y_0/copy");
  EXPECT_EQ(f.prim(moving).meta.at("displayName").text, "copy");
}

TEST(UsdaLayer, NodesAreXformsWithValidUniqueNames) {
  Fixture f;
  const std::regex ident("[A-Za-z_][A-Za-z0-9_]*");
  size_t xforms = 0;
  for (const auto& [path, p] : f.layer.prims) {
    EXPECT_TRUE(std::regex_match(p.name, ident)) << path;
    std::set<std::string> names;
    for (const auto& c : p.children) EXPECT_TRUE(names.insert(f.prim(c).name).second) << c;
    if (p.type == "Xform" && p.meta.find("displayName")) ++xforms;
  }
  EXPECT_EQ(xforms, f.scene.nodes.size());
  const std::string r = "/synthetic_test/";
  EXPECT_EQ(f.prim(r + "motif").meta.at("displayName").text, "motif");
  EXPECT_EQ(f.prim(r + "motif_2").meta.at("displayName").text, "motif");
  EXPECT_EQ(f.prim(r + "_1st_x_y_z_2").meta.at("displayName").text, "1st: -x,y,-z/[2]");
  EXPECT_EQ(f.prim(r + "motif").meta.at("customData").at("sgv").at("layer").text, "motif");
  // Rest transforms: quaternions written (w, x, y, z); negative scale kept.
  const auto& rot = f.prim(r + "_1st_x_y_z_2").attrs.at("xformOp:orient");
  EXPECT_EQ(rot.type, "quatd");
  EXPECT_NEAR(rot.value.items[0].number(), 0.9238795325112867, 1e-15);
  EXPECT_NEAR(rot.value.items[3].number(), 0.3826834323650898, 1e-15);
  EXPECT_EQ(f.prim(r + "motif_2").attrs.at("xformOp:scale").value.numbers(), (std::vector<double>{1, 1, -1}));
  const auto& order = f.prim(r + "motif/pivot_2_0_y_0").attrs.at("xformOpOrder").value.items;
  ASSERT_EQ(order.size(), 2u);  // translate and orient are animated; the scale stays 1 and is left out
  EXPECT_EQ(order[0].text, "xformOp:translate");
  EXPECT_EQ(order[1].text, "xformOp:orient");
  const auto& copy_order = f.prim(r + "motif/pivot_2_0_y_0/copy").attrs.at("xformOpOrder").value.items;
  ASSERT_EQ(copy_order.size(), 2u);
  EXPECT_EQ(copy_order[0].text, "xformOp:translate");
  EXPECT_EQ(copy_order[1].text, "xformOp:scale");
}

TEST(UsdaLayer, MeshesWithNormalsAndBoundPreviewSurfaces) {
  Fixture f;
  const std::string r = "/synthetic_test/";
  const auto& mesh = f.prim(r + "motif/pivot_2_0_y_0/copy/tetra");
  EXPECT_EQ(mesh.type, "Mesh");
  EXPECT_EQ(floats_of(mesh.attrs.at("points").value).size(), 12u);
  EXPECT_EQ(mesh.attrs.at("faceVertexCounts").value.numbers(), std::vector<double>(4, 3));
  EXPECT_EQ(mesh.attrs.at("faceVertexIndices").value.numbers(),
            (std::vector<double>{0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3}));
  EXPECT_EQ(mesh.attrs.at("normals").meta.at("interpolation").text, "vertex");
  EXPECT_EQ(floats_of(mesh.attrs.at("normals").value).size(), 12u);
  EXPECT_EQ(floats_of(mesh.attrs.at("extent").value), (std::vector<double>{0, 0, 0, 1, 1, 1}));
  EXPECT_EQ(mesh.meta.at("apiSchemas").items.at(0).text, "MaterialBindingAPI");
  // The shared tetrahedron, composed through its reference, under each node that shows it.
  EXPECT_EQ(f.prim(r + "motif_2/tetra").attrs.at("points").value.items.size(), 4u);
  EXPECT_EQ(f.prim(r + "motif_2/tetra").type, "Mesh");

  const auto& plane = f.prim(r + "cell/mirror_x_y_0/mirror_plane");
  EXPECT_EQ(plane.attrs.at("doubleSided").value.text, "1");
  EXPECT_EQ(mesh.attrs.at("doubleSided").value.text, "0");
  const std::string mat = plane.attrs.at("material:binding").value.text;
  EXPECT_EQ(f.prim(mat).type, "Material");
  const auto& shader = f.prim(mat + "/PreviewSurface");
  EXPECT_EQ(shader.attrs.at("info:id").value.text, "UsdPreviewSurface");
  EXPECT_FLOAT_EQ(static_cast<float>(shader.attrs.at("inputs:opacity").value.number()), 0.3f);
  EXPECT_FLOAT_EQ(static_cast<float>(shader.attrs.at("inputs:roughness").value.number()), 0.1f);
  EXPECT_EQ(f.prim(mat).attrs.at("outputs:surface.connect").value.text,
            mat + "/PreviewSurface.outputs:surface");
  const auto& opaque =
      f.prim(f.prim(r + "motif_2/tetra").attrs.at("material:binding").value.text + "/PreviewSurface");
  EXPECT_FLOAT_EQ(static_cast<float>(opaque.attrs.at("inputs:opacity").value.number()), 1.0f);
  EXPECT_FLOAT_EQ(static_cast<float>(opaque.attrs.at("inputs:metallic").value.number()), 0.2f);
  const auto& glow =
      f.prim(f.prim(r + "cell/cell_edges/edges").attrs.at("material:binding").value.text + "/PreviewSurface");
  EXPECT_EQ(glow.attrs.at("inputs:emissiveColor").value.numbers(), (std::vector<double>{0.5, 0.5, 0}));
}

TEST(UsdaLayer, SharedMeshWrittenOnceAndReferenced) {
  Fixture f;
  const auto raw = usd_test::parse_usda_layer(f.text);
  const std::string r = "/synthetic_test/";
  // The tetrahedron (nodes copy, motif_2, 1st..., and the PointInstancer's prototype) is one prim under an
  // abstract `class` scope; the mirror plane and the edges, each shown by one node, stay where they are.
  const auto& scope = raw.prims.at(r + "Prototypes");
  EXPECT_EQ(scope.specifier, "class");
  ASSERT_EQ(scope.children, std::vector<std::string>{r + "Prototypes/tetra"});
  const auto& proto = raw.prims.at(r + "Prototypes/tetra");
  EXPECT_EQ(proto.type, "Mesh");
  EXPECT_EQ(proto.attrs.at("points").value.items.size(), 4u);
  EXPECT_EQ(proto.attrs.at("material:binding").value.text, r + "Materials/opaque_red");
  size_t referencing = 0;
  for (const auto& [path, p] : raw.prims) {
    if (p.type == "Mesh" && path != proto.path) {
      if (const auto* ref = p.meta.find("references")) {
        EXPECT_EQ(ref->text, proto.path) << path;
        EXPECT_TRUE(p.attrs.empty()) << path << ": a referencing prim carries no copy";
        ++referencing;
      } else {
        EXPECT_EQ(p.name, "mirror_plane") << path;
      }
    }
  }
  EXPECT_EQ(referencing, 4u);
  size_t pos = 0, copies = 0;
  while ((pos = f.text.find("faceVertexIndices = [0, 2, 1, 0, 1, 3", pos)) != std::string::npos)
    ++copies, ++pos;
  EXPECT_EQ(copies, 1u);
  // Composed (the tests' reader maps the reference as USD does): the same mesh, bound to the same material,
  // at every prim; the PointInstancer's prototype is a Mesh too.
  for (const char* p : {"motif/pivot_2_0_y_0/copy/tetra", "motif_2/tetra", "_1st_x_y_z_2/tetra",
                        "atoms/tetra_instances/Prototypes/tetra"}) {
    const auto& m = f.prim(r + p);
    EXPECT_EQ(m.type, "Mesh") << p;
    EXPECT_EQ(m.attrs.at("faceVertexIndices").value.numbers(),
              proto.attrs.at("faceVertexIndices").value.numbers())
        << p;
    EXPECT_EQ(m.attrs.at("material:binding").value.text, r + "Materials/opaque_red") << p;
    EXPECT_EQ(m.meta.at("apiSchemas").items.at(0).text, "MaterialBindingAPI") << p;
  }
}

TEST(UsdaLayer, ReaderComposesReferencesAndRejectsDanglingOnes) {
  // The tests' own reader: local opinions win, children are grafted with paths inside the target remapped.
  const std::string text =
      "#usda 1.0\n"
      "class \"P\" { def Mesh \"M\" { int a = 1\n int b = 2\n rel r = </P/M/C>\n def Xform \"C\" { int c = 3 "
      "} } }\n"
      "def Xform \"X\" { def \"N\" ( references = </P/M> ) { int b = 5 } }\n";
  const auto l = usd_test::parse_usda(text);
  const auto& n = l.prims.at("/X/N");
  EXPECT_EQ(n.type, "Mesh");
  EXPECT_EQ(n.attrs.at("a").value.text, "1");
  EXPECT_EQ(n.attrs.at("b").value.text, "5");
  EXPECT_EQ(n.attrs.at("r").value.text, "/X/N/C");
  EXPECT_EQ(l.prims.at("/X/N/C").attrs.at("c").value.text, "3");
  std::string dangling = text;
  dangling.replace(dangling.find("</P/M>"), 6, "</P/Q>");
  EXPECT_THROW(usd_test::parse_usda(dangling), std::runtime_error);
}

TEST(UsdaLayer, LinesAreLinearBasisCurves) {
  Fixture f;
  const auto& c = f.prim("/synthetic_test/cell/cell_edges/edges");
  EXPECT_EQ(c.type, "BasisCurves");
  EXPECT_EQ(c.attrs.at("type").value.text, "linear");
  EXPECT_EQ(c.attrs.at("curveVertexCounts").value.numbers(), (std::vector<double>{2, 2}));
  EXPECT_EQ(floats_of(c.attrs.at("points").value), (std::vector<double>{0, 0, 0, 1, 0, 0, 1, 0, 0, 1, 1, 0}));
}

TEST(UsdaLayer, InstancesThroughPointInstancer) {
  Fixture f;
  const auto& pi = f.prim("/synthetic_test/atoms/tetra_instances");
  EXPECT_EQ(pi.type, "PointInstancer");
  EXPECT_EQ(floats_of(pi.attrs.at("positions").value), (std::vector<double>{0, 0, 0, 1, 0, 0, 0, 1, 0}));
  const auto& q = pi.attrs.at("orientations");
  EXPECT_EQ(q.type, "quath[]");
  ASSERT_EQ(q.value.items.size(), 3u);
  EXPECT_NEAR(q.value.items[1].items[0].number(), 0.70710678, 1e-7);  // w first
  EXPECT_NEAR(q.value.items[1].items[2].number(), 0.70710678, 1e-7);  // then x, y, z
  EXPECT_EQ(floats_of(pi.attrs.at("scales").value), (std::vector<double>{1, 1, 1, 0.5, 0.5, 0.5, -1, 1, 1}));
  EXPECT_EQ(pi.attrs.at("protoIndices").value.numbers(), (std::vector<double>{0, 0, 0}));
  const auto& protos = pi.attrs.at("prototypes").value;
  ASSERT_EQ(protos.items.size(), 1u);
  EXPECT_EQ(f.prim(protos.items[0].text).type, "Mesh");
  EXPECT_EQ(f.prim(protos.items[0].text).parent, pi.path + "/Prototypes");
}

TEST(UsdaLayer, Deterministic) {
  const auto s = usd_test::synthetic_scene();
  EXPECT_EQ(to_usda(s), to_usda(s));
  auto t = s;
  t.nodes[5].transform.translation[0] += 1e-9;
  EXPECT_NE(to_usda(s), to_usda(t));  // full precision: a tiny change shows
}

TEST(UsdaLayer, BadSceneIsRejectedWithReason) {
  auto expect_reason = [](sgv::scene::Scene s, const std::string& part) {
    try {
      to_usda(s);
      ADD_FAILURE() << "accepted a bad scene, expected: " << part;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  auto s = usd_test::synthetic_scene();
  s.meshes[0].indices.push_back(9);
  s.meshes[0].indices.push_back(0);
  s.meshes[0].indices.push_back(1);
  expect_reason(s, "index 9");
  s = usd_test::synthetic_scene();
  s.nodes[0].children.push_back(42);
  expect_reason(s, "child 42");
  s = usd_test::synthetic_scene();
  s.nodes[3].children.push_back(1);  // node 1 now has two parents
  expect_reason(s, "two parents");
  s = usd_test::synthetic_scene();
  s.animations[0].channels[0].values.pop_back();
  expect_reason(s, "values for 3 keys");
  s = usd_test::synthetic_scene();
  s.animations[1].channels[0].values[2] = std::nan("");
  expect_reason(s, "non-finite");
  s = usd_test::synthetic_scene();
  s.animations[0].channels[0].times = {0, 2, 1};
  expect_reason(s, "do not increase");
  s = usd_test::synthetic_scene();
  s.meshes[1].material = 7;
  expect_reason(s, "material 7");
}
