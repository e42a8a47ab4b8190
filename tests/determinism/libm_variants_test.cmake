# The physics gives the same bits whichever libm variants glibc picks for
# the CPU (physics/deterministic_math.h): a flight simulated as it loads
# here, and again with glibc told the CPU has neither AVX2 nor FMA (its
# libm then runs its SSE2 exp, log, pow, sin, cos, ...), writes the same
# physics file, byte for byte. With the physics on std::exp and the like,
# the two files differed on an FMA machine.
#
# cmake -DBROWNOUT=<brownout> -DSCENE=<scene.yaml> -DWORK_DIR=<dir> -P libm_variants_test.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
foreach(run native baseline)
  if(run STREQUAL "baseline")
    set(env GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-AVX512F)
  else()
    set(env GLIBC_TUNABLES=)
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E env ${env} "${BROWNOUT}" simulate "${SCENE}"
                          --out "${WORK_DIR}/${run}.bin"
                  RESULT_VARIABLE code OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "brownout simulate (${run}) exited ${code}: ${err}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK_DIR}/native.bin" "${WORK_DIR}/baseline.bin"
                RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  message(FATAL_ERROR "the physics files differ between glibc's libm variants: "
                      "${WORK_DIR}/native.bin and ${WORK_DIR}/baseline.bin")
endif()
message(STATUS "the same physics file with either libm variant")
