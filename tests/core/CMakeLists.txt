# The core vocabulary: every enum's names round-trip through its table.
tfservo_add_test(test_enum_names.cpp LIBS tfservo::campaign)
