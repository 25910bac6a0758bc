// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digVolumeInput.h
 * @brief dig's volume input: the readers VTK ships for .vti, .mha/.mhd, .nrrd/.nhdr and
 * .nii/.nii.gz, the options that select the object (--threshold, --label, --target-spacing,
 * --array), and the ObjectSurface stage that turns the volume into the voxel set the rest of the
 * chain (GeodesicBFS, DIGExtract) reads.
 *
 * Kept apart from dig.cxx so that dig's own option parsing and output stay in one place: dig
 * asks IsVolumeFile, hands the volume options to ParseVolumeOption, and builds the stage with
 * MakeObjectSurface in place of NaiveVoxelize and GracefulRepair.
 */
#ifndef digVolumeInput_h
#define digVolumeInput_h

#include "vtkObjectSurface.h"

#include <vtkAlgorithm.h>
#include <vtkSmartPointer.h>

#include <cstdio>
#include <limits>
#include <string>

namespace digvolume
{

/// True for the volume file types dig reads: .vti, .mha, .mhd, .nrrd, .nhdr, .nii, .nii.gz
/// (the ending in any case).
bool IsVolumeFile(const std::string& path);

/// The reader VTK ships for the file type of `path` (vtkXMLImageDataReader, vtkMetaImageReader,
/// vtkNrrdReader, vtkNIFTIImageReader), with the file name set; null for any other type.
vtkSmartPointer<vtkAlgorithm> MakeVolumeReader(const std::string& path);

/// How dig selects the object of a volume.
struct VolumeOptions
{
  bool HasThreshold = false; ///< --threshold LO,HI
  double Lower = 0.5;
  double Upper = std::numeric_limits<double>::max();
  bool HasLabel = false; ///< --label V
  double Label = 1.0;
  double TargetSpacing = 0.0; ///< --target-spacing H (0: the smallest spacing)
  std::string Array;          ///< --array NAME (empty: the active point, else cell, scalars)
};

/// True for --threshold, --label, --target-spacing and --array (each takes one value).
bool IsVolumeOption(const std::string& option);

/// Reads `value` of the volume option `option` into `options`; false with the reason in
/// `error` (a malformed number, LO > HI, a second selection, a spacing that is not positive).
bool ParseVolumeOption(
  const std::string& option, const std::string& value, VolumeOptions& options, std::string& error);

/// The usage lines of the volume input.
const char* VolumeUsage();

/**
 * What must hold before `reader` (MakeVolumeReader's, for `path`) reads the voxels, from its
 * information pass, the file's header and its size: an empty string, or why the file is
 * refused. VTK's readers abort the process when the grid their header declares cannot be
 * allocated, and read a truncated or misread file without a word. So:
 * - a MetaImage's NDims is 1 to 3 (VTK's reader aborts on 5 or more), its DimSize and a NRRD's
 *   sizes are as many whole numbers from 1 to 2^31 - 1, in digits, as the dimensions; the
 *   ElementType is one VTK reads; compressed MetaImage data have a CompressedDataSize (LOCAL)
 *   that ends within the file, and no HeaderSize -1;
 * - every axis has at least one point and every array at least one component;
 * - the point arrays the header declares fit in `memoryLimitMiB`;
 * - a NRRD is raw or gzip (VTK 9.2 reads ASCII values as their characters' bytes);
 * - a NIfTI calibration (scl_slope, scl_inter) is finite;
 * - uncompressed data, inline (.mha, .nrrd, .nii) or in a detached file (.mhd, .nhdr), are all
 *   in the file, from the offset its header gives.
 * The reader's own exceptions in the information pass are returned as the reason. Compressed
 * data are checked by CheckCompressedVolumeData.
 */
std::string CheckVolumeBeforeReading(
  const std::string& path, vtkAlgorithm* reader, double memoryLimitMiB);

/**
 * For a file CheckVolumeBeforeReading passed: whether its compressed data (.nii.gz, a gzip
 * NRRD, a MetaImage with CompressedData) inflate to all the voxels its header declares, and end
 * with a valid checksum; an empty string, or why not. VTK's readers read a truncated stream
 * without a word, the rest of the image being whatever the memory held, and a stream with a
 * flipped byte may inflate to the right length with other voxels. A MetaImage's stream is read
 * as far as its CompressedDataSize, as VTK's reader reads it. The whole stream is inflated (zlib:
 * 0.22 s for a 512^3 uint8 .nii.gz, 0.06 s for a compressed .mha); uncompressed files pass.
 */
std::string CheckCompressedVolumeData(const std::string& path, vtkAlgorithm* reader);

/**
 * The ObjectSurface stage on `reader`'s output: the array, the selection (--label, else
 * --threshold, else the filter's default, the voxels >= 0.5), the target spacing and the output
 * type. For NIfTI files the selection is given in the file's calibrated values
 * (value = stored * scl_slope + scl_inter, when the header has a slope): the thresholds or label
 * are converted to stored values, which VTK's reader returns. `note` receives what was done with
 * the selection, for the summary.
 */
vtkSmartPointer<vtkObjectSurface> MakeObjectSurface(
  vtkAlgorithm* reader, const VolumeOptions& options, bool voxelList, std::string& note);

/// Prints, above the topology tables, the volume's grid and what ObjectSurface did with it
/// (resampling, translation) and the selection.
void PrintVolumeSummary(std::FILE* out, const std::string& input, vtkAlgorithm* reader,
  vtkObjectSurface* surface, const std::string& note);

} // namespace digvolume

#endif
