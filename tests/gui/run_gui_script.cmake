# Runs one scripted GUI session headless and checks what it saved. Called by CTest as
#   cmake -DCANDIDE=… -DSCRIPT=… -DOUT=… -DMEDIA=… -DCHECK=<name> [-DGOLDEN=…] -P run_gui_script.cmake
# CHECK names a function below. The environment pins llvmpipe on one thread (DESIGN §3).
cmake_minimum_required(VERSION 3.25)
set(ENV{LP_NUM_THREADS} 1)
set(ENV{GALLIUM_DRIVER} llvmpipe)
file(REMOVE_RECURSE "${OUT}")
execute_process(COMMAND "${CANDIDE}" gui --headless --script "${SCRIPT}" --out "${OUT}" "${MEDIA}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "candide gui --headless exited ${rc}: ${out}${err}")
endif()
if(NOT EXISTS "${OUT}/frame_times.csv")
  message(FATAL_ERROR "no frame_times.csv in ${OUT}")
endif()

# ---- helpers over the saved project JSON (DESIGN §9)
function(read_project file out_var)
  if(NOT EXISTS "${file}")
    message(FATAL_ERROR "the session did not save ${file}")
  endif()
  file(READ "${file}" json)
  set(${out_var} "${json}" PARENT_SCOPE)
endfunction()

# Sets <prefix>_count and, for i in [0, count), <prefix>_<i>_frame / _status / _source.
function(project_frames json prefix)
  string(JSON n LENGTH "${json}" frames)
  set(${prefix}_count ${n} PARENT_SCOPE)
  if(n GREATER 0)
    math(EXPR last "${n} - 1")
    foreach(i RANGE ${last})
      string(JSON f GET "${json}" frames ${i} frame)
      string(JSON s GET "${json}" frames ${i} status)
      string(JSON src GET "${json}" frames ${i} source)
      set(${prefix}_${i}_frame ${f} PARENT_SCOPE)
      set(${prefix}_${i}_status ${s} PARENT_SCOPE)
      set(${prefix}_${i}_source ${src} PARENT_SCOPE)
    endforeach()
  endif()
endfunction()

function(expect what)
  if(NOT (${ARGN}))
    message(FATAL_ERROR "${what}")
  endif()
endfunction()

# ---- the checks
if(CHECK STREQUAL "autofit")
  read_project("${OUT}/project.json" p)
  project_frames("${p}" f)
  expect("auto-fit should give exactly frame 0 a fit, got ${f_count} frames" f_count EQUAL 1)
  expect("frame 0 should be adapted by detect, is ${f_0_status} by ${f_0_source}"
         f_0_status STREQUAL "adapted" AND f_0_source STREQUAL "detect")
  # The detection puts the face in the middle of franck.mp4's 360×288 frame.
  string(JSON tx GET "${p}" frames 0 fit translation_px 0)
  string(JSON ty GET "${p}" frames 0 fit translation_px 1)
  expect("the auto-fit centre (${tx}, ${ty}) is not on the face" tx GREATER 150 AND tx LESS 250 AND ty GREATER 90 AND ty LESS 190)
  expect("no screenshot" EXISTS "${OUT}/autofit.png")

elseif(CHECK STREQUAL "drag_vertex")
  # The script drags vertex 65 to image point (186, 239): the exported per-frame table
  # (projected vertices of the saved fit) must put it within 1 px.
  read_project("${OUT}/project.json" p)
  project_frames("${p}" f)
  expect("the dragged frame should be a key frame by the person, is ${f_0_status} by ${f_0_source}"
         f_0_status STREQUAL "key" AND f_0_source STREQUAL "person")
  file(STRINGS "${OUT}/frames.csv" rows)
  list(GET rows 0 header)
  list(GET rows 1 row)
  string(REPLACE "," ";" header "${header}")
  string(REPLACE "," ";" row "${row}")
  list(FIND header "x65" ix)
  list(FIND header "y65" iy)
  list(GET row ${ix} x)
  list(GET row ${iy} y)
  # CMake has no floating point: compare in hundredths of a pixel.
  foreach(v x y)
    string(REGEX REPLACE "^(-?[0-9]+)\\.?([0-9]?[0-9]?).*" "\\1;\\2" parts "${${v}}")
    list(GET parts 0 whole)
    list(GET parts 1 frac)
    string(LENGTH "${frac}" len)
    if(len EQUAL 0)
      set(frac 00)
    elseif(len EQUAL 1)
      set(frac "${frac}0")
    endif()
    math(EXPR ${v}_c "${whole} * 100 + ${frac}")
  endforeach()
  math(EXPR dx "${x_c} - 18600")
  math(EXPR dy "${y_c} - 23900")
  math(EXPR d2 "${dx} * ${dx} + ${dy} * ${dy}")
  expect("vertex 65 is at (${x}, ${y}), more than 1 px from (186, 239)" d2 LESS_EQUAL 10000)

elseif(CHECK STREQUAL "propagate50")
  read_project("${OUT}/project.json" p)
  project_frames("${p}" f)
  expect("propagating 50 frames from frame 0 should leave 51 fitted frames, got ${f_count}" f_count EQUAL 51)
  expect("frame 0 should stay adapted, is ${f_0_status}" f_0_status STREQUAL "adapted")
  foreach(i RANGE 1 50)
    expect("frame ${i} should be propagated, is ${f_${i}_status}" f_${i}_frame EQUAL ${i} AND f_${i}_status STREQUAL "propagated")
  endforeach()

elseif(CHECK STREQUAL "undo_redo")
  foreach(name auto moved undone redone)
    read_project("${OUT}/${name}.json" j)
    string(JSON ${name} GET "${j}" frames)
  endforeach()
  expect("the drag did not change the fit" NOT auto STREQUAL moved)
  expect("undo did not restore the auto-fit" auto STREQUAL undone)
  expect("redo did not restore the dragged fit" moved STREQUAL redone)

elseif(CHECK STREQUAL "cancel")
  # Esc during a 50-frame run: the run stops early, what it finished is kept, and every
  # frame after the cancel point stays without a fit (absent from the project).
  read_project("${OUT}/project.json" p)
  project_frames("${p}" f)
  expect("the cancelled run should stop before frame 50, got ${f_count} fitted frames" f_count LESS 51)
  math(EXPR last "${f_count} - 1")
  foreach(i RANGE ${last})
    expect("fitted frames should be 0…${last} without gaps, found frame ${f_${i}_frame} at ${i}" f_${i}_frame EQUAL ${i})
  endforeach()

elseif(CHECK STREQUAL "adapt_frame")
  # Auto-fit and accept frame 0, train from it, step to frame 1 and "Adapt this frame": frame
  # 1 is adapted by the selected adapter (exhaustive by default) and scored with Eq. 4.
  read_project("${OUT}/project.json" p)
  project_frames("${p}" f)
  expect("auto-fit, accept and adapt should leave frames 0 and 1 fitted, got ${f_count} frames" f_count EQUAL 2)
  expect("frame 0 should stay the accepted key frame, is ${f_0_status}" f_0_frame EQUAL 0 AND f_0_status STREQUAL "key")
  expect("frame 1 should be adapted by exhaustive, is ${f_1_status} by ${f_1_source}"
         f_1_frame EQUAL 1 AND f_1_status STREQUAL "adapted" AND f_1_source STREQUAL "exhaustive")
  string(JSON e ERROR_VARIABLE no_error GET "${p}" frames 1 error)
  expect("the adapted frame should carry its Eq. 4 error" NOT no_error AND NOT e STREQUAL "null")
  expect("no screenshot" EXISTS "${OUT}/adapt_frame.png")

elseif(CHECK STREQUAL "golden")
  get_filename_component(name "${GOLDEN}" NAME_WE)
  string(REGEX REPLACE "^gui_" "" shot "${name}")
  execute_process(COMMAND "${CANDIDE}" compare "${OUT}/${shot}.png" "${GOLDEN}" --diff "${OUT}/${shot}_diff.png"
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect("${shot}.png differs from ${GOLDEN}: ${out}${err}" rc EQUAL 0)

else()
  message(FATAL_ERROR "unknown CHECK '${CHECK}'")
endif()
