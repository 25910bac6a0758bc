// SPDX-License-Identifier: BSD-3-Clause
// dig's volume input (Applications/digVolumeInput.h): the file types and VTK's reader for each
// (.vti, .mha, .mhd, .nrrd, .nii, .nii.gz, written here with VTK's writers or, for NRRD, by
// hand), the volume options, and the ObjectSurface stage built from them: the same voxels and
// the same table from every format, NIfTI's calibration applied to the selection.
#include "digTestErrors.h"
#include "digTestVolumes.h"
#include "digVolumeInput.h"

#include <vtkImageData.h>
#include <vtkMetaImageWriter.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkTable.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLImageDataWriter.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace
{

TEST(VolumeInput, FileTypes)
{
  for (const char* name : { "a.vti", "a.mha", "a.mhd", "a.nrrd", "a.nhdr", "a.nii", "a.nii.gz",
         "A.NII.GZ", "dir.x/b.MHA" })
  {
    EXPECT_TRUE(digvolume::IsVolumeFile(name)) << name;
    EXPECT_NE(digvolume::MakeVolumeReader(name), nullptr) << name;
  }
  for (const char* name : { "a.vtp", "a.stl", "a.gz", "a.nii.bz2", "vti", "a.img" })
  {
    EXPECT_FALSE(digvolume::IsVolumeFile(name)) << name;
    EXPECT_EQ(digvolume::MakeVolumeReader(name), nullptr) << name;
  }
}

TEST(VolumeInput, Options)
{
  digvolume::VolumeOptions options;
  std::string error;
  EXPECT_TRUE(digvolume::IsVolumeOption("--threshold"));
  EXPECT_TRUE(digvolume::IsVolumeOption("--array"));
  EXPECT_FALSE(digvolume::IsVolumeOption("--tau"));
  EXPECT_TRUE(digvolume::ParseVolumeOption("--threshold", "-1000,400.5", options, error));
  EXPECT_TRUE(options.HasThreshold);
  EXPECT_EQ(options.Lower, -1000.0);
  EXPECT_EQ(options.Upper, 400.5);
  EXPECT_FALSE(digvolume::ParseVolumeOption("--label", "3", options, error));
  EXPECT_NE(error.find("not both"), std::string::npos);
  for (const char* bad : { "5", "1,", ",2", "a,b", "3,2", "1,2,3", "1, 2", "nan,1" })
  {
    digvolume::VolumeOptions fresh;
    EXPECT_FALSE(digvolume::ParseVolumeOption("--threshold", bad, fresh, error)) << bad;
    EXPECT_FALSE(fresh.HasThreshold);
  }
  digvolume::VolumeOptions label;
  EXPECT_TRUE(digvolume::ParseVolumeOption("--label", "2", label, error));
  EXPECT_TRUE(label.HasLabel);
  EXPECT_EQ(label.Label, 2.0);
  EXPECT_FALSE(digvolume::ParseVolumeOption("--label", "two", label, error));
  EXPECT_FALSE(digvolume::ParseVolumeOption("--target-spacing", "0", label, error));
  EXPECT_FALSE(digvolume::ParseVolumeOption("--target-spacing", "-1", label, error));
  EXPECT_TRUE(digvolume::ParseVolumeOption("--target-spacing", "0.5", label, error));
  EXPECT_EQ(label.TargetSpacing, 0.5);
  EXPECT_FALSE(digvolume::ParseVolumeOption("--array", "", label, error));
  EXPECT_TRUE(digvolume::ParseVolumeOption("--array", "Labels", label, error));
  EXPECT_EQ(label.Array, "Labels");
}

/// A folder of this test's own, removed at the end.
struct Folder
{
  std::filesystem::path Path =
    std::filesystem::temp_directory_path() / ("dig-volume-input-" + std::to_string(getpid()));
  Folder() { std::filesystem::create_directories(this->Path); }
  ~Folder() { std::filesystem::remove_all(this->Path); }
  std::string File(const std::string& name) const { return (this->Path / name).string(); }
};

/// A MetaImage file (.mha, or .mhd with its .raw) of the image, zlib-compressed or not.
void WriteMetaImage(vtkImageData* image, const std::string& path, bool compressed = true)
{
  vtkNew<vtkMetaImageWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(path.c_str());
  writer->SetCompression(compressed);
  writer->Write();
}

/// A NRRD file (raw encoding, one file) of the image's uint8 point scalars.
void WriteNrrd(vtkImageData* image, const std::string& path)
{
  std::ofstream out(path, std::ios::binary);
  const int* d = image->GetDimensions();
  const double* s = image->GetSpacing();
  const double* o = image->GetOrigin();
  out << "NRRD0004\ntype: unsigned char\ndimension: 3\nspace dimension: 3\n"
      << "sizes: " << d[0] << " " << d[1] << " " << d[2] << "\n"
      << "space directions: (" << s[0] << ",0,0) (0," << s[1] << ",0) (0,0," << s[2] << ")\n"
      << "space origin: (" << o[0] << "," << o[1] << "," << o[2] << ")\n"
      << "encoding: raw\n\n";
  auto* values = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  out.write(reinterpret_cast<const char*>(values->GetPointer(0)), values->GetNumberOfValues());
}

bool SameValues(vtkImageData* a, vtkImageData* b)
{
  vtkDataArray* va = a->GetPointData()->GetScalars();
  vtkDataArray* vb = b->GetPointData()->GetScalars();
  if (!va || !vb || va->GetNumberOfTuples() != vb->GetNumberOfTuples())
  {
    return false;
  }
  for (vtkIdType i = 0; i < va->GetNumberOfTuples(); ++i)
  {
    if (va->GetTuple1(i) != vb->GetTuple1(i))
    {
      return false;
    }
  }
  return true;
}

long long Value(vtkTable* table, const char* column)
{
  return table->GetValueByName(0, column).ToLongLong();
}

TEST(VolumeInput, EveryFormatGivesTheSameObject)
{
  const Folder folder;
  const digtest::LabelVolume torus = digtest::SolidTorus(7.0, 3.0);
  auto image = digtest::ToImage(torus, { { 0.62, 0.62, 1.33 } }, { { 1.1, -2.3, 0.4 } });
  {
    vtkNew<vtkXMLImageDataWriter> writer;
    writer->SetInputData(image);
    writer->SetDataModeToBinary();
    writer->SetFileName(folder.File("torus.vti").c_str());
    ASSERT_EQ(writer->Write(), 1);
  }
  for (const char* name : { "torus.mhd", "torus.mha" })
  {
    WriteMetaImage(image, folder.File(name));
  }
  for (const char* name : { "torus.nii", "torus.nii.gz" })
  {
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName(folder.File(name).c_str());
    writer->Write();
  }
  WriteNrrd(image, folder.File("torus.nrrd"));

  // The reference: ObjectSurface on the image in memory.
  vtkNew<vtkObjectSurface> reference;
  reference->SetInputData(image);
  reference->SetSelectionModeToLabel();
  reference->Update();
  ASSERT_EQ(Value(reference->GetTopology(), "Genus"), 1);

  for (const char* name :
    { "torus.vti", "torus.mhd", "torus.mha", "torus.nrrd", "torus.nii", "torus.nii.gz" })
  {
    SCOPED_TRACE(name);
    const std::string path = folder.File(name);
    ASSERT_TRUE(std::filesystem::exists(path));
    auto reader = digvolume::MakeVolumeReader(path);
    ASSERT_NE(reader, nullptr);
    vtkNew<digtest::MessageCapture> messages;
    messages->Watch(reader);
    reader->Update();
    EXPECT_TRUE(messages->Errors.empty()) << messages->Errors;
    auto* read = vtkImageData::SafeDownCast(reader->GetOutputDataObject(0));
    ASSERT_NE(read, nullptr);
    EXPECT_EQ(read->GetNumberOfPoints(), image->GetNumberOfPoints());
    EXPECT_TRUE(SameValues(read, image));
    const bool nifti = std::string(name).find(".nii") != std::string::npos;
    for (int a = 0; a < 3; ++a)
    {
      EXPECT_NEAR(read->GetSpacing()[a], image->GetSpacing()[a], 1e-6);
      // VTK's NIfTI reader puts the position into the qform matrix, not the origin.
      EXPECT_NEAR(read->GetOrigin()[a], nifti ? 0.0 : image->GetOrigin()[a], 1e-6);
    }
    digvolume::VolumeOptions options;
    std::string error, note;
    ASSERT_TRUE(digvolume::ParseVolumeOption("--label", "1", options, error));
    auto surface = digvolume::MakeObjectSurface(reader, options, true, note);
    messages->Watch(surface);
    surface->Update();
    EXPECT_TRUE(messages->Errors.empty()) << messages->Errors;
    vtkTable* table = surface->GetTopology();
    ASSERT_EQ(table->GetNumberOfRows(), 1);
    for (const char* column : { "NumberOfVoxels", "EulerCharacteristic", "B0", "B1", "B2", "Genus",
           "IsSeparating", "SolidVoxels", "SolidB0", "SolidB1", "SolidB2" })
    {
      EXPECT_EQ(Value(table, column), Value(reference->GetTopology(), column)) << column;
    }
    EXPECT_EQ(note, "label 1");
  }
}

TEST(VolumeInput, NIfTICalibrationAppliesToTheSelection)
{
  const Folder folder;
  const digtest::LabelVolume torus = digtest::SolidTorus(7.0, 3.0);
  auto image = digtest::ToImage(torus, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } });
  vtkNew<vtkNIFTIImageWriter> writer;
  writer->SetInputData(image);
  writer->SetRescaleSlope(2.0);
  writer->SetRescaleIntercept(10.0);
  writer->SetFileName(folder.File("calibrated.nii.gz").c_str());
  writer->Write();
  // Stored 0 and 1 are the calibrated values 10 and 12.
  for (const char* threshold : { "11,13", "0.5,2" })
  {
    SCOPED_TRACE(threshold);
    auto reader = digvolume::MakeVolumeReader(folder.File("calibrated.nii.gz"));
    digvolume::VolumeOptions options;
    std::string error, note;
    ASSERT_TRUE(digvolume::ParseVolumeOption("--threshold", threshold, options, error));
    auto surface = digvolume::MakeObjectSurface(reader, options, true, note);
    surface->Update();
    EXPECT_NE(note.find("calibrated values (NIfTI value = stored * 2 + 10)"), std::string::npos)
      << note;
    EXPECT_EQ(Value(surface->GetTopology(), "SolidVoxels"),
      std::string(threshold) == "11,13" ? (long long)torus.Points(1).size() : 0);
  }
  {
    auto reader = digvolume::MakeVolumeReader(folder.File("calibrated.nii.gz"));
    digvolume::VolumeOptions options;
    std::string error, note;
    ASSERT_TRUE(digvolume::ParseVolumeOption("--label", "12", options, error));
    auto surface = digvolume::MakeObjectSurface(reader, options, false, note);
    surface->Update();
    EXPECT_EQ(Value(surface->GetTopology(), "Genus"), 1);
  }
}

TEST(VolumeInput, ArrayAndDefaults)
{
  const digtest::LabelVolume torus = digtest::SolidTorus(7.0, 3.0);
  auto image = digtest::ToImage(torus, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } }, false, "Mask");
  vtkNew<vtkUnsignedCharArray> empty;
  empty->SetName("Other");
  empty->SetNumberOfValues(image->GetNumberOfPoints());
  empty->Fill(0);
  image->GetPointData()->AddArray(empty);
  vtkNew<vtkXMLImageDataWriter> writer;
  const Folder folder;
  writer->SetInputData(image);
  writer->SetDataModeToBinary();
  writer->SetFileName(folder.File("mask.vti").c_str());
  ASSERT_EQ(writer->Write(), 1);
  for (const char* array : { "", "Mask", "Other" })
  {
    SCOPED_TRACE(array);
    auto reader = digvolume::MakeVolumeReader(folder.File("mask.vti"));
    digvolume::VolumeOptions options; // default selection: values >= 0.5
    std::string error, note;
    if (*array)
    {
      ASSERT_TRUE(digvolume::ParseVolumeOption("--array", array, options, error));
    }
    auto surface = digvolume::MakeObjectSurface(reader, options, false, note);
    surface->Update();
    EXPECT_NE(note.find("(default)"), std::string::npos);
    EXPECT_EQ(Value(surface->GetTopology(), "SolidB1"), std::string(array) == "Other" ? 0 : 1);
  }
}

} // namespace

/// The file's first `bytes` bytes, as `copy`.
void CopyPrefix(const std::string& path, std::uintmax_t bytes, const std::string& copy)
{
  std::filesystem::copy_file(path, copy, std::filesystem::copy_options::overwrite_existing);
  std::filesystem::resize_file(copy, bytes);
}

TEST(VolumeInput, TruncatedOrOversizedVolumesAreRefusedBeforeReading)
{
  // VTK's readers read a truncated .mha, .nrrd or .nii without an error (the values past the
  // end are whatever the memory held: a torus cut in half read as genus 0), and abort the
  // process when the grid their header declares cannot be allocated.
  const Folder folder;
  const digtest::LabelVolume torus = digtest::SolidTorus(7.0, 3.0);
  auto image = digtest::ToImage(torus, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } });
  const double dataBytes = double(image->GetNumberOfPoints()); // unsigned char
  {
    WriteMetaImage(image, folder.File("torus.mha"), false);
    WriteMetaImage(image, folder.File("compressed.mha"));
  }
  {
    vtkNew<vtkNIFTIImageWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName(folder.File("torus.nii").c_str());
    writer->Write();
  }
  WriteNrrd(image, folder.File("torus.nrrd"));
  auto check = [](const std::string& path, double memoryLimitMiB = 4096.0) {
    auto reader = digvolume::MakeVolumeReader(path);
    return digvolume::CheckVolumeBeforeReading(path, reader, memoryLimitMiB);
  };

  for (const char* name : { "torus.mha", "torus.nrrd", "torus.nii" })
  {
    SCOPED_TRACE(name);
    const std::string path = folder.File(name);
    const std::uintmax_t size = std::filesystem::file_size(path);
    ASSERT_GT(double(size), dataBytes);
    EXPECT_EQ(check(path), "");
    // One byte short is refused, and so is the header alone.
    for (const std::uintmax_t kept : { size - 1, size / 2, std::uintmax_t(size - dataBytes) })
    {
      const std::string cut = folder.File("cut-" + std::string(name));
      CopyPrefix(path, kept, cut);
      const std::string error = check(cut);
      EXPECT_NE(error.find("the file is truncated"), std::string::npos) << kept << ": " << error;
      EXPECT_NE(error.find("ends at byte " + std::to_string(kept)), std::string::npos) << error;
    }
    // The memory limit holds the point arrays: refused below their size, read above it.
    const double mebibytes = dataBytes / (1024.0 * 1024.0);
    EXPECT_NE(check(path, 0.99 * mebibytes).find("more than --memory-limit"), std::string::npos);
    EXPECT_EQ(check(path, 1.01 * mebibytes), "");
  }
  // A compressed file may be shorter than its voxels: not refused by its size.
  EXPECT_LT(double(std::filesystem::file_size(folder.File("compressed.mha"))), dataBytes);
  EXPECT_EQ(check(folder.File("compressed.mha")), "");

  // Headers declaring a grid of 10^15 points (30000^3 for NIfTI's 16-bit sizes): refused with
  // the size, never read.
  {
    std::ofstream(folder.File("huge.mha"))
      << "ObjectType = Image\nNDims = 3\nDimSize = 100000 100000 100000\n"
         "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n";
    std::ofstream(folder.File("huge.nrrd"))
      << "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 100000 100000 100000\nencoding: raw\n\n";
    std::ofstream(folder.File("huge.vti"))
      << "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" "
         "byte_order=\"LittleEndian\"><ImageData WholeExtent=\"0 99999 0 99999 0 99999\" "
         "Origin=\"0 0 0\" Spacing=\"1 1 1\"><Piece Extent=\"0 99999 0 99999 0 99999\"><PointData "
         "Scalars=\"s\"><DataArray type=\"UInt8\" Name=\"s\" format=\"ascii\">0 1 "
         "0</DataArray></PointData></Piece></ImageData></VTKFile>\n";
    // The NIfTI-1 header of torus.nii with dim[1..3] (16-bit, at byte 42) set to 30000.
    std::string header(352, '\0');
    std::ifstream(folder.File("torus.nii"), std::ios::binary).read(&header[0], 352);
    const std::int16_t side = 30000;
    for (int a = 0; a < 3; ++a)
    {
      std::memcpy(&header[std::size_t(42 + 2 * a)], &side, 2);
    }
    std::ofstream(folder.File("huge.nii"), std::ios::binary) << header;
  }
  for (const char* name : { "huge.mha", "huge.nrrd", "huge.vti", "huge.nii" })
  {
    const std::string error = check(folder.File(name));
    EXPECT_NE(error.find("points (1 x unsigned char per point)"), std::string::npos)
      << name << ": " << error;
    EXPECT_NE(error.find("TiB to read, more than --memory-limit (4.0 GiB)"), std::string::npos)
      << name << ": " << error;
  }

  // Headers VTK's readers misread: negative and zero sizes (they abort, or read 0 components),
  // sizes that are no numbers or fewer than the dimensions (another grid), an NDims of 0 or an
  // ElementType VTK does not know (a 1 x 1 x 1 image of zeros), compressed MetaImage data
  // without their size (inflated into whatever the memory held), NRRD's ASCII encoding (read as
  // the characters' bytes), a non-finite NIfTI calibration (every selection then picks the
  // background), detached data files missing or short.
  const std::string nrrd = "NRRD0004\ntype: uchar\ndimension: 3\nencoding: raw\n";
  std::ofstream(folder.File("negative.mha"))
    << "ObjectType = Image\nNDims = 3\nDimSize = -40 40 40\nElementType = MET_UCHAR\n"
       "ElementDataFile = LOCAL\n";
  std::ofstream(folder.File("zero.nrrd")) << nrrd << "sizes: 0 4 4\n\n" << std::string(16, '\1');
  std::ofstream(folder.File("letters.nrrd")) << nrrd << "sizes: abc 4 4\n\n";
  std::ofstream(folder.File("two-sizes.nrrd")) << nrrd << "sizes: 16 4\n\n"
                                               << std::string(64, '\1');
  std::ofstream(folder.File("beyond-int.nrrd")) << nrrd << "sizes: 4294967296 1 1\n\n";
  const std::string meta = "ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\n";
  std::ofstream(folder.File("no-dimensions.mha"))
    << "ObjectType = Image\nNDims = 0\nDimSize = 4 4 4\nElementType = MET_UCHAR\n"
       "ElementDataFile = LOCAL\n"
    << std::string(64, '\1');
  std::ofstream(folder.File("five-dimensions.mha")) // VTK's reader aborts dig on it
    << "ObjectType = Image\nNDims = 5\nDimSize = 2 2 2 2 2\nElementType = MET_UCHAR\n"
       "ElementDataFile = LOCAL\n"
    << std::string(32, '\1');
  std::ofstream(folder.File("exponent.mha")) // VTK's reader takes 1e1 for 1
    << "ObjectType = Image\nNDims = 3\nDimSize = 4 1e1 4\nElementType = MET_UCHAR\n"
       "ElementDataFile = LOCAL\n"
    << std::string(160, '\1');
  std::ofstream(folder.File("bad-compressed-size.mha"))
    << meta << "ElementType = MET_UCHAR\nCompressedData = True\nCompressedDataSize = -5\n"
    << "ElementDataFile = LOCAL\n"
    << digtest::StoredGzip(std::string(64, '\1'));
  std::ofstream(folder.File("compressed-at-end.mhd"))
    << meta << "ElementType = MET_UCHAR\nCompressedData = True\nCompressedDataSize = 82\n"
    << "HeaderSize = -1\nElementDataFile = compressed.raw\n";
  std::ofstream(folder.File("compressed.raw")) << digtest::StoredGzip(std::string(64, '\1'));
  std::ofstream(folder.File("two-sizes.mha"))
    << "ObjectType = Image\nNDims = 3\nDimSize = 8 8\nElementType = MET_UCHAR\n"
       "ElementDataFile = LOCAL\n"
    << std::string(64, '\1');
  std::ofstream(folder.File("unknown-type.mha"))
    << meta << "ElementType = MET_FOO\nElementDataFile = LOCAL\n"
    << std::string(64, '\1');
  std::ofstream(folder.File("no-compressed-size.mha"))
    << meta << "ElementType = MET_UCHAR\nCompressedData = True\nElementDataFile = LOCAL\n"
    << digtest::StoredGzip(std::string(64, '\1'));
  std::ofstream(folder.File("empty.mha"));
  std::ofstream(folder.File("ascii.nrrd"))
    << "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: ascii\n\n0 1 0 1 0 1 0 1\n";
  {
    std::string nifti;
    std::ifstream in(folder.File("torus.nii"), std::ios::binary);
    nifti.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    const float infinite = std::numeric_limits<float>::infinity();
    std::memcpy(&nifti[112], &infinite, 4); // scl_slope
    std::ofstream(folder.File("infinite-slope.nii"), std::ios::binary) << nifti;
  }
  std::ofstream(folder.File("missing.mhd"))
    << "ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nElementType = MET_UCHAR\n"
       "ElementDataFile = missing.raw\n";
  std::ofstream(folder.File("short.nhdr")) << nrrd << "sizes: 4 4 4\ndata file: short.raw\n\n";
  std::ofstream(folder.File("short.raw")) << std::string(63, '\1');
  const std::pair<const char*, std::string> misread[] = {
    { "negative.mha", "its DimSize ('-40 40 40') is not 3 sizes from 1 to 2147483647" },
    { "zero.nrrd", "its sizes ('0 4 4') are not 3 sizes from 1 to 2147483647" },
    { "letters.nrrd", "its sizes ('abc 4 4') are not 3 sizes from 1 to 2147483647" },
    { "two-sizes.nrrd", "its sizes ('16 4') are not 3 sizes from 1 to 2147483647" },
    { "beyond-int.nrrd", "its sizes ('4294967296 1 1') are not 3 sizes from 1 to 2147483647" },
    { "no-dimensions.mha",
      "its NDims ('0') is not 1, 2 or 3, the dimensions VTK's MetaImage reader reads" },
    { "five-dimensions.mha",
      "its NDims ('5') is not 1, 2 or 3, the dimensions VTK's MetaImage reader reads" },
    { "exponent.mha", "its DimSize ('4 1e1 4') is not 3 sizes from 1 to 2147483647" },
    { "bad-compressed-size.mha", "its CompressedDataSize ('-5') is no number of bytes" },
    { "compressed-at-end.mhd",
      "its HeaderSize -1 (the data end the file) cannot place compressed data" },
    { "two-sizes.mha", "its DimSize ('8 8') is not 3 sizes from 1 to 2147483647" },
    { "unknown-type.mha", "its ElementType ('MET_FOO') is not one VTK's MetaImage reader reads" },
    { "no-compressed-size.mha",
      "its data are compressed, and without CompressedDataSize in its header VTK's MetaImage "
      "reader cannot inflate them" },
    { "empty.mha", "its header has no NDims line (is it a MetaImage?)" },
    { "ascii.nrrd", "its encoding 'ascii' is not read correctly by VTK's NRRD reader" },
    { "infinite-slope.nii", "its calibration (scl_slope inf, scl_inter 0) is not finite" },
    { "missing.mhd", "its data file " + folder.File("missing.raw") + " cannot be read" },
    // (VTK reads a first NRRD size of 8 or less as components: the bytes are what counts.)
    { "short.nhdr",
      "its data file " + folder.File("short.raw") +
        " is truncated: the 4 x 4 x 1 points (4 x unsigned char per point) take 64 bytes from "
        "byte 0 on, and it ends at byte 63" },
  };
  for (const auto& [name, reason] : misread)
  {
    const std::string error = check(folder.File(name));
    EXPECT_NE(error.find(reason), std::string::npos) << name << ": " << error;
  }
  // The same detached files whole are read.
  std::ofstream(folder.File("short.raw")) << std::string(64, '\1');
  EXPECT_EQ(check(folder.File("short.nhdr")), "");
}

TEST(VolumeInput, CompressedVolumesThatInflateShortAreRefused)
{
  // VTK's readers read a truncated .nii.gz, gzip NRRD or compressed MetaImage without an error:
  // the voxels past the stream's end are whatever the memory held (a torus cut in half read as
  // genus 1 with cavities, "verified"). The stream is inflated to check its length.
  const Folder folder;
  const digtest::LabelVolume torus = digtest::SolidTorus(7.0, 3.0);
  auto image = digtest::ToImage(torus, { { 1.0, 1.0, 1.0 } }, { { 0.0, 0.0, 0.0 } });
  const std::size_t voxels = std::size_t(image->GetNumberOfPoints()); // unsigned char
  {
    WriteMetaImage(image, folder.File("torus.mha"));
    vtkNew<vtkNIFTIImageWriter> nifti;
    nifti->SetInputData(image);
    nifti->SetFileName(folder.File("torus.nii.gz").c_str());
    nifti->Write();
  }
  const int* d = image->GetDimensions();
  auto nrrdHeader = [&](const std::string& more) {
    std::ostringstream header;
    header << "NRRD0004\ntype: uchar\ndimension: 3\nsizes: " << d[0] << " " << d[1] << " " << d[2]
           << "\nencoding: gzip\n"
           << more;
    return header.str();
  };
  auto* values = vtkUnsignedCharArray::SafeDownCast(image->GetPointData()->GetScalars());
  const std::string bytes(reinterpret_cast<const char*>(values->GetPointer(0)), voxels);
  const std::string gzip = digtest::StoredGzip(bytes);
  auto write = [&](const char* name, const std::string& content) {
    std::ofstream(folder.File(name), std::ios::binary) << content;
  };
  write("torus.nrrd", nrrdHeader("\n") + gzip);
  // Two gzip members (as `cat a.gz b.gz` makes): the last member's length is not the whole's.
  write("members.nrrd",
    nrrdHeader("\n") + digtest::StoredGzip(bytes.substr(0, 1000)) +
      digtest::StoredGzip(bytes.substr(1000)));
  // Detached data, whole and one byte short. (VTK's NRRD reader refuses "byte skip".)
  write("torus.raw.gz", gzip);
  write("short.raw.gz", digtest::StoredGzip(bytes.substr(1)));
  write("torus.nhdr", nrrdHeader("data file: torus.raw.gz\n\n"));
  write("short.nhdr", nrrdHeader("data file: short.raw.gz\n\n"));
  write("not-gzip.nrrd", nrrdHeader("\n") + bytes);
  // One byte of the voxels changed in a stored block: the stream inflates to the right length,
  // and only the gzip checksum tells (a flipped byte made a cavity vanish, exit 0). And the
  // stream without its checksum and length (the last 8 bytes).
  std::string flipped = gzip;
  flipped[15 + voxels / 2] ^= 0x40;
  write("flipped.nrrd", nrrdHeader("\n") + flipped);
  write("no-trailer.nrrd", nrrdHeader("\n") + gzip.substr(0, gzip.size() - 8));
  // A MetaImage whose CompressedDataSize is less than its stream: VTK's reader inflates that
  // many bytes only (two balls read as one, exit 0).
  {
    std::string file;
    std::ifstream in(folder.File("torus.mha"), std::ios::binary);
    file.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    const std::size_t field = file.find("CompressedDataSize = ");
    ASSERT_NE(field, std::string::npos);
    const std::size_t end = file.find('\n', field);
    const std::size_t size = std::stoul(file.substr(field + 21, end - field - 21));
    write("small-size.mha",
      file.substr(0, field) + "CompressedDataSize = " + std::to_string(size / 2) +
        file.substr(end));
    // VTK's reader: std::bad_alloc.
    write("huge-size.mha",
      file.substr(0, field) + "CompressedDataSize = 1000000000000" + file.substr(end));
  }

  auto check = [](const std::string& path) {
    auto reader = digvolume::MakeVolumeReader(path);
    std::string error = digvolume::CheckVolumeBeforeReading(path, reader, 4096.0);
    return error.empty() ? digvolume::CheckCompressedVolumeData(path, reader) : error;
  };
  const std::string points = std::to_string(d[0]) + " x " + std::to_string(d[1]) + " x " +
    std::to_string(d[2]) + " points (1 x unsigned char per point) take " + std::to_string(voxels) +
    " bytes";
  for (const char* name :
    { "torus.nrrd", "members.nrrd", "torus.nhdr", "torus.mha", "torus.nii.gz" })
  {
    EXPECT_EQ(check(folder.File(name)), "") << name;
  }
  EXPECT_EQ(check(folder.File("short.nhdr")),
    "its data file " + folder.File("short.raw.gz") + " is truncated: the " + points +
      ", and its compressed data hold " + std::to_string(voxels - 1) + " of them");
  EXPECT_EQ(check(folder.File("flipped.nrrd")),
    "the file's compressed data, from byte " + std::to_string(nrrdHeader("\n").size()) +
      " on, holds no valid compressed stream (zlib: incorrect data check)");
  EXPECT_EQ(check(folder.File("no-trailer.nrrd")),
    "the file is truncated: its compressed data end before their stream's checksum");
  const std::string small = check(folder.File("small-size.mha"));
  EXPECT_NE(small.find("the file is truncated: the " + points + ", and its compressed data (the "),
    std::string::npos)
    << small;
  EXPECT_NE(small.find(" bytes of CompressedDataSize) hold "), std::string::npos) << small;
  const std::string huge = check(folder.File("huge-size.mha"));
  EXPECT_NE(
    huge.find("the file is truncated: its CompressedDataSize, 1000000000000 bytes from byte "),
    std::string::npos)
    << huge;
  // (zlib's reason depends on the bytes: here the torus's margin of zeros.)
  EXPECT_EQ(check(folder.File("not-gzip.nrrd")),
    "the file's compressed data, from byte " + std::to_string(nrrdHeader("\n").size()) +
      " on, holds no valid compressed stream (zlib: unknown compression method)");

  // Cut: the stored gzip NRRD by hand (the stream's data start 15 bytes after the header: 10 of
  // gzip header, 5 of block header), the others at half their length and 20 bytes from the end.
  const std::size_t header = nrrdHeader("\n").size();
  for (const std::size_t kept : { std::size_t(100), voxels / 2, voxels - 1 })
  {
    write("cut.nrrd", (nrrdHeader("\n") + gzip).substr(0, header + 15 + kept));
    EXPECT_EQ(check(folder.File("cut.nrrd")),
      "the file is truncated: the " + points + ", and its compressed data hold " +
        std::to_string(kept) + " of them");
  }
  for (const char* name : { "torus.mha", "torus.nii.gz" })
  {
    const std::string path = folder.File(name);
    const std::uintmax_t size = std::filesystem::file_size(path);
    for (const std::uintmax_t kept : { size / 2, size - 20 })
    {
      const std::string cut = folder.File(std::string("cut-") + name);
      CopyPrefix(path, kept, cut);
      const std::string error = check(cut);
      // (A cut MetaImage is shorter than its CompressedDataSize, and that is said first.)
      EXPECT_NE(error.find(std::string("the file is truncated: ") +
                  (name == std::string("torus.mha") ? "its CompressedDataSize" : "the " + points)),
        std::string::npos)
        << name << " " << kept << ": " << error;
    }
  }
}
