// SPDX-License-Identifier: BSD-3-Clause
// Every range the plugin's XML gives a property (IntRangeDomain, DoubleRangeDomain, the values
// of an EnumerationDomain) agrees with its class's clamp (issue 13). paraview.simple does not
// check domains: a value the XML admits but the class clamps would run with another value than
// the proxy shows. So the XML minimum is the class's, the XML maximum is the class's (or, for a
// slider that is only a convenience, at most the class's: DIGExtract's Tau is typed beyond 50
// and used as it is), and an XML range without a maximum means a class without one.
#include "vtkDIGExtract.h"
#include "vtkGeodesicBFS.h"
#include "vtkNaiveVoxelize.h"
#include "vtkObjectSurface.h"
#include "vtkVoxelTopology.h"

#include <vtkNew.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace
{
struct ClassRange
{
  double Minimum, Maximum;
  bool Exact; ///< the XML maximum must be the class's (otherwise at most)
};

/// The XML ranges by "Proxy.Property": {min, max}, max = +inf when the XML gives none.
std::map<std::string, std::pair<double, double>> XMLRanges(std::vector<std::string>& unparsed)
{
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(DIG_PLUGIN_XML);
  EXPECT_TRUE(parser->Parse()) << DIG_PLUGIN_XML;
  std::map<std::string, std::pair<double, double>> ranges;
  vtkXMLDataElement* root = parser->GetRootElement();
  for (int g = 0; root && g < root->GetNumberOfNestedElements(); ++g)
  {
    vtkXMLDataElement* group = root->GetNestedElement(g);
    for (int p = 0; p < group->GetNumberOfNestedElements(); ++p)
    {
      vtkXMLDataElement* proxy = group->GetNestedElement(p);
      const std::string kind = proxy->GetName();
      if (kind != "SourceProxy" && kind != "DIGSourceProxy") // DIGExtract's proxy class
      {
        continue;
      }
      for (int q = 0; q < proxy->GetNumberOfNestedElements(); ++q)
      {
        vtkXMLDataElement* property = proxy->GetNestedElement(q);
        const std::string key = std::string(proxy->GetAttribute("name")) + "." +
          (property->GetAttribute("name") ? property->GetAttribute("name") : "");
        for (int d = 0; d < property->GetNumberOfNestedElements(); ++d)
        {
          vtkXMLDataElement* domain = property->GetNestedElement(d);
          const std::string kind = domain->GetName();
          double minimum = -std::numeric_limits<double>::infinity();
          double maximum = std::numeric_limits<double>::infinity();
          if (kind == "IntRangeDomain" || kind == "DoubleRangeDomain")
          {
            domain->GetScalarAttribute("min", minimum);
            domain->GetScalarAttribute("max", maximum);
          }
          else if (kind == "EnumerationDomain")
          {
            minimum = std::numeric_limits<double>::infinity();
            maximum = -std::numeric_limits<double>::infinity();
            for (int e = 0; e < domain->GetNumberOfNestedElements(); ++e)
            {
              double value;
              if (domain->GetNestedElement(e)->GetScalarAttribute("value", value))
              {
                minimum = std::min(minimum, value);
                maximum = std::max(maximum, value);
              }
            }
          }
          else
          {
            continue;
          }
          if (!std::isfinite(minimum) && minimum > 0)
          {
            unparsed.push_back(key);
          }
          ranges[key] = { minimum, maximum };
        }
      }
    }
  }
  return ranges;
}
} // namespace

TEST(PropertyRanges, TheXMLRangesAreTheClassRanges)
{
  vtkNew<vtkNaiveVoxelize> voxelize;
  vtkNew<vtkGeodesicBFS> bfs;
  vtkNew<vtkDIGExtract> extract;
  vtkNew<vtkVoxelTopology> topology;
  vtkNew<vtkObjectSurface> surface;
  // Every clamped property of the six classes (a new one must be added here to be checked).
  const std::map<std::string, ClassRange> classes = {
    { "ObjectSurface.OutputType",
      { double(surface->GetOutputTypeMinValue()), double(surface->GetOutputTypeMaxValue()),
        true } },
    { "ObjectSurface.SelectionMode",
      { double(surface->GetSelectionModeMinValue()), double(surface->GetSelectionModeMaxValue()),
        true } },
    { "ObjectSurface.TargetSpacing",
      { surface->GetTargetSpacingMinValue(), surface->GetTargetSpacingMaxValue(), true } },
    { "ObjectSurface.MemoryLimit",
      { surface->GetMemoryLimitMinValue(), surface->GetMemoryLimitMaxValue(), true } },
    { "NaiveVoxelize.OutputType",
      { double(voxelize->GetOutputTypeMinValue()), double(voxelize->GetOutputTypeMaxValue()),
        true } },
    { "NaiveVoxelize.SizingMode",
      { double(voxelize->GetSizingModeMinValue()), double(voxelize->GetSizingModeMaxValue()),
        true } },
    { "NaiveVoxelize.Resolution",
      { double(voxelize->GetResolutionMinValue()), double(voxelize->GetResolutionMaxValue()),
        true } },
    { "NaiveVoxelize.ScaleFactor",
      { voxelize->GetScaleFactorMinValue(), voxelize->GetScaleFactorMaxValue(), true } },
    { "NaiveVoxelize.Padding",
      { double(voxelize->GetPaddingMinValue()), double(voxelize->GetPaddingMaxValue()), true } },
    { "NaiveVoxelize.MaximumResolution",
      { double(voxelize->GetMaximumResolutionMinValue()),
        double(voxelize->GetMaximumResolutionMaxValue()), true } },
    { "NaiveVoxelize.MemoryLimit",
      { voxelize->GetMemoryLimitMinValue(), voxelize->GetMemoryLimitMaxValue(), true } },
    { "VoxelTopology.Domain",
      { double(topology->GetDomainMinValue()), double(topology->GetDomainMaxValue()), true } },
    { "GeodesicBFS.SeedMode",
      { double(bfs->GetSeedModeMinValue()), double(bfs->GetSeedModeMaxValue()), true } },
    { "GeodesicBFS.SeedTolerance",
      { bfs->GetSeedToleranceMinValue(), bfs->GetSeedToleranceMaxValue(), false } },
    { "GeodesicBFS.Domain",
      { double(bfs->GetDomainMinValue()), double(bfs->GetDomainMaxValue()), true } },
    { "GeodesicBFS.MaximumDistance",
      { double(bfs->GetMaximumDistanceMinValue()), double(bfs->GetMaximumDistanceMaxValue()),
        true } },
    { "DIGExtract.Tau",
      { double(extract->GetTauMinValue()), double(extract->GetTauMaxValue()), false } },
    { "DIGExtract.FirstLevel",
      { double(extract->GetFirstLevelMinValue()), double(extract->GetFirstLevelMaxValue()),
        true } },
    { "DIGExtract.LastLevel",
      { double(extract->GetLastLevelMinValue()), double(extract->GetLastLevelMaxValue()), true } },
    { "DIGExtract.EventPersistence",
      { double(extract->GetEventPersistenceMinValue()),
        double(extract->GetEventPersistenceMaxValue()), true } },
  };
  // Not clamped: the execution refuses any other value with an error.
  const std::vector<std::string> refused = { "GeodesicBFS.Connectivity" };

  std::vector<std::string> unparsed;
  const auto xml = XMLRanges(unparsed);
  EXPECT_TRUE(unparsed.empty());
  EXPECT_GE(xml.size(), classes.size());
  for (const auto& entry : xml)
  {
    SCOPED_TRACE(entry.first);
    const auto found = classes.find(entry.first);
    if (found == classes.end())
    {
      EXPECT_NE(std::find(refused.begin(), refused.end(), entry.first), refused.end())
        << "a range in the XML that the test does not compare with its class";
      continue;
    }
    const ClassRange& range = found->second;
    EXPECT_EQ(entry.second.first, range.Minimum) << "XML minimum";
    const double xmlMaximum = entry.second.second;
    if (!std::isfinite(xmlMaximum))
    {
      EXPECT_GE(range.Maximum, double(std::numeric_limits<int>::max()))
        << "no XML maximum, but the class clamps";
    }
    else if (range.Exact)
    {
      EXPECT_EQ(xmlMaximum, range.Maximum) << "XML maximum";
    }
    else
    {
      EXPECT_LE(xmlMaximum, range.Maximum) << "XML maximum beyond the class's";
    }
  }
  for (const auto& entry : classes)
  {
    EXPECT_TRUE(xml.count(entry.first)) << entry.first << " has no range in the XML";
  }
}
