# Warning flags for linecrew's own targets. CI turns on LINECREW_WERROR.
function(linecrew_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(LINECREW_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
