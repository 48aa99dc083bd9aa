# Script mode: writes build_info.h only when its content changes (no needless rebuilds).
execute_process(COMMAND git -C ${SRC} describe --always --dirty --tags
                OUTPUT_VARIABLE WAKE_GIT_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE rc)
if(NOT rc EQUAL 0 OR WAKE_GIT_VERSION STREQUAL "")
  set(WAKE_GIT_VERSION "unknown")
endif()
set(WAKE_BUILD_FLAGS "${FLAGS}")
set(WAKE_BUILD_TYPE "${BUILD_TYPE}")
set(WAKE_COMPILER "${COMPILER}")
configure_file(${IN} ${OUT}.tmp @ONLY)
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
