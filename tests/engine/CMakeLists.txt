sitesim_add_test_exe(engine_tests
  SOURCES
    event_queue_test.cpp
    event_queue_oracle_test.cpp
    simulation_test.cpp
    process_test.cpp
    resource_test.cpp
    level_signal_test.cpp
    queueing_validation_test.cpp
    random_test.cpp
    statistics_test.cpp
    trace_test.cpp
    interrupt_test.cpp
    event_test.cpp
    store_test.cpp
    process_oracle_test.cpp
  LIBS sitesim::engine)
sitesim_add_test_exe(engine_simpy_examples_tests
  SOURCES simpy_examples_test.cpp
  LIBS sitesim::simpy_examples)
