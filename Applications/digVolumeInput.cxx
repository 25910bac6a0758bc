// SPDX-License-Identifier: BSD-3-Clause
#include "digVolumeInput.h"

#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDataSetAttributes.h>
#include <vtkImageData.h>
#include <vtkMetaImageReader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNrrdReader.h>
#include <vtkTable.h>
#include <vtkXMLImageDataReader.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <utility>

namespace digvolume
{
namespace
{
std::string Lower(std::string text)
{
  std::transform(
    text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return text;
}

bool EndsWith(const std::string& text, const std::string& suffix)
{
  return text.size() >= suffix.size() &&
    text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

enum class VolumeType
{
  None,
  XMLImage,
  MetaImage,
  Nrrd,
  NIfTI
};

VolumeType TypeOf(const std::string& path)
{
  const std::string name = Lower(path);
  if (EndsWith(name, ".vti"))
  {
    return VolumeType::XMLImage;
  }
  if (EndsWith(name, ".mha") || EndsWith(name, ".mhd"))
  {
    return VolumeType::MetaImage;
  }
  if (EndsWith(name, ".nrrd") || EndsWith(name, ".nhdr"))
  {
    return VolumeType::Nrrd;
  }
  if (EndsWith(name, ".nii") || EndsWith(name, ".nii.gz"))
  {
    return VolumeType::NIfTI;
  }
  return VolumeType::None;
}

/// A whole number as strtod reads it, nothing after it; false for anything else.
bool ReadNumber(const std::string& text, double& value)
{
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0])))
  {
    return false;
  }
  errno = 0;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end == text.c_str() + text.size() && errno != ERANGE && !std::isnan(value);
}
} // namespace

bool IsVolumeFile(const std::string& path)
{
  return TypeOf(path) != VolumeType::None;
}

namespace
{
template <typename Reader>
vtkSmartPointer<vtkAlgorithm> NewReader(const std::string& path)
{
  auto reader = vtkSmartPointer<Reader>::New();
  reader->SetFileName(path.c_str());
  return reader;
}
} // namespace

vtkSmartPointer<vtkAlgorithm> MakeVolumeReader(const std::string& path)
{
  switch (TypeOf(path))
  {
    case VolumeType::XMLImage:
      return NewReader<vtkXMLImageDataReader>(path);
    case VolumeType::MetaImage:
      return NewReader<vtkMetaImageReader>(path);
    case VolumeType::Nrrd:
      return NewReader<vtkNrrdReader>(path);
    case VolumeType::NIfTI:
      return NewReader<vtkNIFTIImageReader>(path);
    case VolumeType::None:
      break;
  }
  return nullptr;
}

bool IsVolumeOption(const std::string& option)
{
  return option == "--threshold" || option == "--label" || option == "--target-spacing" ||
    option == "--array";
}

bool ParseVolumeOption(
  const std::string& option, const std::string& value, VolumeOptions& options, std::string& error)
{
  if ((option == "--threshold" && options.HasLabel) ||
    (option == "--label" && options.HasThreshold))
  {
    error = "give --threshold or --label, not both";
    return false;
  }
  if (option == "--threshold")
  {
    const std::size_t comma = value.find(',');
    double lower = 0.0, upper = 0.0;
    if (comma == std::string::npos || !ReadNumber(value.substr(0, comma), lower) ||
      !ReadNumber(value.substr(comma + 1), upper))
    {
      error = "--threshold takes LO,HI, two numbers (got '" + value + "')";
      return false;
    }
    if (lower > upper)
    {
      error = "--threshold LO,HI needs LO <= HI (got '" + value + "')";
      return false;
    }
    options.HasThreshold = true;
    options.Lower = lower;
    options.Upper = upper;
    return true;
  }
  if (option == "--label")
  {
    if (!ReadNumber(value, options.Label))
    {
      error = "--label takes a number (got '" + value + "')";
      return false;
    }
    options.HasLabel = true;
    return true;
  }
  if (option == "--target-spacing")
  {
    double spacing = 0.0;
    if (!ReadNumber(value, spacing) || !(spacing > 0.0) || !std::isfinite(spacing))
    {
      error = "--target-spacing takes a positive number (got '" + value + "')";
      return false;
    }
    options.TargetSpacing = spacing;
    return true;
  }
  if (option == "--array")
  {
    if (value.empty())
    {
      error = "--array takes the name of a point or cell array";
      return false;
    }
    options.Array = value;
    return true;
  }
  error = "not a volume option: " + option;
  return false;
}

const char* VolumeUsage()
{
  return "A volume (.vti .mha .mhd .nrrd .nhdr .nii .nii.gz, read with VTK's readers) goes\n"
         "through ObjectSurface instead of NaiveVoxelize and GracefulRepair: the object is the\n"
         "voxels of the array (--array NAME; default the active scalars) in --threshold LO,HI or\n"
         "equal to --label V (default: the values >= 0.5), resampled to --target-spacing H\n"
         "(default the smallest spacing) when the spacing is anisotropic; its surface voxels are\n"
         "the voxel set, and the table gives their topology beside the solid's (SolidB0, SolidB1\n"
         "tunnels, SolidB2 cavities). NIfTI thresholds and labels are in calibrated values\n"
         "(scl_slope, scl_inter).\n";
}

vtkSmartPointer<vtkObjectSurface> MakeObjectSurface(
  vtkAlgorithm* reader, const VolumeOptions& options, bool voxelList, std::string& note)
{
  auto surface = vtkSmartPointer<vtkObjectSurface>::New();
  surface->SetInputConnection(reader->GetOutputPort());
  surface->SetOutputType(voxelList ? vtkObjectSurface::VOXEL_LIST : vtkObjectSurface::IMAGE);
  surface->SetTargetSpacing(options.TargetSpacing);
  if (!options.Array.empty())
  {
    surface->SetInputArrayToProcess(
      0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS_THEN_CELLS, options.Array.c_str());
  }
  // NIfTI: VTK's reader returns the stored values; the header's slope and intercept calibrate
  // them (a slope of 0 means none, by the standard).
  double slope = 1.0, intercept = 0.0;
  if (auto* nifti = vtkNIFTIImageReader::SafeDownCast(reader))
  {
    nifti->UpdateInformation();
    if (nifti->GetRescaleSlope() != 0.0)
    {
      slope = nifti->GetRescaleSlope();
      intercept = nifti->GetRescaleIntercept();
    }
  }
  auto stored = [&](double calibrated) { return (calibrated - intercept) / slope; };
  const bool calibrated = slope != 1.0 || intercept != 0.0;
  std::ostringstream text;
  if (options.HasLabel)
  {
    surface->SetSelectionModeToLabel();
    surface->SetLabelValue(stored(options.Label));
    text << "label " << options.Label;
  }
  else
  {
    surface->SetSelectionModeToThreshold();
    const VolumeOptions defaults;
    const double lower = options.HasThreshold ? options.Lower : defaults.Lower;
    const double upper = options.HasThreshold ? options.Upper : defaults.Upper;
    const double a = stored(lower), b = stored(upper);
    surface->SetLowerThreshold(std::min(a, b));
    surface->SetUpperThreshold(std::max(a, b));
    text << "threshold [" << lower << ", " << upper << "]"
         << (options.HasThreshold ? "" : " (default)");
  }
  if (calibrated)
  {
    text << " in calibrated values (NIfTI value = stored * " << slope << " + " << intercept << ")";
  }
  note = text.str();
  return surface;
}

void PrintVolumeSummary(std::FILE* out, const std::string& input, vtkAlgorithm* reader,
  vtkObjectSurface* surface, const std::string& note)
{
  std::fprintf(out, "dig: %s\n", input.c_str());
  if (auto* image = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0)))
  {
    const int* d = image->GetDimensions();
    const double* s = image->GetSpacing();
    const double* o = image->GetOrigin();
    std::fprintf(out, "  volume %d x %d x %d points, spacing %g x %g x %g, origin (%g, %g, %g)\n",
      d[0], d[1], d[2], s[0], s[1], s[2], o[0], o[1], o[2]);
  }
  std::fprintf(out, "  object: %s\n", note.c_str());
  vtkTable* table = surface->GetTopology();
  if (table && table->GetNumberOfRows() > 0 && table->GetColumnByName("Resampling"))
  {
    std::fprintf(out, "  %s\n", table->GetValueByName(0, "Resampling").ToString().c_str());
  }
}

} // namespace digvolume
