# cmake -DOBJDUMP=objdump -DLIB=libdlsm_core.a -P no_fma.cmake: fails if the library's machine
# code holds a fused multiply-add (x86 vfmadd / vfmsub / vfnmadd / vfnmsub / vfmaddsub /
# vfmsubadd, AArch64 fmadd / fmsub / fnmadd / fnmsub / fmla / fmls), naming each one.
execute_process(COMMAND ${OBJDUMP} -d --no-show-raw-insn ${LIB} OUTPUT_VARIABLE asm RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${OBJDUMP} -d ${LIB} failed (${rc})")
endif()
string(REGEX MATCHALL "\t(v?fn?m(add|sub)[a-z0-9]*|fml[as])[ \t][^\n]*" found "${asm}")
list(LENGTH found n)
string(LENGTH "${asm}" size)
message(STATUS "${size} characters of disassembly, ${n} fused multiply-adds")
if(size LESS 10000)
  message(FATAL_ERROR "too little disassembly from ${LIB}: is it the engine?")
endif()
if(n GREATER 0)
  message(FATAL_ERROR "fused multiply-adds in the engine:\n${found}")
endif()
