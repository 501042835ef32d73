# common/: atomic output files, staged output folders, and their clean-up after a signal.
tradeoff_test(atomic_file_test atomic_file_test.cpp tradeoff_common)
tradeoff_test(staged_directory_test staged_directory_test.cpp tradeoff_common)
