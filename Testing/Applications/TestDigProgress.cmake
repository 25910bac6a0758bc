# cmake -DDIG=... -DMESH=... -DWORK_DIR=... -P TestDigProgress.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
# Output captured to variables: stderr is a pipe, so dig writes plain progress lines.
execute_process(
  COMMAND "${DIG}" "${MESH}" --resolution 48 --tau 5 --timings --output "${WORK_DIR}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "stdout:\n${out}")
message(STATUS "stderr:\n${err}")
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "dig exited with ${rc}")
endif ()

foreach (stage IN ITEMS "read" "NaiveVoxelize" "GracefulRepair" "GeodesicBFS" "DIGExtract"
    "VoxelTopology \\(naive\\)" "write")
  foreach (percent IN ITEMS 0 100)
    if (NOT err MATCHES "(^|\n)dig: ${stage} +${percent}% +[0-9]+\\.[0-9][0-9] s\n")
      message(FATAL_ERROR "no '${percent}%' progress line for stage ${stage} on stderr")
    endif ()
  endforeach ()
endforeach ()
# The stages in order: each one ends before the next begins.
string(REGEX REPLACE "dig: ([^\n]*[^ \n]) +100%[^\n]*\n" "[\\1]" ends "${err}")
string(REGEX MATCHALL "\\[[^]]*\\]" ends "${ends}")
set(expected "[read]" "[NaiveVoxelize]" "[GracefulRepair]" "[GeodesicBFS]" "[DIGExtract]"
  "[VoxelTopology (naive)]" "[write]")
if (NOT ends STREQUAL expected)
  message(FATAL_ERROR "stage ends out of order: ${ends}")
endif ()
# Not a terminal: no carriage return anywhere, and nothing of the progress on stdout.
string(ASCII 13 cr)
string(FIND "${out}${err}" "${cr}" at)
if (NOT at EQUAL -1)
  message(FATAL_ERROR "a carriage return in dig's output although it is not a terminal")
endif ()
if (out MATCHES "%")
  message(FATAL_ERROR "progress on stdout, among the table")
endif ()

# The table, line by line as dig prints it (the mug has one handle).
foreach (line IN ITEMS
    "\nTopology read from the DIGs \\(and the repaired voxel set's Betti numbers\\):\n"
    "\n  Genus +1\n" "\n  PaperHandles +1\n" "\n  Agrees +1\n" "\n  DIGExtract +[0-9.]+ s\n")
  if (NOT out MATCHES "${line}")
    message(FATAL_ERROR "stdout lacks the line matching '${line}'")
  endif ()
endforeach ()
foreach (file IN ITEMS voxels.vti digs.vtp levelgraph.vtp handleloops.vtp)
  if (NOT EXISTS "${WORK_DIR}/${file}")
    message(FATAL_ERROR "dig did not write ${file}")
  endif ()
endforeach ()
