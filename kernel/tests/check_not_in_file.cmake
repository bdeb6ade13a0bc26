# cmake -DFILE=path -DFORBIDDEN=text -P check_not_in_file.cmake: fails if FILE contains the text.
file(READ "${FILE}" content)
string(FIND "${content}" "${FORBIDDEN}" at)
if(NOT at EQUAL -1)
  message(FATAL_ERROR "${FILE} contains '${FORBIDDEN}': ${content}")
endif()
message(STATUS "${FILE}: no '${FORBIDDEN}' (${content})")
