# Warnings for rodyn's own targets (third-party headers are included as SYSTEM).
function(rodyn_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow=local)
endfunction()
