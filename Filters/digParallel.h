// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file digParallel.h
 * @brief How the filters of the suite run in a distributed (MPI) pipeline: they GATHER.
 *
 * The voxel algorithms need the whole surface (a voxel set's topology is not the sum of its
 * parts', and the lattice extent depends on the global bounds), so the suite does not work on
 * distributed extents. Instead, in a run with more than one process (pvbatch or pvserver under
 * mpiexec, where ParaView sets a vtkMPIController as the global controller):
 * - the mesh-reading filters (NaiveVoxelize, and GracefulRepair for its Source mesh) ask every
 *   rank for its own piece of the mesh (RequestMeshPiece), gather all pieces onto every rank
 *   (GatherPolyData) so that the lattice extent is the same everywhere, and only rank 0 builds
 *   the voxel image; ranks > 0 produce an empty image (with the same whole extent);
 * - the image filters downstream (VoxelTopology, GeodesicBFS, DIGExtract) do their work on rank
 *   0 only; on ranks > 0 (IsQuietEmptyRank) they produce empty outputs without any message,
 *   whereas an empty input on a single process stays an error.
 * Results therefore live on rank 0; ParaView's data information and Fetch see them there.
 *
 * The process count is the global controller's: 1 (rank 0) without a controller (plain C++
 * programs) and under the vtkDummyController of a serial pvpython. All functions here are cheap
 * except GatherPolyData and UpdateAndGatherMeshInput, which are COLLECTIVE: every rank must
 * call them, the same number of times and in the same order.
 *
 * Call them from RequestInformation only, never from RequestData. ParaView runs a request on
 * every rank, but each rank's executive decides by itself whether a filter must execute: the
 * information pass depends on modification times only, the same everywhere, while the data pass
 * also compares the requested extent with the data held, and the empty images of ranks > 0 never
 * hold the requested extent. So ranks > 0 re-execute RequestData on every update and rank 0 does
 * not; a gather in RequestData deadlocks (seen with Fetch in pvbatch -n 2). The filters keep the
 * mesh gathered in RequestInformation for RequestData. A program that runs independent
 * pipelines on the ranks of a multi-process controller cannot use these filters.
 */
#ifndef digParallel_h
#define digParallel_h

#include "DIGFiltersModule.h"

#include <vtkSmartPointer.h>

class vtkAlgorithm;
class vtkInformation;
class vtkPolyData;

namespace dig
{

/// This process's rank in the global controller; 0 without a controller.
DIGFILTERS_EXPORT int ProcessRank();

/// The global controller's number of processes; 1 without a controller.
DIGFILTERS_EXPORT int NumberOfProcesses();

/// True on the ranks > 0 of a multi-process run: they hold no data of the suite, so empty
/// inputs are expected there and the filters produce empty outputs without an error.
DIGFILTERS_EXPORT bool IsQuietEmptyRank();

/**
 * The whole mesh of a distributed run: every rank's `piece` (null counts as empty) without its
 * duplicate ghost cells, appended in rank order (rank 0's points and cells first, each piece's
 * order kept) into one polydata, returned on every rank. Point and cell arrays that all non-empty
 * pieces share are kept; field data is not. COLLECTIVE when there is more than one process (see the
 * file comment); returns null if the exchange fails.
 *
 * With one process (or no controller) it returns `piece` itself: no copy, no communication.
 */
DIGFILTERS_EXPORT vtkSmartPointer<vtkPolyData> GatherPolyData(vtkPolyData* piece);

/**
 * Asks the upstream of a mesh input for this rank's piece: piece ProcessRank() of
 * NumberOfProcesses(), no ghost levels (a polydata input has no extent). Used instead of
 * RequestWholeInput on the inputs that GatherPolyData rebuilds: with piece 0 of 1 on
 * every rank each rank would read the whole mesh and the gather would hold it once per rank.
 * With one process it asks for piece 0 of 1, as RequestWholeInput does.
 */
DIGFILTERS_EXPORT void RequestMeshPiece(vtkInformation* inputInformation);

/**
 * For a mesh input port, in RequestInformation: asks the upstream for this rank's piece
 * (RequestMeshPiece), brings it up to date and returns the whole mesh (GatherPolyData; the input
 * itself with one process; empty, not null, when no rank has an input on that port in a
 * multi-process run). COLLECTIVE when there is more than one process.
 */
DIGFILTERS_EXPORT vtkSmartPointer<vtkPolyData> UpdateAndGatherMeshInput(
  vtkAlgorithm* algorithm, int port);

} // namespace dig

#endif
