# Unit tests of the learning library (pure, in-process) and the solve command.
marblebot_test(learning_test
  SOURCES dp_test.cc q_learning_test.cc graph_file_test.cc find_store_test.cc world_graph_test.cc
  DEPS marblebot_learning)
add_dependencies(learning_test marblebot-learner)

# The node's message conversion (learning/event_message).
marblebot_test(learning_messages_test SOURCES event_message_test.cc DEPS marblebot_learning_messages)
