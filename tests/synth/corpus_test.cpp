// The generated corpus: deterministic per seed, every part acceptable (checked here with
// OCC directly, not through PartSummary), every family and blend surface kind present.
#include <BRepAdaptor_Surface.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <STEPControl_Reader.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>
#include <vector>

#include "synth/generate_part.h"
#include "synth/part_export.h"

using namespace nvd::synth;

TEST(SynthCorpus, SameSeedGivesIdenticalBrepForEveryFamily) {
  for (int f = 0; f < kPartFamilyCount; ++f) {
    const GeneratedPart a = generatePart(31, PartFamily(f));
    const GeneratedPart b = generatePart(31, PartFamily(f));
    EXPECT_EQ(a.family, familyName(PartFamily(f)));
    EXPECT_TRUE(brepText(a.shape) == brepText(b.shape)) << a.family;
    EXPECT_EQ(a.summary.faces, b.summary.faces);
    EXPECT_EQ(a.summary.faceKinds, b.summary.faceKinds);
    EXPECT_EQ(a.attempts, b.attempts);
  }
}

TEST(SynthCorpus, DifferentSeedsGiveDifferentShapes) {
  const std::string a = brepText(generatePart(5, PartFamily::Plate).shape);
  const std::string b = brepText(generatePart(6, PartFamily::Plate).shape);
  EXPECT_TRUE(a != b);
  const GeneratedPart c = generatePart(5, PartFamily::Shaft), d = generatePart(6, PartFamily::Shaft);
  EXPECT_TRUE(brepText(c.shape) != brepText(d.shape));
}

TEST(SynthCorpus, FamilyFollowsTheSeed) {
  const GeneratedPart part = generatePart(77);
  EXPECT_EQ(part.family, familyName(familyOfSeed(77)));
  EXPECT_EQ(part.seed, 77u);
}

// One test for the whole sample: ctest runs each test in its own process, and generating
// the sample is what costs time.
TEST(SynthCorpus, HundredSeedsAreValidAnalyticSolidsOfEveryFamily) {
  constexpr uint64_t kFirstSeed = 1000;
  constexpr int kSeeds = 100;
  std::vector<GeneratedPart> parts;
  for (int i = 0; i < kSeeds; ++i) parts.push_back(generatePart(kFirstSeed + uint64_t(i)));
  for (const GeneratedPart& part : parts) {
    SCOPED_TRACE("seed " + std::to_string(part.seed) + " " + part.family);
    EXPECT_TRUE(BRepCheck_Analyzer(part.shape).IsValid());
    int solids = 0, faces = 0, nonAnalytic = 0;
    for (TopExp_Explorer it(part.shape, TopAbs_SOLID); it.More(); it.Next()) ++solids;
    for (TopExp_Explorer it(part.shape, TopAbs_FACE); it.More(); it.Next()) {
      ++faces;
      const GeomAbs_SurfaceType type = BRepAdaptor_Surface(TopoDS::Face(it.Current())).GetType();
      nonAnalytic += !(type == GeomAbs_Plane || type == GeomAbs_Cylinder || type == GeomAbs_Cone ||
                       type == GeomAbs_Sphere || type == GeomAbs_Torus);
    }
    EXPECT_EQ(solids, 1);
    EXPECT_GE(faces, 6);
    EXPECT_LE(faces, 80);
    EXPECT_EQ(nonAnalytic, 0);
    EXPECT_EQ(faces, part.summary.faces);
    GProp_GProps props;
    BRepGProp::VolumeProperties(part.shape, props);
    EXPECT_GT(props.Mass(), 0.0);
  }

  // Every family over the seed range; the blends (cylinder, torus, cone) and spheres occur.
  std::map<std::string, int> families;
  std::array<int, kFaceKindCount> kinds{};
  std::set<int> faceCounts;
  for (const GeneratedPart& part : parts) {
    ++families[part.family];
    for (int k = 0; k < kFaceKindCount; ++k) kinds[size_t(k)] += part.summary.faceKinds[size_t(k)];
    faceCounts.insert(part.summary.faces);
  }
  for (int f = 0; f < kPartFamilyCount; ++f) EXPECT_GE(families[familyName(PartFamily(f))], 8) << familyName(PartFamily(f));
  EXPECT_GT(kinds[size_t(FaceKind::Cylinder)], 0);
  EXPECT_GT(kinds[size_t(FaceKind::Cone)], 0);
  EXPECT_GT(kinds[size_t(FaceKind::Torus)], 0);
  EXPECT_GT(kinds[size_t(FaceKind::Sphere)], 0);
  EXPECT_EQ(kinds[size_t(FaceKind::Other)], 0);
  EXPECT_GT(faceCounts.size(), 20u);  // a spread of sizes, not one template
}

TEST(SynthCorpus, WrittenStepAndBrepReadBackWithTheSameFaces) {
  const GeneratedPart part = generatePart(12, PartFamily::Flange);
  const std::string dir = ::testing::TempDir();
  const std::string brepPath = dir + "/synth_12.brep", stepPath = dir + "/synth_12.step";
  writeBrep(part.shape, brepPath);
  writeStepAP214(part.shape, stepPath);

  TopoDS_Shape fromBrep;
  BRep_Builder builder;
  ASSERT_TRUE(BRepTools::Read(fromBrep, brepPath.c_str(), builder));
  // Shape flags (checked/modified) differ after reading, so compare what the file describes.
  const PartSummary back = summarizePart(fromBrep);
  EXPECT_EQ(back.faces, part.summary.faces);
  EXPECT_EQ(back.faceKinds, part.summary.faceKinds);
  EXPECT_TRUE(back.valid);
  EXPECT_NEAR(back.volume, part.summary.volume, 1e-9 * part.summary.volume);

  STEPControl_Reader reader;
  ASSERT_EQ(reader.ReadFile(stepPath.c_str()), IFSelect_RetDone);
  ASSERT_GT(reader.TransferRoots(), 0);
  const PartSummary fromStep = summarizePart(reader.OneShape());
  EXPECT_EQ(fromStep.faces, part.summary.faces);
  EXPECT_EQ(fromStep.faceKinds, part.summary.faceKinds);
  EXPECT_NEAR(fromStep.volume, part.summary.volume, 1e-6 * part.summary.volume);
  std::remove(brepPath.c_str());
  std::remove(stepPath.c_str());
}
