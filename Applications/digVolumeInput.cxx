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
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNrrdReader.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkTable.h>
#include <vtkXMLImageDataReader.h>

#include <zlib.h>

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
#include <vector>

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

/// Where a volume's voxels are stored: the file and the byte their data start at (-1 when
/// that is not judged here: a list of files, a header that says the data end the file, a type
/// not checked). Compressed data (zlib or gzip) start there too; inflated, they hold
/// InflatedSkip bytes before the voxels (NIfTI's vox_offset), and CompressedBytes of them are
/// read when that is >= 0 (MetaImage's CompressedDataSize).
struct StoredData
{
  std::string File;
  double Offset = -1.0;
  bool Compressed = false;
  double InflatedSkip = 0.0;
  double CompressedBytes = -1.0;
};

/// A file named by a header, relative to the header's folder.
std::string BesideHeader(const std::string& header, const std::string& name)
{
  const std::filesystem::path named(name);
  return named.is_absolute() ? name
                             : (std::filesystem::path(header).parent_path() / named).string();
}

/// NIfTI-1: a 348-byte header, the data at vox_offset (a float at byte 108, at least 352);
/// NIfTI-2: a 540-byte header (its vox_offset is not read here: 540 is the lower bound).
double NIfTIDataOffset(const std::string& head)
{
  if (head.size() < 112)
  {
    return -1.0;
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
    return 540.0;
  }
  if (size != 348)
  {
    return -1.0;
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
  return std::isfinite(offset) ? std::max(352.0, double(offset)) : 352.0;
}

/// The voxels of `path`, whose first bytes are `head`, read by `reader` (its information pass
/// done).
StoredData StoredDataOf(const std::string& path, const std::string& head, vtkAlgorithm* reader)
{
  const std::string name = Lower(path);
  if (EndsWith(name, ".mha") || EndsWith(name, ".mhd"))
  {
    const bool compressed = HeaderField(head, "compresseddata", "=") == "true";
    const std::string dataFile = HeaderField(head, "elementdatafile", "=", true);
    double compressedBytes = -1.0; // CheckGridFields has checked it is a whole number
    if (compressed && !ReadNumber(HeaderField(head, "compresseddatasize", "="), compressedBytes))
    {
      compressedBytes = -1.0;
    }
    if (Lower(dataFile) == "local")
    {
      // The data follow the line "ElementDataFile = LOCAL", the header's last.
      const std::size_t line = Lower(head).find("elementdatafile");
      const std::size_t end = head.find('\n', line);
      return end == std::string::npos
        ? StoredData()
        : StoredData{ path, double(end + 1), compressed, 0.0, compressedBytes };
    }
    // One data file (not a LIST or a pattern), after HeaderSize bytes (-1: the data end it).
    const std::string skip = HeaderField(head, "headersize", "=");
    double offset = 0.0;
    if (dataFile.empty() || Lower(dataFile).find("list") == 0 ||
      dataFile.find('%') != std::string::npos || (!skip.empty() && !ReadNumber(skip, offset)) ||
      offset < 0.0)
    {
      return StoredData();
    }
    return StoredData{ BesideHeader(path, dataFile), offset, compressed, 0.0, compressedBytes };
  }
  if (EndsWith(name, ".nrrd") || EndsWith(name, ".nhdr"))
  {
    const std::string encoding = HeaderField(head, "encoding", ":");
    const bool compressed = encoding == "gzip" || encoding == "gz";
    if (encoding != "raw" && !compressed)
    {
      return StoredData();
    }
    // "byte skip" counts raw bytes in the file, compressed ones in the inflated data; -1 (the
    // data end the file) is not judged.
    const std::string skipField = HeaderField(head, "byte skip", ":");
    double skip = 0.0;
    if (!skipField.empty() && (!ReadNumber(skipField, skip) || skip < 0.0))
    {
      return StoredData();
    }
    std::string dataFile = HeaderField(head, "data file", ":", true);
    if (dataFile.empty())
    {
      dataFile = HeaderField(head, "datafile", ":", true);
    }
    if (!dataFile.empty())
    {
      // A detached file (a LIST or a pattern is not judged).
      if (Lower(dataFile).find("list") == 0 || dataFile.find('%') != std::string::npos)
      {
        return StoredData();
      }
      const std::string file = BesideHeader(path, dataFile);
      return compressed ? StoredData{ file, 0.0, true, skip } : StoredData{ file, skip, false };
    }
    // Inline data follow the first empty line.
    const std::size_t blank = head.find("\n\n"), blankCR = head.find("\r\n\r\n");
    double start = -1.0;
    if (blank != std::string::npos && (blankCR == std::string::npos || blank < blankCR))
    {
      start = double(blank + 2);
    }
    else if (blankCR != std::string::npos)
    {
      start = double(blankCR + 4);
    }
    return start < 0.0 ? StoredData() : StoredData{ path, start, compressed, 0.0 };
  }
  if (EndsWith(name, ".nii"))
  {
    return StoredData{ path, NIfTIDataOffset(head), false, 0.0 };
  }
  if (EndsWith(name, ".nii.gz"))
  {
    // The whole file is one gzip stream; its header is read through the reader.
    auto* nifti = vtkNIFTIImageReader::SafeDownCast(reader);
    vtkNIFTIImageHeader* header = nifti ? nifti->GetNIFTIHeader() : nullptr;
    if (!header)
    {
      return StoredData();
    }
    const double minimum = std::string(header->GetMagic()).rfind("n+2", 0) == 0 ? 540.0 : 352.0;
    return StoredData{ path, 0.0, true, std::max(minimum, double(header->GetVoxOffset())) };
  }
  return StoredData();
}

/// What inflating a compressed stream gave.
struct Inflated
{
  double Bytes = 0.0; ///< inflated bytes
  bool Ended = false; ///< every member ended, its checksum and length checked by zlib
  std::string Error;  ///< not a stream, or corrupt (zlib's reason)
};

/// Inflates the zlib or gzip stream of `file` from byte `offset` on (at most `limit` compressed
/// bytes when >= 0: MetaImage's CompressedDataSize, which is what VTK's reader reads), to its end,
/// every gzip member of it, so that zlib checks each member's checksum: a stream changed by a
/// flipped byte can still inflate to the right length. Stops once it holds more than twice
/// `wanted` (data far beyond the grid are not read by VTK's readers either).
Inflated InflateStream(const std::string& file, double offset, double limit, double wanted)
{
  Inflated result;
  std::ifstream in(file, std::ios::binary);
  in.seekg(std::streamoff(offset));
  if (!in)
  {
    result.Error = "cannot be read from byte " + std::to_string(std::uint64_t(offset));
    return result;
  }
  z_stream stream{};
  if (inflateInit2(&stream, 15 + 32) != Z_OK) // 32: a zlib or a gzip header
  {
    result.Error = "cannot be inflated (zlib failed to start)";
    return result;
  }
  std::vector<unsigned char> input(1 << 18), output(1 << 18);
  double remaining = limit >= 0.0 ? limit : std::numeric_limits<double>::infinity();
  // The next compressed bytes, within the limit, when zlib has used all it was given.
  auto refill = [&]() {
    if (stream.avail_in == 0 && remaining > 0.0)
    {
      in.read(reinterpret_cast<char*>(input.data()),
        std::streamsize(std::min(double(input.size()), remaining)));
      stream.next_in = input.data();
      stream.avail_in = uInt(in.gcount());
      remaining -= double(in.gcount());
    }
  };
  for (;;)
  {
    refill();
    if (stream.avail_in == 0)
    {
      break; // the data end before the stream does
    }
    stream.next_out = output.data();
    stream.avail_out = uInt(output.size());
    const int status = inflate(&stream, Z_NO_FLUSH);
    result.Bytes += double(output.size() - stream.avail_out);
    if (status == Z_STREAM_END)
    {
      // gzip files may hold several members, read one after the other.
      refill();
      const bool another =
        stream.avail_in >= 2 && stream.next_in[0] == 0x1f && stream.next_in[1] == 0x8b;
      if (!another || inflateReset(&stream) != Z_OK)
      {
        result.Ended = true;
        break;
      }
    }
    else if (status != Z_OK && status != Z_BUF_ERROR)
    {
      result.Error = std::string("holds no valid compressed stream (zlib: ") +
        (stream.msg ? stream.msg : "error " + std::to_string(status)) + ")";
      break;
    }
    if (result.Bytes > 2.0 * wanted + double(output.size()))
    {
      result.Ended = true; // far beyond the grid: not read
      break;
    }
  }
  inflateEnd(&stream);
  return result;
}

/// The grid and the point arrays a reader's information pass declares.
struct DeclaredVolume
{
  std::string Grid;     ///< "nx x ny x nz"
  std::string TypeName; ///< the arrays' components and types, for messages
  double Bytes = 0.0;   ///< the point arrays' bytes, as the reader allocates them
  std::string Error;    ///< why the declaration cannot be read (then nothing else is set)
  /// "the 4 x 4 x 4 points (1 x unsigned char per point)"
  std::string Points() const
  {
    return "the " + this->Grid + " points (" + this->TypeName + " per point)";
  }
};

/// What `info` (a reader's output information) declares; Error set for an axis without points
/// or an array without components. Every point array counts; the active scalars alone, one byte
/// per point at the least, when the reader announces no arrays.
DeclaredVolume DeclaredVolumeOf(vtkInformation* info)
{
  DeclaredVolume declared;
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
  declared.Grid = grid.str();
  if (empty) // VTK's readers abort on negative sizes (an allocation of a negative count)
  {
    declared.Error =
      "its header declares a grid of " + declared.Grid + " points, with no point on an axis";
    return declared;
  }
  double bytesPerPoint = 0.0;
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
        declared.Error = "its header declares " + std::to_string(components) +
          " values per point (a size of 0 or less)";
        return declared;
      }
      bytesPerPoint += double(vtkDataArray::GetDataTypeSize(type)) * components;
      declared.TypeName += (declared.TypeName.empty() ? "" : ", ") + std::to_string(components) +
        " x " + vtkImageScalarTypeNameMacro(type);
    }
  }
  if (bytesPerPoint == 0.0)
  {
    bytesPerPoint = 1.0;
    declared.TypeName = "at least 1 byte";
  }
  declared.Bytes = points * bytesPerPoint;
  return declared;
}

/// The header fields that give a MetaImage's or a NRRD's grid and type, which VTK's readers take
/// as they come: a wrong NDims, DimSize or ElementType gives a 1 x 1 x 1 image of zeros, a NRRD
/// with fewer sizes than dimensions reads its data as another grid, and a compressed MetaImage
/// without CompressedDataSize inflates into an image of whatever the memory held. Empty when
/// they are whole, else why not.
std::string CheckGridFields(const std::string& path, const std::string& head)
{
  // Whitespace-separated whole numbers from 1 to 2^31 - 1 (VTK's extents are ints), in
  // digits ("1e1" is read as 1 by VTK's MetaImage reader); false for anything else.
  auto sizes = [](const std::string& text, std::size_t& count, double largest = 2147483647.0) {
    std::istringstream tokens(text);
    count = 0;
    for (std::string token; tokens >> token; ++count)
    {
      double value;
      if (token.find_first_not_of("0123456789") != std::string::npos || token.size() > 19 ||
        !ReadNumber(token, value) || value < 1.0 || value > largest)
      {
        return false;
      }
    }
    return true;
  };
  std::size_t one = 0, count = 0;
  if (TypeOf(path) == VolumeType::MetaImage)
  {
    const std::string dims = HeaderField(head, "ndims", "=", true);
    const std::string dimSize = HeaderField(head, "dimsize", "=", true);
    const std::string type = HeaderField(head, "elementtype", "=", true);
    if (dims.empty())
    {
      return "its header has no NDims line (is it a MetaImage?)";
    }
    if (!sizes(dims, one) || one != 1 || std::stod(dims) > 3.0)
    {
      // (VTK 9.2's MetaImage reader frees invalid pointers on 5 dimensions or more.)
      return "its NDims ('" + dims +
        "') is not 1, 2 or 3, the dimensions VTK's MetaImage "
        "reader reads";
    }
    if (!sizes(dimSize, count) || count != std::size_t(std::stod(dims)))
    {
      return "its DimSize ('" + dimSize + "') is not " + dims + " sizes from 1 to 2147483647";
    }
    static const char* const types[] = { "met_char", "met_uchar", "met_short", "met_ushort",
      "met_int", "met_uint", "met_long", "met_ulong", "met_long_long", "met_ulong_long",
      "met_float", "met_double" };
    std::string base = Lower(type);
    if (EndsWith(base, "_array"))
    {
      base.resize(base.size() - 6);
    }
    if (std::find(std::begin(types), std::end(types), base) == std::end(types))
    {
      return "its ElementType ('" + type + "') is not one VTK's MetaImage reader reads";
    }
    const std::string compressedSize = HeaderField(head, "compresseddatasize", "=", true);
    if (HeaderField(head, "compresseddata", "=") == "true")
    {
      if (compressedSize.empty() && Lower(HeaderField(head, "elementdatafile", "=")) == "local")
      {
        return "its data are compressed, and without CompressedDataSize in its header VTK's "
               "MetaImage reader cannot inflate them";
      }
      if (!compressedSize.empty() && (!sizes(compressedSize, one, 9.0e18) || one != 1))
      {
        return "its CompressedDataSize ('" + compressedSize + "') is no number of bytes";
      }
      if (HeaderField(head, "headersize", "=") == "-1")
      {
        // (VTK's reader then inflates from the wrong byte: an image of whatever it gives.)
        return "its HeaderSize -1 (the data end the file) cannot place compressed data";
      }
    }
  }
  else if (TypeOf(path) == VolumeType::Nrrd)
  {
    const std::string dimension = HeaderField(head, "dimension", ":", true);
    const std::string declared = HeaderField(head, "sizes", ":", true);
    if (!sizes(dimension, one) || one != 1)
    {
      return "its dimension ('" + dimension + "') is no number of dimensions";
    }
    if (!sizes(declared, count) || count != std::size_t(std::stod(dimension)))
    {
      return "its sizes ('" + declared + "') are not " + dimension + " sizes from 1 to 2147483647";
    }
  }
  return std::string();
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
  const std::string head = FileHead(path);
  const std::string fields = CheckGridFields(path, head);
  if (!fields.empty())
  {
    return fields;
  }
  vtkInformation* info = reader->GetOutputInformation(0);
  if (!info || !info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return std::string(); // the reading reports what is wrong
  }
  const DeclaredVolume declared = DeclaredVolumeOf(info);
  if (!declared.Error.empty())
  {
    return declared.Error;
  }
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
  if (declared.Bytes > memoryLimitMiB * 1024.0 * 1024.0)
  {
    std::ostringstream error;
    error << "its header declares " << declared.Grid << " points (" << declared.TypeName
          << " per point), " << dig::FormatBytes(declared.Bytes)
          << " to read, more than --memory-limit ("
          << dig::FormatBytes(memoryLimitMiB * 1024.0 * 1024.0) << ")";
    return error.str();
  }
  const StoredData data = StoredDataOf(path, head, reader);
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
    if (data.CompressedBytes >= 0.0 && data.Offset + data.CompressedBytes > fileBytes)
    {
      error << which << " is truncated: its CompressedDataSize, "
            << std::uint64_t(data.CompressedBytes) << " bytes from byte "
            << std::uint64_t(data.Offset) << " on, passes its end at byte "
            << std::uint64_t(fileBytes);
      return error.str();
    }
    // Compressed data may be shorter than the voxels: CheckCompressedVolumeData inflates them.
    if (!data.Compressed && fileBytes < data.Offset + declared.Bytes)
    {
      error << which << " is truncated: " << declared.Points() << " take "
            << std::uint64_t(declared.Bytes) << " bytes from byte " << std::uint64_t(data.Offset)
            << " on, and it ends at byte " << std::uint64_t(fileBytes);
      return error.str();
    }
  }
  return std::string();
}

std::string CheckCompressedVolumeData(const std::string& path, vtkAlgorithm* reader)
{
  reader->UpdateInformation();
  vtkInformation* info = reader->GetOutputInformation(0);
  if (!info || !info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return std::string();
  }
  const DeclaredVolume declared = DeclaredVolumeOf(info);
  const StoredData data = StoredDataOf(path, FileHead(path), reader);
  if (!declared.Error.empty() || data.Offset < 0.0 || !data.Compressed)
  {
    return std::string();
  }
  const double wanted = data.InflatedSkip + declared.Bytes;
  const std::string which = data.File == path ? "the file" : "its data file " + data.File;
  std::ostringstream error;
  const Inflated inflated = InflateStream(data.File, data.Offset, data.CompressedBytes, wanted);
  if (!inflated.Error.empty())
  {
    error << which << "'s compressed data, from byte " << std::uint64_t(data.Offset) << " on, "
          << inflated.Error;
    return error.str();
  }
  if (inflated.Bytes < wanted)
  {
    error << which << " is truncated: " << declared.Points() << " take "
          << std::uint64_t(declared.Bytes) << " bytes";
    if (data.InflatedSkip > 0.0)
    {
      error << " after " << std::uint64_t(data.InflatedSkip) << " bytes of header";
    }
    error << ", and its compressed data";
    if (data.CompressedBytes >= 0.0)
    {
      error << " (the " << std::uint64_t(data.CompressedBytes) << " bytes of CompressedDataSize)";
    }
    error << " hold " << std::uint64_t(std::max(0.0, inflated.Bytes - data.InflatedSkip))
          << " of them";
    return error.str();
  }
  if (!inflated.Ended)
  {
    error << which << " is truncated: its compressed data end before their stream's checksum";
    return error.str();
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
