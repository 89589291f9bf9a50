# Fails unless every file of FILES (paths relative to A and to B) is the same, byte for byte, in
# folders A and B.
foreach(file IN LISTS FILES)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${A}/${file} ${B}/${file} RESULT_VARIABLE differ)
  if(NOT differ EQUAL 0)
    message(FATAL_ERROR "${A}/${file} and ${B}/${file} differ (or one is missing)")
  endif()
endforeach()
