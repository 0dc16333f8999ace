# `slicecast bench` on the smallest setting: it runs, and every renderer gets a line with a
# time and (for the compared view) a PSNR in bench.jsonl, and the table and picture exist.
# Then with --renderers and no reference: only that renderer's line, with no PSNR.

# Runs `slicecast bench -o OUT ARGN` into an emptied OUT and fails unless it exits 0 (`what`
# names the run). Sets `out` to its output, `lines` to the lines of OUT/`file` (bench.jsonl or
# scale.jsonl) and `count` to their number.
function(run_bench what file)
  file(REMOVE_RECURSE ${OUT})
  execute_process(COMMAND ${TOOL} bench -o ${OUT} ${ARGN}
    RESULT_VARIABLE rc OUTPUT_VARIABLE output ERROR_VARIABLE errors)
  message(STATUS "${output}${errors}")
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "slicecast bench ${what} failed: ${rc}\n${output}${errors}")
  endif ()
  file(STRINGS ${OUT}/${file} jsonl)
  list(LENGTH jsonl n)
  set(out "${output}" PARENT_SCOPE)
  set(lines "${jsonl}" PARENT_SCOPE)
  set(count ${n} PARENT_SCOPE)
endfunction()

run_bench("(every renderer)" bench.jsonl --cases BB --sizes 64 --threads 1 --views 2 --reference-views 1 --rounds 2)
foreach (file IN ITEMS bench.jsonl bench.md bench.svg)
  if (NOT EXISTS ${OUT}/${file})
    message(FATAL_ERROR "no ${file}")
  endif ()
endforeach ()
foreach (renderer IN ITEMS slicecast slicecast-nogl slicecast-slices slicecast-pi-slices slicecast-pi
    slicecast-mid slicecast-sd0.5 slicecast-sd0.25 slicecast-sd3 slicecast-sd4
    fixedpoint octree3d volpack-dynamic volpack-classified)
  set(found FALSE)
  foreach (line IN LISTS lines)
    if (line MATCHES "\"renderer\":\"${renderer}\".*\"median_ms\":[0-9.]+.*\"psnr\":[0-9.]+")
      set(found TRUE)
    endif ()
  endforeach ()
  if (NOT found)
    message(FATAL_ERROR "no timed, compared line for ${renderer}")
  endif ()
endforeach ()
# The quality-matched table, in bench.md and on the output: a row for the case, with either
# SliceCast's chosen settings and a speed-up or "none matched". The five-times table: the
# case's row, every column known (every renderer ran).
file(READ ${OUT}/bench.md md)
set(number "[0-9.]+ \\|")
foreach (text IN ITEMS "${md}" "${out}")
  if (NOT text MATCHES "### Quality-matched speed-up" OR
      NOT text MATCHES "\\| BB \\| 64x64 \\| 1 \\| [0-9.]+ \\| [0-9.]+ \\| (slicecast-[a-z0-9.]+ \\| [0-9.]+ \\| [0-9.]+ \\| [0-9.]+|none matched \\| - \\| - \\| -) \\|" OR
      NOT text MATCHES "### What five times asks" OR
      NOT text MATCHES "\\| BB \\| 64x64 \\| 1 \\| ${number} ${number} ${number} ${number} ${number} ${number} ${number} ${number}")
    message(FATAL_ERROR "no quality-matched or five-times row for BB:\n${text}")
  endif ()
endforeach ()
foreach (line IN LISTS lines)
  if (line MATCHES "\"renderer\":\"slicecast-nogl\"" AND NOT line MATCHES "\"scanlines\":[0-9]+.*\"samples\":[0-9]+")
    message(FATAL_ERROR "the engine's counters are missing: ${line}")
  endif ()
endforeach ()

# The tables again from the run's bench.jsonl alone (--tables-from): the same bench.md and
# bench.svg, byte for byte.
execute_process(COMMAND ${TOOL} bench --tables-from ${OUT}/bench.jsonl -o ${OUT}/again
  RESULT_VARIABLE rc OUTPUT_VARIABLE again ERROR_VARIABLE errors)
if (NOT rc EQUAL 0 OR NOT again MATCHES "### Quality-matched speed-up")
  message(FATAL_ERROR "slicecast bench --tables-from failed: ${rc}\n${again}${errors}")
endif ()
foreach (file IN ITEMS bench.md bench.svg)
  file(READ ${OUT}/${file} first)
  file(READ ${OUT}/again/${file} second)
  if (NOT first STREQUAL second)
    message(FATAL_ERROR "${file} from --tables-from differs from the run's:\n${first}\n${second}")
  endif ()
endforeach ()

run_bench(--renderers bench.jsonl --cases BB --sizes 64 --threads 1 --views 2
  --reference-views 0 --rounds 1 --renderers slicecast-nogl)
if (NOT count EQUAL 1)
  message(FATAL_ERROR "expected one line, got ${count}: ${lines}")
endif ()
if (NOT lines MATCHES "\"renderer\":\"slicecast-nogl\".*\"psnr\":null")
  message(FATAL_ERROR "expected slicecast-nogl without a PSNR: ${lines}")
endif ()

# A perspective orbit: every line says so, VolPack (parallel views only) has none, and the
# tables name the orbit.
run_bench(--perspective bench.jsonl --perspective --cases BB --sizes 64 --threads 1 --views 2
  --reference-views 1 --rounds 1 --renderers fixedpoint slicecast-nogl volpack-dynamic)
if (NOT count EQUAL 2 OR lines MATCHES "volpack" OR lines MATCHES "\"parallel\"" OR
    NOT lines MATCHES "\"renderer\":\"fixedpoint\".*\"projection\":\"perspective\".*\"psnr\":[0-9.]+")
  message(FATAL_ERROR "expected two compared perspective lines: ${lines}")
endif ()
file(READ ${OUT}/bench.md md)
if (NOT md MATCHES "over 2 perspective views" OR NOT out MATCHES "over 2 perspective views")
  message(FATAL_ERROR "the tables do not name the perspective orbit:\n${md}\n${out}")
endif ()

# The synthetic quality cases: the unshaded plates are compared with the engine's fine
# reference (the fixed-point mapper's stored default gradient opacity of constant 1 is no
# gradient opacity), the shaded ones with gradient opacity with the fixed-point mapper.
run_bench("--cases PLATES GOPLATES" bench.jsonl --cases PLATES GOPLATES --sizes 64 --threads 1
  --views 1 --reference-views 1 --rounds 1 --renderers fixedpoint slicecast-nogl)
if (NOT out MATCHES "== PLATES[^\n]*\n   reference \\(engine" OR
    NOT out MATCHES "== GOPLATES[^\n]*\n   reference \\(fixed-point mapper")
  message(FATAL_ERROR "wrong references:\n${out}")
endif ()
if (NOT count EQUAL 4 OR NOT lines MATCHES "\"case\":\"GOPLATES\".*\"psnr\":[0-9.]+")
  message(FATAL_ERROR "expected four compared lines: ${lines}")
endif ()

# The scale table, shrunk: every volume, shading, mapper a row with its four figures.
run_bench(--scale scale.jsonl --scale --phantom-shrink 8 --threads 1)
if (NOT count EQUAL 8)
  message(FATAL_ERROR "expected 8 scale rows (2 volumes, 2 shadings, 2 mappers): ${lines}")
endif ()
foreach (line IN LISTS lines)
  if (NOT line MATCHES "\"first_frame_ms\":[0-9.e+]+,\"frame_ms\":[0-9.e+]+,\"edit_frame_ms\":[0-9.e+]+,\"extra_bytes_per_voxel\":-?[0-9.e+-]+")
    message(FATAL_ERROR "a scale row without its figures: ${line}")
  endif ()
endforeach ()
file(READ ${OUT}/scale.md md)
if (NOT md MATCHES "### Scale and latency" OR NOT out MATCHES "\\| phantom, 73x42x234 unsigned short \\| shaded \\| 1 \\| fixedpoint \\|")
  message(FATAL_ERROR "no scale table:\n${md}\n${out}")
endif ()
