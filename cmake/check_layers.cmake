# cmake -DSOURCE_DIR=<repo> -P check_layers.cmake
# The module graph, drawn bottom to top. A module's sources and public headers
# may include fpx headers of its own module and of modules drawn below it only.
# apps/, python/, tests/, bench/, fuzz/ and examples/ sit above all of them.
set(FPX_LAYERS
    geometry:geometry
    floorplan:floorplan
    coverage:coverage
    render:render
    evaluation_metrics:evaluation/metrics
    explorer_mapping:explorer/mapping
    explorer_sim:explorer/sim
    explorer_planning:explorer/planning
    explorer:explorer
    evaluation_experiments:evaluation/experiments
    evaluation_report:evaluation/report)

# The module an include path "fpx/<a>/<b>/<file>.hpp" or "fpx/<a>/<file>.hpp" names.
function(module_of include out)
  if(include MATCHES "^fpx/([a-z_]+)/([a-z_]+)/[a-z_0-9]+\\.hpp$")
    set(${out} "${CMAKE_MATCH_1}_${CMAKE_MATCH_2}" PARENT_SCOPE)
  elseif(include MATCHES "^fpx/([a-z_]+)/[a-z_0-9]+\\.hpp$")
    set(${out} "${CMAKE_MATCH_1}" PARENT_SCOPE)
  else()
    set(${out} "" PARENT_SCOPE)
  endif()
endfunction()

set(names)
foreach(layer ${FPX_LAYERS})
  string(REPLACE ":" ";" parts ${layer})
  list(GET parts 0 name)
  list(APPEND names ${name})
endforeach()

set(failures 0)
set(checked 0)
set(rank 0)
foreach(layer ${FPX_LAYERS})
  string(REPLACE ":" ";" parts ${layer})
  list(GET parts 0 name)
  list(GET parts 1 folder)
  file(GLOB_RECURSE files ${SOURCE_DIR}/${folder}/include/*.hpp ${SOURCE_DIR}/${folder}/src/*.cpp
       ${SOURCE_DIR}/${folder}/src/*.hpp)
  foreach(file ${files})
    math(EXPR checked "${checked} + 1")
    file(STRINGS ${file} lines REGEX "^#include \"fpx/")
    foreach(line ${lines})
      string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" include "${line}")
      module_of("${include}" used)
      list(FIND names "${used}" used_rank)
      if(used_rank EQUAL -1)
        message(NOTICE "${file}: includes ${include}, which is in no module")
        math(EXPR failures "${failures} + 1")
      elseif(used_rank GREATER rank)
        message(NOTICE "${file}: ${name} includes ${include} of ${used}, drawn above it")
        math(EXPR failures "${failures} + 1")
      endif()
    endforeach()
  endforeach()
  math(EXPR rank "${rank} + 1")
endforeach()
if(failures GREATER 0)
  message(FATAL_ERROR "${failures} upward or unknown includes")
endif()
list(JOIN names " <- " graph)
message(STATUS "${checked} files, no upward include: ${graph}")
