# cmake -P script: one class of hostile input to the `ascendo` executable. The
# hostile files are generated under WORK (in the build tree), the command is run
# with a time limit, and its exit status, message and leftovers are checked.
#   -DCLI=<ascendo> -DSRC=<source dir> -DWORK=<scratch dir> -DMODE=<class>
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(_fits ${SRC}/data/fits)

# expect(RC REGEX [NOT_REGEX] -- args...): runs CLI with args (60 s limit).
function(expect rc regex)
  cmake_parse_arguments(E "" "NOT" "ARGS" ${ARGN})
  execute_process(COMMAND ${CLI} ${E_ARGS} RESULT_VARIABLE got OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  string(SUBSTRING "${out}" 0 2000 out_head)
  message("ascendo ${E_ARGS}\n  exit status ${got}\n  stdout: ${out_head}\n  stderr: ${err}")
  if(NOT got STREQUAL "${rc}")
    message(FATAL_ERROR "expected exit status ${rc}, got ${got}")
  endif()
  if(NOT "${out}${err}" MATCHES "${regex}")
    message(FATAL_ERROR "output does not match '${regex}'")
  endif()
  if(DEFINED E_NOT AND "${out}${err}" MATCHES "${E_NOT}")
    message(FATAL_ERROR "output matches '${E_NOT}', which it must not")
  endif()
endfunction()

# expect_sh(RC REGEX SHELL_ARGS): the same through sh, for arguments CMake cannot
# pass (the empty string).
function(expect_sh rc regex args)
  execute_process(COMMAND sh -c "exec \"$0\" ${args}" ${CLI} RESULT_VARIABLE got OUTPUT_VARIABLE out
    ERROR_VARIABLE err TIMEOUT 60)
  message("ascendo ${args}\n  exit status ${got}\n  stderr: ${err}")
  if(NOT got STREQUAL "${rc}" OR NOT "${out}${err}" MATCHES "${regex}")
    message(FATAL_ERROR "expected exit status ${rc} and '${regex}'")
  endif()
endfunction()

# The paper's case with one line replaced: written to WORK/<name>.toml.
function(paper_case_with name match replacement)
  file(READ ${SRC}/data/cases/paper_guajira.toml text)
  string(REPLACE "../aero/cd_paper.csv" "${SRC}/data/aero/cd_paper.csv" text "${text}")
  string(REGEX REPLACE "\n${match}[^\n]*" "\n${replacement}" new "${text}")
  if(new STREQUAL text)
    message(FATAL_ERROR "no line '${match}' in the paper case")
  endif()
  file(WRITE ${WORK}/${name}.toml "${new}")
endfunction()

function(require_absent path)
  if(EXISTS ${path})
    message(FATAL_ERROR "${path} was left behind")
  endif()
  get_filename_component(dir ${path} DIRECTORY)
  get_filename_component(name ${path} NAME)
  file(GLOB left ${dir}/.${name}.ascendo-* ${dir}/*.ascendo-tmp-*)
  if(left)
    message(FATAL_ERROR "temporary output was left behind: ${left}")
  endif()
endfunction()

if(MODE STREQUAL "deep_keys")
  # 50 000 dotted components (100 kB on one line): a stack overflow inside toml++ before.
  string(REPEAT ".a" 49999 tail)
  file(WRITE ${WORK}/deep.toml "a${tail} = 1\n")
  expect(2 "deep.toml: line 1: nested deeper than 32 levels" ARGS simulate ${WORK}/deep.toml)
  expect(2 "deep.toml: line 1: nested deeper than 32 levels" ARGS optimize ${WORK}/deep.toml --fits ${_fits})
  expect(2 "deep.toml: line 1: nested deeper than 32 levels" ARGS simulate --vehicle ${WORK}/deep.toml)
  string(REPEAT "[" 5000 open)
  string(REPEAT "]" 5000 close)
  file(WRITE ${WORK}/arrays.toml "[case]\nname = 'x'\nx = ${open}${close}\n")
  expect(2 "arrays.toml: line 3: nested deeper than 32 levels" ARGS simulate ${WORK}/arrays.toml)
  string(REPEAT "{a=" 5000 open)
  file(WRITE ${WORK}/inline.toml "x = ${open}\n")
  expect(2 "inline.toml: line 1: nested deeper than 32 levels" ARGS simulate ${WORK}/inline.toml)
  string(REPEAT "k" 100000 long)
  file(WRITE ${WORK}/long.toml "\n${long} = 1\n")
  expect(2 "long.toml: line 2: has a key longer than 256 bytes" ARGS simulate ${WORK}/long.toml)
elseif(MODE STREQUAL "not_regular")
  # A FIFO with no writer (open() blocked forever before), a directory (read as an
  # empty file before), an endless device (grew to gigabytes before).
  execute_process(COMMAND mkfifo ${WORK}/fifo.toml RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "mkfifo failed")
  endif()
  expect(2 "fifo.toml: the case file is a FIFO" ARGS simulate ${WORK}/fifo.toml)
  expect(2 "fifo.toml: the vehicle file is a FIFO" ARGS simulate --vehicle ${WORK}/fifo.toml)
  file(MAKE_DIRECTORY ${WORK}/dir.toml)
  expect(2 "dir.toml: the case file is a directory" ARGS simulate ${WORK}/dir.toml)
  expect(2 "/dev/zero: the case file is a character device" ARGS simulate /dev/zero)
  expect(2 "/dev/zero: the Cd table is a character device" ARGS fit --cd /dev/zero --out ${WORK}/fits)
  paper_case_with(cd_zero "cd_table = " "cd_table = \"/dev/zero\"")
  expect(2 "cd_zero.toml: vehicle.cd_table: /dev/zero: the Cd table is a character device" ARGS simulate ${WORK}/cd_zero.toml)
  paper_case_with(cd_fifo "cd_table = " "cd_table = \"${WORK}/fifo.toml\"")
  expect(2 "cd_fifo.toml: vehicle.cd_table: .*fifo.toml: the Cd table is a FIFO" ARGS simulate ${WORK}/cd_fifo.toml)
  paper_case_with(fit_dir "cd_table = " "cd_fit = \"${WORK}/dir.toml\"")
  expect(2 "fit_dir.toml: vehicle.cd_fit: .*dir.toml: the fit file is a directory" ARGS simulate ${WORK}/fit_dir.toml)
  expect(2 "the fit file is a character device" ARGS models --table cd --cd-fit /dev/zero)
  # A fits directory whose atmosphere fit is a FIFO: passed over, not a blocked open;
  # the search goes on to the built-in fit (docs/data-files.md).
  file(MAKE_DIRECTORY ${WORK}/fits_fifo)
  execute_process(COMMAND mkfifo ${WORK}/fits_fifo/atmosphere_ardc1959.json)
  expect(0 "^" NOT "error" ARGS optimize --fits ${WORK}/fits_fifo --export-guess ${WORK}/fifo_guess.json)
  # Over the 16 MiB limit (a sparse file).
  file(WRITE ${WORK}/big.toml "")
  execute_process(COMMAND truncate -s 17M ${WORK}/big.toml)
  expect(2 "big.toml: the case file is 17825792 bytes, more than the limit of 16777216" ARGS simulate ${WORK}/big.toml)
elseif(MODE STREQUAL "leak")
  # A Cd table (or fit, or vehicle file) pointing at a file that is not one: the
  # message names the file and line, never its content.
  file(WRITE ${WORK}/shadow "root:S3CRET-HASH:19000:0:99999:7:::\ndaemon:*:19000::::::\n")
  paper_case_with(leak_cd "cd_table = " "cd_table = \"${WORK}/shadow\"")
  expect(2 "shadow: line 1: expected the header line 'mach,cd'" NOT "S3CRET|root" ARGS simulate ${WORK}/leak_cd.toml)
  paper_case_with(leak_fit "cd_table = " "cd_fit = \"${WORK}/shadow\"")
  expect(2 "shadow: line 1, column 1: not valid JSON" NOT "S3CRET|root" ARGS simulate ${WORK}/leak_fit.toml)
  expect(2 "shadow: line 1, column 5: TOML syntax error" NOT "S3CRET|root|saw" ARGS simulate --vehicle ${WORK}/shadow)
  expect(2 "shadow: line 1: expected the header line" NOT "S3CRET|root" ARGS fit --cd ${WORK}/shadow --out ${WORK}/fits)
elseif(MODE STREQUAL "case_ranges")
  # Values that overflowed into a SUNDIALS error (exit 3, no file or key) or
  # exhausted memory before: exit 2 naming the file and the key.
  set(cases
    "exhaust_velocity_mps = |exhaust_velocity_mps = 1e308|vehicle.stages.0..exhaust_velocity_mps"
    "exhaust_velocity_mps = |isp_s = 1e306|vehicle.stages.0..isp_s"
    "burn_time_s = |burn_time_s = 1e308|vehicle.stages.0..burn_time_s"
    "diameter_m = |diameter_m = 9.2e18|vehicle.diameter_m"
    "radius_m = |radius_m = 5e-324|earth.radius_m"
    "step_s = |step_s = 1e-7|output.step_s"
    "step_s = |step_s = 1e-300|output.step_s"
    "azimuth_deg = |azimuth_deg = 400|flight.azimuth_deg"
    "longitude_deg = |longitude_deg = 1e300|site.longitude_deg"
    "latitude_deg = |latitude_deg = 95|site.latitude_deg"
    "cd_table = |cd_constant = 1e300|vehicle.cd_constant"
    "cd_table = |cd_constant = -0.5|vehicle.cd_constant")
  set(n 0)
  foreach(c IN LISTS cases)
    string(REPLACE "|" ";" parts "${c}")
    list(GET parts 0 match)
    list(GET parts 1 line)
    list(GET parts 2 key)
    math(EXPR n "${n} + 1")
    paper_case_with(range_${n} "${match}" "${line}")
    expect(2 "range_${n}.toml: ${key}: " ARGS simulate ${WORK}/range_${n}.toml)
  endforeach()
elseif(MODE STREQUAL "flags")
  # Command-line values: strict numbers, no empty strings, bounded counts.
  set(num "expected a finite decimal number")
  expect_sh(2 "case: the value is empty" "simulate ''")
  expect_sh(2 "case: the value is empty" "optimize ''")
  expect_sh(2 "--azimuth: ${num}" "simulate --azimuth ''")
  expect(2 "--azimuth: ${num}.*'0x10'" ARGS simulate --azimuth 0x10)
  expect(2 "--azimuth: ${num}.*'inf'" ARGS simulate --azimuth inf)
  expect(2 "--azimuth: ${num}.*'45deg'" ARGS simulate --azimuth 45deg)
  expect(2 "--azimuth: an azimuth must lie in .-360, 360. deg, got 400" ARGS simulate --azimuth 400)
  expect(2 "--rtol: ${num}" ARGS simulate --rtol 1e999)
  expect_sh(2 "--vehicle: the value is empty" "simulate --vehicle ''")
  expect_sh(2 "--csv: the value is empty" "simulate --csv ''")
  expect(2 "--azimuths: an azimuth must lie in .-360, 360. deg, got 1e.300" ARGS sweep --azimuths 1e300:1e300:1)
  expect(2 "--azimuths: gives 9001 azimuths, more than 1000" ARGS sweep --azimuths 0:90:0.01)
  expect(2 "--azimuths: empty item" ARGS sweep --azimuths 0,,10)
  expect(2 "--azimuths: ${num}.*'0x10'" ARGS sweep --azimuths 0:0x10:5)
  expect(2 "--sigma: empty item in the list '0.1,,0.1'" ARGS size --sigma 0.1,,0.1)
  expect(2 "--tw: empty item" ARGS size --tw 1.3,0.9,)
  expect(2 "--ve: ${num}.*'0x870'" ARGS size --ve 0x870)
  expect(2 "--stages: expected an integer from 0 to 20, got '-1'" ARGS size --stages -1)
  expect(2 "--stages: expected an integer from 0 to 20, got '100000000'" ARGS size --stages 100000000)
  expect(2 "--stages: expected an integer" ARGS size --stages 0x3)
  expect(2 "--sigma: gives 21 stages, more than 20" ARGS size --sigma 0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1)
  expect(2 "--segments: must be at most 400" ARGS optimize --segments 100000 --fits ${_fits})
  expect(2 "--segments: expected an integer" ARGS optimize --segments 1e3 --fits ${_fits})
  expect(2 "--max-iterations: expected an integer from 0 to 100000" ARGS optimize --max-iterations -1 --fits ${_fits})
  expect(2 "--target circular_km: ${num}.*'0x12c'" ARGS optimize --target circular_km=0x12c --fits ${_fits})
  expect(2 "--target circular_km: ${num}.*''" ARGS optimize --target circular_km= --fits ${_fits})
  expect(2 "--target e: given twice" ARGS optimize --target circular_km=300 --target e=0 --target e=0.1 --fits ${_fits})
  expect(2 "--cutoff: expected STAGE=MIN_S" ARGS optimize --cutoff 2=0x10 --fits ${_fits})
  expect_sh(2 "--fits: the value is empty" "optimize --fits ''")
  expect(2 "--step-mach: gives more than 10.6 rows" ARGS models --table cd --step-mach 1e-300)
  expect(2 "--step-mach: ${num}" ARGS models --table cd --step-mach nan)
  expect(2 "--radius-km: must not exceed 100000 km, got 1e.300" ARGS calibrate --radius-km 1e300)
  expect(2 "--coast-max: must lie in .0, 1e6. s" ARGS optimize --coast-max 1e300 --fits ${_fits})
elseif(MODE STREQUAL "outputs")
  # --csv DIR as a whole: a first run creates it, a second replaces it; a
  # directory that is not an earlier output is refused and left as it was.
  expect(0 "trajectories written to" ARGS simulate --csv ${WORK}/out)
  file(GLOB first ${WORK}/out/*.csv)
  list(LENGTH first n_first)
  if(n_first LESS 3)
    message(FATAL_ERROR "expected the trajectory files in ${WORK}/out, found ${first}")
  endif()
  file(WRITE ${WORK}/out/vehicle.csv "stale\n")
  expect(0 "trajectories written to" ARGS simulate --csv ${WORK}/out)
  file(READ ${WORK}/out/vehicle.csv head LIMIT 20)
  if(head MATCHES "stale")
    message(FATAL_ERROR "the old output was not replaced")
  endif()
  require_absent(${WORK}/nothing_here)
  file(WRITE ${WORK}/out/notes.txt "mine\n")
  expect(2 "out: the output directory exists and is not an earlier ascendo output" ARGS simulate --csv ${WORK}/out)
  if(NOT EXISTS ${WORK}/out/notes.txt)
    message(FATAL_ERROR "a refused output directory was changed")
  endif()
  # A directory of the user's own CSV files (no .ascendo-output marker) is not an
  # earlier output: refused, and its files kept.
  file(MAKE_DIRECTORY ${WORK}/mydata)
  file(WRITE ${WORK}/mydata/measurements.csv "t,x\n0,1\n")
  expect(2 "mydata: the output directory exists and is not an earlier ascendo output" ARGS simulate --csv ${WORK}/mydata)
  if(NOT EXISTS ${WORK}/mydata/measurements.csv)
    message(FATAL_ERROR "a directory of the user's CSV files was replaced")
  endif()
  # A write that fails half-way (a 64 kB file-size limit): exit 2, and neither the
  # directory nor a temporary is left.
  execute_process(COMMAND sh -c "ulimit -f 64 && exec \"$0\" simulate --csv \"$1\"" ${CLI} ${WORK}/partial
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  message("partial write: exit ${rc}: ${err}")
  if(NOT rc EQUAL 2 OR NOT err MATCHES "cannot write the CSV file")
    message(FATAL_ERROR "expected exit 2 and a write error, got ${rc}: ${err}")
  endif()
  require_absent(${WORK}/partial)
  # Every write checked: /dev/full is refused, a full disk is an error.
  expect(2 "/dev/full: cannot write the problem file .--export-guess. here: the path is a character device"
    ARGS optimize --export-guess /dev/full --fits ${_fits})
  expect(2 "/dev/full: cannot write the table file" ARGS models --table atmosphere --csv /dev/full)
  execute_process(COMMAND sh -c "exec \"$0\" simulate --json > /dev/full" ${CLI}
    RESULT_VARIABLE rc ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "cannot write the standard output")
    message(FATAL_ERROR "stdout on /dev/full: expected exit 2, got ${rc}: ${err}")
  endif()
  # A path that is not UTF-8 is refused before the work (the JSON output failed
  # after it before).
  execute_process(COMMAND sh -c "exec \"$0\" simulate --json --csv \"$1/$(printf '\\377')\"" ${CLI} ${WORK}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "--csv: the value is not valid UTF-8" OR out MATCHES "injection")
    message(FATAL_ERROR "non-UTF-8 path: expected exit 2 before any work, got ${rc}: ${err}")
  endif()
else()
  message(FATAL_ERROR "unknown MODE ${MODE}")
endif()
