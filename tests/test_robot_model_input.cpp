// Bad robot descriptions get one clear error that names the file and the element.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "coopdyn/coopdyn.hpp"

namespace coopdyn {
namespace {

namespace fs = std::filesystem;

class InputFiles : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("coopdyn_input_" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir / name;
    std::ofstream(path) << text;
    return path.string();
  }
};

// Runs `load`, expects an InputError, and checks its message contains every fragment.
template <typename Load>
void expectInputError(Load load, const std::vector<std::string>& fragments) {
  try {
    load();
    FAIL() << "expected an InputError";
  } catch (const InputError& error) {
    for (const auto& fragment : fragments) {
      EXPECT_NE(std::string(error.what()).find(fragment), std::string::npos)
          << "message '" << error.what() << "' lacks '" << fragment << "'";
    }
  }
}

const std::string kLinkTemplate = R"(<robot name="arm"><link name="base"/>
  <link name="l1">INERTIAL</link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/></joint></robot>)";

std::string withInertial(const std::string& inertial) {
  std::string xml = kLinkTemplate;
  xml.replace(xml.find("INERTIAL"), 8, inertial);
  return xml;
}

TEST_F(InputFiles, MissingUrdf) {
  const std::string path = (dir / "nowhere.urdf").string();
  expectInputError([&] { robotFromUrdfFile(path); }, {path, "not found"});
}

TEST_F(InputFiles, MalformedUrdf) {
  const std::string path = write("broken.urdf", "<robot name=\"x\"><link name=\"a\"></robot");
  expectInputError([&] { robotFromUrdfFile(path); }, {path, "not a valid URDF"});
}

TEST_F(InputFiles, UrdfJointWithUnknownChild) {
  const std::string path = write("orphan.urdf", R"(<robot name="x"><link name="a"/>
    <joint name="j" type="revolute"><parent link="a"/><child link="ghost"/><limit effort="1" velocity="1"/></joint></robot>)");
  expectInputError([&] { robotFromUrdfFile(path); }, {path, "not a valid URDF", "ghost"});
}

TEST_F(InputFiles, UrdfNonPositiveMass) {
  const std::string path = write("mass.urdf", withInertial(R"(<inertial><mass value="-2"/>
      <inertia ixx="1" iyy="1" izz="1" ixy="0" ixz="0" iyz="0"/></inertial>)"));
  expectInputError([&] { robotFromUrdfFile(path); }, {path, "link 'l1'", "mass", "positive", "-2"});
}

TEST_F(InputFiles, UrdfInertiaNotPositiveDefinite) {
  const std::string path = write("inertia.urdf", withInertial(R"(<inertial><mass value="2"/>
      <inertia ixx="1" iyy="1" izz="-1" ixy="0" ixz="0" iyz="0"/></inertial>)"));
  expectInputError([&] { robotFromUrdfFile(path); }, {path, "link 'l1'", "not positive definite"});
}

TEST_F(InputFiles, UrdfFloatingJointRefused) {
  const std::string path = write("floating.urdf", R"(<robot name="x"><link name="a"/><link name="b"/>
    <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint></robot>)");
  expectInputError([&] { robotFromUrdfFile(path); }, {path, "joint 'free'", "floating"});
}

TEST_F(InputFiles, ValidUrdfLoads) {
  const std::string path = write("ok.urdf", withInertial(R"(<inertial><mass value="2"/>
      <inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>)"));
  const RobotModel model = robotFromUrdfFile(path);
  EXPECT_EQ(model.nq(), 1);
  EXPECT_EQ(model.name(), "arm");
  EXPECT_DOUBLE_EQ(model.joint(0).position_upper, 1.0);
  EXPECT_EQ(model.frame(model.toolFrame()).name, "tool");
}

// Visual shapes (drawn by the report, no part in the dynamics): on the link that carries them, a
// fixed link's on its parent at the fixed joint's placement; meshes are left out; a shape of
// negative size is refused by name.
TEST_F(InputFiles, UrdfVisualShapesSitOnTheLinkThatCarriesThem) {
  const RobotModel model = robotFromUrdfFile((fs::path(COOPDYN_SOURCE_DIR) / "tests/data/planar3r_visuals.urdf").string());
  ASSERT_EQ(model.visuals().size(), 5u);
  EXPECT_EQ(model.visuals()[0].kind, VisualShape::Kind::kBox);
  EXPECT_EQ(model.visuals()[0].link, -1);
  const Eigen::VectorXd q = Eigen::Vector3d(0.3, -0.7, 1.1);
  const Transform X_0T = framePlacement(model, q, model.toolFrame());
  RobotData data(model);
  forwardKinematics(model, data, q);
  const VisualShape& sphere = model.visuals()[4];
  EXPECT_EQ(sphere.kind, VisualShape::Kind::kSphere);
  EXPECT_EQ(sphere.link, 2);
  EXPECT_LT((data.X_0L[2].transformPoint(sphere.X_LV.translation()) - X_0T.translation()).norm(), 1e-14);
  EXPECT_TRUE(puma560().visuals().empty());
  const std::string bad = write("bad_visual.urdf", withInertial(R"(<inertial><mass value="2"/>
      <inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial>
      <visual><geometry><cylinder radius="-0.01" length="0.2"/></geometry></visual>)"));
  expectInputError([&] { robotFromUrdfFile(bad); }, {bad, "link 'l1'", "<visual> shape's size must be finite and positive"});
}

TEST_F(InputFiles, DhTableUnknownColumn) {
  const std::string path = write("bad_column.dh", "a alpah d theta\n0 0 0 0\n");
  expectInputError([&] { readDhTableFile(path); }, {path, "unknown DH column 'alpah'"});
}

TEST_F(InputFiles, DhTableMissingColumn) {
  const std::string path = write("missing.dh", "a alpha theta\n0 0 0\n");
  expectInputError([&] { readDhTableFile(path); }, {path, "lacks the required column 'd'"});
}

TEST_F(InputFiles, DhTableRowOfWrongLength) {
  const std::string path = write("row.dh", "# PUMA-like\na alpha d theta\n0 1.57 0 0\n0.43 0 0 0 9\n");
  expectInputError([&] { readDhTableFile(path); }, {path + ":4", "expected 4, got 5"});
}

TEST_F(InputFiles, DhTableNotANumber) {
  const std::string path = write("nan.dh", "a alpha d theta\n0 x 0 0\n");
  expectInputError([&] { readDhTableFile(path); }, {path + ":2", "'x' is not a number"});
}

TEST_F(InputFiles, DhTableNonPositiveMass) {
  const std::string path = write("mass.dh", "a alpha_deg d theta_deg mass\n0 90 0 0 1\n0.4 0 0 0 0\n");
  expectInputError([&] { readDhTableFile(path); }, {path, "DH row 2", "mass must be positive"});
}

TEST_F(InputFiles, DhTableInertiaNotPositiveDefinite) {
  const std::string path = write("inertia.dh", "a alpha d theta mass ixx iyy izz\n0 0 0 0 1 1 1 -3\n");
  expectInputError([&] { readDhTableFile(path); }, {path, "DH row 1", "not positive definite"});
}

TEST_F(InputFiles, DhTableInDegreesMatchesCatalogue) {
  // The PUMA 262's Table 1 as a file, in mm converted to m and degrees.
  const std::string path = write("puma262.dh",
                                 "a alpha_deg d theta_deg\n0 0 0 0\n0 -90 0.073 0\n0.1981 0 0.051 0\n"
                                 "0.0191 -90 0.203 0\n0 90 0 0\n0 -90 0 0\n");
  const RobotModel from_file = robotFromDh("p262", DhConvention::kModified, readDhTableFile(path));
  const RobotModel catalogue = puma262();
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(6, -0.5, 0.7);
  EXPECT_TRUE(framePlacement(from_file, q, from_file.toolFrame())
                  .isApprox(framePlacement(catalogue, q, catalogue.toolFrame()), 1e-14));
}

TEST(ContractChecks, WrongSizesAndNonFiniteStatesAreRefused) {
  const RobotModel model = puma560();
  RobotData data(model);
  const Eigen::VectorXd q5 = Eigen::VectorXd::Zero(5);
  try {
    rnea(model, data, q5, q5, q5);
    FAIL();
  } catch (const ContractError& error) {
    EXPECT_NE(std::string(error.what()).find("expected 6, got 5"), std::string::npos) << error.what();
  }
  Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  q[2] = std::nan("");
  EXPECT_THROW(crba(model, data, q), ContractError);
}

TEST(ModelEdits, PassiveJointOutOfRange) {
  expectInputError([] { planar3r().withPassiveJoints({3}); }, {"passive joint index 3", "0 to 2"});
  const RobotModel passive = planar3r().withPassiveJoints({0});
  EXPECT_FALSE(passive.joint(0).actuated);
  EXPECT_EQ(passive.numActuated(), 2);
}

TEST(ModelEdits, UnknownFrameNamesTheKnownOnes) {
  expectInputError([] { puma560().frameIndex("flange"); }, {"no frame 'flange'", "dh6", "tool"});
}

TEST(Catalogue, UnknownRobot) {
  expectInputError([] { builtinRobot("kuka"); }, {"unknown built-in robot 'kuka'", "puma560"});
}

TEST(Catalogue, Puma560Link3BreaksTheTriangleInequalityAsPublished) {
  const RobotModel model = puma560();
  const auto& dh3 = model.frame(model.frameIndex("dh3"));
  EXPECT_TRUE(violatesTriangleInequality(dh3.X_LF.actInverse(model.link(2).inertia)));
  EXPECT_FALSE(violatesTriangleInequality(model.link(1).inertia));
}

}  // namespace
}  // namespace coopdyn
