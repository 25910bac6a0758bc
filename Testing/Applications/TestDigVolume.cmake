# cmake -DDIG=... -DVOLUME=<Data/labels.vti> -DWORK_DIR=... -P TestDigVolume.cmake
# dig on the shipped label volume: the ObjectSurface table (surface beside solid) and the DIG
# table for each label, the files written, and the volume options' errors (exit code 2).
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function (run_dig expected_rc)
  execute_process(COMMAND "${DIG}" ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "dig ${ARGN}: exit ${rc}\nstdout:\n${out}\nstderr:\n${err}")
  if (NOT rc EQUAL expected_rc)
    message(FATAL_ERROR "dig ${ARGN} exited with ${rc}, not ${expected_rc}")
  endif ()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction ()

function (expect_lines text)
  foreach (line IN LISTS ARGN)
    if (NOT text MATCHES "${line}")
      message(FATAL_ERROR "the output lacks the line matching '${line}'")
    endif ()
  endforeach ()
endfunction ()

# The two tables are printed one after the other; split them at the DIG table's title.
function (split_tables)
  string(FIND "${out}" "\nTopology read from the DIGs" at)
  if (at EQUAL -1)
    message(FATAL_ERROR "no DIG table")
  endif ()
  string(SUBSTRING "${out}" 0 ${at} surface)
  string(SUBSTRING "${out}" ${at} -1 digs)
  set(surface "${surface}\n" PARENT_SCOPE)
  set(digs "${digs}\n" PARENT_SCOPE)
endfunction ()

# Label 1, two fused solid tori: a separating shell of genus 2, read again from the DIGs.
run_dig(0 "${VOLUME}" --label 1 --tau 3 --output "${WORK_DIR}")
split_tables()
expect_lines("${surface}" "\n  object: label 1\n" "\n  resampled 96 x 64 x 32 voxels of spacing 0.62 x 0.62 x 1.33 to 96 x 64 x 67"
  "\nThe object's surface voxels beside the solid object \\(ObjectSurface\\):\n"
  "\n  Genus +2\n" "\n  IsSeparating +1\n" "\n  SolidB0 +1\n" "\n  SolidB1 +2\n" "\n  SolidB2 +0\n")
expect_lines("${digs}" "\n  Genus +2\n" "\n  VoxelGenus +2\n" "\n  Agrees +1\n")
expect_lines("${err}" "\ndig: ObjectSurface +100% ")
foreach (file IN ITEMS voxels.vti digs.vtp levelgraph.vtp handleloops.vtp)
  if (NOT EXISTS "${WORK_DIR}/${file}")
    message(FATAL_ERROR "dig did not write ${file}")
  endif ()
endforeach ()

# Label 2, a ball with a cavity, as a voxel list: two shells, one cavity.
run_dig(0 "${VOLUME}" --label 2 --voxel-list --output "${WORK_DIR}")
split_tables()
expect_lines("${surface}" "\n  B0 +2\n" "\n  Genus +0\n" "\n  SolidB2 +1\n")
if (NOT EXISTS "${WORK_DIR}/voxels.vtp")
  message(FATAL_ERROR "dig --voxel-list did not write voxels.vtp")
endif ()

# Label 3, a ball with a handle one voxel thick: the solid's tunnel is counted, the surface's
# genus is unknown and the table says why; dig exits 4 (topology unknown) with that reason.
run_dig(4 "${VOLUME}" --label 3 --output "${WORK_DIR}")
split_tables()
expect_lines("${surface}" "\n  Genus +-1\n" "\n  IsSeparating +0\n" "\n  SolidB1 +1\n"
  "\n  GenusNote +[0-9]+ surface voxels have no interior voxel[^\n]*genus unknown")
expect_lines("${err}" "dig: topology unknown: the object's surface voxels give no genus")

# A threshold: every label is the object, interpolated along z before the threshold: three
# solids, 2 + 1 tunnels, one cavity; the thin handle leaves the surface's genus unknown.
run_dig(4 "${VOLUME}" --threshold 0.5,1e9 --output "${WORK_DIR}")
split_tables()
expect_lines("${surface}" "\n  object: threshold \\[0.5, 1e\\+09\\]\n" "\n  SolidB0 +3\n"
  "\n  SolidB1 +3\n" "\n  SolidB2 +1\n" "\n  Genus +-1\n" "of spacing 0.62 \\(trilinear")

# The volume options' errors.
run_dig(2 "${VOLUME}" --threshold 5)
expect_lines("${err}" "--threshold takes LO,HI")
run_dig(2 "${VOLUME}" --threshold 1,2 --label 1)
expect_lines("${err}" "not both")
run_dig(2 "${VOLUME}" --target-spacing -1)
expect_lines("${err}" "--target-spacing takes a positive number")
