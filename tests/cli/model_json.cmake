# `candide model --json` on the real file reports the official counts and names.
execute_process(COMMAND ${CANDIDE} model --model ${MODEL} --json
  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "candide model failed (${rc}): ${err}")
endif()
string(JSON nv GET "${out}" vertices)
string(JSON nt GET "${out}" triangles)
string(JSON na GET "${out}" animation_units)
string(JSON ns GET "${out}" shape_units)
if(NOT nv EQUAL 113 OR NOT nt EQUAL 184 OR NOT na EQUAL 65 OR NOT ns EQUAL 14)
  message(FATAL_ERROR "unexpected counts: ${nv} vertices, ${nt} triangles, ${na} AUs, ${ns} SUs")
endif()
string(FIND "${out}" "\"Jaw drop\"" jaw)
if(jaw EQUAL -1)
  message(FATAL_ERROR "no unit named \"Jaw drop\" in: ${out}")
endif()
# A missing file: one sentence on stderr, non-zero exit.
execute_process(COMMAND ${CANDIDE} model --model /nonexistent/candide.wfm
  OUTPUT_VARIABLE out2 ERROR_VARIABLE err2 RESULT_VARIABLE rc2)
if(rc2 EQUAL 0 OR NOT err2 MATCHES "Cannot open the model file")
  message(FATAL_ERROR "a missing model gave rc=${rc2}, stderr: ${err2}")
endif()
