// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digMeshReader.h
 * @brief The mesh formats `dig` reads, each checked so that a bad file gives a clear error,
 * never a crash, a hang or a silently different mesh.
 *
 * - .stl (binary and ASCII), .obj, .ply (ASCII and binary), .off: strict readers of our own.
 *   Every count a header declares is checked against the file's size before anything is
 *   allocated, every face index against the vertices, every coordinate for NaN and infinity;
 *   errors name the line (text) or the byte offset (binary). A binary STL must be exactly
 *   84 + 50 n bytes long, so a truncated file is an error, not a smaller mesh.
 * - .vtp (VTK XML polydata) and .vtk (VTK legacy, polydata or unstructured grid) through VTK's
 *   readers, .vtu (VTK XML unstructured grid) too; an unstructured grid becomes its boundary
 *   surface (vtkGeometryFilter) after its cells have been checked. VTK's own messages become
 *   the error text.
 * - Extensions in any case (.STL, .Obj).
 * Whatever the reader, the polygons and strips of the result name existing points only.
 */
#ifndef digMeshReader_h
#define digMeshReader_h

#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <functional>
#include <string>
#include <vector>

namespace dig
{

/// The extensions ReadMesh accepts, for messages: ".vtp, .vtk, .vtu, .stl, .obj, .ply, .off".
std::string AcceptedMeshExtensions();

/// Whether ReadMesh knows the extension of `path` (in any case).
bool IsMeshExtension(const std::string& path);

/// Reads the surface mesh in `path`. On failure returns null with the reason in `error`
/// (without the path). `warnings` receives what was read but not used (e.g. an OBJ's lines).
vtkSmartPointer<vtkPolyData> ReadMesh(
  const std::string& path, std::string& error, std::vector<std::string>* warnings = nullptr);

/// Runs `work` in a child process guarded as ReadMesh guards VTK's readers: it has `cpuSeconds`
/// of processor time, 4 GiB of address space and no output. Returns what work returns (a
/// reason to refuse the file, empty for none), or why the child did not finish: "VTK's reader
/// crashed on it (Segmentation fault)...", "... did not finish within N s of processor time".
std::string RunGuardedInChild(const std::function<std::string()>& work, double cpuSeconds);

} // namespace dig

#endif
