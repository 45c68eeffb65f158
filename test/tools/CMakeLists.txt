# Tests of the evaluation and benchmark code in tools/ (tools/eval, tools/bench): one
# <part>.cmake per part, like tools/CMakeLists.txt.
file(GLOB marblebot_tool_test_parts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT marblebot_tool_test_parts)
foreach(part ${marblebot_tool_test_parts})
  include(${part})
endforeach()
