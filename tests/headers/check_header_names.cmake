# cmake -DINCLUDE_DIR=<repo>/include -P check_header_names.cmake
# Every file under include/crosswind/ is a header named in lowercase snake_case, with
# lowercase snake_case folders: crosswind/vehicle/tire/tire_contract.hpp, not TireContract.hpp,
# tire-contract.hpp or tire_contract.h.
file(GLOB_RECURSE files RELATIVE "${INCLUDE_DIR}" "${INCLUDE_DIR}/crosswind/*")
set(bad "")
set(count 0)
foreach(file IN LISTS files)
  if(file MATCHES "(^|/)\\.") # editor and OS droppings (.foo.hpp.swp, .DS_Store) are not headers
    continue()
  endif()
  math(EXPR count "${count} + 1")
  if(NOT file MATCHES "^crosswind(/[a-z][a-z0-9_]*)+\\.hpp$" OR file MATCHES "__|_/|_\\.hpp$")
    list(APPEND bad "${file}")
  endif()
endforeach()
if(bad)
  list(JOIN bad "\n  " bad)
  message(FATAL_ERROR "headers not named in lowercase snake_case .hpp under ${INCLUDE_DIR}:\n  ${bad}")
endif()
message(STATUS "${count} header names are lowercase snake_case .hpp")
