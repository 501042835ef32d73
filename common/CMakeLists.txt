tradeoff_library(tradeoff_common
  SOURCES input_error.cpp atomic_file.cpp progress.cpp memory.cpp
  DEPS Threads::Threads)
