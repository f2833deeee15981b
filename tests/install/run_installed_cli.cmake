# cmake -P script: the installed `ascendo` run as a new user would run it, from an
# empty directory outside the source and build trees, with ASCENDO_DATA unset and
# HOME and XDG_CACHE_HOME in a scratch directory, and no fit prepared by hand:
# simulate, sweep, calibrate, size, fit and optimize on the embedded case, on the
# installed Mahia example and on a two-stage vehicle of its own. Each must exit 0 (optimize: status solved), the
# working directory must stay empty, the vehicle's Cd fit must be made once, with a
# note, into the cache, a case with its own smooth models (atmosphere_fit,
# cd_constant) must need no fit, and the installed data must be found relative to the
# executable, also after the installed tree is moved.
#   -DPREFIX=<installed prefix> -DCASE=<two-stage case file> -DTABLE=<its Cd table>
#   [-DSEGMENTS=<optimize --segments>]
if(NOT DEFINED SEGMENTS)
  set(SEGMENTS 10)
endif()
if(DEFINED ENV{TMPDIR} AND IS_DIRECTORY "$ENV{TMPDIR}")
  set(tmp "$ENV{TMPDIR}")
else()
  set(tmp /tmp)
endif()
string(RANDOM LENGTH 10 tag)
set(T ${tmp}/ascendo-install-cli-${tag})
file(REMOVE_RECURSE ${T})
file(MAKE_DIRECTORY ${T}/cwd ${T}/home ${T}/vehicle)
# The vehicle in a directory of the user's, its Cd table beside it.
file(COPY ${CASE} ${TABLE} DESTINATION ${T}/vehicle)
get_filename_component(case_name ${CASE} NAME)
get_filename_component(table_name ${TABLE} NAME)
set(vehicle ${T}/vehicle/${case_name})

unset(ENV{ASCENDO_DATA})
set(ENV{HOME} ${T}/home)
set(ENV{XDG_CACHE_HOME} ${T}/home/cache)
set(cache ${T}/home/cache/ascendo/fits)
set(exe ${PREFIX}/bin/ascendo)

# run(NAME ARGS...): runs the installed ascendo in ${T}/cwd; exit status 0 required;
# stdout in ${NAME}_out, stderr in ${NAME}_err (parent scope).
function(run name)
  string(TIMESTAMP t0 "%s")
  execute_process(COMMAND ${exe} ${ARGN} WORKING_DIRECTORY ${T}/cwd
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(TIMESTAMP t1 "%s")
  math(EXPR dt "${t1} - ${t0}")
  message("-- ${name}: ascendo ${ARGN}: exit ${rc} (${dt} s)")
  if(NOT "${err}" STREQUAL "")
    message("   stderr: ${err}")
  endif()
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: exit status ${rc}\nstdout:\n${out}\nstderr:\n${err}")
  endif()
  file(GLOB left ${T}/cwd/* ${T}/cwd/.*)
  if(left)
    message(FATAL_ERROR "${name} wrote into the working directory: ${left}")
  endif()
  set(${name}_out "${out}" PARENT_SCOPE)
  set(${name}_err "${err}" PARENT_SCOPE)
endfunction()

function(expect_solved name)
  string(JSON status ERROR_VARIABLE jerr GET "${${name}_out}" status)
  if(NOT status STREQUAL "solved")
    message(FATAL_ERROR "${name}: status '${status}' ${jerr}, expected solved:\n${${name}_out}")
  endif()
endfunction()

# The embedded case: its fits are built in, nothing is made or cached.
run(paper_simulate simulate --json)
run(paper_sweep sweep --azimuths 30:60:15 --json)
run(paper_calibrate calibrate --radius-km 6649.7)
run(paper_size size --json)
run(paper_optimize optimize --json --segments ${SEGMENTS})
expect_solved(paper_optimize)
if(EXISTS ${cache})
  message(FATAL_ERROR "the embedded case made fits in the cache: it should fly the built-in ones")
endif()

# `fit` without --cd or --out: the paper's table from the installed data, the fits
# written into the cache, nowhere else.
run(fit_default fit --json)
string(JSON fitted_table GET "${fit_default_out}" cd table)
string(JSON fitted_file GET "${fit_default_out}" cd file)
file(REAL_PATH ${PREFIX}/share/ascendo/aero/cd_paper.csv installed_table)
if(NOT fitted_table STREQUAL installed_table)
  message(FATAL_ERROR "fit read ${fitted_table}, not the installed ${installed_table}")
endif()
string(FIND "${fitted_file}" "${cache}/cd_mach-" at)
if(NOT at EQUAL 0 OR NOT EXISTS ${fitted_file})
  message(FATAL_ERROR "fit wrote ${fitted_file}, not into the cache ${cache}")
endif()

# The two-stage vehicle: first the simulator's commands.
run(vehicle_simulate simulate ${vehicle} --json)
string(JSON reached GET "${vehicle_simulate_out}" reached_orbit)
if(NOT reached)
  message(FATAL_ERROR "the two-stage vehicle does not reach orbit:\n${vehicle_simulate_out}")
endif()
string(JSON r_inj GET "${vehicle_simulate_out}" injection r_km)
run(vehicle_sweep sweep ${vehicle} --azimuths 80:100:10 --json)
run(vehicle_calibrate calibrate ${vehicle} --radius-km ${r_inj})
# The first optimize of the new vehicle makes its Cd fit, says so on one line, and
# caches it; the second finds it there and says nothing.
file(GLOB before ${cache}/*.json)
run(vehicle_optimize optimize ${vehicle} --json --segments ${SEGMENTS} --target circular_km=300)
expect_solved(vehicle_optimize)
if(NOT vehicle_optimize_err MATCHES "ascendo: note: fitted the Cd table [^\n]*${table_name} \\(fnv1a64:[0-9a-f]+, vehicle.cd_table\\)[^\n]*; cached in ${cache}/cd_mach-[0-9a-f]+\\.json\n$")
  message(FATAL_ERROR "no one-line note of the Cd fit made and cached:\n${vehicle_optimize_err}")
endif()
file(GLOB after ${cache}/*.json)
list(LENGTH before n0)
list(LENGTH after n1)
math(EXPR made "${n1} - ${n0}")
if(NOT made EQUAL 1)
  message(FATAL_ERROR "optimize made ${made} cache entries, expected 1: ${after}")
endif()
# `fit` of the same table into the cache writes the entry the optimiser made: the
# cache is keyed by the table's content.
run(vehicle_fit fit --cd ${T}/vehicle/${table_name} --json)
string(JSON vehicle_fit_file GET "${vehicle_fit_out}" cd file)
list(FIND after ${vehicle_fit_file} found)
if(found LESS 0)
  message(FATAL_ERROR "fit --cd wrote ${vehicle_fit_file}, not the optimiser's cache entry (${after})")
endif()
run(vehicle_optimize_again optimize ${vehicle} --json --segments ${SEGMENTS} --target circular_km=300)
expect_solved(vehicle_optimize_again)
if(vehicle_optimize_again_err MATCHES "fitted")
  message(FATAL_ERROR "the cached fit was made again:\n${vehicle_optimize_again_err}")
endif()

# The same vehicle with its own smooth models (models.atmosphere_fit, the installed
# US 1976 fit; vehicle.cd_constant): flown as they are, nothing looked up or made.
file(READ ${vehicle} text)
string(REPLACE "atmosphere = \"us1976\"" "atmosphere_fit = \"${PREFIX}/share/ascendo/fits/atmosphere_us1976.json\"" text "${text}")
string(REGEX REPLACE "\ncd_table = [^\n]*" "\ncd_constant = 0.3" text "${text}")
file(WRITE ${T}/vehicle/own_models.toml "${text}")
file(GLOB before ${cache}/*.json)
run(own_models_optimize optimize ${T}/vehicle/own_models.toml --segments ${SEGMENTS} --target circular_km=300)
if(NOT own_models_optimize_out MATCHES "models: [^\n]*share/ascendo/fits/atmosphere_us1976.json, constant Cd 0.300000")
  message(FATAL_ERROR "the case's own smooth models were not flown:\n${own_models_optimize_out}")
endif()
file(GLOB after ${cache}/*.json)
if(NOT "${before}" STREQUAL "${after}" OR own_models_optimize_err MATCHES "fitted")
  message(FATAL_ERROR "a fit was made for a case with its own smooth models")
endif()

# The documented example vehicle (data/cases/mahia_two_stage.toml, written from
# docs/case-file.md), as installed: every command, the whole azimuth circle kept row
# by row whatever each flight's outcome, and the optimiser on the built-in fits.
set(mahia ${PREFIX}/share/ascendo/cases/mahia_two_stage.toml)
run(mahia_simulate simulate ${mahia} --json)
string(JSON mahia_outcome GET "${mahia_simulate_out}" outcome)
if(NOT mahia_outcome STREQUAL "orbit")
  message(FATAL_ERROR "the installed Mahia case ends in '${mahia_outcome}', not in orbit")
endif()
run(mahia_sweep sweep ${mahia} --azimuths 0:330:30 --json)
string(JSON mahia_rows LENGTH "${mahia_sweep_out}")
if(NOT mahia_rows EQUAL 12)
  message(FATAL_ERROR "sweep --azimuths 0:330:30 of the Mahia case gave ${mahia_rows} rows, not 12")
endif()
run(mahia_calibrate calibrate ${mahia} --altitude-km 300)
file(GLOB before ${cache}/*.json)
run(mahia_optimize optimize ${mahia} --json --segments ${SEGMENTS} --target circular_km=300)
expect_solved(mahia_optimize)
file(GLOB after ${cache}/*.json)
if(NOT "${before}" STREQUAL "${after}")
  message(FATAL_ERROR "the Mahia case, on the paper's Cd table and US 1976, made a fit: the built-in ones match it")
endif()

# A moved installation finds its data relative to its executable.
file(COPY ${PREFIX}/ DESTINATION ${T}/moved)
set(exe ${T}/moved/bin/ascendo)
run(moved_fit fit --cd ${T}/vehicle/${table_name} --density us1976 --json)
run(moved_fit_default fit --json)
string(JSON moved_table GET "${moved_fit_default_out}" cd table)
file(REAL_PATH ${T}/moved/share/ascendo/aero/cd_paper.csv moved_installed)
if(NOT moved_table STREQUAL moved_installed)
  message(FATAL_ERROR "the moved installation read ${moved_table}, not ${moved_installed}")
endif()

file(REMOVE_RECURSE ${T})
message("installed ascendo ok: every command exits 0 from an empty directory, which stays empty")
