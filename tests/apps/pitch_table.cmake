# cmake -P script: `ascendo optimize --csv DIR` on the embedded paper case, then
# `ascendo simulate --pitch-table DIR/pitch_program.csv`: the simulated perigee,
# apogee and injection radius are those of the optimiser's own CVODE re-flight
# within 2 km.
#   -DCLI=<ascendo> -DFITS=<fits dir> -DOUT=<scratch dir> -DPYTHON=<python3>
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CLI} optimize --json --fits ${FITS} --csv ${OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE opt ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "optimize failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${CLI} simulate --json --pitch-table ${OUT}/pitch_program.csv
  RESULT_VARIABLE rc OUTPUT_VARIABLE sim ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "simulate --pitch-table failed (${rc}): ${err}")
endif()
set(_pairs "")
foreach(k perigee_alt_km apogee_alt_km)
  string(JSON a GET "${opt}" resimulated orbit ${k})
  string(JSON b GET "${sim}" orbit ${k})
  string(APPEND _pairs "${k} ${a} ${b}\n")
endforeach()
string(JSON a GET "${opt}" resimulated injection r_km)
string(JSON b GET "${sim}" injection r_km)
string(APPEND _pairs "r_km ${a} ${b}\n")
file(WRITE ${OUT}/compare.txt "${_pairs}")
# CMake has no floating-point arithmetic: the comparison is Python's.
execute_process(COMMAND ${PYTHON} -c
  "import sys\nbad = False\nfor l in open(sys.argv[1]):\n    k, a, b = l.split()\n    d = float(b) - float(a)\n    print(k, 'table - optimiser re-flight:', round(d * 1e3, 1), 'm')\n    bad |= abs(d) > 2.0\nsys.exit(1 if bad else 0)"
  ${OUT}/compare.txt RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the pitch-table re-flight is more than 2 km from the optimiser's")
endif()
