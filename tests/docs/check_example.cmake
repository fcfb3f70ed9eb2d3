# cmake -DDOC=docs/integration.md -DEXAMPLE=samples/host_engine/clouds_example.cpp -P check_example.cmake
# The first ```cpp block after "## A minimal example" in DOC must be EXAMPLE's text: the sample builds
# that file, so the docs' example is code that compiles.
file(READ ${DOC} doc)
file(READ ${EXAMPLE} example)
string(FIND "${doc}" "## A minimal example" section)
if(section EQUAL -1)
  message(FATAL_ERROR "${DOC} has no '## A minimal example' section")
endif()
string(SUBSTRING "${doc}" ${section} -1 doc)
string(FIND "${doc}" "```cpp\n" start)
if(start EQUAL -1)
  message(FATAL_ERROR "${DOC}: no ```cpp block after '## A minimal example'")
endif()
math(EXPR start "${start} + 7")
string(SUBSTRING "${doc}" ${start} -1 doc)
string(FIND "${doc}" "```" end)
string(SUBSTRING "${doc}" 0 ${end} block)
if(NOT block STREQUAL example)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/doc_example.cpp "${block}")
  message(FATAL_ERROR "the example in ${DOC} differs from ${EXAMPLE} (the docs' text is in "
                      "${CMAKE_CURRENT_BINARY_DIR}/doc_example.cpp; diff the two)")
endif()
message(STATUS "the example in ${DOC} is ${EXAMPLE}")
