# The warning list: each flag probed, so gcc and clang both build clean.
include(CheckCCompilerFlag)
set(F16D_WARNING_CANDIDATES
  -Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes
  -Wdouble-promotion -Wformat=2 -Wcast-qual -Wpointer-arith -Wundef
  -Wvla -Wnull-dereference -Wimplicit-fallthrough -Wfloat-conversion)
set(F16D_WARNINGS "")
foreach(flag ${F16D_WARNING_CANDIDATES})
  string(MAKE_C_IDENTIFIER "HAVE${flag}" var)
  check_c_compiler_flag(${flag} ${var})
  if(${var})
    list(APPEND F16D_WARNINGS ${flag})
  endif()
endforeach()
if(F16D_WERROR)
  list(APPEND F16D_WARNINGS -Werror)
endif()
function(f16d_warnings target)
  target_compile_options(${target} PRIVATE ${F16D_WARNINGS})
endfunction()
