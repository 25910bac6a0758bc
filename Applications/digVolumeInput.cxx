// SPDX-License-Identifier: BSD-3-Clause
#include "digVolumeInput.h"

#include "digMemory.h"

#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDataSetAttributes.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMetaImageReader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNrrdReader.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTable.h>
#include <vtkXMLImageDataReader.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>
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

namespace
{
/// The first 64 KiB of the file: room for any header.
std::string FileHead(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  file.read(&head[0], std::streamsize(head.size()));
  head.resize(std::size_t(file.gcount()));
  return head;
}

/// The value of the header line `field` (its name compared in lower case, up to the first of
/// `separators`), in lower case unless `keepCase` (a file name); empty when there is none.
std::string HeaderField(
  const std::string& head, const std::string& field, const char* separators, bool keepCase = false)
{
  std::istringstream lines(head);
  for (std::string line; std::getline(lines, line);)
  {
    const std::size_t separator = line.find_first_of(separators);
    if (separator == std::string::npos)
    {
      continue;
    }
    std::string name = Lower(line.substr(0, separator));
    name.erase(name.find_last_not_of(" \t") + 1);
    if (name == field)
    {
      std::string value = line.substr(separator + 1);
      value = keepCase ? value : Lower(value);
      value.erase(0, value.find_first_not_of(" \t:="));
      value.erase(value.find_last_not_of(" \t\r") + 1);
      return value;
    }
  }
  return std::string();
}

/// Where a volume's voxels are, when they are stored uncompressed: the file and the byte they
/// start at. Offset -1 when that is not judged here (compressed data, a list of files, a header
/// that says the data end the file, a type not checked).
struct RawData
{
  std::string File;
  double Offset = -1.0;
};

/// A file named by a header, relative to the header's folder.
std::string BesideHeader(const std::string& header, const std::string& name)
{
  const std::filesystem::path named(name);
  return named.is_absolute() ? name
                             : (std::filesystem::path(header).parent_path() / named).string();
}

RawData RawDataOf(const std::string& path, const std::string& head)
{
  const std::string name = Lower(path);
  if (EndsWith(name, ".mha") || EndsWith(name, ".mhd"))
  {
    if (HeaderField(head, "compresseddata", "=") == "true")
    {
      return RawData();
    }
    const std::string dataFile = HeaderField(head, "elementdatafile", "=", true);
    if (Lower(dataFile) == "local")
    {
      // The data follow the line "ElementDataFile = LOCAL", the header's last.
      const std::size_t line = Lower(head).find("elementdatafile");
      const std::size_t end = head.find('\n', line);
      return end == std::string::npos ? RawData() : RawData{ path, double(end + 1) };
    }
    // One data file (not a LIST or a pattern), after HeaderSize bytes (-1: the data end it).
    const std::string skip = HeaderField(head, "headersize", "=");
    double offset = 0.0;
    if (dataFile.empty() || Lower(dataFile).find("list") == 0 ||
      dataFile.find('%') != std::string::npos || (!skip.empty() && !ReadNumber(skip, offset)) ||
      offset < 0.0)
    {
      return RawData();
    }
    return RawData{ BesideHeader(path, dataFile), offset };
  }
  if (EndsWith(name, ".nrrd") || EndsWith(name, ".nhdr"))
  {
    if (HeaderField(head, "encoding", ":") != "raw")
    {
      return RawData();
    }
    std::string dataFile = HeaderField(head, "data file", ":", true);
    if (dataFile.empty())
    {
      dataFile = HeaderField(head, "datafile", ":", true);
    }
    if (!dataFile.empty())
    {
      // A detached file, after "byte skip" bytes (-1: the data end it; a LIST is not judged).
      const std::string skip = HeaderField(head, "byte skip", ":");
      double offset = 0.0;
      if (Lower(dataFile).find("list") == 0 || dataFile.find('%') != std::string::npos ||
        (!skip.empty() && !ReadNumber(skip, offset)) || offset < 0.0)
      {
        return RawData();
      }
      return RawData{ BesideHeader(path, dataFile), offset };
    }
    // Inline data follow the first empty line.
    const std::size_t blank = head.find("\n\n"), blankCR = head.find("\r\n\r\n");
    if (blank != std::string::npos && (blankCR == std::string::npos || blank < blankCR))
    {
      return RawData{ path, double(blank + 2) };
    }
    return blankCR == std::string::npos ? RawData() : RawData{ path, double(blankCR + 4) };
  }
  if (EndsWith(name, ".nii"))
  {
    // NIfTI-1: a 348-byte header, the data at vox_offset (a float at byte 108, at least 352);
    // NIfTI-2: a 540-byte header (its vox_offset is not read here: 540 is the lower bound).
    if (head.size() < 112)
    {
      return RawData();
    }
    std::int32_t size;
    std::memcpy(&size, head.data(), 4);
    const bool swapped = size != 348 && size != 540;
    auto swap4 = [](const char* bytes) {
      char reversed[4] = { bytes[3], bytes[2], bytes[1], bytes[0] };
      std::uint32_t v;
      std::memcpy(&v, reversed, 4);
      return v;
    };
    if (swapped)
    {
      const std::uint32_t v = swap4(head.data());
      std::memcpy(&size, &v, 4);
    }
    if (size == 540)
    {
      return RawData{ path, 540.0 };
    }
    if (size != 348)
    {
      return RawData();
    }
    float offset;
    if (swapped)
    {
      const std::uint32_t v = swap4(head.data() + 108);
      std::memcpy(&offset, &v, 4);
    }
    else
    {
      std::memcpy(&offset, head.data() + 108, 4);
    }
    return RawData{ path, std::isfinite(offset) ? std::max(352.0, double(offset)) : 352.0 };
  }
  return RawData();
}
} // namespace

std::string CheckVolumeBeforeReading(
  const std::string& path, vtkAlgorithm* reader, double memoryLimitMiB)
{
  try
  {
    // VTK's NRRD reader throws std::length_error on negative sizes in its information pass.
    reader->UpdateInformation();
  }
  catch (const std::exception& failure)
  {
    return std::string("VTK's reader failed on its header (") + failure.what() + ")";
  }
  vtkInformation* info = reader->GetOutputInformation(0);
  if (!info || !info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return std::string(); // the reading reports what is wrong
  }
  int extent[6];
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent);
  double points = 1.0;
  std::ostringstream grid;
  bool empty = false;
  for (int a = 0; a < 3; ++a)
  {
    const double size = double(extent[2 * a + 1]) - double(extent[2 * a]) + 1.0;
    empty = empty || size < 1.0;
    points *= std::max(0.0, size);
    grid << (a > 0 ? " x " : "") << size;
  }
  if (empty) // VTK's readers abort on negative sizes (an allocation of a negative count)
  {
    return "its header declares a grid of " + grid.str() + " points, with no point on an axis";
  }
  const std::string head = FileHead(path);
  if (TypeOf(path) == VolumeType::Nrrd)
  {
    // VTK 9.2's NRRD reader takes ASCII values for their characters' bytes ('0' is 48).
    const std::string encoding = HeaderField(head, "encoding", ":");
    if (encoding != "raw" && encoding != "gzip" && encoding != "gz")
    {
      return "its encoding '" + encoding +
        "' is not read correctly by VTK's NRRD reader (raw and gzip are): convert it";
    }
  }
  if (auto* nifti = vtkNIFTIImageReader::SafeDownCast(reader))
  {
    if (!std::isfinite(nifti->GetRescaleSlope()) || !std::isfinite(nifti->GetRescaleIntercept()))
    {
      std::ostringstream error;
      error << "its calibration (scl_slope " << nifti->GetRescaleSlope() << ", scl_inter "
            << nifti->GetRescaleIntercept() << ") is not finite: no value can be selected";
      return error.str();
    }
  }
  // Every point array the header declares, as the reader allocates them; the active scalars
  // alone when the reader announces no arrays (one byte per point at the least).
  double bytesPerPoint = 0.0;
  std::string typeName;
  if (vtkInformationVector* arrays = info->Get(vtkDataObject::POINT_DATA_VECTOR()))
  {
    for (int i = 0; i < arrays->GetNumberOfInformationObjects(); ++i)
    {
      vtkInformation* array = arrays->GetInformationObject(i);
      const int type = array->Has(vtkDataObject::FIELD_ARRAY_TYPE())
        ? array->Get(vtkDataObject::FIELD_ARRAY_TYPE())
        : VTK_UNSIGNED_CHAR;
      const int components = array->Has(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS())
        ? array->Get(vtkDataObject::FIELD_NUMBER_OF_COMPONENTS())
        : 1;
      if (components < 1) // VTK's NRRD reader takes a first size of 0 as 0 components
      {
        return "its header declares " + std::to_string(components) +
          " values per point (a size of 0 or less)";
      }
      bytesPerPoint += double(vtkDataArray::GetDataTypeSize(type)) * components;
      typeName += (typeName.empty() ? "" : ", ") + std::to_string(components) + " x " +
        vtkImageScalarTypeNameMacro(type);
    }
  }
  if (bytesPerPoint == 0.0)
  {
    bytesPerPoint = 1.0;
    typeName = "at least 1 byte";
  }
  const double bytes = points * bytesPerPoint;
  if (bytes > memoryLimitMiB * 1024.0 * 1024.0)
  {
    std::ostringstream error;
    error << "its header declares " << grid.str() << " points (" << typeName << " per point), "
          << dig::FormatBytes(bytes) << " to read, more than --memory-limit ("
          << dig::FormatBytes(memoryLimitMiB * 1024.0 * 1024.0) << ")";
    return error.str();
  }
  const RawData data = RawDataOf(path, head);
  if (data.Offset >= 0.0)
  {
    std::error_code failed;
    const double fileBytes = double(std::filesystem::file_size(data.File, failed));
    const std::string which = data.File == path ? "the file" : "its data file " + data.File;
    std::ostringstream error;
    if (failed)
    {
      error << which << " cannot be read (" << failed.message() << ")";
      return error.str();
    }
    if (fileBytes < data.Offset + bytes)
    {
      error << which << " is truncated: the " << grid.str() << " points (" << typeName
            << " per point) take " << std::uint64_t(bytes) << " bytes from byte "
            << std::uint64_t(data.Offset) << " on, and it ends at byte "
            << std::uint64_t(fileBytes);
      return error.str();
    }
  }
  return std::string();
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
