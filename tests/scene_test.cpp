// src/scene: parse -> print -> parse round trips, defaults, every kind of bad input (the message
// names the JSON pointer and the reason), the similarity scale and --set overrides.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

#include "scene/scene_error.h"
#include "scene/scene_parser.h"

namespace shearbox::scene {
namespace {

// A valid direct shear scene: particles of glass, one rubber sphere, rigid steel box walls.
constexpr const char* kBaseScene = R"({
  "materials": {
    "glass": {"density": 2500, "youngs_modulus": 5e7, "poisson_ratio": 0.25},
    "rubber": {"density": 1100, "youngs_modulus": 1e6},
    "steel": {"rigid": true}
  },
  "interactions": [
    {"materials": ["glass", "glass"], "friction": 0.5, "restitution": 0.7},
    {"materials": ["glass", "rubber"], "friction": 0.6, "restitution": 0.5},
    {"materials": ["steel", "glass"], "friction": 0.2, "restitution": 0.9},
    {"materials": ["rubber", "steel"], "friction": 0.3, "restitution": 0.8}
  ],
  "clump_templates": {"pair": {"pair_overlap": 0.25}},
  "bodies": [{"shape": "sphere", "radius": 0.002, "material": "rubber", "position": [0, 0, 0.01]}],
  "particles": {
    "template": "pair",
    "material": "glass",
    "diameter": {"mean": 0.008, "min_factor": 0.5, "max_factor": 1.5},
    "count": 10
  },
  "shear_box": {
    "length": 0.05, "width": 0.05, "upper_height": 0.02, "lower_height": 0.02, "gap": 0.0005,
    "plate_mass": 0.05, "side_wall_material": "steel", "cover_material": "steel"
  },
  "protocol": {
    "type": "direct_shear", "normal_load": 100, "shear_velocity": 0.01, "shear_displacement": 0.004,
    "average_window": [0.001, 0.002]
  }
})";

// Every issue of a scene that must be refused, as "POINTER: REASON" lines.
std::vector<std::string> issue_texts(const std::string& json, const std::vector<Override>& overrides = {}) {
  try {
    parse_scene(json, overrides);
  } catch (const SceneError& error) {
    std::vector<std::string> texts;
    for (const auto& issue : error.issues()) texts.push_back(issue.text());
    return texts;
  }
  ADD_FAILURE() << "the scene was accepted";
  return {};
}

// Expects an issue at exactly `pointer` whose reason contains `reason`.
void expect_issue(const std::string& json, const std::vector<Override>& overrides, const std::string& pointer,
                  const std::string& reason) {
  const auto texts = issue_texts(json, overrides);
  const std::string prefix = pointer + ": ";
  bool found = false;
  for (const auto& text : texts)
    found = found || (text.starts_with(prefix) && text.find(reason) != std::string::npos);
  std::string all;
  for (const auto& text : texts) all += "\n  " + text;
  EXPECT_TRUE(found) << "expected \"" << prefix << "..." << reason << "...\" among:" << all;
}

TEST(SceneParser, BaseSceneIsValid) { EXPECT_NO_THROW(parse_scene(kBaseScene)); }

TEST(SceneRoundTrip, Table1File) {
  const SceneSpec scene = load_scene(SHEARBOX_SOURCE_DIR "/scenes/table1.json");
  const std::string printed = print_scene(scene);
  const SceneSpec again = parse_scene(printed);
  EXPECT_EQ(again, scene);
  EXPECT_EQ(print_scene(again), printed);
  EXPECT_EQ(scene_hash(again), scene_hash(scene));
  EXPECT_EQ(scene_hash(scene).size(), 16u);
}

TEST(SceneRoundTrip, BodiesWallsAndExplicitSphereTemplates) {
  const std::string json = R"({
    "seed": 42,
    "gravity": [0.1, 0.0, -9.8],
    "materials": {"grain": {"density": 2000, "youngs_modulus": 1e7, "poisson_ratio": 0.2},
                  "floor": {"rigid": true}},
    "interactions": [{"materials": ["grain", "grain"], "friction": 0.4, "restitution": 0.6},
                     {"materials": ["floor", "grain"], "friction": 0.3, "restitution": 1}],
    "clump_templates": {
      "triple": {"spheres": [{"center": [-0.3, 0, 0], "diameter": 0.8},
                             {"center": [0.3, 0.1, 0], "diameter": 1.0},
                             {"center": [0, 0, 0.37], "diameter": 0.61}]}
    },
    "bodies": [
      {"shape": "sphere", "radius": 0.003, "material": "grain", "position": [0.01, 0.02, 0.03],
       "velocity": [0.1, 0, 0], "angular_velocity": [0, 3, 0]},
      {"template": "triple", "diameter": 0.007, "material": "grain", "position": [0, 0, 0.05],
       "orientation": [0.7071068, 0.7071068, 0, 0], "velocity": [0, 0, -1]}
    ],
    "walls": [{"name": "floor", "material": "floor", "point": [0, 0, 0], "normal": [0.1, 0, 3]},
              {"name": "lid", "material": "floor", "point": [0, 0, 0.2], "normal": [0, 0, -1],
               "velocity": [0, 0, -0.01]}],
    "particles": [{"template": "sphere", "material": "grain", "diameter": {"mean": 0.004, "distribution": "constant"},
                   "total_mass": 0.01, "insertion_region": {"min": [-0.05, -0.05, 0.01], "max": [0.05, 0.05, 0.1]}}],
    "protocol": {"type": "free", "duration": 0.3},
    "numerics": {"dem": {"time_step": 1.3e-6, "force_time_step": true, "contact_law": "linear",
                         "rotation_scheme": "paper_euler", "mass_properties": "exact", "threads": 2},
                 "bullet": {"time_step": 2.5e-5, "solver_iterations": 35, "split_impulse": true,
                            "warm_start_factor": 0, "friction_directions": 1, "contact": "rigid", "erp": 0.4,
                            "velocity_dependent_friction_direction": false, "reference_overlap": 0.05}},
    "output": {"interval": 0.01, "bodies": true, "walls": true}
  })";
  const SceneSpec scene = parse_scene(json);
  const SceneSpec again = parse_scene(print_scene(scene));
  EXPECT_EQ(again, scene);
  EXPECT_EQ(print_scene(again), print_scene(scene));
  // The normal was normalised and the orientation made exactly unit.
  const Vec3& normal = scene.walls[0].normal;
  EXPECT_NEAR(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2], 1.0, 1e-15);
  EXPECT_NEAR(scene.bodies[1].orientation[0], std::sqrt(0.5), 1e-15);
  ASSERT_EQ(scene.clump_templates.size(), 1u);
  EXPECT_EQ(scene.clump_templates[0].spheres.size(), 3u);
  EXPECT_FALSE(scene.clump_templates[0].pair_overlap.has_value());
  const BulletNumerics& bullet = scene.numerics.bullet;
  EXPECT_EQ(bullet.time_step, 2.5e-5);
  EXPECT_EQ(bullet.solver_iterations, 35);
  EXPECT_TRUE(bullet.split_impulse);  // the default is false
  EXPECT_EQ(bullet.warm_start_factor, 0.0);
  EXPECT_EQ(bullet.friction_directions, 1);
  EXPECT_EQ(bullet.contact, BulletContact::rigid);
  EXPECT_EQ(bullet.erp, 0.4);
  EXPECT_FALSE(bullet.velocity_dependent_friction_direction);
  EXPECT_EQ(bullet.reference_overlap, 0.05);
}

TEST(SceneDefaults, FilledIn) {
  const SceneSpec scene = parse_scene(kBaseScene);
  EXPECT_EQ(scene.seed, 0u);
  EXPECT_EQ(scene.gravity, (Vec3{0.0, 0.0, -9.81}));
  EXPECT_EQ(scene.scale.alpha, 1.0);
  ASSERT_EQ(scene.materials.size(), 3u);
  EXPECT_EQ(scene.materials[0].name, "glass");  // sorted by name
  EXPECT_EQ(scene.find_material("rubber")->poisson_ratio, 0.3);
  EXPECT_TRUE(scene.find_material("steel")->rigid);
  EXPECT_EQ(scene.find_interaction("rubber", "glass"), scene.find_interaction("glass", "rubber"));
  EXPECT_EQ(scene.find_interaction("rubber", "rubber"), nullptr);
  const ClumpTemplate* pair = scene.find_template("pair");
  ASSERT_NE(pair, nullptr);
  ASSERT_EQ(pair->spheres.size(), 2u);
  EXPECT_EQ(pair->spheres[0].centre, (Vec3{-0.375, 0.0, 0.0}));
  EXPECT_EQ(pair->spheres[1].centre, (Vec3{0.375, 0.0, 0.0}));
  const Body& body = scene.bodies[0];
  EXPECT_EQ(body.velocity, (Vec3{0.0, 0.0, 0.0}));
  EXPECT_EQ(body.angular_velocity, (Vec3{0.0, 0.0, 0.0}));
  EXPECT_EQ(body.orientation, (Quat{1.0, 0.0, 0.0, 0.0}));
  ASSERT_EQ(scene.particles.size(), 1u);
  EXPECT_EQ(scene.particles[0].diameter.distribution, SizeDistributionKind::uniform);
  EXPECT_EQ(scene.particles[0].count, 10);
  EXPECT_FALSE(scene.particles[0].total_mass.has_value());
  EXPECT_EQ(scene.protocol.growth, GrowthStage{});
  EXPECT_EQ(scene.protocol.loading, LoadingStage{});
  const DemNumerics& dem = scene.numerics.dem;
  EXPECT_FALSE(dem.time_step.has_value());
  EXPECT_EQ(dem.time_step_fraction, 0.2);
  EXPECT_EQ(dem.reference_overlap, 0.1);
  EXPECT_EQ(dem.neighbour_skin, 0.5);
  EXPECT_TRUE(dem.adaptive_skin);
  EXPECT_EQ(dem.voxel_resolution, 20.0);
  EXPECT_EQ(dem.contact_law, ContactLaw::hertz_mindlin);
  EXPECT_EQ(dem.rotation_scheme, RotationScheme::splitting);
  EXPECT_EQ(dem.mass_properties, MassPropertiesMethod::voxel);
  EXPECT_EQ(scene.output, Output{});
  // The printed scene lists the defaults and reads back equal.
  const std::string printed = print_scene(scene);
  EXPECT_NE(printed.find("\"time_step_fraction\": 0.2"), std::string::npos);
  EXPECT_NE(printed.find("\"settle_time\": 0.1"), std::string::npos);
  EXPECT_EQ(parse_scene(printed), scene);
}

struct BadInput {
  const char* name;
  std::vector<Override> overrides;  // applied to kBaseScene
  const char* pointer;
  const char* reason;
};

class SceneBadInput : public testing::TestWithParam<BadInput> {};

TEST_P(SceneBadInput, NamesPointerAndReason) {
  expect_issue(kBaseScene, GetParam().overrides, GetParam().pointer, GetParam().reason);
}

// Interactions of the base scene without the pair that is named.
const char* const kWithoutGlassRubber = R"([{"materials": ["glass", "glass"], "friction": 0.5, "restitution": 0.7},
    {"materials": ["steel", "glass"], "friction": 0.2, "restitution": 0.9},
    {"materials": ["rubber", "steel"], "friction": 0.3, "restitution": 0.8}])";
const char* const kWithoutGlassGlass = R"([{"materials": ["glass", "rubber"], "friction": 0.6, "restitution": 0.5},
    {"materials": ["steel", "glass"], "friction": 0.2, "restitution": 0.9},
    {"materials": ["rubber", "steel"], "friction": 0.3, "restitution": 0.8}])";
const char* const kWithoutRubberSteel = R"([{"materials": ["glass", "glass"], "friction": 0.5, "restitution": 0.7},
    {"materials": ["glass", "rubber"], "friction": 0.6, "restitution": 0.5},
    {"materials": ["steel", "glass"], "friction": 0.2, "restitution": 0.9}])";

INSTANTIATE_TEST_SUITE_P(
    Scene, SceneBadInput,
    testing::Values(
        BadInput{"UnknownKey", {{"/materials/glass/densty", "2500"}}, "/materials/glass/densty",
                 "unknown key (accepted keys: rigid, density, youngs_modulus, poisson_ratio)"},
        BadInput{"UnknownTopLevelKey", {{"/gravty", "[0, 0, -9.81]"}}, "/gravty", "unknown key (accepted keys: seed"},
        BadInput{"WrongType", {{"/shear_box/length", "\"long\""}}, "/shear_box/length", "must be a number (got \"long\")"},
        BadInput{"NegativeModulus", {{"/materials/glass/youngs_modulus", "-5"}}, "/materials/glass/youngs_modulus",
                 "must be > 0 (got -5)"},
        BadInput{"PoissonRatioHalf", {{"/materials/glass/poisson_ratio", "0.5"}}, "/materials/glass/poisson_ratio",
                 "must be in (-1, 0.5) (got 0.5)"},
        BadInput{"NegativeFriction", {{"/interactions/1/friction", "-0.1"}}, "/interactions/1/friction",
                 "must be >= 0 (got -0.1)"},
        BadInput{"ZeroRestitution", {{"/interactions/0/restitution", "0"}}, "/interactions/0/restitution",
                 "must be in (0, 1] (got 0)"},
        BadInput{"RestitutionAboveOne", {{"/interactions/0/restitution", "1.5"}}, "/interactions/0/restitution",
                 "must be in (0, 1] (got 1.5)"},
        BadInput{"UnknownMaterialInInteraction", {{"/interactions/3/materials/1", "iron"}},
                 "/interactions/3/materials/1", "unknown material \"iron\" (known: glass, rubber, steel)"},
        BadInput{"DuplicateInteractionPair", {{"/interactions/-", R"({"materials": ["rubber", "glass"], "friction": 1, "restitution": 1})"}},
                 "/interactions/4/materials", "duplicate pair (\"rubber\", \"glass\"), already given at /interactions/1"},
        BadInput{"MissingInteractionOfTwoMaterials", {{"/interactions", kWithoutGlassRubber}}, "/particles/material",
                 "no interaction between materials \"rubber\" and \"glass\""},
        BadInput{"MissingInteractionOfMaterialWithItself", {{"/interactions", kWithoutGlassGlass}}, "/particles/material",
                 "no interaction of material \"glass\" with itself"},
        BadInput{"MissingInteractionWithWall", {{"/interactions", kWithoutRubberSteel}}, "/shear_box/side_wall_material",
                 "no interaction between wall material \"steel\" and material \"rubber\""},
        BadInput{"ZeroRadius", {{"/bodies/0/radius", "0"}}, "/bodies/0/radius", "must be > 0 (got 0)"},
        BadInput{"OverlapOne", {{"/clump_templates/pair/pair_overlap", "1"}}, "/clump_templates/pair/pair_overlap",
                 "must be in [0, 1) (got 1)"},
        BadInput{"GapAsLargeAsSmallestSphere", {{"/shear_box/gap", "0.004"}}, "/shear_box/gap",
                 "must be smaller than the smallest sphere diameter of the particles, 0.004 m"},
        BadInput{"UnknownTemplate", {{"/particles/template", "triple"}}, "/particles/template",
                 "unknown template \"triple\" (known: sphere, pair)"},
        BadInput{"RigidParticles", {{"/particles/material", "steel"}}, "/particles/material", "is rigid"},
        BadInput{"KeyOfTheOtherProtocol", {{"/protocol/duration", "1"}}, "/protocol/duration",
                 "only used by the free protocol"},
        BadInput{"InsertionRegionInDirectShear", {{"/particles/insertion_region", R"({"min": [0,0,0], "max": [1,1,1]})"}},
                 "/particles/insertion_region", "only used by the free protocol"},
        BadInput{"ShearBoxWithFreeProtocol", {{"/protocol", R"({"type": "free", "duration": 1})"}}, "/shear_box",
                 "only used by the direct_shear protocol"},
        BadInput{"CountAndTotalMass", {{"/particles/total_mass", "0.1"}}, "/particles",
                 "needs exactly one of count and total_mass"},
        BadInput{"BothTimeSteps", {{"/numerics/dem/time_step", "1e-6"}, {"/numerics/dem/time_step_fraction", "0.2"}},
                 "/numerics/dem/time_step_fraction", "not both"},
        BadInput{"WindowBeyondShearDisplacement", {{"/protocol/average_window", "[0.001, 0.005]"}},
                 "/protocol/average_window", "must satisfy 0 <= from < to <= shear_displacement"},
        BadInput{"ZeroWallNormal", {{"/walls", R"([{"name": "w", "material": "steel", "point": [0,0,0], "normal": [0,0,0]}])"}},
                 "/walls/0/normal", "must not be the zero vector"},
        BadInput{"NonUnitQuaternion", {{"/bodies/-", R"({"template": "pair", "diameter": 0.005, "material": "rubber",
                  "position": [0, 0, 0], "orientation": [1, 0, 0, 0.01]})"}},
                 "/bodies/1/orientation", "must be a unit quaternion"},
        BadInput{"ReservedTemplateName", {{"/clump_templates/sphere", R"({"pair_overlap": 0.5})"}},
                 "/clump_templates/sphere", "reserved"},
        BadInput{"UnknownChoice", {{"/numerics/dem/contact_law", "hooke"}}, "/numerics/dem/contact_law",
                 "must be one of \"hertz_mindlin\", \"linear\" (got \"hooke\")"},
        BadInput{"MissingRequiredKey", {{"/shear_box/plate_mass", "null"}}, "/shear_box/plate_mass",
                 "must be a number (got null)"},
        BadInput{"BulletFrictionDirections", {{"/numerics/bullet/friction_directions", "3"}},
                 "/numerics/bullet/friction_directions", "must be 1 or 2 (got 3)"},
        BadInput{"BulletContactChoice", {{"/numerics/bullet/contact", "spongy"}}, "/numerics/bullet/contact",
                 "must be one of \"rigid\", \"soft\" (got \"spongy\")"},
        BadInput{"MasslessPlate", {{"/shear_box/plate_mass", "0"}}, "/shear_box/plate_mass", "must be > 0 (got 0)"},
        BadInput{"ShearLongerThanTheBox", {{"/protocol/shear_displacement", "0.05"}}, "/protocol/shear_displacement",
                 "must be shorter than the box, /shear_box/length 0.05 m (got 0.05)"},
        BadInput{"AlphaUnderflowingEveryLength", {{"/scale/alpha", "5e-324"}}, "/scale/alpha",
                 "makes the smallest sphere"},
        BadInput{"AlphaOverflowingTheBox", {{"/scale/alpha", "1e300"}}, "/scale/alpha", "makes the box"},
        BadInput{"AdaptiveSkinNotABoolean", {{"/numerics/dem/adaptive_skin", "1"}}, "/numerics/dem/adaptive_skin",
                 "must be true or false (got 1)"},
        BadInput{"VoxelsBeyondAGigavoxel", {{"/numerics/dem/voxel_resolution", "1e6"}},
                 "/numerics/dem/voxel_resolution", "must be in [4, 1000]"},
        BadInput{"BulletUnknownKey", {{"/numerics/bullet/iterations", "10"}}, "/numerics/bullet/iterations",
                 "unknown key (accepted keys: time_step, solver_iterations, split_impulse"}),
    [](const testing::TestParamInfo<BadInput>& param_info) { return std::string(param_info.param.name); });

// A key given twice in one object is refused naming it, not silently the last one winning.
TEST(SceneBadInputs, DuplicateKeyIsRefusedNamingIt) {
  std::string json = kBaseScene;
  json.replace(json.find("\"count\": 10"), 11, "\"count\": 10, \"count\": 20");
  expect_issue(json, {}, "/particles/count", "duplicate key \"count\": /particles gives it twice");
  std::string in_array = kBaseScene;
  in_array.replace(in_array.find("\"friction\": 0.6"), 15, "\"friction\": 0.6, \"friction\": 0.1");
  expect_issue(in_array, {}, "/interactions/1/friction", "duplicate key");
}

// 60,000 nested arrays would exhaust the stack: refused at the depth bound, naming where.
TEST(SceneBadInputs, DeepNestingIsRefusedAtTheBound) {
  const std::string json = "{\"seed\": " + std::string(60000, '[') + std::string(60000, ']') + "}";
  const auto texts = issue_texts(json);
  ASSERT_EQ(texts.size(), 1u);
  EXPECT_NE(texts[0].find("nested more than 64"), std::string::npos) << texts[0];
  EXPECT_EQ(texts[0].rfind("/seed/0/0/", 0), 0u) << texts[0].substr(0, 80);
}

TEST(SceneBadInputs, RequiredKeyMissing) {
  expect_issue(R"({"protocol": {"type": "free"}})", {}, "/protocol/duration", "is required");
}

TEST(SceneBadInputs, CollectsEveryIssue) {
  const auto texts = issue_texts(kBaseScene, {{"/materials/glass/youngs_modulus", "-5"},
                                              {"/interactions/0/friction", "-1"},
                                              {"/seed", "\"x\""}});
  EXPECT_EQ(texts.size(), 3u);
}

TEST(SceneBadInputs, TooManyParticlesRefusedFast) {
  const auto start = std::chrono::steady_clock::now();
  expect_issue(kBaseScene, {{"/particles/count", "1e12"}}, "/particles",
               "estimated solid volume 670206 m^3 is 6.61932e+09 of the shear box volume 0.00010125 m^3");
  expect_issue(kBaseScene, {{"/particles/count", "1e12"}}, "/particles", "more than 0.74");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1));
}

TEST(SceneBadInputs, TooMuchMassForTheInsertionRegion) {
  // 1 kg of glass is 4e-4 m^3, in a region of 1e-6 m^3.
  const std::string json = R"({
    "materials": {"glass": {"density": 2500, "youngs_modulus": 5e7}},
    "interactions": [{"materials": ["glass", "glass"], "friction": 0.5, "restitution": 0.7}],
    "particles": [{"template": "sphere", "material": "glass", "diameter": {"mean": 0.001}, "total_mass": 1,
                   "insertion_region": {"min": [0, 0, 0], "max": [0.01, 0.01, 0.01]}}],
    "protocol": {"type": "free", "duration": 1}
  })";
  expect_issue(json, {}, "/particles/0", "estimated solid volume 0.0004 m^3 is 400 of the insertion region volume 1e-06 m^3");
}

TEST(SceneBadInputs, MalformedJsonGivesLineAndColumn) {
  const std::string json = "{\n  \"seed\": 1,\n  \"gravity\": [0, 0, -9.81,]\n}\n";
  const auto texts = issue_texts(json);
  ASSERT_EQ(texts.size(), 1u);
  EXPECT_TRUE(texts[0].starts_with("(root): line 3, column 27: ")) << texts[0];
  EXPECT_NE(texts[0].find("syntax error"), std::string::npos) << texts[0];
}

TEST(SceneBadInputs, UnreadableFileNamesThePath) {
  try {
    load_scene("/nonexistent/scene.json");
    FAIL() << "accepted";
  } catch (const SceneError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/scene.json"), std::string::npos);
  }
}

// Every dimensional field set, in a direct shear scene and a free one (each protocol has its own).
constexpr const char* kDirectShearEveryField = R"({
  "gravity": [0.5, 0.25, -9.81],
  "materials": {"glass": {"density": 2500, "youngs_modulus": 5e7, "poisson_ratio": 0.25}, "steel": {"rigid": true}},
  "interactions": [{"materials": ["glass", "glass"], "friction": 0.5, "restitution": 0.7},
                   {"materials": ["steel", "glass"], "friction": 0.2, "restitution": 0.9}],
  "clump_templates": {"pair": {"pair_overlap": 0.25}},
  "bodies": [{"shape": "sphere", "radius": 0.002, "material": "glass", "position": [0.001, 0.002, 0.01],
              "velocity": [0.1, 0.2, 0.3], "angular_velocity": [1, 2, 3]},
             {"template": "pair", "diameter": 0.003, "material": "glass", "position": [0.003, 0.004, 0.005],
              "velocity": [0.4, 0.5, 0.6], "angular_velocity": [4, 5, 6]}],
  "walls": [{"name": "lid", "material": "steel", "point": [0.1, 0.2, 0.3], "normal": [0, 0, -1],
             "velocity": [0.01, 0.02, 0.03]}],
  "particles": [{"template": "pair", "material": "glass", "diameter": {"mean": 0.008}, "count": 10},
                {"template": "sphere", "material": "glass", "diameter": {"mean": 0.007}, "total_mass": 0.001}],
  "shear_box": {"length": 0.05, "width": 0.04, "upper_height": 0.02, "lower_height": 0.03, "gap": 0.0005,
                "plate_mass": 0.05, "side_wall_material": "steel", "cover_material": "steel"},
  "protocol": {"type": "direct_shear", "normal_load": 100, "shear_velocity": 0.01, "shear_displacement": 0.004,
               "average_window": [0.001, 0.002],
               "growth": {"initial_size_factor": 0.6, "duration": 0.3, "settle_time": 0.05, "headroom": 0.25},
               "loading": {"kinetic_energy_fraction": 2e-4, "plate_speed_fraction": 3e-3,
                           "ramp_duration": 0.03, "min_duration": 0.07, "max_duration": 0.9}},
  "numerics": {"dem": {"time_step": 1e-6, "reference_overlap": 0.2, "neighbour_skin": 0.4, "voxel_resolution": 10},
               "bullet": {"time_step": 3e-5, "erp": 0.3, "reference_overlap": 0.2, "warm_start_factor": 0.5}},
  "output": {"interval": 0.001}
})";

constexpr const char* kFreeEveryField = R"({
  "materials": {"glass": {"density": 2500, "youngs_modulus": 5e7}},
  "interactions": [{"materials": ["glass", "glass"], "friction": 0.5, "restitution": 0.7}],
  "particles": [{"template": "sphere", "material": "glass", "diameter": {"mean": 0.001}, "total_mass": 0.001,
                 "insertion_region": {"min": [-0.01, -0.02, 0.01], "max": [0.03, 0.04, 0.05]}}],
  "protocol": {"type": "free", "duration": 0.25}
})";

void expect_vec3_scaled(const Vec3& scaled, const Vec3& base, double factor) {
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(scaled[i], base[i] * factor) << "component " << i;
}

TEST(SceneScale, AlphaFourScalesEveryFieldByItsFactor) {
  const std::vector<Override> alpha4{{"/scale/alpha", "4"}};
  const double length = 4.0, time = 2.0, velocity = 2.0, angular = 0.5, mass = 64.0, force = 64.0, stress = 4.0;

  const SceneSpec a = parse_scene(kDirectShearEveryField);
  const SceneSpec b = parse_scene(kDirectShearEveryField, alpha4);
  EXPECT_EQ(b.scale.alpha, 1.0);
  EXPECT_EQ(b.gravity, a.gravity);
  for (std::size_t i = 0; i < a.materials.size(); ++i) {
    EXPECT_EQ(b.materials[i].density, a.materials[i].density);
    EXPECT_EQ(b.materials[i].youngs_modulus, a.materials[i].youngs_modulus * stress);
    EXPECT_EQ(b.materials[i].poisson_ratio, a.materials[i].poisson_ratio);
  }
  EXPECT_EQ(b.interactions, a.interactions);
  EXPECT_EQ(b.clump_templates, a.clump_templates);
  ASSERT_EQ(b.bodies.size(), 2u);
  for (std::size_t i = 0; i < a.bodies.size(); ++i) {
    EXPECT_EQ(b.bodies[i].radius, a.bodies[i].radius * length);
    EXPECT_EQ(b.bodies[i].diameter, a.bodies[i].diameter * length);
    expect_vec3_scaled(b.bodies[i].position, a.bodies[i].position, length);
    expect_vec3_scaled(b.bodies[i].velocity, a.bodies[i].velocity, velocity);
    expect_vec3_scaled(b.bodies[i].angular_velocity, a.bodies[i].angular_velocity, angular);
    EXPECT_EQ(b.bodies[i].orientation, a.bodies[i].orientation);
  }
  EXPECT_GT(a.bodies[0].radius, 0.0);
  EXPECT_GT(a.bodies[1].diameter, 0.0);
  expect_vec3_scaled(b.walls[0].point, a.walls[0].point, length);
  expect_vec3_scaled(b.walls[0].velocity, a.walls[0].velocity, velocity);
  EXPECT_EQ(b.walls[0].normal, a.walls[0].normal);
  for (std::size_t i = 0; i < a.particles.size(); ++i) {
    EXPECT_EQ(b.particles[i].diameter.mean, a.particles[i].diameter.mean * length);
    EXPECT_EQ(b.particles[i].diameter.min_factor, a.particles[i].diameter.min_factor);
    EXPECT_EQ(b.particles[i].diameter.max_factor, a.particles[i].diameter.max_factor);
    EXPECT_EQ(b.particles[i].count, a.particles[i].count);
  }
  EXPECT_EQ(*b.particles[1].total_mass, *a.particles[1].total_mass * mass);
  const ShearBox& box_a = *a.shear_box;
  const ShearBox& box_b = *b.shear_box;
  EXPECT_EQ(box_b.length, box_a.length * length);
  EXPECT_EQ(box_b.width, box_a.width * length);
  EXPECT_EQ(box_b.upper_height, box_a.upper_height * length);
  EXPECT_EQ(box_b.lower_height, box_a.lower_height * length);
  EXPECT_EQ(box_b.gap, box_a.gap * length);
  EXPECT_EQ(box_b.plate_mass, box_a.plate_mass * mass);
  const Protocol& p_a = a.protocol;
  const Protocol& p_b = b.protocol;
  EXPECT_EQ(p_b.normal_load, p_a.normal_load * force);
  EXPECT_EQ(p_b.shear_velocity, p_a.shear_velocity * velocity);
  EXPECT_EQ(p_b.shear_displacement, p_a.shear_displacement * length);
  EXPECT_EQ(p_b.average_window[0], p_a.average_window[0] * length);
  EXPECT_EQ(p_b.average_window[1], p_a.average_window[1] * length);
  EXPECT_EQ(p_b.growth.initial_size_factor, p_a.growth.initial_size_factor);
  EXPECT_EQ(p_b.growth.headroom, p_a.growth.headroom);
  EXPECT_EQ(p_a.growth.headroom, 0.25);
  EXPECT_EQ(p_b.growth.duration, p_a.growth.duration * time);
  EXPECT_EQ(p_b.growth.settle_time, p_a.growth.settle_time * time);
  EXPECT_EQ(p_b.loading.kinetic_energy_fraction, p_a.loading.kinetic_energy_fraction);
  EXPECT_EQ(p_b.loading.plate_speed_fraction, p_a.loading.plate_speed_fraction);
  EXPECT_EQ(p_b.loading.ramp_duration, p_a.loading.ramp_duration * time);
  EXPECT_EQ(p_b.loading.min_duration, p_a.loading.min_duration * time);
  EXPECT_EQ(p_b.loading.max_duration, p_a.loading.max_duration * time);
  EXPECT_EQ(*b.numerics.dem.time_step, *a.numerics.dem.time_step * time);
  EXPECT_EQ(b.numerics.dem.reference_overlap, a.numerics.dem.reference_overlap);
  EXPECT_EQ(b.numerics.dem.neighbour_skin, a.numerics.dem.neighbour_skin);
  EXPECT_EQ(b.numerics.dem.voxel_resolution, a.numerics.dem.voxel_resolution);
  EXPECT_EQ(b.output.interval, a.output.interval * time);
  EXPECT_EQ(b.numerics.bullet.time_step, a.numerics.bullet.time_step * time);
  EXPECT_EQ(b.numerics.bullet.erp, a.numerics.bullet.erp);
  EXPECT_EQ(b.numerics.bullet.reference_overlap, a.numerics.bullet.reference_overlap);
  EXPECT_EQ(b.numerics.bullet.warm_start_factor, a.numerics.bullet.warm_start_factor);
  EXPECT_EQ(b.numerics.bullet.solver_iterations, a.numerics.bullet.solver_iterations);

  const SceneSpec free_a = parse_scene(kFreeEveryField);
  const SceneSpec free_b = parse_scene(kFreeEveryField, alpha4);
  EXPECT_EQ(free_b.protocol.duration, free_a.protocol.duration * time);
  for (std::size_t corner = 0; corner < 2; ++corner)
    expect_vec3_scaled((*free_b.particles[0].insertion_region)[corner], (*free_a.particles[0].insertion_region)[corner],
                       length);
  EXPECT_EQ(free_b.numerics.dem.time_step_fraction, free_a.numerics.dem.time_step_fraction);
  // The Bullet step's default is scaled too (the file describes the scene at alpha = 1).
  EXPECT_EQ(free_a.numerics.bullet.time_step, 1.0e-4);
  EXPECT_EQ(free_b.numerics.bullet.time_step, free_a.numerics.bullet.time_step * time);
  // The scaled scene prints with alpha 1 and reads back unchanged.
  EXPECT_EQ(parse_scene(print_scene(b)), b);
  EXPECT_EQ(parse_scene(print_scene(free_b)), free_b);
}

TEST(SceneOverrides, ParseOverrideSplitsAtFirstEquals) {
  const Override parsed = parse_override("/materials/glass/name=a=b");
  EXPECT_EQ(parsed.pointer, "/materials/glass/name");
  EXPECT_EQ(parsed.value, "a=b");
  EXPECT_THROW(parse_override("seed"), SceneError);
  EXPECT_THROW(parse_override("seed=1"), SceneError);
}

TEST(SceneOverrides, NumberStringAndCreatedMembers) {
  const SceneSpec scene = parse_scene(kBaseScene, {parse_override("/seed=7"),
                                                   parse_override("/protocol/normal_load=250.5"),
                                                   parse_override("/numerics/dem/contact_law=linear"),
                                                   parse_override("/numerics/dem/threads=3"),
                                                   parse_override("/output/bodies=true")});
  EXPECT_EQ(scene.seed, 7u);
  EXPECT_EQ(scene.protocol.normal_load, 250.5);
  EXPECT_EQ(scene.numerics.dem.contact_law, ContactLaw::linear);  // not JSON: taken as a string
  EXPECT_EQ(scene.numerics.dem.threads, 3);                        // numerics was created
  EXPECT_TRUE(scene.output.bodies);
}

// The plate is held at most at the side walls' top in growth.
TEST(SceneGrowth, HeadroomAboveTheSideWallsIsRefused) {
  expect_issue(kDirectShearEveryField, {{"/protocol/growth/headroom", "0.6"}}, "/protocol/growth/headroom",
               "must be in [0, 0.5] (got 0.6)");
  expect_issue(kDirectShearEveryField, {{"/protocol/growth/headroom", "-0.1"}}, "/protocol/growth/headroom",
               "must be in [0, 0.5] (got -0.1)");
}

TEST(SceneOverrides, PathThroughANumberIsAnIssue) {
  expect_issue(kBaseScene, {{"/protocol/normal_load/x", "1"}}, "/protocol/normal_load/x",
               "cannot apply --set: /protocol/normal_load is not an object or an array");
  expect_issue(kBaseScene, {{"/bodies/5/radius", "1"}}, "/bodies/5/radius", "/bodies has no element \"5\"");
}

// protocol.normal_control and its fields (normal_control.h).
TEST(SceneNormalControl, DefaultsToConstantLoadAndRoundTrips) {
  const SceneSpec scene = parse_scene(kBaseScene);
  EXPECT_EQ(scene.protocol.normal_control, NormalControl::constant_load);
  EXPECT_EQ(scene.protocol.normal_stiffness, 0.0);
  EXPECT_EQ(scene.protocol.residual_fraction, 0.2);
  const SceneSpec cns = parse_scene(
      kBaseScene, {{"/protocol/normal_control", "constant_stiffness"}, {"/protocol/normal_stiffness", "2.5e5"},
                   {"/protocol/residual_fraction", "0.3"}});
  EXPECT_EQ(cns.protocol.normal_control, NormalControl::constant_stiffness);
  EXPECT_EQ(cns.protocol.normal_stiffness, 2.5e5);
  EXPECT_EQ(cns.protocol.residual_fraction, 0.3);
  EXPECT_EQ(parse_scene(print_scene(cns)), cns);
  const SceneSpec cv = parse_scene(kBaseScene, {{"/protocol/normal_control", "constant_volume"}});
  EXPECT_EQ(parse_scene(print_scene(cv)), cv);
}

TEST(SceneNormalControl, BadInputsNameThePointer) {
  expect_issue(kBaseScene, {{"/protocol/normal_control", "servo"}}, "/protocol/normal_control",
               "must be one of \"constant_load\", \"constant_volume\", \"constant_stiffness\" (got \"servo\")");
  expect_issue(kBaseScene, {{"/protocol/normal_control", "constant_stiffness"}}, "/protocol/normal_stiffness",
               "is required");
  expect_issue(kBaseScene, {{"/protocol/normal_control", "constant_stiffness"}, {"/protocol/normal_stiffness", "-1"}},
               "/protocol/normal_stiffness", "must be >= 0 (got -1)");
  expect_issue(kBaseScene, {{"/protocol/normal_stiffness", "1e6"}}, "/protocol/normal_stiffness",
               "only used by normal_control \"constant_stiffness\" (normal_control is \"constant_load\")");
  expect_issue(kBaseScene, {{"/protocol/normal_control", "constant_volume"}, {"/protocol/normal_stiffness", "1e6"}},
               "/protocol/normal_stiffness", "(normal_control is \"constant_volume\")");
  expect_issue(kBaseScene, {{"/protocol/residual_fraction", "0"}}, "/protocol/residual_fraction",
               "must be in (0, 1] (got 0)");
}

TEST(SceneNormalControl, StiffnessScalesAsForcePerLength) {
  // k (z - z0) is a force (alpha^3) over a length (alpha): k ~ alpha^2, 16 at alpha = 4.
  const std::vector<Override> cns{{"/protocol/normal_control", "constant_stiffness"},
                                  {"/protocol/normal_stiffness", "1000"}};
  std::vector<Override> alpha4 = cns;
  alpha4.push_back({"/scale/alpha", "4"});
  EXPECT_EQ(parse_scene(kDirectShearEveryField, alpha4).protocol.normal_stiffness,
            parse_scene(kDirectShearEveryField, cns).protocol.normal_stiffness * 16.0);
}

}  // namespace
}  // namespace shearbox::scene
