# common/: atomic output files and the signal-time clean-up of their temporaries.
tradeoff_test(atomic_file_test atomic_file_test.cpp tradeoff_common)
