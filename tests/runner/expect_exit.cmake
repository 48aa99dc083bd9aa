# Runs EXE SCENE and checks its exit code and that stderr matches EXPECT_TEXT.
execute_process(COMMAND ${EXE} ${SCENE} --steps 1 --out ${SCENE}.h5 --quiet
                RESULT_VARIABLE code ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT code EQUAL ${EXPECT_CODE})
  message(FATAL_ERROR "exit code ${code}, expected ${EXPECT_CODE}; stderr: ${err}")
endif()
if(NOT err MATCHES "${EXPECT_TEXT}")
  message(FATAL_ERROR "stderr does not match '${EXPECT_TEXT}': ${err}")
endif()
message(STATUS "ok: ${err}")
