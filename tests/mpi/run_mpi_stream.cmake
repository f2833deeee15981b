# The ordered sample executor under mpiexec (tests/mpi/mpi_sample_stream.cpp).
#   -DMPIEXEC=mpiexec -DNP_FLAG=-n -DPROG=... -DDIR=... -DSCENARIO=determinism|failure
# determinism: 37 samples of 9 doubles, as a plain loop, on 1 rank, on 2 ranks of 2
#   threads in rounds of 5 per rank (the last round partial), on 3 ranks in one round:
#   the streams rank 0 consumed are the same bytes, and the samples per rank are the
#   counts of the block layout (0-4, 10-14, 20-24, 30-34 on rank 0 of 2; 13/13/11 of 3).
# failure: eval throwing on rank 1, consume throwing on rank 0: every rank stops with an
#   error naming the sample and the rank, rank 0 having consumed the samples before it;
#   rank 0 unable to write its output: every rank exits 2.
file(REMOVE_RECURSE ${DIR})
file(MAKE_DIRECTORY ${DIR})

function(run name expect_rc)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  set(${name}_out "${out}" PARENT_SCOPE)
  set(${name}_err "${err}" PARENT_SCOPE)
  if(expect_rc STREQUAL "0" AND NOT rc STREQUAL "0")
    message(FATAL_ERROR "${name}: exit ${rc}\n${out}\n${err}")
  elseif(NOT expect_rc STREQUAL "0" AND (rc STREQUAL "0" OR rc MATCHES "timeout"))
    message(FATAL_ERROR "${name}: expected a failure, got exit ${rc}\n${out}\n${err}")
  endif()
  message(STATUS "${name}: exit ${rc}\n${out}")
endfunction()

function(expect name text regex)
  if(NOT "${text}" MATCHES "${regex}")
    message(FATAL_ERROR "${name}: no match for '${regex}' in:\n${text}")
  endif()
endfunction()

function(lines_of file n)
  file(STRINGS ${file} lines)
  list(LENGTH lines count)
  if(NOT count EQUAL n)
    message(FATAL_ERROR "${file}: ${count} records, expected ${n}")
  endif()
endfunction()

set(common --samples 37 --record 9)
if(SCENARIO STREQUAL "determinism")
  run(loop 0 ${PROG} --mode loop ${common} --out ${DIR}/loop.txt)
  run(np1 0 ${MPIEXEC} ${NP_FLAG} 1 ${PROG} --mode mpi ${common} --out ${DIR}/np1.txt)
  run(np2 0 ${MPIEXEC} ${NP_FLAG} 2 ${PROG} --mode mpi ${common} --threads 2 --block 5 --out ${DIR}/np2.txt)
  run(np3 0 ${MPIEXEC} ${NP_FLAG} 3 ${PROG} --mode mpi ${common} --out ${DIR}/np3.txt)
  lines_of(${DIR}/loop.txt 37)
  string(REGEX MATCH "consumed 37 samples in order, fnv1a64:[0-9a-f]+" reference "${loop_out}")
  if(NOT reference)
    message(FATAL_ERROR "loop: no checksum line in ${loop_out}")
  endif()
  foreach(run IN ITEMS np1 np2 np3)
    expect(${run} "${${run}_out}" "${reference}")
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${DIR}/loop.txt ${DIR}/${run}.txt RESULT_VARIABLE same)
    if(NOT same EQUAL 0)
      message(FATAL_ERROR "${run}.txt differs from the plain loop's loop.txt")
    endif()
  endforeach()
  expect(np1 "${np1_out}" "evaluated per rank: 37\n")
  expect(np2 "${np2_out}" "evaluated per rank: 20 17\n")
  expect(np3 "${np3_out}" "evaluated per rank: 13 13 11\n")
elseif(SCENARIO STREQUAL "failure")
  # Rounds of 8 (4 per rank): sample 13 is rank 1's second of the second round.
  run(eval 3 ${MPIEXEC} ${NP_FLAG} 2 ${PROG} --mode mpi ${common} --block 4 --fail-eval 13 --out ${DIR}/eval.txt)
  expect(eval "${eval_err}" "rank 1: failure: eval refuses sample 13")
  expect(eval "${eval_err}" "rank 0: remote failure \\(sample 13, rank 1\\): sample 13 on rank 1: eval refuses sample 13")
  expect(eval "${eval_out}" "consumed 13 samples in order")
  lines_of(${DIR}/eval.txt 13)
  run(consume 3 ${MPIEXEC} ${NP_FLAG} 2 ${PROG} --mode mpi ${common} --block 4 --fail-consume 6 --out ${DIR}/consume.txt)
  expect(consume "${consume_err}" "rank 0: failure: consume refuses sample 6")
  expect(consume "${consume_err}" "rank 1: remote failure \\(sample 6, rank 0\\): consuming sample 6 on rank 0: consume refuses sample 6")
  expect(consume "${consume_out}" "consumed 6 samples in order")
  lines_of(${DIR}/consume.txt 6)
  # Rank 0 alone cannot open its output: both ranks exit 2 (World::all), none hangs.
  run(no_out 2 ${MPIEXEC} ${NP_FLAG} 2 ${PROG} --mode mpi ${common} --out ${DIR}/missing/dir/x.txt)
  expect(no_out "${no_out_err}" "rank 0: cannot write .*missing/dir/x.txt")
  expect(no_out "${no_out_err}" "rank 1: rank 0 cannot write its output")
else()
  message(FATAL_ERROR "SCENARIO must be determinism or failure")
endif()
