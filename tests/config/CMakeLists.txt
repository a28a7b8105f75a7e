tfservo_add_test(test_config_readers
  SOURCES test_readers.cpp
  LIBS tfservo::config)
