// SPDX-License-Identifier: BSD-3-Clause
// Choosing xi (dig::ResolutionSearch, NaiveVoxelize's Automatic sizing): on meshes that need a
// fine lattice, the search's answer keeps the mesh's topology, the resolution just below it
// does not, those above it up to twice it do (resolutions below it may be right by luck: they
// are counted and printed), and the bound computed from the mesh alone keeps it too.
#include "digMeshInput.h"
#include "digMeshTopology.h"
#include "digResolutionSearch.h"
#include "digTestErrors.h"
#include "digTestMeshes.h"
#include "digTriangleSoup.h"
#include "digVoxelDataIO.h"
#include "vtkNaiveVoxelize.h"

#include <vtkAppendPolyData.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> Append(const std::vector<vtkSmartPointer<vtkPolyData>>& parts)
{
  vtkNew<vtkAppendPolyData> append;
  for (const auto& part : parts)
  {
    append->AddInputData(part);
  }
  append->Update();
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(append->GetOutput());
  return result;
}

vtkSmartPointer<vtkPolyData> Scaled(vtkPolyData* mesh, double factor)
{
  auto result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(mesh);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    points->InsertNextPoint(factor * p[0], factor * p[1], factor * p[2]);
  }
  result->SetPoints(points);
  return result;
}

struct ThinCase
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Mesh;
};

/// Closed meshes whose topology needs a fine lattice: two sheets a small gap apart, a thin
/// tube, two spheres almost touching.
std::vector<ThinCase> ThinCases()
{
  std::vector<ThinCase> cases;
  // A hollow box: the outer cube [-1, 1]^3 and an inner one facing inwards, a wall 0.08 thick.
  auto inner = digtest::ReverseOrientation(Scaled(digtest::MakeCube(2), 0.92));
  cases.push_back({ "thin-walled box", Append({ digtest::MakeCube(2), inner }) });
  // A torus whose tube is 0.16 across.
  cases.push_back({ "thin torus", digtest::MakeTorus(1.0, 0.08, 96, 16) });
  // Two unit spheres 0.08 apart.
  auto sphere = digtest::MakeSphere(2000);
  cases.push_back({ "two spheres",
    Append({ digtest::Translate(sphere, -1.04, 0, 0), digtest::Translate(sphere, 1.04, 0, 0) }) });
  return cases;
}

double Longest(vtkPolyData* mesh)
{
  double b[6];
  mesh->GetBounds(b);
  return std::max(b[1] - b[0], std::max(b[3] - b[2], b[5] - b[4]));
}
} // namespace

TEST(ResolutionSearch, AnswersKeepTheTopologyFromThereOnAndTheBoundDoesToo)
{
  std::printf("%-16s %4s | %6s %6s %9s | %6s %6s | %s\n", "mesh", "rot", "answer", "trials",
    "lucky/12", "bound", "ratio", "trail (resolution:preserved)");
  int luckyTotal = 0, cases = 0;
  for (const ThinCase& thin : ThinCases())
  {
    for (unsigned rotation : { 0u, 11u, 12u })
    {
      SCOPED_TRACE(thin.Name + " rotation " + std::to_string(rotation));
      auto mesh = rotation ? digtest::Rotate(thin.Mesh, rotation) : thin.Mesh;
      dig::TriangleSoup world;
      dig::SoupReport report;
      dig::BuildTriangleSoup(mesh, 1.0, world, report);
      const dig::MeshTopologyResult topology = dig::MeshTopology::Compute(world);
      ASSERT_TRUE(topology.HasGenus()) << topology.Note;
      const double longest = Longest(mesh);
      dig::ResolutionSearch search;
      search.MaximumResolution = 1024;
      dig::ResolutionSearchResult result;
      ASSERT_TRUE(search.Execute(world, longest, topology, result));
      ASSERT_TRUE(result.Found) << result.Note;
      std::string trail;
      for (const auto& t : result.Trail)
      {
        trail += std::to_string(t.Resolution) + ":" + std::to_string(t.Comparison.Preserved) + " ";
      }
      // The answer keeps the topology; the one below it does not (bisection's invariant).
      ASSERT_GT(result.Resolution, search.LowerBound) << "these meshes need a fine lattice";
      auto trialAt = [&](int resolution) {
        dig::ResolutionTrial t;
        EXPECT_TRUE(dig::ResolutionSearch::Trial(world, longest, topology, resolution, t));
        return t.Comparison.Preserved;
      };
      EXPECT_EQ(trialAt(result.Resolution), 1);
      EXPECT_EQ(trialAt(result.Resolution - 1), 0);
      // Below: 12 resolutions spread from the lower bound to just under the answer. Near a
      // feature's threshold a lattice can be right by luck: count those, they are printed.
      int lucky = 0;
      for (int k = 0; k < 12; ++k)
      {
        const int r = search.LowerBound + (result.Resolution - 1 - search.LowerBound) * k / 11;
        lucky += trialAt(r) == 1 ? 1 : 0;
      }
      luckyTotal += lucky;
      // At and above: resolutions the search did not check itself, up to twice the answer.
      for (int r : { result.Resolution + 4, result.Resolution + 5, result.Resolution + 7,
             result.Resolution * 4 / 3, result.Resolution * 7 / 4 })
      {
        EXPECT_EQ(trialAt(r), 1) << "Resolution " << r << " above the answer " << result.Resolution;
      }
      // The bound from the mesh alone.
      const double feature = dig::ResolutionSearch::NarrowestFeature(world);
      const int bound = dig::ResolutionSearch::SufficientResolution(longest, feature);
      ASSERT_GT(bound, 0) << "no double normal found";
      EXPECT_EQ(trialAt(bound), 1) << "the bound's Resolution " << bound;
      std::printf("%-16s %4u | %6d %6zu %9d | %6d %6.2f | %s\n", thin.Name.c_str(), rotation,
        result.Resolution, result.Trail.size(), lucky, bound,
        double(bound) / double(result.Resolution), trail.c_str());
      ++cases;
    }
  }
  std::printf(
    "resolutions below the answer right by luck: %d of %d sampled\n", luckyTotal, 12 * cases);
}

TEST(ResolutionSearch, NaiveVoxelizeAutomaticReportsTheTrail)
{
  auto mesh = digtest::MakeTorus(1.0, 0.08, 96, 16);
  vtkNew<vtkNaiveVoxelize> voxelize;
  voxelize->SetInputData(mesh);
  voxelize->SetSizingModeToAutomatic();
  voxelize->SetOutputType(vtkNaiveVoxelize::VOXEL_LIST);
  voxelize->Update();
  vtkDataSet* out = voxelize->GetOutput();
  const int chosen = int(dig::GetFieldValue(out, "ChosenResolution", -1));
  EXPECT_GT(chosen, 16);
  EXPECT_EQ(voxelize->GetChosenResolution(), chosen);
  EXPECT_NEAR(voxelize->GetUsedScaleFactor(), chosen / Longest(mesh), 1e-9);
  auto* trail = vtkIntArray::SafeDownCast(out->GetFieldData()->GetAbstractArray("ResolutionTrail"));
  ASSERT_NE(trail, nullptr);
  ASSERT_EQ(trail->GetNumberOfComponents(), 7);
  EXPECT_STREQ(trail->GetComponentName(1), "TopologyPreserved");
  bool sawChosen = false, sawBelow = false;
  for (vtkIdType i = 0; i < trail->GetNumberOfTuples(); ++i)
  {
    const int r = trail->GetTypedComponent(i, 0), preserved = trail->GetTypedComponent(i, 1);
    if (r >= chosen)
    {
      EXPECT_EQ(preserved, 1) << "trial " << r << " at or above the chosen " << chosen;
    }
    sawChosen = sawChosen || r == chosen;
    if (r == chosen - 1)
    {
      sawBelow = true;
      EXPECT_EQ(preserved, 0) << "the trial just below the chosen Resolution";
    }
  }
  EXPECT_TRUE(sawChosen);
  EXPECT_TRUE(sawBelow);
  EXPECT_GT(dig::GetFieldValue(out, "SufficientResolution", -1), 0);

  // The image output gets the same lattice.
  voxelize->SetOutputType(vtkNaiveVoxelize::IMAGE);
  voxelize->Update();
  EXPECT_EQ(int(dig::GetFieldValue(voxelize->GetOutput(), "ChosenResolution", -1)), chosen);
}

TEST(ResolutionSearch, NoResolutionUpToTheLimitIsAnError)
{
  // Two spheres 0.0002 apart need far more than 256 voxels.
  auto sphere = digtest::MakeSphere(500);
  auto mesh =
    Append({ digtest::Translate(sphere, -1.0001, 0, 0), digtest::Translate(sphere, 1.0001, 0, 0) });
  vtkNew<vtkNaiveVoxelize> voxelize;
  vtkNew<digtest::MessageCapture> capture;
  capture->Watch(voxelize);
  voxelize->SetInputData(mesh);
  voxelize->SetSizingModeToAutomatic();
  voxelize->SetMaximumResolution(256);
  voxelize->SetOutputType(vtkNaiveVoxelize::VOXEL_LIST);
  voxelize->Update();
  EXPECT_NE(
    capture->Errors.find("SizingMode Automatic: no resolution from 16 to 256"), std::string::npos)
    << capture->Errors;
  EXPECT_NE(capture->Errors.find("where the mesh gives 2"), std::string::npos) << capture->Errors;
  EXPECT_EQ(voxelize->GetOutput()->GetNumberOfPoints(), 0);

  // An open mesh has no topology to keep.
  vtkNew<vtkPolyData> cut;
  cut->DeepCopy(digtest::MakeCube(2));
  cut->BuildLinks();
  cut->DeleteCell(0);
  cut->RemoveDeletedCells();
  capture->Clear();
  voxelize->SetInputData(cut);
  voxelize->Update();
  EXPECT_NE(capture->Errors.find("closed, manifold mesh"), std::string::npos) << capture->Errors;
}
