# nmg_set_warnings(target): the project's own code builds warning-free.
# Generated and third-party headers are included as SYSTEM so they are exempt.
function(nmg_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror
    -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Wunused
    -Woverloaded-virtual -Wdouble-promotion -Wformat=2
    -Wimplicit-fallthrough)
endfunction()
