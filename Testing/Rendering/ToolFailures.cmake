# The tool fails cleanly where it cannot render or write (exit 1, a message, no image):
# - a volume the mapper refuses, rendered in a window (it printed the VTK error, exited 0
#   and wrote a black PNG); VTK 9.1's fixed-point mapper draws nothing for a one-slice or
#   zero-spacing volume without any error, and crashes on five components, so the tool
#   checks those itself before it hands the volume to that mapper;
# - a FIFO as input (the reader blocked forever);
# - a write that fails midway, under a file-size limit (it printed "wrote", exited 0 and
#   left a truncated PNG): the old image stays as it was, and no temporary file is left.
# TOOL: the slicecast tool; DATA: a real volume; OUT: a scratch folder.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

function(expect_failure what text)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
    TIMEOUT 60)
  message(STATUS "${what}: exit ${rc}\n${out}${err}")
  if (NOT rc STREQUAL "1")
    message(FATAL_ERROR "${what}: expected exit code 1, got ${rc}")
  endif ()
  string(FIND "${out}${err}" "${text}" at)
  if (at EQUAL -1)
    message(FATAL_ERROR "${what}: expected the message '${text}'")
  endif ()
  string(FIND "${out}${err}" "wrote " at)
  if (NOT at EQUAL -1)
    message(FATAL_ERROR "${what}: said it wrote an image")
  endif ()
endfunction()

# One slice of 8 x 8 unsigned char, as MetaImage.
file(WRITE ${OUT}/slice.raw "0123456789abcdef0123456789abcdef0123456789abcdef0123456789abcdef")
file(WRITE ${OUT}/slice.mhd "ObjectType = Image\nNDims = 3\nDimSize = 8 8 1\nElementType = MET_UCHAR\nElementDataFile = slice.raw\n")
file(WRITE ${OUT}/flat.mhd "ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nElementSpacing = 1 0 1\nElementType = MET_UCHAR\nElementDataFile = slice.raw\n")
# Five components of 4 x 4 x 4 unsigned char.
string(REPEAT "0123456789abcdef" 20 five)
file(WRITE ${OUT}/five.raw "${five}")
file(WRITE ${OUT}/five.mhd "ObjectType = Image\nNDims = 3\nDimSize = 4 4 4\nElementNumberOfChannels = 5\nElementType = MET_UCHAR\nElementDataFile = five.raw\n")
foreach (input IN ITEMS slice flat five)
  expect_failure("${input}.mhd in a window" "rendering failed"
    ${TOOL} render ${OUT}/${input}.mhd --size 32x32 -o ${OUT}/${input}.png)
  expect_failure("${input}.mhd with the fixed-point mapper" "the fixed-point mapper cannot render"
    ${TOOL} render ${OUT}/${input}.mhd --mapper fixedpoint --size 32x32 -o ${OUT}/${input}.png)
  if (EXISTS ${OUT}/${input}.png)
    message(FATAL_ERROR "${input}.mhd: an image was written")
  endif ()
endforeach ()

find_program(MKFIFO mkfifo REQUIRED)
execute_process(COMMAND ${MKFIFO} ${OUT}/volume.nii RESULT_VARIABLE rc)
if (NOT rc EQUAL 0)
  message(FATAL_ERROR "mkfifo failed")
endif ()
expect_failure("a FIFO" "not a regular file" ${TOOL} render ${OUT}/volume.nii -o ${OUT}/fifo.png)

# 256 x 256 of a head is tens of KB of PNG; the limit is 4 blocks of 512 bytes (POSIX sh).
file(WRITE ${OUT}/old.png "the image of an earlier run")
expect_failure("a file-size limit" "cannot write"
  sh -c "ulimit -f 4 && exec \"$0\" render \"$1\" --no-gl --size 256x256 -o \"$2\""
  ${TOOL} ${DATA} ${OUT}/old.png)
file(READ ${OUT}/old.png old)
if (NOT old STREQUAL "the image of an earlier run")
  message(FATAL_ERROR "a file-size limit: the earlier image was replaced")
endif ()
file(GLOB left ${OUT}/.old.partial-*)
if (left)
  message(FATAL_ERROR "a file-size limit: temporary files left: ${left}")
endif ()
