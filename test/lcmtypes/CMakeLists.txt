marblebot_test(lcmtypes_test SOURCES round_trip_test.cc hostile_lengths_test.cc DEPS marblebot::lcmtypes)
