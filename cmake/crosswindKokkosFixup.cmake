# Debian's libtrilinos-kokkos-dev exports Kokkos::kokkos with /usr/include as its include
# directory while the headers live in /usr/include/trilinos; its Kokkos_INCLUDE_DIRS is
# right. Add that directory to a consumer target when the imported one lacks the headers.
function(crosswind_fix_kokkos_includes target)
  if(Kokkos_INCLUDE_DIRS)
    foreach(dir IN LISTS Kokkos_INCLUDE_DIRS)
      if(EXISTS "${dir}/Kokkos_Core.hpp")
        target_include_directories(${target} SYSTEM INTERFACE "${dir}")
      endif()
    endforeach()
  endif()
endfunction()
