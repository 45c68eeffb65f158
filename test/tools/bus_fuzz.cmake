# What marblebot-bus-fuzz sends (tools/bus_fuzz/garbage.*): never a decodable message.
marblebot_test(bus_fuzz_test
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/bus_fuzz_test.cc
  DEPS marblebot_bus_fuzz)
